# Seed 002, in water: PID depth control dives the hexapod to 0.5 m, holds, then surfaces to 0.1 m. The paper:
# a linear descent at ≈ 0.06 m/s, the hold within ±0.02 m.
paper: 002_c1c7387fa6a9a991.txt
figure: Fig. 10
description: PID depth profile (dive to 0.5 m, hold, surface to 0.1 m)
runtime: about 2.5 s for the whole process (the mission itself 0.12 s)
robot: hexapod_water
task: depth_hold
algo: pid_depth
seeds: [0]
deterministic: the model, the PID and the commands have no randomness, so every seed gives the same result
profiles:
  smoke:
    description: the same mission (well under a second)
claims:
  - id: hold_within_2_cm
    text: In the hold's steady state the depth stays within ±0.02 m of 0.5 m
    paper: The steady-state error during the holding phase was maintained within ±0.02 m
    paper_value: ±0.02 m
    figure: Fig. 10
    check: {_target_: bioswim.analysis.claims.every_run, metrics: [hold_error_m], op: "<=", threshold: 0.02}
  - id: no_overshoot_above_surface
    kind: bioswim
    text: Surfacing never takes the robot above the surface (depth stays > 0)
    figure: Fig. 10
    check:
      _target_: bioswim.analysis.claims.every_run
      metrics: [min_depth_after_surfacing_m]
      op: ">"
      threshold: 0.0
values:
  - id: descent_speed
    text: Mean descent speed (m/s) from 10% to 90% of the dive (the heave thrust limit was fitted to the paper's value, so this is no claim)
    paper: with an average velocity of approximately 0.06 m/s during diving
    paper_value: 0.06 m/s
    figure: Fig. 10
    measure: {_target_: bioswim.analysis.values.mean_of, metric: descent_speed_m_s}
figures:
  - file: depth.png
    title: "Hexapod in water: depth against time with the commanded profile (Fig. 10)"
    caption: Depth against time with the commanded profile (Fig. 10)
    plot:
      _target_: bioswim.analysis.plots.series_overlay
      x: t
      columns: [z, z_d]
      xlabel: time (s)
      ylabel: depth (m)
      band: 0.02  # the paper's hold: within ±0.02 m of the set-point
      band_around: z_d
      band_label: "paper: z_d ± 0.02 m"
tables:
  - _target_: bioswim.analysis.tables.summary_columns
    title: Depth control, measured
    columns: [hold_error_m, hold_mean_error_m, descent_speed_m_s, dive_overshoot_m, min_depth_after_surfacing_m]
