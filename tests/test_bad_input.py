"""Bad input to `bioswim run` (DESIGN.md, "Exit codes and errors").

Exit code 2, one `bioswim: error:` line naming the key and what is allowed, no traceback, nothing written.
Each case runs the real console script in a subprocess.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent
STUDY_FILE = REPO / "studies" / "fish_speed.yaml"
PREFIX = "bioswim: error:"


def run_bioswim(tmp_path: Path, *args: str, sweep_dir: Path | str | None = None) -> subprocess.CompletedProcess[str]:
    """`bioswim run ARGS profile=smoke hydra.sweep.dir=...` in tmp_path, as a subprocess."""
    sweep_dir = tmp_path / "study" if sweep_dir is None else sweep_dir
    command = [sys.executable, "-m", "bioswim.cli", "run", *args, "profile=smoke", f"hydra.sweep.dir={sweep_dir}"]
    return subprocess.run(command, cwd=tmp_path, capture_output=True, text=True, timeout=60)


def snapshot(folder: Path) -> dict[str, bytes]:
    """Every file under folder with its content, to show that a command wrote nothing."""
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


def assert_bad_input(result: subprocess.CompletedProcess[str], tmp_path: Path, *expected: str) -> str:
    """The contract for bad input; returns the error line."""
    lines = [line for line in result.stderr.splitlines() if line.strip()]
    line = lines[0] if lines else ""
    problems = [
        *(["a traceback on stderr"] if "Traceback" in result.stderr else []),
        *([f"exit code {result.returncode}, not 2"] if result.returncode != 2 else []),
        *([f"{len(lines)} non-empty lines on stderr, not 1"] if len(lines) != 1 else []),
        *([f"the error line does not start with {PREFIX!r}"] if not line.startswith(PREFIX) else []),
        *(f"{text!r} missing from the error line" for text in expected if text not in line),
        *(["the study folder was created"] if (tmp_path / "study").exists() else []),
    ]
    if problems:
        pytest.fail(
            "; ".join(problems) + f"\nstdout:\n{result.stdout[-2000:]}\nstderr:\n{result.stderr[-3000:]}",
            pytrace=False,
        )
    return line


def write_study(tmp_path: Path, name: str, text: str) -> Path:
    """A study file of the user's, in <tmp_path>/cfg/studies/NAME.yaml."""
    path = tmp_path / "cfg" / "studies" / f"{name}.yaml"
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text)
    return path


