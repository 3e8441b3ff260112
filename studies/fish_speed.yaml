# Seed 001, Fig. 5: open-loop square, sine and triangle commands swept over frequency and amplitude on the
# ODE fish swimming against a 60 mm/s flow. The paper: the square wave is fastest at (nearly) every
# frequency, and there is a best frequency.
paper: 001_13bf22cc4fc1e7fe.txt
figure: Fig. 5
description: Square, sine and triangle servo commands × frequency × amplitude on the fish ODE
runtime: about 30 s (312 runs)
robot: fish_ode
task: swim_speed
algo: waveform
overrides:
  robot.integrator: backward_euler  # paper: its simulator was "updated using the backward Euler integration scheme"
  task.episode_s: 40.0  # long enough to settle; mean speed over the last 20 s
  task.transient_s: 20.0
sweep:
  algo.waveform: [square, sine, triangle]
  algo.frequency_hz: [0.1, 0.2, 0.4, 0.6, 0.8, 1.0, 1.2, 1.4, 1.6, 1.8, 2.0, 2.2, 2.4, 2.6, 2.8,
                      3.0, 3.2, 3.4, 3.6, 3.8, 4.0, 4.2, 4.4, 4.6, 4.8, 5.0]
  task.amplitude_deg: [20, 30, 40, 60]
seeds: [0]
deterministic: the ODE and the waves have no randomness, so every seed gives the same result
profiles:
  smoke:
    description: three frequencies at one amplitude, 10 s episodes
    sweep:
      algo.frequency_hz: [0.4, 1.4, 3.0]
      task.amplitude_deg: [40]
    overrides:
      task.episode_s: 10.0
      task.transient_s: 5.0
claims:
  - id: square_fastest
    text: The square wave gives the highest mean speed at every swept frequency, for every amplitude
    paper: Square wave forcing consistently outperforms other functions for speed maximization.
    paper_value: every frequency of f ∈ [0.1, 5] Hz ("consistently")
    figure: Fig. 5
    check:
      _target_: bioswim.analysis.claims_sweeps.wins_at_fraction
      metric: mean_speed
      contender: {waveform: square}
      over: frequency_hz
      by: [amplitude_deg]
      min_fraction: 1.0
  - id: interior_best_frequency
    text: The square wave has a best frequency strictly inside the swept range, at every amplitude
    paper: The obtained results indicate that there is an optimal frequency and mode of actuation of a robotic fish
    paper_value: an optimum inside f ∈ [0.1, 5] Hz (the text gives no number)
    figure: Fig. 5
    check:
      _target_: bioswim.analysis.claims_sweeps.interior_optimum
      metric: mean_speed
      over: frequency_hz
      by: [amplitude_deg]
      where: {waveform: square}
  - id: every_waveform_has_a_best_frequency
    kind: bioswim
    text: Sine and triangle waves have a best frequency strictly inside the swept range too, at every amplitude
    figure: Fig. 5
    check:
      _target_: bioswim.analysis.claims_sweeps.interior_optimum
      metric: mean_speed
      over: frequency_hz
      by: [waveform, amplitude_deg]
values:
  - id: best_frequency
    text: The best frequency (Hz) of each waveform, per amplitude
    paper: there is an optimal frequency and mode of actuation
    paper_value: plotted in Fig. 5, not given in the text
    figure: Fig. 5
    measure:
      _target_: bioswim.analysis.values.best_of
      metric: mean_speed
      over: frequency_hz
      by: [waveform, amplitude_deg]
figures:
  - file: speed_vs_frequency.png
    title: "Fish: speed against command frequency per waveform and amplitude (Fig. 5)"
    caption: Mean speed against command frequency, one line per waveform, one panel per amplitude Φ (Fig. 5)
    plot:
      _target_: bioswim.analysis.plots.metric_vs_sweep
      x: frequency_hz
      y: mean_speed
      hue: waveform
      panel: amplitude_deg
      xlabel: command frequency (Hz)
      ylabel: mean speed after the transient (m/s)
tables:
  - _target_: bioswim.analysis.tables.optimum_table
    title: Best frequency (Hz) and the speed there (m/s), per waveform and amplitude
    metric: mean_speed
    over: frequency_hz
    by: [waveform, amplitude_deg]
