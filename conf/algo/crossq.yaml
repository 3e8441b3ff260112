# CrossQ (Bhatt et al., ICLR 2024; sb3-contrib): SAC without target networks, batch-renormalized critics that
# see the current and next observations in one batch, at one update per env step. Not in the four papers: a
# modern off-policy baseline for the fish (e.g. task=swim_speed_robot_rl evaluate=square_waves).
defaults:
  - sb3_base
  - _self_

algorithm: sb3_contrib.CrossQ  # sb3-contrib's CrossQ, as it is
total_steps: 3500  # env-step budget; chosen: DroQ's, for a like-for-like comparison
eval_every_steps: 500  # evaluate the deterministic policy every this many env steps
normalize_observations: true  # SB3's VecNormalize on observations, as DroQ's runs have
normalize_rewards: true  # SB3's VecNormalize on rewards, as DroQ's runs have
hyperparameters:  # passed to sb3_contrib.CrossQ as they are; these are its defaults
  learning_rate: 1.0e-3  # Adam step size of actor, critics and entropy coefficient
  buffer_size: 1000000  # replay buffer capacity
  learning_starts: 100  # env steps of random actions before learning
  batch_size: 256  # minibatch size of each update
  gamma: 0.99  # discount factor
  train_freq: 1  # update after every env step
  gradient_steps: 1  # updates per env step
  policy_delay: 3  # critic updates per actor update
  ent_coef: auto  # entropy coefficient, tuned to the target entropy
