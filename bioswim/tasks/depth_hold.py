"""Follow a commanded depth profile with the underwater hexapod (seed 002, Fig. 10): heave force in, depth out.

The profile: the start depth, a step down to the dive depth at `dive_at_s`, a step up to the surface depth at
`surface_at_s`. Each control step holds a heave force, the action × the robot's heave thrust limit (the other
thrusts zero), for `control_dt_s`. The reward is −|z_d − z| (m) after the step: chosen, the error the paper's
Fig. 10 judges. A PID flies it (`bioswim.algos.missions.DepthMission`); a learner takes `bioswim/HexapodDepth-v0`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import gymnasium as gym
import numpy as np

from bioswim.errors import ConfigError
from bioswim.quantities import Duration, DurationOrZero, Length, LengthOrZero
from bioswim.tasks.control_steps import substeps


@dataclass(frozen=True)
class DepthProfile:
    """The commanded depth z_d(t) (m): start, a step to the dive depth, a step up to the surface depth."""

    start_depth_m: float
    dive_depth_m: float
    surface_depth_m: float
    dive_at_s: float
    surface_at_s: float

    def commanded(self, t: float) -> float:
        """z_d at time t (s)."""
        if t < self.dive_at_s:
            return self.start_depth_m
        return self.dive_depth_m if t < self.surface_at_s else self.surface_depth_m

    def metrics(self, t: np.ndarray, z: np.ndarray) -> dict[str, float | None]:
        """Hold error, descent speed, dive overshoot and surfacing figures of a depth series z(t).

        hold_error_m: the largest |z − z_d| over the second half of the hold (steady state); descent speed: the
        mean speed between 10 % and 90 % of the dive step; dive_overshoot_m: the largest z − dive depth;
        min_depth_after_surfacing_m: the shallowest z after the surfacing command (0 means it hit the surface).
        A figure the series cannot give (no dive to speak of, an episode that ends before the hold) is None:
        undefined, where NaN would mark the run as diverged.
        """
        hold = (t >= 0.5 * (self.dive_at_s + self.surface_at_s)) & (t < self.surface_at_s)
        diving = (t >= self.dive_at_s) & (t < self.surface_at_s)
        rising = t >= self.surface_at_s
        span = self.dive_depth_m - self.start_depth_m
        low, high = self.start_depth_m + 0.1 * span, self.start_depth_m + 0.9 * span
        t_diving, z_diving = t[diving], z[diving]
        reached = bool((z_diving >= low).any() and (z_diving >= high).any())
        descent = None
        if reached:  # undefined (None, no number) when the dive never passes 90% of its step
            t_low, t_high = float(t_diving[np.argmax(z_diving >= low)]), float(t_diving[np.argmax(z_diving >= high)])
            descent = (high - low) / (t_high - t_low)
        return {
            "hold_error_m": float(np.max(np.abs(z[hold] - self.dive_depth_m))) if hold.any() else None,
            "hold_mean_error_m": float(np.mean(z[hold] - self.dive_depth_m)) if hold.any() else None,
            "descent_speed_m_s": descent,
            "dive_overshoot_m": float(np.max(z_diving) - self.dive_depth_m) if diving.any() else None,
            "min_depth_after_surfacing_m": float(np.min(z[rising])) if rising.any() else None,
            "surfacing_overshoot_m": float(self.surface_depth_m - np.min(z[rising])) if rising.any() else None,
        }


class DepthHold(gym.Env):
    """Observation [z_d − z, heave speed w, z, z_d] (m, m/s); action the heave force over its limit, in [−1, 1]."""

    metadata = {"render_modes": []}

    def __init__(
        self,
        robot,
        *,
        episode_s: Duration,
        control_dt_s: Duration,
        start_depth_m: LengthOrZero,
        dive_depth_m: Length,
        surface_depth_m: LengthOrZero,
        dive_at_s: DurationOrZero,
        surface_at_s: Duration,
    ) -> None:
        self.robot = robot
        self.control_dt_s = control_dt_s
        self.nstep = substeps(control_dt_s, robot.timestep_s)
        self.episode_steps = round(episode_s / control_dt_s)
        self.profile = DepthProfile(start_depth_m, dive_depth_m, surface_depth_m, dive_at_s, surface_at_s)
        self.heave_limit_n = float(robot.thrust_limit[2])
        self.action_space = gym.spaces.Box(-1.0, 1.0, shape=(1,), dtype=np.float32)
        high = np.full(4, 1e3, dtype=np.float32)  # beyond any depth or speed the robot's bounds allow
        self.observation_space = gym.spaces.Box(-high, high, dtype=np.float32)
        self._count = 0

    @classmethod
    def check_config(cls, task: dict[str, Any], robot: dict[str, Any]) -> None:
        """Reject a robot without heave thrust, a surfacing before the dive, and a control step it cannot hold."""
        if "thrust_limit_heave_n" not in robot:
            raise KeyError("thrust_limit_heave_n")  # the config check reports the robot that does not fit
        if task["surface_at_s"] <= task["dive_at_s"]:
            raise ConfigError(
                f"task.surface_at_s={task['surface_at_s']:g} must come after task.dive_at_s={task['dive_at_s']:g}"
            )
        substeps(task["control_dt_s"], robot["timestep_s"])

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        """Start at rest at the profile's start depth."""
        super().reset(seed=seed)
        self.robot.reset(self.np_random, pose=(0.0, 0.0, self.profile.start_depth_m, 0.0))
        self._count = 0
        return self.observation(), {}

    def step(self, action):
        """Hold the heave force for one control step; the reward is −|z_d − z| after it."""
        force = float(np.clip(np.asarray(action, dtype=float).reshape(-1)[0], -1.0, 1.0)) * self.heave_limit_n
        self.robot.step(np.array([0.0, 0.0, force, 0.0]), self.nstep)
        self._count += 1
        observation = self.observation()
        return observation, -abs(float(observation[0])), False, self._count >= self.episode_steps, {}

    def state(self) -> tuple[float, float, float, float]:
        """Now: time t (s), depth z and commanded depth z_d (m), heave speed w (m/s)."""
        t = self.robot.time_s()
        return t, self.robot.depth(), self.profile.commanded(t), float(self.robot.body_velocity()[2])

    def observation(self) -> np.ndarray:
        """[z_d − z, w, z, z_d] now."""
        _, z, z_d, w = self.state()
        return np.array([z_d - z, w, z, z_d], dtype=np.float32)

    def episode_record(self):
        """A record of the episode just reset, filled step by step (`bioswim.evaluate.episodes.run_episode`)."""
        from bioswim.tasks.episode_records import DepthRecord

        return DepthRecord(self)
