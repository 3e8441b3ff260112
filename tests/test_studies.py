"""Every study composes and runs at smoke scale through the CLI; the study-folder contracts hold."""

import json
import os
import shlex
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest

from bioswim.cli import main
from bioswim.papers import short_name
from bioswim.sweep.plan import plan_sweep
from bioswim.sweep.study_spec import list_studies, load_study

STUDIES = sorted(list_studies())
REQUIRED_CLAIM_KEYS = {
    "id",
    "kind",
    "text",
    "figure",
    "paper",
    "paper_value",
    "threshold",
    "tolerance",
    "statistic",
    "interval",
    "measured",
    "n_runs_planned",
    "n_runs_used",
    "verdict",
    "ok",
    "expected",
}


def run_cli(*args: str) -> int:
    return main(list(args))


STUDY_PROFILES = [(s, p) for s in STUDIES for p in ["full", *load_study(list_studies()[s]).profiles]]


@pytest.mark.parametrize(("study", "profile"), STUDY_PROFILES)
def test_every_study_composes_and_validates_in_every_profile_it_declares(study, profile):
    plan = plan_sweep([f"study={study}", f"profile={profile}"], [])
    assert plan.run_names
    assert len(set(plan.run_names)) == len(plan.run_names)
    assert f"profile.name={profile}" in plan.overrides or f"profile={profile}" in plan.overrides


def test_a_profile_only_the_study_defines_runs_with_the_full_profiles_settings_under_its_own_name():
    plan = plan_sweep(["study=hexapod_terrain", "profile=cluster"], [])  # no conf/profile/cluster.yaml
    assert {"profile=full", "profile.name=cluster"} <= set(plan.overrides)
    assert plan.profile == "cluster" and plan.sweep_dir.name == "hexapod_terrain-cluster"


def test_a_swept_groups_key_is_force_added_only_where_the_default_entry_lacks_it():
    # fish_droq sweeps task entries that all have amplitude_deg; beaver_pitch's default task lacks episode_steps
    droq = plan_sweep(["study=fish_droq", "profile=smoke"], [], validate=False)
    assert "task.amplitude_deg=30" in droq.overrides
    assert all("+" not in name for name in droq.run_names)  # run folders named by the keys as written
    beaver = plan_sweep(["study=beaver_pitch", "profile=smoke"], [], validate=False)
    assert "++task.episode_steps=20" in beaver.overrides


def test_mean_over_seeds_per_group_of_the_selected_rows():
    from bioswim.analysis.claims import mean_over_seeds

    rows = [("sim", 20, 0.2), ("sim", 20, 0.25), ("sim", 20, 0.3)]
    rows += [("robot", 20, 0.9), ("robot", 20, 0.91), ("robot", 30, 0.95)]
    frame = pd.DataFrame([{"status": "ok", "protocol": p, "amplitude_deg": a, "ratio": r} for p, a, r in rows])
    robot = mean_over_seeds(frame, "ratio", ">=", 0.85, by=["amplitude_deg"], where={"protocol": "robot"})
    assert robot.measured["amplitude_deg=20"]["estimate"] == pytest.approx(0.905)
    assert robot.measured["amplitude_deg=30"]["verdict"] == "inconclusive"  # one run
    assert "(protocol=robot)" in robot.expected
    assert mean_over_seeds(frame, "ratio", ">=", 0.85, where={"protocol": "sim"}).verdict == "fails"


def unlabelled_axes(fig) -> list[str]:
    """What a figure lacks: its title, and the axis labels its panels' places in the grid call for (colorbars aside)."""
    missing = [] if fig.get_suptitle() else ["no title"]
    for ax in fig.axes:
        if not ax.axison or ax.get_label() == "<colorbar>":
            continue
        spec = ax.get_subplotspec()
        if spec is not None and spec.is_first_col() and not ax.get_ylabel():
            missing.append(f"panel {ax.get_title()!r}: no y label")
        if spec is not None and spec.is_last_row() and not ax.get_xlabel():
            missing.append(f"panel {ax.get_title()!r}: no x label")
    return missing


@pytest.fixture
def drawn_figures(monkeypatch) -> dict[str, list[str]]:
    """Each figure file the plot functions save, by name: the labels its panels lack."""
    from bioswim.analysis import figure_files, plots, plots_compare, plots_learning

    drawn, real = {}, figure_files.save

    def recording(fig, path):
        real(fig, path)  # the title is drawn as the figure is saved
        drawn[path.name] = unlabelled_axes(fig)

    for module in (plots, plots_compare, plots_learning):
        monkeypatch.setattr(module, "save", recording)
    return drawn


