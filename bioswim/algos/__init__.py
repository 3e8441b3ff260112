"""What a run executes on a task: open-loop gaits, SB3 learners, the CPG search, the missions, the fit check."""
