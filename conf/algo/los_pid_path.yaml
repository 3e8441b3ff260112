# LOS guidance + PID yaw and surge along the sigmoid path (seed 002, in water); depth held by PID.
_target_: bioswim.algos.missions.PathMission
waypoint_spacing_m: 0.2  # waypoints along the sigmoid curve through A, B, C; chosen (the paper gives none)
acceptance_radius_m: 0.13  # the LOS circle of acceptance R (paper)
speed_m_s: 0.08  # surge speed setpoint; chosen
yaw_gains: [0.1, 0.01, 0.08]  # yaw PID kp, ki, kd (N·m per rad, per rad·s, per rad/s); chosen from the inertia
surge_gains: [3.0, 1.5, 0.0]  # surge PID kp, ki, kd (N per m/s ...); chosen
depth_gains: [4.0, 0.5, 4.0]  # depth PID kp, ki, kd (N per m ...); chosen
hold_depth_m: 0.3  # the depth held while following the path; chosen
control_period_s: 0.05  # control step (20 Hz); chosen
along_track_fallback: true  # also switch a waypoint once passed along its segment; chosen: not in the paper, so that a missed circle cannot loop
