# Seed 001, Fig. 10: DroQ (SAC whose critics have dropout 0.05 and layer norm, 20 critic updates per env
# step) on the true state, for Φ = 20° and 30°. The paper: it learns quickly to oscillate the fin
# harmonically and swim. Fig. 10 is one of the paper's robot experiments, so the study runs DroQ in two
# protocols: the paper's simulator's RL episode (400 steps of 20 ms, [x, x', α, α'] observed: REFERENCE.md's
# setting for "SAC at UTD 20 reaches 0.9-0.95 by 3,500 steps") and the robot's (128 steps of 50 ms, φc
# observed too). Each run compares its best evaluated episode with square waves on the same task.
# Measured, 3,500 env steps, 3 seeds (mean [95% bootstrap interval] of the speed ratio to the best square
# wave): simulator protocol 0.056 [0.046, 0.067] at Φ = 20°, 0.069 [0.045, 0.101] at Φ = 30°, no steady
# oscillation learned (SB3's own SAC at UTD 20: 0.39 at Φ = 60°, still rising); robot protocol
# 0.72 [0.72, 0.73] at Φ = 20°, 0.80 [0.76, 0.83] at Φ = 30°, at 1.71-1.79 Hz (best square wave: 1.8, 1.6 Hz).
# The learned gait is harmonic (the command peaks at 0.84-0.92 Φ), and on these tasks the best sine wave
# reaches only 0.65 and 0.72 of the square wave's speed. The budget limits it: with algo.total_steps=7000
# (seeds 0-1, robot protocol; their first 3,500 steps identical to the study's runs) 0.82, 0.80 at Φ = 20°
# and 0.89, 0.86 at Φ = 30°, the return rising ever more slowly (45-50 minutes a run).
# What holds the simulator protocol back (probes, Φ = 30°, seed 0, 3,500 env steps, one change each):
#   400 × 20 ms, state (the study's run)                      0.10 at 0.08 Hz
#   ... reward the speed over one step, not 1 s               0.11  task.reward_window_s=0.02
#   ... φc observed too                                       0.10  task.observation=state_command
#   160 × 50 ms (the same 8 s), state                         0.26  task.control_dt_s=0.05
#   the robot protocol (128 × 50 ms) without φc observed      0.26  task=swim_speed_robot_rl task.observation=state
#   the robot protocol (128 × 50 ms, φc observed)             0.83  (the study's run)
# So (one seed each) DroQ learns the oscillation within this budget only with 50-ms commands and φc
# observed; at 20 ms neither the reward's window nor observing φc helps. A 20-ms command moves the servo
# ≤ 6.6° (16.6° in 50 ms), so one action changes the return little: consistent with Q-learning's action
# gap shrinking with the control step (Tallec, Blier and Ollivier, ICML 2019).
# Full profile on this machine (2 cores): 15-30 minutes a run (3,500 env steps at 2-4 steps/s, depending
# on what shares the CPU), 2 protocols × 2 amplitudes × 3 seeds = 12 runs ≈ 3-5 hours with two at a time.
paper: 001_13bf22cc4fc1e7fe.txt
figure: Fig. 10
description: DroQ (UTD 20, dropout critics) reaches the best square wave's speed for Φ = 20° and 30°
robot: fish_ode
task: swim_speed_simulator_rl
algo: droq
overrides:
  robot.timestep_s: 0.01  # divides both protocols' control steps (the servo and fin are exact for a held command)
sweep:
  algo: [droq]
  task: [swim_speed_robot_rl, swim_speed_simulator_rl]  # the paper's protocol first
  task.amplitude_deg: [20, 30]
columns:
  task: protocol
seeds: [0, 1, 2]  # 3, not 5: a run takes 15-30 minutes here (t-intervals over 3 seeds)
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
      algo.reference_options.frequencies_hz: [0.5, 1.4, 3.0]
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
    caption: Evaluation return against env steps, mean and 95% bootstrap band over seeds, per protocol and amplitude (Fig. 10a)
    plot: {_target_: bioswim.analysis.plots.learning_curve, by: [protocol, amplitude_deg]}
  - file: best_episode.png
    caption: Command and speed in the best evaluation episode, per protocol and amplitude (Fig. 10b)
    plot: {_target_: bioswim.analysis.plots.episode_trace, by: [protocol, amplitude_deg]}
  - file: learned_vs_square.png
    caption: Learned frequency and speed of each seed over the square-wave sweep of the same task (Fig. 12)
    plot: {_target_: bioswim.analysis.plots.learned_vs_reference, by: [protocol, amplitude_deg]}
tables:
  - _target_: bioswim.analysis.tables.group_means
    title: The learned gait per protocol and amplitude, mean [95% bootstrap interval] over seeds
    metrics: [mean_speed, speed_ratio_to_best_square, dominant_frequency_hz, frequency_ratio_to_best_square, bang_bang_fraction]
    by: [protocol, amplitude_deg]
