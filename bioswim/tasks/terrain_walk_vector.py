"""Many hexapods walking one terrain at once: `bioswim/HexapodTerrain-v0`'s vector env, TerrainWalk's batched path.

Env i gives the transitions TerrainWalk gives alone, number for number: the same physics (its robot a deep copy
of the task's, stepped by `Hexapod.step`), observation, reward (`walk_reward`) and ends. Episodes end apart, so
each env resets on the step its episode ends (Gymnasium's same-step autoreset): that step returns the new
episode's first observation, with the last one in `info["final_obs"]` and that step's info values
(`legs_lifted`, `x_m`) in `info["final_info"]`, each masked by its `_key` array as Gymnasium's infos are.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from gymnasium.vector import AutoresetMode

from bioswim.robots.hexapod_fleet import HexapodFleet
from bioswim.tasks.base import TaskVector
from bioswim.tasks.terrain_walk import TerrainWalk, walk_reward


class TerrainWalkVector(TaskVector):
    """num_envs copies of the land walk, their robots stepped together in `threads` threads."""

    metadata = {"autoreset_mode": AutoresetMode.SAME_STEP, "render_modes": []}

    def __init__(self, task: TerrainWalk, num_envs: int, threads: int) -> None:
        super().__init__(task, num_envs)
        self.fleet = HexapodFleet(task.robot, num_envs, threads)
        self._commands = np.zeros((num_envs, task.robot.joint_count))
        self._count = np.zeros(num_envs, dtype=int)
        self._last_x = np.zeros(num_envs)

    def reset(self, *, seed: int | list[int | None] | None = None, options: dict | None = None):
        """Spawn every robot standing above the start of the terrain (no randomness: the seed only seeds np_random)."""
        self.seed_np_random(seed)
        for index in range(self.num_envs):
            self.fleet.reset(index)
        self._count[:] = 0
        observations, self._last_x[:] = self._observe(range(self.num_envs))
        return observations, {}

    def step(self, actions):
        """Hold each env's joint velocities for one control step; an env whose episode ends resets in the same step."""
        task = self.task
        np.multiply(actions, task.robot.max_joint_speed_rad_s, out=self._commands)
        self.fleet.step(self._commands, task.nstep)
        observations, _ = self._observe(range(self.num_envs))
        x = observations[:, 0].astype(np.float64)
        rewards, lifted = walk_reward(x, self._last_x, observations[:, -6:], task.cases, task.gait_weight)
        self._last_x = x
        self._count += 1
        terminated = self.fleet.is_flipped() | self.fleet.is_off_field()
        truncated = self._count >= task.episode_steps
        ended = terminated | truncated
        step_info = {"legs_lifted": lifted, "_legs_lifted": ~ended, "x_m": x.copy(), "_x_m": ~ended}
        info: dict[str, Any] = step_info
        if ended.any():
            final_info = {"legs_lifted": lifted, "_legs_lifted": ended, "x_m": x.copy(), "_x_m": ended}
            info = {**step_info, "final_info": final_info, "_final_info": ended}
            info["final_obs"], info["_final_obs"] = np.full(self.num_envs, None, dtype=object), ended
            restarted = np.flatnonzero(ended)
            for index in restarted:
                info["final_obs"][index] = observations[index].copy()
                self.fleet.reset(index)
            self._count[restarted] = 0
            observations[restarted], self._last_x[restarted] = self._observe(restarted)
        return observations, rewards, terminated, truncated, info

    def _observe(self, indices) -> tuple[np.ndarray, np.ndarray]:
        """TerrainWalk's observations of the envs at `indices` (float32 rows) and their bodies' x (m, float64)."""
        configurations = self.fleet.configurations(indices)
        out = np.empty((len(configurations), *self.single_observation_space.shape), dtype=np.float32)
        out[:, : configurations.shape[1]] = configurations
        out[:, configurations.shape[1] :] = self.fleet.foot_contacts(indices)
        return out, configurations[:, 0]

    def close_extras(self, **kwargs: Any) -> None:
        """Stop the fleet's threads (VectorEnv.close calls this once)."""
        self.fleet.close()


def make_hexapod_terrain_vector(num_envs: int = 1, threads: int = 1, **kwargs: Any) -> TerrainWalkVector:
    """Gymnasium vector entry point: num_envs land walks stepped in `threads` threads (the keys `make_env` takes)."""
    from bioswim.tasks.registry import make_env  # the registry names this entry point: imported when called

    if kwargs.pop("render_mode", None) is not None:
        raise ValueError("render_mode: the batched path draws nothing; gym.make(id, render_mode=...) draws one env")
    return TerrainWalkVector(make_env(**kwargs), num_envs, threads)
