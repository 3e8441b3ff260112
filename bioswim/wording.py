"""Counts in plain English: '1 run', '9 runs', for every message, report line and legend."""

from __future__ import annotations


def counted(count: int, noun: str) -> str:
    """A count and its noun, plural unless the count is one ('1 seed', '3 seeds')."""
    return f"{count} {noun}{'' if count == 1 else 's'}"
