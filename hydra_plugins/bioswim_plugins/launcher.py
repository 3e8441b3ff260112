"""The default launcher: runs the jobs one after another in this process, composing each fast.

Hydra's `run_job` deep-copies the whole config four times per job (tens of milliseconds); this launcher
keeps one full config per set of config-group choices, updates its hydra node in place for each job, and
hands the task function its own copy of the job's config (the part without the hydra node).
"""

from __future__ import annotations

import os
import sys
import time
from collections.abc import Sequence
from pathlib import Path

from hydra.core.hydra_config import HydraConfig
from hydra.core.utils import JobReturn, JobRuntime, JobStatus, env_override, setup_globals
from hydra.plugins.launcher import Launcher
from hydra.types import HydraContext, TaskFunction
from omegaconf import DictConfig, OmegaConf, open_dict, read_write

from bioswim.compose import JobComposer


class LocalLauncher(Launcher):
    """Sequential in-process launcher; Hydra composes once per set of config-group choices."""

    def __init__(self, progress_every_s: float = 2.0) -> None:
        self.progress_every_s = progress_every_s
        self.config: DictConfig | None = None
        self.hydra_context: HydraContext | None = None
        self.task_function: TaskFunction | None = None

    def setup(self, *, hydra_context: HydraContext, task_function: TaskFunction, config: DictConfig) -> None:
        """Keep what the launch needs."""
        self.config, self.hydra_context, self.task_function = config, hydra_context, task_function

    def launch(self, job_overrides: Sequence[Sequence[str]], initial_job_idx: int) -> Sequence[JobReturn]:
        """Run every job in turn; print a progress line every few seconds."""
        assert self.config is not None and self.hydra_context is not None
        setup_globals()
        loader, master = self.hydra_context.config_loader, self.config
        composer = JobComposer(
            compose_groups=lambda groups: loader.load_sweep_config(master, groups),
            group_exists=loader.repository.group_exists,
        )
        Path(str(master.hydra.sweep.dir)).mkdir(parents=True, exist_ok=True)
        saved = HydraConfig.instance().cfg
        returns = []
        last_print = time.monotonic()
        try:
            for offset, overrides in enumerate(job_overrides):
                returns.append(self._run_one(composer, list(overrides), initial_job_idx + offset))
                if self.progress_every_s and time.monotonic() - last_print >= self.progress_every_s:
                    print(f"bioswim: {offset + 1}/{len(job_overrides)} runs done", file=sys.stderr, flush=True)
                    last_print = time.monotonic()
        finally:
            HydraConfig.instance().cfg = saved
        return returns

    def _run_one(self, composer: JobComposer, overrides: list[str], index: int) -> JobReturn:
        """Run one job as Hydra's run_job does: output folder, hydra config, callbacks, env, task function."""
        assert self.hydra_context is not None and self.task_function is not None
        full = composer.hydra_config(overrides, index)
        HydraConfig.instance().cfg = full  # read by the `hydra:` resolver and HydraConfig.get()
        output_dir = os.path.abspath(os.path.join(str(full.hydra.sweep.dir), str(full.hydra.sweep.subdir)))
        with read_write(full.hydra.runtime), open_dict(full.hydra.runtime):
            full.hydra.runtime.output_dir = output_dir
        Path(output_dir).mkdir(parents=True, exist_ok=True)
        ret = JobReturn()
        ret.cfg = composer.compose(overrides)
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
                    ret.return_value = exc
                    ret.status = JobStatus.FAILED
            ret.task_name = JobRuntime.instance().get("name")
            callbacks.on_job_end(config=full, job_return=ret)
        finally:
            os.chdir(old_cwd)
        return ret
