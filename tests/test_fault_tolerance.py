"""Faults under parallel runs: a killed joblib worker, two runs of one study at once, a full disk."""

import errno
import importlib
import os
import re
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest

from bioswim.cli import main
from bioswim.lock import study_lock

SWEEP = [
    "study=fish_speed",
    "profile=smoke",
    "task.episode_s=100",
    "algo.frequency_hz=" + ",".join(f"{0.2 * i:.1f}" for i in range(1, 21)),
]


def children_of(pid: int) -> list[int]:
    """The pids of a process's children (from /proc)."""
    found = []
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                fields = (entry / "stat").read_text().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if int(fields[1]) == pid:
                found.append(int(entry.name))
    return found


def is_joblib_worker(pid: int) -> bool:
    """Whether a process is one of joblib's (loky's) workers, not its resource tracker."""
    try:
        command = Path(f"/proc/{pid}/cmdline").read_bytes().decode(errors="replace")
    except OSError:
        return False
    return "loky" in command and "resource_tracker" not in command


def test_a_killed_joblib_worker_loses_nothing_and_a_rerun_completes_the_same_study(tmp_path):
    assert main(["run", *SWEEP, f"hydra.sweep.dir={tmp_path / 'whole'}"]) == 0
    folder = tmp_path / "killed"
    command = [sys.executable, "-m", "bioswim.cli", "run", *SWEEP, "hydra/launcher=joblib", f"hydra.sweep.dir={folder}"]
    process = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 90
    while len(list(folder.glob("runs/*/result.json"))) < 5 and time.monotonic() < deadline:
        time.sleep(0.01)
    workers = [child for child in children_of(process.pid) if is_joblib_worker(child)]
    assert workers, "the joblib launcher should have started worker processes"
    os.kill(workers[-1], signal.SIGKILL)
    process.wait(timeout=120)
    assert main(["run", *SWEEP, "hydra/launcher=joblib", f"hydra.sweep.dir={folder}"]) == 0
    assert (folder / "summary.csv").read_bytes() == (tmp_path / "whole" / "summary.csv").read_bytes()
    assert len(list(folder.glob("runs/*/result.json"))) == 3 * 20  # no record lost or duplicated


