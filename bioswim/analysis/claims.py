"""Claim checks over a study's runs: each computes its statistic per run, an interval over runs, and a verdict.

Every check returns a `ClaimResult`: what it checks, its threshold, what it measured per group (estimate,
95% interval, number of runs, method, verdict) and one verdict: holds, fails or inconclusive (the interval
straddles the threshold, or one run of a study that is not deterministic). `deterministic=True` lets a single
run decide (a study whose every seed gives the same result). Claims over a swept axis or a cross-evaluation
table are in `claims_sweeps.py`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
import pandas as pd

from bioswim.analysis.statistics import (
    BOOTSTRAP_MIN_RUNS,
    FAILS,
    HOLDS,
    INCONCLUSIVE,
    Interval,
    bootstrap_interval,
    combine,
    decide,
    difference_interval,
    mean_interval,
    ratio_interval,
)
from bioswim.analysis.tables import group_label, ok_runs, select_rows

SYMBOLS = {">=": "≥", ">": ">", "<=": "≤", "<": "<"}


@dataclass
class ClaimResult:
    """What a claim checks, its threshold, what the runs gave per group, and the verdict."""

    expected: str
    measured: Any
    verdict: str
    threshold: str = ""
    statistic: str = ""
    n_runs_used: int = 0

    @property
    def ok(self) -> bool:
        """True when the claim holds."""
        return self.verdict == HOLDS


def threshold_text(op: str, threshold) -> str:
    """'≥ 0.9', '< 0.13' or 'within [0.04, 0.08]'."""
    if op == "within":
        return f"within [{threshold[0]:g}, {threshold[1]:g}]"
    return f"{SYMBOLS[op]} {threshold:g}"


def selection_text(where: dict[str, Any] | None) -> str:
    """' (k=v, ...)' for a row selection, '' for none."""
    return " (" + ", ".join(f"{k}={v}" for k, v in where.items()) + ")" if where else ""


def per_run(rows: pd.DataFrame, metric: str) -> pd.Series:
    """The metric of each finished run (the mean of its rows where a run has several), indexed by run."""
    rows = ok_runs(rows)
    if metric not in rows:
        raise KeyError(metric)
    values = pd.to_numeric(rows[metric], errors="coerce")
    keys = rows.get("run", rows.index)
    return values.groupby(keys, sort=True).mean().dropna()


def runs_in(rows: pd.DataFrame) -> int:
    """How many runs the rows come from."""
    return int(rows["run"].nunique()) if "run" in rows else len(rows)


def groups_of(rows: pd.DataFrame, by: list[str]):
    """(label, rows) per group of `by` ('all runs' when there are none)."""
    if not by:
        return [("all runs", rows)]
    return [(group_label(list(by), values), group) for values, group in rows.groupby(list(by), sort=True)]


def judged(
    expected: str,
    statistic: str,
    op: str,
    threshold,
    intervals: dict[str, Interval | str | None],
    deterministic: bool,
    n_runs_used: int,
) -> ClaimResult:
    """A claim's result from one interval per group: None is a ratio without a reference (fails), text a gap."""
    measured, verdicts = {}, []
    for label, interval in intervals.items():
        if isinstance(interval, Interval):
            verdict = decide(interval, op, threshold, exact=deterministic)
            measured[label] = {**interval.as_dict(), "verdict": verdict}
        elif interval is None:
            verdict = FAILS
            measured[label] = {"verdict": verdict, "note": "the reference is not positive: no ratio"}
        else:
            verdict = INCONCLUSIVE
            measured[label] = {"verdict": verdict, "note": interval}
        verdicts.append(verdict)
    if not intervals:
        measured = "no finished runs"
    text = threshold_text(op, threshold)
    return ClaimResult(f"{expected} {text}", measured, combine(verdicts), text, statistic, n_runs_used)


def run_means(summary: pd.DataFrame, metric: str, by, where, statistic) -> tuple[dict, int]:
    """Per group of `by` (of the rows of `where`): the interval of a per-run statistic of the metric; runs used."""
    intervals, used = {}, 0
    for label, group in groups_of(select_rows(summary, where), list(by)):
        values, finished = per_run(group, metric), runs_in(ok_runs(group))
        used += len(values)
        if len(values) < finished:  # a finished run without a value may be the counterexample: none is dropped
            intervals[label] = f"{finished - len(values)} of {finished} finished runs have no {metric} (NaN)"
        else:
            intervals[label] = mean_interval(statistic(values)) if len(values) else "no finished runs"
    return intervals, used


def mean_over_seeds(
    summary: pd.DataFrame,
    metric: str,
    op: str,
    threshold: float | list[float],
    by: list[str] = (),
    where: dict[str, Any] | None = None,
    deterministic: bool = False,
) -> ClaimResult:
    """The metric's mean over runs (IQM from 10), per group of `by`, compared with a threshold."""
    intervals, used = run_means(summary, metric, by, where, lambda values: values)
    expected = f"mean {metric} over runs{selection_text(where)}"
    return judged(expected, f"{metric} over runs", op, threshold, intervals, deterministic, used)


