"""An SB3 `VecEnv` over a Gymnasium `VectorEnv` that steps all its envs in one call (numpy, or robots in threads)."""

from __future__ import annotations

import time
from collections.abc import Sequence
from typing import Any

import numpy as np
from gymnasium.vector import AutoresetMode, VectorEnv
from stable_baselines3.common.vec_env.base_vec_env import VecEnv


class BatchedVecEnv(VecEnv):
    """SB3 view of a batched Gymnasium vector env: envs reset on the step their episode ends (SB3's convention).

    A vector env with same-step autoreset resets its ended envs itself and hands their last observations in
    `info["final_obs"]`; one with next-step autoreset must end all its episodes together, and this resets it.
    `infos[i]` holds env i's own info values (from Gymnasium's masked info arrays; an ended env's from
    `final_info`) and `TimeLimit.truncated`, as DummyVecEnv's do; an ended env's last observation goes into
    `infos[i]["terminal_observation"]`, its episode into `infos[i]["episode"]` as SB3's Monitor reports it.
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
        """Step every env at once; record each episode that ended, and reset its env."""
        observations, rewards, terminated, truncated, info = self.vector_env.step(self._actions)
        dones = np.logical_or(terminated, truncated)
        self._returns += rewards
        self._lengths += 1
        infos = self._env_infos(info)
        for i, env_info in enumerate(infos):
            env_info["TimeLimit.truncated"] = bool(truncated[i] and not terminated[i])
        if dones.any():
            same_step = self.vector_env.metadata.get("autoreset_mode") == AutoresetMode.SAME_STEP
            if not (same_step or dones.all()):
                raise RuntimeError("BatchedVecEnv needs envs whose episodes end together, or same-step autoreset")
            last_observations = info["final_obs"] if same_step else observations
            elapsed = time.time() - self._started
            for i in np.flatnonzero(dones):
                infos[i]["terminal_observation"] = last_observations[i]
                infos[i]["episode"] = {"r": self._returns[i], "l": int(self._lengths[i]), "t": elapsed}
            self._returns[dones] = 0.0
            self._lengths[dones] = 0
            if not same_step:
                observations = self.reset()
        return observations, rewards.astype(np.float32), dones, infos

    def _env_infos(self, info: dict[str, Any]) -> list[dict[str, Any]]:
        """Each env's own info values, from the vector env's masked arrays (an ended env's from `final_info`)."""
        infos: list[dict[str, Any]] = [{} for _ in range(self.num_envs)]
        for source in (info, info.get("final_info", {})):
            for key, values in source.items():
                if key.startswith("_") or key in ("final_obs", "final_info"):
                    continue
                for i in np.flatnonzero(source.get(f"_{key}", np.ones(self.num_envs, dtype=bool))):
                    infos[i][key] = values[i].item() if isinstance(values[i], np.generic) else values[i]
        return infos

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
