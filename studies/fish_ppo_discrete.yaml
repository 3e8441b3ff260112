# Seed 001, Fig. 11 and 12: PPO choosing among φc ∈ {−40°, 0, 40°}, in the RL episode of the paper's simulator
# (400 steps of 20 ms). The paper ran it on its robot (fish_ppo_robot: the robot's 50-ms protocol). The paper:
# PPO finds the square wave near the best frequency, limited by the coarse sampling interval. Each run
# compares its best evaluated episode with square waves on the same task (same episode, same measurement).
paper: 001_13bf22cc4fc1e7fe.txt
figure: Fig. 11, 12
description: Discrete PPO (φc ∈ {−Φ, 0, Φ}, Φ = 40°) in the simulator's episodes finds the square wave near the best frequency
runtime: about 1 minute a seed at 100k env steps, 5 seeds ≈ 5 minutes
robot: fish_ode
task: swim_speed_discrete
algo: ppo_discrete
evaluate: square_waves
overrides:
  robot.integrator: backward_euler  # paper: its simulator was "updated using the backward Euler integration scheme"
  task.episode_s: 8.0  # the RL episode of the paper's simulator: 400 steps of 20 ms
  task.transient_s: 4.0  # mean speed and bang-bang fraction over the episode's second half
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
      evaluate.frequencies_hz: [0.5, 1.4, 3.0]
claims:
  - id: bang_bang
    text: The learned command is a square wave, at ±Φ in ≥ 94% of the steps
    paper: The inference results are shown in fig. 11, where PPO was successful to find square wave policy.
    paper_value: a square wave (never the 0 command)
    figure: Fig. 11
    tolerance: {value: 0.06, reason: "one 0 command per transition at the optimum's half-period of about 16 steps of 20 ms (15/16)"}
    check: {_target_: bioswim.analysis.claims.mean_over_seeds, metric: bang_bang_fraction, op: ">=", threshold: 0.94}
  - id: best_frequency
    text: Each seed's learned frequency is within 15% of the best square-wave frequency
    paper: RL is able to find near optimal frequency that is limited by the coarse granularity of the sampling interval.
    paper_value: near the optimum (2.74 Hz on the robot, 50-ms steps)
    figure: Fig. 11, 12
    tolerance: {value: 0.15, reason: "the half-width of the band where the square wave keeps 95% of its peak speed; 20-ms steps quantize it by under 7%"}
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
    title: "Fish, PPO with discrete actions: evaluation return over training"
    caption: Evaluation return against env steps, mean and 95% bootstrap band over seeds
    plot: {_target_: bioswim.analysis.plots.learning_curve}
  - file: best_episode.png
    title: "Fish, PPO with discrete actions: command and speed in the best episode (Fig. 10b, 11)"
    caption: Command and speed in the best evaluation episode of the best seed (Fig. 10b, 11)
    plot: {_target_: bioswim.analysis.plots.episode_trace}
  - file: learned_vs_square.png
    title: "Fish, PPO with discrete actions: learned gait against the square-wave sweep (Fig. 12)"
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
