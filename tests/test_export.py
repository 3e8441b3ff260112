"""`bioswim export PATH --tables latex|csv`: the study's claims, values and tables as files for a paper."""

import json
import shutil

import pandas as pd
import pytest

from bioswim.cli import main
from bioswim.export import slug
from bioswim.lock import study_lock


@pytest.fixture(scope="module")
def finished_study(tmp_path_factory):
    folder = tmp_path_factory.mktemp("export") / "study"
    assert main(["run", "study=hexapod_depth", f"hydra.sweep.dir={folder}"]) == 0
    return folder


@pytest.fixture
def study(finished_study, tmp_path):
    folder = tmp_path / "study"
    shutil.copytree(finished_study, folder)
    return folder


def test_csv_tables_hold_every_claim_with_its_verdict_and_the_study_s_own_table(study, capsys):
    assert main(["export", str(study), "--tables", "csv"]) == 0
    written = sorted(p.name for p in (study / "tables").iterdir())
    assert written == [".exported.json", "claims.csv", "table_1_depth_control_measured.csv", "values.csv"]
    assert capsys.readouterr().out.count("tables/") == 3  # each file named on the console
    claims = pd.read_csv(study / "tables" / "claims.csv")
    recorded = json.loads((study / "claims.json").read_text())
    assert list(claims["claim"]) == [c["id"] for c in recorded]
    assert list(claims["verdict"]) == [c["verdict"] for c in recorded]
    assert claims.loc[0, "paper value"] == "±0.02 m"  # the paper's number beside the verdict
    assert list(claims["the paper"]) == [c["paper"] or "— (bioswim's own check)" for c in recorded]  # its words
    assert list(claims["text"]) == [c["text"] for c in recorded]
    measured = pd.read_csv(study / "tables" / "table_1_depth_control_measured.csv")
    summary = pd.read_csv(study / "summary.csv")
    assert measured["hold_error_m"].tolist() == summary["hold_error_m"].tolist()  # full precision
    for table in (claims, measured, pd.read_csv(study / "tables" / "values.csv")):  # a CSV has no caption
        assert (
            set(table["profile"])
            == set(summary["profile"])
            == {json.loads((study / "sweep.json").read_text())["profile"]}
        )


def test_latex_tables_are_booktabs_tables_with_their_text_and_symbols_escaped_for_pdflatex(study):
    assert main(["export", str(study), "--tables", "latex"]) == 0
    text = (study / "tables" / "claims.tex").read_text()
    assert text.isascii()  # ±, ≤, — become $\pm$, $\leq$, ---: pdfLaTeX sets them
    assert r"\toprule" in text and r"\bottomrule" in text and r"\caption{hexapod\_depth: claims (Fig. 10)}" in text
    assert r"hold\_within\_2\_cm" in text and r"$\pm$0.02 m" in text
    table = (study / "tables" / "table_1_depth_control_measured.tex").read_text()
    assert "0.008167" in table  # numbers to 4 significant digits


def test_an_unknown_format_or_a_folder_that_is_no_study_is_bad_input_and_writes_nothing(study, tmp_path, capsys):
    assert main(["export", str(study), "--tables", "html"]) == 2
    assert capsys.readouterr().err.strip() == "bioswim: error: --tables html: allowed: latex, csv"
    assert not (study / "tables").exists()
    assert main(["export", str(tmp_path / "none"), "--tables", "csv"]) == 2
    assert not (tmp_path / "none").exists()


def test_a_running_study_s_tables_go_apart(study, capsys):
    with study_lock(study):
        assert main(["export", str(study), "--tables", "csv"]) == 0
    assert "is running" in capsys.readouterr().err
    assert (study / "partial" / "tables" / "claims.csv").is_file() and not (study / "tables").exists()


@pytest.mark.parametrize(
    ("title", "name"),
    [("Depth control, measured", "depth_control_measured"), ("µ!", "table"), ("A" * 60, "a" * 40)],
)
def test_a_table_s_file_name_comes_from_its_title(title, name):
    assert slug(title) == name


def test_a_read_only_folder_gets_no_tables_and_one_line(study, monkeypatch, capsys):
    monkeypatch.setattr("bioswim.cli.os.access", lambda path, mode: False)
    assert main(["export", str(study), "--tables", "latex"]) == 2
    assert capsys.readouterr().err.count("\n") == 1 and not (study / "tables").exists()


