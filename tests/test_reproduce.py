"""`bioswim reproduce`: every study at a profile, then outputs/REPRODUCTION.md, paper by paper."""

import json

import pytest
from hypothesis import assume, given
from hypothesis import strategies as st

from bioswim.cli import main
from bioswim.errors import ConfigError
from bioswim.papers import papers
from bioswim.reproduction import made_by, read_request, render_reproduction, short_commit, title_of
from bioswim.sweep.study_spec import list_studies, load_study


def test_reproduce_smoke_runs_every_study_and_writes_the_reproduction(smoke_outputs, capsys):
    """The smoke studies' folders are shared with test_studies: what one test ran, the other finds finished."""
    assert main(["reproduce", "profile=smoke", "--outputs", str(smoke_outputs)]) == 0
    text = (smoke_outputs / "REPRODUCTION.md").read_text()
    for paper, named in papers().items():
        assert f"## `{paper}`: {named['title']}" in text
    for name, path in list_studies().items():
        assert (smoke_outputs / f"{name}-smoke" / "summary.csv").is_file()
        assert f"### `{name}`" in text
        assert all(f"| {claim.id}: " in text for claim in load_study(path).claims)
    assert text.count(", made at `") == len(list_studies())  # each study names the commit of its runs
    assert text.startswith("# Smoke run of the four papers' studies (checks that the pipeline runs;")
    first_table = text.split("\n\n")[2]
    assert first_table.startswith("| paper | title | studies | the paper's claims | bioswim's checks |")
    capsys.readouterr()
    records = {
        path: path.stat().st_mtime_ns for path in (smoke_outputs / "fish_speed-smoke").glob("runs/*/result.json")
    }
    assert (
        main(["reproduce", "fish_speed", "profile=smoke", "--outputs", str(smoke_outputs)]) == 0
    )  # resumes: all skipped
    assert records and {path: path.stat().st_mtime_ns for path in records} == records  # no run was run again
    assert (smoke_outputs / "REPRODUCTION.md").read_text().startswith("# Smoke run of `fish_speed` (")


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


def test_reproduce_gives_one_study_its_own_profile_and_every_study_the_launcher(tmp_path, capsys):
    words = ["hexapod_depth", "fish_speed", "profile=smoke", "hexapod_depth.profile=full", "hydra.launcher.n_jobs=2"]
    assert main(["reproduce", *words, "--outputs", str(tmp_path)]) == 0
    assert sorted(path.name for path in tmp_path.iterdir()) == ["REPRODUCTION.md", "fish_speed-smoke", "hexapod_depth"]
    for folder, profile in (("fish_speed-smoke", "smoke"), ("hexapod_depth", "full")):
        sweep = json.loads((tmp_path / folder / "sweep.json").read_text())
        assert sweep["profile"] == profile and "hydra.launcher.n_jobs=2" in sweep["command"]
    text = (tmp_path / "REPRODUCTION.md").read_text()
    assert "### `hexapod_depth` (profile `full`):" in text and "### `fish_speed`:" in text
    assert "`hexapod_depth` (profile `full`) |" in text  # the scoreboard says it too
    capsys.readouterr()


def test_reproduce_words_are_sorted_into_studies_profiles_and_launcher():
    launcher = ["hydra/launcher=joblib", "hydra.launcher.n_jobs=2"]
    asked = read_request(["a", "b.profile=cpu", "b", "profile=smoke", *launcher])
    assert asked.names == ["a", "b"] and asked.launcher == launcher
    assert (asked.profile_of("a"), asked.profile_of("b")) == ("smoke", "cpu")
    assert read_request(["fish_drqv2.profile=cpu"]).profile_of("fish_drqv2") == "cpu"  # every study, one at cpu
    assert read_request([]).profile_of("fish_speed") == "full"


@pytest.mark.parametrize(
    ("words", "named"),
    [
        (["seed=3"], "got seed=3"),
        (["profile="], "profile=: give a profile name"),
        (["fish_speed", "fish_drqv2.profile=cpu"], "fish_drqv2 is not among the studies named"),
        (["hydra.sweep.dir=elsewhere"], "got hydra.sweep.dir=elsewhere"),
        ([".profile=cpu"], ".profile=cpu: name the study, STUDY.profile=cpu"),  # each study's folder is --outputs'
    ],
)
def test_reproduce_refuses_other_words_in_one_line(words, named, tmp_path, capsys):
    assert main(["reproduce", *words, "--outputs", str(tmp_path)]) == 2
    error = capsys.readouterr().err
    assert error.startswith("bioswim: error: ") and named in error and error.count("\n") == 1
    assert not any(tmp_path.iterdir())


@given(key=st.text(alphabet="abcdefghij_.", min_size=1, max_size=12), value=st.text(min_size=1, max_size=8))
def test_any_other_key_is_refused(key, value):
    assume(key != "profile" and not key.endswith(".profile") and not key.startswith("hydra.launcher."))
    with pytest.raises(ConfigError, match="reproduce takes study names"):
        read_request([f"{key}={value}"])


def test_a_study_profile_it_lacks_is_named_by_its_key(tmp_path, capsys):
    assert main(["reproduce", "fish_speed.profile=cpu", "--outputs", str(tmp_path)]) == 2
    error = capsys.readouterr().err
    assert "fish_speed.profile=cpu: study fish_speed has no such profile; allowed: full, smoke" in error
    assert main(["reproduce", "no_such.profile=cpu", "--outputs", str(tmp_path)]) == 2
    assert "unknown study 'no_such'" in capsys.readouterr().err
    assert not any(tmp_path.iterdir())


