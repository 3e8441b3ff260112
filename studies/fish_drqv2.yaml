# Seed 001, Fig. 5 (red circle) and 6b: DrQ-v2 from pixels, the simulator's top view (Fig. 4) at 84 × 84,
# 3 stacked frames. The paper: it learns near the optimum. `full` is the paper's network, sized for a GPU;
# `profile=cpu` is the reduced encoder of algo=drqv2_cpu. docs/studies/fish_drqv2.md: what earlier runs measured.
paper: 001_13bf22cc4fc1e7fe.txt
figure: Fig. 5, 6b
description: DrQ-v2 from pixels of the simulator's drawing swims near the best square wave
runtime: "days a run (the paper's network, for a GPU); the cpu profile 63-68 minutes a seed alone on a core, about 4 hours with two runs to a core"
robot: fish_ode
task: swim_speed
algo: drqv2
evaluate: square_waves
overrides:
  robot.integrator: backward_euler  # paper: its simulator was "updated using the backward Euler integration scheme"
  task.observation: pixels  # the simulator's top view, drawn with numpy
  task.episode_s: 8.0  # the RL episode of the paper's simulator: 400 steps of 20 ms
  task.transient_s: 4.0  # mean speed and bang-bang fraction over the episode's second half
sweep:
  algo: [drqv2]
  task.amplitude_deg: [60]
seeds: [0, 1, 2]  # 3, not 5: a cpu run takes an hour (see runtime); t-intervals over 3 seeds
profiles:
  cpu:
    description: the reduced encoder sized for a 2-core CPU (algo=drqv2_cpu)
    sweep:
      algo: [drqv2_cpu]
  smoke:
    description: 32 × 32 pixels, 300 env steps, a tiny network, one seed
    seeds: [0]
    sweep:
      algo: [drqv2_cpu]
    overrides:
      task.pixels: 32
      algo.total_steps: 300
      algo.eval_every_steps: 150
      algo.hyperparameters.learning_starts: 100
      algo.hyperparameters.batch_size: 16
      algo.hyperparameters.buffer_size: 1000
      algo.policy_kwargs.channels: 8
      algo.policy_kwargs.hidden_dim: 32
      evaluate.frequencies_hz: [0.5, 1.4, 3.0]
claims:
  - id: speed_ratio
    text: DrQ-v2 from pixels swims near the best square wave's speed, within 10%
    paper: We can also confirm that PPO was able to find the optimal frequency, while DrQv2 a near optimal one.
    paper_value: near 1.0 × the best square wave's speed (a "near optimal" frequency)
    figure: Fig. 5, 6b
    tolerance: {value: 0.1, reason: "a near-optimal frequency: within the band where the square wave keeps 90% of its peak speed"}
    check: {_target_: bioswim.analysis.claims.mean_over_seeds, metric: speed_ratio_to_best_square, op: ">=", threshold: &speed_threshold 0.9}
  - id: best_frequency
    text: Each seed's learned frequency is within 20% of the best square-wave frequency
    paper: We can also confirm that PPO was able to find the optimal frequency, while DrQv2 a near optimal one.
    paper_value: near 1.0 × the best square-wave frequency
    figure: Fig. 5, 6b
    tolerance: {value: 0.2, reason: "the half-width of the band where the square wave keeps 90% of its peak speed (1.1-1.7 Hz at Φ = 60°)"}
    check: {_target_: bioswim.analysis.claims.near_over_seeds, metric: frequency_ratio_to_best_square, target: 1.0, tolerance: 0.2}
figures:
  - file: learning_curve.png
    title: "Fish, DrQ-v2 from pixels: evaluation return over training (Fig. 6b)"
    caption: Evaluation return against env steps, mean and 95% bootstrap band over seeds (Fig. 6b)
    plot: {_target_: bioswim.analysis.plots.learning_curve, by: [algo]}
  - file: best_episode.png
    title: "Fish, DrQ-v2 from pixels: command and speed in the best episode"
    caption: Command and speed in the best evaluation episode of the best seed
    plot: {_target_: bioswim.analysis.plots.episode_trace, by: [algo]}
  - file: learned_vs_square.png
    title: "Fish, DrQ-v2 from pixels: learned gait against the square-wave sweep (Fig. 5)"
    caption: Learned frequency and speed of each seed over the square-wave sweep of the same task (Fig. 5)
    plot: {_target_: bioswim.analysis.plots.learned_vs_reference, by: [algo], speed_fraction: *speed_threshold}  # the claim's
tables:
  - _target_: bioswim.analysis.tables.group_means
    title: The learned gait per amplitude, mean [95% bootstrap interval] over seeds
    metrics: [mean_speed, speed_ratio_to_best_square, dominant_frequency_hz, frequency_ratio_to_best_square, bang_bang_fraction]
    by: [amplitude_deg]
