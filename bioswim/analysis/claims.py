"""Claim checks: each decides one claim of a paper from a study's summary, with what it measured."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
import pandas as pd

from bioswim.analysis.tables import cross_table, group_label, ok_runs, optimum_table, seed_mean


@dataclass
class ClaimResult:
    """What a claim expects, what the runs gave, and whether that holds."""

    expected: str
    measured: Any
    ok: bool


def selection_text(where: dict[str, Any] | None) -> str:
    """' (k=v, ...)' for a row selection, '' for none."""
    return " (" + ", ".join(f"{k}={v}" for k, v in where.items()) + ")" if where else ""


def select_rows(summary: pd.DataFrame, where: dict[str, Any] | None) -> pd.DataFrame:
    """The rows whose columns have the given values (all rows when where is empty)."""
    for key, value in (where or {}).items():
        if key not in summary:
            raise KeyError(key)  # no finished run reported it (or the study names a column that does not exist)
        summary = summary[np.isclose(summary[key], value) if isinstance(value, float) else summary[key] == value]
    return summary


def wins_at_fraction(
    summary: pd.DataFrame,
    metric: str,
    contender: dict[str, Any],
    over: str,
    by: list[str],
    min_fraction: float,
    where: dict[str, Any] | None = None,
) -> ClaimResult:
    """The contender has the highest metric at ≥ min_fraction of the values of `over`, in every group of `by`.

    `where` first keeps only the rows with the given values (e.g. one robot of a sweep over robots).
    """
    ((key, value),) = contender.items()
    expected = f"{key}={value} highest {metric} at ≥ {min_fraction:.0%} of {over} values, per {', '.join(by)}"
    expected += selection_text(where)
    summary = select_rows(summary, where)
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


def interior_optimum(
    summary: pd.DataFrame, metric: str, over: str, by: list[str], where: dict[str, Any] | None = None
) -> ClaimResult:
    """In every group of `by`, the best value of `over` lies strictly inside the swept range (rows of `where`)."""
    expected = f"best {over} strictly inside the swept range, per {', '.join(by)}"
    expected += selection_text(where)
    means = seed_mean(select_rows(summary, where), metric, [*by, over])
    if means.empty:
        return ClaimResult(expected, "no finished runs", False)
    measured = {}
    for group_values, group in means.groupby(by, sort=True):
        best = float(group.loc[group[metric].idxmax(), over])
        inside = bool(group[over].min() < best < group[over].max())
        measured[group_label(by, group_values)] = {f"best_{over}": best, "interior": inside}
    return ClaimResult(expected, measured, all(m["interior"] for m in measured.values()))


def optimum_moves_with(
    summary: pd.DataFrame, metric: str, over: str, along: str, where: dict[str, Any] | None = None
) -> ClaimResult:
    """The best value of `over` rises with `along` (`where` selects rows first, e.g. one waveform).

    Rising: the best never falls from one value of `along` to the next, and it ends above where it began.
    """
    expected = f"best {over} rises with {along}" + selection_text(where)
    table = optimum_table(select_rows(summary, where), metric, over, [along])
    if len(table) < 2:
        return ClaimResult(expected, "fewer than two finished values of " + along, False)
    best = table[f"best_{over}"].to_numpy(dtype=float)
    measured = {group_label([along], value): float(b) for value, b in zip(table[along], best, strict=True)}
    ok = bool(np.all(np.diff(best) >= 0) and best[-1] > best[0])
    return ClaimResult(expected, measured, ok)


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


def seed_mean_at_least(
    summary: pd.DataFrame, metric: str, threshold: float, by: list[str] = (), where: dict[str, Any] | None = None
) -> ClaimResult:
    """The metric's mean over seeds is at least threshold, in every group of `by` (of the rows of `where`)."""
    expected = f"mean {metric} over seeds ≥ {threshold:g}" + (f", per {', '.join(by)}" if by else "")
    expected += selection_text(where)
    means = _group_means(select_rows(summary, where), metric, list(by))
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