@pytest.mark.parametrize("study", STUDIES)
def test_every_study_runs_at_smoke_scale(study, smoke_outputs, drawn_figures):
    folder = smoke_outputs / f"{study}-smoke"  # shared with the reproduce test: the runs of either are kept
    assert run_cli("run", f"study={study}", "profile=smoke", f"hydra.sweep.dir={folder}") == 0
    spec = load_study(list_studies()[study])
    summary = pd.read_csv(folder / "summary.csv")
    runs = json.loads((folder / "sweep.json").read_text())["runs"]
    assert sorted(summary["run"].unique()) == sorted(runs)
    if spec.summary_rows is None:
        assert len(summary) == len(runs)
    else:  # one row per point of each run's own batch
        assert len(summary) == sum(len(pd.read_csv(folder / "runs" / r / f"{spec.summary_rows}.csv")) for r in runs)
    assert (summary["status"] == "ok").all()
    assert {"seed", "status"} <= set(summary.columns)
    assert (summary["profile"] == "smoke").all()  # each table says the budget behind it, read apart too
    claims = json.loads((folder / "claims.json").read_text())
    values = json.loads((folder / "values.json").read_text())
    assert all(record["profile"] == "smoke" for record in claims + values)
    assert [c["id"] for c in claims] == [c.id for c in spec.claims]
    assert all(set(c) >= REQUIRED_CLAIM_KEYS and c["ok"] == (c["verdict"] == "holds") for c in claims)
    assert all(c["verdict"] in ("holds", "fails", "inconclusive") for c in claims)
    unread = [c["id"] for c in claims if str(c["measured"]).startswith("no finished run has")]
    assert unread == [], f"claims naming a column no run writes (a typo in the study file?): {unread}"
    for figure in spec.figures:
        assert (folder / "figures" / figure.file).stat().st_size > 0
        assert drawn_figures.get(figure.file) == [], f"{figure.file}: {drawn_figures.get(figure.file, 'not drawn')}"
        if any(key.startswith("paper") for key in figure.plot.kwargs()):  # the paper's values are drawn
            assert "paper" in (folder / "figures" / figure.file).with_suffix(".svg").read_text()
    report = (folder / "report.md").read_text()
    assert all(c.id in report for c in spec.claims)
    assert run_cli("export", str(folder), "--tables", "latex") == 0
    for table in (folder / "tables").iterdir():  # every symbol the study's tables show is set for pdfLaTeX
        assert table.read_text().isascii(), {c for c in table.read_text() if not c.isascii()}
    for run_dir in (folder / "runs").iterdir():
        assert {"result.json", "metrics.csv", "config.yaml"} <= {p.name for p in run_dir.iterdir()}


def test_fish_speed_summary_has_the_issue_columns(tmp_path):
    assert run_cli("run", "study=fish_speed", "profile=smoke", f"hydra.sweep.dir={tmp_path}") == 0
    summary = pd.read_csv(tmp_path / "summary.csv")
    columns = {"waveform", "frequency_hz", "amplitude_deg", "seed", "status", "mean_speed", "bang_bang_fraction"}
    assert columns <= set(summary.columns)
    square = summary[summary["waveform"] == "square"]
    assert (square["bang_bang_fraction"] == 1.0).all()
    metrics = pd.read_csv(next((tmp_path / "runs").iterdir()) / "metrics.csv")
    assert {"t_s", "command_deg", "position", "forward_speed", "fin_angle"} <= set(metrics.columns)


def test_report_rebuilds_the_same_files_from_the_records(tmp_path):
    assert run_cli("run", "study=fish_speed", "profile=smoke", f"hydra.sweep.dir={tmp_path}") == 0
    before = {name: (tmp_path / name).read_bytes() for name in ("summary.csv", "claims.json", "report.md")}
    for name in before:
        (tmp_path / name).unlink()
    (tmp_path / "figures" / "speed_vs_frequency.png").unlink()
    assert run_cli("report", str(tmp_path)) == 0
    assert {name: (tmp_path / name).read_bytes() for name in before} == before
    assert (tmp_path / "figures" / "speed_vs_frequency.png").exists()


