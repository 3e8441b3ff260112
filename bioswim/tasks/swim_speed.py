"""Swim as fast as possible against the flow (seed 001): `bioswim/FishSpeed-v0`."""

from __future__ import annotations

import math
from typing import Annotated, Any

import gymnasium as gym
import numpy as np
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space
from pydantic import Field

from bioswim.analysis.gait import bang_bang_fraction, mean_speed
from bioswim.errors import ConfigError
from bioswim.robots.divergence import Diverged
from bioswim.robots.fish_ode import BatchIntegrator, FishODE

Positive = Annotated[float, Field(gt=0)]


class SwimSpeed(gym.Env):
    """Observation [x, x', α, α'], action a ∈ [−1, 1] giving φc = a Φ, reward the speed over the last second."""

    metadata = {"render_modes": []}

    def __init__(
        self,
        robot: FishODE,
        amplitude_deg: Annotated[float, Field(gt=0)] = 60.0,
        control_dt_s: Positive = 0.02,
        episode_s: Positive = 40.0,
        transient_s: Annotated[float, Field(ge=0)] = 20.0,
        reward_window_s: Positive = 1.0,
        record_interval_s: Positive = 0.1,
    ) -> None:
        self.robot = robot
        self.amplitude_rad = math.radians(amplitude_deg)
        self.control_dt_s = control_dt_s
        self.nstep = _substeps(control_dt_s, robot.timestep_s)
        self.episode_steps = round(episode_s / control_dt_s)
        self.transient_s = transient_s
        self.reward_window_steps = max(1, round(reward_window_s / control_dt_s))
        self.record_every = max(1, round(record_interval_s / control_dt_s))
        self.action_space = gym.spaces.Box(-1.0, 1.0, shape=(1,), dtype=np.float32)
        # bounds the state cannot leave without diverging: x, x' within the speed bound, α within ±π
        speed = robot.speed_bound_m_s
        high = np.array([speed * episode_s, speed, np.pi, 1e3], dtype=np.float32)
        self.observation_space = gym.spaces.Box(-high, high, dtype=np.float32)
        self._positions = np.zeros(self.reward_window_steps)
        self._steps = 0

    @classmethod
    def check_config(cls, task: dict[str, Any], robot: dict[str, Any]) -> None:
        """Reject an amplitude outside the servo's range, a control step the robot cannot keep, an empty window."""
        limit, amplitude = robot["command_limit_deg"], task["amplitude_deg"]
        if amplitude > limit:
            raise ConfigError(
                f"task.amplitude_deg={amplitude:g} is outside the servo's range: allowed (0, {limit:g}] deg "
                "(robot.command_limit_deg)"
            )
        _substeps(task["control_dt_s"], robot["timestep_s"])
        episode, transient = task["episode_s"], task["transient_s"]
        if transient >= episode:
            raise ConfigError(f"task.transient_s={transient:g} must be shorter than task.episode_s={episode:g}")

    def control_times(self) -> np.ndarray:
        """Times (s) at the end of each control step of an episode."""
        return self.control_dt_s * np.arange(1, self.episode_steps + 1)

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        """Start an episode with the fish at rest."""
        super().reset(seed=seed)
        self.robot.reset(self.np_random)
        self._positions[:] = 0.0
        self._steps = 0
        return self._observation(), {}

    def step(self, action):
        """Hold φc = a Φ for one control step; reward is the mean speed over the last reward window."""
        command = float(action[0]) * self.amplitude_rad
        self.robot.step(command, self.nstep)
        slot = self._steps % self.reward_window_steps
        oldest = self._positions[slot]
        position = self.robot.position()
        self._positions[slot] = position
        self._steps += 1
        window = min(self._steps, self.reward_window_steps)
        reward = (position - oldest) / (window * self.control_dt_s)
        truncated = self._steps >= self.episode_steps
        return self._observation(), reward, False, truncated, {"command_rad": command}

    def _observation(self) -> np.ndarray:
        r = self.robot
        return np.array((r.position(), r.forward_speed(), r.fin_angle(), r.fin_rate()), dtype=np.float32)

    def evaluate_open_loop(self, normalized_commands: np.ndarray) -> tuple[dict[str, float], dict[str, np.ndarray]]:
        """Run one episode under a fixed command sequence in [−1, 1]: metrics and a decimated time series."""
        commands = np.clip(np.asarray(normalized_commands, dtype=float), -1.0, 1.0)
        robot = self.robot
        robot.reset()
        n = len(commands)
        names = ("position", "forward_speed", "fin_angle", "fin_rate", "servo_angle", "thrust_per_mass")
        readouts = [getattr(robot, name) for name in names]
        series = np.empty((n, len(names)))
        for i, command in enumerate((commands * self.amplitude_rad).tolist()):
            robot.step(command, self.nstep)
            series[i] = [read() for read in readouts]
        times = self.control_times()[:n]
        position, _, fin, _, _, thrust = series.T
        after = times >= self.transient_s
        metrics = {
            "mean_speed": mean_speed(position, times, self.transient_s),
            "bang_bang_fraction": bang_bang_fraction(commands[after]),
            "mean_thrust_n": float(np.mean(thrust[after]) * robot.mass_kg),
            "fin_amplitude_deg": float(np.degrees(np.max(np.abs(fin[after])))),
        }
        keep = slice(self.record_every - 1, None, self.record_every)
        columns = {"t_s": times[keep], "command_deg": np.degrees(commands[keep] * self.amplitude_rad)}
        columns.update({name: series[keep, k] for k, name in enumerate(names)})
        return metrics, columns


