"""Periodic open-loop servo commands: square, sine and triangle waves (seed 001, Fig. 5)."""

from __future__ import annotations

from typing import Literal

import numpy as np

Shape = Literal["square", "sine", "triangle"]


def unit_wave(shape: Shape, phase_cycles: np.ndarray) -> np.ndarray:
    """A wave of unit amplitude at the given phases, in cycles (1.0 = one period), starting upward."""
    fraction = np.mod(phase_cycles, 1.0)
    if shape == "sine":
        return np.sin(2.0 * np.pi * fraction)
    if shape == "square":
        return np.where(fraction < 0.5, 1.0, -1.0)
    if shape == "triangle":
        return 4.0 * np.abs(np.mod(fraction - 0.25, 1.0) - 0.5) - 1.0
    raise ValueError(f"unknown waveform {shape!r}; allowed: square, sine, triangle")
