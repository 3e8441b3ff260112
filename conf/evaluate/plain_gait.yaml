# The beaver's learned pitch against its plain paddling gait on the same held-out test episodes (seed 000,
# Fig. 11): the run's metrics become the learned policy's test means, with the ratios of pitch range and speed
# to the gait's; the gait's and the policy's first test episodes are reference.csv and test_episode.csv.
_target_: bioswim.evaluate.references.PlainGait
test_seeds: [1001, 1002, 1003, 1004, 1005]  # held-out test episodes (random start, disturbance, noise); chosen: 5, none the training evaluations' seed 0
