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


def dominant_frequency(commands: np.ndarray, dt_s: float, oversample: int = 16) -> float:
    """Frequency (Hz) of the largest peak of the command's spectrum, mean removed, refined by zero-padding."""
    signal = np.asarray(commands, dtype=float)
    signal = signal - signal.mean()
    if signal.size < 4 or not np.any(signal):
        return 0.0
    n = oversample * signal.size
    spectrum = np.abs(np.fft.rfft(signal * np.hanning(signal.size), n=n))
    spectrum[0] = 0.0
    return float(np.fft.rfftfreq(n, dt_s)[np.argmax(spectrum)])


def compare_to_square_sweep(mean_speed_m_s: float, frequency_hz: float, sweep: dict[str, np.ndarray]) -> dict:
    """A learned gait against the best square wave of a sweep of the same task: speed and frequency ratios."""
    speeds = np.asarray(sweep["mean_speed"], dtype=float)
    best = int(np.argmax(speeds))
    best_frequency = float(np.asarray(sweep["frequency_hz"], dtype=float)[best])
    return {
        "best_square_speed": float(speeds[best]),
        "best_square_frequency_hz": best_frequency,
        "speed_ratio_to_best_square": float(mean_speed_m_s / speeds[best]),
        "frequency_ratio_to_best_square": float(frequency_hz / best_frequency),
    }