def near_over_seeds(
    summary: pd.DataFrame,
    metric: str,
    target: float,
    tolerance: float,
    by: list[str] = (),
    where: dict[str, Any] | None = None,
    deterministic: bool = False,
) -> ClaimResult:
    """Each run's distance |metric − target|, averaged over runs, is within tolerance.

    Judged per run, not on the mean of the metric, so that runs far on either side cannot cancel.
    """
    intervals, used = run_means(summary, metric, by, where, lambda values: (values - target).abs())
    expected = f"mean |{metric} − {target:g}| over runs{selection_text(where)}"
    return judged(expected, f"|{metric} − {target:g}| over runs", "<=", tolerance, intervals, deterministic, used)


def passes(values: pd.Series, op: str, threshold) -> pd.Series:
    """Which values meet the threshold."""
    if op == "within":
        return values.between(*threshold)
    return {">=": values.ge, ">": values.gt, "<=": values.le, "<": values.lt}[op](threshold)


def decided(finished: int, planned: int, deterministic: bool) -> bool:
    """Whether finished runs can show a claim over every run: all those planned, two or more unless deterministic."""
    return finished == planned > (0 if deterministic else 1)


def every_run(
    summary: pd.DataFrame,
    metrics: list[str],
    op: str,
    threshold,
    by: list[str] = (),
    where: dict[str, Any] | None = None,
    deterministic: bool = False,
) -> ClaimResult:
    """Every listed metric meets the threshold in every planned run, per group of `by`; measured: the range.

    One run that does not is a counterexample (fails); when all finished runs do but some planned runs did
    not finish, or the one run of a study that is not deterministic does, the claim is inconclusive. Every
    row of a run counts (a run's points each).
    """
    text = threshold_text(op, threshold)
    measured, verdicts, used = {}, [], 0
    for label, rows in groups_of(select_rows(summary, where), list(by)):
        runs, planned = ok_runs(rows), runs_in(rows)
        used += runs_in(runs)
        for metric in metrics:
            if metric not in runs:
                raise KeyError(metric)
            values = pd.to_numeric(runs[metric], errors="coerce")
            passing = passes(values, op, threshold)
            failing = runs_in(runs[~passing.to_numpy()])
            verdict = FAILS if failing else HOLDS if decided(runs_in(runs), planned, deterministic) else INCONCLUSIVE
            entry = {"min": float(values.min()), "max": float(values.max())} if len(values) else {}
            entry.update({"runs passing": f"{runs_in(runs) - failing} of {planned}", "verdict": verdict})
            measured[f"{metric} ({label})" if by else metric] = entry
            verdicts.append(verdict)
    expected = f"{', '.join(metrics)} {text} in every run{selection_text(where)}"
    return ClaimResult(expected, measured, combine(verdicts), text, "every run (range over runs)", used)


def all_true(
    summary: pd.DataFrame,
    metric: str,
    by: list[str] = (),
    where: dict[str, Any] | None = None,
    deterministic: bool = False,
) -> ClaimResult:
    """A yes/no metric is true in every planned run (of `where`); measured is how many, per group of `by`.

    A run where it is false fails the claim; from unfinished runs, or from the one run of a study that is not
    deterministic, it is inconclusive.
    """
    rows = select_rows(summary, where)
    measured, verdicts, used = {}, [], 0
    for label, group in groups_of(rows, list(by)):
        planned, runs = runs_in(group), ok_runs(group)
        if metric not in runs:
            raise KeyError(metric)
        row_flags = runs[metric].astype(str).str.lower() == "true"
        flags = row_flags.groupby(runs["run"]).all() if "run" in runs else row_flags  # a run's every row
        true = int(flags.sum())
        used += len(flags)
        verdict = FAILS if true < len(flags) else HOLDS if decided(len(flags), planned, deterministic) else INCONCLUSIVE
        measured[label] = {"true": f"{true} of {planned}", "verdict": verdict}
        verdicts.append(verdict)
    expected = f"{metric} in every run{selection_text(where)}"
    return ClaimResult(expected, measured, combine(verdicts), "true in every run", "count of runs", used)


def paired_or_not(top: pd.Series, bottom: pd.Series) -> bool:
    """True when both sides come from the same runs (a run's own baseline): compare them run by run."""
    return len(top) > 0 and set(top.index) == set(bottom.index)


