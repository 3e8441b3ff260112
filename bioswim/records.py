"""Run records on disk: written atomically (a temporary file renamed), read back for resume and reports."""

from __future__ import annotations

import hashlib
import json
import math
import os
import sys
import tempfile
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from bioswim.provenance import code_version

RESULT = "result.json"
CONFIG = "config.yaml"
COMMAND = "command.txt"
PLAN = "sweep.json"  # study folder: the plan of the last sweep (profile, command, the runs expected)
STUDY_COPY = "study.yaml"  # study folder: the study file as it was run
STATUSES = ("ok", "failed", "diverged")
UMASK = os.umask(0o022)
os.umask(UMASK)


def write_atomic(path: Path, text: str) -> None:
    """Write text to path so that readers see either the old file or the whole new one, never a part."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        os.fchmod(fd, 0o666 & ~UMASK)  # as open() would create it (mkstemp makes 0600)
        with os.fdopen(fd, "w") as handle:
            handle.write(text)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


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


def write_result(run_dir: Path, result: dict[str, Any]) -> None:
    """Write a run's result.json (the last record a run writes: its presence means the run ended)."""
    write_atomic(run_dir / RESULT, json.dumps(json_safe(result), indent=1, sort_keys=True) + "\n")


def read_result(run_dir: Path) -> dict[str, Any] | None:
    """A run's result, or None when it has none or it cannot be read."""
    try:
        result = json.loads((run_dir / RESULT).read_text())
    except (OSError, ValueError):
        return None
    return result if isinstance(result, dict) and result.get("status") in STATUSES else None


def finished_config_hash(run_dir: Path) -> str | None:
    """The config hash a run ended `ok` with (a rerun with that config may skip it), or None."""
    result = read_result(run_dir)
    return result.get("config_hash") if result is not None and result["status"] == "ok" else None


def flat_items(config: dict[str, Any], prefix: str = "") -> dict[str, Any]:
    """A nested config as {dotted.key: value}."""
    items: dict[str, Any] = {}
    for key, value in config.items():
        name = f"{prefix}{key}"
        if isinstance(value, dict):
            items.update(flat_items(value, f"{name}."))
        else:
            items[name] = value
    return items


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
    """Write equal-length columns as CSV: numbers at full precision, anything else (a waveform's name) as text."""
    names = list(columns)
    if not names:
        write_atomic(path, "")
        return
    cells = [format_column(np.asarray(columns[n])) for n in names]
    lines = [",".join(names)]
    lines.extend(",".join(row) for row in zip(*cells, strict=True))
    write_atomic(path, "\n".join(lines) + "\n")


def format_column(values: np.ndarray) -> list[str]:
    """One CSV column: numbers as repr of their float (round-trips exactly), anything else as text."""
    if values.dtype.kind in "iuf":
        return list(map(repr, values.astype(float).tolist()))
    return list(map(str, values.tolist()))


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
