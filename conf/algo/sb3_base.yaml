# What every Stable-Baselines3 learner shares (bioswim.algos.sb3.SB3Learner): an algo entry for an SB3 algorithm
# is `defaults: [sb3_base, _self_]`, its `algorithm` and `policy`, its budget and its hyperparameters.
_target_: bioswim.algos.sb3.SB3Learner
algorithm: ???  # the SB3 class (or one written in SB3's style) to train, by its dotted path
policy: MlpPolicy  # the SB3 policy class by name (MlpPolicy, CnnPolicy) or dotted path
total_steps: 100000  # env-step budget
eval_every_steps: 5000  # evaluate the deterministic policy every this many env steps
checkpoint_every_steps: null  # a resumable checkpoint every this many env steps (null: 5% of total_steps; 0: none)
n_envs: 1  # envs stepped together (the ODE fish and the hexapod's walk have a batched path for them)
env_threads: 1  # threads stepping the n_envs copies of a MuJoCo task (its mj_step runs outside Python's GIL)
torch_threads: 1  # torch CPU threads of this run (one per run when runs go in parallel)
progress_bar: ${profile.progress}  # SB3's progress bar (tqdm/rich) on stderr: on in the full and cpu profiles
normalize_observations: false  # SB3's VecNormalize on observations (running mean and std, saved with the model)
normalize_rewards: false  # SB3's VecNormalize on rewards (scaled by a running std of the discounted return)
device: cpu  # torch device: cpu, cuda or auto (cuda when there is one)
policy_kwargs: null  # passed to the policy (net_arch, activation_fn, ...); null: the policy's defaults
hyperparameters: {}  # passed to the algorithm's constructor as they are
