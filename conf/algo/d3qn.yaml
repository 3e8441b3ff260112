# D3QN (seed 000, eq. 20–22): SB3's DQN with the double-DQN target and a dueling head (bioswim/learn/d3qn.py).
# Ablation: algo.hyperparameters.double=false (plain DQN target) and/or algo.policy_kwargs.dueling=false (SB3's
# plain Q-network). Pair it with a task whose action is discrete. ≈ 670 env steps/s on CartPole (one thread).
defaults:
  - sb3_base
  - _self_

algorithm: bioswim.learn.d3qn.D3QN  # SB3's DQN with double target and dueling head, in SB3's style
total_steps: 10000  # env-step budget (paper: 100 episodes × 100 steps)
eval_every_steps: 1000  # evaluate the greedy policy every this many env steps
n_envs: 1  # one env: one gradient step per env step, as the paper trains on one robot
policy_kwargs:  # passed to the policy (its networks), as SB3 takes them
  net_arch: [128]  # shared hidden layers before the value and advantage streams (paper, Table 2: one of 128)
  dueling: true  # Q = V + A − mean A; false: SB3's plain Q-network (ablation)
hyperparameters:  # passed to D3QN (SB3's DQN arguments plus double and exploration_decay_per_step)
  learning_rate: 1.0e-4  # Adam step size (paper)
  batch_size: 32  # minibatch size of each gradient step (paper)
  tau: 0.05  # soft update rate of the target network (paper); SB3 applies it every target_update_interval
  target_update_interval: 80  # env steps between soft target updates (paper: delayed update step 80)
  exploration_initial_eps: 0.95  # ε of the first ε-greedy step; chosen: the paper's "decay factor" 0.95 read as ε (it also calls γ the decay factor)
  exploration_final_eps: 0.05  # ε floor (paper: 0.05 "to ensure the robot's exploration")
  exploration_decay_per_step: 0.005  # ε falls by this per step after learning_starts: the floor after 180 steps
  gamma: 0.9  # discount; chosen: the paper gives none, and 0.9 (a ≈ 10-step, 2.5 s horizon) suits pitch holding
  buffer_size: 10000  # replay capacity: the whole 10k-step run
  learning_starts: 100  # env steps of uniform random actions (one episode) before the first update
  train_freq: 1  # update after every env step
  gradient_steps: 1  # one gradient step per env step: the paper's training step
  max_grad_norm: 10  # gradient-norm clip (SB3's default)
  double: true  # double-DQN target (online net chooses, target net evaluates); false: max of the target net
