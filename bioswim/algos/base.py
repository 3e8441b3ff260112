"""The interface every algorithm (`conf/algo/*`, built from its `_target_`) offers a run."""

from __future__ import annotations

from pathlib import Path
from typing import Any, Protocol, runtime_checkable

from bioswim.tasks.base import Metrics, Policy, Tables


@runtime_checkable
class Algo(Protocol):
    """What `bioswim.run` calls: execute on a task into a run folder."""

    def execute(self, task: Any, seed: int, run_dir: Path) -> tuple[Metrics, Tables]:
        """Act on the task (learn, sweep, fly): the run's metrics and its tables (`metrics` → metrics.csv)."""
        ...


@runtime_checkable
class PolicyAlgo(Algo, Protocol):
    """An algorithm whose run leaves a policy: what an evaluation (`conf/evaluate/`) and `bioswim render` replay."""

    def load_policy(self, task: Any, run_dir: Path | None) -> Policy:
        """The policy a finished run leaves (its best model, its chosen loop, its wave), for one episode."""
        ...
