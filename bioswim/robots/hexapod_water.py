"""The amphibious hexapod of seed 002 under water: a 4-DOF marine-vehicle model driven by paddling legs.

Fossen's equations in surge, sway, heave and yaw (paper, underwater section), z down positive:
M ν' + C(ν) ν + D(ν) ν = τ + g, η' = J(ψ) ν, with diagonal added mass, linear and quadratic damping and the
reduced Coriolis–centripetal term of a body that neither rolls nor pitches. The legs' paddling gives the
forces and the yaw moment τ. Added masses and damping coefficients are positive numbers in the config.
`docs/models/hexapod_water.md` gives the equations, the integration and each choice with its reason.
"""

from __future__ import annotations

import math
from typing import Annotated

import numpy as np
from pydantic import Field

from bioswim.quantities import (
    CoefficientOrZero,
    Force,
    Inertia,
    InertiaOrZero,
    Mass,
    MassOrZero,
    SignedForce,
    Speed,
    Torque,
)
from bioswim.robots.divergence import Diverged


def wrap_to_pi(angle: float) -> float:
    """An angle wrapped to (−π, π]."""
    return math.pi - (math.pi - angle) % (2.0 * math.pi)


class HexapodWater:
    """4-DOF underwater model of the amphibious hexapod (seed 002): surge, sway, heave, yaw."""

    # the readouts a task records, in order (each a method of the same name)
    READOUTS = ("pose", "body_velocity")

    def __init__(
        self,
        *,
        mass_kg: Mass,
        inertia_z_kg_m2: Inertia,
        added_mass_surge_kg: MassOrZero,
        added_mass_sway_kg: MassOrZero,
        added_mass_heave_kg: MassOrZero,
        added_inertia_yaw_kg_m2: InertiaOrZero,
        linear_damping_surge_n_s_m: CoefficientOrZero,
        linear_damping_sway_n_s_m: CoefficientOrZero,
        linear_damping_heave_n_s_m: CoefficientOrZero,
        linear_damping_yaw_n_m_s: CoefficientOrZero,
        quadratic_damping_surge_n_s2_m2: CoefficientOrZero,
        quadratic_damping_sway_n_s2_m2: CoefficientOrZero,
        quadratic_damping_heave_n_s2_m2: CoefficientOrZero,
        quadratic_damping_yaw_n_m_s2: CoefficientOrZero,
        thrust_limit_surge_n: Force,
        thrust_limit_sway_n: Force,
        thrust_limit_heave_n: Force,
        thrust_limit_yaw_n_m: Torque,
        net_buoyancy_n: SignedForce,
        current_speed_m_s: Annotated[float, Field(ge=0, le=1)],
        current_heading_deg: Annotated[float, Field(ge=-360, le=360)] | None,
        thrust_ripple_fraction: Annotated[float, Field(ge=0, le=1)],
        paddle_frequency_hz: Annotated[float, Field(gt=0, le=20)],
        yaw_rate_noise_rad_s: Annotated[float, Field(ge=0, le=10)],
        timestep_s: Annotated[float, Field(gt=0, le=0.1)],
        speed_bound_m_s: Speed,
    ) -> None:
        self.mass_matrix = np.array(
            [
                mass_kg + added_mass_surge_kg,
                mass_kg + added_mass_sway_kg,
                mass_kg + added_mass_heave_kg,
                inertia_z_kg_m2 + added_inertia_yaw_kg_m2,
            ]
        )
        self.linear_damping = np.array(
            [
                linear_damping_surge_n_s_m,
                linear_damping_sway_n_s_m,
                linear_damping_heave_n_s_m,
                linear_damping_yaw_n_m_s,
            ]
        )
        self.quadratic_damping = np.array(
            [
                quadratic_damping_surge_n_s2_m2,
                quadratic_damping_sway_n_s2_m2,
                quadratic_damping_heave_n_s2_m2,
                quadratic_damping_yaw_n_m_s2,
            ]
        )
        self.thrust_limit = np.array(
            [thrust_limit_surge_n, thrust_limit_sway_n, thrust_limit_heave_n, thrust_limit_yaw_n_m]
        )
        self.net_buoyancy_n = net_buoyancy_n
        self.current_speed_m_s = current_speed_m_s
        self.current_heading_rad = None if current_heading_deg is None else math.radians(current_heading_deg)
        self.thrust_ripple_fraction = thrust_ripple_fraction
        self.paddle_frequency_hz = paddle_frequency_hz
        self.yaw_rate_noise_rad_s = yaw_rate_noise_rad_s
        self.timestep_s = timestep_s
        self.speed_bound_m_s = speed_bound_m_s
        self._m = tuple(float(x) for x in self.mass_matrix)
        self._dl = tuple(float(x) for x in self.linear_damping)
        self._dq = tuple(float(x) for x in self.quadratic_damping)
        self.reset()

    def reset(
        self, rng: np.random.Generator | None = None, pose: tuple[float, float, float, float] | None = None
    ) -> None:
        """Put the robot at rest at pose η = (x, y, z, ψ) (default the origin at the surface).

        `rng` (the mission's seed; none given: seed 0) draws the current's heading when the config leaves it
        open, then the yaw-rate sensor's noise.
        """
        self._rng = rng if rng is not None else np.random.default_rng(0)
        heading = self.current_heading_rad
        if heading is None:
            heading = float(self._rng.uniform(-math.pi, math.pi))
        self.current_m_s = (self.current_speed_m_s * math.cos(heading), self.current_speed_m_s * math.sin(heading))
        x, y, z, psi = (0.0, 0.0, 0.0, 0.0) if pose is None else (float(p) for p in pose)
        self._state = [x, y, max(z, 0.0), wrap_to_pi(psi), 0.0, 0.0, 0.0, 0.0]
        self._time = 0.0
        self._thrust = (0.0, 0.0, 0.0, 0.0)

    def set_body_velocity(self, nu: np.ndarray) -> None:
        """Set the body velocity ν = [u, v, w, r] (an initial condition)."""
        self._state[4:] = [float(x) for x in np.asarray(nu, dtype=float).reshape(4)]

    def _derivative(self, s: list[float], tau: tuple[float, float, float, float]) -> list[float]:
        """Time derivative of the state [x, y, z, ψ, u, v, w, r] under the held thrust τ.

        ν = [u, v, w, r] is the velocity through the water; over ground the body also moves with the current.
        """
        _, _, _, psi, u, v, w, r = s
        m11, m22, m33, m44 = self._m
        dl, dq = self._dl, self._dq
        c, sn = math.cos(psi), math.sin(psi)
        cx, cy = self.current_m_s
        du = (tau[0] + m22 * v * r - (dl[0] + dq[0] * abs(u)) * u) / m11
        dv = (tau[1] - m11 * u * r - (dl[1] + dq[1] * abs(v)) * v) / m22
        dw = (tau[2] - self.net_buoyancy_n - (dl[2] + dq[2] * abs(w)) * w) / m33
        dr = (tau[3] - (m22 - m11) * u * v - (dl[3] + dq[3] * abs(r)) * r) / m44
        return [u * c - v * sn + cx, u * sn + v * c + cy, w, r, du, dv, dw, dr]

    def step(self, thrust: np.ndarray, nstep: int = 1) -> None:
        """Hold the thrust τ = [X, Y, Z, N] (clipped to the limits) for nstep RK4 steps.

        The paddling strokes make it pulse: each step applies τ (1 + ripple sin 2π f_paddle t), whose mean over a
        stroke cycle is τ.
        """
        tau_array = np.clip(np.asarray(thrust, dtype=float).reshape(4), -self.thrust_limit, self.thrust_limit)
        held = tuple(float(x) for x in tau_array)
        if not all(math.isfinite(x) for x in held):
            raise Diverged(f"thrust {held!r} is not finite")
        self._thrust = held
        h = self.timestep_s
        s = self._state
        f = self._derivative
        omega, ripple = 2.0 * math.pi * self.paddle_frequency_hz, self.thrust_ripple_fraction
        for _ in range(nstep):
            pulse = 1.0 + ripple * math.sin(omega * self._time)
            tau = tuple(x * pulse for x in held)
            k1 = f(s, tau)
            k2 = f([a + 0.5 * h * b for a, b in zip(s, k1, strict=True)], tau)
            k3 = f([a + 0.5 * h * b for a, b in zip(s, k2, strict=True)], tau)
            k4 = f([a + h * b for a, b in zip(s, k3, strict=True)], tau)
            s = [
                a + h / 6.0 * (b1 + 2.0 * b2 + 2.0 * b3 + b4)
                for a, b1, b2, b3, b4 in zip(s, k1, k2, k3, k4, strict=True)
            ]
            if s[2] <= 0.0:  # the surface: no rising above z = 0, no upward speed there
                s[2] = 0.0
                s[6] = max(s[6], 0.0)
            s[3] = wrap_to_pi(s[3])
            self._time += h
        self._state = s
        if not all(math.isfinite(x) for x in s):
            raise Diverged(f"state {s!r} is not finite")
        if not max(abs(x) for x in s[4:7]) <= self.speed_bound_m_s:
            raise Diverged(f"body speed {s[4:7]!r} m/s left the bound ±{self.speed_bound_m_s} m/s")

    def position(self) -> np.ndarray:
        """Horizontal position (x, y) in the inertial frame (m)."""
        return np.array(self._state[0:2])

    def depth(self) -> float:
        """Depth z below the surface, down positive (m)."""
        return self._state[2]

    def heading(self) -> float:
        """Heading ψ in (−π, π] (rad)."""
        return self._state[3]

    def pose(self) -> np.ndarray:
        """Pose η = [x, y, z, ψ] (m, m, m, rad)."""
        return np.array(self._state[0:4])

    def body_velocity(self) -> np.ndarray:
        """Body velocity through the water ν = [u, v, w, r] (m/s, m/s, m/s, rad/s); over ground in still water."""
        return np.array(self._state[4:8])

    def measured_yaw_rate(self) -> float:
        """The yaw-rate sensor's reading: r plus Gaussian noise of `yaw_rate_noise_rad_s` (rad/s)."""
        noise = self._rng.normal(0.0, self.yaw_rate_noise_rad_s) if self.yaw_rate_noise_rad_s else 0.0
        return self._state[7] + noise

    def applied_thrust(self) -> np.ndarray:
        """The clipped thrust τ commanded over the last step, before its ripple (N, N, N, N·m)."""
        return np.array(self._thrust)

    def time_s(self) -> float:
        """Simulated time since the last reset (s)."""
        return self._time

    def kinetic_energy(self) -> float:
        """Kinetic energy ½ νᵀ M ν including added mass (J)."""
        return 0.5 * sum(m * x * x for m, x in zip(self._m, self._state[4:8], strict=True))
