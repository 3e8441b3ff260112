"""The beaver's paddling gaits (seed 000): ankle paths, the hind leg's kinematics (eq. 1–5) and the action loops.

In each leg's sagittal plane (Fig. 4b) the origin is the hip, X points backward and Y down; the paper's knee and
hip angles (eq. 1–5; eq. 3's denominator read as 2·l1·L, the law of cosines at the hip) are converted to the
robot's servo commands (`bioswim.robots.beaver`'s convention, `MIRROR` for the right leg). `PaddlingGait`
sweeps each ankle along its path, synchronous or alternate, with the foot schedule that keeps the web open
through the kick; its action loops shift the joint targets (eq. 16–19). `docs/models/beaver.md` gives the
frames, the conventions and the gaits' derivation.
"""

from __future__ import annotations

import math
from typing import Annotated, Literal

import numpy as np
from pydantic import Field

from bioswim.quantities import Angle, Length, LengthOrZero, SignedLength
from bioswim.robots.beaver import MIRROR

Gait = Literal["synchronous", "alternate"]

K_SYN = np.array([-3.2, 1.1, 3.4, -3.2, 1.1, 3.4, -0.8])  # eq. 18, degrees per action step
K_ALTER = np.array([-3.2, 1.1, 3.4, 3.2, -1.1, -3.4, -0.8])  # eq. 19, degrees per action step
ACTIONS = 10  # eq. 16: action loops 0…9


def forward_kinematics(hip_rad, knee_rad, thigh_m: float, calf_m: float) -> tuple[np.ndarray, np.ndarray]:
    """The ankle (x, y) in the leg's frame (X back, Y down, m) for the paper's θ_hip, θ_knee (rad)."""
    hip, knee = np.asarray(hip_rad, dtype=float), np.asarray(knee_rad, dtype=float)
    thigh_angle = math.pi - hip  # φ1, from +X toward +Y
    calf_angle = knee - hip  # φ2 = φ1 − (π − θ_knee)
    x = thigh_m * np.cos(thigh_angle) + calf_m * np.cos(calf_angle)
    y = thigh_m * np.sin(thigh_angle) + calf_m * np.sin(calf_angle)
    return x, y


def inverse_kinematics(x_m, y_m, thigh_m: float, calf_m: float) -> tuple[np.ndarray, np.ndarray]:
    """The paper's (θ_hip, θ_knee) in rad for an ankle at (x, y) (eq. 1–5); ValueError if out of reach."""
    x, y = np.asarray(x_m, dtype=float), np.asarray(y_m, dtype=float)
    reach = np.hypot(x, y)  # eq. 2
    tolerance = 1e-12 * (thigh_m + calf_m)
    low, high = abs(thigh_m - calf_m) - tolerance, thigh_m + calf_m + tolerance
    if not np.all((reach >= low) & (reach <= high) & (reach > 0)):
        bad = np.flatnonzero(~((reach >= low) & (reach <= high) & (reach > 0)))
        first = np.ravel(reach)[bad[0]]
        raise ValueError(
            f"ankle out of reach: L={first:.6g} m is outside [{max(low, 0.0):.6g}, {high:.6g}] m ({bad.size} point(s))"
        )
    knee = np.arccos(np.clip((thigh_m**2 + calf_m**2 - reach**2) / (2 * thigh_m * calf_m), -1.0, 1.0))  # eq. 1
    alpha = np.arccos(np.clip((thigh_m**2 + reach**2 - calf_m**2) / (2 * thigh_m * reach), -1.0, 1.0))  # eq. 3
    beta = np.arctan2(y, x)  # eq. 4
    hip = math.pi - alpha - beta  # eq. 5
    return hip, knee


