# PID depth control along the task's commanded profile (seed 002, conf/task/depth_hold.yaml): the heave force.
_target_: bioswim.algos.missions.DepthMission
depth_gains: [4.0, 0.5, 4.0]  # depth PID kp, ki, kd on the heave force; chosen from the heave mass and damping
