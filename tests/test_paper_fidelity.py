"""Every paper claim quotes its paper verbatim, and every config value the paper names matches it or is tagged."""

import re
from pathlib import Path

import pytest
import yaml

from bioswim.config import CONF_DIR
from bioswim.deviations import SET_FOR_STUDY, as_run, entry_values, study_deviations, tag_of, written_equals
from bioswim.sweep.study_spec import list_studies, load_study

SEEDS = Path(__file__).resolve().parents[2] / "shared" / "seeds"
STUDIES = sorted(list_studies())
# values the papers' text names, with the config key that holds each (config file, key, the paper's value)
PAPER_VALUES = [
    ("001_13bf22cc4fc1e7fe.txt", "linear coefficient $\\lambda = 0.46$", "robot/fish_ode.yaml", "fin_gain", 0.46),
    ("001_13bf22cc4fc1e7fe.txt", "$\\Omega = 5.8$ rad", "robot/fish_ode.yaml", "servo_speed_rad_s", 5.8),
    ("001_13bf22cc4fc1e7fe.txt", "$\\Delta = 0.29$ rad", "robot/fish_ode.yaml", "servo_smoothing_rad", 0.29),
    ("001_13bf22cc4fc1e7fe.txt", "$\\omega_0 = 12.5$", "robot/fish_ode.yaml", "fin_natural_frequency_rad_s", 12.5),
    ("001_13bf22cc4fc1e7fe.txt", "and $\\xi = 1.2$", "robot/fish_ode.yaml", "fin_damping", 1.2),
    ("001_13bf22cc4fc1e7fe.txt", "maintain a velocity of 60 mm/s", "robot/fish_ode.yaml", "flow_speed_m_s", 0.06),
    (
        "000_6307eec33eeb28bd.txt",
        "The learning rate of the network is set to",
        "algo/d3qn.yaml",
        "hyperparameters.learning_rate",
        1e-4,
    ),
    ("000_6307eec33eeb28bd.txt", "Mini-batch size is 32", "algo/d3qn.yaml", "hyperparameters.batch_size", 32),
    ("000_6307eec33eeb28bd.txt", "the soft update parameter is 0.05", "algo/d3qn.yaml", "hyperparameters.tau", 0.05),
    ("000_6307eec33eeb28bd.txt", "k_{syn}action + act_{max}", "task/pitch_hold_sync.yaml", "action_authority", 1.0),
    (
        "002_c1c7387fa6a9a991.txt",
        "the acceptance radius $R$ (0.13 m)",
        "algo/los_pid_path.yaml",
        "acceptance_radius_m",
        0.13,
    ),
    ("003_5119046a8cc17f2c.txt", "0.03", "algo/pgpe.yaml", "stop_variance", 0.03),
    ("003_5119046a8cc17f2c.txt", "15", "algo/pgpe.yaml", "samples", 15),
]


def normalized(text: str) -> str:
    """Text with its whitespace runs as single spaces."""
    return re.sub(r"\s+", " ", text)


@pytest.mark.skipif(not SEEDS.is_dir(), reason="the papers (../shared/seeds) are not beside this checkout")
@pytest.mark.parametrize("study", STUDIES)
def test_every_paper_claim_and_value_quotes_its_paper(study):
    spec = load_study(list_studies()[study])
    paper = normalized((SEEDS / spec.paper).read_text())
    for item in [*spec.claims, *spec.values]:
        if getattr(item, "kind", "paper") == "paper":
            assert normalized(item.paper) in paper, f"{study}.{item.id}: not in {spec.paper}: {item.paper!r}"


def config_value(config: str, key: str):
    """A key's value and comment as the config file writes them."""
    found = {k: (v, note) for k, v, note in entry_values(CONF_DIR / config)}
    assert key in found, f"{config} has no {key}"
    return found[key]


