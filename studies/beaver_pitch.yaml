# Seed 000, Fig. 8-11: the beaver-like robot paddles a synchronous or an alternate gait; D3QN picks one of 10
# action loops every 0.25 s to hold its pitch in a band (±6° synchronous, ±1° alternate). Baselines: the plain
# gait (the paper's comparison, Fig. 11) and the best constant loop (does learning add more than a trim?).
# The paper: without RL the pitch spans [−3°, 16°] (synchronous) and [−1°, 16°] (alternate); with RL it stays
# within ±6° and ±1° after about 30 steps; the alternate gait learns better.
paper: 000_6307eec33eeb28bd.txt
figure: Fig. 8-11
description: D3QN holds the beaver's pitch while it paddles, against the plain gait and the best constant loop
runtime: about 5 minutes (10 runs of 10k env steps, ≈ 30 s each)
robot: beaver
task: pitch_hold_sync
algo: d3qn
evaluate: gait_and_trim
# each run learns, then tests its policy, the plain gait and every constant loop on the same task: its
# `controllers` table gives one summary row per controller (gait_only, best_constant, learned)
summary_rows: controllers
sweep:
  task: [pitch_hold_sync, pitch_hold_alternate]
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
  - id: stays_in_band
    text: With the learned controller the pitch stays in the band (±6° synchronous, ±1° alternate) from step 30 of the 100 test steps on, in every run
    paper: it can swim stably after 30 steps and the pitch angle can maintain
    paper_value: stable after 30 steps, within [−6°, 6°] (synchronous) and [−1°, 1°] (alternate)
    figure: Fig. 11
    check:
      _target_: bioswim.analysis.claims.every_run
      metrics: [steps_to_stable]
      op: "<="
      threshold: 30
      by: [gait]
      where: {controller: learned}
  - id: alternate_learns_better
    text: The alternate gait settles into its band sooner than the synchronous gait does into its own (fewer steps to stable)
    paper: However, alternate swimming has a significantly better learning effect due to its alternate swinging mode.
    paper_value: no number ("significantly better")
    figure: Fig. 9-10
    check:
      _target_: bioswim.analysis.claims.greater_than
      metric: steps_to_stable
      larger: {gait: synchronous}
      smaller: {gait: alternate}
      where: {controller: learned}
  - id: swims_while_stabilized
    text: With the learned controller the robot still swims forward (mean forward speed > 0), in every run
    paper: can be stabilized while maintaining a certain swimming speed
    paper_value: no number ("a certain swimming speed")
    figure: Fig. 11
    check:
      _target_: bioswim.analysis.claims.every_run
      metrics: [mean_forward_speed]
      op: ">"
      threshold: 0.0
      by: [gait]
      where: {controller: learned}
  - id: range_halved
    kind: bioswim
    text: With the learned controller the pitch range is at most half the plain gait's, for both gaits
    figure: Fig. 11
    check:
      _target_: bioswim.analysis.claims.ratio_between
      metric: pitch_range_deg
      numerator: {controller: learned}
      denominator: {controller: gait_only}
      by: [gait]
      op: "<="
      threshold: 0.5
  - id: speed_kept
    kind: bioswim
    text: The learned controller keeps ≥ 70% of the plain gait's forward speed, for both gaits
    figure: Fig. 11
    check:
      _target_: bioswim.analysis.claims.ratio_between
      metric: mean_forward_speed
      numerator: {controller: learned}
      denominator: {controller: gait_only}
      by: [gait]
      op: ">="
      threshold: 0.7
  - id: more_than_a_trim
    kind: bioswim
    text: Learning holds the pitch in the band more of the time than the best constant action loop, for both gaits
    figure: Fig. 11
    check:
      _target_: bioswim.analysis.claims.greater_than
      metric: in_band_fraction
      larger: {controller: learned}
      smaller: {controller: best_constant}
      by: [gait]
values:
  - id: plain_gait_pitch_range
    text: The plain gait's pitch over the 100 test steps, lowest and highest (deg), per gait
    paper: The pitch attitude change of the robot without reinforcement learning can reach to
    paper_value: "[−3°, 16°] synchronous, [−1°, 16°] alternate"
    figure: Fig. 11
    measure:
      _target_: bioswim.analysis.values.range_of
      low: pitch_min_deg
      high: pitch_max_deg
      by: [gait]
      where: {controller: gait_only}
figures:
  - file: loss.png
    caption: Training loss of each D3QN run, smoothed with factor 0.9 (Fig. 8)
    plot: {_target_: bioswim.analysis.plots.loss_curves, factor: 0.9, by: [gait]}
  - file: training_pitch.png
    caption: Pitch against step in an early, a middle and the last training episode, band shaded (Fig. 9)
    plot:
      _target_: bioswim.analysis.plots.training_pitch
      band_deg: {gait=synchronous: 6.0, gait=alternate: 1.0}
      by: [gait]
  - file: rewards.png
    caption: Training episode rewards (lines) and test returns (dots), per seed (Fig. 10)
    plot: {_target_: bioswim.analysis.plots.training_rewards, episode_steps: 100, by: [gait]}
  - file: pitch_test.png
    caption: Pitch over 100 test steps with the learned controller and with the plain gait (Fig. 11)
    plot:
      _target_: bioswim.analysis.plots.pitch_with_and_without
      band_deg: {gait=synchronous: 6.0, gait=alternate: 1.0}
      by: [gait]
tables:
  - _target_: bioswim.analysis.tables.group_means
    title: Pitch (deg), in-band fraction, steps to stable and speed (m/s) per gait and controller, mean [95% bootstrap interval] over seeds; paper without RL [−3°, 16°] synchronous, [−1°, 16°] alternate
    metrics: [pitch_min_deg, pitch_max_deg, in_band_fraction, steps_to_stable, mean_forward_speed]
    by: [gait, controller]
