# Paper scale: the study's own sweep, seeds and budgets.
# A profile that only a study defines (hexapod_terrain's `cluster`) runs with these settings under its own name.
name: full  # the profile's name, recorded in each run's config.yaml
progress: true  # progress bars for long runs (SB3's, on stderr)
