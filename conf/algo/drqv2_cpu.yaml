# DrQ-v2 (seed 001, Fig. 5 and 6b) with a reduced network for a CPU: set task.observation=pixels.
# drqv2.yaml's algorithm and settings; 84 × 84 images kept (at 64 px the fin is 4 px long).
defaults:
  - drqv2
  - _self_

total_steps: 50000  # env-step budget; chosen: the cpu profile's (24,000 updates)
device: cpu  # torch device: a CPU run
policy_kwargs:
  strides: [2, 2, 1, 1]  # the first two convolutions strided, 16 × 16 maps at 84 px; chosen (DrQ-v2: the 1st only)
  hidden_dim: 256  # width of the two hidden layers of the actor and of each critic; chosen (DrQ-v2: 1024)
hyperparameters:
  buffer_size: 50000  # replay capacity (transitions): the whole budget; 127 kB each at 84 × 84 × 9: 6.4 GB
  batch_size: 64  # minibatch size of each update; chosen (DrQ-v2: 256)
  noise_schedule_steps: 25000  # env steps of the linear noise schedule: half the budget
