"""What every command-line tool offers: its version, and counts that read as English."""

import signal
import subprocess
import sys
from importlib.metadata import version

import pandas as pd
import pytest

from bioswim.cli import main
from bioswim.study import StudyOutcome


def test_version_prints_the_installed_version(capsys):
    with pytest.raises(SystemExit) as exit_info:
        main(["--version"])
    assert exit_info.value.code == 0
    assert capsys.readouterr().out.strip() == f"bioswim {version('bioswim')}"


@pytest.mark.parametrize(
    ("statuses", "text"),
    [(["ok"], "1 run (1 ok)"), (["ok", "failed", "ok"], "3 runs (1 failed, 2 ok)")],
)
def test_run_counts_read_as_english(statuses, text):
    summary = pd.DataFrame({"run": [f"seed={i}" for i in range(len(statuses))], "status": statuses})
    assert StudyOutcome(spec=None, summary=summary, claims=[]).counts_text() == text


def test_every_study_s_paper_has_a_short_name_and_a_title_and_list_shows_it(capsys):
    from bioswim.papers import papers, short_name, title
    from bioswim.sweep.study_spec import list_studies, load_study

    cited = {load_study(path).paper for path in list_studies([]).values()}
    assert cited <= set(papers())
    assert all(short_name(paper) != paper and title(paper) for paper in cited)
    assert main(["list", "fish_speed"]) == 0
    assert "  001 fish speed  " in capsys.readouterr().out


@pytest.mark.parametrize("fps", ["nan", "inf", "1e-300", "0", "-5", "5000"])
def test_render_refuses_a_frame_rate_no_gif_can_hold(tmp_path, capsys, fps):
    assert main(["render", str(tmp_path), "--fps", fps]) == 2
    assert "--fps" in capsys.readouterr().err
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("noise", ["nan", "inf", "-0.1"])
def test_fit_synthesize_refuses_a_noise_that_is_not_a_finite_non_negative_number(tmp_path, capsys, noise):
    assert main(["fit", "synthesize", "--out", str(tmp_path / "syn"), "--noise-deg", noise]) == 2
    assert "--noise-deg" in capsys.readouterr().err
    assert not (tmp_path / "syn").exists()


def test_render_refuses_an_out_under_a_file_or_that_is_a_folder(tmp_path, capsys):
    """D11 of issue 23: `--out FILE/x.gif` ended in a traceback."""
    (tmp_path / "taken").write_text("a file")
    for out in (tmp_path / "taken" / "x.gif", tmp_path / "taken" / "deeper" / "x.gif", tmp_path / "folder.gif"):
        if out.name == "folder.gif":
            out.mkdir()
        assert main(["render", str(tmp_path), "--out", str(out)]) == 2
        assert "is not a folder to write the file into" in capsys.readouterr().err
    assert (tmp_path / "taken").read_text() == "a file"


def test_run_help_lists_every_config_group_with_its_options(capsys):
    from bioswim.config import CONF_DIR

    with pytest.raises(SystemExit) as exit_info:
        main(["run", "--help"])
    assert exit_info.value.code == 0
    help_text = " ".join(capsys.readouterr().out.split())  # wrapped lines joined
    for group in ("robot", "task", "algo", "evaluate", "profile", "hydra/launcher"):
        options = ", ".join(sorted(path.stem for path in (CONF_DIR / group).glob("*.yaml")))
        assert f"{group} {options}" in help_text


@pytest.mark.parametrize(
    ("argv", "named"),
    [
        (["nope"], "invalid choice: 'nope'"),
        (["export", "somewhere"], "bioswim export: the following arguments are required: --tables"),
        (["fit", "fin", "x.csv", "--out", "o", "--substeps", "abc"], "bioswim fit fin: argument --substeps"),
        (["run", "study=fish_speed", "--info", "nope"], "bioswim run: argument --info/-i: invalid choice"),
    ],
)
def test_an_argument_error_is_one_line_naming_the_command_exit_2(argv, named, capsys):
    assert main(argv) == 2
    captured = capsys.readouterr()
    lines = captured.err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("bioswim: error: ") and named in lines[0], captured.err
    assert "--help)" in lines[0] and captured.out == ""


def test_a_reader_that_stops_reading_ends_the_command_quietly(tmp_path):
    """`bioswim run --dry-run | head` with head gone before the first line: exit 128 + SIGPIPE, no traceback."""
    command = [sys.executable, "-m", "bioswim.cli", "run", "study=fish_speed", "--dry-run"]
    process = subprocess.Popen(command, cwd=tmp_path, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    process.stdout.close()  # the reader goes away before bioswim writes
    stderr = process.stderr.read().decode()
    assert process.wait(timeout=120) == 128 + signal.SIGPIPE
    assert stderr == ""
    assert not any(tmp_path.iterdir())
