"""Fit the servo (Ω, Δ) and fin (ω0, ξ, λ) of the fish model to fin-angle traces (seed 001, Fig. 2b).

λ is first estimated from the quasi-static samples (where the command has been constant long enough for the
fin to settle: α = λ φc), then all five parameters are refined together by bounded nonlinear least squares
(lmfit), simulating each trace's recorded command through eq. 2-4 on a step finer than the sampling interval.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import lmfit
import numpy as np

from bioswim.entries import make_robot
from bioswim.errors import ConfigError
from bioswim.fit.tables import FinTrace

# name in fit.json → (FishODE keyword, lower bound, upper bound, initial guess), SI units
FIN_PARAMETERS = {
    "lambda": ("fin_gain", 0.05, 2.0, None),
    "Omega": ("servo_speed_rad_s", 0.5, 50.0, 5.0),
    "Delta": ("servo_smoothing_rad", 0.01, 2.0, 0.3),
    "omega0": ("fin_natural_frequency_rad_s", 1.0, 100.0, 10.0),
    "xi": ("fin_damping", 0.05, 5.0, 1.0),
}


# every fitted name (fit.json) → its FishODE keyword
ROBOT_KEYS = {name: keyword for name, (keyword, *_) in FIN_PARAMETERS.items()} | {
    "Ct": "thrust_coefficient",
    "Cd": "drag_coefficient",
}


class FitError(RuntimeError):
    """A fit that did not converge; the message is lmfit's."""


@dataclass
class FitResult:
    """Fitted parameters {name: {value, stderr, min, max}}, the residual, the samples and the fitted curves."""

    params: dict[str, dict[str, float | None]]
    residual_rms: float
    n_samples: int
    simulated: list[np.ndarray]
    observed: dict = field(default_factory=dict)  # what the fitted model shows beside what it was fitted to


def fitted_metrics(params: dict[str, dict[str, float | None]]) -> dict[str, float | None]:
    """A run's metrics of fitted parameters: `<name>_fitted` and `<name>_stderr` of each."""
    metrics = {f"{name}_fitted": fitted["value"] for name, fitted in params.items()}
    metrics.update({f"{name}_stderr": fitted["stderr"] for name, fitted in params.items()})
    return metrics


def fin_overlay(trace: FinTrace, fitted: np.ndarray) -> dict[str, np.ndarray]:
    """A trace's command and fin angle beside the fitted model's fin (deg), for metrics.csv and its figure."""
    return {
        "t_s": trace.t,
        "command_deg": np.degrees(trace.command),
        "fin_measured_deg": np.degrees(trace.fin),
        "fin_fitted_deg": np.degrees(fitted),
    }


def uniform_step(trace: FinTrace) -> float:
    """The trace's sampling interval; the samples must be evenly spaced (within 1%)."""
    steps = np.diff(trace.t)
    step = float(np.median(steps))
    if np.max(np.abs(steps - step)) > 0.01 * step:
        raise ConfigError(f"run {trace.run}: samples must be evenly spaced in t (interval {step:g} s)")
    return step


def simulate_traces(traces: list[FinTrace], values: dict[str, float], substeps: int) -> list[np.ndarray]:
    """The model's fin angle at each trace's samples, integrated on substeps steps per sampling interval.

    The fish is at rest at a trace's first sample, and each recorded command is held until the next sample.
    """
    keywords = {FIN_PARAMETERS[name][0]: value for name, value in values.items()}
    by_step: dict[float, list[int]] = {}
    for index, trace in enumerate(traces):
        by_step.setdefault(round(uniform_step(trace), 9), []).append(index)
    simulated: list[np.ndarray] = [np.empty(0)] * len(traces)
    for step, indices in by_step.items():
        robot = make_robot("fish_ode", **keywords, command_limit_deg=90.0, timestep_s=step / substeps)
        length = max(len(traces[i].t) for i in indices)
        commands = np.empty((length - 1, len(indices)))
        for column, i in enumerate(indices):
            command = traces[i].command[:-1]
            commands[:, column] = np.pad(command, (0, length - 1 - len(command)), mode="edge")
        fins = robot.rollout(commands.T[:, :, None], nstep=substeps)["fin_angle"].T
        for column, i in enumerate(indices):
            simulated[i] = np.concatenate([[0.0], fins[: len(traces[i].t) - 1, column]])
    return simulated


def quasi_static_gain(traces: list[FinTrace], settle_s: float = 1.0) -> float:
    """λ from the samples at which the command has been constant for at least settle_s: α = λ φc."""
    commands, fins = [], []
    for trace in traces:
        changes = np.concatenate([[0], np.flatnonzero(np.diff(trace.command) != 0) + 1])
        since_change = trace.t - trace.t[changes[np.searchsorted(changes, np.arange(len(trace.t)), side="right") - 1]]
        settled = (since_change >= settle_s) & (trace.command != 0)
        commands.append(trace.command[settled])
        fins.append(trace.fin[settled])
    command, fin = np.concatenate(commands), np.concatenate(fins)
    if command.size < 10:
        raise ConfigError(
            f"no quasi-static samples (command constant for ≥ {settle_s:g} s): include low-frequency square-wave runs"
        )
    return float(np.dot(command, fin) / np.dot(command, command))


def fit_fin(traces: list[FinTrace], substeps: int = 4) -> FitResult:
    """Fit λ, Ω, Δ, ω0 and ξ to the traces; λ starts from its quasi-static estimate."""
    params = lmfit.Parameters()  # named by FishODE's keywords: lmfit refuses `lambda`, a Python keyword
    for name, (keyword, low, high, guess) in FIN_PARAMETERS.items():
        start = quasi_static_gain(traces) if name == "lambda" else guess
        params.add(keyword, value=float(np.clip(start, low, high)), min=low, max=high)
    names = {keyword: name for name, (keyword, *_) in FIN_PARAMETERS.items()}
    measured = np.concatenate([trace.fin for trace in traces])

    def values_of(p: lmfit.Parameters) -> dict[str, float]:
        return {names[keyword]: value for keyword, value in p.valuesdict().items()}

    def residual(p: lmfit.Parameters) -> np.ndarray:
        return np.concatenate(simulate_traces(traces, values_of(p), substeps)) - measured

    result = lmfit.minimize(residual, params, method="least_squares")
    if not result.success:
        raise FitError(f"the fin fit did not converge: {result.message}")
    fitted = {
        names[k]: {"value": p.value, "stderr": p.stderr, "min": p.min, "max": p.max} for k, p in result.params.items()
    }
    simulated = simulate_traces(traces, values_of(result.params), substeps)
    rms = float(np.sqrt(np.mean((np.concatenate(simulated) - measured) ** 2)))
    return FitResult(fitted, rms, int(measured.size), simulated)
