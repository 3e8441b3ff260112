"""Learners compared on their learning curves: final scores aggregated across tasks, and time to a score.

A study whose summary rows are its runs' evaluation points (`summary_rows: metrics`: env_steps, wall_s and the
evaluated speed of each point, the run's own metrics beside) gives each point a score, a metric over a
normalizer (the evaluated speed over the best square wave's, say). A run's final score is its last point's.
The aggregates are `bioswim.analysis.aggregates`' (rliable's IQM, stratified bootstrap, improvement).
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pandas as pd

from bioswim.analysis.aggregates import aggregate_interval, improvement_interval
from bioswim.analysis.claims import ClaimResult, groups_of, runs_in
from bioswim.analysis.statistics import INCONCLUSIVE, Interval, bootstrap_interval, combine, decide
from bioswim.analysis.tables import ok_runs, select_rows

STEPS, WALL = "env_steps", "wall_s"  # the columns of an evaluation point: when, in env steps and in seconds


def scored(summary: pd.DataFrame, score: str, normalizer: str) -> pd.DataFrame:
    """The finished rows with a `score` column: the score metric over the normalizer, row by row."""
    rows = ok_runs(summary).copy()
    for column in (score, normalizer, STEPS, WALL):
        if column not in rows:
            raise KeyError(column)
    rows["score"] = rows[score].astype(float) / rows[normalizer].astype(float)
    return rows


def final_points(rows: pd.DataFrame) -> pd.DataFrame:
    """Each run's last evaluation point (its largest env_steps)."""
    return rows.sort_values(STEPS, kind="stable").groupby("run", sort=True).tail(1)


def scores_by_task(finals: pd.DataFrame, tasks: str) -> list[np.ndarray]:
    """The final scores of each task's runs, the tasks in sorted order."""
    return [group["score"].to_numpy() for _, group in finals.groupby(tasks, sort=True)]


def curves_of(rows: pd.DataFrame) -> tuple[np.ndarray, np.ndarray]:
    """Each run's scores and wall-clock times at every evaluation point: arrays (runs, points), NaN where missing."""
    score = rows.pivot_table(index="run", columns=STEPS, values="score", aggfunc="last").sort_index(axis=1)
    wall = rows.pivot_table(index="run", columns=STEPS, values=WALL, aggfunc="last").reindex_like(score)
    return score.to_numpy(dtype=float), wall.to_numpy(dtype=float)


def fractions(contender: tuple[np.ndarray, np.ndarray], reference: tuple[np.ndarray, np.ndarray], c, r) -> np.ndarray:
    """The time fraction for resamples c (B, n_c) and r (B, n_r) of run indices (inf: never reached).

    That is when the contender's mean curve first reaches the reference's mean final score, over the
    reference's mean final wall-clock.
    """
    (c_score, c_wall), (r_score, r_wall) = contender, reference
    with np.errstate(invalid="ignore"):
        curve, clock = np.nanmean(c_score[c], axis=-2), np.nanmean(c_wall[c], axis=-2)  # (B, points)
    target, end = r_score[r, -1].mean(axis=-1), r_wall[r, -1].mean(axis=-1)  # the reference's last point
    reached = curve >= target[:, None]
    first = np.argmax(reached, axis=-1)
    time = np.where(reached.any(axis=-1), np.take_along_axis(clock, first[:, None], axis=-1)[:, 0], np.inf)
    return time / end


def time_fraction_interval(contender: pd.DataFrame, reference: pd.DataFrame) -> Interval:
    """The contender's time to the reference's final score over the reference's time, with a 95% bootstrap interval.

    Each learner's runs are resampled apart; the reference's runs must share their last evaluation point, and
    their mean final score must be above zero (a reference that does not swim forward leaves nothing to reach).
    """
    c_curves, r_curves = curves_of(contender), curves_of(reference)
    if np.isnan(r_curves[0][:, -1]).any():
        raise ValueError("the reference's runs do not share their last evaluation point")
    if not (target := r_curves[0][:, -1].mean()) > 0:
        raise ValueError(f"the reference's mean final score {target:.3g} ≤ 0")
    n_c, n_r = len(c_curves[0]), len(r_curves[0])
    estimate = float(fractions(c_curves, r_curves, np.arange(n_c)[None, :], np.arange(n_r)[None, :])[0])
    if min(n_c, n_r) < 2:
        return Interval(estimate, estimate, estimate, n_c + n_r, "one run", "time fraction")

    def statistic(c_index: np.ndarray, r_index: np.ndarray, axis: int = -1) -> np.ndarray:
        c, r = np.atleast_2d(c_index).astype(int), np.atleast_2d(r_index).astype(int)
        return fractions(c_curves, r_curves, c, r)

    indices = (np.arange(n_c, dtype=float), np.arange(n_r, dtype=float))
    low, high = bootstrap_interval(indices, statistic)
    return Interval(estimate, low, high, n_c + n_r, "bootstrap", "time fraction")