def _substeps(control_dt_s: float, timestep_s: float) -> int:
    """Integration steps per control step; the control step must be a whole number of them."""
    ratio = control_dt_s / timestep_s
    nstep = round(ratio)
    if nstep < 1 or abs(ratio - nstep) > 1e-6:
        raise ConfigError(
            f"task.control_dt_s={control_dt_s:g} must be a whole multiple of robot.timestep_s={timestep_s:g}"
        )
    return nstep


class SwimSpeedVector(VectorEnv):
    """Many ODE fish in the speed task on the batched numpy path; all episodes start and end together."""

    metadata = {"autoreset_mode": AutoresetMode.NEXT_STEP, "render_modes": []}

    def __init__(self, task: SwimSpeed, num_envs: int) -> None:
        self.task = task
        self.num_envs = num_envs
        self.single_observation_space = task.observation_space
        self.single_action_space = task.action_space
        self.observation_space = batch_space(task.observation_space, num_envs)
        self.action_space = batch_space(task.action_space, num_envs)
        self._limit = task.robot.command_limit_rad
        self._speed_bound = task.robot.speed_bound_m_s
        self._reset_state()

    def _reset_state(self) -> None:
        self._fish = BatchIntegrator(self.task.robot.coefficients, self.num_envs)
        self._positions = np.zeros((self.task.reward_window_steps, self.num_envs))
        self._steps = 0
        self._ended = False

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        """Start every episode with the fish at rest."""
        super().reset(seed=seed)
        self._reset_state()
        return self._observations(), {}

    def step(self, actions):
        """Hold φc = a Φ for one control step in every env; the step after the episode's end resets them."""
        if self._ended:
            observations, info = self.reset()
            zeros = np.zeros(self.num_envs, dtype=bool)
            return observations, np.zeros(self.num_envs), zeros, zeros.copy(), info
        task = self.task
        commands = np.clip(np.asarray(actions, dtype=float).reshape(self.num_envs), -1.0, 1.0)
        commands = np.clip(commands * task.amplitude_rad, -self._limit, self._limit)
        with np.errstate(over="ignore", invalid="ignore"):
            for _ in range(task.nstep):
                self._fish.step(commands)
        if not np.all(np.abs(self._fish.speed) <= self._speed_bound):
            raise Diverged(f"a forward speed left the bound ±{self._speed_bound} m/s or is not finite")
        slot = self._steps % task.reward_window_steps
        oldest = self._positions[slot].copy()
        self._positions[slot] = self._fish.position
        self._steps += 1
        window = min(self._steps, task.reward_window_steps)
        rewards = (self._fish.position - oldest) / (window * task.control_dt_s)
        self._ended = self._steps >= task.episode_steps
        terminated = np.zeros(self.num_envs, dtype=bool)
        truncated = np.full(self.num_envs, self._ended)
        return self._observations(), rewards, terminated, truncated, {}

    def _observations(self) -> np.ndarray:
        fish = self._fish
        return np.stack([fish.position, fish.speed, fish.fin, fish.fin_rate], axis=1).astype(np.float32)


def make_fish_speed(robot: dict[str, Any] | None = None, **task: Any) -> SwimSpeed:
    """Gymnasium entry point: the ODE fish with the given robot parameters, in the speed task."""
    return SwimSpeed(FishODE(**(robot or {})), **task)


def make_fish_speed_vector(num_envs: int = 1, robot: dict[str, Any] | None = None, **task: Any) -> SwimSpeedVector:
    """Gymnasium vector entry point: num_envs fish on the batched numpy path."""
    return SwimSpeedVector(make_fish_speed(robot, **task), num_envs)
