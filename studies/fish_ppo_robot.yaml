# Seed 001, Fig. 11 and 12 in the protocol of the paper's robot experiment: PPO choosing among φc ∈ {−40°, 0,
# 40°} for the paper's 120,000 env steps of 50 ms, in episodes of 128 steps, φc observed beside the state. The
# paper's fish model (its fitted eq. 2-5) stands in for the robot. fish_ppo_discrete is the same learner in the
# simulator's episodes. The paper: PPO finds the square wave near the best frequency, limited by the coarse
# sampling interval. Each run compares its best evaluated episode with square waves on the same task.
paper: 001_13bf22cc4fc1e7fe.txt
figure: Fig. 11, 12
description: Discrete PPO (φc ∈ {−Φ, 0, Φ}, Φ = 40°) in the robot's 128 × 50 ms episodes finds the square wave near the best frequency
runtime: about 4 minutes a seed at 120k env steps, 5 seeds ≈ 20 minutes
robot: fish_ode
task: swim_speed_discrete_robot_rl
algo: ppo_discrete
evaluate: square_waves
overrides:
  robot.timestep_s: 0.01  # chosen: divides the robot's 50-ms step (the servo and fin are exact for a held command)
  algo.total_steps: 120000  # paper: "after 120000 time steps with sampling time of 50 ms" (Fig. 11)
  evaluate.frequencies_hz: [0.5, 0.75, 1.0, 1.25, 1.5, 1.67, 1.75, 2.0, 2.25, 2.5, 3.0, 3.33, 4.0, 5.0]  # chosen: 0.5-5 Hz, among them every square wave 50-ms steps draw exactly (10/k Hz: 5, 3.33, 2.5, 2, 1.67, 1.25, 1)
sweep:
  algo: [ppo_discrete]
  task.amplitude_deg: [40]
seeds: [0, 1, 2, 3, 4]  # 5 seeds: a bootstrap interval over them
profiles:
  smoke:
    description: 4k env steps, one seed, a coarse square-wave reference
    seeds: [0]
    overrides:
      algo.total_steps: 4096
      algo.eval_every_steps: 2048
      algo.hyperparameters.n_steps: 1024
      evaluate.frequencies_hz: [0.5, 1.67, 3.33]
claims:
  - id: bang_bang
    text: The learned command is a square wave, at ±Φ in ≥ 83% of the steps
    paper: The inference results are shown in fig. 11, where PPO was successful to find square wave policy.
    paper_value: a square wave (never the 0 command)
    figure: Fig. 11
    tolerance: {value: 0.17, reason: "one 0 command per transition at the optimum's half-period of about 6 steps of 50 ms (5/6)"}
    check: {_target_: bioswim.analysis.claims.mean_over_seeds, metric: bang_bang_fraction, op: ">=", threshold: 0.83}
  - id: best_frequency
    text: Each seed's learned frequency is within 15% of the best square-wave frequency
    paper: RL is able to find near optimal frequency that is limited by the coarse granularity of the sampling interval.
    paper_value: near the optimum (2.74 Hz on the robot, 50-ms steps)
    figure: Fig. 11, 12
    tolerance: {value: 0.15, reason: "the half-width of the band where the square wave keeps 95% of its peak speed in these episodes (fish_robot_sweep: about 1.5-2 Hz around 1.75 Hz)"}
    check: {_target_: bioswim.analysis.claims.near_over_seeds, metric: frequency_ratio_to_best_square, target: 1.0, tolerance: 0.15}
  - id: speed_ratio
    text: The learned gait swims near the best square wave's speed, within 5%
    paper: RL is able to find near optimal frequency
    paper_value: near 1.0 × the best square wave's speed
    figure: Fig. 11, 12
    tolerance: {value: 0.05, reason: "the square wave keeps 95% of its peak speed across the frequencies the paper's 'near optimal' allows"}
    check: {_target_: bioswim.analysis.claims.mean_over_seeds, metric: speed_ratio_to_best_square, op: ">=", threshold: &speed_threshold 0.95}
figures:
  - file: learning_curve.png
    title: "Fish in the robot's episodes, PPO with discrete actions: evaluation return over training"
    caption: Evaluation return against env steps, mean and 95% bootstrap band over seeds
    plot: {_target_: bioswim.analysis.plots.learning_curve}
  - file: best_episode.png
    title: "Fish in the robot's episodes, PPO with discrete actions: command and speed in the best episode (Fig. 11)"
    caption: Command and speed in the best evaluation episode of the best seed (Fig. 11)
    plot: {_target_: bioswim.analysis.plots.episode_trace}
  - file: learned_vs_square.png
    title: "Fish in the robot's episodes, PPO with discrete actions: learned gait against the square-wave sweep (Fig. 12)"
    caption: Learned frequency and speed of each seed over the square-wave sweep of the same task (Fig. 12)
    plot:
      _target_: bioswim.analysis.plots.learned_vs_reference
      speed_fraction: *speed_threshold  # the speed_ratio claim's threshold, drawn
      paper_frequency_hz: 2.74  # paper: the frequency PPO found on the robot (Fig. 12)
      paper_note: paper (the robot, 50-ms steps)
tables:
  - _target_: bioswim.analysis.tables.group_means
    title: The learned gait per amplitude, mean [95% bootstrap interval] over seeds
    metrics: [mean_speed, speed_ratio_to_best_square, dominant_frequency_hz, frequency_ratio_to_best_square, bang_bang_fraction]
    by: [amplitude_deg]
