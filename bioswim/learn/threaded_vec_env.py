"""SB3's DummyVecEnv with its envs stepped in threads: for MuJoCo tasks, whose `mj_step` releases the GIL.

Each thread steps its own slice of the envs (env i in slice i mod threads), so an env is only ever touched by
one thread and its buffer slots by that thread alone; the calling thread steps the first slice itself, `threads − 1`
workers the others, so no thread only waits. The Python around each `mj_step` still takes turns on the GIL; the
physics runs in parallel. With one thread it is DummyVecEnv, step for step. The infos are handed on as
one-level copies, not DummyVecEnv's deep copy: each env step makes a fresh info dict (and a fresh terminal
observation), so copying the dicts is enough to keep a later step's writes out of an earlier step's infos.
"""

from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor

import numpy as np
from stable_baselines3.common.vec_env import DummyVecEnv


class ThreadedVecEnv(DummyVecEnv):
    """DummyVecEnv whose `step_wait` steps the envs in `threads` threads, each on a fixed slice of them."""

    def __init__(self, env_fns, threads: int) -> None:
        super().__init__(env_fns)
        if threads < 1:
            raise ValueError(f"threads must be ≥ 1, got {threads}")
        self.threads = min(threads, self.num_envs)
        self._slices = [range(start, self.num_envs, self.threads) for start in range(self.threads)]
        workers = self.threads - 1
        self._pool = ThreadPoolExecutor(workers, thread_name_prefix="bioswim-env") if workers else None

    def step_wait(self):
        """Step every env once on its action (resetting those whose episode ended), as DummyVecEnv does."""
        others = [self._pool.submit(self._step_slice, indices) for indices in self._slices[1:]] if self._pool else []
        try:
            self._step_slice(self._slices[0])
        finally:
            for done in others:
                done.result()  # waits for every worker (so none still writes), re-raising an env's exception here
        return (
            self._obs_from_buf(),
            np.copy(self.buf_rews),
            np.copy(self.buf_dones),
            [dict(info) for info in self.buf_infos],
        )

    def _step_slice(self, indices: range) -> None:
        """DummyVecEnv's step of each env in the slice, into its own buffer slots."""
        for i in indices:
            obs, self.buf_rews[i], terminated, truncated, self.buf_infos[i] = self.envs[i].step(self.actions[i])
            self.buf_dones[i] = terminated or truncated
            self.buf_infos[i]["TimeLimit.truncated"] = truncated and not terminated
            if self.buf_dones[i]:
                self.buf_infos[i]["terminal_observation"] = obs
                obs, self.reset_infos[i] = self.envs[i].reset()
            self._save_obs(i, obs)

    def close(self) -> None:
        """Close the envs and stop the threads."""
        if self._pool is not None:
            self._pool.shutdown(wait=True)
        super().close()
