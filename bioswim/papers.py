"""The four papers by the file name studies cite: a short name and the title (conf/papers.yaml)."""

from __future__ import annotations

import functools

import yaml

from bioswim.config import CONF_DIR

PAPERS = CONF_DIR / "papers.yaml"


@functools.cache
def papers() -> dict[str, dict[str, str]]:
    """Each paper's file name → its `short` name and `title`."""
    return yaml.safe_load(PAPERS.read_text(encoding="utf-8"))


def short_name(paper: str) -> str:
    """The paper's number and short name (`001 fish speed`), or its file name when it is not one of the four."""
    short = papers().get(paper, {}).get("short")
    return f"{paper.split('_', 1)[0]} {short}" if short else paper


def title(paper: str) -> str:
    """The paper's title, or '' when it is not one of the four."""
    return papers().get(paper, {}).get("title", "")