def reaches_sooner(
    summary: pd.DataFrame,
    score: str,
    normalizer: str,
    contender: dict[str, Any],
    reference: dict[str, Any],
    fraction: float,
    by: list[str] = (),
) -> ClaimResult:
    """The contender's mean curve reaches the reference's mean final score within `fraction` of its wall-clock.

    Per group of `by`: the first evaluation point at which the contender's mean score (over its runs) is at
    least the reference's mean final score, its mean wall-clock over the reference's mean wall-clock at its
    end; the interval resamples each learner's runs apart. Never reaching it counts as an infinite time. A
    reference whose mean final score is not above zero (it does not swim forward) leaves nothing to reach: the
    group is inconclusive, not held by a contender that matches standing still.
    """
    rows = scored(summary, score, normalizer)
    measured, verdicts, used = {}, [], 0
    for label, group in groups_of(rows, list(by)):
        mine, theirs = select_rows(group, contender), select_rows(group, reference)
        if mine.empty or theirs.empty:
            measured[label] = {"verdict": INCONCLUSIVE, "why": "no finished run of one of the two"}
            verdicts.append(INCONCLUSIVE)
            continue
        try:
            interval = time_fraction_interval(mine, theirs)
        except ValueError as exc:  # no one final score to reach, or one at or below zero
            measured[label] = {"verdict": INCONCLUSIVE, "why": str(exc)}
            verdicts.append(INCONCLUSIVE)
            continue
        verdict = decide(interval, "<=", fraction)
        measured[label] = {**interval.as_dict(), "verdict": verdict}
        verdicts.append(verdict)
        used += runs_in(mine) + runs_in(theirs)
    expected = f"{contender} reaches {reference}'s final {score}/{normalizer} within {fraction:g} of its wall-clock"
    return ClaimResult(expected, measured, combine(verdicts), f"≤ {fraction:g}", "time fraction (bootstrap)", used)


def aggregate_table(
    summary: pd.DataFrame, score: str, normalizer: str, learners: str, tasks: str, title: str = ""
) -> pd.DataFrame:
    """Per learner: the aggregate final score [stratified 95% interval] over tasks, its runs, its mean wall-clock."""
    finals = final_points(scored(summary, score, normalizer))
    rows = []
    for learner, group in finals.groupby(learners, sort=True):
        interval = aggregate_interval(scores_by_task(group, tasks))
        rows.append(
            {
                learners: learner,
                "statistic": interval.statistic,
                "final score": f"{interval.estimate:.3g} [{interval.low:.3g}, {interval.high:.3g}]",
                "runs": interval.n,
                "mean wall-clock (s)": round(float(group[WALL].mean()), 1),
            }
        )
    table = pd.DataFrame(rows)
    table.attrs["title"] = title or f"Final {score} / {normalizer} per {learners}, aggregated over {tasks}"
    return table


def improvement_table(
    summary: pd.DataFrame, score: str, normalizer: str, learners: str, tasks: str, title: str = ""
) -> pd.DataFrame:
    """P(the row's learner improves on the column's) on final scores, averaged over tasks, with 95% intervals."""
    finals = final_points(scored(summary, score, normalizer))
    names = sorted(finals[learners].unique())
    by_learner = {name: finals[finals[learners] == name] for name in names}
    task_sets = {name: set(rows[tasks]) for name, rows in by_learner.items()}
    scores = {name: scores_by_task(rows, tasks) for name, rows in by_learner.items()}
    rows = []
    for x in names:
        row = {learners: x}
        for y in names:
            if x != y and task_sets[x] == task_sets[y]:  # compared task by task, so on the same tasks
                p = improvement_interval(scores[x], scores[y])
                row[y] = f"{p.estimate:.2f} [{p.low:.2f}, {p.high:.2f}]"
            else:
                row[y] = "—"
        rows.append(row)
    table = pd.DataFrame(rows)
    table.attrs["title"] = title or f"Probability that the row's {learners} improves on the column's, over {tasks}"
    return table
