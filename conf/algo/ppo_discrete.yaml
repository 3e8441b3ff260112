# PPO choosing among three commands φc ∈ {−Φ, 0, Φ} (seed 001, Fig. 11): PPO's settings with SB3's
# categorical policy. The three commands are the task's discrete action: pair it with task=swim_speed_discrete.
defaults:
  - ppo
  - _self_
