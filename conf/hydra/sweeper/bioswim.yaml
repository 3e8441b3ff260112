# Hydra's basic sweeper (cartesian product of the sweep values), without its per-job composition check:
# `bioswim run` composes and validates every job before the sweep starts.
_target_: hydra_plugins.bioswim_plugins.sweeper.BioswimSweeper
max_batch_size: null  # jobs handed to the launcher at once; null: all of them
params: null  # extra sweep parameters, as in Hydra's basic sweeper (`hydra.sweeper.params`)
