"""Aggregates of runs across tasks in rliable's manner (Agarwal et al., NeurIPS 2021), on scipy.

A score is one run's (one seed's) normalized result on one task (here a protocol). Every interval is a 95%
stratified percentile bootstrap: each task's runs are resampled apart (`scipy.stats.bootstrap`, paired=False,
one sample per task), so that a task with more runs does not stand in for another. rliable itself is archived;
these are its definitions:

- the aggregate is the IQM of all runs' scores (the mean of the middle half), or the mean below 10 runs;
- the performance profile at τ is the mean over tasks of the fraction of runs that score above τ;
- the probability of improvement of X over Y is the mean over tasks of P(X > Y) + ½ P(X = Y) between a run of
  X and a run of Y on that task (the Mann-Whitney U statistic over n m).
"""

from __future__ import annotations

import numpy as np

from bioswim.analysis.statistics import IQM_MIN_RUNS, Interval, bootstrap_interval, iqm


def check_tasks(scores_by_task: list[np.ndarray]) -> list[np.ndarray]:
    """The scores as float arrays, every task with at least one run."""
    arrays = [np.asarray(scores, dtype=float) for scores in scores_by_task]
    if not arrays or any(a.size == 0 for a in arrays):
        raise ValueError("every task needs at least one run's score")
    return arrays


def stratified_interval(arrays: list[np.ndarray], statistic) -> tuple[float, float]:
    """The 95% interval of statistic(*arrays, axis) with each array resampled apart; a single run stays as it is."""
    varied = [k for k, a in enumerate(arrays) if a.size > 1]
    if not varied:
        value = float(statistic(*arrays, axis=-1))
        return value, value

    def with_singletons(*samples, axis=-1):
        batch = samples[0].shape[:-1]
        full = [np.broadcast_to(a, (*batch, a.size)) for a in arrays]
        for k, sample in zip(varied, samples, strict=True):
            full[k] = sample
        return statistic(*full, axis=axis)

    return bootstrap_interval(tuple(arrays[k] for k in varied), with_singletons)


def aggregate_interval(scores_by_task: list[np.ndarray]) -> Interval:
    """The IQM (the mean below 10 runs) of all runs' scores, with its stratified-bootstrap 95% interval."""
    arrays = check_tasks(scores_by_task)
    runs = sum(a.size for a in arrays)
    statistic, name = (iqm, "IQM") if runs >= IQM_MIN_RUNS else (np.mean, "mean")

    def pooled(*samples, axis=-1):
        return statistic(np.concatenate(samples, axis=axis), axis=axis)

    low, high = stratified_interval(arrays, pooled)
    method = "one run per task" if all(a.size < 2 for a in arrays) else "stratified bootstrap"
    return Interval(float(pooled(*arrays)), low, high, runs, method, name)


def performance_profile(scores_by_task: list[np.ndarray], taus: np.ndarray) -> np.ndarray:
    """The fraction of runs scoring above each τ, averaged over tasks (shape of taus)."""
    arrays = check_tasks(scores_by_task)
    taus = np.asarray(taus, dtype=float)
    return np.mean([(a[:, None] > taus[None, :]).mean(axis=0) for a in arrays], axis=0)


def profile_band(scores_by_task: list[np.ndarray], taus: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The stratified-bootstrap 95% band (low, high) of the performance profile at each τ."""
    arrays = check_tasks(scores_by_task)
    bands = [
        stratified_interval(arrays, lambda *s, axis=-1, t=tau: above_fraction(s, t, axis))
        for tau in np.asarray(taus, dtype=float)
    ]
    return np.array([low for low, _ in bands]), np.array([high for _, high in bands])


def above_fraction(samples, tau: float, axis: int = -1) -> np.ndarray:
    """The mean over tasks of the fraction of (resampled) runs above τ."""
    return np.mean([(s > tau).mean(axis=axis) for s in samples], axis=0)


def improvement_probability(x: np.ndarray, y: np.ndarray, axis: int = -1) -> np.ndarray:
    """P(X > Y) + ½ P(X = Y) between the runs of x and of y on one task (along the runs' axis)."""
    x, y = np.moveaxis(np.asarray(x, dtype=float), axis, -1), np.moveaxis(np.asarray(y, dtype=float), axis, -1)
    greater = (x[..., :, None] > y[..., None, :]).mean(axis=(-2, -1))
    ties = (x[..., :, None] == y[..., None, :]).mean(axis=(-2, -1))
    return greater + 0.5 * ties


def improvement_interval(x_by_task: list[np.ndarray], y_by_task: list[np.ndarray]) -> Interval:
    """The probability that X improves on Y, averaged over tasks, with its stratified-bootstrap 95% interval."""
    xs, ys = check_tasks(x_by_task), check_tasks(y_by_task)
    if len(xs) != len(ys):
        raise ValueError(f"X has {len(xs)} tasks and Y {len(ys)}; give both the same tasks")
    tasks = len(xs)

    def averaged(*samples, axis=-1):
        return np.mean([improvement_probability(samples[k], samples[tasks + k], axis) for k in range(tasks)], axis=0)

    low, high = stratified_interval(xs + ys, averaged)
    method = "one run per task" if all(a.size < 2 for a in xs + ys) else "stratified bootstrap"
    runs = sum(a.size for a in xs + ys)
    return Interval(float(averaged(*xs, *ys)), low, high, runs, method, "probability of improvement")
