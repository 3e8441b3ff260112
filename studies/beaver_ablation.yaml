# Seed 000's algorithm taken apart on the alternate gait: plain DQN, double only, dueling only and D3QN, each
# 5 seeds, each run tested on the same 5 held-out episodes. Which idea matters for holding the pitch within ±1°?
paper: 000_6307eec33eeb28bd.txt
figure: Fig. 9-11
description: DQN, double DQN, dueling DQN and D3QN holding the alternate gait's pitch
runtime: about 17 minutes (20 runs of 10k env steps and 5 test episodes each; ≈ 50 s each)
robot: beaver
task: pitch_hold_alternate
algo: d3qn
evaluate: plain_gait
sweep:
  algo.hyperparameters.double: [false, true]
  algo.policy_kwargs.dueling: [false, true]
seeds: [0, 1, 2, 3, 4]  # 5 seeds: a bootstrap interval over them
profiles:
  smoke:
    description: 300 training steps, 20-step episodes, one seed
    seeds: [0]
    overrides:
      task.episode_steps: 20
      algo.total_steps: 300
      algo.eval_every_steps: 150
      algo.hyperparameters.learning_starts: 50
claims:
  - id: d3qn_at_least_dqn
    kind: bioswim
    text: D3QN (double + dueling) holds the pitch in the band on the held-out test episodes at least as well as plain DQN, on the interval of the difference over 5 seeds each (the paper compares no variants)
    figure: Fig. 11
    check:
      _target_: bioswim.analysis.claims.greater_than
      metric: in_band_fraction
      larger: {double: true, dueling: true}
      smaller: {double: false, dueling: false}
      or_equal: true
figures:
  - file: in_band_by_variant.png
    title: "Beaver pitch: time in the band per ablation variant"
    caption: In-band fraction of the test episode per variant, each seed a dot and the mean a bar
    plot: {_target_: bioswim.analysis.plots.metric_by_variant, metric: in_band_fraction, variant: [double, dueling]}
  - file: loss.png
    title: "Beaver pitch: D3QN training loss per ablation variant"
    caption: Training loss of each run, smoothed with factor 0.9, per variant
    plot: {_target_: bioswim.analysis.plots_learning.loss_curves, factor: 0.9, by: [double, dueling]}
tables:
  - _target_: bioswim.analysis.tables.group_means
    title: Per variant, mean [95% bootstrap interval] over seeds
    metrics: [in_band_fraction, pitch_min_deg, pitch_max_deg, steps_to_stable, mean_forward_speed]
    by: [double, dueling]
