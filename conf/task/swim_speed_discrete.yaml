# The speed task with three discrete commands φc ∈ {−Φ, 0, Φ} (seed 001, Fig. 11).
defaults:
  - swim_speed
  - _self_
action: discrete  # φc = Φ × (−1, 0 or 1); changed from the paper: 20-ms steps of the simulator, where the paper's robot ran 50 ms
