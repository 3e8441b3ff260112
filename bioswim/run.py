"""One run: build robot, task and algo from the config, execute, and write the run's records.

`execute_run` is the Hydra task function: Hydra (or a launcher on another machine) calls it once per job
with the job's composed config. A failing run does not end the sweep: its `result.json` says `failed` or
`diverged`. A full disk does: it escapes, the run leaving no record, and the runner stops the sweep.
"""

from __future__ import annotations

import copy
import json
import math
import random
import shlex
import shutil
import sys
import time
import traceback
from pathlib import Path
from typing import Any

import numpy as np
from hydra.core.hydra_config import HydraConfig
from omegaconf import DictConfig, OmegaConf

from bioswim.algos.base import Algo, PolicyAlgo
from bioswim.config import build_component, import_target, validate_run_config
from bioswim.errors import ConfigError, is_full_disk
from bioswim.interrupts import interruptible
from bioswim.learn import checkpoint
from bioswim.provenance import code_version
from bioswim.records import (
    COMMAND,
    CONFIG,
    RESULT,
    RUNNING,
    config_hash,
    finished_config_hash,
    json_safe,
    mark_running,
    write_atomic,
    write_result,
    write_series,
)
from bioswim.robots.divergence import Diverged
from bioswim.sweep.study_spec import hydra_value
from bioswim.tasks.base import Task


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


def run_command(run_dir: Path) -> str:
    """The command that reruns this one job alone, into a folder of its own under the study's `reruns/`."""
    hydra = HydraConfig.get()
    rerun_dir = Path(hydra.sweep.dir) / "reruns" / run_dir.name
    overrides = [*hydra.overrides.task, f"hydra.sweep.dir={hydra_value(str(rerun_dir))}"]
    words = ["bioswim", "run", *map(shlex.quote, overrides)]
    return " ".join(words)


HYDRA_RECORD = ".hydra"  # hydra.output_subdir: Hydra writes it into the run folder before the run starts


def start_afresh(run_dir: Path, config_text: str) -> int | None:
    """Empty a run folder before its run starts (again): nothing of an earlier attempt stays beside the new one.

    Only a folder under a study's `runs/` is emptied; elsewhere (a custom hydra.sweep.subdir) just the result.
    Hydra's record of this job stays, and a learner's checkpoint of a run of this very config, for the run to
    resume from: its env steps.
    """
    if run_dir.is_symlink() or run_dir.parent.is_symlink():  # the plan refuses it; never delete through a link
        raise RuntimeError(f"{run_dir} is a symbolic link: bioswim never deletes through one")
    if run_dir.parent.name != "runs":
        (run_dir / RESULT).unlink(missing_ok=True)
        return None
    resumed_at = checkpoint.env_steps(run_dir) if checkpoint.matches(run_dir, config_text) else None
    if resumed_at is not None:
        print(f"bioswim: {run_dir.name} resumes from its checkpoint at {resumed_at} env steps", file=sys.stderr)
    kept = {HYDRA_RECORD} | ({checkpoint.FOLDER} if resumed_at is not None else set())
    for path in run_dir.iterdir():
        if path.name in kept:
            continue
        if path.is_dir() and not path.is_symlink():
            shutil.rmtree(path)
        else:
            path.unlink()
    return resumed_at


