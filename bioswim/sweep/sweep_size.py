"""A sweep's values checked before anything is planned: none empty, none repeated, and a ceiling on its size.

Counting is fast (a range is measured, not listed), so `seed=range(0,1000000)` is refused at once instead of
being planned for minutes.
"""

from __future__ import annotations

import math
from typing import Any

from hydra.core.override_parser.types import ChoiceSweep, IntervalSweep, Override, RangeSweep

from bioswim.errors import ConfigError

MAX_RUNS = 100_000  # runs one sweep may plan without --allow-large; chosen: a day of 1-second runs


def sweep_length(override: Override) -> int:
    """How many values a sweep override gives, without listing a range."""
    value = override.value()
    if isinstance(value, RangeSweep):
        if value.step == 0:
            raise ConfigError(f"{override.key_or_group}: range(...) with a step of 0 never ends; give another step")
        span = (value.stop - value.start) / value.step
        return max(0, math.ceil(span - 1e-12))
    if isinstance(value, ChoiceSweep):
        return len(value.list)
    kind = "interval(...)" if isinstance(value, IntervalSweep) else "glob(...)"  # the sweeps Hydra cannot list
    raise ConfigError(
        f"{override.key_or_group}: bioswim's sweeper runs every value, so a {kind} sweep has none to run; "
        "give a list (a,b,c) or range(start,stop,step)"
    )


def value_key(value: Any) -> tuple[str, Any]:
    """What makes two sweep values the same run: 1 and 1.0 are one number; True is not 1."""
    if isinstance(value, int | float) and not isinstance(value, bool):
        return "number", float(value)
    return "other", repr(value)


def repeated(values: list[Any]) -> Any | None:
    """The first value given twice (1 and 1.0 are one number), or None."""
    seen = set()
    for value in values:
        key = value_key(value)
        if key in seen:
            return value
        seen.add(key)
    return None


def check_sweep_values(parsed: list[Override], allow_large: bool) -> int:
    """Refuse an empty or repeated sweep list, or more than MAX_RUNS runs unless allowed: the run count."""
    runs = 1
    for override in parsed:
        if not override.is_sweep_override():
            continue
        length = sweep_length(override)
        if length == 0:
            raise ConfigError(f"{override.key_or_group}: the sweep has no values; give at least one")
        value = override.value()
        twice = repeated(list(value.list)) if isinstance(value, ChoiceSweep) else None
        if twice is not None:
            raise ConfigError(f"{override.key_or_group}: {twice!r} is given twice in the sweep; give each value once")
        runs *= length
    if runs > MAX_RUNS and not allow_large:
        raise ConfigError(
            f"the sweep plans {runs:,} runs (more than {MAX_RUNS:,}); sweep fewer values, or add --allow-large"
        )
    return runs
