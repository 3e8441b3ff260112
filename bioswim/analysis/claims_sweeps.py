"""Claim checks over a swept axis (which waveform wins, where the optimum lies) and over a cross-evaluation table.

Each is judged per seed (a seed's own curve or table), then over seeds, as in `claims.py`. An optimum at the
edge of the swept range is censored: the true optimum may lie beyond it, so it supports neither "inside the
range" nor "rises with".
"""

from __future__ import annotations

import itertools
import math
from typing import Annotated, Any

import numpy as np
import pandas as pd
from annotated_types import Len

from bioswim.analysis.claims import ClaimResult, groups_of, judged, runs_in, select_rows, selection_text
from bioswim.analysis.statistics import (
    FAILS,
    HOLDS,
    INCONCLUSIVE,
    combine,
    decide,
    difference_interval,
    mean_interval,
    ratio_interval,
)
from bioswim.analysis.tables import group_label, ok_runs


def seed_curves(rows: pd.DataFrame, metric: str, keys: list[str], also: tuple[str, ...] = ()):
    """(seed, curve) per seed: the metric (and the columns `also`) averaged over each combination of keys."""
    rows = ok_runs(rows)
    for column in (metric, *also):
        if column not in rows:
            raise KeyError(column)
    for seed, group in rows.groupby("seed", sort=True):
        yield seed, group.groupby(keys, sort=True)[[metric, *also]].mean().reset_index()


def wins_at_fraction(
    summary: pd.DataFrame,
    metric: str,
    contender: Annotated[dict[str, Any], Len(1, 1)],
    over: str,
    by: list[str],
    min_fraction: float,
    where: dict[str, Any] | None = None,
    contender_at_least: dict[str, float] | None = None,
    deterministic: bool = False,
) -> ClaimResult:
    """The contender has the strictly highest metric at ≥ min_fraction of the values of `over`, per group of `by`.

    The fraction is computed per seed, then averaged over seeds with its interval. With `contender_at_least`
    ({column: minimum}), a value of `over` counts only where the contender's rows reach every minimum there.
    """
    ((key, value),) = contender.items()
    floors = dict(contender_at_least or {})
    intervals, used = {}, 0
    for label, rows in groups_of(select_rows(summary, where), list(by)):
        fractions = []
        for _, curve in seed_curves(rows, metric, [over, key], tuple(floors)):
            wins = [
                bool(at[metric][at[key] == value].max() > at[metric][at[key] != value].max())
                for _, at in curve.groupby(over)
                if (at[key] == value).any()
                and (at[key] != value).any()
                and all(at[column][at[key] == value].min() >= floor for column, floor in floors.items())
            ]
            if wins:
                fractions.append(float(np.mean(wins)))
        used += runs_in(ok_runs(rows))
        intervals[label] = mean_interval(fractions) if fractions else "no value of the sweep with a rival"
    expected = f"fraction of {over} values where {key}={value} has the highest {metric}{selection_text(where)}"
    expected += "".join(f", counting only values where its {column} ≥ {floor:g}" for column, floor in floors.items())
    return judged(
        expected, "fraction of the swept values won, per seed", ">=", min_fraction, intervals, deterministic, used
    )


def seed_optima(rows: pd.DataFrame, metric: str, over: str) -> list[tuple[float, bool]]:
    """Per seed: the value of `over` where the metric is highest, and whether that optimum is censored.

    Censored: at an edge of the values measured (a value whose metric is NaN was not measured), or tied with
    an edge's metric, so the curve may peak at or beyond the edge. A seed with no measured value gives none.
    """
    optima = []
    for _, curve in seed_curves(rows, metric, [over]):
        curve = curve.dropna(subset=[metric]).sort_values(over)
        if curve.empty:
            continue
        best = float(curve.loc[curve[metric].idxmax(), over])
        at_edge = not curve[over].iloc[0] < best < curve[over].iloc[-1]
        optima.append((best, at_edge or bool(curve[metric].iloc[[0, -1]].max() >= curve[metric].max())))
    return optima


