# The robot's protocol (swim_speed_robot_rl: 128 steps of 50 ms, φc observed) with the three discrete commands
# φc ∈ {−Φ, 0, Φ} of the paper's PPO experiment on its robot (seed 001, Fig. 11).
defaults:
  - swim_speed_robot_rl
  - _self_
action: discrete  # φc = Φ × (−1, 0 or 1) (paper, Fig. 11)
