# PPO (Stable-Baselines3, as it is) on the true state [x, x', α, α'] (seed 001, Fig. 6a).
defaults:
  - sb3_base
  - _self_

algorithm: stable_baselines3.PPO  # SB3's PPO, as it is
total_steps: 100000  # env-step budget; chosen: the paper gives none (120k steps for discrete PPO on the robot)
eval_every_steps: 5000  # evaluate the deterministic policy every this many env steps (paper: 5000)
hyperparameters:  # passed to SB3's PPO as they are; these are SB3's defaults
  learning_rate: 3.0e-4  # Adam step size
  n_steps: 2048  # env steps per env collected before each update
  batch_size: 64  # minibatch size of each gradient step
  n_epochs: 10  # passes over each rollout
  gamma: 0.99  # discount factor
  gae_lambda: 0.95  # GAE bias/variance trade-off
  clip_range: 0.2  # PPO's policy-ratio clip
  ent_coef: 0.0  # entropy bonus
  vf_coef: 0.5  # value-loss weight
  max_grad_norm: 0.5  # gradient clipping
