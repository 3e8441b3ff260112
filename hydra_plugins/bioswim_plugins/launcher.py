"""The default launcher: runs the jobs in this process (or in `n_jobs` forked workers), composing each fast.

Hydra's `run_job` deep-copies the whole config four times per job (tens of milliseconds); this launcher
keeps one full config per set of config-group choices, updates its hydra node in place for each job, and
hands the task function its own copy of the job's config (the part without the hydra node).

With `n_jobs` > 1 the jobs go, in chunks, to that many worker processes forked from this one (each with the
loaded configs and its own composer), so a job costs milliseconds there too and the workers start at once
(`hydra/launcher=joblib` starts fresh ones, which import bioswim first); chunks are sized as runs are timed
(`ChunkSizer`: single runs once a long run is timed, so no worker idles at the end). A worker killed mid-way
ends the sweep with an error, and so does a full disk; the records finished stay, and a rerun resumes.
"""

from __future__ import annotations

import contextlib
import ctypes
import ctypes.util
import math
import multiprocessing
import os
import signal
import sys
import time
from collections.abc import Sequence
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from pathlib import Path
from typing import Annotated

from hydra.core.hydra_config import HydraConfig
from hydra.core.utils import JobReturn, JobRuntime, JobStatus, _save_config, env_override, setup_globals
from hydra.plugins.launcher import Launcher
from hydra.types import HydraContext, TaskFunction
from omegaconf import DictConfig, OmegaConf, open_dict, read_write
from pydantic import Field

from bioswim.errors import ConfigError, is_full_disk
from bioswim.sweep.compose import JobComposer
from bioswim.wording import counted


def link_run_config(hydra_dir: Path, run_config: Path) -> None:
    """Hydra's .hydra/config.yaml as a relative link to the run's config.yaml (written by the run, resolved)."""
    link = hydra_dir / "config.yaml"
    if not os.path.lexists(link):
        link.symlink_to(os.path.relpath(run_config, hydra_dir))


class ContextLauncher(Launcher):
    """A Hydra launcher that keeps what `setup` gives it: the sweep's config, Hydra's context, the task function."""

    config: DictConfig | None = None
    hydra_context: HydraContext | None = None
    task_function: TaskFunction | None = None

    def setup(self, *, hydra_context: HydraContext, task_function: TaskFunction, config: DictConfig) -> None:
        """Keep what the launch needs."""
        self.config, self.hydra_context, self.task_function = config, hydra_context, task_function


