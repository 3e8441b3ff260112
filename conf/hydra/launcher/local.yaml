# Runs the jobs in this process, one after another (or on n_jobs forked workers); Hydra composes once per set
# of config-group choices, so a job costs milliseconds.
_target_: hydra_plugins.bioswim_plugins.launcher.LocalLauncher  # bioswim's launcher (hydra_plugins/bioswim_plugins)
progress_every_s: 2.0  # seconds between progress lines on stderr; 0 silences them
n_jobs: 1  # worker processes forked from this one (each composes as fast); one per core at most
