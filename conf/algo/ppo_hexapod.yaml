# PPO (Stable-Baselines3, as it is) for the hexapod's 18-joint gait (seed 002, Table 1): many envs stepped together
# in threads, rewards normalized, fewer and larger minibatches. rl-baselines3-zoo's tuned PPO for AntBulletEnv-v0
# (hyperparams/ppo.yml, `&pybullet-defaults`) gives n_envs and gae_lambda; minibatch and epochs are bioswim's, for
# speed (bench/hexapod.py measures the levers against SB3's defaults). The zoo's observation normalization and
# narrow first exploration are not taken: a policy trained on one terrain must walk the others (Table 1).
defaults:
  - ppo
  - _self_

total_steps: 200000  # env-step budget; the study sets its own
n_envs: 16  # envs collecting each rollout (zoo: 16)
env_threads: 2  # threads stepping them, one per core of a 2-core machine; chosen
normalize_observations: false  # chosen, not the zoo's true: statistics fitted on one terrain misread another's
normalize_rewards: true  # VecNormalize on rewards (zoo: normalize: true)
policy_kwargs:
  log_std_init: 0.0  # the actions' first standard deviation e^0 = 1 of their range: SB3's default (zoo: −1)
  optimizer_kwargs:
    fused: true  # Adam in one kernel a step: the same update, rounded differently; chosen, for speed
hyperparameters:
  learning_rate: 3.0e-4  # Adam step size (SB3's default; the zoo's 3e-5 goes with its 128-sample minibatches)
  n_steps: 256  # env steps per env before each update: 4,096 a rollout; chosen (zoo: 512)
  batch_size: 512  # minibatch size: 8 a rollout; chosen (zoo: 128; SB3: 64), the lever of the speed-up
  n_epochs: 10  # passes over each rollout (SB3: 10; zoo: 20)
  gamma: 0.99  # discount factor (zoo: 0.99)
  gae_lambda: 0.9  # GAE bias/variance trade-off (zoo: 0.9)
  clip_range: 0.2  # PPO's policy-ratio clip (SB3's default)
  ent_coef: 0.0  # entropy bonus (zoo: 0.0)
  vf_coef: 0.5  # value-loss weight (zoo: 0.5)
  max_grad_norm: 0.5  # gradient clipping (zoo: 0.5)
