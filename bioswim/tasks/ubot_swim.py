"""Swim straight ahead as fast as possible (seed 003): the µBot's coil voltages in, head speed out.

The paper's system ran at 20 Hz: every 50 ms the laptop sent the CPG's voltages to the coils and the camera
read the head's position. So a control step holds the voltages of all actuators for `control_dt_s`, and the
reward of a swim is the head's mean forward speed over its last `measure_s` seconds (10 s swims, last 3 s).
"""

from __future__ import annotations

from typing import Annotated, Any

import gymnasium as gym
import numpy as np
from pydantic import Field

from bioswim.errors import ConfigError
from bioswim.robots.divergence import Diverged
from bioswim.tasks.control_steps import command_times, control_times, substeps
from bioswim.tasks.gait_metrics import dominant_frequency, fundamental, is_backward_travelling_wave, mean_speed

Positive = Annotated[float, Field(gt=0)]


class UBotSwim(gym.Env):
    """Observation [head x, head y, heading, joint angles]; action the coils' voltages over their limit, in [−1, 1]."""

    metadata = {"render_modes": []}

    def __init__(
        self,
        robot,
        episode_s: Positive = 10.0,
        measure_s: Positive = 3.0,
        control_dt_s: Positive = 0.05,
        speed_bound_m_s: Positive = 10.0,
    ) -> None:
        self.robot = robot
        self.control_dt_s = control_dt_s
        self.nstep = substeps(control_dt_s, robot.timestep_s)
        self.episode_steps = round(episode_s / control_dt_s)
        self.measure_s = measure_s
        self.transient_s = episode_s - measure_s
        self.speed_bound_m_s = speed_bound_m_s
        joints = robot.actuator_count
        self.action_space = gym.spaces.Box(-1.0, 1.0, shape=(joints,), dtype=np.float32)
        high = np.array([1e3, 1e3, np.pi, *([np.pi] * joints)], dtype=np.float32)
        self.observation_space = gym.spaces.Box(-high, high, dtype=np.float32)
        self._count = 0
        self._last_x = 0.0

    def lengthened(self, episode_s: float) -> UBotSwim:
        """This task with longer swims (same robot, control step and measurement window): for steady speeds."""
        return UBotSwim(self.robot, episode_s, self.measure_s, self.control_dt_s, self.speed_bound_m_s)

    @classmethod
    def check_config(cls, task: dict[str, Any], robot: dict[str, Any]) -> None:
        """Reject a measurement window longer than the swim and a control step the robot cannot keep."""
        if task["measure_s"] >= task["episode_s"]:
            raise ConfigError(
                f"task.measure_s={task['measure_s']:g} must be shorter than task.episode_s={task['episode_s']:g}"
            )
        substeps(task["control_dt_s"], robot["timestep_s"])

    def control_times(self) -> np.ndarray:
        """Times (s) at the end of each control step of an episode (when its state is read)."""
        return control_times(self.control_dt_s, self.episode_steps)

    def command_times(self) -> np.ndarray:
        """Times (s) at the start of each control step, from which its command is held."""
        return command_times(self.control_dt_s, self.episode_steps)

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        """Start a swim from rest, straight, head at the origin pointing along +x."""
        super().reset(seed=seed)
        self.robot.reset(self.np_random)
        self._count, self._last_x = 0, 0.0
        return self._observation(), {}

    def step(self, action):
        """Hold the voltages for one control step; reward is the head's forward speed over that step."""
        normalized = np.clip(np.asarray(action, dtype=float).reshape(-1), -1.0, 1.0)
        self.robot.step(normalized * self.robot.voltage_limit_v, self.nstep)
        x = float(self.robot.head_position()[0])
        reward = (x - self._last_x) / self.control_dt_s
        if not abs(reward) <= self.speed_bound_m_s:
            raise Diverged(f"head speed {reward!r} m/s left the bound ±{self.speed_bound_m_s} m/s")
        self._last_x = x
        self._count += 1
        return self._observation(), reward, False, self._count >= self.episode_steps, {}

    def _observation(self) -> np.ndarray:
        robot = self.robot
        return np.array([*robot.head_position(), robot.heading(), *robot.joint_angles()], dtype=np.float32)

    def evaluate_open_loop_batch(
        self, normalized_voltages: np.ndarray
    ) -> tuple[list[dict[str, Any]], list[dict[str, np.ndarray]]]:
        """Swim B times under voltage sequences (B, control steps, actuators) in [−1, 1]: metrics and series.

        The batch goes through the robot's `mujoco.rollout` path on several threads; the voltages of a control
        step are held for its physics steps.
        """
        voltages = np.clip(np.asarray(normalized_voltages, dtype=float), -1.0, 1.0) * self.robot.voltage_limit_v
        held = np.repeat(voltages, self.nstep, axis=1)
        out = self.robot.rollout(held)
        end_of_step = slice(self.nstep - 1, None, self.nstep)
        metrics, series = [], []
        for b in range(voltages.shape[0]):
            states = {
                "head_position": out["head_position"][b, end_of_step],
                "heading": out["heading"][b, end_of_step],
                "joint_angles": out["joint_angles"][b, end_of_step],
            }
            self._check_bounds(states["head_position"][:, 0], b)
            metrics.append(self.episode_metrics(voltages[b], states))
            series.append(self.episode_series(voltages[b], states))
        return metrics, series

    def episode_record(self) -> UBotRecord:
        """A record of the episode just reset, filled step by step (`bioswim.evaluate.episodes.run_episode`)."""
        return UBotRecord(self)

    def _check_bounds(self, head_x: np.ndarray, episode: int) -> None:
        speeds = np.diff(head_x) / self.control_dt_s
        if not np.all(np.abs(speeds) <= self.speed_bound_m_s):
            raise Diverged(f"swim {episode} of the batch: the head's speed left ±{self.speed_bound_m_s} m/s")

    def episode_metrics(self, voltages: np.ndarray, states: dict[str, np.ndarray]) -> dict[str, Any]:
        """Speed over the measurement window (the reward), drift, the gait's frequency, joint amplitudes and phases.

        The frequency is the dominant one of the first actuator's voltage; each joint's amplitude and the phase
        at which it peaks (cycles, relative to the start of the window) are its fundamental at that frequency.
        """
        times = self.control_times()
        window = times > self.transient_s + 1e-9
        position = states["head_position"]
        frequency = dominant_frequency(voltages[window[: len(voltages)], 0], self.control_dt_s)
        metrics: dict[str, Any] = {
            "mean_speed": mean_speed(position[:, 0], times, self.transient_s),
            "lateral_drift_m": float(position[-1, 1]),
            "heading_change_deg": float(np.degrees(states["heading"][-1] - states["heading"][0])),
            "frequency_hz": frequency,
        }
        phases = []
        for k, angle in enumerate(states["joint_angles"][window].T, start=1):
            amplitude, phase = fundamental(angle, self.control_dt_s, frequency) if frequency > 0 else (0.0, 0.0)
            metrics[f"joint_amplitude_deg_{k}"] = float(np.degrees(amplitude))
            metrics[f"peak_phase_{k}"] = phase
            phases.append(phase)
        metrics["travelling_wave"] = is_backward_travelling_wave(np.array(phases)) if frequency > 0 else False
        return metrics

    def episode_series(self, voltages: np.ndarray, states: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
        """The swim's voltages and states at every control step (SI units; angles in degrees for reading)."""
        columns = {
            "t_s": self.control_times(),
            "head_x_m": states["head_position"][:, 0],
            "head_y_m": states["head_position"][:, 1],
            "heading_deg": np.degrees(states["heading"]),
        }
        for k in range(voltages.shape[1]):
            columns[f"voltage_v_{k + 1}"] = voltages[:, k]
        for k in range(states["joint_angles"].shape[1]):
            columns[f"joint_angle_deg_{k + 1}"] = np.degrees(states["joint_angles"][:, k])
        return columns


class UBotRecord:
    """One swim of the µBot: each step's voltages, head position, heading and joint angles, then its gait."""

    def __init__(self, task: UBotSwim) -> None:
        self.task = task
        self.voltages: list[np.ndarray] = []
        self.states: dict[str, list] = {"head_position": [], "heading": [], "joint_angles": []}

    def add(self, action, reward: float, info: dict) -> None:
        """Record one control step: the voltages the action held, and the body after it."""
        del reward, info
        robot = self.task.robot
        self.voltages.append(np.clip(np.asarray(action, dtype=float).reshape(-1), -1.0, 1.0) * robot.voltage_limit_v)
        self.states["head_position"].append(np.array(robot.head_position(), dtype=float))  # copies, not views
        self.states["heading"].append(float(robot.heading()))
        self.states["joint_angles"].append(np.array(robot.joint_angles(), dtype=float))

    def result(self) -> tuple[dict[str, Any], dict[str, np.ndarray]]:
        """The swim's metrics (speed, frequency, the travelling wave) and its series."""
        voltages = np.array(self.voltages, dtype=float)
        states = {name: np.array(values, dtype=float) for name, values in self.states.items()}
        return self.task.episode_metrics(voltages, states), self.task.episode_series(voltages, states)
