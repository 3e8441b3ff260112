# The beaver's learned pitch against its plain paddling gait on the same task (seed 000, Fig. 11): adds the
# gait's pitch range and the ratios of range and speed to the gait's; writes the gait's episode as reference.csv.
_target_: bioswim.evaluate.references.PlainGait
