# The beaver's learned pitch against the plain gait (seed 000, Fig. 11) and the best of its 10 action loops
# held for the whole episode (a trim; bioswim's own baseline), all on the same held-out test episodes: the
# controllers table, one row each; the run's metrics are the learned policy's test means.
_target_: bioswim.evaluate.references.GaitAndTrim
test_seeds: [1001, 1002, 1003, 1004, 1005]  # held-out test episodes (random start, disturbance, noise); chosen: 5, none the training evaluations' seed 0
