# Local parallel runs on joblib's worker processes (bioswim's joblib launcher, hydra_plugins/bioswim_plugins/
# joblib_launcher.py): the jobs go to the workers in chunks, and each worker composes them as fast as the
# default launcher does (Hydra's own joblib launcher composes every job afresh). Results are identical to
# sequential runs; a killed worker loses nothing that had finished, and a rerun resumes. `bioswim run` starts
# the workers while it validates the sweep, so the launch finds them running.
_target_: hydra_plugins.bioswim_plugins.joblib_launcher.JoblibLauncher  # the launcher class
n_jobs: -1  # worker processes; -1: one per CPU core
backend: loky  # loky: clean worker processes, a killed one is noticed; multiprocessing: forked, hangs if one is killed
chunks_per_worker: 4  # the jobs are cut into n_jobs × this many chunks: fewer trips, still balanced
verbose: 0  # joblib's own progress messages when > 0
progress_every_s: 2.0  # seconds between bioswim's progress lines on stderr; 0 silences them
