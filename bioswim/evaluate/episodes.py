"""Episodes of a task under a policy: the one rollout loop, and the beaver's action loops each held throughout."""

from __future__ import annotations

from collections.abc import Callable, Iterable
from typing import Any

from bioswim.tasks.base import Metrics, Policy, Series, Task


def run_episode(
    task: Task, act: Policy, seed: int = 0, on_step: Callable[[], Any] | None = None
) -> tuple[Metrics, Series]:
    """One episode choosing actions with act(observation): the task's metrics (and the return) and series.

    The task resets with the seed and records each step (`task.episode_record()`); the episode ends when the
    task terminates it or after `task.episode_steps`. `on_step`, when given, is called after each control
    step (a renderer grabs its frames there).
    """
    observation, _ = task.reset(seed=seed)
    record = task.episode_record()
    episode_return = 0.0
    for _ in range(task.episode_steps):
        action = act(observation)
        observation, reward, terminated, _, info = task.step(action)
        record.add(action, reward, info)
        episode_return += reward
        if on_step is not None:
            on_step()
        if terminated:
            break
    metrics, series = record.result()
    metrics["episode_return"] = float(episode_return)
    return metrics, series


def mean_metrics(episodes: list[Metrics]) -> Metrics:
    """Each metric's mean over episodes (a yes/no one: the fraction of episodes; text: the first episode's)."""
    mean: Metrics = {}
    for name, first in episodes[0].items():
        values = [episode[name] for episode in episodes]
        mean[name] = first if isinstance(first, str) else float(sum(float(v) for v in values) / len(values))
    return mean


def mean_over_episodes(task: Task, make_act: Callable[[], Policy], seeds: Iterable[int]) -> tuple[Metrics, Series]:
    """One episode per seed, each with a fresh policy from make_act: the mean metrics, and the first's series."""
    results = [run_episode(task, make_act(), seed=seed) for seed in seeds]
    return mean_metrics([metrics for metrics, _ in results]), results[0][1]


def try_loops(task: Task, actions: Iterable[int], seeds: Iterable[int] = (0,)) -> list[tuple[int, Metrics, Series]]:
    """Each action loop held throughout an episode per seed: (action, mean metrics, the first series) of each."""
    seeds = list(seeds)
    return [(a, *mean_over_episodes(task, lambda a=a: lambda observation: a, seeds)) for a in actions]


def best_loop(tried: list[tuple[int, Metrics, Series]]) -> tuple[int, Metrics, Series]:
    """The tried loop with the largest in-band fraction (ties: the smaller pitch range)."""
    return max(tried, key=lambda t: (t[1]["in_band_fraction"], -t[1]["pitch_range_deg"]))
