"""What the beaver's pool adds to its pitch task (seed 000): the flow its paddling stirs, and the IMU's reading.

The paper's robot swims in water its own paddling keeps changing ("continuous changes of the water flow field,
which results in the unbalanced hydrodynamic force to change the robot's posture continuously") and reads its
pitch from an attitude sensor. `FlowDisturbance` is a pitch moment that wanders as an Ornstein-Uhlenbeck
process, held over each control step; `Imu` samples the pitch on its own clock, with white noise.
"""

from __future__ import annotations

import math

import numpy as np


class FlowDisturbance:
    """A random pitch moment (N·m): an Ornstein-Uhlenbeck process of std `std_nm` and correlation time `tau_s`."""

    def __init__(self, std_nm: float, tau_s: float, step_s: float) -> None:
        self.std_nm = std_nm
        self.keep = math.exp(-step_s / tau_s)  # the exact discretization over one control step
        self.moment_nm = 0.0

    def reset(self, rng: np.random.Generator) -> float:
        """Draw the episode's first moment from the stationary distribution."""
        self.moment_nm = float(rng.normal(0.0, self.std_nm)) if self.std_nm else 0.0
        return self.moment_nm

    def advance(self, rng: np.random.Generator) -> float:
        """The moment over the next control step."""
        if self.std_nm:
            fresh = self.std_nm * math.sqrt(1.0 - self.keep**2)
            self.moment_nm = self.keep * self.moment_nm + float(rng.normal(0.0, fresh))
        return self.moment_nm


class Imu:
    """An attitude sensor: pitch samples every 1/`rate_hz` on its own clock, each with white noise `noise_rad`."""

    def __init__(self, noise_rad: float, rate_hz: float) -> None:
        self.noise_rad, self.period_s = noise_rad, 1.0 / rate_hz
        self.clock_s = 0.0  # when the sensor's first sample fell, within one period of the episode's start

    def reset(self, rng: np.random.Generator) -> None:
        """Start the sensor's clock at a random phase (it runs apart from the control loop)."""
        self.clock_s = float(rng.uniform(0.0, self.period_s))

    def age_s(self, t_s: float) -> float:
        """How old, at time t_s, the newest sample is (s)."""
        return (t_s - self.clock_s) % self.period_s

    def read(self, pitch_rad: float, rng: np.random.Generator) -> float:
        """The sample of the true pitch, with the sensor's noise (rad)."""
        return pitch_rad + (float(rng.normal(0.0, self.noise_rad)) if self.noise_rad else 0.0)
