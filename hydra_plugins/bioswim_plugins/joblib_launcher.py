"""Local parallel runs through joblib's worker processes (loky), each worker composing its jobs fast.

Hydra's own joblib launcher composes every job afresh in the worker (two full compositions, tens of
milliseconds each: slower than running short runs in turn). This one hands joblib the jobs in a few chunks per
worker, and each worker runs its chunk through bioswim's composer, which composes once per set of config-group
choices. loky starts clean worker processes and notices one that dies: a worker killed mid-way ends the sweep
with an error, the records already finished stay, and a rerun resumes. A worker ends itself within a fraction
of a second of its parent's death (`watch_parent`), so a killed run leaves no worker writing into its folder.
Each worker uses one torch thread unless the algo asks for more (`algo.torch_threads`), and joblib caps the
BLAS threads of each at cores / n_jobs.
`bioswim run` starts the workers (`JoblibLauncher.warm_up`) while it validates the sweep, so their start-up (a
process and bioswim's imports each, about half a second) overlaps work the parent does anyway; the launch
then finds them running (joblib reuses loky's executor).
"""

from __future__ import annotations

import contextlib
import os
import threading
import time
import uuid
from collections.abc import Iterator, Sequence
from pathlib import Path
from typing import Annotated, Any

from hydra.core.singleton import Singleton
from hydra.core.utils import JobReturn, setup_globals
from hydra.types import HydraContext, TaskFunction
from omegaconf import DictConfig, OmegaConf
from pydantic import AfterValidator, Field

from bioswim.config import CONF_DIR
from bioswim.sweep.compose import JobComposer, parse_all
from hydra_plugins.bioswim_plugins.launcher import ContextLauncher, LocalLauncher, Progress, chunks_of


def run_chunk_in_worker(
    parent: int,
    launch_id: str,
    hydra_context: HydraContext,
    task_function: TaskFunction,
    config: DictConfig,
    singleton_state: dict[Any, Any],
    jobs: list[tuple[int, list[str]]],
) -> list[tuple[int, JobReturn]]:
    """In a joblib worker: restore Hydra's state as the parent had it, then run the chunk of jobs in turn.

    A worker keeps the composer of the launch it last worked for, so its later chunks compose nothing again.
    """
    global _WORKER
    watch_parent(parent)
    if _WORKER is None or _WORKER[0] != launch_id:
        Singleton.set_state(singleton_state)
        setup_globals()
        runner = LocalLauncher(progress_every_s=0)
        runner.setup(hydra_context=hydra_context, task_function=task_function, config=config)
        _WORKER = (launch_id, runner, runner.composer())
    _, runner, composer = _WORKER
    return runner.run_chunk(composer, jobs)


_WORKER: tuple[str, LocalLauncher, JobComposer] | None = None  # in a worker: (launch id, runner, composer)
_WATCHED: set[int] = set()  # in a worker: the parent process ids a watch thread follows
PARENT_POLL_S = 0.2  # chosen: how often a worker checks that its parent lives (a getppid call: nanoseconds)


def watch_parent(parent: int) -> None:
    """In a joblib worker: end this process once `parent` has died, whatever the worker is doing.

    loky's workers are the parent's children, so its death makes them orphans (getppid changes). Linux's
    PR_SET_PDEATHSIG cannot serve here: it fires when the *thread* that started the worker ends, and loky
    starts workers from short-lived threads.
    """
    if parent in _WATCHED:
        return
    _WATCHED.add(parent)

    def watch() -> None:
        while os.getppid() == parent:
            time.sleep(PARENT_POLL_S)
        os._exit(1)  # the run under way leaves no record (records are renamed into place), as if killed

    threading.Thread(target=watch, name="bioswim-parent-watch", daemon=True).start()


def warm_up() -> int:
    """In a joblib worker: import what every run needs; the worker's process id."""
    import bioswim.run  # noqa: F401  (the task function, and with it hydra, omegaconf, numpy)

    return os.getpid()


