"""Properties of the study-file validation (bioswim.sweep.study_spec): sweeps, seeds and hostile study files."""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

import pytest
import yaml
from hydra.core.override_parser.overrides_parser import OverridesParser
from hypothesis import example, given, settings
from hypothesis import strategies as st
from pydantic import ValidationError

from bioswim.config import STUDIES_DIR
from bioswim.errors import ConfigError
from bioswim.sweep.hydra_private import BasicSweeper
from bioswim.sweep.study_spec import CONFIG_KEY, StudySpec, load_study
from bioswim.sweep.sweep_size import value_key

SETTINGS = settings(max_examples=50, deadline=None)
# text on one line: no control characters or line/paragraph separators (a key never spans lines)
one_line_text = st.text(alphabet=st.characters(blacklist_categories=("Cc", "Cs", "Zl", "Zp")), min_size=1)


# StudySpec and load_study

REQUIRED = {
    "name": "prop",
    "paper": "paper.txt",
    "figure": "Fig. 1",
    "description": "a study drawn by hypothesis",
    "robot": "fish_ode",
    "task": "swim_speed",
    "algo": "waveform",
}
# words that Hydra's grammar reads as something other than text when unquoted, in any case
HYDRA_WORDS = [w for word in ("true", "false", "null", "inf", "nan") for w in (word, word.upper(), word.title())]
strings = st.text() | st.sampled_from(HYDRA_WORDS) | st.from_regex(r"[A-Za-z_][\w\-/.\\:]{0,8}", fullmatch=True)
scalars = strings | st.integers() | st.floats(allow_nan=False) | st.booleans()
# config keys (dotted names, a group); `seed` is swept by the study's `seeds`, not by its sweep
sweep_names = st.from_regex(CONFIG_KEY, fullmatch=True).filter(lambda key: key != "seed")
sweeps = st.dictionaries(sweep_names, st.lists(scalars, min_size=1, max_size=5, unique_by=value_key), max_size=5)
seed_lists = st.lists(st.integers(min_value=0, max_value=10_000), min_size=1, max_size=5)


def same_values(left: list[Any], right: list[Any]) -> bool:
    """Equal lists whose items also have the same types (1, 1.0 and True differ)."""
    return len(left) == len(right) and all(type(a) is type(b) and a == b for a, b in zip(left, right, strict=True))


@SETTINGS
@given(sweeps, seed_lists)
def test_any_non_empty_sweep_validates_and_lists_every_key_and_seed(
    sweep: dict[str, list[Any]], seeds: list[int]
) -> None:
    spec = StudySpec.model_validate({**REQUIRED, "sweep": sweep, "seeds": seeds})
    assert list(spec.sweep) == list(sweep)
    assert all(same_values(spec.sweep[key], values) for key, values in sweep.items())
    overrides = spec.sweep_overrides()
    assert list(overrides) == [*sweep, "seed"]
    assert overrides["seed"] == ",".join(str(s) for s in seeds)


@SETTINGS
@given(sweeps, sweep_names)
def test_an_empty_sweep_list_is_rejected(sweep: dict[str, list[Any]], empty_key: str) -> None:
    with pytest.raises(ValidationError, match="has no values"):
        StudySpec.model_validate({**REQUIRED, "sweep": {**sweep, empty_key: []}})


@SETTINGS
@given(sweeps, sweep_names, st.lists(scalars, min_size=1, max_size=4), st.data())
def test_a_value_given_twice_in_a_sweep_is_rejected(sweep, key, values, data) -> None:
    twice = data.draw(st.sampled_from(values))
    with pytest.raises(ValidationError, match="twice; give each value once"):
        StudySpec.model_validate({**REQUIRED, "sweep": {**sweep, key: [*values, twice]}})


@SETTINGS
@given(st.lists(st.integers(max_value=10_000), max_size=5).filter(lambda s: not s or min(s) < 0))
def test_seeds_must_be_non_negative_and_given(seeds: list[int]) -> None:
    with pytest.raises(ValidationError, match="seeds must list at least one non-negative integer"):
        StudySpec.model_validate({**REQUIRED, "seeds": seeds})


@pytest.fixture(scope="module")
def study_dir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return tmp_path_factory.mktemp("studies")


sweep_keys = st.from_regex(r"[a-z][a-z_]{0,8}\.[a-z][a-z_]{0,12}", fullmatch=True)
# YAML folds control characters and line breaks inside plain text, so the file's strings stay on one line
file_scalars = one_line_text | st.sampled_from(HYDRA_WORDS) | st.integers() | st.floats(allow_nan=False) | st.booleans()
file_sweeps = st.dictionaries(
    sweep_keys, st.lists(file_scalars, min_size=1, max_size=5, unique_by=value_key), max_size=4
)


@SETTINGS
@given(file_sweeps, seed_lists)
def test_a_study_file_loads_to_its_spec(study_dir: Path, sweep: dict[str, list[Any]], seeds: list[int]) -> None:
    data = {k: v for k, v in REQUIRED.items() if k != "name"} | {"sweep": sweep, "seeds": seeds}
    path = study_dir / "roundtrip.yaml"
    path.write_text(yaml.safe_dump(data, allow_unicode=True, sort_keys=False))
    spec = load_study(path)
    assert spec.name == "roundtrip"
    assert all(same_values(spec.sweep[key], values) for key, values in sweep.items())
    assert list(spec.sweep_overrides()) == [*sweep, "seed"]


