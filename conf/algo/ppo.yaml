# PPO (Stable-Baselines3, as it is) on the true state [x, x', α, α'] (seed 001, Fig. 6a).
_target_: bioswim.learn.sb3_learner.SB3Learner
algorithm: stable_baselines3.PPO  # the SB3 class (or one written in SB3's style) to train
policy: MlpPolicy  # SB3 policy: two hidden layers of 64 for actor and critic
total_steps: 100000  # env-step budget; chosen: the paper gives none (120k steps for discrete PPO on the robot)
eval_every_steps: 5000  # evaluate the deterministic policy every this many env steps (paper: 5000)
n_envs: 1  # envs stepped together; the fish runs them all in one numpy step
torch_threads: 1  # torch CPU threads of this run (one per run when runs go in parallel)
progress_bar: ${profile.progress}  # SB3's progress bar (tqdm/rich) on stderr: on in the full and cpu profiles
reference: bioswim.control.waveform.compare_with_square_waves  # the open-loop gait the learned one is compared with
reference_options:  # passed to the reference comparison (`reference` above)
  frequencies_hz: null  # square waves swept for that comparison; null: fish_speed's 0.1–5 Hz
normalize_observations: false  # SB3's VecNormalize on observations (running mean and std, saved with the model)
device: cpu  # torch device: cpu, cuda or auto (cuda when there is one)
normalize_rewards: false  # SB3's VecNormalize on rewards (scaled by a running std of the discounted return)
policy_kwargs: null  # passed to the SB3 policy (net_arch, activation_fn, ...); null: SB3's defaults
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