def ratio_between(
    summary: pd.DataFrame,
    metric: str,
    numerator: dict[str, Any],
    denominator: dict[str, Any],
    op: str,
    threshold: float | list[float],
    by: list[str] = (),
    deterministic: bool = False,
) -> ClaimResult:
    """The metric of the `numerator` rows over that of the `denominator` rows, per group of `by`.

    Rows of the same runs (a learned controller against its run's own baseline) give one ratio per run; rows
    of different runs a ratio of means. A reference that is not positive makes the ratio meaningless: fails.
    """
    intervals, used = {}, 0
    for label, rows in groups_of(summary, list(by)):
        top, bottom = per_run(select_rows(rows, numerator), metric), per_run(select_rows(rows, denominator), metric)
        if top.empty or bottom.empty:
            intervals[label] = "no finished runs"
            continue
        used += len(set(top.index) | set(bottom.index))
        if paired_or_not(top, bottom):
            reference = bottom[top.index]
            intervals[label] = mean_interval(top / reference) if (reference > 0).all() else None
        else:
            intervals[label] = ratio_interval(top.to_numpy(), bottom.to_numpy())
    names = [", ".join(f"{k}={v}" for k, v in side.items()) for side in (numerator, denominator)]
    expected = f"{metric} of {names[0]} / {names[1]}"
    return judged(expected, f"ratio of {metric}", op, threshold, intervals, deterministic, used)


def greater_than(
    summary: pd.DataFrame,
    metric: str,
    larger: dict[str, Any],
    smaller: dict[str, Any],
    where: dict[str, Any] | None = None,
    by: list[str] = (),
    or_equal: bool = False,
    deterministic: bool = False,
) -> ClaimResult:
    """The metric of the `larger` rows exceeds (or equals, with or_equal) that of the `smaller` rows.

    Judged on the difference: run by run where both come from the same runs, else as a difference of means.
    A tie never passes a strict "more than".
    """
    intervals, used = {}, 0
    for label, rows in groups_of(select_rows(summary, where), list(by)):
        high, low = per_run(select_rows(rows, larger), metric), per_run(select_rows(rows, smaller), metric)
        if high.empty or low.empty:
            intervals[label] = "no finished runs"
            continue
        used += len(set(high.index) | set(low.index))
        paired = paired_or_not(high, low)
        intervals[label] = mean_interval(high - low[high.index]) if paired else difference_interval(high, low)
    names = [", ".join(f"{k}={v}" for k, v in side.items()) for side in (larger, smaller)]
    expected = f"{metric}: {names[0]} − {names[1]}{selection_text(where)}"
    op = ">=" if or_equal else ">"
    return judged(expected, f"difference of {metric}", op, 0.0, intervals, deterministic, used)


def relative_spreads(rows: pd.DataFrame, parameters: list[str]) -> dict[str, float]:
    """Each parameter's spread across runs relative to its size (std / |mean|)."""
    return {p: float(rows[p].std(ddof=1) / abs(rows[p].mean())) for p in parameters}


def spread_margin(values: np.ndarray, target: int) -> np.ndarray:
    """Per resample (rows of values: runs × parameters), the smallest other relative spread minus the target's."""
    spread = values.std(axis=-2, ddof=1) / np.abs(values.mean(axis=-2))
    others = np.delete(spread, target, axis=-1)
    return others.min(axis=-1) - spread[..., target]


def smallest_relative_spread(summary: pd.DataFrame, parameters: list[str], target: str, by: list[str]) -> ClaimResult:
    """Across the repeats of each group, `target` has the smallest relative spread (std/|mean|) of the parameters.

    Judged on the margin (the next-smallest spread minus the target's) with a bootstrap over repeats; a spread
    needs at least 5 repeats for an interval, so fewer are inconclusive. A target not listed among the
    parameters is compared with them all.
    """
    runs = ok_runs(summary)
    parameters = list(parameters) if target in parameters else [*parameters, target]
    if any(p not in runs for p in parameters):
        raise KeyError(next(p for p in parameters if p not in runs))
    measured, verdicts, index = {}, [], parameters.index(target)
    for label, rows in groups_of(runs, list(by)):
        values = rows[parameters].to_numpy(dtype=float)
        spreads = relative_spreads(rows, parameters) if len(rows) > 1 else {}
        smallest = min(spreads, key=spreads.get) if spreads else None
        entry = {"smallest": smallest, target: round(spreads.get(target, float("nan")), 4), "n": len(rows)}
        if len(rows) < BOOTSTRAP_MIN_RUNS:
            entry.update(verdict=INCONCLUSIVE, note=f"{len(rows)} repeats: a spread needs ≥ {BOOTSTRAP_MIN_RUNS}")
        else:
            # resampled: parameters × [resamples ×] runs; spread_margin takes [resamples ×] runs × parameters
            low, high = bootstrap_interval((values.T,), lambda x, axis: spread_margin(np.moveaxis(x, 0, -1), index))
            entry.update(margin=round(float(spread_margin(values, index)), 4), interval=[round(low, 4), round(high, 4)])
            entry["verdict"] = HOLDS if low > 0 else FAILS if high <= 0 else INCONCLUSIVE
        measured[label] = entry
        verdicts.append(entry["verdict"])
    expected = f"{target} has the smallest spread across repeats (std/|mean|) of {len(parameters)} parameters"
    return ClaimResult(expected, measured, combine(verdicts), "margin > 0", "spread margin (bootstrap)", len(runs))
