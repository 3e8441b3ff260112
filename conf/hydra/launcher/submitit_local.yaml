# Slurm's code path without a cluster: Hydra's submitit launcher with submitit's local executor pickles each
# run and starts it in a local subprocess (all of them at once), as `slurm` submits them to sbatch.
# Use it to check a study and its environment before submitting it; results are identical to sequential runs.
_target_: hydra_plugins.hydra_submitit_launcher.submitit_launcher.LocalLauncher  # submitit, local executor
submitit_folder: ${hydra.sweep.dir}/.submitit/%j  # submitit's pickles and each run's logs
timeout_min: 60  # each run is killed after this many minutes
cpus_per_task: null  # not enforced by the local executor
gpus_per_node: null  # GPUs per run (sets CUDA_VISIBLE_DEVICES); null: none
tasks_per_node: 1  # processes per run; bioswim runs are single-process
mem_gb: null  # not enforced by the local executor
nodes: 1  # always 1 locally
name: bioswim_${study}  # job name in submitit's logs
stderr_to_stdout: false  # keep stderr in its own log file
