# Seed 001, Fig. 7-8: the fish in MuJoCo (dm_control's fish on a slide joint, a servo-driven tail link and a
# compliant fin link), swimming against the 60 mm/s flow under open-loop square, sine and triangle commands.
# The paper: the square wave is the most effective, and a best frequency exists, explained by the fin's
# elasticity; so a second sweep moves the compliant joint's stiffness and follows the best frequency.
# Each run is one stiffness: its 3 waveforms × 24 frequencies go through mujoco.rollout as one batch.
paper: 001_13bf22cc4fc1e7fe.txt
figure: Fig. 8
description: Square, sine and triangle commands × frequency on the MuJoCo fish, and the fin's stiffness swept
runtime: about 12 s (5 runs × 72 swims of 20 s)
robot: fish_mujoco
task: swim_speed
algo: waveform_sweep
summary_rows: sweep
overrides:
  task.amplitude_deg: 40.0  # the command's amplitude Φ
  task.episode_s: 20.0  # long enough for the speed to settle; mean speed over the last 10 s
  task.transient_s: 10.0
sweep:
  robot.tail_stiffness_nm_per_rad: [1.5e-3, 2.8e-3, 5.0e-3, 1.0e-2, 2.0e-2]  # 2.8e-3: the fish's own fin
seeds: [0]
deterministic: open-loop waves on a model with no randomness, so every seed gives the same result
profiles:
  smoke:
    description: two stiffnesses, four frequencies, 4 s swims
    sweep:
      robot.tail_stiffness_nm_per_rad: [2.8e-3, 2.0e-2]
    overrides:
      task.episode_s: 4.0
      task.transient_s: 2.0
      algo.frequencies_hz: [0.5, 1.6, 3.0, 4.5]
claims:
  - id: square_fastest
    text: With the fin's own stiffness, the square wave is the fastest at every swept frequency where its servo completes the stroke
    paper: It can be deduced that the square wave control is the most effective, surpassing both the sinusoidal and the triangular forcings.
    paper_value: every frequency ("surpassing both")
    figure: Fig. 8
    looser: "counted only where the square command's servo swings ≥ 90% of its ±Φ stroke (servo_stroke_fraction; 90% chosen): above that the servo, at its top speed all the way, turns every command into the same triangle-like swing, so the waveforms no longer differ; the frequencies left out are in the table below"
    check:
      _target_: bioswim.analysis.claims_sweeps.wins_at_fraction
      metric: mean_speed
      contender: {waveform: square}
      over: frequency_hz
      by: [tail_stiffness_nm_per_rad]
      min_fraction: 1.0
      where: {tail_stiffness_nm_per_rad: 0.0028}
      contender_at_least: {servo_stroke_fraction: 0.9}
  - id: square_fastest_at_every_frequency
    kind: bioswim
    text: With the fin's own stiffness, the square wave is the fastest at every swept frequency, those where its servo falls short of the stroke included
    figure: Fig. 8
    check:
      _target_: bioswim.analysis.claims_sweeps.wins_at_fraction
      metric: mean_speed
      contender: {waveform: square}
      over: frequency_hz
      by: [tail_stiffness_nm_per_rad]
      min_fraction: 1.0
      where: {tail_stiffness_nm_per_rad: 0.0028}
  - id: interior_best_frequency
    text: With the fin's own stiffness, the square wave has a best frequency strictly inside the swept range
    paper: a peak frequency in forcing exist which can be rationalized due to the fin elasticity (compliant part)
    paper_value: a peak inside the sweep (the text gives no number)
    figure: Fig. 8
    check:
      _target_: bioswim.analysis.claims_sweeps.interior_optimum
      metric: mean_speed
      over: frequency_hz
      by: [tail_stiffness_nm_per_rad]
      where: {tail_stiffness_nm_per_rad: 0.0028, waveform: square}
  - id: best_frequency_follows_stiffness
    kind: bioswim
    text: The square wave's best frequency rises with the fin's stiffness (the paper explains the peak by the fin's elasticity but sweeps no stiffness)
    figure: Fig. 8
    check:
      _target_: bioswim.analysis.claims_sweeps.optimum_moves_with
      metric: mean_speed
      over: frequency_hz
      along: tail_stiffness_nm_per_rad
      where: {waveform: square}
figures:
  - file: speed_vs_frequency.png
    title: "MuJoCo fish: speed against frequency per fin stiffness (Fig. 8)"
    caption: Mean speed against command frequency, one line per waveform, one panel per fin stiffness (Fig. 8)
    plot:
      _target_: bioswim.analysis.plots.metric_vs_sweep
      x: frequency_hz
      y: mean_speed
      hue: waveform
      panel: tail_stiffness_nm_per_rad
      xlabel: command frequency (Hz)
      ylabel: mean speed over the ground (m/s)
  - file: best_frequency_vs_stiffness.png
    title: "MuJoCo fish: best frequency against fin stiffness"
    caption: Best command frequency of each waveform against the compliant joint's stiffness
    plot:
      _target_: bioswim.analysis.plots.optimum_vs
      metric: mean_speed
      over: frequency_hz
      along: tail_stiffness_nm_per_rad
      hue: waveform
      xlabel: fin joint stiffness (N·m/rad)
      ylabel: best frequency (Hz)
tables:
  - _target_: bioswim.analysis.tables.optimum_table
    title: Best frequency (Hz) and the speed there (m/s), per fin stiffness and waveform
    metric: mean_speed
    over: frequency_hz
    by: [tail_stiffness_nm_per_rad, waveform]
  - _target_: bioswim.analysis.tables.pivot_means
    title: "The servo's swing as a fraction of the command's ±Φ stroke, with the fin's own stiffness (square_fastest counts the frequencies where square's is ≥ 0.9)"
    value: servo_stroke_fraction
    rows: frequency_hz
    columns: waveform
    where: {tail_stiffness_nm_per_rad: 0.0028}
