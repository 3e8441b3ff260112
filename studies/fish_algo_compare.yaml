# bioswim's own comparison of learners on the fish of seed 001 (not a figure of the paper): PPO, SAC at DroQ's
# update-to-data ratio, DroQ and CrossQ, each as its conf/algo entry has it, at Φ = 30° in both of the paper's
# RL protocols, 5 seeds each, at DroQ's budget of 3,500 env steps. Each evaluation point's score is the
# evaluated speed over the best square wave's on the same task; learners are compared on their curves against
# env steps and against wall-clock, on their final scores aggregated over the two protocols as rliable does
# (IQM, stratified bootstrap), in a performance profile and by the probability of improvement.
paper: 001_13bf22cc4fc1e7fe.txt
figure: Fig. 10
description: PPO, SAC, DroQ and CrossQ on the fish in both RL protocols, against env steps and wall-clock
runtime: about 10 hours one at a time, 5-6 two at a time (SAC 21 minutes a run alone, DroQ 15-30, CrossQ about 12, PPO 1-2)
robot: fish_ode
task: swim_speed_simulator_rl
algo: droq
evaluate: square_waves
summary_rows: metrics
overrides:
  robot.timestep_s: 0.01  # as fish_droq's: divides both protocols' control steps (servo and fin exact for a held command)
  algo.total_steps: 3500  # DroQ's budget for every learner (PPO's 2,048-step rollouts carry it to 4,096)
  algo.eval_every_steps: 500  # an evaluation point every 500 env steps
sweep:
  algo: [ppo, sac, droq, crossq]
  task: [swim_speed_robot_rl, swim_speed_simulator_rl]
  task.amplitude_deg: [30]
columns:
  task: protocol
seeds: [0, 1, 2, 3, 4]
profiles:
  smoke:
    description: PPO and CrossQ (fish_droq's smoke covers SAC's and DroQ's path), the simulator's protocol, 150 env steps (CrossQ 50 updates), one seed
    seeds: [0]
    sweep:
      algo: [ppo, crossq]
      task: [swim_speed_simulator_rl]
    overrides:
      algo.total_steps: 150
      algo.eval_every_steps: 75
      evaluate.frequencies_hz: [0.5, 1.4, 3.0]
claims:
  - id: crossq_time_to_droq
    kind: bioswim
    text: CrossQ's mean curve reaches DroQ's mean final speed ratio (3,500 env steps) within 1/5 of DroQ's wall-clock, per protocol
    figure: Fig. 10
    check:
      _target_: bioswim.analysis.learning_curves.reaches_sooner
      score: eval_mean_speed
      normalizer: best_square_speed
      contender: {algo: crossq}
      reference: {algo: droq}
      fraction: 0.2
      by: [protocol]
figures:
  - file: ratio_vs_env_steps.png
    title: "Fish, four learners: speed ratio against env steps"
    caption: The evaluated speed over the best square wave's, mean over seeds and its 95% interval, against env steps, per protocol
    plot: {_target_: bioswim.analysis.plots_compare.score_curves, score: eval_mean_speed, normalizer: best_square_speed, learners: algo, tasks: protocol, ylabel: speed / best square wave's}
  - file: ratio_vs_wall_clock.png
    title: "Fish, four learners: speed ratio against wall-clock"
    caption: The same curves against the runs' mean wall-clock seconds, one core a run
    plot: {_target_: bioswim.analysis.plots_compare.score_curves, score: eval_mean_speed, normalizer: best_square_speed, learners: algo, tasks: protocol, x: wall_s, ylabel: speed / best square wave's}
  - file: performance_profile.png
    title: "Fish, four learners: performance profile of the final speed ratio"
    caption: The fraction of runs whose final speed ratio exceeds τ, averaged over the two protocols, with its stratified-bootstrap 95% band (rliable's profile)
    plot: {_target_: bioswim.analysis.plots_compare.performance_profiles, score: eval_mean_speed, normalizer: best_square_speed, learners: algo, tasks: protocol, xlabel: final speed / best square wave's (τ)}
tables:
  - _target_: bioswim.analysis.learning_curves.aggregate_table
    title: Final speed ratio per learner over both protocols, IQM (mean below 10 runs) [stratified-bootstrap 95% interval], and wall-clock
    score: eval_mean_speed
    normalizer: best_square_speed
    learners: algo
    tasks: protocol
  - _target_: bioswim.analysis.learning_curves.improvement_table
    title: Probability that the row's learner ends with a higher speed ratio than the column's, averaged over both protocols [95% interval]
    score: eval_mean_speed
    normalizer: best_square_speed
    learners: algo
    tasks: protocol
