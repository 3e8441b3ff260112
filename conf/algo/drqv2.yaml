# DrQ-v2 (seed 001, Fig. 5 and 6b) from the simulator's images: set task.observation=pixels (84 × 84, the paper's).
# The paper's network, sized for a GPU: on this 2-core CPU one update (per 2 env steps) takes about 2 s.
defaults:
  - sb3_base
  - _self_

algorithm: bioswim.learn.drqv2.DrQv2  # DrQ-v2 in SB3's style (bioswim/learn/drqv2.py), on 3 stacked frames
policy: CnnPolicy  # DrQv2Policy: pixel encoder, deterministic actor, twin critics and their target
total_steps: 500000  # env-step budget (DrQ-v2's easy DMC tasks: about 500k agent steps)
eval_every_steps: 5000  # evaluate the deterministic policy every this many env steps (paper: 5000)
device: auto  # torch device: cpu, cuda or auto (cuda when there is one)
policy_kwargs:  # passed to the policy (its networks), as SB3 takes them
  channels: 32  # channels of each 3×3 convolution of the encoder (DrQ-v2: 32)
  strides: [2, 1, 1, 1]  # one stride per convolution: four convolutions, the first strided (DrQ-v2)
  feature_dim: 50  # width of the trunk on the encoder's features: linear → layer norm → tanh (DrQ-v2: 50)
  hidden_dim: 1024  # width of the two hidden layers of the actor and of each critic (DrQ-v2: 1024)
hyperparameters:  # passed to DrQv2 as they are
  learning_rate: 1.0e-4  # Adam step size of encoder, actor and critics (DrQ-v2: 1e-4)
  buffer_size: 100000  # replay capacity (transitions); 127 kB each at 84 × 84 × 9 (obs and next obs): 12.7 GB
  learning_starts: 2000  # env steps of uniform random actions before learning (DrQ-v2: 4000 frames = 2000 steps)
  batch_size: 256  # minibatch size of each update (DrQ-v2: 256)
  tau: 0.01  # soft update rate of the target critics (DrQ-v2: 0.01)
  gamma: 0.99  # discount factor (DrQ-v2: 0.99)
  n_steps: 3  # n-step returns, from SB3's NStepReplayBuffer (DrQ-v2: 3)
  train_freq: 2  # env steps between updates (DrQ-v2: 2)
  gradient_steps: 1  # updates each time (DrQ-v2: 1)
  noise_start: 1.0  # exploration noise std at env step 0 (DrQ-v2: 1.0)
  noise_end: 0.1  # exploration noise std from noise_schedule_steps on (DrQ-v2: 0.1)
  noise_schedule_steps: 100000  # env steps of the linear noise schedule (DrQ-v2's easy tasks: 100k)
  noise_clip: 0.3  # clip of the noise on the actions of the target and of the actor's update (DrQ-v2: 0.3)
  shift_pad: 4  # random shift of up to ±4 px of obs and next obs, edges replicated (DrQ-v2: 4)
