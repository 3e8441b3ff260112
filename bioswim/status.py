"""Where a study folder stands: runs finished, failed, running (the lock's pid), left; progress; time left."""

from __future__ import annotations

import os
from pathlib import Path
from typing import NamedTuple

import yaml

from bioswim.errors import ConfigError
from bioswim.learn import checkpoint
from bioswim.lock import lock_holder
from bioswim.records import CONFIG, PLAN, loaded_result, name_parts, read_plan, running_state
from bioswim.wording import counted


def folder_status(path: Path) -> list[str]:
    """A study folder's lines; for a folder of study folders (reproduce's --outputs), each study's first and last."""
    if (path / PLAN).is_file():
        return study_status(path)
    try:
        studies = sorted(folder for folder in path.iterdir() if has_plan(folder)) if path.is_dir() else []
    except OSError as error:
        raise ConfigError(f"{path}: cannot be read ({error.strerror})") from None
    if not studies:
        raise ConfigError(
            f"{path}: not a study folder (no {PLAN}) nor a folder of study folders; run a study into it first"
        )
    lines = [f"{path}: {counted(len(studies), 'study folder')}"]
    for folder in studies:
        try:
            first, *_, last = study_status(folder)
        except ConfigError as error:  # one unreadable record: said on its line, the other studies still listed
            lines.append(f"{folder.name}/: {error}")
            continue
        lines += [f"{folder.name}/: {first}", f"  {last.strip()}"]
    return lines


def has_plan(folder: Path) -> bool:
    """Whether a folder holds a sweep.json; a folder this user may not enter (a root-owned lost+found) holds none."""
    try:
        return (folder / PLAN).is_file()
    except OSError:
        return False


def study_status(study_dir: Path) -> list[str]:
    """Lines that say where a study folder (one with a sweep.json) stands, for `bioswim status`."""
    plan = read_plan(Path(study_dir))
    names = plan["runs"]
    runs = Path(study_dir) / "runs"
    loaded = {name: loaded_result(runs / name) for name in names}
    results = {name: result for name, (result, _) in loaded.items()}
    corrupt = {name: problem for name, (_, problem) in loaded.items() if problem is not None}
    finished = {name: r for name, r in results.items() if r is not None and r["status"] == "ok"}
    failed = [name for name, r in results.items() if r is not None and r["status"] != "ok"]
    started = [n for n, r in results.items() if r is None and n not in corrupt and (runs / n / CONFIG).is_file()]
    holder = lock_holder(Path(study_dir))
    running = running_runs(runs, started, holder is not None)
    left = len(names) - len(finished) - len(failed) - len(running)
    state = f"running (pid {holder})" if holder is not None else "not running"
    lines = [
        f"{plan.get('study', '?')} (profile {plan.get('profile', '?')}), {state}: {counted(len(names), 'run')}: "
        f"{len(finished)} finished, {len(failed)} failed, {len(running)} running, {left} left"
    ]
    progress = {name: run_progress(runs / name) for name in started}
    for name in started:
        doing = "running" if name in running else "stopped (a rerun resumes it)"
        lines.append(f"  {doing}: {name}{progress[name].text}")
    lines += [f"  failed: {name}: {results[name].get('error', '')}" for name in failed]
    lines += [f"  corrupt: {name}: {problem} (left: a rerun runs it again)" for name, problem in corrupt.items()]
    known = {name: r["wall_s"] for name, r in finished.items() if isinstance(r.get("wall_s"), int | float)}
    known |= {name: p.total_s for name, p in progress.items() if p.total_s is not None}
    pending = {name: progress[name].done if name in progress else 0.0 for name, r in results.items() if r is None}
    lines.append(time_left(known, pending, workers_of(plan)))
    return lines


def running_runs(runs: Path, started: list[str], locked: bool) -> list[str]:
    """The started runs that run now: those whose `.running` names a live process (on another host: if locked).

    Where no started run has a `.running` (bioswim before it wrote them), every started run of a locked study.
    """
    states = {name: running_state(runs / name) for name in started}
    if all(state == "none" for state in states.values()):
        return started if locked else []
    return [name for name, state in states.items() if state == "live" or (state == "elsewhere" and locked)]


class Progress(NamedTuple):
    """A started run's share done, its whole wall-clock at that pace (None: no checkpoint), and a line's tail."""

    done: float
    total_s: float | None
    text: str


