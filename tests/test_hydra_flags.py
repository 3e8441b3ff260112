"""Hydra's own flags on `bioswim run`: --cfg, --resolve, --info, -c, and what it refuses; each run's .hydra/."""

import subprocess
import sys

import pytest
import yaml

from bioswim.cli import main

STUDY = ["run", "study=fish_speed", "profile=smoke"]


@pytest.mark.parametrize("flag", [["--cfg", "job"], ["-c", "job"]])
def test_cfg_prints_the_first_job_s_config_and_runs_nothing(tmp_path, capsys, flag):
    folder = tmp_path / "study"
    assert main([*STUDY, f"hydra.sweep.dir={folder}", *flag]) == 0
    printed = capsys.readouterr()
    config = yaml.safe_load(printed.out)
    assert config["study"] == "fish_speed" and config["profile"]["name"] == "smoke"
    assert "job 1 of" in printed.err
    assert not folder.exists()


def test_resolve_resolves_the_interpolations(tmp_path, capsys):
    folder = tmp_path / "study"
    assert main([*STUDY, f"hydra.sweep.dir={folder}", "--cfg", "job", "--resolve"]) == 0
    assert "${" not in capsys.readouterr().out
    assert main([*STUDY, f"hydra.sweep.dir={folder}", "--cfg", "hydra"]) == 0
    assert yaml.safe_load(capsys.readouterr().out)["hydra"]["sweep"]["dir"] == str(folder)


def test_info_prints_hydra_s_defaults_list(tmp_path):
    """In a process of its own: Hydra logs --info through a handler that keeps the stdout it first found."""
    command = [sys.executable, "-m", "bioswim.cli", *STUDY, f"hydra.sweep.dir={tmp_path / 'study'}", "--info"]
    shown = subprocess.run([*command, "defaults"], capture_output=True, text=True, timeout=120)
    assert shown.returncode == 0, shown.stderr
    assert "Defaults List" in shown.stdout and "robot/fish_ode" in shown.stdout
    assert not (tmp_path / "study").exists()


@pytest.mark.parametrize(
    ("args", "says"),
    [
        (["--shell-completion"], "--shell-completion: not offered"),
        (["--config-dir", "/nonexistent/conf"], "--config-dir=/nonexistent/conf: no such folder"),
        (["hydra.searchpath=[file:///nonexistent/conf]"], "hydra.searchpath=/nonexistent/conf: no such folder"),
        (["--config-dir", __file__], f"--config-dir={__file__}: a file, not a folder"),
    ],
)
def test_refused_flags_exit_2_with_one_line_and_write_nothing(tmp_path, capsys, args, says):
    assert main([*STUDY, f"hydra.sweep.dir={tmp_path / 'study'}", *args]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("bioswim: error:") and says in err and "\n" not in err
    assert not (tmp_path / "study").exists()


def test_list_refuses_a_config_dir_that_is_not_there(capsys):
    assert main(["list", "--config-dir", "/nonexistent/conf"]) == 2
    assert "--config-dir=/nonexistent/conf: no such folder" in capsys.readouterr().err


def test_every_run_keeps_hydra_s_overrides_in_its_hydra_folder(tmp_path):
    folder = tmp_path / "study"
    assert main([*STUDY, f"hydra.sweep.dir={folder}"]) == 0
    runs = sorted((folder / "runs").iterdir())
    assert runs
    for run in runs:
        overrides = yaml.safe_load((run / ".hydra" / "overrides.yaml").read_text())
        assert "study=fish_speed" in overrides
        assert all(f"{part}" in overrides for part in run.name.split(","))  # the swept keys that name the run
        assert yaml.safe_load((run / ".hydra" / "config.yaml").read_text()) == yaml.safe_load(
            (run / "config.yaml").read_text()
        )  # Hydra's config.yaml: the run's own, resolved
