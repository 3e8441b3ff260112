"""Hydra's basic sweeper without its second composition of every job (bioswim has validated them)."""

from __future__ import annotations

from collections.abc import Sequence

from hydra._internal.core_plugins.basic_sweeper import BasicSweeper


class BioswimSweeper(BasicSweeper):
    """Expands sweeps as the basic sweeper does; `bioswim run` has composed and validated every job before."""

    def validate_batch_is_legal(self, batch: Sequence[Sequence[str]]) -> None:
        """Skip Hydra's per-job composition check: `bioswim.plan` validated each job before launch."""
