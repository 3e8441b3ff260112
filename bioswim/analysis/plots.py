"""Plot functions, one per kind of figure; each draws from a study's records into a PNG file.

`records` has `.summary` (one row per run, with its `run` folder name) and `.table(run, name)`, a run's
NAME.csv as a DataFrame.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from bioswim.analysis.tables import group_label, ok_runs, seed_mean


def metric_vs_sweep(
    records,
    path: Path,
    x: str,
    y: str,
    hue: str,
    panel: str | None = None,
    xlabel: str | None = None,
    ylabel: str | None = None,
) -> None:
    """The metric y against x: a line per value of hue, a panel per value of panel, the best of each starred."""
    keys = [k for k in (panel, hue, x) if k]
    means = seed_mean(records.summary, y, keys)
    panels = sorted(means[panel].unique()) if panel and not means.empty else [None]
    fig, axes = plt.subplots(1, len(panels), figsize=(4.2 * len(panels), 3.6), sharey=True, squeeze=False)
    for ax, value in zip(axes[0], panels, strict=True):
        rows = means if value is None else means[means[panel] == value]
        for name, line in rows.groupby(hue, sort=True):
            line = line.sort_values(x)
            (drawn,) = ax.plot(line[x], line[y], marker="o", markersize=3, label=str(name))
            best = line.loc[line[y].idxmax()]
            ax.plot(best[x], best[y], marker="*", markersize=12, color=drawn.get_color(), markeredgecolor="k")
        ax.set_title(f"{panel} = {value:g}" if value is not None else "")
        ax.set_xlabel(xlabel or x)
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel(ylabel or y)
    if axes[0][-1].get_legend_handles_labels()[0]:
        axes[0][-1].legend(title=hue, fontsize=8)
    save(fig, path)


def save(fig, path: Path) -> None:
    """Write a figure to a PNG file and free it."""
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def groups_of(summary: pd.DataFrame, by: list[str]):
    """(label, rows) for each group of the finished runs; one group of all of them when by is empty."""
    runs = ok_runs(summary)
    if runs.empty:
        return []
    if not by:
        return [("", runs)]
    return [(group_label(by, values), rows) for values, rows in runs.groupby(by, sort=True)]


def learning_curve(records, path: Path, x: str = "env_steps", y: str = "eval_return", by: list[str] = ()) -> None:
    """Evaluation return against env steps: the mean over seeds and the band from their minimum to maximum."""
    fig, ax = plt.subplots(figsize=(6, 3.8))
    for label, rows in groups_of(records.summary, list(by)):
        curves = [records.table(run) for run in rows["run"]]
        if not curves:
            continue
        steps = np.asarray(curves[0][x], dtype=float)
        values = np.array([np.interp(steps, c[x], c[y]) for c in curves])
        (line,) = ax.plot(steps, values.mean(axis=0), label=f"{label} ({len(curves)} seeds)".strip())
        ax.fill_between(steps, values.min(axis=0), values.max(axis=0), color=line.get_color(), alpha=0.25)
    ax.set_xlabel(x.replace("_", " "))
    ax.set_ylabel(y.replace("_", " "))
    ax.grid(alpha=0.3)
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=8)
    save(fig, path)


def episode_trace(records, path: Path, rank_by: str = "episode_return", by: list[str] = ()) -> None:
    """The command and the speed against time in the best run's best evaluation episode, per group."""
    groups = [(label, rows.loc[rows[rank_by].idxmax()]) for label, rows in groups_of(records.summary, list(by))]
    fig, axes = plt.subplots(2, max(1, len(groups)), figsize=(5 * max(1, len(groups)), 4.6), squeeze=False)
    for column, (label, best) in enumerate(groups):
        episode = records.table(best["run"], "episode")
        axes[0][column].step(episode["t_s"], episode["command_deg"], where="pre", lw=1)  # held until t_s
        axes[0][column].set_title(f"{label} seed {best['seed']}".strip(), fontsize=9)
        axes[0][column].set_ylabel("command φc (deg)")
        axes[1][column].plot(episode["t_s"], episode["forward_speed"], lw=1)
        axes[1][column].set_ylabel("speed (m/s)")
        axes[1][column].set_xlabel("time (s)")
        for ax in axes[:, column]:
            ax.grid(alpha=0.3)
    save(fig, path)


def learned_vs_reference(records, path: Path, by: list[str] = ()) -> None:
    """The square-wave sweep of the same task (line) and each seed's learned frequency and speed (stars)."""
    groups = groups_of(records.summary, list(by))
    fig, axes = plt.subplots(1, max(1, len(groups)), figsize=(5 * max(1, len(groups)), 3.8), squeeze=False)
    for ax, (label, rows) in zip(axes[0], groups, strict=False):
        reference = records.table(rows["run"].iloc[0], "reference")
        ax.plot(reference["frequency_hz"], reference["mean_speed"], marker="o", markersize=3, label="square wave")
        ax.plot(rows["dominant_frequency_hz"], rows["mean_speed"], "r*", markersize=12, label="learned (per seed)")
        ax.set_title(label, fontsize=9)
        ax.set_xlabel("frequency (Hz)")
        ax.set_ylabel("mean speed after the transient (m/s)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    save(fig, path)


def series_overlay(records, path: Path, x: str, columns: list[str], xlabel: str = "", ylabel: str = "") -> None:
    """Columns of each finished run's metrics.csv against x, a panel per run."""
    runs = ok_runs(records.summary)
    fig, axes = plt.subplots(1, max(1, len(runs)), figsize=(5 * max(1, len(runs)), 3.2), squeeze=False, sharey=True)
    for ax, (_, row) in zip(axes[0], runs.iterrows(), strict=False):
        table = records.table(row["run"])
        for column in columns:
            ax.plot(table[x], table[column], lw=1, label=column)
        ax.set_title(f"seed {row['seed']}", fontsize=9)
        ax.set_xlabel(xlabel or x)
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel(ylabel)
    if axes[0][0].get_legend_handles_labels()[0]:
        axes[0][0].legend(fontsize=8)
    save(fig, path)
