# The root of every run's config. `bioswim run study=NAME` selects robot, task, algo and evaluate from the study file,
# sets its fixed overrides and sweep, and hands the rest to Hydra; any key here can be overridden.
defaults:
  - robot: fish_ode
  - task: swim_speed
  - algo: waveform
  - evaluate: none
  - profile: full
  - override hydra/sweeper: bioswim
  - override hydra/launcher: local
  - override hydra/job_logging: disabled
  - override hydra/hydra_logging: disabled
  - _self_

study: null  # the study this run belongs to (set by `bioswim run study=NAME`)
seed: 0  # seeds Python, numpy, torch and the environment

hydra:
  output_subdir: .hydra  # each run's .hydra/overrides.yaml, as Hydra writes it (its config: the run's config.yaml)
  job:
    chdir: false  # runs write into their own folder by path; the working directory stays the user's
    config:
      override_dirname:
        kv_sep: "="
        item_sep: ","
        exclude_keys: [study, profile]  # `bioswim run` adds every key that the sweep does not vary
  sweep:
    dir: outputs/${study}  # the study folder; never a timestamp, so a rerun resumes into it
    subdir: runs/${hydra:job.override_dirname}
