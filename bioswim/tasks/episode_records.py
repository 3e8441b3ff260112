"""What each task records of one episode, step by step, and the metrics it computes from that (tasks/base.py).

`bioswim.evaluate.episodes.run_episode` adds each control step to the record its task gives
(`task.episode_record()`, right after the reset) and asks it for the episode's metrics and series at the end.
"""

from __future__ import annotations

from typing import Any

import numpy as np

PITCH_SERIES = ("step", "t_s", "action", "pitch_deg", "forward_speed", "x_m", "reward")  # a beaver episode's columns
DEPTH_SERIES = ("t", "z", "z_d", "w", "tau_z")  # a depth episode's: time, depth, commanded depth, heave speed, force


class SwimRecord:
    """One episode of the fish: each step's command φc / Φ and the robot's readouts, then its metrics."""

    def __init__(self, task) -> None:
        self.task = task
        self.readouts = [getattr(task.robot, name) for name in task.robot.READOUTS]
        self.commands: list[float] = []
        self.states: list[list[float]] = []

    def add(self, action, reward: float, info: dict) -> None:
        """Record one control step: the command the action asked for, and the readouts after it."""
        del reward, info
        self.commands.append(self.task.normalized_command(action))
        self.states.append([read() for read in self.readouts])

    def result(self) -> tuple[dict[str, float], dict[str, np.ndarray]]:
        """The episode's metrics and its series at every control step."""
        commands = np.asarray(self.commands, dtype=float)
        states = np.asarray(self.states, dtype=float).reshape(len(commands), len(self.readouts))
        return self.task.episode_metrics(commands, states), self.task.episode_series(commands, states, every=1)


class UBotRecord:
    """One swim of the µBot: each step's voltages, head position, heading, joint and flap angles, then its gait."""

    def __init__(self, task) -> None:
        self.task = task
        self.voltages: list[np.ndarray] = []
        self.states: dict[str, list] = {"head_position": [], "heading": [], "joint_angles": [], "flap_angle": []}

    def add(self, action, reward: float, info: dict) -> None:
        """Record one control step: the voltages the action held, and the body after it."""
        del reward, info
        robot = self.task.robot
        self.voltages.append(np.clip(np.asarray(action, dtype=float).reshape(-1), -1.0, 1.0) * robot.voltage_limit_v)
        self.states["head_position"].append(np.array(robot.head_position(), dtype=float))  # copies, not views
        self.states["heading"].append(float(robot.heading()))
        self.states["joint_angles"].append(np.array(robot.joint_angles(), dtype=float))
        self.states["flap_angle"].append(float(robot.flap_angle()))

    def result(self) -> tuple[dict[str, Any], dict[str, np.ndarray]]:
        """The swim's metrics (speed, frequency, the travelling wave) and its series."""
        voltages = np.array(self.voltages, dtype=float)
        states = {name: np.array(values, dtype=float) for name, values in self.states.items()}
        return self.task.episode_metrics(voltages, states), self.task.episode_series(voltages, states)


class PitchRecord:
    """One episode of the beaver: each step's loop, pitch, speed, progress and reward, then its pitch metrics."""

    def __init__(self, task) -> None:
        self.task = task
        self.start_x = float(task.robot.position()[0])
        self.rows: dict[str, list[float]] = {name: [] for name in PITCH_SERIES}

    def add(self, action, reward: float, info: dict) -> None:
        """Record one control step (action None: the plain gait, recorded as −1)."""
        rows, robot, step = self.rows, self.task.robot, len(self.rows["step"]) + 1
        rows["step"].append(step)
        rows["t_s"].append(step * self.task.control_dt_s)
        rows["action"].append(-1 if action is None else int(action))
        rows["pitch_deg"].append(info["pitch_deg"])
        rows["forward_speed"].append(robot.forward_speed())
        rows["x_m"].append(float(robot.position()[0]) - self.start_x)
        rows["reward"].append(reward)

    def result(self) -> tuple[dict[str, Any], dict[str, np.ndarray]]:
        """The episode's pitch metrics and its series."""
        series = {name: np.asarray(values, dtype=float) for name, values in self.rows.items()}
        return self.task.episode_metrics(series), series


class WalkRecord:
    """One walk of the hexapod: each step's body position from the start, legs lifted and reward; the distance."""

    def __init__(self, task) -> None:
        self.task = task
        self.start = task.robot.body_position().copy()
        self.rows: dict[str, list[float]] = {
            name: [] for name in ("step", "x_m", "y_m", "z_m", "legs_lifted", "reward")
        }
        self.flipped = False

    def add(self, action, reward: float, info: dict) -> None:
        """Record one control step."""
        del action
        rows = self.rows
        position = self.task.robot.body_position()
        for name, value in zip(
            ("step", "x_m", "y_m", "z_m"), (len(rows["step"]) + 1, *(position - self.start)), strict=True
        ):
            rows[name].append(float(value))
        rows["legs_lifted"].append(info["legs_lifted"])
        rows["reward"].append(reward)
        self.flipped = self.task.robot.is_flipped()

    def result(self) -> tuple[dict[str, Any], dict[str, np.ndarray]]:
        """The distance covered, the tripod share, whether it flipped, and the series."""
        series = {name: np.asarray(values, dtype=float) for name, values in self.rows.items()}
        metrics = {
            "distance_m": float(series["x_m"][-1]),
            "tripod_fraction": float(np.mean(series["legs_lifted"] == 3)),
            "flipped": self.flipped,
            "terrain_roughness_h": float(self.task.robot.terrain_roughness_h),
        }
        return metrics, series


class DepthRecord:
    """One depth episode: the state at the start of each control step and the heave force held from it."""

    def __init__(self, task) -> None:
        self.task = task
        self.rows: list[list[float]] = []
        self._state = task.state()

    def add(self, action, reward: float, info: dict) -> None:
        """Record the step just taken: its start state, the force it held; then the state it ended in."""
        del reward, info
        self.rows.append([*self._state, float(self.task.robot.applied_thrust()[2])])
        self._state = self.task.state()

    def result(self) -> tuple[dict[str, float], dict[str, np.ndarray]]:
        """The episode's depth metrics and its series (DEPTH_SERIES), one row per control step."""
        table = np.asarray(self.rows, dtype=float).reshape(len(self.rows), len(DEPTH_SERIES))
        series = dict(zip(DEPTH_SERIES, table.T, strict=True))
        return self.task.profile.metrics(series["t"], series["z"]), series