@pytest.mark.parametrize(("paper", "quote", "config", "key", "value"), PAPER_VALUES)
def test_a_value_the_paper_names_matches_or_says_it_was_changed(paper, quote, config, key, value):
    if SEEDS.is_dir():
        assert normalized(quote) in normalized((SEEDS / paper).read_text()), quote
    written, note = config_value(config, key)
    tagged = tag_of(note)
    assert yaml.safe_load(written) == pytest.approx(value) or (tagged and tagged[0] == "changed from the paper"), (
        f"{config}: {key} = {written} differs from the paper's {value} without 'changed from the paper:'"
    )


def test_the_deviations_a_report_lists_are_tagged_values_of_the_study_configs():
    deviations = study_deviations(load_study(list_studies()["fish_speed"]))
    changed = {d.key for d in deviations if d.tag == "changed from the paper"}
    assert {"flow_speed_m_s", "integrator"} <= changed
    beaver = {d.key: d.tag for d in study_deviations(load_study(list_studies()["beaver_pitch"]))}
    assert "changed from the paper" not in beaver.values()  # the paper's slopes and loops (eq. 17-19)
    assert beaver["cob_above_com_m"] == "fitted" and beaver["disturbance_ratio"] == "chosen"
    assert all(d.config.split("/")[0] in ("robot", "task", "algo") for d in deviations)
    assert deviations[0].tag == "changed from the paper"  # the register lists the changes first


def test_a_tag_needs_its_word_at_a_clause_start():
    assert tag_of("the cabin's radius; chosen: its length follows") == (
        "chosen",
        "the cabin's radius; chosen: its length follows",
    )
    assert tag_of("fitted: to the paper's ≈ 5° joints")[0] == "fitted"
    assert tag_of("the paper's chosen value") is None


def test_the_register_shows_what_the_runs_used_where_a_study_set_a_tagged_key():
    written = study_deviations(load_study(list_studies()["fish_speed"]))
    runs = [{"robot": {"integrator": "backward_euler", "flow_speed_m_s": 0.06}, "task": {"amplitude_deg": a}}
            for a in (20, 30)]  # fmt: skip
    shown = {d.key: d for d in as_run(written, runs)}
    assert shown["integrator"].value == "backward_euler" and shown["integrator"].tag == SET_FOR_STUDY
    assert shown["integrator"].reason.startswith("the config's exact (changed from the paper): ")
    assert shown["amplitude_deg"].value == "20, 30" and shown["amplitude_deg"].tag == SET_FOR_STUDY
    assert shown["flow_speed_m_s"] == next(d for d in written if d.key == "flow_speed_m_s")  # as written: kept
    assert shown["mass_kg"].tag == "chosen"  # a key the runs' configs do not hold is kept as written
    assert [d.tag for d in as_run(written, [])] == [d.tag for d in written]  # no finished run: the config's
    assert written_equals("1.0e-3", 0.001) and written_equals("60.0", 60) and not written_equals("exact", 1.0)


def test_a_profile_s_report_lists_the_departures_of_the_entries_that_profile_ran(tmp_path):
    """fish_drqv2's cpu profile runs algo=drqv2_cpu; its report listed the full profile's drqv2 entry instead."""
    from bioswim.study import deviations_as_run

    spec = load_study(list_studies()["fish_drqv2"])
    listed = {d.config for d in deviations_as_run(tmp_path, spec, {"profile": "cpu"}, {})}
    assert "algo/drqv2_cpu.yaml" in listed and "algo/drqv2.yaml" not in listed


def test_a_value_an_entry_sets_over_its_base_is_listed_once_from_the_entry():
    """hexapod_water_pool sets the current over its base's: the base's copy was listed too, as set for the study."""
    listed = [(d.config, d.value, d.tag) for d in study_deviations(load_study(list_studies()["hexapod_path"]))
              if d.key == "current_speed_m_s"]  # fmt: skip
    assert listed == [("robot/hexapod_water_pool.yaml", "0.01", "chosen")]
