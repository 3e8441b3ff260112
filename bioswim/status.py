"""Where a study folder stands: runs finished, failed, running (the lock's pid), left; progress; time left."""

from __future__ import annotations

from pathlib import Path

import yaml

from bioswim.errors import ConfigError
from bioswim.learn import checkpoint
from bioswim.lock import lock_holder
from bioswim.records import CONFIG, PLAN, loaded_result, read_plan
from bioswim.wording import counted


def study_status(study_dir: Path) -> list[str]:
    """Lines that say where the study folder stands, for `bioswim status`."""
    if not (Path(study_dir) / PLAN).is_file():
        raise ConfigError(f"{study_dir}: not a study folder (no {PLAN}); run a study into it first")
    plan = read_plan(Path(study_dir))
    names = plan["runs"]
    runs = Path(study_dir) / "runs"
    loaded = {name: loaded_result(runs / name) for name in names}
    results = {name: result for name, (result, _) in loaded.items()}
    corrupt = {name: problem for name, (_, problem) in loaded.items() if problem is not None}
    finished = [r for r in results.values() if r is not None and r["status"] == "ok"]
    failed = [name for name, r in results.items() if r is not None and r["status"] != "ok"]
    started = [n for n, r in results.items() if r is None and n not in corrupt and (runs / n / CONFIG).is_file()]
    holder = lock_holder(Path(study_dir))
    running = started if holder is not None else []
    left = len(names) - len(finished) - len(failed) - len(running)
    state = f"running (pid {holder})" if holder is not None else "not running"
    lines = [
        f"{plan.get('study', '?')} (profile {plan.get('profile', '?')}), {state}: {counted(len(names), 'run')}: "
        f"{len(finished)} finished, {len(failed)} failed, {len(running)} running, {left} left"
    ]
    progress = {name: run_progress(runs / name) for name in started}
    for name in started:
        doing = "running" if holder is not None else "stopped (a rerun resumes it)"
        lines.append(f"  {doing}: {name}{progress[name][1]}")
    lines += [f"  failed: {name}: {results[name].get('error', '')}" for name in failed]
    lines += [f"  corrupt: {name}: {problem} (left: a rerun runs it again)" for name, problem in corrupt.items()]
    lines.append(time_left(finished, left + len(running) - sum(p[0] for p in progress.values())))
    return lines


def run_progress(run_dir: Path) -> tuple[float, str]:
    """A started run's share done (0 without a checkpoint), and its checkpoint's env steps of its budget."""
    if not (run_dir / checkpoint.FOLDER / checkpoint.MANIFEST).is_file():
        return 0.0, ""
    steps = checkpoint.env_steps(run_dir)
    try:
        budget = int(yaml.safe_load((run_dir / CONFIG).read_text())["algo"]["total_steps"])
    except (OSError, ValueError, KeyError, TypeError, yaml.YAMLError):
        return 0.0, f": checkpoint at {steps:,} env steps"
    done = steps / budget
    elapsed = (run_dir / checkpoint.FOLDER / checkpoint.MANIFEST).stat().st_mtime - (run_dir / CONFIG).stat().st_mtime
    rest = f", about {as_duration(elapsed * (1 - done) / done)} more at its pace" if done > 0 else ""
    return done, f": checkpoint at {steps:,} of {budget:,} env steps ({done:.0%}){rest}"


def time_left(finished: list[dict], runs_left: float) -> str:
    """The time left at the finished runs' mean wall-clock, one run at a time."""
    if runs_left <= 0:
        return "  nothing left to run"
    seconds = [r["wall_s"] for r in finished if isinstance(r.get("wall_s"), int | float)]
    if not seconds:
        return "  no run has finished yet: no estimate of the time left"
    mean = sum(seconds) / len(seconds)
    return (
        f"  about {as_duration(mean * runs_left)} left: {runs_left:.1f} runs at the finished runs' mean of "
        f"{as_duration(mean)}, one at a time"
    )


def as_duration(seconds: float) -> str:
    """Seconds as a short duration: 0.04 s, 45 s, 12.5 min, 3.2 h."""
    if seconds < 10:
        return f"{seconds:.2g} s"
    if seconds < 120:
        return f"{seconds:.0f} s"
    return f"{seconds / 60:.1f} min" if seconds < 7200 else f"{seconds / 3600:.1f} h"
