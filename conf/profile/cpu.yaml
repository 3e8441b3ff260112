# A study's reduced variant for a 2-core CPU, where its paper-scale network needs a GPU: each study's
# `profiles.cpu` section says what it changes (fish_drqv2: the reduced encoder of algo=drqv2_cpu).
name: cpu  # the profile's name, recorded in each run's config.yaml
progress: true  # progress bars for long runs (SB3's, on stderr)
