# Paper scale: the study's own sweep, seeds and budgets.
name: full  # the profile's name; a study's `profiles.<name>` section changes the sweep for it
progress: true  # progress bars for long runs (SB3's, on stderr)