def test_report_of_a_folder_that_is_not_a_study_is_bad_input(tmp_path, capsys):
    assert run_cli("report", str(tmp_path)) == 2
    assert capsys.readouterr().err.startswith("bioswim: error:")


def test_same_config_and_seed_give_the_same_summary(tmp_path):
    for name in ("a", "b"):
        assert run_cli("run", "study=fish_speed", "profile=smoke", f"hydra.sweep.dir={tmp_path / name}") == 0
    assert (tmp_path / "a" / "summary.csv").read_bytes() == (tmp_path / "b" / "summary.csv").read_bytes()


def test_joblib_launcher_gives_the_same_summary_as_sequential_runs(tmp_path):
    common = ["study=fish_speed", "profile=smoke", "algo.frequency_hz=0.5,1.0,2.0,4.0"]
    assert run_cli("run", *common, f"hydra.sweep.dir={tmp_path / 'sequential'}") == 0
    parallel = ["hydra/launcher=joblib", "hydra.launcher.n_jobs=2", f"hydra.sweep.dir={tmp_path / 'joblib'}"]
    assert run_cli("run", *common, *parallel) == 0
    sequential = (tmp_path / "sequential" / "summary.csv").read_bytes()
    assert (tmp_path / "joblib" / "summary.csv").read_bytes() == sequential


def test_rerun_skips_finished_runs_and_says_which_it_runs_again(tmp_path, capsys):
    args = ["run", "study=fish_speed", "profile=smoke", f"hydra.sweep.dir={tmp_path}"]
    assert run_cli(*args) == 0
    results = sorted((tmp_path / "runs").glob("*/result.json"))
    stamps = [p.stat().st_mtime_ns for p in results]
    capsys.readouterr()
    assert run_cli(*args) == 0
    assert [p.stat().st_mtime_ns for p in results] == stamps
    assert "running it again" not in capsys.readouterr().err
    # a changed config is not the same run: refused (exit 2, nothing touched), naming the key, unless forced
    summary = (tmp_path / "summary.csv").read_bytes()
    assert run_cli(*args, "task.reward_window_s=0.5") == 2
    err = capsys.readouterr().err
    assert err.startswith(f"bioswim: error: {len(results)} finished runs in ") and "task.reward_window_s" in err
    assert "--force" in err and err.count("\n") == 1
    assert [p.stat().st_mtime_ns for p in results] == stamps and (tmp_path / "summary.csv").read_bytes() == summary
    assert run_cli(*args, "task.reward_window_s=0.5", "--force") == 0
    assert all(p.stat().st_mtime_ns != s for p, s in zip(results, stamps, strict=True))
    err = capsys.readouterr().err
    assert err.count("finished with another config; running it again") == len(results)
    assert run_cli(*args, "task.reward_window_s=0.5") == 0  # the same config again: resumed, nothing refused


@pytest.mark.parametrize(("stop", "code"), [(signal.SIGINT, 130), (signal.SIGTERM, 143)])
def test_ctrl_c_or_sigterm_keeps_what_finished_says_so_and_a_rerun_resumes(tmp_path, stop, code):
    sweep = ["study=fish_speed", "profile=smoke", "task.episode_s=100"]
    sweep.append("algo.frequency_hz=" + ",".join(f"{0.2 * i:.1f}" for i in range(1, 31)))
    command = [sys.executable, "-m", "bioswim.cli", "run", *sweep, f"hydra.sweep.dir={tmp_path}"]
    process = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 60
    while len(list(tmp_path.glob("runs/*/result.json"))) < 10 and time.monotonic() < deadline:
        time.sleep(0.01)
    process.send_signal(stop)
    _, err = process.communicate(timeout=120)
    assert process.returncode == code
    finished = len(list(tmp_path.glob("runs/*/result.json")))
    assert err.strip().splitlines()[-1] == (
        f"bioswim: interrupted: {finished} of 90 runs finished; rerun the same command to resume"
    )
    assert "Traceback" not in err
    summary = pd.read_csv(tmp_path / "summary.csv")  # what finished, aggregated
    assert (summary["status"] == "ok").sum() == finished and (summary["status"] == "missing").sum() == 90 - finished
    assert run_cli("run", *sweep, f"hydra.sweep.dir={tmp_path}") == 0
    assert len(list(tmp_path.glob("runs/*/result.json"))) == 90


