# Seed 001, Fig. 6a and 12: PPO on the true state [x, x', α, α'] with φc ∈ [−60°, 60°]. The paper: learning
# converges to bang-bang (square-wave) control at the best frequency. Each run compares its best evaluated
# episode with square waves on the same task (same episode, same measurement).
# Full profile on this machine (2 cores): about 1 minute a seed at 100k env steps, 3 seeds ≈ 3 minutes.
paper: 001_13bf22cc4fc1e7fe.txt
figure: Fig. 6a, 12
description: PPO on the true state learns bang-bang control at the best square-wave frequency
robot: fish_ode
task: swim_speed
algo: ppo
overrides:
  task.episode_s: 8.0  # the RL episode of the paper's simulator: 400 steps of 20 ms
  task.transient_s: 4.0  # mean speed and bang-bang fraction over the episode's second half
sweep:
  algo: [ppo]
  task.amplitude_deg: [60]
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
  - id: speed_ratio
    text: The learned gait swims at ≥ 90% of the best square wave's speed (mean over seeds)
    figure: Fig. 6a, 12
    check: {_target_: bioswim.analysis.claims.seed_mean_at_least, metric: speed_ratio_to_best_square, threshold: 0.9}
  - id: bang_bang
    text: The learned command sits at ±Φ at least 75% of the time (mean over seeds)
    figure: Fig. 12
    check: {_target_: bioswim.analysis.claims.seed_mean_at_least, metric: bang_bang_fraction, threshold: 0.75}
  - id: best_frequency
    text: The learned frequency is within 25% of the best square-wave frequency (mean over seeds)
    figure: Fig. 12
    check: {_target_: bioswim.analysis.claims.seed_mean_near_one, metric: frequency_ratio_to_best_square, tolerance: 0.25}
figures:
  - file: learning_curve.png
    caption: Evaluation return against env steps, mean and 95% bootstrap band over seeds (Fig. 6a)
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
