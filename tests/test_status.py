"""`bioswim status`, `report` on a running study, and `run --dry-run` on a real smoke study folder."""

import json
import os
import shutil
import socket
import subprocess
from pathlib import Path

import pytest

from bioswim.cli import main
from bioswim.learn.checkpoint import FOLDER, MANIFEST
from bioswim.lock import lock_holder, study_lock
from bioswim.records import RUNNING, mark_running, running_state, write_result
from bioswim.status import as_duration, like_runs_seconds, run_progress, time_left, workers_of

STUDY = ["study=fish_speed", "profile=smoke"]


@pytest.fixture(scope="module")
def finished_study(tmp_path_factory):
    folder = tmp_path_factory.mktemp("status") / "study"
    assert main(["run", *STUDY, f"hydra.sweep.dir={folder}"]) == 0
    return folder


@pytest.fixture
def study(finished_study, tmp_path):
    folder = tmp_path / "study"
    shutil.copytree(finished_study, folder)
    return folder


def runs_of(folder):
    return sorted(path for path in (folder / "runs").iterdir())


def test_status_counts_finished_failed_running_and_left_runs(study, capsys):
    first, second, third, *_ = runs_of(study)
    (first / "result.json").unlink()  # started (it has its config), no result: running while the lock is held
    result = json.loads((second / "result.json").read_text())
    write_result(second, {**result, "status": "failed", "error": "ValueError: bad"})  # a failed run's record
    shutil.rmtree(third)  # never started: left
    (first / FOLDER).mkdir()
    (first / FOLDER / MANIFEST).write_text(json.dumps({"env_steps": 10}))
    with study_lock(study):
        assert lock_holder(study) == str(os.getpid())
        assert main(["status", str(study)]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[0].endswith(f"running (pid {os.getpid()}): 9 runs: 6 finished, 1 failed, 1 running, 1 left")
    assert f"  running: {first.name}: checkpoint at 10 env steps" in lines
    assert f"  failed: {second.name}: ValueError: bad" in lines
    assert "left, one run at a time: 2.0 runs, each at the mean wall-clock" in lines[-1]  # one left, one running
    assert lock_holder(study) is None
    assert main(["status", str(study)]) == 0
    assert "not running" in capsys.readouterr().out.splitlines()[0]


def test_time_left_counts_each_run_at_the_runs_most_like_it():
    known = {"algo=ppo,seed=0,task=a": 10.0, "algo=sac,seed=0,task=a": 1000.0, "algo=sac,seed=0,task=b": 1200.0}
    pending = {"algo=ppo,seed=1,task=b": 0.0, "algo=sac,seed=1,task=a": 0.5, "algo=droq,seed=0,task=c": 0.0}
    assert like_runs_seconds("algo=ppo,seed=1,task=a", known) == 10.0  # both values shared: that run alone
    assert like_runs_seconds("algo=ppo,seed=1,task=b", known) == 605.0  # one value each: a tie, their mean
    assert like_runs_seconds("algo=droq,seed=0,task=c", known) == pytest.approx(2210.0 / 3)  # none alike: all
    assert time_left(known, pending).startswith(f"  about {as_duration(605.0 + 500.0 + 2210.0 / 3)} left")
    assert like_runs_seconds("algo=x,frequencies=[1,2],seed=0", {"algo=x,frequencies=[1,2],seed=1": 5.0}) == 5.0
    assert time_left(known, pending, 2).startswith(
        f"  about {as_duration(605.0 + 500.0 + 2210.0 / 3)} left, one run at a time "
        f"(about {as_duration((605.0 + 500.0 + 2210.0 / 3) / 2)} at its 2 workers)"
    )
    assert workers_of({"command": ["bioswim", "run", "hydra.launcher.n_jobs=4"]}) == 4
    assert workers_of({"command": ["hydra.launcher.n_jobs=x"]}) == workers_of({}) == 1
    assert workers_of({"command": None}) == workers_of({"command": 5}) == 1  # a hand-edited sweep.json
    cores = os.cpu_count()
    assert workers_of({"command": ["hydra/launcher=joblib"]}) == workers_of({"command": ["hydra.launcher.n_jobs=-1"]})
    assert workers_of({"command": ["hydra/launcher=joblib"]}) == cores
    one_left = time_left({"algo=a,seed=0": 1000.0}, {"algo=a,seed=1": 0.0, "algo=a,seed=2": 0.9}, 8)
    assert f"(about {as_duration(1000.0)} at its 8 workers)" in one_left  # no sooner than its longest run left
    assert time_left(known, {}) == "  nothing left to run"
    assert time_left(known, pending).endswith(  # the PPO run on task b and the DroQ run have no like run
        "; 2 of the runs left share their swept values with no such run, so their time is a guess from unlike runs"
    )
    assert "guess" not in time_left(known, {"algo=sac,seed=3,task=b": 0.0})
    assert "no estimate" in time_left({}, pending)


@pytest.mark.parametrize(
    ("manifest", "budget", "shown"),
    [
        ({"env_steps": 500, "wall_s": 100.0}, 1000, ": checkpoint at 500 of 1,000 env steps (50%), about 100 s more"),
        ({"env_steps": 5000, "wall_s": 100.0}, 1000, ": checkpoint at 5,000 of 1,000 env steps (100%), about 0 s"),
        ({"env_steps": 500, "wall_s": 100.0}, 0, ": checkpoint at 500 env steps"),
        ("{not json", 1000, ": its checkpoint's manifest cannot be read"),
        ({"wall_s": 1.0}, 1000, ": its checkpoint's manifest cannot be read"),
    ],
)
def test_a_run_progress_reads_its_checkpoint_pace_or_says_what_it_cannot(tmp_path, manifest, budget, shown):
    (tmp_path / FOLDER).mkdir()
    text = manifest if isinstance(manifest, str) else json.dumps(manifest)
    (tmp_path / FOLDER / MANIFEST).write_text(text)
    (tmp_path / "config.yaml").write_text(f"algo: {{total_steps: {budget}}}\n")
    progress = run_progress(tmp_path)
    assert progress.text.startswith(shown) and 0.0 <= progress.done <= 1.0
    if manifest == {"env_steps": 500, "wall_s": 100.0} and budget:
        assert progress.total_s == 200.0  # the checkpoint's own seconds (earlier attempts too) over its share


def test_status_of_a_folder_that_is_no_study_is_exit_2(tmp_path, capsys):
    assert main(["status", str(tmp_path)]) == 2
    assert "not a study folder" in capsys.readouterr().err


def test_status_of_a_folder_of_study_folders_gives_each_study_its_counts_and_time_left(study, capsys):
    outputs = study.parent
    (outputs / "notes").mkdir()  # a folder that is no study is left out
    shutil.copytree(study, outputs / "again")
    (outputs / "again" / "runs" / runs_of(study)[0].name / "result.json").unlink()
    assert main(["status", str(outputs)]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[0] == f"{outputs}: 2 study folders"
    assert lines[1].startswith("again/: fish_speed (profile smoke), not running: 9 runs: 8 finished")
    assert lines[2].startswith("  about ") and lines[4] == "  nothing left to run"
    (outputs / "again" / "sweep.json").write_text("{not json")
    assert main(["status", str(outputs)]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[1].startswith("again/: ") and "not a bioswim sweep record" in lines[1]
    assert lines[2].startswith("study/: fish_speed (profile smoke)")  # the other study still listed


def test_status_of_a_folder_that_cannot_be_listed_is_one_line(tmp_path, unlistable, capsys):
    unlistable(tmp_path)
    assert main(["status", str(tmp_path)]) == 2
    assert capsys.readouterr().err == f"bioswim: error: {tmp_path}: cannot be read (Permission denied)\n"


def test_report_on_a_running_study_writes_its_partial_report_apart(study, capsys):
    before = {path: path.read_bytes() for path in study.rglob("*") if path.is_file() and path.name != ".bioswim.lock"}
    (runs_of(study)[0] / "result.json").unlink()
    with study_lock(study):
        main(["report", str(study)])
    captured = capsys.readouterr()
    assert "is running" in captured.err
    assert captured.out.splitlines()[-1] == f"report: {study / 'partial' / 'report.md'}"  # where it went
    assert (study / "partial" / "report.md").is_file() and (study / "partial" / "summary.csv").is_file()
    for path, content in before.items():  # the study's own files are as they were
        if path.name != "result.json":
            assert path.read_bytes() == content, path


def test_dry_run_lists_each_run_and_what_would_happen_and_writes_nothing(study, tmp_path, capsys):
    shutil.rmtree(runs_of(study)[0])
    assert main(["run", *STUDY, f"hydra.sweep.dir={study}", "--dry-run"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[0] == f"fish_speed, profile smoke: 9 runs into {study}"
    assert sum(line.endswith(": finished: skipped") for line in lines) == 8
    assert sum(line.endswith(": runs") for line in lines) == 1
    fresh = tmp_path / "fresh"
    assert main(["run", *STUDY, f"hydra.sweep.dir={fresh}", "--dry-run"]) == 0
    assert not fresh.exists()


def test_status_lists_a_corrupt_record_as_left_for_a_rerun(study, capsys):
    first, *_ = runs_of(study)
    record = json.loads((first / "result.json").read_text())
    record["metrics"] = {name: 0.0 for name in record["metrics"]}  # hand-edited numbers
    (first / "result.json").write_text(json.dumps(record))
    assert main(["status", str(study)]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert "8 finished, 0 failed, 0 running, 1 left" in lines[0]
    assert any(line.startswith(f"  corrupt: {first.name}: result.json was edited") for line in lines)


def files_of(folder):
    return {path: path.read_bytes() for path in folder.rglob("*") if path.is_file()}


def report_lines(capsys, folder) -> tuple[int, list[str], str]:
    code = main(["report", str(folder)])
    captured = capsys.readouterr()
    return code, [line for line in captured.out.splitlines() if "HOLDS" in line or "FAILS" in line], captured.err


def test_report_on_a_read_only_folder_shows_the_claims_and_writes_nothing(study, capsys, monkeypatch):
    """Issue 23 (D12): a read-only study folder ended `report` in a traceback."""
    expected, claims, _ = report_lines(capsys, study)
    before = files_of(study)
    real = os.access

    def read_only_study(path, mode):
        return False if mode == os.W_OK and Path(path) == study else real(path, mode)

    monkeypatch.setattr(os, "access", read_only_study)
    code, shown, err = report_lines(capsys, study)
    assert (code, shown) == (expected, claims) and claims
    assert err.strip() == f"bioswim: {study} is read-only: its claims are shown here, nothing is written"
    assert files_of(study) == before


def test_report_on_a_read_only_mount_writes_nothing(study, tmp_path, capsys):
    mount = tmp_path / "read-only"
    mount.mkdir()
    if os.geteuid() != 0 or subprocess.run(["mount", "--bind", "-o", "ro", str(study), str(mount)],
                                           capture_output=True).returncode != 0:  # fmt: skip
        pytest.skip("a read-only bind mount needs root (CAP_SYS_ADMIN)")
    try:
        before = files_of(study)
        code, shown, err = report_lines(capsys, mount)
        assert code in (0, 1) and shown and "is read-only" in err and "Traceback" not in err
        assert files_of(study) == before
    finally:
        subprocess.run(["umount", str(mount)], check=False)


@pytest.mark.parametrize(("count", "text"), [(0, "0 runs"), (1, "1 run"), (2, "2 runs")])
def test_counts_read_in_plain_english(count, text):
    from bioswim.wording import counted

    assert counted(count, "run") == text


def test_a_run_marks_itself_running_and_leaves_no_mark_when_done(finished_study, tmp_path):
    assert not list(finished_study.glob("runs/*/.running"))  # every run removed its mark when it ended
    assert running_state(tmp_path) == "none"
    mark_running(tmp_path)
    assert running_state(tmp_path) == "live"
    (tmp_path / RUNNING).write_text(f"{os.getpid()} another-host\n")
    assert running_state(tmp_path) == "elsewhere"
    ended = subprocess.Popen(["true"])
    ended.wait()
    (tmp_path / RUNNING).write_text(f"{ended.pid} {socket.gethostname()}\n")
    assert running_state(tmp_path) == "dead"
    (tmp_path / RUNNING).write_text("not a pid\n")
    assert running_state(tmp_path) == "none"


def test_status_tells_a_running_run_from_one_a_stopped_sweep_left(study, capsys):
    first, second, *_ = runs_of(study)
    for run in (first, second):
        (run / "result.json").unlink()  # both started, neither finished
    mark_running(first)  # this process runs it
    ended = subprocess.Popen(["true"])
    ended.wait()
    (second / RUNNING).write_text(f"{ended.pid} {socket.gethostname()}\n")  # its process was killed
    with study_lock(study):
        assert main(["status", str(study)]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert "7 finished, 0 failed, 1 running, 1 left" in lines[0]
    assert f"  running: {first.name}" in lines and f"  stopped (a rerun resumes it): {second.name}" in lines
