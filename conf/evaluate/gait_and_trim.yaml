# The beaver's learned pitch against the plain gait (seed 000, Fig. 11) and the best of its 10 action loops
# held for the whole episode (a trim; bioswim's own baseline): the controllers table, one row each.
_target_: bioswim.evaluate.references.GaitAndTrim
