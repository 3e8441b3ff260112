"""Claim checks: each decides one claim of a paper from a study's summary, with what it measured."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
import pandas as pd

from bioswim.analysis.tables import group_label, ok_runs, optimum_table, seed_mean


@dataclass
class ClaimResult:
    """What a claim expects, what the runs gave, and whether that holds."""

    expected: str
    measured: Any
    ok: bool


def wins_at_fraction(
    summary: pd.DataFrame, metric: str, contender: dict[str, Any], over: str, by: list[str], min_fraction: float
) -> ClaimResult:
    """The contender has the highest metric at ≥ min_fraction of the values of `over`, in every group of `by`."""
    ((key, value),) = contender.items()
    expected = f"{key}={value} highest {metric} at ≥ {min_fraction:.0%} of {over} values, per {', '.join(by)}"
    means = seed_mean(summary, metric, [*by, over, key])
    if means.empty:
        return ClaimResult(expected, "no finished runs", False)
    fractions = {}
    for group_values, group in means.groupby(by, sort=True):
        wins = [
            bool(at[metric][at[key] == value].max() >= at[metric].max())
            for _, at in group.groupby(over)
            if (at[key] == value).any() and len(at) > 1
        ]
        fractions[group_label(by, group_values)] = round(float(np.mean(wins)), 4) if wins else None
    ok = all(f is not None and f >= min_fraction for f in fractions.values())
    return ClaimResult(expected, fractions, ok)


def interior_optimum(summary: pd.DataFrame, metric: str, over: str, by: list[str]) -> ClaimResult:
    """In every group of `by`, the best value of `over` lies strictly inside the swept range."""
    expected = f"best {over} strictly inside the swept range, per {', '.join(by)}"
    means = seed_mean(summary, metric, [*by, over])
    if means.empty:
        return ClaimResult(expected, "no finished runs", False)
    measured = {}
    for group_values, group in means.groupby(by, sort=True):
        best = float(group.loc[group[metric].idxmax(), over])
        inside = bool(group[over].min() < best < group[over].max())
        measured[group_label(by, group_values)] = {f"best_{over}": best, "interior": inside}
    return ClaimResult(expected, measured, all(m["interior"] for m in measured.values()))


def optimum_found(summary: pd.DataFrame, metric: str, over: str, by: list[str]) -> ClaimResult:
    """Every group of `by` has finished runs at ≥ 3 values of `over`, so that its best value is found."""
    expected = f"a best {over} for every {', '.join(by)}, from ≥ 3 swept values each"
    means = seed_mean(summary, metric, [*by, over])
    if means.empty:
        return ClaimResult(expected, "no finished runs", False)
    counts = means.groupby(by)[over].nunique()
    table = optimum_table(summary, metric, over, by)
    measured = {group_label(by, tuple(r[k] for k in by)): float(r[f"best_{over}"]) for _, r in table.iterrows()}
    expected_groups = summary.groupby(by).ngroups
    ok = bool((counts >= 3).all()) and len(counts) == expected_groups
    return ClaimResult(expected, measured, ok)


def seed_mean_at_least(summary: pd.DataFrame, metric: str, threshold: float, by: list[str] = ()) -> ClaimResult:
    """The metric's mean over seeds is at least threshold, in every group of `by`."""
    expected = f"mean {metric} over seeds ≥ {threshold:g}" + (f", per {', '.join(by)}" if by else "")
    means = _group_means(summary, metric, list(by))
    if not means:
        return ClaimResult(expected, "no finished runs", False)
    return ClaimResult(expected, means, all(v >= threshold for v in means.values()))


def seed_mean_near_one(summary: pd.DataFrame, metric: str, tolerance: float, by: list[str] = ()) -> ClaimResult:
    """The ratio's mean over seeds is within tolerance of 1, in every group of `by`."""
    expected = f"mean {metric} over seeds within {tolerance:.0%} of 1" + (f", per {', '.join(by)}" if by else "")
    means = _group_means(summary, metric, list(by))
    if not means:
        return ClaimResult(expected, "no finished runs", False)
    return ClaimResult(expected, means, all(abs(v - 1.0) <= tolerance for v in means.values()))


def _group_means(summary: pd.DataFrame, metric: str, by: list[str]) -> dict[str, float]:
    """Mean of the metric over the finished runs of each group ('all seeds' when there are no groups)."""
    runs = ok_runs(summary)
    if runs.empty or metric not in runs:
        return {}
    if not by:
        return {"all seeds": round(float(runs[metric].mean()), 4)}
    return {group_label(by, k): round(float(v), 4) for k, v in runs.groupby(by, sort=True)[metric].mean().items()}


def all_at_most(summary: pd.DataFrame, metrics: list[str], threshold: float) -> ClaimResult:
    """Every listed metric is at most threshold in every finished run; measured is each one's worst run."""
    expected = f"{', '.join(metrics)} ≤ {threshold:g} in every run"
    runs = ok_runs(summary)
    if runs.empty or any(m not in runs for m in metrics):
        return ClaimResult(expected, "no finished runs", False)
    worst = {m: round(float(runs[m].max()), 5) for m in metrics}
    return ClaimResult(expected, worst, all(v <= threshold for v in worst.values()))
