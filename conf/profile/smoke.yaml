# CI scale: each study's `profiles.smoke` section shrinks its sweep and budgets to seconds.
name: smoke  # the profile's name, recorded in each run's config.yaml
progress: false  # progress bars for long runs (SB3's, on stderr)
