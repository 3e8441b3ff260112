# The best single action loop held for a whole test episode (all 10 tried): does learning add more than a trim?
_target_: bioswim.algos.open_loop.ConstantAction
action: null  # the loop to hold (0-9); null: try every loop and keep the one with the most steps in the band
