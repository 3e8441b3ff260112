# The open-loop paddling gait with no action loop: the paper's "bionic swimming trajectory only" (Fig. 11).
_target_: bioswim.algos.open_loop.GaitOnly
