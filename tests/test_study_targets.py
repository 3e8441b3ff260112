"""A study file's claim, value, figure and table functions are checked at plan time (issue 23, D4)."""

from __future__ import annotations

from pathlib import Path

import pytest

from bioswim.errors import ConfigError
from bioswim.sweep.study_spec import list_studies, load_study
from bioswim.sweep.study_targets import check_targets
from tests.test_bad_input import STUDY_FILE, assert_bad_input, run_bioswim, write_study


@pytest.mark.parametrize("name", sorted(list_studies()))
def test_every_shipped_study_names_functions_that_take_its_arguments(name: str) -> None:
    path = list_studies()[name]
    check_targets(load_study(path), path)


MISTAKES = {  # (text in fish_speed.yaml, its replacement, what the error names)
    "a claim's function": ("wins_at_fraction", "wins_at_fractoin", ["claims[0] (square_fastest).check", "fractoin"]),
    "a claim's argument": ("min_fraction: 1.0", "min_fractoin: 1.0", ["unknown argument min_fractoin", "allowed:"]),
    "a figure's argument": ("hue: waveform", "hew: waveform", ["figures[0]", "unknown argument hew"]),
    "a table's function": ("tables.optimum_table", "tables.optimum_tabel", ["tables[0]", "optimum_tabel"]),
    # values of the wrong type, once read at aggregation: `by` as characters ("no finished run has 'a'"), a
    # contender of two keys as a traceback
    "a list given as one name": ("by: [amplitude_deg]", "by: amplitude_deg", ["by='amplitude_deg'", "list[str]"]),
    "a contender of two keys": (
        "contender: {waveform: square}",
        "contender: {waveform: square, amplitude_deg: 40}",
        ["claims[0] (square_fastest).check", "contender=", "max_length=1"],
    ),
    "a number given as text": ("min_fraction: 1.0", "min_fraction: all", ["min_fraction='all'", "float"]),
}


@pytest.mark.parametrize("mistake", MISTAKES)
def test_a_misspelt_function_or_argument_is_refused_before_anything_runs(tmp_path: Path, mistake: str) -> None:
    old, new, expected = MISTAKES[mistake]
    text = STUDY_FILE.read_text()
    assert old in text
    study = write_study(tmp_path, "misspelt", text.replace(old, new, 1))
    with pytest.raises(ConfigError):
        check_targets(load_study(study), study)
    assert_bad_input(run_bioswim(tmp_path, f"study={study}"), tmp_path, *expected)


def test_a_missing_required_argument_is_named(tmp_path: Path) -> None:
    text = STUDY_FILE.read_text()
    study = write_study(tmp_path, "missing", text.replace("      min_fraction: 1.0\n", "", 1))
    with pytest.raises(ConfigError, match="missing a required argument: 'min_fraction'"):
        check_targets(load_study(study), study)
