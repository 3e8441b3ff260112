"""The robotic fish of seed 001 as an ODE: servo, elastic fin and body moving along one axis.

Equations (paper eq. 2-5), SI units, angles in radians:

    servo   φ' = Ω tanh((φc − φ) / Δ)
    fin     α'' + ξ ω0 α' + ω0² (α − λ φ) = 0
    body    m x'' = −Cd |x' + U| (x' + U) − Ct α'' α

x is the position in the tunnel frame (positive upstream) and U the speed of the opposing flow, so the water
drags the body with its speed relative to the water, x' + U.

Each integration step holds the command φc, as a servo does between two commands. Over a step the servo is
solved exactly (with s = sinh((φc − φ)/Δ), s' = −(Ω/Δ) s), the linear fin oscillator exactly for a fin command
that varies linearly between the step's ends (a first-order hold, by a matrix exponential), and the body by
Heun's method. So the fin's frequency and damping do not depend on the step size.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from typing import Annotated, Literal

import numpy as np
from pydantic import Field
from scipy.linalg import expm

from bioswim.quantities import RADIAN_SPAN_MAX, AngularSpeed, Coefficient, CoefficientOrZero, Mass, Speed, SpeedOrZero
from bioswim.robots.divergence import Diverged
from bioswim.robots.fish_ode_schemes import STEPS, Stage


@dataclass(frozen=True)
class FishCoefficients:
    """Per-step constants of the discretized model, shared by the scalar and the batched paths."""

    integrator: str  # "exact", or a scheme of `bioswim.robots.fish_ode_schemes`
    servo_smoothing: float  # Δ (rad)
    servo_speed: float  # Ω (rad/s)
    servo_decay: float  # exp(−Ω h / Δ)
    fin_gain: float  # λ
    fin_stiffness: float  # ω0² (1/s²)
    fin_damping: float  # ξ ω0 (1/s)
    thrust_over_mass: float  # Ct / m
    drag_over_mass: float  # Cd / m
    flow_speed: float  # U (m/s)
    step: float  # h (s)
    # exact fin update: [α, α'] ← transition [α, α'] + hold (λ φ0) + ramp (λ (φ1 − φ0))
    transition: tuple[tuple[float, float], tuple[float, float]]
    hold: tuple[float, float]
    ramp: tuple[float, float]


@functools.lru_cache(maxsize=256)  # a sweep builds many fish with the same fin (and a 4×4 expm is 2 ms)
def fin_step_matrices(omega0: float, xi: float, step: float) -> tuple[tuple, tuple, tuple]:
    """Exact one-step update of the fin oscillator for a fin command that is linear over the step."""
    generator = np.zeros((4, 4))
    generator[0, 1] = step
    generator[1, 0] = -(omega0**2) * step
    generator[1, 1] = -xi * omega0 * step
    generator[1, 2] = omega0**2 * step
    generator[2, 3] = 1.0
    flow = expm(generator)
    return tuple(map(tuple, flow[:2, :2].tolist())), tuple(flow[:2, 2].tolist()), tuple(flow[:2, 3].tolist())


class FishODE:
    """Servo-driven elastic fin on a body that swims against a flow (seed 001, eq. 2-5)."""

    # the readouts a task records, in order (each a method of the same name)
    READOUTS = ("position", "forward_speed", "fin_angle", "fin_rate", "servo_angle", "thrust_per_mass")

    def __init__(
        self,
        *,
        fin_gain: Coefficient,
        servo_speed_rad_s: AngularSpeed,
        servo_smoothing_rad: Annotated[float, Field(ge=0.01, le=RADIAN_SPAN_MAX)],
        fin_natural_frequency_rad_s: AngularSpeed,
        fin_damping: Coefficient,
        thrust_coefficient: CoefficientOrZero,
        drag_coefficient: Coefficient,
        mass_kg: Mass,
        flow_speed_m_s: SpeedOrZero,
        command_limit_deg: Annotated[float, Field(gt=0, le=90)],
        timestep_s: Annotated[float, Field(gt=0, le=0.1)],
        integrator: Literal["exact", "backward_euler", "semi_implicit_euler"],
        speed_bound_m_s: Speed,
    ) -> None:
        self.command_limit_rad = math.radians(command_limit_deg)
        self.mass_kg = mass_kg
        self.timestep_s = timestep_s
        self.speed_bound_m_s = speed_bound_m_s
        transition, hold, ramp = fin_step_matrices(fin_natural_frequency_rad_s, fin_damping, timestep_s)
        self.coefficients = FishCoefficients(
            integrator=integrator,
            servo_smoothing=servo_smoothing_rad,
            servo_speed=servo_speed_rad_s,
            servo_decay=math.exp(-servo_speed_rad_s * timestep_s / servo_smoothing_rad),
            fin_gain=fin_gain,
            fin_stiffness=fin_natural_frequency_rad_s**2,
            fin_damping=fin_damping * fin_natural_frequency_rad_s,
            thrust_over_mass=thrust_coefficient / mass_kg,
            drag_over_mass=drag_coefficient / mass_kg,
            flow_speed=flow_speed_m_s,
            step=timestep_s,
            transition=transition,
            hold=hold,
            ramp=ramp,
        )
        self.reset()

    def reset(self, rng: np.random.Generator | None = None) -> None:
        """Put the fish at rest at x = 0 with the fin straight (the model has no randomness)."""
        del rng
        self.set_state()

    def set_state(
        self, servo_rad: float = 0.0, fin_rad: float = 0.0, fin_rate_rad_s: float = 0.0, speed_m_s: float = 0.0
    ) -> None:
        """Place the fish in a given state at x = 0 (an initial condition)."""
        self._servo, self._fin, self._fin_rate = servo_rad, fin_rad, fin_rate_rad_s
        self._position, self._speed = 0.0, speed_m_s
        c = self.coefficients
        fin_accel = -c.fin_damping * fin_rate_rad_s - c.fin_stiffness * (fin_rad - c.fin_gain * servo_rad)
        self._thrust = -c.thrust_over_mass * fin_accel * fin_rad

    def step(self, command_rad: float, nstep: int = 1) -> None:
        """Hold the servo command φc (clipped to the servo's range) for nstep integration steps."""
        c = self.coefficients
        limit = self.command_limit_rad
        command = min(max(command_rad, -limit), limit)
        if c.integrator != "exact":
            self._step_scheme(command, nstep)
            return
        (t00, t01), (t10, t11) = c.transition
        h0, h1 = c.hold
        r0, r1 = c.ramp
        servo, fin, fin_rate = self._servo, self._fin, self._fin_rate
        position, speed, thrust = self._position, self._speed, self._thrust
        half = 0.5 * c.step
        for _ in range(nstep):
            error = command - servo
            new_servo = command - c.servo_smoothing * math.asinh(math.sinh(error / c.servo_smoothing) * c.servo_decay)
            fin_command = c.fin_gain * servo
            fin_ramp = c.fin_gain * (new_servo - servo)
            fin, fin_rate = (
                t00 * fin + t01 * fin_rate + h0 * fin_command + r0 * fin_ramp,
                t10 * fin + t11 * fin_rate + h1 * fin_command + r1 * fin_ramp,
            )
            servo = new_servo
            fin_accel = -c.fin_damping * fin_rate - c.fin_stiffness * (fin - c.fin_gain * servo)
            new_thrust = -c.thrust_over_mass * fin_accel * fin
            relative = speed + c.flow_speed
            accel = thrust - c.drag_over_mass * abs(relative) * relative
            guess = relative + c.step * accel
            new_accel = new_thrust - c.drag_over_mass * abs(guess) * guess
            new_speed = speed + half * (accel + new_accel)
            position += half * (speed + new_speed)
            speed, thrust = new_speed, new_thrust
        self._servo, self._fin, self._fin_rate = servo, fin, fin_rate
        self._position, self._speed, self._thrust = position, speed, thrust
        if not abs(speed) <= self.speed_bound_m_s:  # also catches NaN
            raise Diverged(f"forward speed {speed!r} m/s left the bound ±{self.speed_bound_m_s} m/s")

    def _step_scheme(self, command: float, nstep: int) -> None:
        """The scalar step by one of the step-by-step schemes, on numpy scalars."""
        state = Stage(self._servo, self._fin, self._fin_rate, self._position, self._speed, self._thrust)
        step = STEPS[self.coefficients.integrator]
        with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
            for _ in range(nstep):
                state = step(state, np.float64(command), self.coefficients)
        self._servo, self._fin, self._fin_rate, self._position, self._speed, self._thrust = map(float, state)
        if not abs(self._speed) <= self.speed_bound_m_s:  # also catches NaN
            raise Diverged(f"forward speed {self._speed!r} m/s left the bound ±{self.speed_bound_m_s} m/s")

    def position(self) -> float:
        """Body position x along the tunnel, upstream positive (m)."""
        return self._position

    def forward_speed(self) -> float:
        """Body speed x' over the ground, upstream positive (m/s)."""
        return self._speed

    def fin_angle(self) -> float:
        """Fin deflection α (rad)."""
        return self._fin

    def fin_rate(self) -> float:
        """Fin angular velocity α' (rad/s)."""
        return self._fin_rate

    def servo_angle(self) -> float:
        """Servo angle φ (rad)."""
        return self._servo

    def thrust_per_mass(self) -> float:
        """Instantaneous thrust −Ct α'' α divided by the mass (m/s²)."""
        return self._thrust

    def rollout(self, controls_rad: np.ndarray, nstep: int = 1) -> dict[str, np.ndarray]:
        """Simulate B fish from rest under servo commands (B, T, 1), each held nstep steps.

        Returns arrays of shape (B, T) sampled at the end of each command: position, forward_speed,
        fin_angle, fin_rate, servo_angle and thrust_per_mass. Non-finite states are left in place for
        the caller to judge (see `bioswim.robots.divergence`).
        """
        controls = np.asarray(controls_rad, dtype=float)
        if controls.ndim != 3 or controls.shape[2] != 1:
            raise ValueError(f"controls must have shape (B, T, 1), got {controls.shape}")
        commands = np.clip(controls[:, :, 0].T, -self.command_limit_rad, self.command_limit_rad)  # (T, B)
        out = BatchIntegrator(self.coefficients, commands.shape[1]).run(commands, nstep)
        return {name: values.T for name, values in out.items()}


class BatchIntegrator:
    """The scalar step of `FishODE` over B fish at once, in place on preallocated numpy arrays."""

    def __init__(self, coefficients: FishCoefficients, batch: int) -> None:
        self.c = coefficients
        # fin state and its inputs as the rows of one array, so that the exact fin update is one matmul
        self.fin_inputs = np.zeros((4, batch))  # α, α', λ φ0, λ (φ1 − φ0)
        self.fin_update = np.column_stack([np.array(coefficients.transition), coefficients.hold, coefficients.ramp])
        self.fin, self.fin_rate = self.fin_inputs[0], self.fin_inputs[1]
        self.servo, self.position, self.speed, self.thrust = (np.zeros(batch) for _ in range(4))
        self._next_fin = np.empty((2, batch))
        self._scratch = [np.empty(batch) for _ in range(4)]

    def run(self, commands: np.ndarray, nstep: int) -> dict[str, np.ndarray]:
        """Integrate every row of commands (T, B) for nstep steps and record the state after each."""
        names = FishODE.READOUTS
        sources = (self.position, self.speed, self.fin, self.fin_rate, self.servo, self.thrust)
        out = {name: np.empty(commands.shape) for name in names}
        targets = [out[name] for name in names]
        with np.errstate(over="ignore", invalid="ignore"):
            for i, command in enumerate(commands):
                for _ in range(nstep):
                    self.step(command)
                for target, source in zip(targets, sources, strict=True):
                    target[i] = source
        return out

    def step(self, command: np.ndarray) -> None:
        """One integration step of every fish under its held command (B,), by the model's integrator."""
        c = self.c
        if c.integrator != "exact":
            state = Stage(self.servo, self.fin, self.fin_rate, self.position, self.speed, self.thrust)
            for target, value in zip(state, STEPS[c.integrator](state, command, c), strict=True):
                target[...] = value
            return
        a, b, d, e = self._scratch
        servo, fin_command, fin_ramp = self.servo, self.fin_inputs[2], self.fin_inputs[3]
        # servo, exact: a ← command − Δ asinh(sinh((command − servo)/Δ) decay)
        np.subtract(command, servo, out=a)
        a *= 1.0 / c.servo_smoothing
        np.sinh(a, out=a)
        a *= c.servo_decay
        np.arcsinh(a, out=a)
        a *= -c.servo_smoothing
        a += command
        # fin, exact for a fin command linear over the step
        np.multiply(servo, c.fin_gain, out=fin_command)
        np.subtract(a, servo, out=fin_ramp)
        fin_ramp *= c.fin_gain
        np.matmul(self.fin_update, self.fin_inputs, out=self._next_fin)
        self.fin_inputs[:2] = self._next_fin
        servo[:] = a
        # thrust per mass at the step's end, −(Ct/m) α'' α with α'' from the fin equation: e ← new thrust
        np.multiply(servo, c.fin_gain, out=b)
        np.subtract(self.fin, b, out=b)
        b *= c.fin_stiffness
        np.multiply(self.fin_rate, c.fin_damping, out=d)
        b += d
        np.multiply(b, self.fin, out=e)
        e *= c.thrust_over_mass
        # body, Heun: a ← acceleration at the start; d ← speed guess (relative); b ← acceleration at the end
        np.add(self.speed, c.flow_speed, out=b)
        np.abs(b, out=d)
        d *= b
        d *= c.drag_over_mass
        np.subtract(self.thrust, d, out=a)
        np.multiply(a, c.step, out=d)
        d += b
        np.abs(d, out=b)
        b *= d
        b *= c.drag_over_mass
        np.subtract(e, b, out=b)
        b += a
        b *= 0.5 * c.step  # b ← speed increment
        np.multiply(self.speed, c.step, out=d)  # position += h v0 + (h/2) Δv
        self.position += d
        np.multiply(b, 0.5 * c.step, out=d)
        self.position += d
        self.speed += b
        self.thrust[:] = e
