# One Ray task per run (bioswim's own launcher over Ray, hydra_plugins/bioswim_plugins/ray_launcher.py): joins
# the Ray cluster at `address`, or starts a local one for the sweep and stops it after. Needs `pip install
# -e '.[ray]'` on the driver and on every node; runs write into hydra.sweep.dir, so on several nodes that
# folder must be on a file system they share with the driver.
_target_: hydra_plugins.bioswim_plugins.ray_launcher.RayLauncher  # the launcher class
address: null  # the cluster to join: "auto" (the one this node belongs to), "HOST:6379"; null: start a local one
init:  # further keyword arguments of ray.init; null values are left to Ray's defaults
  num_cpus: null  # CPUs of a local cluster this launcher starts; null: every local core
  include_dashboard: false  # Ray's web dashboard (needs ray[default]); off for sweeps
  log_to_driver: true  # show the workers' stdout/stderr in this terminal
  runtime_env: null  # Ray runtime environment for the tasks, e.g. {env_vars: {MUJOCO_GL: egl}}
remote:  # Ray resources and options of each run's task (ray.remote(...).options)
  num_cpus: 1  # CPUs reserved per run; Ray also sets OMP_NUM_THREADS to it, so torch uses one thread per run
  num_gpus: null  # GPUs per run; null: none
  memory: null  # bytes of memory to reserve per run; null: no reservation
  max_retries: 0  # reruns of a task whose worker died; a failing run is recorded, not retried
progress_every_s: 2.0  # seconds between progress lines on stderr; 0 silences them
