"""One run: build robot, task and algo from the config, execute, and write the run's records.

`execute_run` is the Hydra task function: Hydra (or a launcher on another machine) calls it once per job
with the job's composed config. It never raises for a failing run: the run's `result.json` says
`failed` or `diverged`, and the sweep goes on.
"""

from __future__ import annotations

import math
import random
import shlex
import sys
import time
import traceback
from pathlib import Path
from typing import Any

import numpy as np
from hydra.core.hydra_config import HydraConfig
from hydra.utils import instantiate
from omegaconf import DictConfig, OmegaConf

from bioswim.config import import_target, validate_run_config
from bioswim.records import COMMAND, CONFIG, RESULT, config_hash, is_finished, write_atomic, write_result, write_series
from bioswim.robots.divergence import Diverged


def seed_everything(seed: int) -> None:
    """Seed Python, numpy and (when the run uses it) torch."""
    random.seed(seed)
    np.random.seed(seed)
    if "torch" in sys.modules:
        sys.modules["torch"].manual_seed(seed)


def job_params(cfg: DictConfig) -> dict[str, Any]:
    """The values of this job's swept keys (a config group's chosen entry by name), as the sweep named them."""
    hydra = HydraConfig.get()
    excluded = set(hydra.job.config.override_dirname.exclude_keys)
    choices = hydra.runtime.choices
    params = {}
    for line in hydra.overrides.task:
        key = line.split("=", 1)[0].lstrip("+~")
        if key not in excluded:
            params[key] = choices[key] if key in choices else OmegaConf.select(cfg, key)
    return dict(sorted(params.items()))


def run_command() -> str:
    """The command that reruns this one job into the same study folder."""
    hydra = HydraConfig.get()
    words = [
        "bioswim",
        "run",
        *map(shlex.quote, hydra.overrides.task),
        f"hydra.sweep.dir={shlex.quote(hydra.sweep.dir)}",
    ]
    return " ".join(words)


def execute_run(cfg: DictConfig) -> str:
    """Run one job into its Hydra output folder unless it already finished with this config; its status."""
    run_dir = Path(HydraConfig.get().runtime.output_dir)
    resolved = OmegaConf.to_container(cfg, resolve=True)
    digest = config_hash(resolved)
    if is_finished(run_dir, digest):
        return "ok"
    (run_dir / RESULT).unlink(missing_ok=True)
    write_atomic(run_dir / CONFIG, OmegaConf.to_yaml(cfg, resolve=True))
    write_atomic(run_dir / COMMAND, run_command() + "\n")
    record: dict[str, Any] = {"seed": cfg.seed, "config_hash": digest, "params": job_params(cfg)}
    started = time.perf_counter()
    try:
        metrics, tables = build_and_execute(cfg, run_dir)
        bad = [name for name, value in metrics.items() if isinstance(value, float) and not math.isfinite(value)]
        if bad:
            raise Diverged(f"non-finite metrics: {', '.join(bad)}")
        for name, columns in tables.items():
            write_series(run_dir / f"{name}.csv", columns)
        record.update(status="ok", metrics=metrics)
    except Diverged as exc:
        record.update(status="diverged", metrics={}, error=str(exc))
    except Exception as exc:  # a failing run is a result of the sweep, not the end of it
        record.update(status="failed", metrics={}, error=f"{type(exc).__name__}: {exc}")
        write_atomic(run_dir / "error.log", traceback.format_exc())
    record["wall_s"] = time.perf_counter() - started
    write_result(run_dir, record)
    return record["status"]


def build_components(cfg: DictConfig) -> tuple[Any, Any, Any]:
    """Validate the config and build robot, task and algo with `instantiate`, from the validated values."""
    params = validate_run_config(cfg)  # so that types are the schema's (and containers plain lists and dicts)
    robot = instantiate(cfg.robot, **params["robot"], _convert_="all")
    task = instantiate(cfg.task, robot=robot, **params["task"], _convert_="all")
    algo = instantiate(cfg.algo, **params["algo"], _convert_="all")
    return robot, task, algo


def build_and_execute(cfg: DictConfig, run_dir: Path) -> tuple[dict[str, float], dict[str, dict[str, np.ndarray]]]:
    """Seed, build robot, task and algo, and let the algo act on the task: its metrics and tables.

    The tables are the run's time series by file name: `metrics` is written to metrics.csv, any other NAME
    to NAME.csv beside it.
    """
    for section in ("robot", "task", "algo"):
        import_target(cfg[section]["_target_"])  # import first, so torch (if used) is seeded below
    seed_everything(int(cfg.seed))
    _, task, algo = build_components(cfg)
    return algo.execute(task, seed=int(cfg.seed), run_dir=run_dir)
