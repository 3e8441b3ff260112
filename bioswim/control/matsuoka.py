"""Matsuoka's two-neuron CPG in a head→tail chain: the µBot's gait generator (seed 003, §III, eq. 1, Table I).

Each module holds two mutually inhibiting neurons (eq. 1, τ1 = τ2 = τ); β (adaptation, 4.5) and μ (mutual
inhibition, 3) are fixed, and τ, the chain weights ω_i,i−1 and the stimuli u_i are learned through the paper's
vector v = [100τ, 100ω21/τ, ..., u1/τ, ...] (§IV.A). Integration is second-order exponential time differencing
(ETD2): each neuron's linear part exactly, its firing-rate drive extrapolated linearly; steps above 0.25 τ are
refused. The symmetry of the two neurons is broken deterministically. `docs/algorithms.md` gives the equations,
the integrator's accuracy against explicit Euler and the start-up.
"""

from __future__ import annotations

from typing import Annotated

import numpy as np
from numpy.lib.stride_tricks import as_strided
from pydantic import Field

from bioswim.quantities import Coefficient, Voltage

# largest step, as a fraction of τ, at which ETD2 keeps the frequency within 1%
MAX_STEP_OVER_TAU = 0.25
# neuron 1's potential at t = 0, as a fraction of its stimulus: what breaks the two neurons' symmetry
INITIAL_KICK = 0.15


