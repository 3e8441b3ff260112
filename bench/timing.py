"""What the benches share: a rate of one timed call, and two measurements taken in the order A B B A."""

from __future__ import annotations

import time


def in_abba_order(first, second, rounds: int = 1) -> tuple[list[float], list[float]]:
    """Calls of two measurements in the order A B B A, `rounds` times, so that a drift of the machine cancels."""
    a, b = [], []
    for _ in range(rounds):
        a.append(first())
        b.extend((second(), second()))
        a.append(first())
    return a, b


def round_ratios(first: list[float], second: list[float]) -> str:
    """The range of the ratio second / first over the A B B A rounds of `in_abba_order`, as text."""
    ratios = [sum(second[i : i + 2]) / sum(first[i : i + 2]) for i in range(0, len(first), 2)]
    return f"{min(ratios):.2f} to {max(ratios):.2f} over {len(ratios)} rounds"


def rate(call, count: int) -> float:
    """`count` (env steps, updates) per second of one call."""
    start = time.perf_counter()
    call()
    return count / (time.perf_counter() - start)
