"""A scripted tripod gait for the hexapod on land (seed 002): bioswim's baseline beside the learned policies.

Two tripods (left front, right middle, left rear; and the other three) alternate half a cycle apart. Each leg's
coxa swings sinusoidally about the standing pose: forward while its femur is lifted (swing), backward with the
foot down (stance), pushing the body along +x. The gait's joint targets q*(t) are tracked through the velocity
servos with a feed-forward of their rate: command = q*'(t) + k (q*(t) − q), clipped to the servos' speed. It sees
only its joint angles and the clock: a blind gait, whose distance can only fall as the terrain gets rougher.
"""

from __future__ import annotations

import math
from typing import Annotated

import numpy as np
from pydantic import Field

from bioswim.robots.hexapod_model import LEGS

FIRST_TRIPOD = ("lf", "rm", "lr")  # swings together; the other three half a cycle later


class TripodGait:
    """Joint-velocity commands tracking an alternating tripod walk about the robot's standing pose."""

    def __init__(
        self,
        *,
        frequency_hz: Annotated[float, Field(gt=0, le=10)],
        coxa_swing_deg: Annotated[float, Field(gt=0, le=45)],
        femur_lift_deg: Annotated[float, Field(ge=0, le=90)],
        tracking_gain_per_s: Annotated[float, Field(gt=0, le=1000)],
    ) -> None:
        self.frequency_hz = frequency_hz
        self.coxa_swing_rad = math.radians(coxa_swing_deg)
        self.femur_lift_rad = math.radians(femur_lift_deg)
        self.tracking_gain_per_s = tracking_gain_per_s
        legs = [(name, side) for name, _, side, _ in LEGS]
        self._phase = np.array([0.0 if name in FIRST_TRIPOD else math.pi for name, _ in legs])
        self._forward_sign = np.array([-side for _, side in legs])  # coxa turns counter-clockwise: left forward < 0

    def targets(self, time_s: float, standing_rad: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The 18 joint targets (rad, `JOINTS` order) at `time_s` and their rates (rad/s)."""
        omega = 2 * math.pi * self.frequency_hz
        phase = omega * time_s + self._phase
        angles, rates = standing_rad.astype(float).copy(), np.zeros(len(standing_rad))
        swing = np.cos(phase) > 0  # the coxa moves forward: the leg is in the air
        angles[0::3] += self._forward_sign * self.coxa_swing_rad * np.sin(phase)
        rates[0::3] = self._forward_sign * self.coxa_swing_rad * omega * np.cos(phase)
        angles[1::3] += np.where(swing, self.femur_lift_rad * np.cos(phase), 0.0)
        rates[1::3] = np.where(swing, -self.femur_lift_rad * omega * np.sin(phase), 0.0)
        return angles, rates

    def command(self, time_s: float, joint_angles_rad: np.ndarray, standing_rad: np.ndarray) -> np.ndarray:
        """The joint speeds (rad/s) that track the gait: the targets' rate plus the gain times the error."""
        angles, rates = self.targets(time_s, standing_rad)
        return rates + self.tracking_gain_per_s * (angles - joint_angles_rad)
