"""Files that are not UTF-8, wherever bioswim reads one, are one line and exit 2 (issue 23, D8).

The six places the review found: a study file, a `robot=PATH` file, a study folder's study.yaml, a run's
config.yaml (render), `fit --robot`, and a study of `list --config-dir`. Each goes through `bioswim.files`.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from bioswim.errors import ConfigError
from bioswim.files import read_csv, read_json, read_omegaconf, read_text, read_yaml
from tests.test_bad_input import PREFIX

GARBAGE = bytes(range(128, 256)) * 32  # no valid UTF-8 sequence starts with a continuation byte


def bioswim(tmp_path: Path, *args: str) -> subprocess.CompletedProcess[str]:
    """The console script in tmp_path, as a subprocess."""
    command = [sys.executable, "-m", "bioswim.cli", *args]
    return subprocess.run(command, cwd=tmp_path, capture_output=True, text=True, timeout=120)


def assert_one_line_error(result: subprocess.CompletedProcess[str], *expected: str) -> None:
    """Exit 2, one `bioswim: error:` line holding the expected texts, no traceback."""
    lines = [line for line in result.stderr.splitlines() if line.strip()]
    assert result.returncode == 2, result.stderr[-2000:]
    assert "Traceback" not in result.stderr
    assert len(lines) == 1 and lines[0].startswith(PREFIX), result.stderr[-2000:]
    for text in ("not UTF-8", *expected):
        assert text in lines[0]


@pytest.mark.parametrize("reader", [read_text, read_yaml, read_omegaconf, read_json, read_csv])
def test_every_reader_names_the_file_that_is_not_utf8(tmp_path, reader):
    path = tmp_path / "bad.yaml"
    path.write_bytes(GARBAGE)
    with pytest.raises(ConfigError, match=r"bad\.yaml: not UTF-8"):
        reader(path)


def test_malformed_documents_are_named(tmp_path):
    (tmp_path / "a.yaml").write_text("key: [unclosed\n")
    (tmp_path / "a.json").write_text('{"runs": ')
    with pytest.raises(ConfigError, match="malformed YAML at line"):
        read_yaml(tmp_path / "a.yaml")
    with pytest.raises(ConfigError, match="malformed JSON"):
        read_json(tmp_path / "a.json")
    with pytest.raises(ConfigError, match="cannot be read"):
        read_text(tmp_path)  # a folder


def test_a_study_file_and_a_robot_file(tmp_path):
    (tmp_path / "s.yaml").write_bytes(GARBAGE)
    assert_one_line_error(bioswim(tmp_path, "run", "study=s.yaml", "profile=smoke", "hydra.sweep.dir=out"), "s.yaml")
    run = bioswim(tmp_path, "run", "study=fish_speed", "robot=s.yaml", "profile=smoke", "hydra.sweep.dir=out")
    assert_one_line_error(run, "robot=", "s.yaml")
    assert not (tmp_path / "out").exists()


def test_a_study_of_list_config_dir(tmp_path):
    (tmp_path / "mine" / "studies").mkdir(parents=True)
    (tmp_path / "mine" / "studies" / "bad.yaml").write_bytes(GARBAGE)
    assert_one_line_error(bioswim(tmp_path, "list", "--config-dir", str(tmp_path / "mine")), "bad.yaml")


def test_a_study_folders_study_yaml_and_a_runs_config(tmp_path):
    done = bioswim(tmp_path, "run", "study=hexapod_depth", "profile=smoke", "hydra.sweep.dir=study")
    assert done.returncode == 0, done.stderr[-2000:]
    run_dir = next((tmp_path / "study" / "runs").iterdir())
    (run_dir / "config.yaml").write_bytes(GARBAGE)
    assert_one_line_error(bioswim(tmp_path, "render", str(run_dir), "--out", "r.gif"), "config.yaml")
    (tmp_path / "study" / "study.yaml").write_bytes(GARBAGE)
    assert_one_line_error(bioswim(tmp_path, "report", "study"), "study.yaml")


def test_fit_robot(tmp_path):
    synthesized = bioswim(tmp_path, "fit", "synthesize", "--out", "syn")
    assert synthesized.returncode == 0, synthesized.stderr[-2000:]
    (tmp_path / "robot.yaml").write_bytes(GARBAGE)
    fit = bioswim(tmp_path, "fit", "drag", "syn/drag.csv", "--out", "fitted", "--robot", "robot.yaml")
    assert_one_line_error(fit, "robot.yaml")
    assert not (tmp_path / "fitted").exists()


def test_an_empty_fit_table_is_named(tmp_path):
    (tmp_path / "empty.csv").write_text("  \n")
    with pytest.raises(ConfigError, match=r"empty\.csv: the file is empty"):
        read_csv(tmp_path / "empty.csv")
