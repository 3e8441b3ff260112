"""Claim checks: each decides one claim of a paper from a study's summary, with what it measured."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
import pandas as pd

from bioswim.analysis.tables import group_label, optimum_table, seed_mean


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
