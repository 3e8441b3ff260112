"""The fish ODE's two step-by-step schemes beside its exact one: semi-implicit and backward Euler (seed 001).

Each advances servo, fin and body one step h under a held command c, in that order, each stage using the
newest values of the stages before it. A step is a pure function of a `Stage` (servo, fin, fin rate, position,
speed, thrust per mass) to the next, whose fields are floats (one fish: numpy scalars, no array overhead) or
arrays (B,) (a batch of fish, `bioswim.robots.fish_ode.BatchIntegrator`), with the same arithmetic:

* semi-implicit (symplectic) Euler: a stage's rate from its state at the step's start, then its position from
  the new rate: φ ← φ + h Ω tanh((c − φ)/Δ); α' ← α' + h α''(α, α', φ); α ← α + h α'; the thrust −Ct α'' α at
  the new α; v ← v + h (thrust − drag(v)); x ← x + h v.
* backward Euler, the paper's simulator ("updated using the backward Euler integration scheme"): every rate at
  the step's end. The servo's monotone equation φ₊ = φ + h Ω tanh((c − φ₊)/Δ) is solved by Newton's method; the
  fin's linear one in closed form; the body's quadratic drag in closed form for the relative speed
  r₊ = v₊ + U: r₊ + h (Cd/m) |r₊| r₊ = v + U + h thrust₊.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

NEWTON_STEPS = 8  # for the servo's backward-Euler equation: near its root each step doubles the correct digits


class Stage(NamedTuple):
    """The fish's state between two steps: floats for one fish, arrays (B,) for a batch."""

    servo: float | np.ndarray  # φ (rad)
    fin: float | np.ndarray  # α (rad)
    fin_rate: float | np.ndarray  # α' (rad/s)
    position: float | np.ndarray  # x (m)
    speed: float | np.ndarray  # x' (m/s)
    thrust: float | np.ndarray  # −Ct α'' α / m (m/s²)


def semi_implicit_euler_step(state: Stage, command, c) -> Stage:
    """One semi-implicit Euler step under the held command (`c`: the model's `FishCoefficients`)."""
    h = c.step
    servo = state.servo + h * c.servo_speed * np.tanh((command - state.servo) / c.servo_smoothing)
    fin_accel = -c.fin_damping * state.fin_rate - c.fin_stiffness * (state.fin - c.fin_gain * servo)
    fin_rate = state.fin_rate + h * fin_accel
    fin = state.fin + h * fin_rate
    thrust = -c.thrust_over_mass * fin_accel * fin
    relative = state.speed + c.flow_speed
    speed = state.speed + h * (thrust - c.drag_over_mass * np.abs(relative) * relative)
    return Stage(servo, fin, fin_rate, state.position + h * speed, speed, thrust)


def backward_servo(servo, command, c):
    """φ₊ with φ₊ − φ − h Ω tanh((c − φ₊)/Δ) = 0 (increasing in φ₊: one root), by Newton's method from c."""
    gain = c.step * c.servo_speed
    guess = command
    for _ in range(NEWTON_STEPS):
        tanh = np.tanh((command - guess) / c.servo_smoothing)
        residual = guess - servo - gain * tanh
        slope = 1.0 + gain * (1.0 - tanh * tanh) / c.servo_smoothing
        guess = guess - residual / slope
    return guess


def backward_euler_step(state: Stage, command, c) -> Stage:
    """One backward Euler step under the held command (`c`: the model's `FishCoefficients`)."""
    h = c.step
    servo = backward_servo(state.servo, command, c)
    # α'₊ = α' + h (−ξω0 α'₊ − ω0² (α + h α'₊ − λ φ₊)), α₊ = α + h α'₊
    fin_rate = (state.fin_rate - h * c.fin_stiffness * (state.fin - c.fin_gain * servo)) / (
        1.0 + h * c.fin_damping + h * h * c.fin_stiffness
    )
    fin_accel = (fin_rate - state.fin_rate) / h
    fin = state.fin + h * fin_rate
    thrust = -c.thrust_over_mass * fin_accel * fin
    # r₊ + a |r₊| r₊ = b with a = h Cd/m ≥ 0: r₊ = sign(b) (√(1 + 4 a |b|) − 1) / (2a)
    a = h * c.drag_over_mass
    b = state.speed + c.flow_speed + h * thrust
    speed = np.sign(b) * (np.sqrt(1.0 + 4.0 * a * np.abs(b)) - 1.0) / (2.0 * a) - c.flow_speed
    return Stage(servo, fin, fin_rate, state.position + h * speed, speed, thrust)


STEPS = {"backward_euler": backward_euler_step, "semi_implicit_euler": semi_implicit_euler_step}
