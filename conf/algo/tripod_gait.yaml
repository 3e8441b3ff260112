# A scripted alternating tripod walk for the hexapod on land (bioswim.control.tripod_gait): bioswim's baseline
# beside the learned gaits of seed 002 (the paper has none). Nothing is learned; every value is chosen.
_target_: bioswim.algos.scripted_walk.TripodWalk
frequency_hz: 1.0  # gait cycles per second; chosen: the coxa's peak rate (2π f × swing ≈ 126°/s) well inside the servos' 300°/s
coxa_swing_deg: 20.0  # each coxa's swing about the standing pose, either way; chosen (a 40° stroke keeps the legs apart)
femur_lift_deg: 30.0  # the femur's peak lift in the swing half of the cycle; chosen: the foot clears ≈ 5 cm, half of H
tracking_gain_per_s: 10.0  # servo command per rad of tracking error (1/s), beside the targets' rate; chosen
