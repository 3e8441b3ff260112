"""Faults under parallel runs: a killed joblib worker, two runs of one study at once, a full disk."""

import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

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


def test_a_full_disk_fails_the_run_cleanly_and_keeps_earlier_records(tmp_path, monkeypatch):
    folder = tmp_path / "study"
    assert main(["run", "study=fish_speed", "profile=smoke", f"hydra.sweep.dir={folder}"]) == 0
    before = {p: p.read_bytes() for p in folder.glob("runs/*/result.json")}
    import bioswim.records as records

    real = records.write_series

    def full_disk(path, columns):
        if "frequency_hz=1.4" in str(path.parent):
            raise OSError(28, "No space left on device")
        real(path, columns)

    monkeypatch.setattr("bioswim.run.write_series", full_disk)
    replacing = ["run", "study=fish_speed", "profile=smoke", "task.episode_s=9", f"hydra.sweep.dir={folder}", "--force"]
    assert main(replacing) == 1
    failed = [p for p in folder.glob("runs/*/result.json") if '"failed"' in p.read_text()]
    assert failed and all("No space left on device" in p.read_text() for p in failed)
    assert set(before) == set(folder.glob("runs/*/result.json"))  # nothing lost, nothing half-written
    for path in before:
        assert path.read_text().startswith("{")  # each record whole JSON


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


def test_a_killed_parent_takes_its_forked_workers_with_it_and_frees_the_study(tmp_path):
    """D1 of issue 23: workers outlived a SIGKILLed parent and held the study lock for good."""
    sweep = ["study=fish_speed", "profile=smoke", "task.episode_s=100", "hydra.launcher.n_jobs=2"]
    sweep.append("algo.frequency_hz=" + ",".join(f"{0.2 * i:.1f}" for i in range(1, 31)))
    command = [sys.executable, "-m", "bioswim.cli", "run", *sweep, f"hydra.sweep.dir={tmp_path}"]
    process = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 60
    while len(list(tmp_path.glob("runs/*/result.json"))) < 10 and time.monotonic() < deadline:
        time.sleep(0.01)
    workers = children_of(process.pid)
    assert len(workers) >= 2  # the forked workers (and the pool's helpers) are running
    os.kill(process.pid, signal.SIGKILL)
    process.wait()
    deadline = time.monotonic() + 10
    while any(alive(pid) for pid in workers) and time.monotonic() < deadline:
        time.sleep(0.05)
    assert [pid for pid in workers if alive(pid)] == []  # no worker left behind
    rerun = subprocess.run(command, capture_output=True, text=True, timeout=120)
    assert rerun.returncode == 0, rerun.stderr[-2000:]
    assert len(list(tmp_path.glob("runs/*/result.json"))) == 90


def alive(pid: int) -> bool:
    """Whether pid is a live process (not a zombie)."""
    try:
        return (Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]) != "Z"
    except OSError:
        return False
