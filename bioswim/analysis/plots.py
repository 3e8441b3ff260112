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
from matplotlib.ticker import MaxNLocator

from bioswim.analysis.figure_files import panel_grid, save
from bioswim.analysis.labels import axis_label, value_label, values_label
from bioswim.analysis.statistics import mean_interval
from bioswim.analysis.tables import cross_table, ok_runs, optimum_table, paper_cell, seed_mean
from bioswim.wording import counted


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
    fig, axes = panel_grid(len(panels), (4.2, 3.6), sharey=True)
    for ax, value in zip(axes, panels, strict=True):
        rows = means if value is None else means[means[panel] == value]
        for name, line in rows.groupby(hue, sort=True):
            line = line.sort_values(x)
            (drawn,) = ax.plot(line[x], line[y], marker="o", markersize=3, label=value_label(hue, name))
            best = line.loc[line[y].idxmax()]
            ax.plot(best[x], best[y], marker="*", markersize=12, color=drawn.get_color(), markeredgecolor="k")
        ax.set_title(value_label(panel, value) if value is not None else "")
        ax.set_xlabel(xlabel or axis_label(x))
        ax.grid(alpha=0.3)
        if ax.get_subplotspec().is_first_col():
            ax.set_ylabel(ylabel or axis_label(y))
    if axes[-1].get_legend_handles_labels()[0]:
        axes[-1].legend(fontsize=8)
    save(fig, path)


def optimum_vs(
    records,
    path: Path,
    metric: str,
    over: str,
    along: str,
    hue: str | None = None,
    xlabel: str | None = None,
    ylabel: str | None = None,
) -> None:
    """The best value of `over` (where the seed-mean metric peaks) against `along`, a line per value of hue."""
    keys = [k for k in (hue, along) if k]
    table = optimum_table(records.summary, metric, over, keys)
    fig, ax = plt.subplots(figsize=(4.6, 3.6))
    for name, line in table.groupby(hue, sort=True) if hue else [("", table)]:
        line = line.sort_values(along)
        ax.plot(line[along], line[f"best_{over}"], marker="o", label=value_label(hue, name) if hue else "")
    ax.set_xlabel(xlabel or axis_label(along))
    ax.set_ylabel(ylabel or f"best {axis_label(over)}")
    ax.xaxis.set_major_locator(MaxNLocator(nbins=6))  # stiffnesses with many digits: fewer ticks, no overlap
    ax.grid(alpha=0.3)
    if hue:
        ax.legend(fontsize=8)
    save(fig, path)


def groups_of(summary: pd.DataFrame, by: list[str]):
    """(label, rows) for each group of the finished runs; one group of all of them when by is empty."""
    runs = ok_runs(summary)
    if "run" in runs:
        runs = runs.drop_duplicates("run")  # a run with several summary rows (its own batch) counts once
    if runs.empty:
        return []
    if not by:
        return [("", runs)]
    return [(values_label(by, values), rows) for values, rows in runs.groupby(by, sort=True)]


def learning_curve(records, path: Path, x: str = "env_steps", y: str = "eval_return", by: list[str] = ()) -> None:
    """Evaluation return against env steps: the mean over seeds, the claims' 95% interval as a band, n in the legend."""
    fig, ax = plt.subplots(figsize=(6, 3.8))
    for label, rows in groups_of(records.summary, list(by)):
        curves = [records.table(run) for run in rows["run"]]
        if not curves:
            continue
        steps = np.asarray(curves[0][x], dtype=float)
        values = np.array([np.interp(steps, c[x], c[y]) for c in curves])
        bands = [mean_interval(column) for column in values.T]
        mean = [band.estimate for band in bands]
        (line,) = ax.plot(steps, mean, label=f"{label} (n = {counted(len(curves), 'seed')}, 95% CI)".strip())
        low, high = [band.low for band in bands], [band.high for band in bands]
        ax.fill_between(steps, low, high, color=line.get_color(), alpha=0.25)
    ax.set_xlabel(axis_label(x))
    ax.set_ylabel(axis_label(y))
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


