"""Hydra's basic sweeper without its second composition of every job (bioswim has validated them)."""

from __future__ import annotations

from collections.abc import Sequence

# imported here, not from bioswim.sweep.hydra_private: Hydra's plugin scan executes its core plugins' modules
# afresh, and a sweeper must subclass the BasicSweeper of that execution (else super() fails in its __init__)
from hydra._internal.core_plugins.basic_sweeper import BasicSweeper


class BioswimSweeper(BasicSweeper):
    """Expands sweeps as the basic sweeper does; `bioswim run` has composed and validated every job before."""

    def validate_batch_is_legal(self, batch: Sequence[Sequence[str]]) -> None:
        """Skip Hydra's per-job composition check: `bioswim.sweep.plan` validated each job before launch."""
