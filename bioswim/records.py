"""Run records on disk: written atomically (a temporary file renamed), read back for resume and reports."""

from __future__ import annotations

import hashlib
import json
import math
import os
import re
import socket
import sys
import tempfile
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from bioswim.config import flat_items
from bioswim.errors import ConfigError
from bioswim.provenance import code_version

RESULT = "result.json"
CONFIG = "config.yaml"
COMMAND = "command.txt"
RUNNING = ".running"  # run folder: the pid and host of the process running it, there while it runs
PLAN = "sweep.json"  # study folder: the plan of the last sweep (profile, command, the runs expected)
STUDY_COPY = "study.yaml"  # study folder: the study file as it was run
STATUSES = ("ok", "failed", "diverged")
UMASK = os.umask(0o022)
os.umask(UMASK)


def write_atomic(path: Path, text: str | bytes) -> None:
    """Write text (or bytes) to path so that readers see either the old file or the whole new one, never a part."""
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    except OSError as error:
        raise naming(error, path) from error
    try:
        os.fchmod(fd, 0o666 & ~UMASK)  # as open() would create it (mkstemp makes 0600)
        with os.fdopen(fd, "wb" if isinstance(text, bytes) else "w") as handle:
            handle.write(text)
        os.replace(tmp, path)
    except OSError as error:
        Path(tmp).unlink(missing_ok=True)
        raise naming(error, path) from error
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def naming(error: OSError, path: Path) -> OSError:
    """The error as one that names the file meant (a temporary file's failed write names none, or itself)."""
    return error if error.errno is None else type(error)(error.errno, error.strerror, str(path))


def config_hash(config: dict[str, Any]) -> str:
    """A short digest of a resolved run config: equal configs, equal hashes."""
    canonical = json.dumps(config, sort_keys=True, separators=(",", ":"), default=str)
    return hashlib.sha256(canonical.encode()).hexdigest()[:16]


def json_safe(value: Any) -> Any:
    """Metrics as JSON: numpy scalars as Python numbers, non-finite floats as null."""
    if isinstance(value, dict):
        return {k: json_safe(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [json_safe(v) for v in value]
    if isinstance(value, np.generic):
        value = value.item()
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


PLAN_FIELDS = {"study": str, "profile": str, "runs": list, "keys": list}  # what a sweep.json must hold


def read_plan(study_dir: Path) -> dict[str, Any]:
    """The study folder's sweep.json, checked to be a sweep record (a ConfigError naming what is wrong)."""
    path = study_dir / PLAN
    try:
        plan = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError) as exc:
        raise ConfigError(f"{path}: not a bioswim sweep record: {str(exc).splitlines()[0]}") from None
    if not isinstance(plan, dict):
        raise ConfigError(f"{path}: not a bioswim sweep record (a JSON object of {', '.join(PLAN_FIELDS)})")
    for field, kind in PLAN_FIELDS.items():
        if not isinstance(plan.get(field), kind):
            raise ConfigError(f"{path}: not a bioswim sweep record: {field} must be a {kind.__name__}")
    if not all(isinstance(name, str) for name in plan["runs"]):
        raise ConfigError(f"{path}: not a bioswim sweep record: runs must be run folder names")
    return plan


def write_result(run_dir: Path, result: dict[str, Any]) -> None:
    """Write a run's result.json (the last record a run writes: its presence means the run ended).

    It carries a digest of its config.yaml and a checksum of what it says, so that an edited record or an
    edited config is noticed (`result_problem`) and the run is run again.
    """
    record = json_safe(result)
    if (run_dir / CONFIG).is_file():
        record["config_file_digest"] = file_digest(run_dir / CONFIG)
    record["checksum"] = record_checksum(record)
    write_atomic(run_dir / RESULT, json.dumps(record, indent=1, sort_keys=True) + "\n")


def name_parts(run_name: str) -> list[str]:
    """A run folder's name as its `key=value` parts (a value's own commas kept: `f=[1,2],seed=0`)."""
    return [part for part in re.split(r",(?=[^,=]+=)", run_name) if "=" in part]


def bytes_digest(data: bytes) -> str:
    """A short digest of some bytes (a file's, before or after they are written)."""
    return hashlib.sha256(data).hexdigest()[:16]


def file_digest(path: Path) -> str:
    """A short digest of a file's bytes."""
    return bytes_digest(path.read_bytes())


def record_checksum(record: dict[str, Any]) -> str:
    """A short digest of everything a result says but its checksum."""
    said = {key: value for key, value in record.items() if key != "checksum"}
    return hashlib.sha256(json.dumps(said, sort_keys=True, default=str).encode()).hexdigest()[:16]


def loaded_result(run_dir: Path) -> tuple[dict[str, Any] | None, str | None]:
    """A run's result and, where it cannot be trusted, why (one line); (None, None) when it has none."""
    path = run_dir / RESULT
    if not path.exists():
        return None, None
    try:
        result = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError) as exc:
        return None, f"result.json cannot be read: {str(exc).splitlines()[0]}"
    if not isinstance(result, dict) or result.get("status") not in STATUSES:
        return None, f"result.json is not a run record (its status is none of {', '.join(STATUSES)})"
    if not isinstance(result.get("metrics", {}), dict) or not isinstance(result.get("params", {}), dict):
        return None, "result.json's metrics or params are not a mapping"
    if "checksum" in result and result["checksum"] != record_checksum(result):
        return None, "result.json was edited: its checksum does not match what it says"
    digest = result.get("config_file_digest")
    if digest is not None and (not (run_dir / CONFIG).is_file() or file_digest(run_dir / CONFIG) != digest):
        return None, "config.yaml was edited or removed after the run: it is not the config the run ran"
    return result, None