class LocalLauncher(ContextLauncher):
    """Sequential in-process launcher; Hydra composes once per set of config-group choices."""

    def __init__(
        self, progress_every_s: Annotated[float, Field(ge=0)] = 2.0, n_jobs: Annotated[int, Field(ge=1)] = 1
    ) -> None:
        self.progress_every_s = progress_every_s
        self.n_jobs = int(n_jobs)

    def launch(self, job_overrides: Sequence[Sequence[str]], initial_job_idx: int) -> Sequence[JobReturn]:
        """Run every job in turn; print a progress line every few seconds."""
        assert self.config is not None
        setup_globals()
        composer = self.composer()
        Path(str(self.config.hydra.sweep.dir)).mkdir(parents=True, exist_ok=True)
        jobs = [(initial_job_idx + offset, list(overrides)) for offset, overrides in enumerate(job_overrides)]
        if self.n_jobs > 1 and len(jobs) > 1:
            return self._launch_forked(composer, jobs)
        saved = HydraConfig.instance().cfg
        returns = []
        progress = Progress(len(jobs), self.progress_every_s)
        try:
            for index, overrides in jobs:
                returns.append(self._run_one(composer, overrides, index))
                progress.done(1)
        finally:
            HydraConfig.instance().cfg = saved
        return returns

    def composer(self) -> JobComposer:
        """A composer of this sweep's jobs: Hydra composes once per set of config-group choices."""
        assert self.config is not None and self.hydra_context is not None
        loader, master = self.hydra_context.config_loader, self.config
        return JobComposer(
            compose_groups=lambda groups: loader.load_sweep_config(master, groups),
            group_exists=loader.repository.group_exists,
        )

    def run_chunk(self, composer: JobComposer, jobs: list[tuple[int, list[str]]]) -> list[tuple[int, JobReturn]]:
        """Run jobs in turn (in a worker process); their returns, lightened for the trip back (no configs)."""
        out = []
        for index, overrides in jobs:
            ret = self._run_one(composer, overrides, index)
            light = JobReturn(ret.overrides, task_name=ret.task_name, status=ret.status)
            light._return_value = ret._return_value  # a value, or the exception the run raised
            out.append((index, light))
        return out

    def _launch_forked(self, composer: JobComposer, jobs: list[tuple[int, list[str]]]) -> list[JobReturn]:
        """Run the jobs in chunks on n_jobs forked workers, sized as they go (ChunkSizer); returns in jobs' order."""
        global _FORKED  # read by the forked workers, which inherit this process's memory
        _FORKED = (self, composer)
        progress = Progress(len(jobs), self.progress_every_s)
        returns: dict[int, JobReturn] = {}
        left, sizer, in_flight = list(jobs), ChunkSizer(self.n_jobs), {}
        context = multiprocessing.get_context("fork")
        pool = ProcessPoolExecutor(self.n_jobs, mp_context=context, initializer=die_with, initargs=(os.getpid(),))

        def hand_out() -> None:
            size = sizer.next_size(len(left))
            in_flight[pool.submit(_run_chunk, left[:size])] = size
            del left[:size]

        try:
            while left and len(in_flight) < 2 * self.n_jobs:  # a chunk waiting behind each running one
                hand_out()
            while in_flight:
                for future in wait(in_flight, return_when=FIRST_COMPLETED).done:
                    done, seconds = future.result()  # a worker's full disk (or its death) raises here: the end
                    sizer.record(in_flight.pop(future), seconds)
                    returns.update(done)
                    progress.done(len(done))
                    if left:
                        hand_out()
        finally:
            pool.shutdown(wait=True, cancel_futures=True)  # chunks not started yet never start
        return [returns[index] for index, _ in jobs]

    def _run_one(self, composer: JobComposer, overrides: list[str], index: int) -> JobReturn:
        """Run one job as Hydra's run_job does: output folder, hydra config, callbacks, env, task function."""
        assert self.hydra_context is not None and self.task_function is not None
        full = composer.hydra_config(overrides, index)
        HydraConfig.instance().cfg = full  # read by the `hydra:` resolver and HydraConfig.get()
        sweep_dir = os.path.abspath(str(full.hydra.sweep.dir))
        output_dir = os.path.abspath(os.path.join(sweep_dir, str(full.hydra.sweep.subdir)))
        if os.path.commonpath([sweep_dir, output_dir]) != sweep_dir:  # a config folder's own hydra.sweep.subdir
            raise ConfigError(f"hydra.sweep.subdir puts a run at {output_dir}, outside the study folder {sweep_dir}")
        with read_write(full.hydra.runtime), open_dict(full.hydra.runtime):
            full.hydra.runtime.output_dir = output_dir
        Path(output_dir).mkdir(parents=True, exist_ok=True)
        ret = JobReturn()
        ret.cfg = composer.compose(overrides)
        if full.hydra.output_subdir is not None:  # the job's overrides, as Hydra's run_job records them; its
            # config.yaml links to bioswim's resolved one beside it, hydra.yaml is the study folder's multirun.yaml
            # (writing both per job, as run_job does, made fish_speed's 312 runs 55% slower)
            hydra_dir = Path(output_dir) / str(full.hydra.output_subdir)
            _save_config(full.hydra.overrides.task, "overrides.yaml", hydra_dir)
            link_run_config(hydra_dir, Path(output_dir) / "config.yaml")
        ret.hydra_cfg = full
        ret.overrides = OmegaConf.to_container(full.hydra.overrides.task)
        ret.working_dir = os.getcwd()
        callbacks = self.hydra_context.callbacks
        old_cwd = os.getcwd()
        if full.hydra.job.chdir:
            os.chdir(output_dir)
            ret.working_dir = output_dir
        try:
            with env_override(full.hydra.job.env_set):
                callbacks.on_job_start(config=full, task_function=self.task_function)
                try:
                    ret.return_value = self.task_function(ret.cfg)
                    ret.status = JobStatus.COMPLETED
                except Exception as exc:
                    if is_full_disk(exc):  # the sweep stops here, not after every other run failed alike
                        raise
                    ret.return_value = exc
                    ret.status = JobStatus.FAILED
            ret.task_name = JobRuntime.instance().get("name")
            callbacks.on_job_end(config=full, job_return=ret)
        finally:
            os.chdir(old_cwd)
        return ret


