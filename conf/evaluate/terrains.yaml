# The hexapod's policy walked on every terrain of Table 1 (seed 002): the cross_eval table, one row per
# terrain and episode, and the mean distance on each terrain.
_target_: bioswim.evaluate.references.Terrains
roughness_h: [0.0, 0.5, 1.0, 1.5]  # terrains of the table, roughness in units of H (paper: flat, 0.5H, 1H, 1.5H)
episodes: 3  # terrains (seeds) per roughness; chosen: the paper gives none; the table gives their mean distance
first_seed: 1000  # the first terrain's seed; chosen: apart from the training terrains' seeds