def read_result(run_dir: Path) -> dict[str, Any] | None:
    """A run's result, or None when it has none or it cannot be trusted (a rerun then runs it again)."""
    return loaded_result(run_dir)[0]


def finished_config_hash(run_dir: Path) -> str | None:
    """The config hash a run ended `ok` with (a rerun with that config may skip it), or None."""
    result = read_result(run_dir)
    return result.get("config_hash") if result is not None and result["status"] == "ok" else None


def runs_replaced(study_dir: Path, run_names: list[str], configs: list[dict]) -> dict[str, list[str]]:
    """Finished runs whose planned config differs from the one they finished with: run → the keys that differ."""
    replaced = {}
    for name, config in zip(run_names, configs, strict=True):
        finished = finished_config_hash(study_dir / "runs" / name)
        if finished is None or finished == config_hash(config):
            continue
        path = study_dir / "runs" / name / CONFIG
        old = flat_items(yaml.safe_load(path.read_text())) if path.is_file() else {}
        new = flat_items(config)
        replaced[name] = sorted(key for key in old.keys() | new.keys() if old.get(key) != new.get(key))
    return replaced


def linked_run_folder(study_dir: Path, run_names: list[str]) -> Path | None:
    """The first of `runs/` and its run folders that is a symbolic link (bioswim never deletes through one)."""
    runs = study_dir / "runs"
    if runs.is_symlink():
        return runs
    return next((runs / name for name in run_names if (runs / name).is_symlink()), None)


def write_series(path: Path, columns: dict[str, Any]) -> None:
    """Write equal-length columns as CSV with pandas: floats at full precision, integers as integers, text quoted.

    Floats are written as float64, so a float32 column's values read back exactly; text holding a comma or a
    quote is quoted (the csv module's minimal quoting).
    """
    import pandas as pd  # here, not at the top: the records layer is imported by every run before it needs pandas

    if not columns:
        write_atomic(path, "")
        return
    frame = pd.DataFrame({name: as_column(values) for name, values in columns.items()})
    write_atomic(path, frame.to_csv(index=False, lineterminator="\n"))


def as_column(values: Any) -> np.ndarray:
    """One column's values: floats widened to float64 (exact in CSV), integers, booleans and text as they are."""
    array = np.asarray(values)
    return array.astype(np.float64) if array.dtype.kind == "f" else array


def settle_stale_runs(study_dir: Path, run_names: list[str], rerun_stale: bool) -> None:
    """Say which finished runs another commit made; with rerun_stale, clear their result so that they run again."""
    current = code_version()["git_commit"]
    stale = {}
    for name in run_names:
        result = read_result(study_dir / "runs" / name)
        if result is not None and result.get("git_commit") != current:
            stale[name] = result.get("git_commit") or "no commit recorded"
    if not stale:
        return
    commits = ", ".join(sorted(set(stale.values())))
    if rerun_stale:
        for name in stale:
            (study_dir / "runs" / name / RESULT).unlink()
        print(f"bioswim: running again {len(stale)} finished runs of another commit ({commits})", file=sys.stderr)
    else:
        print(
            f"bioswim: {len(stale)} finished runs come from another commit ({commits}); kept "
            "(--rerun-stale runs them again)",
            file=sys.stderr,
        )


def mark_running(run_dir: Path) -> None:
    """Write the run folder's `.running`: this process's pid and host, for `bioswim status` while the run runs."""
    write_atomic(run_dir / RUNNING, f"{os.getpid()} {socket.gethostname()}\n")


def running_state(run_dir: Path) -> str:
    """Whether a run folder's `.running` names a live process: 'live', 'dead', 'elsewhere' (another host) or 'none'."""
    try:
        pid_text, _, host = (run_dir / RUNNING).read_text().strip().partition(" ")
        pid = int(pid_text)
    except (OSError, ValueError):
        return "none"
    if host and host != socket.gethostname():
        return "elsewhere"
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return "dead"
    except PermissionError:  # it lives, under another user
        pass
    return "live"
