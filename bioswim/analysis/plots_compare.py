"""Figures that compare learners: score curves against env steps or wall-clock, and performance profiles.

They read a study whose summary rows are its runs' evaluation points (`bioswim.analysis.learning_curves`).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from bioswim.analysis.aggregates import performance_profile, profile_band
from bioswim.analysis.figure_files import panel_grid, save
from bioswim.analysis.labels import axis_label
from bioswim.analysis.learning_curves import STEPS, final_points, scored, scores_by_task
from bioswim.analysis.statistics import mean_interval
from bioswim.wording import counted


def score_curves(
    records, path: Path, score: str, normalizer: str, learners: str, tasks: str, x: str = STEPS, ylabel: str = ""
) -> None:
    """Each learner's mean score over its runs at each evaluation point, 95% band, against x; a panel per task.

    With x = wall_s a point stands at its runs' mean wall-clock.
    """
    rows = scored(records.summary, score, normalizer)
    task_names = sorted(rows[tasks].unique())
    fig, axes = panel_grid(len(task_names), (5.5, 3.6), sharey=True)
    for ax, task in zip(axes, task_names, strict=False):
        for learner, group in rows[rows[tasks] == task].groupby(learners, sort=True):
            points = group.groupby(STEPS, sort=True)
            bands = [mean_interval(point["score"].to_numpy()) for _, point in points]
            where = points[x].mean().to_numpy()
            runs = counted(group["run"].nunique(), "run")
            (line,) = ax.plot(where, [b.estimate for b in bands], marker="o", ms=3, label=f"{learner} ({runs})")
            ax.fill_between(where, [b.low for b in bands], [b.high for b in bands], color=line.get_color(), alpha=0.2)
        ax.set_title(f"{tasks} = {task}", fontsize=9)
        ax.set_xlabel(axis_label(x))
        ax.set_ylabel(ylabel or f"{score} / {normalizer}")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    save(fig, path)


def performance_profiles(
    records, path: Path, score: str, normalizer: str, learners: str, tasks: str, xlabel: str = ""
) -> None:
    """The fraction of runs whose final score exceeds τ, averaged over tasks, per learner (rliable's profile)."""
    finals = final_points(scored(records.summary, score, normalizer))
    top = max(1.0, float(np.nanmax(finals["score"]))) if not finals.empty else 1.0
    taus = np.linspace(0.0, top, 101)
    fig, axes = panel_grid(1, (6, 3.8))
    ax = axes[0]
    for learner, group in finals.groupby(learners, sort=True):
        by_task = scores_by_task(group, tasks)
        low, high = profile_band(by_task, taus)
        (line,) = ax.plot(taus, performance_profile(by_task, taus), label=f"{learner} ({counted(len(group), 'run')})")
        ax.fill_between(taus, low, high, color=line.get_color(), alpha=0.2)
    ax.set_xlabel(xlabel or f"final {score} / {normalizer} (τ)")
    ax.set_ylabel("fraction of runs with score > τ")
    ax.set_ylim(-0.02, 1.02)
    ax.grid(alpha=0.3)
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=8)
    save(fig, path)
