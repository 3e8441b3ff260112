"""Learners behind one interface: Stable-Baselines3's algorithms as they are, and what SB3 lacks in its style."""