def test_a_second_run_into_a_locked_study_folder_is_refused_clearly(tmp_path, capsys):
    folder = tmp_path / "study"
    with study_lock(folder):
        assert main(["run", "study=fish_speed", "profile=smoke", f"hydra.sweep.dir={folder}"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("bioswim: error:") and "in use by another bioswim run" in err
    assert not (folder / "summary.csv").exists()
    assert main(["run", "study=fish_speed", "profile=smoke", f"hydra.sweep.dir={folder}"]) == 0  # lock released


def test_two_runs_at_once_one_refused_the_records_intact(tmp_path):
    folder = tmp_path / "study"
    command = [sys.executable, "-m", "bioswim.cli", "run", *SWEEP, f"hydra.sweep.dir={folder}"]
    first = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 60
    while not list(folder.glob("runs/*/result.json")) and time.monotonic() < deadline:
        time.sleep(0.01)
    os.kill(first.pid, signal.SIGSTOP)  # mid-sweep, holding the lock, however slowly the second one starts
    try:
        second = subprocess.run(command, capture_output=True, text=True, timeout=120)
    finally:
        os.kill(first.pid, signal.SIGCONT)
    assert first.wait(timeout=180) == 0
    assert second.returncode == 2 and "in use by another bioswim run" in second.stderr
    assert main(["report", str(folder)]) == 0  # every record readable, the study complete


FULL_DISK_PLACES = {  # where a write meets the full disk: bioswim's records of a run, Hydra's record of a job
    "run records": "bioswim.run.write_series",
    "hydra record": "hydra_plugins.bioswim_plugins.launcher._save_config",
}


def one_error_line(err: str) -> str:
    """Stderr's one `bioswim: error:` line (asserting it is the only line, and no traceback)."""
    progress = re.compile(r"bioswim: \d+ of \d+ runs? done")
    lines = [line for line in err.splitlines() if line.strip() and not progress.fullmatch(line)]
    assert "Traceback" not in err and len(lines) == 1 and lines[0].startswith("bioswim: error: "), err[-2000:]
    return lines[0]


@pytest.mark.parametrize("n_jobs", [1, 2])
@pytest.mark.parametrize("place", sorted(FULL_DISK_PLACES))
def test_a_full_disk_stops_the_study_in_one_line_and_a_rerun_resumes(tmp_path, monkeypatch, capsys, place, n_jobs):
    """Issue 23: a full disk escaped as a 41-52-line traceback, and every run after it failed alike."""
    sweep = ["study=fish_speed", "profile=smoke", f"hydra.launcher.n_jobs={n_jobs}"]
    assert main(["run", *sweep, f"hydra.sweep.dir={tmp_path / 'whole'}"]) == 0
    module, name = FULL_DISK_PLACES[place].rsplit(".", 1)
    real = getattr(importlib.import_module(module), name)

    def full_disk(*args):
        if "frequency_hz=1.4" in str(args):
            raise OSError(errno.ENOSPC, "No space left on device", next(str(a) for a in args if isinstance(a, Path)))
        return real(*args)

    monkeypatch.setattr(FULL_DISK_PLACES[place], full_disk)  # the forked workers inherit it
    folder = tmp_path / "study"
    capsys.readouterr()
    assert main(["run", *sweep, f"hydra.sweep.dir={folder}"]) == 1
    line = one_error_line(capsys.readouterr().err)
    finished = sorted(path.parent.name for path in folder.glob("runs/*/result.json"))
    assert f"no space left on device (writing {tmp_path}" in line
    assert f": {len(finished)} of 9 runs finished and are kept (their summary is written)" in line
    assert finished and not any("frequency_hz=1.4" in name for name in finished)  # the full disk wrote no record
    summary = pd.read_csv(folder / "summary.csv")  # what finished, aggregated; the rest missing
    assert sorted(summary["run"][summary["status"] == "ok"]) == finished
    monkeypatch.undo()
    assert main(["run", *sweep, f"hydra.sweep.dir={folder}"]) == 0
    assert (folder / "summary.csv").read_bytes() == (tmp_path / "whole" / "summary.csv").read_bytes()


@pytest.fixture
def small_disk(tmp_path):
    """A 100 KiB file system (tmpfs) at tmp_path/disk, grown by calling the fixture's value; skipped without root."""
    disk = tmp_path / "disk"
    disk.mkdir()
    if os.geteuid() != 0 or subprocess.run(["mount", "-t", "tmpfs", "-o", "size=100k", "tmpfs", str(disk)],
                                           capture_output=True).returncode != 0:  # fmt: skip
        pytest.skip("mounting a small tmpfs needs root (CAP_SYS_ADMIN)")
    try:
        yield lambda size: subprocess.run(["mount", "-o", f"remount,size={size}", str(disk)], check=True)
    finally:
        subprocess.run(["umount", str(disk)], check=False)


def test_a_really_full_disk_is_one_line_and_freeing_space_resumes_the_study(tmp_path, small_disk, capsys):
    folder = tmp_path / "disk" / "study"
    sweep = ["run", "study=fish_speed", "profile=smoke", f"hydra.sweep.dir={folder}"]
    assert main(sweep) == 1
    line = one_error_line(capsys.readouterr().err)
    assert "no space left on device (writing" in line and "rerun the same command to resume" in line
    assert not list(folder.rglob("*.tmp"))  # no half-written temporary left behind
    small_disk("8m")
    assert main(sweep) == 0
    assert main(["run", *sweep[1:3], f"hydra.sweep.dir={tmp_path / 'whole'}"]) == 0
    assert (folder / "summary.csv").read_bytes() == (tmp_path / "whole" / "summary.csv").read_bytes()


def test_provenance_is_recorded_in_the_study_folder(tmp_path):
    import json

    folder = tmp_path / "study"
    assert main(["run", "study=fish_speed", "profile=smoke", f"hydra.sweep.dir={folder}"]) == 0
    record = json.loads((folder / "provenance.json").read_text())
    keys = {"bioswim", "git_commit", "python", "numpy", "torch", "mujoco", "stable-baselines3", "gymnasium",
            "hydra-core", "cpu_count", "started", "ended", "command"}  # fmt: skip
    assert keys <= set(record)
    assert record["started"] <= record["ended"]
    assert "## Provenance" in (folder / "report.md").read_text()


def test_forked_local_workers_give_the_sequential_summary_and_a_failure_stays_a_result(tmp_path, monkeypatch, capsys):
    common = ["study=fish_speed", "profile=smoke", "algo.frequency_hz=0.5,1.0,2.0,4.0"]
    assert main(["run", *common, f"hydra.sweep.dir={tmp_path / 'sequential'}"]) == 0
    assert main(["run", *common, "hydra.launcher.n_jobs=2", f"hydra.sweep.dir={tmp_path / 'forked'}"]) == 0
    expected = (tmp_path / "sequential" / "summary.csv").read_bytes()
    assert (tmp_path / "forked" / "summary.csv").read_bytes() == expected
    import bioswim.algos.open_loop as waveform

    real = waveform.Waveform.execute

    def fails_at_2_hz(self, task, seed, run_dir):
        if self.frequency_hz == 2.0:
            raise RuntimeError("boom at 2 Hz")
        return real(self, task, seed, run_dir)

    monkeypatch.setattr(waveform.Waveform, "execute", fails_at_2_hz)  # inherited by the forked workers
    folder = tmp_path / "failing"
    assert main(["run", *common, "hydra.launcher.n_jobs=2", f"hydra.sweep.dir={folder}"]) == 1
    shown = [line for line in capsys.readouterr().out.splitlines() if line.startswith("  failed: ")]
    assert len(shown) == 3 and all("RuntimeError: boom at 2 Hz" in line and "error.log)" in line for line in shown)
    failed = [p for p in folder.glob("runs/*/result.json") if "boom at 2 Hz" in p.read_text()]
    assert len(failed) == 3 and len(list(folder.glob("runs/*/result.json"))) == 12  # 3 waves × 4 frequencies


@pytest.mark.parametrize("linked", ["run", "runs"])
def test_a_run_folder_that_is_a_link_is_refused_and_its_target_kept(tmp_path, linked):
    """D2 of issue 23: emptying a linked run folder for a rerun would delete the link's target; refused, exit 2."""
    study = tmp_path / "study"
    command = [sys.executable, "-m", "bioswim.cli", "run", "study=hexapod_depth", "profile=smoke"]
    command.append(f"hydra.sweep.dir={study}")
    done = subprocess.run(command, cwd=tmp_path, capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr[-2000:]
    run = next((study / "runs").iterdir())
    victim = tmp_path / "victim"
    victim.mkdir()
    (victim / "precious.txt").write_text("keep me")
    if linked == "run":
        shutil.rmtree(run)
        run.symlink_to(victim, target_is_directory=True)  # an unfinished run whose folder is a link
    else:
        shutil.rmtree(study / "runs")
        (study / "runs").symlink_to(victim, target_is_directory=True)
    again = subprocess.run(command, cwd=tmp_path, capture_output=True, text=True, timeout=120)
    lines = [line for line in again.stderr.splitlines() if line.strip()]
    assert again.returncode == 2 and len(lines) == 1 and "symbolic link" in lines[0], again.stderr[-2000:]
    assert "Traceback" not in again.stderr
    assert sorted(p.name for p in victim.iterdir()) == ["precious.txt"]


KILLED_SWEEPS = {
    "forked": ["task.episode_s=100", "hydra.launcher.n_jobs=2", "algo.frequency_hz=range(0.2,6.1,0.2)"],
    # one chunk per worker of 1-s runs: a worker that outlived its parent would go on for seconds
    "joblib": ["task.episode_s=3600", "hydra/launcher=joblib", "hydra.launcher.n_jobs=2",
               "hydra.launcher.chunks_per_worker=1", "algo.frequency_hz=range(0.5,3.5,0.5)"],
}  # fmt: skip


@pytest.mark.parametrize("launcher", sorted(KILLED_SWEEPS))
def test_a_killed_parent_takes_its_workers_with_it_and_frees_the_study(tmp_path, launcher):
    """D1 of issue 23: workers outlived a SIGKILLed parent and held the study lock (forked) or ran on (loky)."""
    sweep = ["study=fish_speed", "profile=smoke", *KILLED_SWEEPS[launcher]]
    command = [sys.executable, "-m", "bioswim.cli", "run", *sweep, f"hydra.sweep.dir={tmp_path}"]
    process = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 60
    while len(list(tmp_path.glob("runs/*/result.json"))) < 2 and time.monotonic() < deadline:
        time.sleep(0.01)
    workers = children_of(process.pid)
    assert len(workers) >= 2  # the workers (and the pool's helpers) are running
    os.kill(process.pid, signal.SIGKILL)
    process.wait()
    deadline = time.monotonic() + 3
    while any(alive(pid) for pid in workers) and time.monotonic() < deadline:
        time.sleep(0.05)
    assert [pid for pid in workers if alive(pid)] == []  # no worker left behind
    rerun = subprocess.run(command, capture_output=True, text=True, timeout=120)
    assert rerun.returncode == 0, rerun.stderr[-2000:]
    runs = {"forked": 90, "joblib": 18}[launcher]
    assert len(list(tmp_path.glob("runs/*/result.json"))) == runs


def alive(pid: int) -> bool:
    """Whether pid is a live process (not a zombie)."""
    try:
        return (Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]) != "Z"
    except OSError:
        return False
