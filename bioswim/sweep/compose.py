"""Compose the config of every job of a sweep fast: Hydra composes once per set of config-group choices.

Hydra's own launchers compose each job from scratch (about 40 ms a job here, twice with the basic sweeper's
check), which would dominate a 300-run sweep of millisecond simulations. Only config-group overrides
(`robot=...`) change what is composed; value overrides (`algo.frequency_hz=2`) are applied to a copy of the
composed config with Hydra's own override semantics, as Hydra applies them after composition.
"""

from __future__ import annotations

import copy
import functools
import pickle
from collections.abc import Callable, Sequence

from hydra.core.override_parser.overrides_parser import OverridesParser
from hydra.core.override_parser.types import Override
from omegaconf import DictConfig, open_dict, read_write

from bioswim.sweep.hydra_private import ConfigLoaderImpl, get_overrides_dirname

_PARSER = OverridesParser.create()


@functools.lru_cache(maxsize=65536)
def parse_override(line: str) -> Override:
    """One override parsed with Hydra's grammar (cached: sweeps repeat the same lines in many jobs)."""
    return _PARSER.parse_overrides([line])[0]


def parse_all(lines: Sequence[str]) -> list[Override]:
    """Several override lines, parsed."""
    return [parse_override(line) for line in lines]


class JobComposer:
    """Composes job configs, caching the composition for each distinct set of config-group overrides."""

    def __init__(self, compose_groups: Callable[[list[str]], DictConfig], group_exists: Callable[[str], bool]) -> None:
        self._compose_groups = compose_groups
        self._group_exists = functools.cache(group_exists)  # cached: each call searches the config path
        self._full: dict[tuple[str, ...], DictConfig] = {}
        self._task: dict[tuple[str, ...], bytes] = {}  # pickled: a job's copy loads 3x faster than a deepcopy

    def is_group_override(self, override: Override) -> bool:
        """True when the override chooses a config (`robot=fish_ode`) rather than setting a value."""
        return override.package is not None or self._group_exists(override.key_or_group)

    def _groups(self, parsed: list[Override]) -> tuple[str, ...]:
        return tuple(o.input_line for o in parsed if self.is_group_override(o))

    def base(self, overrides: Sequence[str]) -> DictConfig:
        """The composed config (with its hydra node, when composed with one) for the job's group choices."""
        groups = self._groups(parse_all(overrides))
        if groups not in self._full:
            self._full[groups] = self._compose_groups(list(groups))
        return self._full[groups]

    def compose(self, overrides: Sequence[str]) -> DictConfig:
        """The job's config without the hydra node, as Hydra would give it to the task function."""
        parsed = parse_all(overrides)
        groups = self._groups(parsed)
        if groups not in self._task:
            task = copy.deepcopy(self.base(overrides))
            with read_write(task), open_dict(task):
                task.pop("hydra", None)
            self._task[groups] = pickle.dumps(task)
        cfg = pickle.loads(self._task[groups])
        with read_write(cfg):
            ConfigLoaderImpl._apply_overrides_to_config([o for o in parsed if not self.is_group_override(o)], cfg)
        return cfg

    def hydra_config(self, overrides: Sequence[str], job_index: int) -> DictConfig:
        """The shared full config of the job's group choices, its hydra node updated in place for this job."""
        full = self.base(overrides)
        app = [o for o in parse_all(overrides) if not o.is_hydra_override()]
        naming = full.hydra.job.config.override_dirname
        with read_write(full.hydra), open_dict(full.hydra):
            full.hydra.overrides.task = [o.input_line for o in app]
            full.hydra.job.override_dirname = get_overrides_dirname(
                overrides=app, kv_sep=naming.kv_sep, item_sep=naming.item_sep, exclude_keys=naming.exclude_keys
            )
            full.hydra.job.id = job_index
            full.hydra.job.num = job_index
        return full
