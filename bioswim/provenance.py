"""Where a study folder's results came from: bioswim's version and commit, the toolchain, the machine, when."""

from __future__ import annotations

import functools
import os
import platform
import subprocess
import sys
from datetime import UTC, datetime
from importlib import metadata
from pathlib import Path

import bioswim

PACKAGES = ("numpy", "torch", "mujoco", "stable-baselines3", "gymnasium", "hydra-core")
PROVENANCE = "provenance.json"  # study folder: versions, commit, machine, start and end of the last run


def package_version(name: str) -> str:
    """The installed version of a distribution, or 'not installed'."""
    try:
        return metadata.version(name)
    except metadata.PackageNotFoundError:
        return "not installed"


def git_commit(folder: Path) -> str:
    """The commit of the checkout bioswim runs from (with '+dirty' for uncommitted changes), or 'unknown'."""
    try:
        commit = subprocess.run(
            ["git", "-C", str(folder), "rev-parse", "HEAD"], capture_output=True, text=True, timeout=5, check=True
        ).stdout.strip()
        dirty = subprocess.run(
            ["git", "-C", str(folder), "status", "--porcelain", "--untracked-files=no"],
            capture_output=True,
            text=True,
            timeout=5,
            check=True,
        ).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return "unknown"
    return commit + ("+dirty" if dirty else "")


@functools.cache
def code_version() -> dict[str, str]:
    """The bioswim version and the commit it runs from (computed once per process: runs record it)."""
    return {"bioswim_version": bioswim.__version__, "git_commit": git_commit(Path(bioswim.__file__).resolve().parent)}


def now() -> str:
    """The current time, ISO 8601 in UTC."""
    return datetime.now(UTC).isoformat(timespec="seconds")


def provenance(command: list[str], started: str, ended: str | None = None) -> dict:
    """The record written beside a study's summary: versions, commit, CPUs, times and the command line."""
    return {
        "bioswim": bioswim.__version__,
        "git_commit": code_version()["git_commit"],
        "python": platform.python_version(),
        **{name: package_version(name) for name in PACKAGES},
        "platform": platform.platform(),
        "cpu_count": os.cpu_count(),
        "cpus_usable": len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count(),
        "started": started,
        "ended": ended,
        "command": command,
        "executable": sys.executable,
    }