OVERRIDE_CASES = {
    "unknown_study": (["study=nope"], ["study", "nope", "fish_speed"]),
    "unknown_robot": (["study=fish_speed", "robot=nope"], ["robot", "nope", "fish_ode"]),
    "unknown_task": (["study=fish_speed", "task=nope"], ["task", "nope", "swim_speed"]),
    "unknown_algo": (["study=fish_speed", "algo=nope"], ["algo", "nope", "waveform"]),
    "unknown_key": (
        ["study=fish_speed", "algo.nope=1"],
        ["unknown key", "algo.nope", "frequency_hz", "waveform", "phase_deg"],
    ),
    "zero_frequency": (["study=fish_speed", "algo.frequency_hz=0"], ["algo.frequency_hz", "greater than 0"]),
    "negative_frequency": (["study=fish_speed", "algo.frequency_hz=-1"], ["algo.frequency_hz", "greater than 0"]),
    "interval_sweep": (  # found by tests/test_hostile_inputs.py: Hydra cannot list it (a traceback)
        ["study=fish_speed", "algo.frequency_hz=interval(0,1)"],
        ["algo.frequency_hz", "interval(...)", "range(start,stop,step)"],
    ),
    "group_chosen_by_a_number": (["study=fish_speed", "robot=0"], ["robot=0", "by its name"]),  # the harness's too
    "range_of_step_zero": (["study=fish_speed", "algo.frequency_hz=range(1,5,0)"], ["step of 0"]),
    "group_deleted": (["study=fish_speed", "~robot"], ["~robot", "robot=NAME"]),
    "episode_of_a_lifetime": (["study=fish_speed", "task.episode_s=1e12"], ["task.episode_s", "3600"]),
    "phase_beyond_a_turn": (["study=fish_speed", "algo.phase_deg=1e308"], ["algo.phase_deg", "360"]),
    "repeated_sweep_value": (  # each value would run twice and duplicate its summary rows
        ["study=fish_speed", "algo.frequency_hz=1,2,1.0"],
        ["algo.frequency_hz", "given twice"],
    ),
    "sweep_beyond_the_ceiling": (  # counted, not planned: refused at once
        ["study=fish_speed", "seed=range(0,1000000)"],
        ["runs (more than 100,000)", "--allow-large"],
    ),
    "negative_frequency_in_sweep": (
        ["study=fish_speed", "algo.frequency_hz=1,-2"],
        ["algo.frequency_hz", "-2", "greater than 0"],
    ),
    "amplitude_beyond_servo": (
        ["study=fish_speed", "task.amplitude_deg=75"],
        ["task.amplitude_deg", "75", "(0, 60]", "robot.command_limit_deg"],
    ),
    "non_numeric_frequency": (
        ["study=fish_speed", "algo.frequency_hz=abc"],
        ["algo.frequency_hz", "abc", "expected a number"],
    ),
    "quoted_number": (["study=fish_speed", "algo.frequency_hz='2'"], ["algo.frequency_hz", "expected a number"]),
    "boolean_for_a_number": (
        ["study=fish_speed", "algo.frequency_hz=true"],
        ["algo.frequency_hz", "expected a number"],
    ),
    "non_finite_frequency": (["study=fish_speed", "algo.frequency_hz=inf"], ["algo.frequency_hz", "finite"]),
    "unknown_waveform": (
        ["study=fish_speed", "algo.waveform=zigzag"],
        ["algo.waveform", "zigzag", "square", "sine", "triangle"],
    ),
    "sb3_hyperparameter_of_the_wrong_type": (
        ["study=fish_ppo", "algo.hyperparameters.n_steps=abc"],
        ["algo.hyperparameters.n_steps", "abc", "expected int", "PPO"],
    ),
    "sb3_learning_rate_not_a_number": (
        ["study=fish_ppo", "algo.hyperparameters.learning_rate=fast"],
        ["algo.hyperparameters.learning_rate", "expected float | Callable"],
    ),
    "unknown_integrator": (
        ["study=fish_speed", "robot.integrator=rk4"],
        ["robot.integrator", "rk4", "exact", "backward_euler", "semi_implicit_euler"],
    ),
    "negative_seed": (["study=fish_speed", "seed=-1"], ["seed", "-1", "from 0 to 2**32 - 1"]),
    "seed_beyond_numpy": (["study=fish_speed", "seed=4294967296"], ["seed", "4294967296", "from 0 to 2**32 - 1"]),
    "run_name_too_long": (
        ["study=fish_speed", f"algo.phase_deg={'1' * 250},2"],  # a swept value names the run folders
        ["run folder name", "255"],
    ),
    "launcher_value_of_the_wrong_type": (["study=fish_speed", "hydra.launcher.n_jobs=abc"], ["n_jobs", "expected int"]),
    "no_workers": (["study=fish_speed", "hydra.launcher.n_jobs=0"], ["n_jobs=0", "greater than or equal to 1"]),
    "no_joblib_workers": (
        ["study=fish_speed", "hydra/launcher=joblib", "hydra.launcher.n_jobs=0"],
        ["n_jobs=0", "0 workers", "−1 for one per core"],
    ),
    "negative_progress_interval": (
        ["study=fish_speed", "hydra.launcher.progress_every_s=-1"],
        ["progress_every_s=-1", "greater than or equal to 0"],
    ),
    "unknown_launcher_key": (
        ["study=fish_speed", "hydra/launcher=joblib", "hydra.launcher.njobs=2"],
        ["unknown key hydra.launcher.njobs", "joblib", "n_jobs"],
    ),
    "robot_the_task_is_not_for": (
        ["study=fish_robot_sweep", "robot=beaver"],
        ["SwimSpeed does not fit robot", "Beaver", "command_limit_deg"],
    ),
    "robot_the_study_overrides_do_not_fit": (
        ["study=fish_speed", "robot=beaver"],  # fish_speed sets robot.integrator, which the beaver has not
        ["unknown key robot.integrator for robot=beaver", "allowed keys under robot", "web_fold_deg"],
    ),
    "robot_not_in_the_water": (
        ["study=hexapod_path", "robot=fish_ode"],
        ["UnderwaterMission does not fit robot", "FishODE"],
    ),
    "pgpe_without_coils": (["study=ubot_pgpe", "robot=fish_ode", "task.control_dt_s=0.04"], ["algo=pgpe", "ubot_rect"]),
    "twin_fit_on_a_fish_without_its_fin_spring": (
        ["study=fish_mujoco_fit", "robot=fish_ode"],
        ["robot.tail_stiffness_nm_per_rad", "robot=fish_ode"],
    ),
    "twin_fit_grid_upside_down": (
        ["study=fish_mujoco_fit", "algo.sweep_low_hz=3", "algo.sweep_high_hz=1"],
        ["algo.sweep_high_hz=1", "algo.sweep_low_hz=3"],
    ),
    "gait_of_another_robot": (["study=beaver_pitch", "robot=ubot_rect"], ["task.gait.thigh_length_m"]),
    "imu_slower_than_the_control": (["study=beaver_pitch", "task.imu_rate_hz=2"], ["task.imu_rate_hz", "at least"]),
    "start_pitch_too_wide": (["study=beaver_pitch", "task.initial_pitch_deg=60"], ["task.initial_pitch_deg", "30"]),
    "beaver_test_seed_of_training": (["study=beaver_pitch", "evaluate.test_seeds=[0]"], ["evaluate.test_seeds", "1"]),
    "reference_of_another_robot": (
        ["study=fish_speed", "evaluate=terrains"],
        ["Terrains does not fit robot", "FishODE", "terrain_roughness_h"],
    ),
    "unknown_reference": (["study=fish_ppo", "evaluate=nope"], ["unknown evaluate 'nope'", "square_waves"]),
    "unknown_policy": (["study=fish_ppo", "algo.policy=nope"], ["algo.policy", "nope", "PPO", "MlpPolicy"]),
    "policy_path_to_no_policy": (["study=fish_ppo", "algo.policy=os.path"], ["algo.policy", "not an SB3 policy"]),
    "unknown_policy_keyword": (
        ["study=fish_ppo", "+algo.policy_kwargs.nope=1"],
        ["unknown key algo.policy_kwargs.nope", "MlpPolicy", "net_arch"],
    ),
    "unknown_device": (["study=fish_ppo", "algo.device=nope"], ["algo.device", "nope", "cpu", "cuda"]),
    "study_name_out_of_the_studies": (["study=../conf/config"], ["study=../conf/config", "fish_speed"]),
    "unknown_launcher": (["study=fish_speed", "hydra/launcher=nope"], ["hydra/launcher", "nope", "joblib", "basic"]),
    "value_with_an_accent_unquoted": (["study=fish_speed", "algo.waveform=squäre"], ["algo.waveform", "key='value'"]),
    "override_without_a_key": (["study=fish_speed", "=1.5"], ["=1.5", "an override names a key"]),
    "appended_override_without_a_key": (["study=fish_speed", "+=1.5"], ["+=1.5", "an override names a key"]),
}


