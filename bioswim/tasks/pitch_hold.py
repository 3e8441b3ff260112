"""Hold the beaver's pitch while it paddles (seed 000): 10 discrete action loops, the paper's reward (eq. 7-15).

The legs paddle an open-loop gait (`bioswim.control.paddling.PaddlingGait`, from the config); each control step
the agent picks one of the 10 action loops of eq. 16-17, shifting the gait's joint targets by the loop's offset.
Observation (eq. 6): the 7 joint angles, the IMU's pitch, `done` and `on_goal` (in the band for the last 5 steps).
Episodes start from rest, pitched at random; the stirred flow and the IMU: `bioswim.tasks.pitch_disturbance`.
Reward, with the weights in config and pitch P in degrees (P_goal = 0):
    r_p  = 3 w_p exp(−(P − P_goal)²)                           in the band or near it (eq. 11)
    r_r  = 2 w_r [on_goal]                                      the goal reached (eq. 12)
    r_a  = w_a exp(back_time − pull_time)                       synchronous only (eq. 15)
    r_er = w_er exp(R − mean of the last 5 R)                   R = r_p + r_r (+ r_a) of this step (eq. 13)
    r_ep = w_ep exp(−|(P − P_goal) − (mean of the last 5 P − P_goal)|)                          (eq. 14)

back_time, pull_time: leg 1's seconds kicking and recovering in the step. The reward sees the measured pitch, the
metrics the true one; an episode ends (`done`) when |pitch| passes `pitch_limit_deg` (docs/models/beaver.md).
"""

from __future__ import annotations

from collections import deque
from typing import Annotated, Any, Literal

import gymnasium as gym
import numpy as np
from pydantic import Field

from bioswim.errors import ConfigError
from bioswim.quantities import (
    Angle,
    AngleSpan,
    AngleSpanOrZero,
    Coefficient,
    CoefficientOrZero,
    Duration,
    DurationOrZero,
    EpisodeSteps,
    EpisodeStepsOrZero,
    Frequency,
)
from bioswim.tasks.control_steps import substeps
from bioswim.tasks.pitch_disturbance import FlowDisturbance, Imu

ACTIONS = 10  # the action loops of eq. 16
HISTORY = 5  # steps of the reward's and pitch's history (eq. 13, 14) and of on_goal
MOMENT_CYCLES = (2, 6)  # the plain gait's cycles from rest over which its paddling moment is measured


