"""Runs record the code that made them; a rerun keeps another commit's runs unless asked; reports say so."""

import json

import pandas as pd
from PIL import Image

from bioswim.analysis.tables import cross_table_with_paper
from bioswim.cli import main
from bioswim.provenance import code_version
from bioswim.records import write_result

SMOKE = ["run", "study=hexapod_depth", "profile=smoke"]


def run_ids(folder) -> dict[str, str]:
    """Each run's recorded commit."""
    return {p.parent.name: json.loads(p.read_text())["git_commit"] for p in folder.glob("runs/*/result.json")}


def test_a_run_records_the_version_and_commit(tmp_path):
    assert main([*SMOKE, f"hydra.sweep.dir={tmp_path}"]) == 0
    result = json.loads(next(tmp_path.glob("runs/*/result.json")).read_text())
    assert result["git_commit"] == code_version()["git_commit"]
    assert result["bioswim_version"] == code_version()["bioswim_version"]


def test_another_commits_runs_are_kept_and_named_or_rerun_when_asked(tmp_path, capsys):
    assert main([*SMOKE, f"hydra.sweep.dir={tmp_path}"]) == 0
    record = next(tmp_path.glob("runs/*/result.json"))
    old = json.loads(record.read_text())
    write_result(record.parent, {**old, "git_commit": "0123abc"})  # as another commit's run would have left it
    capsys.readouterr()
    assert main([*SMOKE, f"hydra.sweep.dir={tmp_path}"]) == 0
    assert "1 finished runs come from another commit (0123abc); kept" in capsys.readouterr().err
    assert set(run_ids(tmp_path).values()) == {"0123abc"}
    assert "Runs from more than one code version" not in (tmp_path / "report.md").read_text()  # one commit only
    assert main([*SMOKE, f"hydra.sweep.dir={tmp_path}", "--rerun-stale"]) == 0
    assert set(run_ids(tmp_path).values()) == {code_version()["git_commit"]}


def test_a_smoke_report_and_its_figures_say_what_the_profile_is(tmp_path):
    assert main([*SMOKE, f"hydra.sweep.dir={tmp_path}"]) == 0
    report = (tmp_path / "report.md").read_text()
    assert report.splitlines()[2].startswith("**Profile `smoke`**")
    assert "verdicts are not a reproduction" in report.splitlines()[2]
    assert "## Where this model departs from the paper" in report and "thrust_limit_heave_n" in report
    figure = next((tmp_path / "figures").glob("*.png"))
    assert Image.open(figure).size[0] > 0


def test_paper_cells_are_paired_with_columns_by_key():
    rows = [
        {"status": "ok", "tr": t, "ev": 0.0, "d": d} for t, d in [(0.0, 6.7), (1.5, 6.2)]
    ]  # a subset of the sweep: no 0.5 or 1.0 policy
    paper = {0.0: {0.0: 6.75, 0.5: 6.48, 1.0: 6.07, 1.5: 6.26}}
    table = cross_table_with_paper(pd.DataFrame(rows), "d", "tr", "ev", paper)
    assert table.loc[0, "tr=1.5"].endswith("(paper 6.26)") and table.loc[0, "tr=0"].endswith("(paper 6.75)")
