"""`bioswim reproduce`: every study at a profile, then outputs/REPRODUCTION.md, paper by paper."""

from bioswim.cli import main
from bioswim.papers import papers
from bioswim.sweep.study_spec import list_studies, load_study


def test_reproduce_smoke_runs_every_study_and_writes_the_reproduction(tmp_path, capsys):
    assert main(["reproduce", "profile=smoke", "--outputs", str(tmp_path)]) == 0
    text = (tmp_path / "REPRODUCTION.md").read_text()
    for paper, named in papers().items():
        assert f"## `{paper}`: {named['title']}" in text
    for name, path in list_studies().items():
        assert (tmp_path / f"{name}-smoke" / "summary.csv").is_file()
        assert f"### `{name}`" in text
        assert all(f"| {claim.id}: " in text for claim in load_study(path).claims)
    assert text.startswith("# Smoke run of the four papers' studies (checks that the pipeline runs;")
    first_table = text.split("\n\n")[2]
    assert first_table.startswith("| paper | title | studies | the paper's claims | bioswim's checks |")
    capsys.readouterr()
    records = {path: path.stat().st_mtime_ns for path in (tmp_path / "fish_speed-smoke").glob("runs/*/result.json")}
    assert main(["reproduce", "fish_speed", "profile=smoke", "--outputs", str(tmp_path)]) == 0  # resumes: all skipped
    assert records and {path: path.stat().st_mtime_ns for path in records} == records  # no run was run again


def test_reproduce_rejects_unknown_studies_and_missing_profiles(tmp_path, capsys):
    assert main(["reproduce", "no_such_study", "--outputs", str(tmp_path)]) == 2
    assert "unknown study 'no_such_study'" in capsys.readouterr().err
    assert main(["reproduce", "profile=cpu", "--outputs", str(tmp_path)]) == 2  # only fish_drqv2 has one
    assert "has no such profile" in capsys.readouterr().err
    assert not any(tmp_path.iterdir())  # nothing written


def test_reproduce_checks_every_study_before_it_runs_the_first(tmp_path, capsys):
    (tmp_path / "fish_ppo-smoke").write_text("a file where fish_ppo's folder would go\n")
    assert main(["reproduce", "fish_speed", "fish_ppo", "profile=smoke", "--outputs", str(tmp_path)]) == 2
    error = capsys.readouterr().err
    assert "fish_ppo-smoke is a file" in error and f"--outputs {tmp_path}" in error  # the flag given, not Hydra's key
    assert "hydra.sweep.dir" not in error
    assert sorted(path.name for path in tmp_path.iterdir()) == ["fish_ppo-smoke"]  # fish_speed did not run
    assert main(["reproduce", "fish_speed", "--outputs", str(tmp_path / "fish_ppo-smoke")]) == 2
    assert "--outputs" in capsys.readouterr().err
