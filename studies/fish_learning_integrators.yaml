# Issue 20's question as a study: does the fish's integrator decide how fast SAC and DroQ learn (issue 20
# saw it on one seed)? The paper's simulator used backward Euler at 20 ms; the anchors' bare-SB3 script
# semi-implicit Euler; bioswim's default integrates servo and fin exactly. Each learner trains on the
# simulator's RL episodes (400 × 20 ms) under each scheme, and is judged against the best square wave of the
# same task and scheme (evaluate: square_waves), so every ratio is like-for-like. The curves are the point:
# where the paper's own scheme makes 3,500 env steps too few, the figure shows it; no scheme is picked to
# make a claim hold.
paper: 001_13bf22cc4fc1e7fe.txt
figure: Fig. 10
description: SAC and DroQ learning curves on the simulator's episodes under each of the fish's three integrators
runtime: about 4 hours two at a time (18 runs of 15-30 minutes)
robot: fish_ode
task: swim_speed_simulator_rl
algo: droq
evaluate: square_waves
summary_rows: metrics
overrides:
  robot.timestep_s: 0.02  # the paper's simulator step, for every scheme (its backward Euler was at 20 ms)
  task.amplitude_deg: 30  # Φ of issue 20's probes and of the anchors' script
sweep:
  algo: [sac, droq]
  robot.integrator: [backward_euler, exact, semi_implicit_euler]
seeds: [0, 1, 2]  # 3, as fish_droq's: a run takes 15-30 minutes
profiles:
  smoke:
    description: SAC at 200 env steps and 2 updates a step, two schemes, one seed, a coarse reference
    seeds: [0]
    sweep:
      algo: [sac]
      robot.integrator: [backward_euler, semi_implicit_euler]
    overrides:
      algo.total_steps: 200
      algo.eval_every_steps: 100
      algo.hyperparameters.gradient_steps: 2
      evaluate.frequencies_hz: [0.5, 1.4, 3.0]
claims:
  - id: coarse_scheme_learns_further
    kind: bioswim
    text: Within 3,500 env steps each learner's best policy reaches a higher speed ratio under the anchors' semi-implicit Euler than under the paper's backward Euler (issue 20 saw it on one seed)
    figure: Fig. 10
    check:
      _target_: bioswim.analysis.claims.greater_than
      metric: speed_ratio_to_best_square
      larger: {integrator: semi_implicit_euler}
      smaller: {integrator: backward_euler}
      by: [algo]
figures:
  - file: ratio_vs_env_steps.png
    title: "Fish, SAC and DroQ per integrator: speed ratio against env steps"
    caption: The evaluated speed over the best square wave's of the same scheme, mean over seeds and its 95% interval, a panel per learner
    plot: {_target_: bioswim.analysis.plots_compare.score_curves, score: eval_mean_speed, normalizer: best_square_speed, learners: integrator, tasks: algo, ylabel: speed / best square wave's}
tables:
  - _target_: bioswim.analysis.learning_curves.aggregate_table
    title: Final speed ratio per integrator over both learners, mean [stratified-bootstrap 95% interval], and wall-clock
    score: eval_mean_speed
    normalizer: best_square_speed
    learners: integrator
    tasks: algo