class PitchHold(gym.Env):
    """The beaver paddles its gait; each step one of 10 action loops shifts it to hold the pitch in a band."""

    metadata = {"render_modes": []}
    CURVE_METRICS = ("in_band_fraction", "pitch_range_deg", "mean_forward_speed")  # a learner's evaluation curve
    TRAINING_READOUTS = ("pitch_deg",)  # info values a learner records at every training step (Fig. 9)

    def __init__(
        self,
        robot,
        *,
        gait: Any,
        band_deg: AngleSpan,
        goal_pitch_deg: Angle,
        control_dt_s: Duration,
        episode_steps: EpisodeSteps,
        stable_after_steps: EpisodeStepsOrZero,
        pitch_limit_deg: AngleSpan,
        action_authority: Coefficient,
        action_center: Annotated[float, Field(ge=0, le=ACTIONS - 1)],
        action_frame: Literal["servo", "leg"],
        weight_pitch: CoefficientOrZero,
        weight_reach: CoefficientOrZero,
        weight_stroke: CoefficientOrZero,
        weight_reward_trend: CoefficientOrZero,
        weight_pitch_trend: CoefficientOrZero,
        settle_s: DurationOrZero,
        initial_pitch_deg: Annotated[float, Field(ge=0, le=30)],
        disturbance_ratio: CoefficientOrZero,
        disturbance_correlation_s: Duration,
        imu_noise_deg: AngleSpanOrZero,
        imu_rate_hz: Frequency,
    ) -> None:
        self.robot, self.gait = robot, gait
        self.band_deg, self.goal_pitch_deg = band_deg, goal_pitch_deg
        self.control_dt_s = control_dt_s
        self.nstep = substeps(control_dt_s, robot.timestep_s)
        self.episode_steps = episode_steps
        self.stable_after_steps = stable_after_steps
        self.pitch_limit_deg = pitch_limit_deg
        self.weights = {
            "pitch": weight_pitch,
            "reach": weight_reach,
            "stroke": weight_stroke if gait.gait == "synchronous" else 0.0,
            "reward_trend": weight_reward_trend,
            "pitch_trend": weight_pitch_trend,
        }
        self.settle_steps = round(settle_s / robot.timestep_s)
        self.offsets_rad = np.array(
            [gait.action_offsets_rad(a, action_authority, action_center, action_frame) for a in range(ACTIONS)]
        )
        # the gait is periodic: its targets and stroke directions over one cycle at the physics step, looked up
        cycle = max(1, round(1.0 / (gait.frequency_hz * robot.timestep_s)))
        times = robot.timestep_s * np.arange(cycle)
        self._cycle_targets = gait.joint_targets(times)
        self._cycle_kicking = gait.stroke_direction(times)[:, 0] > 0
        robot.set_gait(self._cycle_targets)  # trimmed for the gait's poses, resting at its first
        self.initial_pitch_rad = np.radians(initial_pitch_deg)
        self.paddling_moment_nm = self.measure_paddling_moment() if disturbance_ratio else 0.0
        self.disturbance = FlowDisturbance(disturbance_ratio * self.paddling_moment_nm, disturbance_correlation_s,
                                           control_dt_s)  # fmt: skip
        self.imu = Imu(np.radians(imu_noise_deg), imu_rate_hz)
        self.action_space = gym.spaces.Discrete(ACTIONS)
        high = np.array([np.pi] * 7 + [np.pi, 1.0, 1.0], dtype=np.float32)
        low = np.array([-np.pi] * 7 + [-np.pi, 0.0, 0.0], dtype=np.float32)
        self.observation_space = gym.spaces.Box(low, high, dtype=np.float32)
        self._reset_episode()

    @classmethod
    def check_config(cls, task: dict[str, Any], robot: dict[str, Any]) -> None:
        """Reject a band wider than the pitch limit, an IMU slower than the control, a step the robot cannot keep."""
        if task["band_deg"] >= task["pitch_limit_deg"]:
            band, limit = task["band_deg"], task["pitch_limit_deg"]
            raise ConfigError(f"task.band_deg={band:g} must be narrower than task.pitch_limit_deg={limit:g}")
        if task["imu_rate_hz"] * task["control_dt_s"] < 1.0:
            rate, least = task["imu_rate_hz"], 1.0 / task["control_dt_s"]
            raise ConfigError(f"task.imu_rate_hz={rate:g} must be at least 1/task.control_dt_s = {least:g} Hz")
        substeps(task["control_dt_s"], robot["timestep_s"])

    def measure_paddling_moment(self) -> float:
        """The std of the water's pitch moment while the plain gait swims from rest, over MOMENT_CYCLES (N·m)."""
        self.robot.reset()
        cycle = len(self._cycle_targets)
        moments = []
        for step in range(MOMENT_CYCLES[1] * cycle):
            self.robot.step(self._cycle_targets[step % cycle])
            if step >= MOMENT_CYCLES[0] * cycle:
                moments.append(self.robot.pitch_fluid_moment())
        self.robot.reset()
        return float(np.std(moments))

    def _reset_episode(self) -> None:
        self._phase = 0  # physics steps into the gait's cycle
        self._count = 0
        self._pitches: deque[float] = deque(maxlen=HISTORY)
        self._rewards: deque[float] = deque(maxlen=HISTORY)
        self._in_band: deque[bool] = deque(maxlen=HISTORY)
        self._done = False

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        """Start an episode from rest, pitched off its still-water pitch at random; `settle_s` of the plain gait."""
        super().reset(seed=seed)
        rng = self.np_random
        offset = rng.uniform(-self.initial_pitch_rad, self.initial_pitch_rad) if self.initial_pitch_rad else 0.0
        self.robot.reset(rng, pitch_rad=self.robot.rest_pitch_rad(self.robot.rest_pose_rad) + offset)
        self.robot.apply_pitch_moment(self.disturbance.reset(rng))
        self.imu.reset(rng)
        self._reset_episode()
        if self.settle_steps:
            self._advance(self.settle_steps, None)
        self._measured_rad = self.imu.read(self.robot.pitch(), rng)
        return self._observation(), {}

    def _advance(self, steps: int, action: int | None) -> float:
        """Paddle `steps` physics steps with an action loop (None: the plain gait); the seconds spent kicking."""
        rows = (self._phase + np.arange(steps)) % len(self._cycle_targets)
        targets = self._cycle_targets[rows]
        if action is not None:
            targets = targets + self.offsets_rad[action]
        self.robot.step_trajectory(targets, 1)
        self._phase = int((self._phase + steps) % len(self._cycle_targets))
        return float(np.count_nonzero(self._cycle_kicking[rows]) * self.robot.timestep_s)

    def _paddle_and_sense(self, action: int | None) -> float:
        """Paddle one control step under this step's disturbance, the IMU sampling on the way; the seconds kicking."""
        robot, rng = self.robot, self.np_random
        robot.apply_pitch_moment(self.disturbance.advance(rng))
        age = round(self.imu.age_s(robot.time_s() + self.control_dt_s) / robot.timestep_s)
        before = min(self.nstep, max(0, self.nstep - age))
        kick_s = self._advance(before, action)
        self._measured_rad = self.imu.read(robot.pitch(), rng)
        if before < self.nstep:
            kick_s += self._advance(self.nstep - before, action)
        return kick_s

    def step(self, action):
        """Paddle one control step with the chosen action loop (None: the plain gait); the paper's reward."""
        loop = None if action is None else int(action)
        kick_s = self._paddle_and_sense(loop)
        pitch_deg = float(np.degrees(self.robot.pitch()))
        measured_deg = float(np.degrees(self._measured_rad))
        error = measured_deg - self.goal_pitch_deg
        in_band = abs(error) <= self.band_deg
        self._in_band.append(in_band)
        on_goal = len(self._in_band) == HISTORY and all(self._in_band)
        w = self.weights
        reward = 3.0 * w["pitch"] * np.exp(-(error**2)) + 2.0 * w["reach"] * float(on_goal)
        reward += w["stroke"] * np.exp(kick_s - (self.control_dt_s - kick_s))
        trend = w["reward_trend"] * np.exp(reward - np.mean(self._rewards)) if self._rewards else w["reward_trend"]
        mean_pitch = np.mean(self._pitches) if self._pitches else measured_deg
        pitch_trend = w["pitch_trend"] * np.exp(-abs(error - (mean_pitch - self.goal_pitch_deg)))
        self._rewards.append(reward)
        self._pitches.append(measured_deg)
        self._count += 1
        self._done = abs(pitch_deg) > self.pitch_limit_deg
        total = float(reward + trend + pitch_trend)
        info = {"pitch_deg": pitch_deg, "measured_pitch_deg": measured_deg, "in_band": in_band, "on_goal": on_goal}
        return self._observation(on_goal), total, self._done, self._count >= self.episode_steps, info

    def _observation(self, on_goal: bool = False) -> np.ndarray:
        angles = self.robot.joint_angles()
        return np.array([*angles, self._measured_rad, float(self._done), float(on_goal)], dtype=np.float32)

    def episode_record(self):
        """A record of the episode just reset, filled step by step (`bioswim.evaluate.episodes.run_episode`)."""
        from bioswim.tasks.episode_records import PitchRecord

        return PitchRecord(self)

    def episode_metrics(self, series: dict[str, np.ndarray]) -> dict[str, Any]:
        """Pitch range, in-band fraction (all steps, and after `stable_after_steps`), steps to stable, speed.

        Steps to stable: the first of 5 in-band steps after which the pitch stays in the band.
        """
        pitch = series["pitch_deg"]
        error = np.abs(pitch - self.goal_pitch_deg)
        inside = error <= self.band_deg
        later = slice(min(self.stable_after_steps, len(pitch) - 1), None)
        stable = steps_to_stable(inside)
        duration = series["t_s"][-1]
        return {
            "gait": self.gait.gait,
            "pitch_min_deg": float(pitch.min()),
            "pitch_max_deg": float(pitch.max()),
            "pitch_range_deg": float(pitch.max() - pitch.min()),
            "in_band_fraction": float(inside.mean()),
            "in_band_after_fraction": float(inside[later].mean()),
            "peak_error_after_deg": float(error[later].max()),
            "steps_to_stable": float(stable) if stable is not None else float(len(pitch)),
            "stable": stable is not None,
            "mean_forward_speed": float(series["x_m"][-1] / duration),
            "episode_steps": float(len(pitch)),
        }


def steps_to_stable(inside: np.ndarray, run: int = HISTORY) -> int | None:
    """The step count after which the pitch stays in the band to the end, having been in for ≥ run steps."""
    outside = np.flatnonzero(~inside)
    first_in = 0 if outside.size == 0 else int(outside[-1]) + 1
    if len(inside) - first_in < run:
        return None
    return first_in