@pytest.mark.parametrize(("args", "expected"), OVERRIDE_CASES.values(), ids=OVERRIDE_CASES.keys())
def test_bad_override(tmp_path: Path, args: list[str], expected: list[str]) -> None:
    assert_bad_input(run_bioswim(tmp_path, *args), tmp_path, *expected)
    assert snapshot(tmp_path) == {}


def test_malformed_study_yaml(tmp_path: Path) -> None:
    path = write_study(tmp_path, "broken", "paper: x\nfigure: [unclosed\n  robot: : :\n")
    before = snapshot(tmp_path)
    result = run_bioswim(tmp_path, "--config-dir", str(tmp_path / "cfg"), "study=broken")
    assert_bad_input(result, tmp_path, str(path), "malformed YAML", "line")
    assert snapshot(tmp_path) == before


def test_study_with_empty_sweep_list(tmp_path: Path) -> None:
    text = STUDY_FILE.read_text()
    start = text.index("  algo.frequency_hz: [0.1")
    end = text.index("]", start) + 1
    path = write_study(tmp_path, "empty_sweep", text[:start] + "  algo.frequency_hz: []" + text[end:])
    before = snapshot(tmp_path)
    result = run_bioswim(tmp_path, "--config-dir", str(tmp_path / "cfg"), "study=empty_sweep")
    assert_bad_input(result, tmp_path, str(path), "sweep", "algo.frequency_hz", "no values")
    assert snapshot(tmp_path) == before