def all_at_least(summary: pd.DataFrame, metrics: list[str], threshold: float) -> ClaimResult:
    """Every listed metric is at least threshold in every finished run; measured is each one's worst run."""
    expected = f"{', '.join(metrics)} ≥ {threshold:g} in every run"
    runs = ok_runs(summary)
    if runs.empty or any(m not in runs for m in metrics):
        return ClaimResult(expected, "no finished runs", False)
    values = {m: pd.to_numeric(runs[m], errors="coerce") for m in metrics}
    undefined = {m: int(v.isna().sum()) for m, v in values.items() if v.isna().any()}
    if undefined:
        return ClaimResult(expected, {f"{m} undefined in runs": n for m, n in undefined.items()}, False)
    worst = {m: round(float(v.min()), 5) for m, v in values.items()}
    return ClaimResult(expected, worst, all(v >= threshold for v in worst.values()))


def all_true(
    summary: pd.DataFrame, metric: str, by: list[str] = (), where: dict[str, Any] | None = None
) -> ClaimResult:
    """A yes/no metric is true in every finished run (of `where`); measured is how many, per group of `by`."""
    expected = f"{metric} in every run" + (
        " (" + ", ".join(f"{k}={v}" for k, v in where.items()) + ")" if where else ""
    )
    runs = select_rows(ok_runs(summary), where)
    if runs.empty or metric not in runs:
        return ClaimResult(expected, "no finished runs", False)
    flags = runs[metric].astype(str).str.lower() == "true"
    groups = runs.groupby(list(by), sort=True) if by else [((), runs)]
    measured = {}
    for values, rows in groups:
        label = group_label(list(by), values) if by else "all runs"
        measured[label] = f"{int(flags[rows.index].sum())} of {len(rows)}"
    return ClaimResult(expected, measured, bool(flags.all()))


def smallest_relative_spread(summary: pd.DataFrame, parameters: list[str], target: str, by: list[str]) -> ClaimResult:
    """Across the repeats of each group, `target` has the smallest relative spread (std/|mean|) of the parameters."""
    expected = f"{target} has the smallest spread across repeats (std/|mean|) of {len(parameters)} parameters"
    runs = ok_runs(summary)
    if runs.empty or any(p not in runs for p in parameters):
        return ClaimResult(expected, "no finished runs", False)
    measured, ok = {}, True
    for values, rows in runs.groupby(by, sort=True):
        if len(rows) < 2:
            return ClaimResult(expected, f"fewer than two repeats in {group_label(by, values)}", False)
        spread = {p: float(rows[p].std(ddof=1) / abs(rows[p].mean())) for p in parameters}
        smallest = min(spread, key=spread.get)
        measured[group_label(by, values)] = {"smallest": smallest, target: round(spread[target], 4)}
        ok = ok and smallest == target
    return ClaimResult(expected, measured, ok)


def reported_beside_paper(summary: pd.DataFrame, metric: str, by: list[str], paper: dict[str, float]) -> ClaimResult:
    """The metric's mean over repeats, per group, beside the paper's value; holds when every group has one."""
    expected = "measured for " + ", ".join(f"{k} (paper: {v:g})" for k, v in paper.items())
    means = _group_means(summary, metric, by)
    measured = {label: {"measured": means.get(label), "paper": value} for label, value in paper.items()}
    return ClaimResult(expected, measured, all(means.get(label) is not None for label in paper))