def test_killed_study_resumes_to_the_same_summary(tmp_path):
    sweep = [
        "study=fish_speed",
        "profile=smoke",
        "task.episode_s=100",
        "algo.frequency_hz=" + ",".join(f"{0.2 * i:.1f}" for i in range(1, 31)),
    ]
    assert run_cli("run", *sweep, f"hydra.sweep.dir={tmp_path / 'whole'}") == 0

    killed = tmp_path / "killed"
    command = [sys.executable, "-m", "bioswim.cli", "run", *sweep, f"hydra.sweep.dir={killed}"]
    process = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 60
    while len(list(killed.glob("runs/*/result.json"))) < 10 and time.monotonic() < deadline:
        time.sleep(0.01)
    os.kill(process.pid, signal.SIGKILL)
    process.wait()
    finished = len(list(killed.glob("runs/*/result.json")))
    assert 10 <= finished < 90, "the kill should land part-way through the sweep"
    assert not (killed / "summary.csv").exists()

    assert run_cli("run", *sweep, f"hydra.sweep.dir={killed}") == 0
    assert (killed / "summary.csv").read_bytes() == (tmp_path / "whole" / "summary.csv").read_bytes()


def test_a_diverging_run_is_recorded_and_the_study_goes_on(tmp_path, capsys):
    args = ["study=fish_speed", "profile=smoke", "robot.speed_bound_m_s=5", "robot.thrust_coefficient=0.0129,1000"]
    assert run_cli("run", *args, f"hydra.sweep.dir={tmp_path}") == 1
    shown = [line for line in capsys.readouterr().out.splitlines() if line.startswith("  diverged: ")]
    assert shown and all("thrust_coefficient=1000" in line and "bound" in line for line in shown)
    summary = pd.read_csv(tmp_path / "summary.csv")
    assert set(summary["status"]) == {"ok", "diverged"}
    diverged = summary[summary["status"] == "diverged"]
    assert (diverged["thrust_coefficient"] == 1000).all()
    assert diverged["error"].str.contains("bound").all()
    assert (tmp_path / "report.md").exists()


def write_user_folder(root: Path, algo_yaml: str) -> Path:
    """A user's config folder with an algo entry and a copy of fish_speed that uses it."""
    (root / "algo").mkdir(parents=True)
    (root / "algo" / "mine.yaml").write_text(algo_yaml)
    (root / "studies").mkdir()
    study = (Path(__file__).parents[1] / "studies" / "fish_speed.yaml").read_text()
    (root / "studies" / "my_speed.yaml").write_text(study.replace("algo: waveform", "algo: mine"))
    return root


def test_a_user_folder_adds_studies_and_algos(tmp_path):
    algo = "defaults: [waveform, _self_]\nwaveform: sine\n"  # the user's entry extends bioswim's
    user = write_user_folder(tmp_path / "mine", algo)
    folder = tmp_path / "out"
    code = run_cli("run", "--config-dir", str(user), "study=my_speed", "profile=smoke", f"hydra.sweep.dir={folder}")
    assert code == 0
    assert json.loads((folder / "sweep.json").read_text())["study"] == "my_speed"
    assert "my_speed" in (folder / "report.md").read_text()


def test_a_run_that_raises_is_failed_with_its_error_and_the_others_finish(tmp_path, monkeypatch):
    (tmp_path / "flaky_algo.py").write_text(
        "from bioswim.algos.open_loop import Waveform\n"
        "class Flaky(Waveform):\n"
        "    def execute(self, task, seed, run_dir):\n"
        "        if self.frequency_hz > 1.0:\n"
        "            raise RuntimeError('boom at ' + str(self.frequency_hz))\n"
        "        return super().execute(task, seed, run_dir)\n"
    )
    monkeypatch.syspath_prepend(str(tmp_path))
    user = write_user_folder(tmp_path / "mine", "defaults: [waveform, _self_]\n_target_: flaky_algo.Flaky\n")
    folder = tmp_path / "out"
    code = run_cli("run", "--config-dir", str(user), "study=my_speed", "profile=smoke", f"hydra.sweep.dir={folder}")
    assert code == 1
    summary = pd.read_csv(folder / "summary.csv")
    failed = summary[summary["status"] == "failed"]
    assert set(failed["frequency_hz"]) == {1.4, 3.0}
    assert failed["error"].str.startswith("RuntimeError: boom at").all()
    assert (summary[summary["frequency_hz"] < 1.0]["status"] == "ok").all()
    run = folder / "runs" / "algo.frequency_hz=3.0,algo.waveform=square,seed=0,task.amplitude_deg=40"
    assert "Traceback" in (run / "error.log").read_text()


