# CI scale: each study's `profiles.smoke` section shrinks its sweep and budgets to seconds.
name: smoke  # the profile's name; a study's `profiles.<name>` section changes the sweep for it
progress: false  # progress bars for long runs (SB3's, on stderr)