def learned_vs_reference(
    records, path: Path, by: list[str] = (), speed_fraction: float | None = None,
    paper_frequency_hz: float | None = None, paper_note: str = "paper",
) -> None:  # fmt: skip
    """The square-wave sweep of the same task (line) and each seed's learned frequency and speed (stars).

    speed_fraction: the claim's threshold, a fraction of the best square wave's speed, drawn as a dotted line;
    paper_frequency_hz: the frequency the paper reports, a dashed vertical line labelled with paper_note.
    """
    groups = groups_of(records.summary, list(by))
    fig, axes = panel_grid(len(groups), (5, 3.8))
    for ax, (label, rows) in zip(axes, groups, strict=False):
        reference = records.table(rows["run"].iloc[0], "reference")
        ax.plot(reference["frequency_hz"], reference["mean_speed"], marker="o", markersize=3, label="square wave")
        ax.plot(rows["dominant_frequency_hz"], rows["mean_speed"], "r*", markersize=12, label="learned (per seed)")
        if speed_fraction is not None:
            ax.axhline(speed_fraction * reference["mean_speed"].max(), color="0.4", ls=":", lw=1,
                       label=f"{speed_fraction:g} × the best square wave (the claim)")  # fmt: skip
        if paper_frequency_hz is not None:
            ax.axvline(paper_frequency_hz, color="k", ls="--", lw=1, label=f"{paper_note}: {paper_frequency_hz:g} Hz")
        ax.set_title(label, fontsize=9)
        ax.set_xlabel("frequency (Hz)")
        ax.set_ylabel("mean speed after the transient (m/s)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    save(fig, path)


def series_overlay(
    records,
    path: Path,
    x: str,
    columns: list[str],
    xlabel: str = "",
    ylabel: str = "",
    band: float | None = None,
    band_around: str | None = None,
    band_label: str = "",
) -> None:
    """Columns of each finished run's metrics.csv against x, a panel per run; a band of ± `band` about a column."""
    runs = ok_runs(records.summary)
    fig, axes = panel_grid(len(runs), (5, 3.2), sharey=True)
    for ax, (_, row) in zip(axes, runs.iterrows(), strict=False):
        table = records.table(row["run"])
        if band is not None:  # e.g. the paper's hold band about the set-point
            centre = table[band_around or columns[0]]
            ax.fill_between(table[x], centre - band, centre + band, color="0.6", alpha=0.3, lw=0, label=band_label)
        for column in columns:
            ax.plot(table[x], table[column], lw=1, label=axis_label(column))
        ax.set_title(f"seed {row['seed']}", fontsize=9)
        ax.set_xlabel(xlabel or x)
        ax.grid(alpha=0.3)
        if ax.get_subplotspec().is_first_col():
            ax.set_ylabel(ylabel)
    if axes[0].get_legend_handles_labels()[0]:
        axes[0].legend(fontsize=8)
    save(fig, path)


def episode_rewards(records, path: Path, by: list[str] = (), paper_mm_s: dict[str, float] | None = None) -> None:
    """Each run's reward (mm/s) against episode: the mean of its swims with bars of ± 3σ, a panel per group.

    paper_mm_s: the paper's final reward per value of the first `by` column, drawn as a dashed line.
    """
    groups = groups_of(records.summary, list(by))
    fig, axes = panel_grid(len(groups), (5, 3.6))
    for ax, (label, rows) in zip(axes, groups, strict=False):
        paper = (paper_mm_s or {}).get(str(rows[by[0]].iloc[0])) if by else None
        if paper is not None:
            ax.axhline(paper, color="k", ls="--", lw=1, label=f"paper: {paper:g} mm/s")
        for _, row in rows.iterrows():
            curve = records.table(row["run"])
            mean, std = 1e3 * curve["mean_reward_m_s"], 1e3 * curve["reward_std_m_s"]
            label_ = f"seed {row['seed']}"
            ax.errorbar(curve["episode"], mean, yerr=3.0 * std, marker="o", ms=3, capsize=2, label=label_)
        ax.set_title(label, fontsize=9)
        ax.set_xlabel("episode")
        ax.xaxis.set_major_locator(MaxNLocator(integer=True))
        ax.set_ylabel("reward: speed (mm/s)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    save(fig, path)


def parameter_traces(records, path: Path, parameters: list[str], by: list[str] = ()) -> None:
    """Each learned parameter's mean against episode with its ± 3σ band, a row per group, a line per run."""
    groups = groups_of(records.summary, list(by))
    rows_n, cols_n = max(1, len(groups)), len(parameters)
    fig, axes = plt.subplots(rows_n, cols_n, figsize=(2.3 * cols_n, 2.2 * rows_n), squeeze=False)
    for r, (label, rows) in enumerate(groups):
        for _, row in rows.iterrows():
            curve = records.table(row["run"])
            for c, name in enumerate(parameters):
                ax = axes[r][c]
                (line,) = ax.plot(curve["episode"], curve[name], lw=1)
                ax.fill_between(
                    curve["episode"], curve[f"{name}_low"], curve[f"{name}_high"], color=line.get_color(), alpha=0.2
                )
        for c, name in enumerate(parameters):
            axes[r][c].set_title(label, fontsize=8)
            axes[r][c].set_ylabel(axis_label(name), fontsize=8)
            axes[r][c].grid(alpha=0.3)
            axes[r][c].tick_params(labelsize=7)
    for ax in axes[-1]:
        ax.set_xlabel("episode", fontsize=8)
    for ax in axes.flat:
        ax.xaxis.set_major_locator(MaxNLocator(integer=True))
    save(fig, path)


def folded_gait(records, path: Path, window_s: float = 3.0, by: list[str] = ()) -> None:
    """The final gait's last window_s folded onto one cycle by phase: voltages and joint angles, a row per run.

    The order in which the joints peak (their fundamental's phase) is marked by a dashed line through the peaks,
    the passive flap's included where the gait has it.
    """
    runs = [(label, row) for label, rows in groups_of(records.summary, list(by)) for _, row in rows.iterrows()]
    fig, axes = plt.subplots(max(1, len(runs)), 2, figsize=(9, 2.6 * max(1, len(runs))), squeeze=False)
    for (label, row), (left, right) in zip(runs, axes, strict=False):
        gait = records.table(row["run"], "gait")
        late = gait[gait["t_s"] > gait["t_s"].max() - window_s]
        phase = np.mod(late["t_s"] * row["frequency_hz"], 1.0)
        for name in sorted(c for c in gait if c.startswith("voltage_v_")):
            left.plot(phase, late[name], ".", ms=4, label=name.removeprefix("voltage_v_"))
        joints = sorted(c for c in gait if c.startswith("joint_angle_deg_"))
        for name in joints:
            right.plot(phase, late[name], ".", ms=4, label=name.removeprefix("joint_angle_deg_"))
        peaks = [row[f"peak_phase_{k}"] for k in range(1, len(joints) + 1) if f"peak_phase_{k}" in row]
        amplitudes = [row[f"joint_amplitude_deg_{k}"] for k in range(1, len(peaks) + 1)]
        if "flap_angle_deg" in gait and "flap_peak_phase" in row:  # the passive tail joint, as Fig. 7 shows it
            right.plot(phase, late["flap_angle_deg"], ".", ms=4, label="flap")
            peaks, amplitudes = [*peaks, row["flap_peak_phase"]], [*amplitudes, row["flap_amplitude_deg"]]
        right.plot(peaks, amplitudes, "k--", lw=1)
        left.set_ylabel(f"{label} seed {row['seed']}\nvoltage (V)".strip(), fontsize=8)
        right.set_ylabel("joint angle (deg)", fontsize=8)
        for ax in (left, right):
            ax.set_xlim(0, 1)
            ax.grid(alpha=0.3)
    for ax in axes[-1]:
        ax.set_xlabel("phase (cycles)")
    for ax, title in zip(axes[0], ("actuator", "joint"), strict=True):  # above the panels, not over the data
        ax.legend(title=title, fontsize=7, ncol=5, loc="lower center", bbox_to_anchor=(0.5, 1.02), frameon=False)
    save(fig, path)


def metric_by_variant(records, path: Path, metric: str, variant: list[str], ylabel: str | None = None) -> None:
    """The metric of each run (dots) and its mean over seeds (bar) for each combination of the `variant` keys."""
    runs = ok_runs(records.summary)
    labels = [values_label(variant, tuple(row[k] for k in variant)) for _, row in runs.iterrows()]
    names = sorted(set(labels))
    fig, ax = plt.subplots(figsize=(1.6 * max(2, len(names)) + 1.5, 3.6))
    for i, name in enumerate(names):
        values = pd.to_numeric(runs[[label == name for label in labels]][metric], errors="coerce")
        ax.bar(i, values.mean(), color="C0", alpha=0.4)
        ax.plot(np.full(len(values), i), values, "ko", ms=4)
    ax.set_xticks(range(len(names)), [n.replace(", ", "\n") for n in names], fontsize=8)
    ax.set_xlabel(", ".join(axis_label(key) for key in variant))
    ax.set_ylabel(ylabel or axis_label(metric))
    ax.grid(alpha=0.3, axis="y")
    save(fig, path)


def cross_heatmap(
    records,
    path: Path,
    value: str,
    trained: str,
    evaluated: str,
    xlabel: str = "",
    ylabel: str = "",
    paper: dict[float, dict[float, float]] | None = None,
) -> None:
    """The mean of `value` for each (evaluated row, trained column) pair as a heatmap with its numbers.

    `paper` (keyed by the evaluated value, then the trained one): the paper's table beside it, on one scale.
    """
    table = cross_table(records.summary, value, trained, evaluated)
    ours = table.to_numpy(dtype=float)
    panels = [("bioswim", ours)]
    if paper:
        cells = [[paper_cell(paper_cell(paper, r) or {}, c) for c in table.columns] for r in table.index]
        panels.append(("paper", np.array([[np.nan if v is None else v for v in row] for row in cells], dtype=float)))
    width = 1.3 * max(2, table.shape[1]) + 1.0
    fig, axes = plt.subplots(1, len(panels), figsize=(width * len(panels) + 1.0, max(2, table.shape[0]) + 1.2))
    axes = np.atleast_1d(axes)
    limits = np.nanmin([np.nanmin(p) for _, p in panels]), np.nanmax([np.nanmax(p) for _, p in panels])
    for ax, (name, numbers) in zip(axes, panels, strict=True):
        image = ax.imshow(numbers, cmap="viridis", aspect="auto", vmin=limits[0], vmax=limits[1])
        for (i, j), number in np.ndenumerate(numbers):
            shown = 0.0 if round(number, 2) == 0 else number  # no "-0.00"
            ax.text(j, i, f"{shown:.2f}", ha="center", va="center", color="w", fontsize=9)
        ax.set_xticks(range(table.shape[1]), [f"{c:g}" for c in table.columns])
        ax.set_yticks(range(table.shape[0]), [f"{r:g}" for r in table.index])
        ax.set_xlabel(xlabel or axis_label(trained))
        ax.set_ylabel(ylabel or axis_label(evaluated))
        ax.set_title(name if len(panels) > 1 else "", fontsize=9)
    fig.colorbar(image, ax=axes[-1], label=axis_label(value))  # one scale for both panels
    save(fig, path)


def path_tracking(records, path: Path, points_table: str = "points", path_table: str = "path") -> None:
    """The desired path and each run's trajectory in the plane, the named points marked (seed 002, Fig. 9)."""
    fig, ax = plt.subplots(figsize=(6.6, 3.4))
    runs = [row for _, rows in groups_of(records.summary, []) for _, row in rows.iterrows()]
    for row in runs:
        actual = records.table(row["run"])
        ax.plot(actual["x"], actual["y"], lw=1.2, label=f"actual (seed {row['seed']})")
    if runs:  # every run follows the same desired path through the same points: drawn once, over the runs
        desired = records.table(runs[0]["run"], path_table)
        points = records.table(runs[0]["run"], points_table)
        ax.plot(desired["x_m"], desired["y_m"], "k--", lw=1.2, label="desired")
        ax.plot(points["x_m"], points["y_m"], "ro")
        for _, point in points.iterrows():
            ax.annotate(str(point["point"]), (point["x_m"], point["y_m"]), xytext=(6, -10), textcoords="offset points")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_aspect("equal")
    ax.grid(alpha=0.3)
    if runs:
        ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0)  # beside the paths
    save(fig, path)