def execute_run(cfg: DictConfig) -> str:
    """Run one job into its Hydra output folder unless it already finished with this config; its status."""
    run_dir = Path(HydraConfig.get().runtime.output_dir)
    resolved = OmegaConf.to_container(cfg, resolve=True)
    digest = config_hash(resolved)
    finished = finished_config_hash(run_dir)
    if finished == digest:
        return "ok"
    if finished is not None:
        print(f"bioswim: {run_dir.name} finished with another config; running it again", file=sys.stderr)
    record: dict[str, Any] = {"seed": cfg.seed, "config_hash": digest, "params": {}, **code_version()}
    started = time.perf_counter()
    try:
        config_text = OmegaConf.to_yaml(cfg, resolve=True)
        resumed_at = start_afresh(run_dir, config_text)
        if resumed_at is not None:
            record["resumed_at_env_steps"] = resumed_at
            started -= checkpoint.wall_seconds(run_dir)  # wall_s: the earlier attempts' seconds up to it too
        write_atomic(run_dir / CONFIG, config_text)
        write_atomic(run_dir / COMMAND, run_command(run_dir) + "\n")
        mark_running(run_dir)  # for `bioswim status`: removed when the run ends, however it ends
        record["params"] = job_params(cfg)
        with interruptible():  # Ctrl-C or SIGTERM stops the run here: it leaves no record
            metrics, tables = build_and_execute(cfg, run_dir)
        bad = [n for n, v in metrics.items() if isinstance(v, float | np.floating) and not math.isfinite(v)]
        if bad:
            raise Diverged(f"non-finite metrics: {', '.join(bad)}")
        for name, columns in tables.items():
            write_series(run_dir / f"{name}.csv", columns)
        record.update(status="ok", metrics=json_safe(metrics))
        json.dumps(record["metrics"])  # a metric JSON cannot hold fails the run here, not the sweep
    except (Diverged, OverflowError, FloatingPointError) as exc:  # the physics left what floats can hold
        record.update(status="diverged", metrics={}, error=str(exc) or type(exc).__name__)
    except Exception as exc:  # a failing run is a result of the sweep, not the end of it
        if is_full_disk(exc):  # but a full disk ends it: every run after it would fail alike
            raise
        record.update(status="failed", metrics={}, error=f"{type(exc).__name__}: {exc}")
        write_atomic(run_dir / "error.log", traceback.format_exc())
    finally:
        (run_dir / RUNNING).unlink(missing_ok=True)  # finished, failed or stopped: no longer running
    record["wall_s"] = time.perf_counter() - started
    write_result(run_dir, record)
    return record["status"]


def build_components(cfg: DictConfig) -> tuple[Any, Task, Algo, Any]:
    """Validate the config and build robot, task, algo and evaluation (None without one) from their `_target_`."""
    params = validate_run_config(cfg)  # so that types are the schema's (and containers plain lists and dicts)
    robot = build_component(cfg.robot._target_, params["robot"])
    task = build_component(cfg.task._target_, params["task"], robot=robot)
    algo = build_component(cfg.algo._target_, params["algo"])
    if not isinstance(algo, Algo):
        raise ConfigError(
            f"algo._target_={cfg.algo._target_}: not an algorithm (it has no execute(task, seed, run_dir))"
        )
    evaluation = None if params["evaluate"] is None else build_component(cfg.evaluate._target_, params["evaluate"])
    return robot, task, algo, evaluation


def build_and_execute(cfg: DictConfig, run_dir: Path) -> tuple[dict[str, Any], dict[str, dict[str, np.ndarray]]]:
    """Seed, build, let the algo act on the task, then measure it against the study's reference: metrics, tables.

    The tables are the run's time series by file name: `metrics` is written to metrics.csv, any other NAME
    to NAME.csv beside it. The reference (`evaluate`) gets a copy of the task as built, before the algo ran.
    """
    for section in ("robot", "task", "algo"):
        import_target(cfg[section]["_target_"])  # import first, so torch (if used) is seeded below
    seed_everything(int(cfg.seed))
    _, task, algo, evaluation = build_components(cfg)
    reference_task = copy.deepcopy(task) if evaluation is not None else None
    metrics, tables = algo.execute(task, seed=int(cfg.seed), run_dir=run_dir)
    if evaluation is not None:
        comparison, references = evaluation(
            reference_task, metrics, lambda: policy_of_run(algo, reference_task, run_dir)
        )
        metrics, tables = {**metrics, **comparison}, {**tables, **references}
    return metrics, tables


def policy_of_run(algo: Algo, task: Task, run_dir: Path):
    """The policy the run left, for a reference that replays it; an algorithm that leaves none says so."""
    if not isinstance(algo, PolicyAlgo):
        raise ConfigError(f"algo {type(algo).__name__} leaves no policy to replay; choose an evaluate that needs none")
    return algo.load_policy(task, run_dir)