def interior_optimum(
    summary: pd.DataFrame,
    metric: str,
    over: str,
    by: list[str],
    where: dict[str, Any] | None = None,
    deterministic: bool = False,
) -> ClaimResult:
    """In every group of `by`, the best value of `over` lies strictly inside the swept range, in every seed.

    Holds when every seed's optimum is inside, fails when none is, and is inconclusive in between (or from one
    seed of a study that is not deterministic).
    """
    measured, verdicts, used = {}, [], 0
    for label, rows in groups_of(select_rows(summary, where), list(by)):
        optima = seed_optima(rows, metric, over)
        inside = sum(not edge for _, edge in optima)
        used += runs_in(ok_runs(rows))
        if not optima or (len(optima) == 1 and not deterministic):
            verdict = INCONCLUSIVE
        else:
            verdict = HOLDS if inside == len(optima) else FAILS if inside == 0 else INCONCLUSIVE
        measured[label] = {f"best_{over}": [b for b, _ in optima], "inside": f"{inside} of {len(optima)}"}
        measured[label]["verdict"] = verdict
        verdicts.append(verdict)
    expected = f"best {over} strictly inside the swept range, per {', '.join(by)}{selection_text(where)}"
    return ClaimResult(expected, measured, combine(verdicts), "inside in every seed", "optimum per seed", used)


def rising_verdict(optima: list[tuple[float, bool]]) -> str:
    """Whether optima (in order of the other key) rise.

    A fall among the uncensored fails; a censored one cannot support the rise, so the verdict is then at best
    inconclusive.
    """
    known = [best for best, edge in optima if not edge]
    if any(b < a for a, b in itertools.pairwise(known)):
        return FAILS
    if len(known) < len(optima):
        return INCONCLUSIVE
    return HOLDS if len(known) >= 2 and known[-1] > known[0] else FAILS


def optimum_moves_with(
    summary: pd.DataFrame,
    metric: str,
    over: str,
    along: str,
    where: dict[str, Any] | None = None,
    deterministic: bool = False,
) -> ClaimResult:
    """The best value of `over` rises with `along` (`where` selects rows first, e.g. one waveform), in every seed.

    Rising: the best never falls from one value of `along` to the next, and ends above where it began.
    """
    rows = ok_runs(select_rows(summary, where))
    measured, verdicts = {}, []
    for seed, seed_rows in rows.groupby("seed", sort=True) if not rows.empty else []:
        found = {value: seed_optima(group, metric, over) for value, group in seed_rows.groupby(along, sort=True)}
        optima = {value: per_seed[0] for value, per_seed in found.items() if per_seed}  # a value with none measured
        verdict = rising_verdict(list(optima.values())) if len(optima) >= 2 else INCONCLUSIVE
        measured[f"seed={seed}"] = {
            group_label([along], value): f"{best:g}" + (" (at or tied with the sweep's edge: censored)" if edge else "")
            for value, (best, edge) in optima.items()
        }
        measured[f"seed={seed}"]["verdict"] = verdict
        verdicts.append(verdict)
    if len(verdicts) == 1 and not deterministic:  # one seed of a study with randomness decides nothing
        verdicts = [INCONCLUSIVE]
    expected = f"best {over} rises with {along}" + selection_text(where)
    verdict = combine(verdicts)
    return ClaimResult(expected, measured or "no finished runs", verdict, "rising", "optimum per seed", runs_in(rows))


def run_table(summary: pd.DataFrame, value: str, trained: str, evaluated: str) -> pd.DataFrame:
    """Each finished training run's mean `value` on each evaluated condition (over its evaluation seeds)."""
    rows = ok_runs(summary)
    if value not in rows:
        raise KeyError(value)
    return rows.groupby(["run", trained, evaluated], sort=True)[value].mean().reset_index()


def values_of(
    table: pd.DataFrame, value: str, trained: str, trained_on: float, evaluated: str, on: float
) -> np.ndarray:
    """The runs' values of policies trained on `trained_on`, evaluated on `on`."""
    rows = table[np.isclose(table[trained], trained_on) & np.isclose(table[evaluated], on)]
    return rows[value].to_numpy(dtype=float)