@SETTINGS
@given(file_sweeps, sweep_keys)
def test_a_study_file_with_an_empty_sweep_list_is_a_config_error(
    study_dir: Path, sweep: dict[str, list[Any]], empty_key: str
) -> None:
    data = {k: v for k, v in REQUIRED.items() if k != "name"} | {"sweep": {**sweep, empty_key: []}}
    path = study_dir / "empty.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    with pytest.raises(ConfigError) as info:
        load_study(path)
    message = str(info.value)
    assert message.startswith(f"study file {path}: sweep: ")
    assert f"sweep of {empty_key} has no values" in message
    assert "\n" not in message


FIGURE = {"title": "a title", "caption": "a caption", "plot": {"_target_": "bioswim.analysis.plots.learning_curve"}}
# a figure file that leaves the study's figures/ folder, or is not a PNG file name
figure_escapes = st.builds(
    lambda head, tail: f"{head}{tail}.png", st.sampled_from(["../", "../../", "/tmp/", "sub/", "./", "a/../"]), strings
) | strings.filter(lambda name: not name.endswith(".png"))


@SETTINGS
@given(figure_escapes)
@example("../../escaped.png")
@example("/tmp/abs.png")
@example(".hidden.png")
def test_a_figure_file_that_is_not_a_plain_png_name_is_a_config_error(study_dir: Path, name: str) -> None:
    """A figure's file once took any path: `../../escaped.png` was drawn outside the study folder."""
    data = {k: v for k, v in REQUIRED.items() if k != "name"} | {"figures": [{"file": name, **FIGURE}]}
    path = study_dir / "figure.yaml"
    path.write_text(yaml.safe_dump(data, allow_unicode=True, sort_keys=False))
    with pytest.raises(ConfigError) as info:
        load_study(path)
    assert str(info.value).startswith(f"study file {path}: figures.0.file: ")
    assert "give a plain file name ending in .png" in str(info.value)


@pytest.mark.parametrize(
    ("extra", "message"),
    [
        ({"figures": [{"file": "a.png", **FIGURE}, {"file": "a.png", **FIGURE}]}, "figures: Value error, two figures"),
        ({"deterministic": ""}, "deterministic: Value error, '': say why one seed decides"),
        ({"deterministic": "false"}, "deterministic: Value error, 'false': say why one seed decides"),
    ],
)
def test_twin_figure_files_and_a_deterministic_without_a_reason_are_config_errors(
    study_dir: Path, extra: dict, message: str
) -> None:
    path = study_dir / "twins.yaml"
    path.write_text(yaml.safe_dump({k: v for k, v in REQUIRED.items() if k != "name"} | extra, sort_keys=False))
    with pytest.raises(ConfigError, match=re.escape(message)):
        load_study(path)


@SETTINGS
@given(one_line_text.filter(lambda key: key not in StudySpec.model_fields))
def test_a_study_file_with_an_unknown_key_is_a_config_error(study_dir: Path, key: str) -> None:
    data = {k: v for k, v in REQUIRED.items() if k != "name"} | {key: 1}
    path = study_dir / "unknown.yaml"
    path.write_text(yaml.safe_dump(data, allow_unicode=True))
    with pytest.raises(ConfigError) as info:
        load_study(path)
    assert str(info.value) == (
        f"study file {path}: unknown key {key}; allowed keys: {', '.join(StudySpec.model_fields)}"
    )


# A study's sweep as Hydra reads it: each value of the study file must reach the runs as itself.

_PARSER = OverridesParser.create()


@SETTINGS
@given(st.lists(scalars, min_size=1, max_size=4, unique_by=value_key))
@example(["square", "sine"]).via("a plain word")
@example(["inf"]).via("Hydra reads an unquoted inf as a float")
@example(["True"]).via("Hydra reads an unquoted True as a bool")
@example(["a\\b"]).via("a backslash that precedes no quote")
@example(["é"]).via("a non-ASCII letter is no Hydra identifier")
def test_sweep_values_reach_hydra_unchanged(values: list[Any]) -> None:
    spec = StudySpec.model_validate({**REQUIRED, "sweep": {"algo.value": values}})
    line = f"algo.value={spec.sweep_overrides()['algo.value']}"
    jobs = BasicSweeper.split_arguments(_PARSER.parse_overrides([line]), None)[0]
    parsed = [_PARSER.parse_overrides(job)[0].value() for job in jobs]
    assert same_values(parsed, values), (line, parsed)


@pytest.mark.parametrize("key", ["", "algo..total_steps", "task.amplitude deg", "1robot", "\x85"])
def test_a_study_key_that_is_no_config_key_is_refused_naming_it(tmp_path, key):
    study = yaml.safe_load((STUDIES_DIR / "fish_speed.yaml").read_text())
    study["overrides"] = {key: 1}
    path = tmp_path / "mutant.yaml"
    path.write_text(yaml.safe_dump(study))
    with pytest.raises(ConfigError, match="is not a config key"):
        load_study(path)