def leg_commands(hip_rad, knee_rad, foot_rad) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Left-leg servo commands (q_hip, q_knee, q_ankle) for the paper's θ_hip, θ_knee and the foot's angle φ_foot."""
    hip, knee, foot = (np.asarray(v, dtype=float) for v in (hip_rad, knee_rad, foot_rad))
    return hip - math.pi / 2, math.pi - knee, knee - hip - foot


def leg_angles(q_hip, q_knee, q_ankle) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The paper's θ_hip, θ_knee and the foot's angle φ_foot for left-leg servo commands (inverse of leg_commands)."""
    q_hip, q_knee, q_ankle = (np.asarray(v, dtype=float) for v in (q_hip, q_knee, q_ankle))
    hip = q_hip + math.pi / 2
    knee = math.pi - q_knee
    return hip, knee, knee - hip - q_ankle


def warped_phase(phase, kick_fraction: float) -> np.ndarray:
    """The point on the stroke's ellipse, in cycles in [0, 1): [0, ½) is the kick, reached over kick_fraction."""
    u = np.mod(np.asarray(phase, dtype=float), 1.0)
    return np.where(u < kick_fraction, 0.5 * u / kick_fraction, 0.5 + 0.5 * (u - kick_fraction) / (1 - kick_fraction))


def foot_angle(phase, front_rad: float, back_rad: float, kick_fraction: float, flip_fraction: float) -> np.ndarray:
    """The foot's angle φ_foot (rad) at the given phases: swept from front to back on the kick, flipped late."""
    theta = warped_phase(phase, kick_fraction)
    kick = 0.5 * (1 + np.cos(2 * math.pi * theta))  # 1 at the kick's start, 0 at its end, flat at both
    progress = np.clip((2 * theta - 1 - (1 - flip_fraction)) / flip_fraction, 0.0, 1.0)  # the flip's progress
    recovery = progress * progress * (3 - 2 * progress)  # smoothstep: flat at both ends
    return back_rad + (front_rad - back_rad) * np.where(theta < 0.5, kick, recovery)


def ankle_trajectory(
    phase,
    center_x_m: float = 0.05,
    center_y_m: float = 0.13,
    length_m: float = 0.12,
    height_m: float = 0.04,
    kick_fraction: float = 0.4,
) -> tuple[np.ndarray, np.ndarray]:
    """The ankle's closed path (x, y) in the leg's frame at the given phases (cycles; 0 = start of the kick)."""
    angle = 2 * math.pi * warped_phase(phase, kick_fraction)
    x = center_x_m - 0.5 * length_m * np.cos(angle)  # front (x − L/2) at phase 0, back at the kick's end
    y = center_y_m + 0.5 * height_m * np.sin(angle)  # lower (y larger) on the kick, tucked up on the recovery
    return x, y


def action_offsets_rad(
    action: int, gait: str, authority: float = 1.0, center: float = 4.5, frame: str = "servo"
) -> np.ndarray:
    """Eq. 17's per-joint target offset of an action loop: k·(action − center)·authority degrees, in rad (7,).

    `frame` says how the paper's 7 slopes are read: "servo", as servo commands (mirror-mounted on leg 2: eq. 19's
    sign flips then move both feet alike), or "leg", in each leg's own convention (eq. 18's equal signs then move
    both feet alike); the command is MIRROR × the leg's offset.
    """
    if not 0 <= int(action) < ACTIONS or int(action) != action:
        raise ValueError(f"action must be an integer in 0…{ACTIONS - 1}, got {action!r}")
    slopes = {"synchronous": K_SYN, "alternate": K_ALTER}
    if gait not in slopes:
        raise ValueError(f"unknown gait {gait!r}; allowed: synchronous, alternate")
    if frame not in ("servo", "leg"):
        raise ValueError(f"unknown frame {frame!r}; allowed: servo, leg")
    offsets = np.radians(slopes[gait] * (action - center) * authority)
    return offsets * MIRROR if frame == "leg" else offsets


