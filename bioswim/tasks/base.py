"""What every task offers the layers above it: Gymnasium's reset and step, and a record of each episode."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, Protocol

import numpy as np
from gymnasium.vector import VectorEnv
from gymnasium.vector.utils import batch_space

Metrics = dict[str, Any]  # one value per metric: a summary row's columns
Series = dict[str, np.ndarray]  # columns of one table (an episode's time series, a sweep)
Tables = dict[str, Series]  # NAME → columns, written as NAME.csv in the run folder
Policy = Callable[[np.ndarray], Any]  # act(observation) → action, for one episode


class Task(Protocol):
    """A Gymnasium env whose episodes an algorithm, an evaluation or a renderer can run and measure."""

    robot: Any  # the robot the task drives (`bioswim.robots`), with its physics readouts
    episode_steps: int  # control steps of one episode
    control_dt_s: float  # seconds of one control step

    def reset(self, *, seed: int | None = None, options: dict | None = None) -> tuple[np.ndarray, dict]:
        """Start an episode: the first observation and an info dict (Gymnasium's contract)."""
        ...

    def step(self, action: Any) -> tuple[np.ndarray, float, bool, bool, dict]:
        """One control step: observation, reward, terminated, truncated, info (Gymnasium's contract)."""
        ...

    def episode_record(self) -> EpisodeRecord:
        """A record of the episode just reset, that each step is added to."""
        ...


class EpisodeRecord(Protocol):
    """What a task records of one episode, step by step, for `bioswim.evaluate.episodes.run_episode`."""

    def add(self, action: Any, reward: float, info: dict) -> None:
        """Record one control step: the action taken, its reward and the step's info."""
        ...

    def result(self) -> tuple[Metrics, Series]:
        """The episode's metrics and its time series."""
        ...


class TaskVector(VectorEnv):
    """A task's batched path, `task.vectorized(num_envs, threads)` where it has one: num_envs copies as a VectorEnv."""

    def __init__(self, task: Task, num_envs: int) -> None:
        self.task = task
        self.num_envs = num_envs
        self.single_observation_space = task.observation_space
        self.single_action_space = task.action_space
        self.observation_space = batch_space(task.observation_space, num_envs)
        self.action_space = batch_space(task.action_space, num_envs)

    def seed_np_random(self, seed: int | list[int | None] | None) -> None:
        """Seed np_random from one int, or from Gymnasium's list of one seed per env (the first seeds it)."""
        if isinstance(seed, (list, tuple)):
            if len(seed) != self.num_envs:
                raise ValueError(f"seed: one int, or a list of {self.num_envs} seeds (one per env), not {len(seed)}")
            seed = seed[0]
        VectorEnv.reset(self, seed=seed)
