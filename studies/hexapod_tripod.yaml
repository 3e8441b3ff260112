# Seed 002, on land, bioswim's own baseline: a scripted tripod gait (no learning) walks every terrain of Table 1
# for the table's number of steps, 5 terrain seeds each. Blind to the ground, it can only walk less as the relief
# under it grows: a check that the terrains' labels order their difficulty, beside the learned policies of
# hexapod_terrain (whose table it shares terrains and walk length with).
paper: 002_c1c7387fa6a9a991.txt
figure: Table 1
description: a scripted tripod gait walked on the four terrains of Table 1, a bioswim baseline
runtime: about 20 s (20 walks of 1000 steps)
robot: hexapod
task: terrain_walk
algo: tripod_gait
evaluate: terrains
summary_rows: cross_eval
overrides:
  evaluate.episodes: 5  # terrain seeds per roughness; chosen: the interval over them decides each step
seeds: [0]
deterministic: the gait is scripted, the reset has no randomness and every terrain is seeded, so each seed walks alike
profiles:
  smoke:
    description: 2 terrains, 2 terrain seeds, 200-step walks
    overrides:
      task.episode_steps: 200
      evaluate.episodes: 2
      evaluate.roughness_h: [0.0, 1.5]
claims:
  - id: falls_with_roughness
    kind: bioswim
    text: The tripod gait walks less at every step of roughness (flat > 0.5H > 1H > 1.5H), over terrain seeds
    figure: Table 1
    check:
      _target_: bioswim.analysis.claims_sweeps.falls_along
      value: distance_m
      over: eval_roughness_h
figures:
  - file: tripod_distance.png
    title: "Hexapod on land: the scripted tripod gait's distance per terrain"
    caption: The tripod gait's distance (m) on each terrain, mean over terrain seeds
    plot:
      _target_: bioswim.analysis.plots.metric_vs_sweep
      x: eval_roughness_h
      y: distance_m
      hue: seed
      xlabel: terrain roughness (× H)
tables:
  - _target_: bioswim.analysis.tables.cross_table
    value: distance_m
    trained: train_roughness_h
    evaluated: eval_roughness_h
    title: "The scripted tripod gait's distance (m) per terrain roughness (× H), mean over terrain seeds"
