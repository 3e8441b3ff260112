# Seed 001, Fig. 10: DroQ (SAC whose critics have dropout 0.05 and layer norm, 20 critic updates per env
# step) on the true state, for Φ = 20° and 30°. The paper: it learns quickly to oscillate the fin
# harmonically and swim. Fig. 10 is one of the paper's robot experiments, so the study runs DroQ in two
# protocols: the paper's simulator's RL episode (400 steps of 20 ms, [x, x', α, α'] observed: REFERENCE.md's
# setting for "SAC at UTD 20 reaches 0.9-0.95 by 3,500 steps") and the robot's (128 steps of 50 ms, φc
# observed too). Each run compares its best evaluated episode with square waves on the same task. One robot
# config serves both protocols, so the simulator's protocol steps the fish exactly at 10 ms, not by the paper's
# backward Euler at 20 ms: fish_learning_integrators runs DroQ in the simulator's episodes under each scheme.
# docs/studies/fish_droq.md: what earlier runs measured, and what holds the simulator's protocol back.
paper: 001_13bf22cc4fc1e7fe.txt
figure: Fig. 10
description: DroQ (UTD 20, dropout critics) reaches the best square wave's speed for Φ = 20° and 30°
runtime: 15-30 minutes a run (3,500 env steps at 2-4 steps/s); 12 runs ≈ 3-5 hours two at a time
robot: fish_ode
task: swim_speed_simulator_rl
algo: droq
evaluate: square_waves
overrides:
  robot.timestep_s: 0.01  # divides both protocols' control steps (the servo and fin are exact for a held command)
sweep:
  algo: [droq]
  task: [swim_speed_robot_rl, swim_speed_simulator_rl]  # the paper's protocol first
  task.amplitude_deg: [20, 30]
columns:
  task: protocol
seeds: [0, 1, 2]  # 3, not 5: a run takes 15-30 minutes (see runtime); t-intervals over 3 seeds
profiles:
  smoke:
    description: 300 env steps at 2 updates per step, one seed, one amplitude, both protocols, a coarse reference
    seeds: [0]
    sweep:
      task.amplitude_deg: [30]
    overrides:
      algo.total_steps: 300
      algo.eval_every_steps: 150
      algo.hyperparameters.gradient_steps: 2
      algo.hyperparameters.learning_starts: 100
      evaluate.frequencies_hz: [0.5, 1.4, 3.0]
  long:
    description: DroQ's own schedule at 5× the budget, long enough for its entropy coefficient to fall (docs/studies/fish_droq.md), the robot's protocol at Φ = 30°, 3 seeds; about 65 minutes a run two at a time
    sweep:
      task: [swim_speed_robot_rl]
      task.amplitude_deg: [30]
    overrides:
      algo.total_steps: 17500
claims:
  - id: learns_to_oscillate
    text: In the robot's episodes DroQ learns a steady stroke, each seed within 50% of the best square-wave frequency
    paper: the agent was able to rapidly learn how to oscillate the fin harmonically and swim in a straight line.
    paper_value: an oscillating fin (the paper gives no frequency or speed for DroQ)
    figure: Fig. 10
    tolerance: {value: 0.5, reason: "the paper gives no number: any steady stroke within a factor 1.5 of the optimum counts as having learned to oscillate"}
    check:
      _target_: bioswim.analysis.claims.near_over_seeds
      metric: frequency_ratio_to_best_square
      target: 1.0
      tolerance: 0.5
      by: [amplitude_deg]
      where: {protocol: swim_speed_robot_rl}
  - id: swims_forward
    text: In the robot's episodes DroQ's learned stroke swims the fish forward against the flow, per Φ
    paper: the agent was able to rapidly learn how to oscillate the fin harmonically and swim in a straight line.
    paper_value: a fish that swims (the paper gives no speed for DroQ)
    figure: Fig. 10
    tolerance: {value: 0.0, reason: "the paper gives no number: a fish that swims makes headway against the 60 mm/s flow (mean speed > 0), where a still or twitching fin drifts back with it"}
    check:
      _target_: bioswim.analysis.claims.mean_over_seeds
      metric: speed_ratio_to_best_square
      op: ">"
      threshold: 0.0
      by: [amplitude_deg]
      where: {protocol: swim_speed_robot_rl}
  - id: speed_ratio_robot_protocol
    kind: bioswim
    text: In the robot's episodes (128 × 50 ms, φc observed) DroQ reaches ≥ 85% of the best square wave's speed, per Φ
    figure: Fig. 10
    check:
      _target_: bioswim.analysis.claims.mean_over_seeds
      metric: speed_ratio_to_best_square
      op: ">="
      threshold: 0.85
      by: [amplitude_deg]
      where: {protocol: swim_speed_robot_rl}
  - id: speed_ratio_simulator_protocol
    kind: bioswim
    text: In the simulator's episodes (400 × 20 ms, true state; the paper ran DroQ on the robot only) DroQ reaches ≥ 85% of the best square wave's speed, per Φ
    figure: Fig. 10
    check:
      _target_: bioswim.analysis.claims.mean_over_seeds
      metric: speed_ratio_to_best_square
      op: ">="
      threshold: 0.85
      by: [amplitude_deg]
      where: {protocol: swim_speed_simulator_rl}
figures:
  - file: learning_curve.png
    title: "Fish, DroQ: evaluation return over training (Fig. 10a)"
    caption: Evaluation return against env steps, mean and 95% bootstrap band over seeds, per protocol and amplitude (Fig. 10a)
    plot: {_target_: bioswim.analysis.plots.learning_curve, by: [protocol, amplitude_deg]}
  - file: best_episode.png
    title: "Fish, DroQ: command and speed in the best episode (Fig. 10b)"
    caption: Command and speed in the best evaluation episode, per protocol and amplitude (Fig. 10b)
    plot: {_target_: bioswim.analysis.plots.episode_trace, by: [protocol, amplitude_deg]}
  - file: learned_vs_square.png
    title: "Fish, DroQ: learned gait against the square-wave sweep (Fig. 12)"
    caption: Learned frequency and speed of each seed over the square-wave sweep of the same task (Fig. 12)
    plot: {_target_: bioswim.analysis.plots.learned_vs_reference, by: [protocol, amplitude_deg]}
tables:
  - _target_: bioswim.analysis.tables.group_means
    title: The learned gait per protocol and amplitude, mean [95% bootstrap interval] over seeds
    metrics: [mean_speed, speed_ratio_to_best_square, dominant_frequency_hz, frequency_ratio_to_best_square, bang_bang_fraction]
    by: [protocol, amplitude_deg]
