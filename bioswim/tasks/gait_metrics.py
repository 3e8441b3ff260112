"""Gait metrics of an episode, from its command or state sequence: what a task measures."""

from __future__ import annotations

import numpy as np


def bang_bang_fraction(normalized_commands: np.ndarray, tolerance: float = 0.05) -> float:
    """Fraction of samples at which the command sits at ±Φ, i.e. |φc/Φ| ≥ 1 − tolerance."""
    commands = np.asarray(normalized_commands, dtype=float)
    if commands.size == 0:
        return float("nan")
    return float(np.mean(np.abs(commands) >= 1.0 - tolerance))


def window_start(times_s: np.ndarray, start_s: float) -> int:
    """The index of the first sample at or after start_s: where a measurement window begins."""
    return int(np.searchsorted(times_s, start_s))


def mean_speed(positions_m: np.ndarray, times_s: np.ndarray, start_s: float) -> float:
    """Mean speed over [start_s, end] as distance over time (m/s), exact for any sampling."""
    start = window_start(times_s, start_s)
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


def fundamental(signal: np.ndarray, dt_s: float, frequency_hz: float) -> tuple[float, float]:
    """Amplitude and peak phase (cycles in [0, 1)) of the signal's component at frequency_hz (least squares).

    The phase is where, within a cycle that starts at t = 0, the fitted sinusoid A cos(2π (f t − phase)) peaks.
    """
    values = np.asarray(signal, dtype=float)
    angle = 2.0 * np.pi * frequency_hz * dt_s * np.arange(values.size)
    basis = np.column_stack([np.cos(angle), np.sin(angle), np.ones_like(angle)])
    (c, s, _), *_ = np.linalg.lstsq(basis, values, rcond=None)
    return float(np.hypot(c, s)), float(np.mod(np.arctan2(s, c) / (2.0 * np.pi), 1.0))


def phase_lags(phases: np.ndarray) -> np.ndarray:
    """Lag (cycles, in (−0.5, 0.5]) of each signal's peak behind the one before it."""
    lags = np.mod(np.diff(np.asarray(phases, dtype=float)) + 0.5, 1.0) - 0.5
    return np.where(lags == -0.5, 0.5, lags)


def is_backward_travelling_wave(phases: np.ndarray) -> bool:
    """True when the peaks run head to tail: each joint peaks after the one in front of it (lag in (0, 0.5))."""
    lags = phase_lags(phases)
    return bool(np.all((lags > 0) & (lags < 0.5)))