class PaddlingGait:
    """Open-loop synchronous or alternate paddling: ankle ellipses, eq. 1–5's joint angles, a foot angle schedule."""

    def __init__(
        self,
        *,
        gait: Gait,
        frequency_hz: Annotated[float, Field(gt=0, le=10)],
        stroke_center_x_m: SignedLength,
        stroke_center_y_m: Length,
        stroke_length_m: Length,
        stroke_height_m: LengthOrZero,
        kick_fraction: Annotated[float, Field(gt=0, lt=1)],
        ankle_front_deg: Angle,
        ankle_back_deg: Angle,
        ankle_flip_fraction: Annotated[float, Field(gt=0, le=1)],
        tail_deg: Angle,
        thigh_length_m: Length,
        calf_length_m: Length,
    ) -> None:
        if gait not in ("synchronous", "alternate"):
            raise ValueError(f"unknown gait {gait!r}; allowed: synchronous, alternate")
        self.gait = gait
        self.frequency_hz = frequency_hz
        self.stroke = {
            "center_x_m": stroke_center_x_m,
            "center_y_m": stroke_center_y_m,
            "length_m": stroke_length_m,
            "height_m": stroke_height_m,
            "kick_fraction": kick_fraction,
        }
        self.kick_fraction = kick_fraction
        self.foot_front_rad = math.radians(ankle_front_deg)
        self.foot_back_rad = math.radians(ankle_back_deg)
        self.flip_fraction = ankle_flip_fraction
        self.tail_rad = math.radians(tail_deg)
        self.thigh_length_m = thigh_length_m
        self.calf_length_m = calf_length_m
        self.right_lag_cycles = 0.0 if gait == "synchronous" else 0.5
        # fail at construction, not mid-episode, if the stroke leaves the leg's reach
        self.leg_commands(np.linspace(0.0, 1.0, 721))

    def action_offsets_rad(
        self, action: int, authority: float = 1.0, center: float = 4.5, frame: str = "servo"
    ) -> np.ndarray:
        """This gait's eq. 17 offset for an action loop (k_syn or k_alter), as `action_offsets_rad`."""
        return action_offsets_rad(action, self.gait, authority, center, frame)

    @property
    def period_s(self) -> float:
        """One paddling cycle (s)."""
        return 1.0 / self.frequency_hz

    def leg_commands(self, phase) -> np.ndarray:
        """Left-leg-convention commands (…, 3): hip, knee, ankle (rad) at the given phases (cycles)."""
        x, y = ankle_trajectory(phase, **self.stroke)
        hip, knee = inverse_kinematics(x, y, self.thigh_length_m, self.calf_length_m)
        foot = foot_angle(phase, self.foot_front_rad, self.foot_back_rad, self.kick_fraction, self.flip_fraction)
        return np.stack(leg_commands(hip, knee, foot), axis=-1)

    def phases(self, times_s) -> np.ndarray:
        """Each leg's phase (T, 2) in cycles at the given times: the right leg lags by ½ cycle when alternate."""
        phase = self.frequency_hz * np.asarray(times_s, dtype=float)
        return np.stack([phase, phase - self.right_lag_cycles], axis=-1)

    def joint_targets(self, times_s) -> np.ndarray:
        """Open-loop joint targets (T, 7) in the robot's command convention (rad), in `JOINTS` order."""
        phases = self.phases(np.atleast_1d(times_s))
        targets = np.empty((phases.shape[0], 7))
        targets[:, 0:3] = self.leg_commands(phases[:, 0])
        targets[:, 3:6] = self.leg_commands(phases[:, 1])
        targets[:, 6] = self.tail_rad
        targets *= MIRROR
        return targets

    def stroke_direction(self, times_s) -> np.ndarray:
        """+1 where a leg is kicking, −1 where it is recovering (T, 2): left, right."""
        u = np.mod(self.phases(np.atleast_1d(times_s)), 1.0)
        return np.where(u < self.kick_fraction, 1.0, -1.0)

    def cycle_targets(self, samples: int = 200) -> np.ndarray:
        """The joint targets (samples, 7) at evenly spaced times over one cycle (for a cycle average)."""
        return self.joint_targets(np.arange(samples) / (samples * self.frequency_hz))
