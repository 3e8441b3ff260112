# Seed 000, Fig. 8-11: the beaver-like robot paddles a synchronous or an alternate gait in water its paddling
# stirs; D3QN picks one of 10 action loops every 0.25 s to hold its pitch in a band (±6° synchronous, ±1°
# alternate). Each run's policy, the plain gait (the paper's comparison, Fig. 11) and the best constant loop
# (does learning add more than a trim?) swim the same 5 held-out test episodes.
# The paper: without RL the pitch spans [−3°, 16°] (synchronous) and [−1°, 16°] (alternate); with RL it stays
# within ±6° and ±1° after about 30 steps; the alternate gait learns better.
paper: 000_6307eec33eeb28bd.txt
figure: Fig. 8-11
description: D3QN holds the beaver's pitch while it paddles, against the plain gait and the best constant loop
runtime: about 9 minutes (10 runs of 10k env steps, then 5 test episodes of 12 controllers; ≈ 55 s each)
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
      task.stable_after_steps: 6
      algo.total_steps: 300
      algo.eval_every_steps: 150
      algo.hyperparameters.learning_starts: 50
claims:
  - id: stable_after_30_steps
    text: With the learned controller the pitch stays in the band (±6° synchronous, ±1° alternate) from step 30 to step 100 of the test, in at least 90% of those steps, per gait (mean over seeds)
    paper: However, with the reinforcement learning training, it can swim stably after 30 steps and the pitch angle can maintain
    paper_value: stable after 30 steps, within [−6°, 6°] (synchronous) and [−1°, 1°] (alternate)
    figure: Fig. 11
    tolerance: {value: 0.1, reason: "'swim stably' read as in the band in 9 of 10 steps: one noisy reading or a stroke's overshoot is not instability; the paper gives no fraction"}
    check:
      _target_: bioswim.analysis.claims.mean_over_seeds
      metric: in_band_after_fraction
      op: ">="
      threshold: 0.9
      by: [gait]
      where: {controller: learned}
  - id: synchronous_within_6
    text: With the learned controller the synchronous gait's pitch from step 30 on stays within ±6° (its largest excursion, mean over seeds), against the plain gait's [−3°, 16°]
    paper: the pitch angle can maintain $[-6^\circ, 6^\circ]$ and $[-1^\circ, 1^\circ]$
    paper_value: within [−6°, 6°] (synchronous), from [−3°, 16°] without RL
    figure: Fig. 11
    check:
      _target_: bioswim.analysis.claims.mean_over_seeds
      metric: peak_error_after_deg
      op: "<="
      threshold: 6.0
      where: {controller: learned, gait: synchronous}
  - id: alternate_within_1
    text: With the learned controller the alternate gait's pitch from step 30 on stays within ±1° (its largest excursion, mean over seeds), against the plain gait's [−1°, 16°]
    paper: the pitch angle can maintain $[-6^\circ, 6^\circ]$ and $[-1^\circ, 1^\circ]$
    paper_value: within [−1°, 1°] (alternate), from [−1°, 16°] without RL
    figure: Fig. 11
    check:
      _target_: bioswim.analysis.claims.mean_over_seeds
      metric: peak_error_after_deg
      op: "<="
      threshold: 1.0
      where: {controller: learned, gait: alternate}
  - id: alternate_learns_better
    text: After training, the alternate gait holds its band more of the test (steps 30-100) than the synchronous gait holds its own
    paper: However, alternate swimming has a significantly better learning effect due to its alternate swinging mode.
    paper_value: no number ("significantly better")
    figure: Fig. 9-10
    check:
      _target_: bioswim.analysis.claims.greater_than
      metric: in_band_after_fraction
      larger: {gait: alternate}
      smaller: {gait: synchronous}
      where: {controller: learned}
  - id: swims_while_stabilized
    text: With the learned controller the robot still swims forward (mean forward speed > 0), in every run
    paper: the pitch attitude of the beaver-like underwater robot can be stabilized while maintaining a certain swimming speed
    paper_value: no number ("a certain swimming speed")
    figure: Fig. 11
    check:
      _target_: bioswim.analysis.claims.every_run
      metrics: [mean_forward_speed]
      op: ">"
      threshold: 0.0
      by: [gait]
      where: {controller: learned}
  - id: more_than_a_trim
    kind: bioswim
    text: Learning holds the pitch in the band more of the time than the best constant action loop, by more than the interval over seeds, for both gaits
    figure: Fig. 11
    check:
      _target_: bioswim.analysis.claims.greater_than
      metric: in_band_fraction
      larger: {controller: learned}
      smaller: {controller: best_constant}
      by: [gait]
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
    title: "Beaver pitch: D3QN training loss (Fig. 8)"
    caption: Training loss of each D3QN run, smoothed with factor 0.9 (Fig. 8)
    plot: {_target_: bioswim.analysis.plots_learning.loss_curves, factor: 0.9, by: [gait]}
  - file: training_pitch.png
    title: "Beaver pitch: pitch in early, middle and last training episodes (Fig. 9)"
    caption: Pitch against step in an early, a middle and the last training episode, band shaded (Fig. 9)
    plot:
      _target_: bioswim.analysis.plots_learning.training_pitch
      band_deg: {gait=synchronous: 6.0, gait=alternate: 1.0}
      by: [gait]
  - file: rewards.png
    title: "Beaver pitch: training rewards and test returns (Fig. 10)"
    caption: Training episode rewards (lines) and test returns (dots), per seed (Fig. 10)
    plot: {_target_: bioswim.analysis.plots_learning.training_rewards, episode_steps: 100, by: [gait]}
  - file: pitch_test.png
    title: "Beaver pitch: test pitch with and without the learned controller (Fig. 11)"
    caption: Pitch over 100 test steps with the learned controller and with the plain gait, beside the paper's range without RL (hatched) (Fig. 11)
    plot:
      _target_: bioswim.analysis.plots_learning.pitch_with_and_without
      band_deg: {gait=synchronous: 6.0, gait=alternate: 1.0}
      paper_ranges_deg: {gait=synchronous: [-3.0, 16.0], gait=alternate: [-1.0, 16.0]}
      by: [gait]
tables:
  - _target_: bioswim.analysis.tables.group_means
    title: Pitch (deg), in-band fraction (all steps; from step 30), steps to stable and speed (m/s) per gait and controller, each run's mean over its 5 held-out test episodes, then mean [95% bootstrap interval] over seeds; paper without RL [−3°, 16°] synchronous, [−1°, 16°] alternate
    metrics: [pitch_min_deg, pitch_max_deg, in_band_fraction, in_band_after_fraction, steps_to_stable, mean_forward_speed]
    by: [gait, controller]
