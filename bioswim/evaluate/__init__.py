"""How a run's outcome is measured: episodes of a task under a policy, and the references a learned gait meets."""