class Progress:
    """A progress line on stderr every few seconds: runs done of all."""

    def __init__(self, total: int, every_s: float) -> None:
        self.total, self.every_s, self.count = total, every_s, 0
        self.last = time.monotonic()

    def done(self, runs: int) -> None:
        """Count finished runs; print when it is time."""
        self.count = min(self.total, self.count + runs)
        if self.every_s and time.monotonic() - self.last >= self.every_s:
            print(f"bioswim: {self.count} of {counted(self.total, 'run')} done", file=sys.stderr, flush=True)
            self.last = time.monotonic()


CHUNK_TARGET_S = 0.5  # chosen: a timed chunk's length; handing a chunk to a worker costs about a millisecond


class ChunkSizer:
    """Chunk sizes for forked workers: CHUNK_TARGET_S of runs at the slowest pace seen, grown step by step.

    A chunk starts as one run and grows at most twice the largest chunk finished, never holds more than
    1/(4 × workers) of the runs left, and is sized by the slowest runs seen (a chunk's seconds per run): runs
    skipped as finished take milliseconds, and a sweep of long runs must not go out many at a time before one
    of them has been timed; once one has, every chunk is a single run, so no worker idles long at the end.
    """

    def __init__(self, workers: int) -> None:
        self.workers, self.largest, self.slowest_s = workers, 0, 0.0

    def record(self, runs: int, seconds: float) -> None:
        """A finished chunk: its runs and the seconds they took together."""
        self.largest = max(self.largest, runs)
        self.slowest_s = max(self.slowest_s, seconds / max(runs, 1))

    def next_size(self, left: int) -> int:
        """The next chunk's runs, with `left` runs not yet handed out."""
        if not self.largest:
            return 1
        timed = round(CHUNK_TARGET_S / max(self.slowest_s, 1e-9))
        return max(1, min(timed, 2 * self.largest, math.ceil(left / (4 * self.workers))))


def chunks_of(jobs: list, parts: int) -> list[list]:
    """The jobs cut, in order, into about `parts` chunks of equal size (a worker takes one chunk at a time)."""
    size = max(1, len(jobs) // parts)
    return [jobs[start : start + size] for start in range(0, len(jobs), size)]


_FORKED: tuple[LocalLauncher, JobComposer] | None = None
PR_SET_PDEATHSIG = 1  # prctl(2): the signal the kernel sends this process when its parent dies


def die_with(parent: int) -> None:
    """In a forked worker: be killed when the parent dies (Linux), and end now if it already has."""
    with contextlib.suppress(OSError, AttributeError):
        libc = ctypes.CDLL(ctypes.util.find_library("c") or None, use_errno=True)
        libc.prctl(PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)
    if os.getppid() != parent:  # the parent died before the line above
        os._exit(1)


def _run_chunk(jobs: list[tuple[int, list[str]]]) -> tuple[list[tuple[int, JobReturn]], float]:
    """In a forked worker: run a chunk of jobs with the launcher and composer it inherited; also its seconds."""
    assert _FORKED is not None
    launcher, composer = _FORKED
    started = time.perf_counter()
    done = launcher.run_chunk(composer, jobs)
    return done, time.perf_counter() - started