def test_study_with_unknown_top_level_key(tmp_path: Path) -> None:
    path = write_study(tmp_path, "extra_key", STUDY_FILE.read_text() + "\nbogus_key: 1\n")
    before = snapshot(tmp_path)
    result = run_bioswim(tmp_path, "--config-dir", str(tmp_path / "cfg"), "study=extra_key")
    assert_bad_input(result, tmp_path, str(path), "unknown key", "bogus_key", "sweep", "claims")
    assert snapshot(tmp_path) == before


@pytest.mark.parametrize(
    ("change", "expected"),
    [
        (
            (
                "    paper: Square wave forcing consistently",
                "    kind: maybe\n    paper: Square wave forcing consistently",
            ),
            ["claims.0.kind", "'paper' or 'bioswim'"],
        ),
        (
            ("    paper: Square wave forcing consistently outperforms other functions for speed maximization.\n", ""),
            ["square_fastest", "quotes the paper", "kind: bioswim"],
        ),
        (
            ("    figure: Fig. 5\n    check:", "    figure: Fig. 5\n    tolerance: {value: 0.1}\n    check:"),
            ["claims.0.tolerance.reason", "required"],
        ),
        (("      min_fraction: 1.0", "      min_fraction: 1.0\n      op: =>"), ["square_fastest", "check.op", ">=, >"]),
        (
            ("      min_fraction: 1.0", "      min_fraction: 1.0\n      op: within\n      threshold: 0.8"),
            ["square_fastest", "check.threshold 0.8", "op within takes [low, high]"],
        ),
        (
            ("      min_fraction: 1.0", "      min_fraction: 1.0\n      op: '>='\n      threshold: [0.5, 0.8]"),
            ["square_fastest", "check.threshold [0.5, 0.8]", "op >= takes one number"],
        ),
        (("  - file: speed_vs_frequency.png", "  - file: ../../escaped.png"), ["figures.0.file", "plain file name"]),
    ],
)
def test_study_with_a_bad_claim(tmp_path: Path, change: tuple[str, str], expected: list[str]) -> None:
    text = STUDY_FILE.read_text()
    assert change[0] in text
    path = write_study(tmp_path, "bad_claim", text.replace(change[0], change[1], 1))
    before = snapshot(tmp_path)
    result = run_bioswim(tmp_path, "--config-dir", str(tmp_path / "cfg"), "study=bad_claim")
    assert_bad_input(result, tmp_path, str(path), *expected)
    assert snapshot(tmp_path) == before


def test_an_empty_sweep_dir_is_refused_not_the_working_directory(tmp_path: Path) -> None:
    result = run_bioswim(tmp_path, "study=fish_speed", sweep_dir="")
    assert_bad_input(result, tmp_path, "hydra.sweep.dir is empty")
    assert snapshot(tmp_path) == {}


@pytest.mark.parametrize(
    ("override", "named"),
    [
        ("hydra.sweep.subdir=../escaped", "hydra.sweep.subdir: bioswim places each run in runs/<its overrides>"),
        ("hydra.job.config.override_dirname.kv_sep=/../", "hydra.job.config.override_dirname.kv_sep: bioswim places"),
        ("hydra.output_subdir=../../outside", "hydra.output_subdir=../../outside: give a plain folder name"),
        ("hydra.output_subdir=/tmp/outside", "hydra.output_subdir=/tmp/outside: give a plain folder name"),
    ],
)
def test_a_run_folder_moved_off_the_study_folder_is_refused(tmp_path: Path, override: str, named: str) -> None:
    """Issue 23: hydra.sweep.subdir=../escaped wrote every run into one folder outside the study folder."""
    result = run_bioswim(tmp_path, "study=fish_speed", override)
    assert_bad_input(result, tmp_path, named)
    assert snapshot(tmp_path) == {}


def test_a_sweep_dir_name_over_the_file_system_s_limit_is_refused(tmp_path: Path) -> None:
    result = run_bioswim(tmp_path, "study=fish_speed", sweep_dir=tmp_path / ("x" * 300))
    assert_bad_input(result, tmp_path, "hydra.sweep.dir", "300 bytes", "255")
    assert snapshot(tmp_path) == {}