def test_list_names_every_study_with_its_paper_and_figure(capsys):
    assert run_cli("list") == 0
    out = capsys.readouterr().out
    for name, path in list_studies().items():
        spec = load_study(path)
        line = next(line for line in out.splitlines() if line.startswith(name))
        assert short_name(spec.paper) in line and spec.figure in line and spec.description in line


def test_list_with_a_pattern_shows_the_matching_studies_only(capsys):
    assert run_cli("list", "BEAVER") == 0
    names = [line.split()[0] for line in capsys.readouterr().out.splitlines()]
    assert names == ["beaver_ablation", "beaver_pitch"]
    assert run_cli("list", "001 fish") == 0  # a paper, by its number and short name
    assert all(line.split()[1] == "001" for line in capsys.readouterr().out.splitlines())
    assert run_cli("list", "no-such-study") == 2
    assert "no study matches 'no-such-study'" in capsys.readouterr().err


def test_a_study_whose_every_run_fails_still_writes_its_report(tmp_path, monkeypatch):
    (tmp_path / "broken_algo.py").write_text(
        "from bioswim.algos.sb3 import SB3Learner\n"
        "class Broken(SB3Learner):\n"
        "    def execute(self, task, seed, run_dir):\n"
        "        raise RuntimeError('no learning today')\n"
    )
    monkeypatch.syspath_prepend(str(tmp_path))
    folder = tmp_path / "out"
    args = ["run", "study=fish_ppo", "profile=smoke", "algo._target_=broken_algo.Broken", f"hydra.sweep.dir={folder}"]
    assert run_cli(*args) == 1
    assert (pd.read_csv(folder / "summary.csv")["status"] == "failed").all()
    assert all(not c["ok"] for c in json.loads((folder / "claims.json").read_text()))
    assert "Runs that did not finish" in (folder / "report.md").read_text()


def test_an_unknown_profile_of_a_study_is_bad_input(tmp_path, capsys):
    assert run_cli("run", "study=fish_ppo", "profile=cpu", f"hydra.sweep.dir={tmp_path / 'x'}") == 2
    err = capsys.readouterr().err
    assert err.startswith("bioswim: error: profile=cpu") and "full, smoke" in err
    assert not (tmp_path / "x").exists()


def test_command_txt_reruns_the_run_alone_beside_the_study(tmp_path):
    folder = tmp_path / "study"
    assert run_cli("run", "study=fish_speed", "profile=smoke", f"hydra.sweep.dir={folder}") == 0
    run = sorted((folder / "runs").iterdir())[0]
    words = shlex.split((run / "command.txt").read_text())
    assert words[:2] == ["bioswim", "run"] and f"hydra.sweep.dir='{folder / 'reruns' / run.name}'" in words
    assert run_cli(*words[1:]) == 0
    again = folder / "reruns" / run.name
    original = pd.read_csv(folder / "summary.csv").iloc[[0]].drop(columns=["run"]).reset_index(drop=True)
    rerun = pd.read_csv(again / "summary.csv").drop(columns=["run"])
    pd.testing.assert_frame_equal(rerun[original.columns], original)
    assert json.loads((folder / "sweep.json").read_text())["runs"]  # the study's own record is untouched
    assert len(json.loads((folder / "sweep.json").read_text())["runs"]) == 9


def test_records_are_readable_by_others(tmp_path):
    assert run_cli("run", "study=fish_speed", "profile=smoke", f"hydra.sweep.dir={tmp_path}") == 0
    assert (tmp_path / "summary.csv").stat().st_mode & 0o044 == 0o044


def test_a_study_whose_every_run_failed_reports_them_and_says_why_its_table_is_empty(tmp_path, monkeypatch, capsys):
    def fail(*args, **kwargs):
        raise RuntimeError("the gait fell over")

    monkeypatch.setattr("bioswim.algos.scripted_walk.TripodWalk.execute", fail)
    folder = tmp_path / "tripod"
    assert run_cli("run", "study=hexapod_tripod", "profile=smoke", f"hydra.sweep.dir={folder}") == 1
    assert "Traceback" not in capsys.readouterr().err
    report = (folder / "report.md").read_text()
    assert "Not computed: no finished run has 'eval_roughness_h'." in report
    assert "the gait fell over" in report  # each failed run's error, in the report's list of runs
