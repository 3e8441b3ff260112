"""The fish ODE's two step-by-step schemes beside its exact one: semi-implicit and backward Euler (seed 001).

Each advances servo, fin and body one step h under a held command c, in that order, each stage using the
newest values of the stages before it, in place on a batch of fish: an object with the arrays (B,) `servo`,
`fin`, `fin_rate`, `position`, `speed` and `thrust` (per mass), as `bioswim.robots.fish_ode.BatchIntegrator`:

* semi-implicit (symplectic) Euler: a stage's rate from its state at the step's start, then its position from
  the new rate: φ ← φ + h Ω tanh((c − φ)/Δ); α' ← α' + h α''(α, α', φ); α ← α + h α'; the thrust −Ct α'' α at
  the new α; v ← v + h (thrust − drag(v)); x ← x + h v.
* backward Euler, the paper's simulator ("updated using the backward Euler integration scheme"): every rate at
  the step's end. The servo's monotone equation φ₊ = φ + h Ω tanh((c − φ₊)/Δ) is solved by Newton's method; the
  fin's linear one in closed form; the body's quadratic drag in closed form for the relative speed
  r₊ = v₊ + U: r₊ + h (Cd/m) |r₊| r₊ = v + U + h thrust₊.
"""

from __future__ import annotations

import numpy as np

NEWTON_STEPS = 8  # for the servo's backward-Euler equation: near its root each step doubles the correct digits


def semi_implicit_euler_step(state, command: np.ndarray, c) -> None:
    """One semi-implicit Euler step of every fish (`c`: the model's `FishCoefficients`)."""
    h, servo_speed = c.step, c.servo_speed
    state.servo += h * servo_speed * np.tanh((command - state.servo) / c.servo_smoothing)
    fin_accel = -c.fin_damping * state.fin_rate - c.fin_stiffness * (state.fin - c.fin_gain * state.servo)
    state.fin_rate += h * fin_accel
    state.fin += h * state.fin_rate
    state.thrust[:] = -c.thrust_over_mass * fin_accel * state.fin
    relative = state.speed + c.flow_speed
    state.speed += h * (state.thrust - c.drag_over_mass * np.abs(relative) * relative)
    state.position += h * state.speed


def backward_servo(servo: np.ndarray, command: np.ndarray, c) -> np.ndarray:
    """φ₊ with φ₊ − φ − h Ω tanh((c − φ₊)/Δ) = 0 (increasing in φ₊: one root), by Newton's method from c."""
    gain = c.step * c.servo_speed
    guess = np.array(command, dtype=float)
    for _ in range(NEWTON_STEPS):
        tanh = np.tanh((command - guess) / c.servo_smoothing)
        residual = guess - servo - gain * tanh
        slope = 1.0 + gain * (1.0 - tanh**2) / c.servo_smoothing
        guess = guess - residual / slope
    return guess


def backward_euler_step(state, command: np.ndarray, c) -> None:
    """One backward Euler step of every fish (`c`: the model's `FishCoefficients`)."""
    h = c.step
    state.servo[:] = backward_servo(state.servo, command, c)
    # α'₊ = α' + h (−ξω0 α'₊ − ω0² (α + h α'₊ − λ φ₊)), α₊ = α + h α'₊
    new_rate = (state.fin_rate - h * c.fin_stiffness * (state.fin - c.fin_gain * state.servo)) / (
        1.0 + h * c.fin_damping + h * h * c.fin_stiffness
    )
    fin_accel = (new_rate - state.fin_rate) / h
    state.fin_rate[:] = new_rate
    state.fin += h * new_rate
    state.thrust[:] = -c.thrust_over_mass * fin_accel * state.fin
    # r₊ + a |r₊| r₊ = b with a = h Cd/m ≥ 0: r₊ = sign(b) (√(1 + 4 a |b|) − 1) / (2a)
    a = h * c.drag_over_mass
    b = state.speed + c.flow_speed + h * state.thrust
    relative = np.sign(b) * (np.sqrt(1.0 + 4.0 * a * np.abs(b)) - 1.0) / (2.0 * a)
    state.speed[:] = relative - c.flow_speed
    state.position += h * state.speed


STEPS = {"backward_euler": backward_euler_step, "semi_implicit_euler": semi_implicit_euler_step}
