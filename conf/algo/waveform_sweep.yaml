# Open-loop waves of several shapes × frequencies in one run, simulated as one batch on the robot's batched
# path (`mujoco.rollout` on several threads for the MuJoCo fish; numpy for the ODE fish). No learning.
_target_: bioswim.algos.open_loop.WaveformSweep
waveforms: [square, sine, triangle]  # the wave shapes swept (each between −Φ and Φ)
frequencies_hz: [0.2, 0.4, 0.6, 0.8, 1.0, 1.2, 1.4, 1.6, 1.8, 2.0, 2.2, 2.4, 2.6, 2.8, 3.0, 3.2, 3.4, 3.6, 3.8, 4.0, 4.5, 5.0, 5.5, 6.0]  # the frequencies swept, for every shape
phase_deg: 0.0  # phase at t = 0 of every wave; 0 starts each at 0 and rising (the square wave at +Φ)
