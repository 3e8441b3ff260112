# DroQ (seed 001, Fig. 10): SAC whose critics have dropout and layer norm; per env step 20 critic updates, one actor's.
# Exploring once per episode instead of every step (the servo filters per-step noise out):
#   algo.hyperparameters.use_sde=true 'algo.hyperparameters.train_freq=[1,episode]'
#   algo.hyperparameters.gradient_steps=-1   (updates_per_env_step keeps 20 updates per env step)
defaults:
  - sb3_base
  - _self_

algorithm: bioswim.learn.droq.DroQ  # SAC with DroQ's critics (bioswim/learn/droq.py), in SB3's style
total_steps: 3500  # env-step budget; chosen: the paper gives none (REFERENCE.md: SAC at UTD 20 reached 0.9–0.95 of the best square wave by 3,500)
eval_every_steps: 500  # evaluate the deterministic policy every this many env steps
normalize_observations: true  # SB3's VecNormalize on observations (running mean and std, saved with the model)
normalize_rewards: true  # SB3's VecNormalize on rewards (scaled by a running std of the discounted return)
policy_kwargs:  # passed to the policy (its networks), as SB3 takes them
  dropout_rate: 0.05  # dropout after each hidden linear layer of the critics (paper: 0.05)
  layer_norm: true  # layer norm after the dropout; chosen: DroQ's own design, the paper names only the dropout
  net_arch: [256, 256]  # hidden layers of actor and critics
hyperparameters:  # passed to SB3's SAC as they are
  learning_rate: 3.0e-4  # Adam step size of actor, critics and entropy coefficient
  buffer_size: 1000000  # replay buffer capacity
  learning_starts: 100  # env steps of random actions before learning
  batch_size: 256  # minibatch size of each update
  tau: 0.005  # soft update rate of the target critics
  gamma: 0.99  # discount factor
  train_freq: 1  # update after every env step
  gradient_steps: 20  # updates per env step: the update-to-data ratio (paper: 20)
  updates_per_env_step: 20  # the same ratio with gradient_steps -1 and train_freq counting episodes
  policy_delay: 20  # critic updates per actor and α update; chosen: once per env step, as DroQ's reference code (REDQ's policy_update_delay=20); the paper gives the UTD ratio "for critic" only
  ent_coef: auto  # entropy coefficient, tuned to the target entropy
