"""Gait metrics computed from a command or state sequence."""

from __future__ import annotations

import numpy as np


def bang_bang_fraction(normalized_commands: np.ndarray, tolerance: float = 0.05) -> float:
    """Fraction of samples at which the command sits at ±Φ, i.e. |φc/Φ| ≥ 1 − tolerance."""
    commands = np.asarray(normalized_commands, dtype=float)
    if commands.size == 0:
        return float("nan")
    return float(np.mean(np.abs(commands) >= 1.0 - tolerance))


def mean_speed(positions_m: np.ndarray, times_s: np.ndarray, start_s: float) -> float:
    """Mean speed over [start_s, end] as distance over time (m/s), exact for any sampling."""
    start = int(np.searchsorted(times_s, start_s))
    if start >= len(times_s) - 1:
        raise ValueError(f"the measurement window starting at {start_s} s is empty")
    return float((positions_m[-1] - positions_m[start]) / (times_s[-1] - times_s[start]))