@given(words=st.lists(st.text(max_size=20), max_size=6))
def test_any_words_are_read_or_refused_with_a_config_error(words):
    try:
        asked = read_request(words)
    except ConfigError:
        return  # refused: the CLI prints it on one line, exit 2
    assert set(asked.study_profiles) <= set(asked.names) or not asked.names
    assert all("=" not in name for name in asked.names) and all(asked.study_profiles.values()) and asked.profile
    assert all(word.startswith(("hydra/launcher=", "hydra.launcher.")) for word in asked.launcher)


def test_each_study_says_which_commits_made_its_runs():
    sha = "c3980e0184e6812685f0f426371276e248ec80a0"
    assert short_commit(sha) == "c3980e0" and short_commit(sha + "+dirty") == "c3980e0+dirty"
    assert short_commit("not recorded") == "not recorded" and short_commit("unknown") == "unknown"
    assert made_by({}) == ""
    assert made_by({sha: ["a", "b"]}) == ", made at `c3980e0`"
    assert made_by({sha: ["a"], "not recorded": ["b", "c"]}) == ", made at `c3980e0` (1), `not recorded` (2)"


def test_reproduce_dry_run_says_what_each_study_would_run_and_writes_nothing(tmp_path, capsys):
    assert main(["reproduce", "hexapod_depth", "profile=smoke", "--outputs", str(tmp_path)]) == 0
    before = {path: path.stat().st_mtime_ns for path in tmp_path.rglob("*")}
    capsys.readouterr()
    words = ["hexapod_depth", "hexapod_path", "profile=smoke", "--outputs", str(tmp_path), "--dry-run"]
    assert main(["reproduce", *words]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines == [
        f"hexapod_depth, profile smoke: 1 run into {tmp_path / 'hexapod_depth-smoke'}: 1 finished (skipped), 0 to run",
        f"hexapod_path, profile smoke: 10 runs into {tmp_path / 'hexapod_path-smoke'}: 0 finished (skipped), 10 to run",
    ]
    assert {path: path.stat().st_mtime_ns for path in tmp_path.rglob("*")} == before  # nothing written


def test_a_paper_s_departures_keep_each_value_its_studies_ran():
    """REPRODUCTION.md kept one study's value per key: 001's episode_s read 6.4 s, which no fish study but one ran."""
    from types import SimpleNamespace

    from bioswim.deviations import Deviation
    from bioswim.reproduction import paper_deviations

    def ran(study: str, seconds: str) -> dict:
        return {"spec": SimpleNamespace(name=study), "deviations": [Deviation("task/swim_speed.yaml", "episode_s",
                seconds, "set for this study", "the config's 40.0 (chosen)")]}  # fmt: skip

    lines = paper_deviations([ran("fish_speed", "40.0"), ran("fish_ppo", "8.0"), ran("fish_ppo_discrete", "8.0")])
    assert lines[2].startswith("| `task/swim_speed.yaml` | `episode_s` | 40.0 | set for this study | fish_speed |")
    assert "| 8.0 | set for this study | fish_ppo, fish_ppo_discrete |" in lines[3]
    assert len(lines) == 4


def test_a_claim_links_the_figure_whose_caption_names_its_paper_figure():
    """fish_ppo_discrete's Fig. 11 claim linked the learning curve: 'Fig. 11' is not a substring of '(Fig. 10b, 11)'."""
    from bioswim.reproduction import figure_for, figure_numbers

    assert figure_numbers("Fig. 5, 6b") == ["5", "6"] and figure_numbers("the episode (Fig. 10b, 11)") == ["10", "11"]
    assert figure_numbers("Table 1") == []
    spec = load_study(list_studies()["fish_ppo_discrete"])
    assert figure_for(spec, "Fig. 11") == "best_episode.png"
    assert figure_for(load_study(list_studies()["hexapod_terrain"]), "Table 1") == "cross_eval.png"  # its first


def test_the_title_names_the_studies_when_only_some_were_asked_for():
    assert title_of("full") == "# Reproduction of the four papers"
    assert title_of("full", ["`fish_ppo`", "`ubot_pgpe`"]) == (
        "# Reproduction of some of the four papers' studies: `fish_ppo`, `ubot_pgpe`"
    )
    assert title_of("cpu", ["`fish_drqv2`"]).endswith("`fish_drqv2` (profile `cpu`)")
    assert title_of("smoke", ["`fish_speed`"]).startswith("# Smoke run of `fish_speed` (checks that the pipeline")


def test_the_title_says_the_profile_each_named_study_ran_at(tmp_path):
    """`bioswim reproduce fish_drqv2 fish_drqv2.profile=cpu` is not paper scale, nor a smoke study a reproduction."""
    spec = load_study(list_studies()["fish_drqv2"])
    cpu = {"spec": spec, "profile": "cpu", "folder": tmp_path, "claims": [], "counts": "3 runs (3 ok)"}
    cpu.update(deviations=[], commits={})
    assert render_reproduction([cpu], "full", tmp_path, every_study=False).splitlines()[0] == (
        "# Reproduction of some of the four papers' studies: `fish_drqv2` (profile `cpu`)"
    )
    smoke = {**cpu, "profile": "smoke"}
    assert render_reproduction([smoke], "full", tmp_path, every_study=False).startswith("# Smoke run of `fish_drqv2` (")
