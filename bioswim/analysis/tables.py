"""Tables computed from a study's summary (one row per run)."""

from __future__ import annotations

from typing import Any

import numpy as np
import pandas as pd

from bioswim.analysis.statistics import mean_interval


def ok_runs(summary: pd.DataFrame) -> pd.DataFrame:
    """The runs that finished `ok`."""
    return summary[summary["status"] == "ok"] if "status" in summary else summary


def select_rows(summary: pd.DataFrame, where: dict[str, Any] | None) -> pd.DataFrame:
    """The rows whose columns have the given values (all rows when where is empty)."""
    for key, value in (where or {}).items():
        if key not in summary:
            raise KeyError(key)  # no finished run reported it (or the study names a column that does not exist)
        summary = summary[np.isclose(summary[key], value) if isinstance(value, float) else summary[key] == value]
    return summary


def seed_mean(summary: pd.DataFrame, metric: str, keys: list[str]) -> pd.DataFrame:
    """The metric averaged over seeds for each combination of keys (ok runs only)."""
    runs = ok_runs(summary)
    if runs.empty or metric not in runs:
        return pd.DataFrame(columns=[*keys, metric])
    return runs.groupby(keys, sort=True)[metric].mean().reset_index()


def group_label(keys: list[str], values) -> str:
    """'amplitude_deg=20, waveform=sine' for a group of a groupby."""
    values = values if isinstance(values, tuple) else (values,)
    return ", ".join(f"{k}={v:g}" if isinstance(v, float) else f"{k}={v}" for k, v in zip(keys, values, strict=True))


def optimum_table(summary: pd.DataFrame, metric: str, over: str, by: list[str], title: str = "") -> pd.DataFrame:
    """For each group of `by`, the value of `over` at which the seed-mean metric is highest, and that metric."""
    means = seed_mean(summary, metric, [*by, over])
    rows = []
    for values, group in means.groupby(by, sort=True):
        best = group.loc[group[metric].idxmax()]
        values = values if isinstance(values, tuple) else (values,)
        rows.append({**dict(zip(by, values, strict=True)), f"best_{over}": best[over], metric: best[metric]})
    table = pd.DataFrame(rows, columns=[*by, f"best_{over}", metric])
    table.attrs["title"] = title or f"Best {over} by {', '.join(by)}"
    return table


def parameter_table(summary: pd.DataFrame, names: list[str], title: str = "") -> pd.DataFrame:
    """For each parameter: its mean fitted value and stderr over the finished runs, and its worst relative error."""
    runs = ok_runs(summary)
    rows = [
        {
            "parameter": name,
            "fitted": runs[f"{name}_fitted"].mean(),
            "stderr": runs[f"{name}_stderr"].mean(),
            "worst relative error": runs[f"{name}_error"].max(),
        }
        for name in names
        if f"{name}_fitted" in runs
    ]
    table = pd.DataFrame(rows, columns=["parameter", "fitted", "stderr", "worst relative error"])
    table.attrs["title"] = title or "Fitted parameters"
    return table


def group_means(summary: pd.DataFrame, metrics: list[str], by: list[str], title: str = "") -> pd.DataFrame:
    """Each group's mean over its finished runs with the 95% interval the claims use ('mean [low, high]'), and n.

    The estimate and interval are `mean_interval`'s: a t-interval from 2 runs, a bootstrap from 5, the IQM from 10.
    """
    runs = ok_runs(summary)
    present = [m for m in metrics if m in runs]
    rows = []
    for values, group in runs.groupby(by, sort=True) if not runs.empty else []:
        values = values if isinstance(values, tuple) else (values,)
        row = dict(zip(by, values, strict=True))
        row["runs"] = len(group)
        for metric in present:
            column = pd.to_numeric(group[metric], errors="coerce").dropna().to_numpy()
            if not len(column):
                row[metric] = "—"
                continue
            estimate = mean_interval(column)
            interval = f" [{estimate.low:.4g}, {estimate.high:.4g}]" if estimate.n > 1 else ""
            row[metric] = f"{estimate.estimate:.4g}{interval}"
        rows.append(row)
    table = pd.DataFrame(rows, columns=[*by, "runs", *present])
    table.attrs["title"] = title or f"Means by {', '.join(by)}"
    return table


def pivot_means(
    summary: pd.DataFrame, value: str, rows: str, columns: str, where: dict[str, Any] | None = None, title: str = ""
) -> pd.DataFrame:
    """The finished runs' mean `value` (those `where` selects), a row per value of `rows`, a column per `columns`."""
    selected = ok_runs(select_rows(summary, where))
    if value not in selected:
        raise KeyError(value)
    table = selected.groupby([rows, columns])[value].mean().unstack(columns).sort_index().reset_index()
    table.columns = [str(column) for column in table.columns]
    table.attrs["title"] = title or f"{value}: rows {rows}, columns {columns}"
    return table


def cross_table(summary: pd.DataFrame, value: str, trained: str, evaluated: str, title: str = "") -> pd.DataFrame:
    """Mean of `value` per (evaluated, trained) pair of the finished rows: rows evaluated on, columns trained on."""
    rows = ok_runs(summary)
    table = rows.groupby([evaluated, trained])[value].mean().unstack(trained).sort_index().sort_index(axis=1)
    table.attrs["title"] = title or f"mean {value}: a row per {evaluated}, a column per {trained}"
    return table


def cross_table_with_paper(
    summary: pd.DataFrame,
    value: str,
    trained: str,
    evaluated: str,
    paper: dict[float, dict[float, float]],
    title: str = "",
) -> pd.DataFrame:
    """Mean (std) of `value` per evaluated row and trained column, each cell with the paper's value beside it.

    `paper` is keyed by the evaluated value, then by the trained value, so that a cell finds its paper value by
    key, whatever subset of the sweep ran.
    """
    means = cross_table(summary, value, trained, evaluated)
    spreads = ok_runs(summary).groupby([evaluated, trained])[value].std(ddof=1).unstack(trained)
    rows = []
    for index in means.sort_index().index:
        paper_row = paper_cell(paper, index) or {}
        row = {evaluated: f"{index:g}"}
        for column in sorted(means.columns):
            spread = spreads.loc[index, column]
            cell = f"{means.loc[index, column]:.2f}" + (f" ± {spread:.2f}" if spread == spread else "")
            reference = paper_cell(paper_row, column)
            row[f"{trained}={column:g}"] = cell + (f" (paper {reference:g})" if reference is not None else "")
        rows.append(row)
    table = pd.DataFrame(rows)
    table.attrs["title"] = title or f"{value}: rows {evaluated}, columns {trained}"
    return table


def paper_cell(cells: dict, key: float):
    """The entry of a paper table whose numeric key equals key (YAML may read 1 and 1.0 alike), or None."""
    return next((v for k, v in cells.items() if abs(float(k) - float(key)) < 1e-9), None)


def summary_columns(
    summary: pd.DataFrame, columns: list[str], where: dict[str, Any] | None = None, title: str = ""
) -> pd.DataFrame:
    """The finished rows' given columns as they are (those `where` selects; rows that are points: A, B, C, ...)."""
    runs = ok_runs(select_rows(summary, where))
    table = runs[[c for c in columns if c in runs]].reset_index(drop=True)
    table.attrs["title"] = title or ", ".join(columns)
    return table