def test_sweep_dir_is_an_existing_file(tmp_path: Path) -> None:
    existing = tmp_path / "not_a_folder.txt"
    existing.write_text("keep me\n")
    before = snapshot(tmp_path)
    result = run_bioswim(tmp_path, "study=fish_speed", sweep_dir=existing)
    assert_bad_input(result, tmp_path, "hydra.sweep.dir", str(existing))
    assert existing.read_text() == "keep me\n"
    assert snapshot(tmp_path) == before


# Beyond the brief's list: the same contract for two more kinds of bad input.


def test_sweep_dir_inside_an_existing_file(tmp_path: Path) -> None:
    existing = tmp_path / "not_a_folder.txt"
    existing.write_text("keep me\n")
    before = snapshot(tmp_path)
    result = run_bioswim(tmp_path, "study=fish_speed", sweep_dir=existing / "study")
    assert_bad_input(result, tmp_path, "hydra.sweep.dir")
    assert snapshot(tmp_path) == before


def test_interpolation_to_a_missing_key(tmp_path: Path) -> None:
    result = run_bioswim(tmp_path, "study=fish_speed", "algo.phase_deg=${nope}")
    assert_bad_input(result, tmp_path, "algo.phase_deg")
    assert snapshot(tmp_path) == {}


def test_a_folder_of_other_files_is_refused_and_kept(tmp_path: Path) -> None:
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "report.md").write_text("my notes\n")
    before = snapshot(tmp_path)
    result = run_bioswim(tmp_path, "study=fish_speed", sweep_dir=mine)
    assert_bad_input(result, tmp_path, f"hydra.sweep.dir={mine}", "not a study folder", "report.md")
    assert snapshot(tmp_path) == before


def test_another_study_s_folder_is_refused_and_kept(tmp_path: Path) -> None:
    theirs = tmp_path / "theirs"
    theirs.mkdir()
    (theirs / "sweep.json").write_text('{"study": "fish_speed", "profile": "smoke", "runs": [], "keys": []}\n')
    (theirs / "summary.csv").write_text("run,status\n")
    before = snapshot(tmp_path)
    result = run_bioswim(tmp_path, "study=fish_ppo", sweep_dir=theirs)
    assert_bad_input(result, tmp_path, "study folder of fish_speed", "fish_ppo a folder of its own")
    assert snapshot(tmp_path) == before


def test_a_narrower_sweep_into_a_study_folder_is_refused_and_its_report_kept(tmp_path: Path) -> None:
    """A rerun of one frequency into a 3-frequency folder once rewrote its report and summary from that one run."""
    folder = tmp_path / "swept"
    assert run_bioswim(tmp_path, "study=fish_speed", sweep_dir=folder).returncode == 0
    before = snapshot(tmp_path)
    result = run_bioswim(tmp_path, "study=fish_speed", "algo.frequency_hz=1.4", sweep_dir=folder)
    assert_bad_input(result, tmp_path, "holds 6 run(s) of its earlier command that this one leaves out", "own folder")
    assert snapshot(tmp_path) == before
    wider = run_bioswim(tmp_path, "study=fish_speed", "algo.frequency_hz=0.4,1.4,3.0,4.0", sweep_dir=folder)
    assert wider.returncode == 0, wider.stderr  # a sweep that keeps every run the folder holds goes on
    assert len(json.loads((folder / "sweep.json").read_text())["runs"]) == 12


def test_a_folder_left_by_a_sweep_stopped_before_its_plan_is_taken(tmp_path: Path) -> None:
    folder = tmp_path / "early"
    folder.mkdir()
    (folder / ".bioswim.lock").write_text("")
    (folder / "study.yaml").write_text("")
    result = run_bioswim(tmp_path, "study=fish_speed", "--dry-run", sweep_dir=folder)
    assert result.returncode == 0, result.stderr
    assert "9 runs into" in result.stdout


def test_a_folder_that_cannot_be_listed_is_one_line(tmp_path: Path, unlistable, capsys) -> None:
    from bioswim.cli import main

    locked = tmp_path / "locked"
    locked.mkdir()
    unlistable(locked)
    assert main(["run", "study=fish_speed", f"hydra.sweep.dir={locked}", "--dry-run"]) == 2
    error = capsys.readouterr().err
    assert error.count("\n") == 1 and "cannot be read (Permission denied)" in error
