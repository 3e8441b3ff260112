"""Many ODE fish in the speed task at once, on the batched numpy path: `bioswim/FishSpeed-v0`'s vector env."""

from __future__ import annotations

from typing import Any

import numpy as np
from gymnasium.vector import AutoresetMode

from bioswim.robots.divergence import Diverged
from bioswim.robots.fish_ode import BatchIntegrator
from bioswim.tasks.base import TaskVector
from bioswim.tasks.swim_speed import DISCRETE_COMMANDS, SpeedOverWindow, SwimSpeed


class SwimSpeedVector(TaskVector):
    """Many ODE fish in the speed task on the batched numpy path; all episodes start and end together."""

    metadata = {"autoreset_mode": AutoresetMode.NEXT_STEP, "render_modes": []}

    def __init__(self, task: SwimSpeed, num_envs: int) -> None:
        super().__init__(task, num_envs)
        self._limit = task.robot.command_limit_rad
        self._speed_bound = task.robot.speed_bound_m_s
        self._reset_state()

    def _reset_state(self) -> None:
        self._fish = BatchIntegrator(self.task.robot.coefficients, self.num_envs)
        self._reward = SpeedOverWindow(self.task.reward_window_steps, self.task.control_dt_s, self.num_envs)
        self._commands = np.zeros(self.num_envs)  # φc / Φ held over the last step
        self._ended = False

    def reset(self, *, seed: int | list[int | None] | None = None, options: dict | None = None):
        """Start every episode with the fish at rest."""
        self.seed_np_random(seed)
        self._reset_state()
        return self._observations(), {}

    def step(self, actions):
        """Hold φc = a Φ for one control step in every env; the step after the episode's end resets them."""
        if self._ended:
            observations, info = self.reset()
            zeros = np.zeros(self.num_envs, dtype=bool)
            return observations, np.zeros(self.num_envs), zeros, zeros.copy(), info
        task = self.task
        if task.discrete:
            commands = DISCRETE_COMMANDS[np.asarray(actions, dtype=int).reshape(self.num_envs)]
        else:
            commands = np.clip(np.asarray(actions, dtype=float).reshape(self.num_envs), -1.0, 1.0)
        self._commands = commands
        commands = np.clip(commands * task.amplitude_rad, -self._limit, self._limit)
        with np.errstate(over="ignore", invalid="ignore"):
            for _ in range(task.nstep):
                self._fish.step(commands)
        if not np.all(np.abs(self._fish.speed) <= self._speed_bound):
            raise Diverged(f"a forward speed left the bound ±{self._speed_bound} m/s or is not finite")
        rewards = self._reward.reward(self._fish.position.copy())
        self._ended = self._reward.count >= task.episode_steps
        terminated = np.zeros(self.num_envs, dtype=bool)
        truncated = np.full(self.num_envs, self._ended)
        return self._observations(), rewards, terminated, truncated, {}

    def _observations(self) -> np.ndarray:
        fish = self._fish
        drawing = self.task.drawing
        if drawing is not None:
            return np.stack([drawing.draw(x, a) for x, a in zip(fish.position, fish.fin, strict=True)])
        state = [fish.position, fish.speed, fish.fin, fish.fin_rate] + [self._commands] * self.task.observes_command
        return np.stack(state, axis=1).astype(np.float32)


def make_fish_speed_vector(num_envs: int = 1, **kwargs: Any) -> SwimSpeedVector:
    """Gymnasium vector entry point: num_envs fish on the batched numpy path (the keys `make_env` takes)."""
    from bioswim.tasks.registry import make_env  # the registry names this entry point: imported when called

    if kwargs.pop("render_mode", None) is not None:
        raise ValueError("render_mode: the batched path draws nothing; gym.make(id, render_mode=...) draws one env")
    return SwimSpeedVector(make_env(**kwargs), num_envs)
