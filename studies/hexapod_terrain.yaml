# Seed 002, on land: PPO learns a hexapod gait on each of four height-field terrains (flat, 0.5H, 1H, 1.5H
# rugged, H the standing height); each learned policy then walks every terrain for the same number of steps
# (3 terrain seeds each). The paper's table: each policy is best on its own terrain, and rugged-trained
# policies stay competent on flatter ground. Hydra has no job dependencies, so each training run walks its
# policy on all terrains (its cross_eval table) and the study pivots the rows.
paper: 002_c1c7387fa6a9a991.txt
figure: Table 1
description: PPO gaits on four terrains and the policy × terrain distance table
runtime: 12 runs of 1M env steps, one at a time (each steps 16 envs in 2 threads), 5-10 minutes a run here (about 1.5 hours)
robot: hexapod
task: terrain_walk
algo: ppo_hexapod
evaluate: terrains
summary_rows: cross_eval
overrides:
  algo.total_steps: 1000000  # chosen: the paper gives no budget; what 12 runs allow in 3 hours here
  algo.eval_every_steps: 50000  # evaluate the deterministic policy every this many env steps
sweep:
  robot: [hexapod, hexapod_rugged_0_5h, hexapod_rugged_1h, hexapod_rugged_1_5h]
seeds: [0, 1, 2]  # 3 training seeds a terrain (a t-interval over them): what 3 hours here allow; cluster: 5
profiles:
  smoke:
    description: 2 terrains, 1024 training steps on 2 envs, 50-step walks, one terrain seed
    sweep:
      robot: [hexapod, hexapod_rugged_1_5h]
    overrides:
      task.episode_steps: 50
      algo.total_steps: 1024
      algo.eval_every_steps: 512
      algo.n_envs: 2
      algo.hyperparameters.n_steps: 256
      algo.hyperparameters.batch_size: 256
      evaluate.episodes: 1
  cluster:
    description: the paper-scale budget (2M env steps a terrain, 5 seeds) for a Slurm or Ray launcher
    seeds: [0, 1, 2, 3, 4]
    overrides:
      algo.total_steps: 2000000
      algo.eval_every_steps: 100000
claims:
  - id: own_terrain_best
    text: On each terrain the policy trained on it walks the furthest (the table's diagonal)
    paper: clearly showing the specialization of each policy
    paper_value: the diagonal 6.75, 6.36, 5.77, 5.13 m, each its row's best by 3.3-6.6%
    figure: Table 1
    check:
      _target_: bioswim.analysis.claims_sweeps.best_on_own_condition
      value: distance_m
      trained: train_roughness_h
      evaluated: eval_roughness_h
  - id: downward_compatible
    text: On flat ground every rugged-trained policy covers ≥ 90% of the flat-trained policy's distance
    paper: performed competently, though not optimally, on flatter ground
    paper_value: on flat ground 0.96 (π_0.5H), 0.90 (π_1H), 0.93 (π_1.5H) × π_flat's 6.75 m
    figure: Table 1
    check:
      _target_: bioswim.analysis.claims_sweeps.downward_compatible
      value: distance_m
      trained: train_roughness_h
      evaluated: eval_roughness_h
      fraction: 0.90  # the table's smallest ratio on flat ground, no tolerance
figures:
  - file: cross_eval.png
    title: "Hexapod on land: distance of each policy on each terrain (Table 1)"
    caption: Mean distance (m) of each policy (columns, trained on roughness × H) on each terrain (rows)
    plot:
      _target_: bioswim.analysis.plots.cross_heatmap
      value: distance_m
      trained: train_roughness_h
      evaluated: eval_roughness_h
      xlabel: policy trained on roughness (× H)
      ylabel: terrain roughness (× H)
      paper: &paper_table  # the paper's table by terrain walked (× H), then by the policy's terrain (× H)
        0.0: {0.0: 6.75, 0.5: 6.48, 1.0: 6.07, 1.5: 6.26}
        0.5: {0.0: 5.79, 0.5: 6.36, 1.0: 5.98, 1.5: 5.61}
        1.0: {0.0: 5.09, 0.5: 5.16, 1.0: 5.77, 1.5: 5.39}
        1.5: {0.0: 4.82, 0.5: 4.96, 1.0: 4.92, 1.5: 5.13}
  - file: learning_curve.png
    title: "Hexapod on land: evaluation return over training per terrain"
    caption: Evaluation return against env steps, per training terrain
    plot: {_target_: bioswim.analysis.plots.learning_curve, by: [train_roughness_h]}
tables:
  - _target_: bioswim.analysis.tables.cross_table_with_paper
    title: Mean distance (m) ± std over the cell's walks (training seeds × terrain seeds), rows the terrain walked, columns the policy's terrain, the paper's value beside each
    value: distance_m
    trained: train_roughness_h
    evaluated: eval_roughness_h
    paper: *paper_table  # the figure's
