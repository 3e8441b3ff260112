"""An SB3 `VecEnv` over a Gymnasium `VectorEnv` that steps all its envs in one call (one numpy step)."""

from __future__ import annotations

import time
from collections.abc import Sequence
from typing import Any

import numpy as np
from gymnasium.vector import VectorEnv
from stable_baselines3.common.vec_env.base_vec_env import VecEnv


class BatchedVecEnv(VecEnv):
    """SB3 view of a batched Gymnasium vector env whose episodes all end on the same step.

    It resets on the step that ends the episodes (SB3's convention), puts each env's final observation in
    `infos[i]["terminal_observation"]`, and reports episodes in `infos[i]["episode"]` as SB3's Monitor does.
    """

    def __init__(self, vector_env: VectorEnv) -> None:
        self.vector_env = vector_env
        super().__init__(vector_env.num_envs, vector_env.single_observation_space, vector_env.single_action_space)
        self._actions: np.ndarray | None = None
        self._returns = np.zeros(self.num_envs)
        self._lengths = np.zeros(self.num_envs, dtype=int)
        self._started = time.time()

    def reset(self) -> np.ndarray:
        """Reset every env (seeded by `seed()` when it was called)."""
        seed = self._seeds[0] if self._seeds and self._seeds[0] is not None else None
        observations, _ = self.vector_env.reset(seed=seed)
        self._seeds = []
        self._returns[:] = 0.0
        self._lengths[:] = 0
        return observations

    def step_async(self, actions: np.ndarray) -> None:
        """Keep the actions for step_wait."""
        self._actions = actions

    def step_wait(self):
        """Step every env at once; on the episodes' end, record them and reset."""
        observations, rewards, terminated, truncated, _ = self.vector_env.step(self._actions)
        dones = np.logical_or(terminated, truncated)
        self._returns += rewards
        self._lengths += 1
        infos: list[dict[str, Any]] = [{} for _ in range(self.num_envs)]
        if dones.any():
            if not dones.all():
                raise RuntimeError("BatchedVecEnv needs envs whose episodes end together")
            for i, info in enumerate(infos):
                info["terminal_observation"] = observations[i]
                info["TimeLimit.truncated"] = bool(truncated[i] and not terminated[i])
                info["episode"] = {"r": self._returns[i], "l": int(self._lengths[i]), "t": time.time() - self._started}
            observations = self.reset()
        return observations, rewards.astype(np.float32), dones, infos

    def close(self) -> None:
        """Close the vector env."""
        self.vector_env.close()

    def get_attr(self, attr_name: str, indices=None) -> list[Any]:
        """The vector env's attribute, once per env asked for."""
        return [getattr(self.vector_env, attr_name)] * len(self._get_indices(indices))

    def set_attr(self, attr_name: str, value: Any, indices=None) -> None:
        """Set an attribute of the vector env (shared by all its envs)."""
        setattr(self.vector_env, attr_name, value)

    def env_method(self, method_name: str, *method_args, indices=None, **method_kwargs) -> list[Any]:
        """Call a method of the vector env, once per env asked for."""
        result = getattr(self.vector_env, method_name)(*method_args, **method_kwargs)
        return [result] * len(self._get_indices(indices))

    def env_is_wrapped(self, wrapper_class: type, indices=None) -> Sequence[bool]:
        """No env of a batched vector env is wrapped."""
        return [False] * len(self._get_indices(indices))