class MatsuokaCPG:
    """A chain of Matsuoka oscillators, head to tail, simulated for a batch of parameter sets at once."""

    def __init__(
        self,
        modules: Annotated[int, Field(ge=1)] = 4,
        adaptation: Coefficient = 4.5,
        inhibition: Coefficient = 3.0,
        voltage_gain_v: Voltage = 37.5,
        voltage_limit_v: Voltage = 12.0,
    ) -> None:
        # voltage_gain_v: coil volts per unit of output y1 − y2. A free oscillator's output peaks at ≈ 0.32 u, so
        # 37.5 V puts a unit stimulus (u* = u/τ ≈ 17 at the paper's 3.9 Hz) at the 12 V bound: larger stimuli
        # saturate, as the paper's three posterior actuators did, and u ≈ 0.83 gives the anterior one's ≈ 10 V.
        self.modules = modules
        self.adaptation = adaptation
        self.inhibition = inhibition
        self.voltage_gain_v = voltage_gain_v
        self.voltage_limit_v = voltage_limit_v

    def natural_frequency_hz(self, tau_s: np.ndarray | float) -> np.ndarray:
        """Matsuoka's (2011) approximate frequency of a free oscillator, √((2β − μ)/μ)/(2πτ) when τ1 = τ2 = τ."""
        ratio = (2.0 * self.adaptation - self.inhibition) / self.inhibition
        return np.sqrt(ratio) / (2.0 * np.pi * np.asarray(tau_s, dtype=float))

    def simulate(
        self, tau_s: np.ndarray, weights: np.ndarray, stimuli: np.ndarray, dt_s: float, steps: int
    ) -> np.ndarray:
        """Outputs y1 − y2 of each module, shape (B, steps, n), at t = 0, dt, ..., for B parameter sets.

        tau_s (s) has shape (B,); weights (B, n − 1) holds [ω21, ω32, ...], each module's weight on the rates of
        the module ahead of it; stimuli (B, n) holds [u1, ..., un].
        """
        tau_s, weights, stimuli = self._checked(tau_s, weights, stimuli, dt_s, steps)
        batch, neurons = stimuli.shape[0], 2 * self.modules
        width = 3 * neurons + 1  # one row of the history: U, V, y (neuron 2i + j is module i's neuron j), 1
        step_matrix = self._step_matrix(tau_s, weights, stimuli, dt_s)
        # row 0 stands for the step before t = 0 (a copy of t = 0), so that the first step extrapolates nothing
        history = np.empty((batch, steps + 1, width))
        history[:, :, -1] = 1.0
        history[:, :2] = self._initial_row(stimuli)[:, None, :]
        # views indexed by step, so that the loop does no slicing: rows k − 1 and k side by side (contiguous per
        # batch member), the state U, V of row k, its potentials U and its rates y
        row_stride, batch_stride, item = history.strides[1], history.strides[0], history.strides[2]
        last_two = as_strided(
            history, (steps, batch, 2 * width, 1), (row_stride, batch_stride, item, item), writeable=False
        )
        states = np.moveaxis(history[:, :, : 2 * neurons], 1, 0)[..., None]
        potentials = np.moveaxis(history[:, :, :neurons], 1, 0)
        rates = np.moveaxis(history[:, :, 2 * neurons : 3 * neurons], 1, 0)
        for k in range(1, steps):
            np.matmul(step_matrix, last_two[k - 1], out=states[k + 1])
            np.maximum(potentials[k + 1], 0.0, out=rates[k + 1])
        return np.ascontiguousarray(np.moveaxis(rates[1:, :, 0::2] - rates[1:, :, 1::2], 0, 1))

    def voltages(self, outputs: np.ndarray) -> np.ndarray:
        """Coil voltages (V) of CPG outputs: the outputs times the gain, clipped at ± the voltage limit."""
        return np.clip(
            self.voltage_gain_v * np.asarray(outputs, dtype=float), -self.voltage_limit_v, self.voltage_limit_v
        )

    def _checked(self, tau_s, weights, stimuli, dt_s: float, steps: int):
        """The parameters as float arrays of consistent shapes; ValueError on anything the integrator cannot take."""
        tau_s = np.asarray(tau_s, dtype=float)
        stimuli = np.asarray(stimuli, dtype=float)
        weights = np.asarray(weights, dtype=float)
        batch, n = tau_s.shape[0] if tau_s.ndim == 1 else -1, self.modules
        if stimuli.shape != (batch, n) or weights.shape != (batch, n - 1):
            raise ValueError(
                f"expected tau_s (B,), weights (B, {n - 1}), stimuli (B, {n}); "
                f"got {tau_s.shape}, {weights.shape}, {stimuli.shape}"
            )
        if not (np.all(np.isfinite(tau_s)) and np.all(np.isfinite(weights)) and np.all(np.isfinite(stimuli))):
            raise ValueError("CPG parameters must be finite")
        if not (dt_s > 0 and steps >= 1):
            raise ValueError(f"need dt_s > 0 and steps >= 1; got dt_s={dt_s}, steps={steps}")
        if np.any(tau_s <= 0) or np.any(dt_s / tau_s > MAX_STEP_OVER_TAU):
            raise ValueError(
                f"every τ must be positive and at least dt_s/{MAX_STEP_OVER_TAU} = {dt_s / MAX_STEP_OVER_TAU:.3g} s "
                f"for an accurate integration; got min τ = {tau_s.min():.3g} s"
            )
        return tau_s, weights, stimuli

    def _initial_row(self, stimuli: np.ndarray) -> np.ndarray:
        """History row at t = 0: neuron 1 of each module at INITIAL_KICK·max(u, 0), everything else at rest."""
        batch, neurons = stimuli.shape[0], 2 * self.modules
        row = np.zeros((batch, 3 * neurons + 1))
        row[:, 0:neurons:2] = INITIAL_KICK * np.maximum(stimuli, 0.0)
        row[:, 2 * neurons : 3 * neurons] = np.maximum(row[:, :neurons], 0.0)
        row[:, -1] = 1.0
        return row

    def _synaptic_matrix(self, weights: np.ndarray) -> np.ndarray:
        """Per batch, the (2n, 2n) matrix of the rates' input to each U: −μ from the partner, ω from upstream."""
        batch, neurons = weights.shape[0], 2 * self.modules
        matrix = np.zeros((batch, neurons, neurons))
        neuron = np.arange(neurons)
        matrix[:, neuron, neuron ^ 1] = -self.inhibition
        downstream = np.arange(2, neurons)
        matrix[:, downstream, downstream - 2] = np.repeat(weights, 2, axis=1)
        return matrix

    def _step_matrix(self, tau_s: np.ndarray, weights: np.ndarray, stimuli: np.ndarray, dt_s: float) -> np.ndarray:
        """Per batch, the (2n·2, 2·width) ETD2 map from the history rows k − 1 and k to U, V at step k + 1."""
        neurons = 2 * self.modules
        width = 3 * neurons + 1
        h = (dt_s / tau_s)[:, None, None]
        decay, held, ramp, adapted_held, adapted_ramp = etd2_weights(h)
        synapses = self._synaptic_matrix(weights)
        identity = np.eye(neurons)
        beta = self.adaptation
        matrix = np.zeros((len(tau_s), 2 * neurons, 2 * width))
        previous_rates = slice(2 * neurons, 3 * neurons)
        potentials_now, adaptations_now, rates_now = (
            slice(width + s * neurons, width + (s + 1) * neurons) for s in range(3)
        )
        potential_rows, adaptation_rows = slice(0, neurons), slice(neurons, 2 * neurons)
        matrix[:, potential_rows, potentials_now] = decay * identity
        matrix[:, potential_rows, adaptations_now] = -beta * h * decay * identity
        matrix[:, potential_rows, rates_now] = (held + ramp) * synapses - beta * (
            adapted_held + adapted_ramp
        ) * identity
        matrix[:, potential_rows, previous_rates] = -ramp * synapses + beta * adapted_ramp * identity
        matrix[:, potential_rows, -1] = held[:, :, 0] * np.repeat(stimuli, 2, axis=1)
        matrix[:, adaptation_rows, adaptations_now] = decay * identity
        matrix[:, adaptation_rows, rates_now] = (held + ramp) * identity
        matrix[:, adaptation_rows, previous_rates] = -ramp * identity
        return matrix


