"""Values a paper only reports (a best frequency, a speed): measured beside the paper's, with no verdict."""

from __future__ import annotations

from typing import Any

import pandas as pd

from bioswim.analysis.claims import groups_of, per_run, select_rows
from bioswim.analysis.claims_sweeps import seed_optima
from bioswim.analysis.statistics import mean_interval


def best_of(summary: pd.DataFrame, metric: str, over: str, by: list[str], where: dict[str, Any] | None = None) -> dict:
    """Per group of `by`: each seed's value of `over` where the metric is highest, flagged at the sweep's edge."""
    measured = {}
    for label, rows in groups_of(select_rows(summary, where), list(by)):
        measured[label] = [f"{best:g}" + (" (edge)" if edge else "") for best, edge in seed_optima(rows, metric, over)]
    return measured


def mean_of(summary: pd.DataFrame, metric: str, by: list[str] = (), where: dict[str, Any] | None = None) -> dict:
    """Per group of `by`: the metric's mean over runs with its 95% interval."""
    measured = {}
    for label, rows in groups_of(select_rows(summary, where), list(by)):
        values = per_run(rows, metric)
        measured[label] = mean_interval(values).as_dict() if len(values) else "no finished runs"
    return measured


def range_of(
    summary: pd.DataFrame, low: str, high: str, by: list[str] = (), where: dict[str, Any] | None = None
) -> dict:
    """Per group of `by`: the mean over runs (with its interval) of a lowest and a highest value, e.g. a pitch range."""
    low_means, high_means = mean_of(summary, low, by, where), mean_of(summary, high, by, where)
    return {label: {low: low_means[label], high: high_means.get(label)} for label in low_means}