def test_a_table_edited_since_export_wrote_it_is_kept_unless_forced(study, capsys):
    assert main(["export", str(study), "--tables", "csv"]) == 0
    assert main(["export", str(study), "--tables", "csv"]) == 0  # its own files are rewritten from the records
    claims = study / "tables" / "claims.csv"
    claims.write_text("claim,verdict\nmy edit for the paper,holds\n")
    capsys.readouterr()
    assert main(["export", str(study), "--tables", "csv"]) == 2
    error = capsys.readouterr().err
    assert error.count("\n") == 1 and f"{claims} was not written by export" in error and "--force" in error
    assert claims.read_text().startswith("claim,verdict\nmy edit")  # kept
    assert main(["export", str(study), "--tables", "csv", "--force"]) == 0
    assert "my edit" not in claims.read_text()


def test_a_table_of_the_same_name_that_export_did_not_write_is_kept(study, capsys):
    tables = study / "tables"
    tables.mkdir()
    (tables / "claims.tex").write_text("% my own table\n")
    assert main(["export", str(study), "--tables", "latex"]) == 2
    assert (tables / "claims.tex").read_text() == "% my own table\n"
    assert sorted(p.name for p in tables.iterdir()) == ["claims.tex"]  # nothing else written either


@pytest.mark.parametrize("blocking", ["tables", "tables/claims.csv"])
def test_a_folder_or_file_in_the_way_of_the_tables_is_kept_with_one_line(study, capsys, blocking):
    in_the_way = study / blocking
    if blocking == "tables":
        in_the_way.write_text("not a folder\n")
    else:
        (in_the_way / "inside").mkdir(parents=True)
    assert main(["export", str(study), "--tables", "csv"]) == 2
    assert main(["export", str(study), "--tables", "csv", "--force"]) == 2  # --force replaces tables, not these
    assert capsys.readouterr().err.count("\n") == 2
    assert in_the_way.is_file() if blocking == "tables" else (in_the_way / "inside").is_dir()


def test_a_table_keyed_by_its_rows_shows_the_key_as_its_first_column():
    """hexapod_tripod's cross table lost its roughness column in report.md and the exports (index hidden)."""
    from bioswim.report import markdown_table, study_tables
    from bioswim.sweep.study_spec import StudySpec

    table_spec = {"_target_": "bioswim.analysis.tables.cross_table", "value": "d", "trained": "tr", "evaluated": "ev"}
    spec = StudySpec.model_validate(
        {"name": "t", "paper": "p.txt", "figure": "Table 1", "description": "a cross table", "robot": "hexapod",
         "task": "terrain_walk", "algo": "tripod_gait", "tables": [table_spec]}
    )  # fmt: skip
    summary = pd.DataFrame({"run": ["a", "a", "b", "b"], "status": "ok", "tr": [0.0, 0.0, 1.0, 1.0],
                            "ev": [0.0, 1.0, 0.0, 1.0], "d": [3.6, 1.9, 3.4, 2.0]})  # fmt: skip
    ((title, table),) = study_tables(spec, summary)
    assert title == "mean d: a row per ev, a column per tr"
    assert list(table.columns) == ["ev", 0.0, 1.0]
    assert markdown_table(table).splitlines()[0] == "| ev | 0.0 | 1.0 |"
    assert markdown_table(table).splitlines()[2] == "| 0 | 3.6 | 3.4 |"


def test_a_profile_other_than_full_is_named_in_every_exported_caption(tmp_path):
    """A smoke or cpu profile's tables read as a paper-scale reproduction once pasted into a paper."""
    folder = tmp_path / "smoke"
    assert main(["run", "study=hexapod_depth", "profile=smoke", f"hydra.sweep.dir={folder}"]) == 0
    assert main(["export", str(folder), "--tables", "latex"]) == 0
    captions = [path.read_text() for path in (folder / "tables").glob("*.tex")]
    assert captions and all(r"\caption{hexapod\_depth (profile smoke): " in text for text in captions)


def test_a_claim_s_measured_cell_names_its_statistic():
    """ubot_pgpe's 4.701 read as a speed (it is |speed − 21| mm/s), and an IQM read as a mean."""
    from bioswim.report import claim_cells

    interval = {"estimate": 4.7, "interval": [1.0, 8.0], "n": 10, "method": "bootstrap", "statistic": "IQM"}
    claim = {"paper_value": 21.0, "threshold": "≤ 5.25", "statistic": "|final_speed_mm_s − 21| over runs",
             "n_runs_used": 10, "n_runs_planned": 10, "measured": {**interval, "verdict": "holds"}}  # fmt: skip
    assert (
        claim_cells(claim)["measured"] == "|final_speed_mm_s − 21| over runs: IQM 4.7 [1, 8] (n=10, bootstrap), holds"
    )
