"""Figure files: every figure is saved through here, with its title, and a corner mark unless the profile is `full`."""

from __future__ import annotations

import io
import math
import textwrap
from contextlib import contextmanager
from contextvars import ContextVar
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

from bioswim.records import write_atomic

plt.rcParams["svg.fonttype"] = "none"  # SVG text stays text: searchable, and editable for a paper's figure

CORNER_MARK: ContextVar[str | None] = ContextVar("corner_mark", default=None)  # set by figure_mark
TITLE: ContextVar[str | None] = ContextVar("title", default=None)  # set by figure_title


def placeholder_figure(path: Path, message: str) -> None:
    """A figure that only says why the real one could not be drawn."""
    fig, ax = plt.subplots(figsize=(5, 1.5))
    ax.axis("off")
    ax.text(0.5, 0.5, message, ha="center", va="center", fontsize=9)
    save(fig, path)


@contextmanager
def holding(variable: ContextVar[str | None], text: str | None):
    """Within this block `variable` is `text`; after it, what it was."""
    token = variable.set(text)
    try:
        yield
    finally:
        variable.reset(token)


def figure_mark(text: str | None):
    """Within this block every saved figure carries `text` in its lower right corner (a profile's name)."""
    return holding(CORNER_MARK, text)


def figure_title(text: str | None):
    """Within this block every saved figure carries `text` as its title, above all its panels."""
    return holding(TITLE, text)


DPI = 200  # PNG resolution; the SVG beside it is resolution-free
TITLE_CHARACTERS_PER_INCH = 12  # chosen: about what a 10-pt title fits, so a long title wraps inside a narrow figure
MAX_COLUMNS = 3  # chosen: at most three panels side by side, so that a figure of many keeps a page's proportions


def panel_grid(count: int, panel_in: tuple[float, float], **options):
    """A figure of `count` panels (one at least) in a grid of rows of at most MAX_COLUMNS, as even as it goes.

    Four panels are 2 × 2, five or six 2 × 3; `panel_in` is one panel's (width, height) in inches; `options` go to
    plt.subplots (sharey=True, say). Returns the figure and its panels in reading order (unused cells removed).
    """
    count = max(1, count)
    rows = math.ceil(count / MAX_COLUMNS)
    columns = math.ceil(count / rows)
    width, height = panel_in
    fig, axes = plt.subplots(rows, columns, figsize=(width * columns, height * rows), squeeze=False, **options)
    panels = list(axes.flat)
    for unused in panels[count:]:
        unused.remove()
    return fig, panels[:count]


def save(fig, path: Path) -> None:
    """Write a figure to a PNG file and an SVG beside it (with the title and corner mark, if set) and free it."""
    if TITLE.get():
        width = max(20, int(fig.get_figwidth() * TITLE_CHARACTERS_PER_INCH))
        fig.suptitle(textwrap.fill(TITLE.get(), width), fontsize=10)
    fig.tight_layout()
    if CORNER_MARK.get():
        fig.text(0.995, 0.005, CORNER_MARK.get(), ha="right", va="bottom", fontsize=8, color="firebrick", alpha=0.8)
    try:
        for suffix, options in ((path.suffix, {"dpi": DPI}), (".svg", {})):
            image = io.BytesIO()
            fig.savefig(image, format=suffix.lstrip(".") or "png", **options)
            write_atomic(path.with_suffix(suffix), image.getvalue())  # whole or not at all, a full disk too
    finally:
        plt.close(fig)
