# Seed 001's method turned on bioswim's own models: the paper fitted its ODE fish (eq. 2-5) to bench recordings
# of its robot (Fig. 2) and read the best frequency off the ODE. Here the MuJoCo fish is the robot: fin traces
# and mean thrust with its body held in the flow, drag towed, fitted as `bioswim fit` does; then the MuJoCo fish
# and its fitted ODE twin swim the same square waves, and each run compares where the two are fastest.
paper: 001_13bf22cc4fc1e7fe.txt
figure: Fig. 2, Fig. 8
description: Fit the ODE fish to the MuJoCo fish's bench recordings, per fin stiffness, and compare their best frequencies
runtime: about 2 minutes (5 runs of 20-30 s)
robot: fish_mujoco
task: swim_speed
algo: ode_twin_fit
summary_rows: sweep
overrides:
  task.amplitude_deg: 40.0  # the sweeps' amplitude Φ, as fish_mujoco_sweep's
  task.episode_s: 20.0  # as fish_mujoco_sweep's: mean speed over the last 10 s
  task.transient_s: 10.0
sweep:
  robot.tail_stiffness_nm_per_rad: [1.5e-3, 2.8e-3, 5.0e-3, 1.0e-2, 2.0e-2]  # fish_mujoco_sweep's; 2.8e-3: the fish's own fin
seeds: [0]
deterministic: bench recordings, fits and open-loop waves on a model with no randomness, so every seed gives the same result
profiles:
  smoke:
    description: the fish's own fin, 6 s recordings, a coarse sweep of 6 s swims
    sweep:
      robot.tail_stiffness_nm_per_rad: [2.8e-3]
    overrides:
      algo.record_s: 6.0
      algo.sweep_step_hz: 0.5
      task.episode_s: 6.0
      task.transient_s: 3.0
claims:
  - id: twin_best_frequency
    kind: bioswim
    text: The ODE fish fitted to the MuJoCo fish's bench recordings swims fastest within 0.1 Hz of the MuJoCo fish's own best frequency, at every fin stiffness
    figure: Fig. 8
    check:
      _target_: bioswim.analysis.claims.every_run
      metrics: [best_frequency_gap_hz]
      op: "<="
      threshold: 0.1
      by: [tail_stiffness_nm_per_rad]
figures:
  - file: speed_vs_frequency.png
    title: "MuJoCo fish and its fitted ODE twin: speed against frequency per fin stiffness"
    caption: Mean speed over the ground against the square wave's frequency, the MuJoCo fish and the ODE fish fitted to it, one panel per fin stiffness
    plot:
      _target_: bioswim.analysis.plots.metric_vs_sweep
      x: frequency_hz
      y: mean_speed
      hue: model
      panel: tail_stiffness_nm_per_rad
      xlabel: command frequency (Hz)
      ylabel: mean speed over the ground (m/s)
  - file: best_frequency_vs_stiffness.png
    title: "Best frequency against fin stiffness: the MuJoCo fish and its ODE twin"
    caption: Each fish's best square-wave frequency against the compliant joint's stiffness
    plot:
      _target_: bioswim.analysis.plots.optimum_vs
      metric: mean_speed
      over: frequency_hz
      along: tail_stiffness_nm_per_rad
      hue: model
      xlabel: fin joint stiffness (N·m/rad)
      ylabel: best frequency (Hz)
tables:
  - _target_: bioswim.analysis.tables.optimum_table
    title: Best frequency (Hz) and the speed there (m/s), per fin stiffness, of the MuJoCo fish and its ODE twin
    metric: mean_speed
    over: frequency_hz
    by: [tail_stiffness_nm_per_rad, model]
  - _target_: bioswim.analysis.tables.summary_columns
    title: "The ODE twin fitted at each fin stiffness (SI: λ, Ω rad/s, Δ rad, ω0 rad/s, ξ, Ct N·s²/rad², Cd kg/m, the surge mass kg) and the fin fit's residual"
    columns: [tail_stiffness_nm_per_rad, lambda_fitted, Omega_fitted, Delta_fitted, omega0_fitted, xi_fitted, Ct_fitted, Cd_fitted, mass_kg, fin_residual_rms_deg]
    where: {model: mujoco, frequency_hz: 0.5}
  - _target_: bioswim.analysis.tables.summary_columns
    title: "Each fish's servo swing, as a fraction of the command's stroke, at the MuJoCo fish's best frequency"
    columns: [tail_stiffness_nm_per_rad, mujoco_best_frequency_hz, mujoco_servo_stroke_at_mujoco_best, twin_servo_stroke_at_mujoco_best, twin_best_frequency_hz]
    where: {model: mujoco, frequency_hz: 0.5}
