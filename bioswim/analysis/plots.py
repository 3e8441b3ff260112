"""Plot functions, one per kind of figure; each draws from a study's summary into a PNG file."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import pandas as pd

from bioswim.analysis.tables import seed_mean


def metric_vs_sweep(
    summary: pd.DataFrame,
    path: Path,
    x: str,
    y: str,
    hue: str,
    panel: str | None = None,
    xlabel: str | None = None,
    ylabel: str | None = None,
) -> None:
    """Y against x, one line per value of hue, one panel per value of panel; the best of each line starred."""
    keys = [k for k in (panel, hue, x) if k]
    means = seed_mean(summary, y, keys)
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
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
