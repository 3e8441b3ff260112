# Seed 001, Fig. 11 and 12: PPO choosing among φc ∈ {−40°, 0, 40°}. The paper: PPO finds the square wave
# near the best frequency, limited by the coarse sampling interval. Each run compares its best evaluated
# episode with square waves on the same task (same episode, same measurement).
# Full profile on this machine (2 cores): about 1 minute a seed at 100k env steps, 3 seeds ≈ 3 minutes.
paper: 001_13bf22cc4fc1e7fe.txt
figure: Fig. 11, 12
description: Discrete PPO (φc ∈ {−Φ, 0, Φ}, Φ = 40°) finds the square wave near the best frequency
robot: fish_ode
task: swim_speed_discrete
algo: ppo_discrete
overrides:
  task.episode_s: 8.0  # the RL episode of the paper's simulator: 400 steps of 20 ms
  task.transient_s: 4.0  # mean speed and bang-bang fraction over the episode's second half
sweep:
  algo: [ppo_discrete]
  task.amplitude_deg: [40]
seeds: [0, 1, 2]
profiles:
  smoke:
    description: 4k env steps, one seed, a coarse square-wave reference
    seeds: [0]
    overrides:
      algo.total_steps: 4096
      algo.eval_every_steps: 2048
      algo.hyperparameters.n_steps: 1024
      algo.reference_options.frequencies_hz: [0.5, 1.4, 3.0]
claims:
  - id: bang_bang
    text: The policy uses ±Φ for at least 80% of the steps (mean over seeds)
    figure: Fig. 11
    check: {_target_: bioswim.analysis.claims.seed_mean_at_least, metric: bang_bang_fraction, threshold: 0.8}
  - id: best_frequency
    text: The learned frequency is within 25% of the best square-wave frequency (mean over seeds)
    figure: Fig. 12
    check: {_target_: bioswim.analysis.claims.seed_mean_near_one, metric: frequency_ratio_to_best_square, tolerance: 0.25}
figures:
  - file: learning_curve.png
    caption: Evaluation return against env steps, mean and 95% bootstrap band over seeds
    plot: {_target_: bioswim.analysis.plots.learning_curve}
  - file: best_episode.png
    caption: Command and speed in the best evaluation episode of the best seed (Fig. 10b, 11)
    plot: {_target_: bioswim.analysis.plots.episode_trace}
  - file: learned_vs_square.png
    caption: Learned frequency and speed of each seed over the square-wave sweep of the same task (Fig. 12)
    plot: {_target_: bioswim.analysis.plots.learned_vs_reference}
tables:
  - _target_: bioswim.analysis.tables.group_means
    title: The learned gait per amplitude, mean [95% bootstrap interval] over seeds
    metrics: [mean_speed, speed_ratio_to_best_square, dominant_frequency_hz, frequency_ratio_to_best_square, bang_bang_fraction]
    by: [amplitude_deg]
