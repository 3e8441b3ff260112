"""Robots: physics only. Each robot is one module with named readouts, `reset(rng)` and `step(ctrl)`."""
