# The underwater hexapod of seed 002 (hexapod_water.yaml) with what a pool adds to a mean-force model: a slow
# current, the pulse of the paddling strokes, and a noisy yaw-rate sensor, so that path errors compare with the
# paper's pool trials (hexapod_path). The paper gives none of them: each is chosen.
defaults:
  - hexapod_water
  - _self_
current_speed_m_s: 0.01  # chosen: a pool's residual circulation, ≈ 1 cm/s
current_heading_deg: null  # chosen: unknown in the paper's pool, so drawn per mission (seed) uniformly in all directions
thrust_ripple_fraction: 0.3  # chosen: each stroke's power phase pushes ≈ 1.3× the mean and the recovery ≈ 0.7×
yaw_rate_noise_rad_s: 0.02  # chosen: ≈ 1°/s per 20 Hz reading, a MEMS gyro shaken by the paddling legs
