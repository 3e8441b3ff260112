# Seed 001, Fig. 9: the same open-loop square, sine and triangle commands as Fig. 5, in the protocol of the
# paper's robot experiments: one episode of 128 steps of 50 ms, its mean speed, for Φ = 20° and 30°. The
# paper ran this on its robot; here the paper's fish model (eq. 2-5, its fitted values) stands in for it.
# The paper: sinusoidal and triangular waveforms are inferior.
paper: 001_13bf22cc4fc1e7fe.txt
figure: Fig. 9
description: Square, sine and triangle commands × frequency in the robot's 128 × 50 ms episodes, on the fish ODE
runtime: about 10 s (78 runs)
robot: fish_ode
task: swim_speed_robot_rl
algo: waveform
overrides:
  robot.timestep_s: 0.01  # chosen: divides the robot's 50-ms step (the servo and fin are exact for a held command)
  task.observation: state  # chosen: open-loop commands observe nothing; the state is what the records keep
  task.transient_s: 0.0  # paper: "mean speed during 1 episode", from the episode's start
sweep:
  algo.waveform: [square, sine, triangle]
  algo.frequency_hz: [0.25, 0.5, 0.75, 1.0, 1.25, 1.5, 1.75, 2.0, 2.5, 3.0, 3.5, 4.0, 5.0]
  task.amplitude_deg: [20, 30]
seeds: [0]
deterministic: the fish model and the waves have no randomness, so the paper's three test episodes coincide (its standard deviation is zero here)
profiles:
  smoke:
    description: three frequencies at one amplitude
    sweep:
      algo.frequency_hz: [0.5, 1.5, 3.0]
      task.amplitude_deg: [30]
claims:
  - id: square_fastest
    text: In the robot's episodes the square wave gives the highest mean speed at every swept frequency, for Φ = 20° and 30°
    paper: In the conducted experiments, sinusoidal and triangular waveforms are inferior
    paper_value: every frequency of Fig. 9, Φ = 20° and 30°
    figure: Fig. 9
    check:
      _target_: bioswim.analysis.claims_sweeps.wins_at_fraction
      metric: mean_speed
      contender: {waveform: square}
      over: frequency_hz
      by: [amplitude_deg]
      min_fraction: 1.0
values:
  - id: best_frequency
    text: The best frequency (Hz) of each waveform in the robot's episodes, per amplitude
    paper: We plot mean and standard deviation on three test episodes.
    paper_value: plotted in Fig. 9, not given in the text
    figure: Fig. 9
    measure:
      _target_: bioswim.analysis.values.best_of
      metric: mean_speed
      over: frequency_hz
      by: [waveform, amplitude_deg]
figures:
  - file: speed_vs_frequency.png
    title: "Fish in the robot's episodes: speed against command frequency per waveform (Fig. 9)"
    caption: Mean speed over one 6.4-s episode against command frequency, one line per waveform, one panel per amplitude Φ (Fig. 9)
    plot:
      _target_: bioswim.analysis.plots.metric_vs_sweep
      x: frequency_hz
      y: mean_speed
      hue: waveform
      panel: amplitude_deg
      xlabel: command frequency (Hz)
      ylabel: mean speed over the episode (m/s)
tables:
  - _target_: bioswim.analysis.tables.optimum_table
    title: Best frequency (Hz) and the speed there (m/s), per waveform and amplitude
    metric: mean_speed
    over: frequency_hz
    by: [waveform, amplitude_deg]