def etd2_weights(h: np.ndarray) -> tuple[np.ndarray, ...]:
    """Exact step weights of x' = −x + f for a step h (in units of τ), f held or ramping, and of the adaptation path.

    Returns e^−h; ∫e^−(h−s)ds and ∫e^−(h−s)s ds / h (the weights of a held and of a ramping input, slope per step);
    ∫e^−(h−s)(h−s)ds and ∫e^−(h−s)(h−s)s ds / h (the same for an input that reaches U through V's response).
    """
    decay = np.exp(-h)
    shortfall = np.expm1(-h)  # e^−h − 1, exact for small h
    held = -shortfall
    ramp = (h + shortfall) / h
    adapted_held = -shortfall - h * decay
    adapted_ramp = (h * adapted_held + 2.0 * shortfall + decay * h * (h + 2.0)) / h
    return decay, held, ramp, adapted_held, adapted_ramp


def cpg_parameters(learned: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """τ (s), weights ω and stimuli u from the paper's learned vector(s) v = [100τ, 100ω/τ ..., u/τ ...] (2n,)."""
    learned = np.asarray(learned, dtype=float)
    if learned.shape[-1] % 2:
        raise ValueError(f"a learned vector has 2n components; got {learned.shape[-1]}")
    n = learned.shape[-1] // 2
    tau_s = learned[..., 0] / 100.0
    weights = learned[..., 1:n] * tau_s[..., None] / 100.0
    stimuli = learned[..., n:] * tau_s[..., None]
    return tau_s, weights, stimuli


def learned_vector(tau_s: np.ndarray, weights: np.ndarray, stimuli: np.ndarray) -> np.ndarray:
    """The paper's learned vector v = [100τ, 100ω/τ ..., u/τ ...] of τ (s), weights ω and stimuli u."""
    tau_s = np.asarray(tau_s, dtype=float)
    scale = tau_s[..., None]
    return np.concatenate([100.0 * scale, 100.0 * np.asarray(weights) / scale, np.asarray(stimuli) / scale], axis=-1)
