# PID depth control along a commanded profile (seed 002): dive to 0.5 m, hold, surface to 0.1 m.
_target_: bioswim.algos.missions.DepthMission
depth_gains: [4.0, 0.5, 4.0]  # depth PID kp, ki, kd on the heave force; chosen from the heave mass and damping
start_depth_m: 0.1  # the depth the mission starts at; chosen
dive_depth_m: 0.5  # the dive's target depth (paper)
surface_depth_m: 0.1  # the depth it surfaces to (paper)
dive_at_s: 5.0  # when the dive is commanded; chosen
surface_at_s: 35.0  # when surfacing is commanded; chosen (a 30 s dive and hold)
control_period_s: 0.05  # control step (20 Hz); chosen
