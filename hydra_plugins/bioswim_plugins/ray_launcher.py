"""A Hydra launcher that runs each job as one Ray task, on a Ray cluster at a given address or a local one.

The driver composes each job's config (as Hydra's joblib and Ray launchers do), so the workers need bioswim
installed but not the config folders; each task runs Hydra's `run_job`, which writes the run into its folder
under `hydra.sweep.dir`. That folder must be one the driver can read afterwards (a shared file system on a
multi-node cluster), since `bioswim run` aggregates the study folder once the jobs are done.

Ray is imported only when a sweep is launched, so Hydra's plugin discovery stays fast without Ray installed.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from hydra.core.hydra_config import HydraConfig
from hydra.core.singleton import Singleton
from hydra.core.utils import JobReturn, run_job, setup_globals
from hydra.types import HydraContext, TaskFunction
from omegaconf import DictConfig, OmegaConf, open_dict

from hydra_plugins.bioswim_plugins.launcher import ContextLauncher, Progress


def run_one_job(
    hydra_context: HydraContext,
    task_function: TaskFunction,
    config: DictConfig,
    singleton_state: dict[Any, Any],
    driver_cwd: str,
) -> JobReturn:
    """The body of a Ray task: restore Hydra's state as the driver had it, then run the job with `run_job`."""
    Singleton.set_state(singleton_state)
    setup_globals()
    if os.path.isdir(driver_cwd):  # relative paths (outputs/...) mean the same as on the driver
        os.chdir(driver_cwd)
    HydraConfig.instance().set_config(config)
    return run_job(
        hydra_context=hydra_context,
        task_function=task_function,
        config=config,
        job_dir_key="hydra.sweep.dir",
        job_subdir_key="hydra.sweep.subdir",
    )


class RayLauncher(ContextLauncher):
    """One Ray task per job; joins the cluster at `address`, or starts a local one when it is null."""

    def __init__(
        self,
        address: str | None = None,
        init: dict[str, Any] | DictConfig | None = None,
        remote: dict[str, Any] | DictConfig | None = None,
        progress_every_s: float = 2.0,
    ) -> None:
        self.address = address
        self.init = _plain(init)
        self.remote = _plain(remote)
        self.progress_every_s = progress_every_s

    def launch(self, job_overrides: Sequence[Sequence[str]], initial_job_idx: int) -> Sequence[JobReturn]:
        """Submit every job, wait for all of them, return their results in launch order."""
        import ray

        assert self.config is not None and self.hydra_context is not None and self.task_function is not None
        setup_globals()
        Path(str(self.config.hydra.sweep.dir)).mkdir(parents=True, exist_ok=True)
        started_here = not ray.is_initialized()
        if started_here:  # a driver that already called ray.init (a notebook, a test) keeps its connection
            ray.init(address=self.address, **self.init)
        try:
            task = ray.remote(run_one_job).options(**self.remote)
            context = ray.put(self.hydra_context)
            function = ray.put(self.task_function)
            state = ray.put(Singleton.get_state())
            cwd = os.getcwd()
            pending = []
            for offset, overrides in enumerate(job_overrides):
                config = self.hydra_context.config_loader.load_sweep_config(self.config, list(overrides))
                with open_dict(config.hydra.job):
                    config.hydra.job.id = f"ray_{initial_job_idx + offset}"
                    config.hydra.job.num = initial_job_idx + offset
                pending.append(task.remote(context, function, config, state, cwd))
            self._wait(ray, pending)
            return ray.get(pending)
        finally:
            if started_here:
                ray.shutdown()

    def _wait(self, ray: Any, refs: list[Any]) -> None:
        """Block until every task is done, printing a progress line every few seconds."""
        left, progress = list(refs), Progress(len(refs), self.progress_every_s)
        while left:
            timeout = self.progress_every_s if self.progress_every_s > 0 else None
            done, left = ray.wait(left, num_returns=len(left), timeout=timeout)
            progress.done(len(done))


def _plain(value: dict[str, Any] | DictConfig | None) -> dict[str, Any]:
    """A config node as a plain dict for Ray's keyword arguments; null keys are left to Ray's defaults."""
    if value is None:
        return {}
    plain = OmegaConf.to_container(value, resolve=True) if OmegaConf.is_config(value) else dict(value)
    return {str(k): v for k, v in plain.items() if v is not None}
