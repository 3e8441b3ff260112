# Follow a commanded depth profile with the underwater hexapod (seed 002, Fig. 10): dive to 0.5 m, hold, surface to 0.1 m.
_target_: bioswim.tasks.depth_hold.DepthHold
episode_s: 55.0  # the profile's length: 5 s at the start depth, dive and hold to 35 s, then 20 s surfaced; chosen
control_dt_s: 0.05  # the heave force is held this long (a 20 Hz loop of a small robot's controller); chosen
start_depth_m: 0.1  # the depth the profile starts at; chosen
dive_depth_m: 0.5  # the dive's target depth (paper)
surface_depth_m: 0.1  # the depth it surfaces to (paper)
dive_at_s: 5.0  # when the dive is commanded; chosen
surface_at_s: 35.0  # when surfacing is commanded; chosen (a 30 s dive and hold)
