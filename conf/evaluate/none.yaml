# No reference: the run's own metrics are its result (open-loop sweeps, the CPG search, the missions, the fit).
