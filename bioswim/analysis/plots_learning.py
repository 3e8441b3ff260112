"""Figures of learned controllers (seed 000's beaver): the loss, the training pitch, the rewards, the test pitch.

Each takes a study's records and writes one figure, a panel per group of `by`; band_deg maps a group's label to
its pitch band, shaded.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.ticker import MaxNLocator

from bioswim.analysis.figure_files import panel_grid, save
from bioswim.analysis.plots import groups_of


def smoothed(values: np.ndarray, factor: float) -> np.ndarray:
    """Exponential moving average with a smoothing factor (TensorBoard's slider): s ← f s + (1 − f) x."""
    out = np.empty(len(values))
    level = float(values[0]) if len(values) else 0.0
    for i, value in enumerate(values):
        level = factor * level + (1.0 - factor) * float(value)
        out[i] = level
    return out


def runs_having(records, table: str, by: list[str]):
    """(label, rows) of the finished runs that wrote the given table, grouped by `by`."""
    groups = []
    for label, rows in groups_of(records.summary, list(by)):
        keep = rows[[(records.folder / "runs" / run / f"{table}.csv").is_file() for run in rows["run"]]]
        if not keep.empty:
            groups.append((label, keep))
    return groups


def group_panels(groups):
    """A figure with one panel per group (a grid, `panel_grid`): the figure and (axes, label, rows) of each group."""
    fig, axes = panel_grid(len(groups), (5, 3.4))
    return fig, [(ax, label, rows) for ax, (label, rows) in zip(axes, groups, strict=False)]


def of_group(by_group: dict[str, Any] | None, label: str) -> Any:
    """A group's entry of a study's mapping: keyed `gait=alternate` there, labelled `gait = alternate` here."""
    return {key.replace(" ", ""): value for key, value in (by_group or {}).items()}.get(label.replace(" ", ""))


def finish_panel(ax, title: str, xlabel: str, ylabel: str, band_deg: float | None = None) -> None:
    """Title, labels, grid and legend of a panel; a shaded ± band where one is given."""
    if band_deg:
        ax.axhspan(-band_deg, band_deg, color="g", alpha=0.1, label=f"paper's band ±{band_deg:g}°")
    ax.set_title(title, fontsize=9)
    ax.set_xlabel(xlabel)
    ax.xaxis.set_major_locator(MaxNLocator(integer=True))  # steps, episodes and gradient steps are counts
    ax.set_ylabel(ylabel)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)


def loss_curves(records, path: Path, factor: float = 0.9, by: list[str] = ()) -> None:
    """Each learned run's training loss against gradient step, smoothed with the paper's factor (Fig. 8)."""
    fig, panels = group_panels(runs_having(records, "loss", list(by)))
    for ax, label, rows in panels:
        for _, row in rows.iterrows():
            loss = records.table(row["run"], "loss")
            ax.plot(loss["gradient_step"], smoothed(loss["loss"].to_numpy(), factor), lw=1, label=f"seed {row['seed']}")
        ax.set_yscale("log")
        finish_panel(ax, f"{label} (smoothing {factor:g})", "training step", "loss")
    save(fig, path)


def training_pitch(records, path: Path, band_deg: dict[str, float] | None = None, by: list[str] = ()) -> None:
    """Pitch against step in an early, a middle and the last training episode of the first seed (Fig. 9)."""
    fig, panels = group_panels(runs_having(records, "training", list(by)))
    for ax, label, rows in panels:
        row = rows.iloc[0]
        steps = records.table(row["run"], "training")
        episodes = sorted(steps["episode"].unique())
        chosen = {"early": episodes[0], "middle": episodes[len(episodes) // 2], "late": episodes[-1]}
        for name, episode in chosen.items():
            rows_of = steps[steps["episode"] == episode]
            ax.plot(np.arange(1, len(rows_of) + 1), rows_of["pitch_deg"], lw=1, label=f"{name} (episode {episode:g})")
        finish_panel(ax, f"{label} seed {row['seed']}", "step", "pitch (deg)", of_group(band_deg, label))
    save(fig, path)


def training_rewards(records, path: Path, episode_steps: int = 100, by: list[str] = ()) -> None:
    """Each training episode's reward, and the test (evaluation) return against the episode it followed (Fig. 10)."""
    fig, panels = group_panels(runs_having(records, "training_episodes", list(by)))
    for ax, label, rows in panels:
        for _, row in rows.iterrows():
            episodes = records.table(row["run"], "training_episodes")
            (line,) = ax.plot(episodes["episode"], episodes["episode_return"], lw=0.8, alpha=0.6)
            curve = records.table(row["run"])
            ax.plot(curve["env_steps"] / episode_steps, curve["eval_return"], "o-", color=line.get_color(), ms=3,
                    label=f"seed {row['seed']}: test")  # fmt: skip
        finish_panel(ax, label, "episode", "episode reward")
    save(fig, path)


def pitch_with_and_without(
    records, path: Path, band_deg: dict[str, float] | None = None, by: list[str] = (),
    paper_ranges_deg: dict[str, list[float]] | None = None,
) -> None:  # fmt: skip
    """Pitch over the first held-out test episode, learned controller and plain gait, per group (Fig. 11).

    `paper_ranges_deg` maps a group's label to the pitch range the paper saw without RL, drawn as a hatched band.
    """
    fig, panels = group_panels(runs_having(records, "reference", list(by)))
    for ax, label, rows in panels:
        row = rows.iloc[0]
        gait = records.table(row["run"], "reference")
        learned = records.table(row["run"], "test_episode")
        paper_range = of_group(paper_ranges_deg, label)
        if paper_range is not None:
            low, high = paper_range
            ax.axhspan(low, high, facecolor="none", edgecolor="0.6", hatch="//", lw=0,
                       label=f"paper without RL [{low:g}°, {high:g}°]")  # fmt: skip
        ax.plot(gait["step"], gait["pitch_deg"], lw=1, color="0.5", label="gait only")
        ax.plot(learned["step"], learned["pitch_deg"], lw=1.2, label=f"learned (seed {row['seed']})")
        finish_panel(ax, label, "test step", "pitch (deg)", of_group(band_deg, label))
    save(fig, path)
