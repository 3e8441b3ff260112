# Hold the beaver's pitch within ±6° while it paddles the synchronous gait (seed 000, Fig. 9a, 11a).
_target_: bioswim.tasks.pitch_hold.PitchHold
gait:  # the open-loop paddling the action loops shift (bioswim.control.paddling.PaddlingGait)
  _target_: bioswim.control.paddling.PaddlingGait
  gait: synchronous  # both legs together (paper §2.1)
  frequency_hz: 1.0  # paddling cycles per second; chosen (the paper's robot paddled about once a second)
  stroke_center_x_m: 0.05  # the ankle ellipse's centre behind the hip; chosen
  stroke_center_y_m: 0.13  # its centre below the hip; chosen (within the 200 mm leg's reach)
  stroke_length_m: 0.12  # the ellipse's length along the body; chosen
  stroke_height_m: 0.04  # its height: the leg extended on the kick, tucked on the recovery; chosen
  kick_fraction: 0.4  # share of the cycle spent kicking: the kick is faster than the recovery (r_a); chosen
  ankle_front_deg: 110.0  # the foot's direction at the kick's start (toes forward-down); chosen
  ankle_back_deg: 20.0  # the foot's trailing direction at the kick's end and through the recovery; chosen
  ankle_flip_fraction: 0.5  # share of the recovery over which the foot flips forward again; chosen
  tail_deg: 0.0  # the tail servo's angle (it has little pitch authority at these speeds); chosen
  thigh_length_m: ${robot.thigh_length_m}  # l1 of eq. 1-5: the robot's
  calf_length_m: ${robot.calf_length_m}  # l2 of eq. 1-5: the robot's
band_deg: 6.0  # the desired pitch band ±6° for synchronous swimming (paper §2.2)
goal_pitch_deg: 0.0  # P_goal of eq. 11 and 14 (paper: level)
control_dt_s: 0.25  # one action loop per control step; chosen (4 per paddling cycle, as the prototype)
episode_steps: 100  # steps per episode (paper: 100 episodes × 100 steps)
stable_after_steps: 30  # the test's steps judged for stability start after this many (paper: "it can swim stably after 30 steps")
pitch_limit_deg: 45.0  # |pitch| beyond this ends the episode (`done`); chosen
action_authority: 1.0  # × the paper's slopes of eq. 18-19 (deg per action step): the paper's (×1)
action_center: 0.0  # the loop that is the plain gait; paper: eq. 17's act_max is "the max value of action", the stored loop's own target, so loop 0 is the planned gait and loop a shifts it by a·k
action_frame: leg  # the paper's eq. 18: its equal slopes move both feet alike only in each leg's own frame (servo frame: they cancel)
weight_pitch: 1.0  # w_p of eq. 11; chosen (the paper gives no weights)
weight_reach: 1.0  # w_r of eq. 12; chosen
weight_stroke: 0.2  # w_a of eq. 15 (synchronous only); chosen. r_a is eq. 15 as printed, e^(back_time − pull_time) of the control step; the action loops offset the joint targets and leave the stroke's timing to the gait, so here r_a follows the gait's phase, the same under every action
weight_reward_trend: 0.2  # w_er of eq. 13; chosen
weight_pitch_trend: 0.5  # w_ep of eq. 14; chosen
settle_s: 0.0  # the plain gait paddles this long before an episode's first step; paper: its 100 test steps are a swim from rest
initial_pitch_deg: 10.0  # an episode starts pitched up to this far off its still-water pitch, at random; chosen: a robot released by hand in a pool
disturbance_ratio: 0.125  # std of the stirred flow's pitch moment, × the std of the plain gait's own paddling moment; chosen: an eighth, the weakest tried (0.1 to 0.2 in eighths and tenths) with which no constant loop clearly holds either band over 5 episodes (the paper's premise that the pitch needs control)
disturbance_correlation_s: 3.0  # the stirred flow's correlation time; chosen: a few strokes (3 at 1 Hz)
imu_noise_deg: 0.2  # std of the attitude sensor's pitch noise per sample; chosen: a MEMS attitude sensor's static accuracy
imu_rate_hz: 20.0  # the attitude sensor's output rate, on its own clock; chosen: hobby attitude sensors output at 10-100 Hz
