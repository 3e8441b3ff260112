"""Swim straight ahead as fast as possible (seed 003): the µBot's coil voltages in, head speed out.

The paper's system ran at 20 Hz: every 50 ms the laptop sent the CPG's voltages to the coils and the camera
read the head's position. So a control step holds the voltages of all actuators for `control_dt_s`, and the
reward of a swim is the head's mean forward speed over its last `measure_s` seconds (10 s swims, last 3 s):
a step pays its forward progress over `measure_s` inside that window and nothing before it, so a swim's
return is that reward.
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np

from bioswim.errors import ConfigError
from bioswim.quantities import Duration, Speed
from bioswim.robots.divergence import Diverged
from bioswim.tasks.control_steps import command_times, control_times, substeps
from bioswim.tasks.gait_metrics import (
    dominant_frequency,
    fundamental,
    is_backward_travelling_wave,
    mean_speed,
    window_start,
)


class UBotSwim(gym.Env):
    """Observation [head x, head y, heading, joint angles]; action the coils' voltages over their limit, in [−1, 1]."""

    metadata = {"render_modes": []}

    def __init__(
        self,
        robot,
        *,
        episode_s: Duration,
        measure_s: Duration,
        control_dt_s: Duration,
        speed_bound_m_s: Speed,
    ) -> None:
        self.robot = robot
        self.control_dt_s = control_dt_s
        self.nstep = substeps(control_dt_s, robot.timestep_s)
        self.episode_steps = round(episode_s / control_dt_s)
        self.measure_s = measure_s
        self.transient_s = episode_s - measure_s
        # the last step before the measurement window, as episode_metrics' mean_speed finds its start
        self._window_start = window_start(self.control_times(), self.transient_s)
        self.speed_bound_m_s = speed_bound_m_s
        joints = robot.actuator_count
        self.action_space = gym.spaces.Box(-1.0, 1.0, shape=(joints,), dtype=np.float32)
        high = np.array([1e3, 1e3, np.pi, *([np.pi] * joints)], dtype=np.float32)
        self.observation_space = gym.spaces.Box(-high, high, dtype=np.float32)
        self._count = 0
        self._last_x = 0.0

    def lengthened(self, episode_s: float) -> UBotSwim:
        """This task with longer swims (same robot, control step and measurement window): for steady speeds."""
        return UBotSwim(
            self.robot,
            episode_s=episode_s,
            measure_s=self.measure_s,
            control_dt_s=self.control_dt_s,
            speed_bound_m_s=self.speed_bound_m_s,
        )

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
        """Hold the voltages for one control step; reward: its forward progress over `measure_s`, in the window."""
        normalized = np.clip(np.asarray(action, dtype=float).reshape(-1), -1.0, 1.0)
        self.robot.step(normalized * self.robot.voltage_limit_v, self.nstep)
        x = float(self.robot.head_position()[0])
        speed = (x - self._last_x) / self.control_dt_s
        if not abs(speed) <= self.speed_bound_m_s:
            raise Diverged(f"head speed {speed!r} m/s left the bound ±{self.speed_bound_m_s} m/s")
        reward = (x - self._last_x) / self.measure_s if self._count > self._window_start else 0.0
        self._last_x = x
        self._count += 1
        return self._observation(), reward, False, self._count >= self.episode_steps, {}

    def _observation(self) -> np.ndarray:
        robot = self.robot
        return np.array([*robot.head_position(), robot.heading(), *robot.joint_angles()], dtype=np.float32)

    def episode_record(self):
        """A record of the episode just reset, filled step by step (`bioswim.evaluate.episodes.run_episode`)."""
        from bioswim.tasks.episode_records import UBotRecord

        return UBotRecord(self)

    def episode_metrics(self, voltages: np.ndarray, states: dict[str, np.ndarray]) -> dict[str, Any]:
        """Speed over the measurement window (the reward), drift, the gait's frequency, joint amplitudes and phases.

        The frequency is the dominant one of the first actuator's voltage; each joint's amplitude and the phase
        at which it peaks (cycles, relative to the start of the window) are its fundamental at that frequency,
        and so are the passive flap's (the paper's trailing-edge bending).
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

        def at_gait_frequency(angle: np.ndarray) -> tuple[float, float]:
            """(amplitude in degrees, peak phase in cycles) of the angle's fundamental; zeros without a gait."""
            amplitude, phase = fundamental(angle, self.control_dt_s, frequency) if frequency > 0 else (0.0, 0.0)
            return float(np.degrees(amplitude)), phase

        phases = []
        for k, angle in enumerate(states["joint_angles"][window].T, start=1):
            metrics[f"joint_amplitude_deg_{k}"], metrics[f"peak_phase_{k}"] = at_gait_frequency(angle)
            phases.append(metrics[f"peak_phase_{k}"])
        metrics["travelling_wave"] = is_backward_travelling_wave(np.array(phases)) if frequency > 0 else False
        metrics["flap_amplitude_deg"], metrics["flap_peak_phase"] = at_gait_frequency(states["flap_angle"][window])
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
        columns["flap_angle_deg"] = np.degrees(states["flap_angle"])
        return columns
