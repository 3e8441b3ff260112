"""SIGKILL at random moments, then the same command again (issue 23, item 4): nothing lost, nothing left behind.

The paper-scale `fish_speed` (312 runs) with the default launcher and with `hydra.launcher.n_jobs=2`, and a
smoke learning study (`fish_ppo`, whose runs keep checkpoints), each killed (the parent alone: its workers
must follow) at 10 random moments of its run. No process of the killed run may be left, and the rerun must
end with a `summary.csv` byte-identical to an uninterrupted run's; for the learning study, whose runs resume
from a checkpoint and so cannot be bit-identical (README), with the same runs, all `ok`. Slow: `make test-slow`.
"""

from __future__ import annotations

import io
import os
import random
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest

KILLS = 10
CASES = {  # the study's arguments, and whether a resumed run gives the same bytes
    "fish_speed": (["study=fish_speed"], True),
    "fish_speed, n_jobs=2": (["study=fish_speed", "hydra.launcher.n_jobs=2"], True),
    "fish_ppo smoke": (["study=fish_ppo", "profile=smoke"], False),
}


def bioswim_run(args: list[str], folder: Path) -> subprocess.Popen:
    """`bioswim run ARGS hydra.sweep.dir=FOLDER` as a child process in its own session."""
    command = [sys.executable, "-m", "bioswim.cli", "run", *args, f"hydra.sweep.dir={folder}"]
    return subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, start_new_session=True)


def session_processes(session: int) -> list[int]:
    """The live processes of a session (the killed run's and anything it started), from /proc."""
    found = []
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            fields = (entry / "stat").read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[4]) == session and fields[0] != "Z":
            found.append(int(entry.name))
    return found


def finished_run(args: list[str], folder: Path) -> None:
    """Run to the end; fail with its stderr otherwise."""
    process = bioswim_run(args, folder)
    _, err = process.communicate(timeout=1800)
    assert process.returncode in (0, 1), err.decode()[-2000:]


@pytest.mark.slow
@pytest.mark.parametrize("case", CASES)
def test_killed_at_random_moments_a_rerun_ends_with_the_same_summary(tmp_path, case):
    args, identical = CASES[case]
    started = time.monotonic()
    finished_run(args, tmp_path / "whole")
    whole_s = time.monotonic() - started
    expected = (tmp_path / "whole" / "summary.csv").read_bytes()
    moments = random.Random(case).sample(range(5, 95), KILLS)  # percent of an uninterrupted run's time
    for kill, percent in enumerate(moments):
        folder = tmp_path / f"killed{kill}"
        process = bioswim_run(args, folder)
        time.sleep(whole_s * percent / 100)
        if process.poll() is None:
            os.kill(process.pid, signal.SIGKILL)
        process.wait()
        deadline = time.monotonic() + 10
        while session_processes(process.pid) and time.monotonic() < deadline:
            time.sleep(0.05)
        assert session_processes(process.pid) == [], f"kill at {percent}%: processes left behind"
        finished_run(args, folder)
        summary = (folder / "summary.csv").read_bytes()
        if identical:
            assert summary == expected, f"kill at {percent}%: another summary"
        else:
            assert runs_and_statuses(summary) == runs_and_statuses(expected), f"kill at {percent}%"


def runs_and_statuses(summary_csv: bytes) -> list[tuple[str, str]]:
    """Each summary row's run and status."""
    frame = pd.read_csv(io.BytesIO(summary_csv))
    return sorted(zip(frame["run"], frame["status"], strict=True))
