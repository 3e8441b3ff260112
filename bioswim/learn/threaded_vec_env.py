"""SB3's DummyVecEnv with its envs stepped in threads: for MuJoCo tasks, whose `mj_step` releases the GIL.

Each step, every thread takes the next env that no thread has taken yet (`bioswim.work_threads`), so an env
and its buffer slots are touched by one thread a step, and a slow env holds up no queue of envs behind it.
The Python around each `mj_step` still takes turns on the GIL; the physics runs in parallel. With one thread
it is DummyVecEnv, step for step. The infos are handed on as one-level copies, not DummyVecEnv's deep copy:
each env step makes a fresh info dict (and a fresh terminal observation), so copying the dicts is enough to
keep a later step's writes out of an earlier step's infos.
"""

from __future__ import annotations

import numpy as np
from stable_baselines3.common.vec_env import DummyVecEnv

from bioswim.work_threads import WorkThreads


class ThreadedVecEnv(DummyVecEnv):
    """DummyVecEnv whose `step_wait` steps the envs in `threads` threads, each taking the next env not yet taken."""

    def __init__(self, env_fns, threads: int) -> None:
        super().__init__(env_fns)
        self._threads = WorkThreads(min(threads, self.num_envs), "bioswim-env")
        self.threads = self._threads.threads

    def step_wait(self):
        """Step every env once on its action (resetting those whose episode ended), as DummyVecEnv does."""
        self._threads.each(self._step_env, self.num_envs)
        return (
            self._obs_from_buf(),
            np.copy(self.buf_rews),
            np.copy(self.buf_dones),
            [dict(info) for info in self.buf_infos],
        )

    def _step_env(self, i: int) -> None:
        """DummyVecEnv's step of env i, into its own buffer slots."""
        obs, self.buf_rews[i], terminated, truncated, self.buf_infos[i] = self.envs[i].step(self.actions[i])
        self.buf_dones[i] = terminated or truncated
        self.buf_infos[i]["TimeLimit.truncated"] = truncated and not terminated
        if self.buf_dones[i]:
            self.buf_infos[i]["terminal_observation"] = obs
            obs, self.reset_infos[i] = self.envs[i].reset()
        self._save_obs(i, obs)

    def close(self) -> None:
        """Close the envs and stop the threads."""
        self._threads.close()
        super().close()
