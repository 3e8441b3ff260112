# Seed 001, Fig. 6a and 12: PPO on the true state [x, x', α, α'] with φc ∈ [−60°, 60°]. The paper: learning
# converges to bang-bang (square-wave) control at the best frequency. Each run compares its best evaluated
# episode with square waves on the same task (same episode, same measurement).
paper: 001_13bf22cc4fc1e7fe.txt
figure: Fig. 6a, 12
description: PPO on the true state learns bang-bang control at the best square-wave frequency
runtime: about 1 minute a seed at 100k env steps, 5 seeds ≈ 5 minutes
robot: fish_ode
task: swim_speed
algo: ppo
evaluate: square_waves
overrides:
  robot.integrator: backward_euler  # paper: its simulator was "updated using the backward Euler integration scheme"
  task.episode_s: 8.0  # the RL episode of the paper's simulator: 400 steps of 20 ms
  task.transient_s: 4.0  # mean speed and bang-bang fraction over the episode's second half
sweep:
  algo: [ppo]
  task.amplitude_deg: [60]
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
  - id: speed_ratio
    text: The learned gait swims at the best square wave's speed (the optimal policy), within 5%
    paper: Learning from true state converges rapidly to the optimal policy
    paper_value: 1.0 × the best square wave's speed (the optimal policy)
    figure: Fig. 6a, 12
    tolerance: {value: 0.05, reason: "the square wave's speed stays within 5% of its peak over 1.15-1.6 Hz, so speed places the optimum no finer"}
    check: {_target_: bioswim.analysis.claims.mean_over_seeds, metric: speed_ratio_to_best_square, op: ">=", threshold: &speed_threshold 0.95}
  - id: no_gait_beats_square
    text: No learned gait is faster than the best square wave (bang-bang is optimal), within 1%
    paper: Both simulation and experimental validation prove that bang-bang control is optimal.
    paper_value: ≤ 1.0 × the best square wave's speed
    figure: Fig. 12
    tolerance: {value: 0.01, reason: "the reference sweep's frequency grid misses the square wave's true peak by up to 0.3%"}
    check: {_target_: bioswim.analysis.claims.mean_over_seeds, metric: speed_ratio_to_best_square, op: "<=", threshold: 1.01}
  - id: bang_bang
    text: The learned command is a square wave, at ±Φ in ≥ 94% of the steps
    paper: The resulting swimming gait in a square wave control also known as "bang-bang" control
    paper_value: a square wave (at ±Φ in every step)
    figure: Fig. 12
    tolerance: {value: 0.06, reason: "one intermediate command per transition at the optimum's half-period of about 18 steps of 20 ms (17/18)"}
    check: {_target_: bioswim.analysis.claims.mean_over_seeds, metric: bang_bang_fraction, op: ">=", threshold: 0.94}
  - id: best_frequency
    text: Each seed's learned frequency is within 15% of the best square-wave frequency
    paper: We can also confirm that PPO was able to find the optimal frequency, while DrQv2 a near optimal one.
    paper_value: 1.0 × the best square-wave frequency
    figure: Fig. 12
    tolerance: {value: 0.15, reason: "the half-width of the band where the square wave keeps 95% of its peak speed (-18%, +14%)"}
    check: {_target_: bioswim.analysis.claims.near_over_seeds, metric: frequency_ratio_to_best_square, target: 1.0, tolerance: 0.15}
figures:
  - file: learning_curve.png
    title: "Fish, PPO: evaluation return over training (Fig. 6a)"
    caption: Evaluation return against env steps, mean and 95% bootstrap band over seeds (Fig. 6a)
    plot: {_target_: bioswim.analysis.plots.learning_curve}
  - file: best_episode.png
    title: "Fish, PPO: command and speed in the best episode (Fig. 10b, 11)"
    caption: Command and speed in the best evaluation episode of the best seed (Fig. 10b, 11)
    plot: {_target_: bioswim.analysis.plots.episode_trace}
  - file: learned_vs_square.png
    title: "Fish, PPO: learned gait against the square-wave sweep (Fig. 12)"
    caption: Learned frequency and speed of each seed over the square-wave sweep of the same task (Fig. 12)
    plot: {_target_: bioswim.analysis.plots.learned_vs_reference, speed_fraction: *speed_threshold}  # the claim's, drawn
tables:
  - _target_: bioswim.analysis.tables.group_means
    title: The learned gait per amplitude, mean [95% bootstrap interval] over seeds
    metrics: [mean_speed, speed_ratio_to_best_square, dominant_frequency_hz, frequency_ratio_to_best_square, bang_bang_fraction]
    by: [amplitude_deg]
