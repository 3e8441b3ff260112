# SAC (Haarnoja et al., 2018; SB3's SAC as it is) at DroQ's update-to-data ratio: the baseline that DroQ adds
# dropout, layer norm and one actor update per env step to. Not in the four papers: a bare-library yardstick for
# the fish's learners.
defaults:
  - sb3_base
  - _self_

algorithm: stable_baselines3.SAC  # SB3's SAC, as it is
total_steps: 3500  # env-step budget; chosen: DroQ's, for a like-for-like comparison
eval_every_steps: 500  # evaluate the deterministic policy every this many env steps
hyperparameters:  # passed to SB3's SAC as they are; SB3's defaults but the update-to-data ratio
  learning_rate: 3.0e-4  # Adam step size of actor, critics and entropy coefficient
  buffer_size: 1000000  # replay buffer capacity
  learning_starts: 100  # env steps of random actions before learning
  batch_size: 256  # minibatch size of each update
  tau: 0.005  # soft update rate of the target critics
  gamma: 0.99  # discount factor
  train_freq: 1  # update after every env step
  gradient_steps: 20  # updates per env step: DroQ's update-to-data ratio (SB3's default is 1)
  ent_coef: auto  # entropy coefficient, tuned to the target entropy
