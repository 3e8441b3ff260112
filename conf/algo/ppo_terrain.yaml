# PPO on the hexapod's terrain walk (seed 002, on land): SB3's PPO with the paper's joint-velocity action,
# its policy then walked on every terrain for the policy × terrain table.
defaults:
  - ppo
  - _self_

total_steps: 200000  # env-step budget of the full profile, sized for this machine (the cluster profile: 2M)
eval_every_steps: 20000  # evaluate the deterministic policy every this many env steps
reference: bioswim.tasks.terrain_walk.cross_evaluate  # after learning: the policy walked on every terrain
reference_options:  # passed to the reference comparison (`reference` above)
  roughness_h: [0.0, 0.5, 1.0, 1.5]  # terrains of the table, roughness in units of H (paper: flat, 0.5H, 1H, 1.5H)
  episodes: 3  # terrains (seeds) per roughness; the table gives their mean distance