def ratio_between(
    summary: pd.DataFrame,
    metric: str,
    numerator: dict[str, Any],
    denominator: dict[str, Any],
    by: list[str] = (),
    at_most: float | None = None,
    at_least: float | None = None,
) -> ClaimResult:
    """The seed-mean metric of the `numerator` rows over that of the `denominator` rows, in every group of `by`.

    Holds when every group's ratio is at most `at_most` and at least `at_least` (whichever are given).
    """
    bounds = [f"≤ {at_most:g}" if at_most is not None else "", f"≥ {at_least:g}" if at_least is not None else ""]
    top, bottom = (", ".join(f"{k}={v}" for k, v in side.items()) for side in (numerator, denominator))
    expected = f"{metric} of {top} / {bottom} {' and '.join(b for b in bounds if b)}"
    expected += f", per {', '.join(by)}" if by else ""
    measured, ok = {}, True
    groups = ok_runs(summary).groupby(list(by), sort=True) if by else [((), ok_runs(summary))]
    for values, rows in groups:
        label = group_label(list(by), values) if by else "all"
        top_rows, bottom_rows = select_rows(rows, numerator), select_rows(rows, denominator)
        if top_rows.empty or bottom_rows.empty:
            measured[label], ok = "no finished runs", False
            continue
        ratio = float(top_rows[metric].mean() / bottom_rows[metric].mean())
        measured[label] = round(ratio, 4)
        ok = ok and (at_most is None or ratio <= at_most) and (at_least is None or ratio >= at_least)
    return ClaimResult(expected, measured, ok and bool(measured))


def greater_than(
    summary: pd.DataFrame,
    metric: str,
    larger: dict[str, Any],
    smaller: dict[str, Any],
    where: dict[str, Any] | None = None,
    or_equal: bool = False,
) -> ClaimResult:
    """The seed-mean metric of the `larger` rows exceeds (or equals, with or_equal) that of the `smaller` rows."""
    rows = select_rows(ok_runs(summary), where)
    names = [", ".join(f"{k}={v}" for k, v in side.items()) for side in (larger, smaller)]
    expected = f"{metric}: {names[0]} {'≥' if or_equal else '>'} {names[1]}"
    high, low = select_rows(rows, larger), select_rows(rows, smaller)
    if high.empty or low.empty:
        return ClaimResult(expected, "no finished runs", False)
    a, b = float(high[metric].mean()), float(low[metric].mean())
    return ClaimResult(expected, {names[0]: round(a, 4), names[1]: round(b, 4)}, a >= b if or_equal else a > b)


def best_trained_at_least_as_hard(summary: pd.DataFrame, value: str, trained: str, evaluated: str) -> ClaimResult:
    """On each evaluation condition, the best policy was trained on it or on a harder one (a larger value)."""
    expected = f"on each {evaluated}, the highest {value} comes from a policy with {trained} ≥ it"
    table = cross_table(summary, value, trained, evaluated)
    if table.empty:
        return ClaimResult(expected, "no finished runs", False)
    measured = {f"{evaluated}={e:g}": f"best {trained}={table.loc[e].idxmax():g}" for e in table.index}
    ok = all(table.loc[e].idxmax() >= e for e in table.index)
    return ClaimResult(expected, measured, ok)


def downward_compatible(
    summary: pd.DataFrame, value: str, trained: str, evaluated: str, fraction: float, easiest: float = 0.0
) -> ClaimResult:
    """Every policy trained on a harder condition reaches ≥ fraction of the easiest-trained one's value there."""
    expected = (
        f"on {evaluated}={easiest:g}, every {trained} > {easiest:g} reaches ≥ {fraction:.0%} of {trained}={easiest:g}"
    )
    table = cross_table(summary, value, trained, evaluated)
    if table.empty or easiest not in table.index or easiest not in table.columns:
        return ClaimResult(expected, "no finished runs on the easiest condition", False)
    reference = float(table.loc[easiest, easiest])
    ratios = {
        f"{trained}={t:g}": round(float(table.loc[easiest, t]) / reference, 4) for t in table.columns if t > easiest
    }
    return ClaimResult(expected, ratios, bool(ratios) and all(r >= fraction for r in ratios.values()))


def all_within(summary: pd.DataFrame, metric: str, low: float, high: float) -> ClaimResult:
    """The metric lies in [low, high] in every finished run; measured is its range over the runs."""
    expected = f"{low:g} ≤ {metric} ≤ {high:g} in every run"
    runs = ok_runs(summary)
    if runs.empty or metric not in runs:
        return ClaimResult(expected, "no finished runs", False)
    values = pd.to_numeric(runs[metric], errors="coerce")
    measured = {"min": round(float(values.min()), 5), "max": round(float(values.max()), 5)}
    return ClaimResult(expected, measured, bool(values.notna().all() and values.between(low, high).all()))