def best_on_own_condition(summary: pd.DataFrame, value: str, trained: str, evaluated: str) -> ClaimResult:
    """On each evaluated condition, the policy trained on it has the highest value (the table's diagonal).

    Per condition, the own policy's runs against each other policy's runs (a difference of means, > 0).
    """
    table = run_table(summary, value, trained, evaluated)
    policies = sorted(table[trained].unique())
    measured, verdicts = {}, []
    for condition in sorted(table[evaluated].unique()):
        own = values_of(table, value, trained, condition, evaluated, condition)
        rivals = {t: values_of(table, value, trained, t, evaluated, condition) for t in policies if t != condition}
        rivals = {t: v for t, v in rivals.items() if len(v)}
        if not len(own) or not rivals:
            measured[f"{evaluated}={condition:g}"] = {"verdict": INCONCLUSIVE, "note": "no own or rival policy"}
            verdicts.append(INCONCLUSIVE)
            continue
        margins = {t: difference_interval(own, v) for t, v in rivals.items()}
        verdicts_of = {t: decide(m, ">", 0.0) for t, m in margins.items()}
        verdict = combine(verdicts_of.values())
        weakest = deciding_margin(margins, verdicts_of)
        measured[f"{evaluated}={condition:g}"] = {
            "own": round(float(own.mean()), 4),
            f"weakest margin (rival {trained}={weakest:g})": margins[weakest].as_dict(),
            "verdict": verdict,
        }
        verdicts.append(verdict)
    expected = f"on each {evaluated}, the policy with {trained} equal to it has the highest {value}"
    runs = runs_in(table)
    return ClaimResult(
        expected, measured or "no finished runs", combine(verdicts), "own − each rival > 0", "difference of means", runs
    )


def deciding_margin(margins: dict, verdicts: dict[Any, str]) -> Any:
    """The rival whose margin decides a row: where one fails, the one furthest below 0; else the lowest lower end."""
    failing = [rival for rival, verdict in verdicts.items() if verdict == FAILS]
    if failing:
        return min(failing, key=lambda rival: upper_end(margins[rival]))
    return min(margins, key=lambda rival: lower_end(margins[rival]))


def upper_end(interval) -> float:
    """An interval's upper end, or its estimate where it has none (one run)."""
    return interval.high if math.isfinite(interval.high) else interval.estimate


def lower_end(interval) -> float:
    """An interval's lower end, or its estimate where it has none (one run)."""
    return interval.low if math.isfinite(interval.low) else interval.estimate


def downward_compatible(
    summary: pd.DataFrame, value: str, trained: str, evaluated: str, fraction: float, easiest: float = 0.0
) -> ClaimResult:
    """On the easiest condition, every policy trained on a harder one reaches ≥ fraction of the easiest-trained one.

    A ratio of means over runs; a reference that is not positive fails.
    """
    table = run_table(summary, value, trained, evaluated)
    reference = values_of(table, value, trained, easiest, evaluated, easiest)
    intervals = {}
    for policy in sorted(t for t in table[trained].unique() if t > easiest):
        harder = values_of(table, value, trained, policy, evaluated, easiest)
        if len(harder) and len(reference):
            intervals[f"{trained}={policy:g}"] = ratio_interval(harder, reference)
    expected = f"on {evaluated}={easiest:g}, {value} of each {trained} > {easiest:g} / that of {trained}={easiest:g}"
    return judged(expected, f"ratio of {value}", ">=", fraction, intervals, False, runs_in(table))


def falls_along(summary: pd.DataFrame, value: str, over: str, where: dict[str, Any] | None = None) -> ClaimResult:
    """The value falls at every step of `over`: at each swept value, its mean is below the previous one's.

    Per step, a difference of means over the rows (runs, or a run's episodes) at the two values, > 0.
    """
    rows = ok_runs(select_rows(summary, where))
    if value not in rows or over not in rows:
        raise KeyError(value if value not in rows else over)
    levels = sorted(rows[over].dropna().unique())
    measured, verdicts = {}, []
    for lower, higher in itertools.pairwise(levels):
        before = rows.loc[np.isclose(rows[over], lower), value].to_numpy(dtype=float)
        after = rows.loc[np.isclose(rows[over], higher), value].to_numpy(dtype=float)
        step = difference_interval(before, after)
        verdicts.append(decide(step, ">", 0.0))
        measured[f"{over}={lower:g} → {higher:g}"] = {**step.as_dict(), "verdict": verdicts[-1]}
    expected = f"{value} falls at every step of {over}{selection_text(where)}"
    verdict = combine(verdicts) if verdicts else INCONCLUSIVE
    measured = measured or "fewer than two values"
    return ClaimResult(expected, measured, verdict, "previous − next > 0", "difference of means", runs_in(rows))
