# Open-loop periodic command between −Φ and Φ (seed 001, Fig. 5): no learning.
_target_: bioswim.algos.open_loop.Waveform
waveform: square  # square, sine or triangle
frequency_hz: 1.0  # the wave's frequency
phase_deg: 0.0  # phase at t = 0; 0 starts every wave at 0 and rising (the square wave at +Φ)
