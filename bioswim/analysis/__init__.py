"""Analysis: gait metrics, claim checks and plots computed from run records."""