def run_progress(run_dir: Path) -> Progress:
    """A started run's share done (0 without a checkpoint), its pace, and its checkpoint's env steps of its budget.

    The pace is the checkpoint's own wall-clock (its earlier attempts' seconds included) over its share done.
    """
    if not (run_dir / checkpoint.FOLDER / checkpoint.MANIFEST).is_file():
        return Progress(0.0, None, "")
    try:
        steps, seconds = checkpoint.env_steps(run_dir), checkpoint.wall_seconds(run_dir)
    except (OSError, ValueError, KeyError, TypeError, AttributeError):
        return Progress(0.0, None, ": its checkpoint's manifest cannot be read")
    try:
        budget = int(yaml.safe_load((run_dir / CONFIG).read_text())["algo"]["total_steps"])
    except (OSError, ValueError, KeyError, TypeError, yaml.YAMLError):
        budget = 0
    if budget <= 0:
        return Progress(0.0, None, f": checkpoint at {steps:,} env steps")
    done = min(max(steps / budget, 0.0), 1.0)
    shown = f": checkpoint at {steps:,} of {budget:,} env steps ({done:.0%})"
    if done <= 0 or seconds <= 0:
        return Progress(done, None, shown)
    rest = f", about {as_duration(seconds * (1 - done) / done)} more at its pace"
    return Progress(done, seconds / done, shown + rest)


def swept_values(run_name: str) -> frozenset[str]:
    """A run folder's name as its `key=value` parts, the seed left out (`algo=sac,seed=0` → {'algo=sac'})."""
    return frozenset(part for part in name_parts(run_name) if not part.startswith("seed="))


def like_runs_seconds(name: str, known: dict[str, float], parts: dict[str, frozenset[str]] | None = None) -> float:
    """The mean wall-clock of the known runs that share the most swept values with this one.

    `parts` holds the known runs' swept values where the caller has them already (one parse per run).
    """
    parts = parts if parts is not None else {other: swept_values(other) for other in known}
    values = swept_values(name)
    shared = {other: len(values & parts[other]) for other in known}
    most = max(shared.values())
    alike = [known[other] for other, count in shared.items() if count == most]
    return sum(alike) / len(alike)


def workers_of(plan: dict) -> int:
    """The worker processes of the sweep's command: its n_jobs=N (joblib's −1 every core), joblib's default, or 1."""
    command = plan.get("command")
    words = [str(word) for word in command] if isinstance(command, list) else []
    key = "hydra.launcher.n_jobs="
    asked = [word.removeprefix(key) for word in words if word.startswith(key)]
    cores = os.cpu_count() or 1
    try:
        n_jobs = int(asked[-1]) if asked else (-1 if "hydra/launcher=joblib" in words else 1)
    except ValueError:
        return 1
    return max(1, n_jobs if n_jobs > 0 else cores + 1 + n_jobs)


def time_left(known: dict[str, float], pending: dict[str, float], workers: int = 1) -> str:
    """The time left one run at a time: each run left (its share done) at the mean of the known runs most like it.

    `known` holds the finished runs' wall-clock and the running runs' at their pace; with several workers, the
    time with that many runs at once too (the runs' wall-clock was measured side by side, so it is divided).
    """
    if not pending:
        return "  nothing left to run"
    if not known:
        return "  no run has finished yet: no estimate of the time left"
    parts = {other: swept_values(other) for other in known}
    each = [like_runs_seconds(name, known, parts) * (1.0 - done) for name, done in pending.items()]
    seconds, runs = sum(each), sum(1.0 - done for done in pending.values())
    side_by_side = max(seconds / min(workers, len(each)), max(each))  # no sooner than its longest run left
    together = f" (about {as_duration(side_by_side)} at its {workers} workers)" if workers > 1 else ""
    like = set(parts.values())
    unlike = sum(1 for name in pending if swept_values(name) not in like)
    guessed = (
        f"; {unlike} of the runs left share their swept values with no such run, so their time is a guess from"
        " unlike runs" if unlike else ""
    )  # fmt: skip
    return (
        f"  about {as_duration(seconds)} left, one run at a time{together}: {runs:.1f} runs, each at the mean "
        f"wall-clock of the runs (finished, or running at their pace) that share the most swept values with it{guessed}"
    )


def as_duration(seconds: float) -> str:
    """Seconds as a short duration: 0.04 s, 45 s, 12.5 min, 3.2 h."""
    if seconds < 10:
        return f"{seconds:.2g} s"
    if seconds < 120:
        return f"{seconds:.0f} s"
    return f"{seconds / 60:.1f} min" if seconds < 7200 else f"{seconds / 3600:.1f} h"