def chosen_settings(hydra_overrides: Sequence[str]) -> DictConfig | None:
    """The joblib launcher's settings when these hydra overrides choose it (`hydra/launcher=joblib`), else None.

    Read from bioswim's joblib.yaml and the `hydra.launcher.*` overrides, without a Hydra composition (tens of
    ms, serial); should another config folder change them, the launch starts workers of its own instead.
    """
    parsed = parse_all(hydra_overrides)
    if not any(o.key_or_group == "hydra/launcher" and o.value() == "joblib" for o in parsed):
        return None
    settings = OmegaConf.load(CONF_DIR / "hydra" / "launcher" / "joblib.yaml")
    for override in parsed:
        if override.key_or_group.startswith("hydra.launcher."):
            settings[override.key_or_group.removeprefix("hydra.launcher.")] = override.value()
    return settings


@contextlib.contextmanager
def workers_started(hydra_overrides: Sequence[str]) -> Iterator[set[int]]:
    """Start the joblib launcher's loky workers in the background during the block, if the overrides choose it.

    The set given fills with the process ids of the workers started (it stays empty for another launcher).
    """
    from joblib import Parallel, delayed, effective_n_jobs

    started: set[int] = set()
    settings = chosen_settings(hydra_overrides)
    if settings is None or settings.backend != "loky":
        yield started
        return
    workers = effective_n_jobs(settings.n_jobs)

    def start() -> None:
        with contextlib.suppress(Exception):  # a failed start: the launch starts workers and reports what fails
            started.update(Parallel(n_jobs=workers, backend="loky")(delayed(warm_up)() for _ in range(workers)))

    thread = threading.Thread(target=start, name="bioswim-joblib-warm-up")
    thread.start()
    try:
        yield started
    finally:
        thread.join()


def joblib_workers(n_jobs: int) -> int:
    """The n_jobs joblib reads (N workers, or −1 for every core, −2 all but one, ...): anything but 0."""
    if n_jobs == 0:
        raise ValueError("0 workers: give N ≥ 1, or −1 for one per core (−2 all but one, ...)")
    return n_jobs


class JoblibLauncher(ContextLauncher):
    """The jobs in chunks on joblib's worker processes; their results in launch order."""

    warm_up = staticmethod(workers_started)  # bioswim's StudyRunner holds it open while it validates the jobs

    def __init__(
        self, n_jobs: Annotated[int, AfterValidator(joblib_workers)] = -1, backend: str = "loky",
        chunks_per_worker: Annotated[int, Field(ge=1)] = 4, verbose: int = 0,
        progress_every_s: Annotated[float, Field(ge=0)] = 2.0,
    ) -> None:  # fmt: skip
        self.n_jobs = n_jobs
        self.backend = backend
        self.chunks_per_worker = max(1, int(chunks_per_worker))  # a config file's 0 too (overrides are checked)
        self.verbose = verbose
        self.progress_every_s = progress_every_s

    def launch(self, job_overrides: Sequence[Sequence[str]], initial_job_idx: int) -> Sequence[JobReturn]:
        """Run every job on the workers, printing a progress line every few seconds."""
        from joblib import Parallel, delayed, effective_n_jobs

        assert self.config is not None and self.hydra_context is not None and self.task_function is not None
        setup_globals()
        Path(str(self.config.hydra.sweep.dir)).mkdir(parents=True, exist_ok=True)
        jobs = [(initial_job_idx + offset, list(overrides)) for offset, overrides in enumerate(job_overrides)]
        workers = effective_n_jobs(self.n_jobs)
        chunks = chunks_of(jobs, self.chunks_per_worker * workers)
        state, launch_id = Singleton.get_state(), uuid.uuid4().hex
        parallel = Parallel(n_jobs=workers, backend=self.backend, verbose=self.verbose, return_as="generator_unordered")
        progress = Progress(len(jobs), self.progress_every_s)
        returns: dict[int, JobReturn] = {}
        for done in parallel(
            delayed(run_chunk_in_worker)(
                os.getpid(), launch_id, self.hydra_context, self.task_function, self.config, state, chunk
            )
            for chunk in chunks
        ):
            returns.update(done)
            progress.done(len(done))
        return [returns[index] for index, _ in jobs]
