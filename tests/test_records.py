"""Run records are written atomically and read back safely."""

import json
import os

import numpy as np
import pandas as pd
import pytest

from bioswim.errors import ConfigError
from bioswim.records import (
    config_hash,
    finished_config_hash,
    loaded_result,
    read_plan,
    read_result,
    write_atomic,
    write_result,
    write_series,
)


def test_a_write_that_fails_leaves_the_old_file_and_no_temporary(tmp_path, monkeypatch):
    target = tmp_path / "result.json"
    write_atomic(target, "old")

    def broken_replace(src, dst):
        raise OSError("disk full")

    monkeypatch.setattr(os, "replace", broken_replace)
    with pytest.raises(OSError, match="disk full"):
        write_atomic(target, "new")
    assert target.read_text() == "old"
    assert [p.name for p in tmp_path.iterdir()] == ["result.json"]


def test_result_round_trip_and_finished_hash_only_when_ok(tmp_path):
    assert finished_config_hash(tmp_path) is None
    write_result(tmp_path, {"status": "ok", "config_hash": "abc", "metrics": {"v": np.float64(0.5), "n": float("nan")}})
    result = read_result(tmp_path)
    assert result["metrics"] == {"v": 0.5, "n": None}
    assert finished_config_hash(tmp_path) == "abc"
    write_result(tmp_path, {"status": "failed", "config_hash": "abc", "metrics": {}})
    assert finished_config_hash(tmp_path) is None


def test_unreadable_or_partial_results_count_as_absent(tmp_path):
    (tmp_path / "result.json").write_text('{"status": "ok", "config_')
    assert read_result(tmp_path) is None
    assert read_result(tmp_path / "missing") is None


def test_config_hash_depends_on_content_not_key_order():
    assert config_hash({"a": 1, "b": {"c": 2}}) == config_hash({"b": {"c": 2}, "a": 1})
    assert config_hash({"a": 1}) != config_hash({"a": 2})


def test_series_are_written_at_full_precision(tmp_path):
    write_series(tmp_path / "m.csv", {"t": np.array([0.1, 0.2]), "x": np.array([1 / 3, 2.0])})
    lines = (tmp_path / "m.csv").read_text().splitlines()
    assert lines == ["t,x", "0.1,0.3333333333333333", "0.2,2.0"]


def test_series_keep_integers_as_integers_quote_text_and_read_float32_back_exactly(tmp_path):
    single = np.array([0.1, 1 / 3], dtype=np.float32)
    columns = {"step": np.array([0, 1]), "label": np.array(["a, b", 'say "hi"']), "x": single}
    write_series(tmp_path / "m.csv", columns)
    assert (tmp_path / "m.csv").read_text().splitlines()[1].startswith('0,"a, b",')
    frame = pd.read_csv(tmp_path / "m.csv")
    assert frame["step"].dtype.kind == "i" and list(frame["label"]) == ["a, b", 'say "hi"']
    assert frame["x"].tolist() == single.astype(float).tolist()


def finished_run(tmp_path):
    """A run folder with its config.yaml and an ok result.json, as a run leaves them."""
    (tmp_path / "config.yaml").write_text("robot:\n  mass_kg: 3.1\n")
    write_result(tmp_path, {"status": "ok", "seed": 0, "config_hash": "abc", "metrics": {"speed": 0.25}})
    return json.loads((tmp_path / "result.json").read_text())


def test_a_result_carries_its_checksum_and_its_configs_digest(tmp_path):
    record = finished_run(tmp_path)
    assert set(record) >= {"checksum", "config_file_digest"}
    assert loaded_result(tmp_path) == (record, None)


@pytest.mark.parametrize(
    ("edit", "problem"),
    [
        (lambda d: d["metrics"].update(speed=float("nan")), "checksum does not match"),  # a NaN that holds a claim
        (lambda d: d["metrics"].update(speed=9.0), "checksum does not match"),
        (lambda d: d.update(metrics=5), "metrics or params are not a mapping"),
        (lambda d: d.update(status="great"), "not a run record"),
    ],
)
def test_an_edited_result_is_not_trusted_and_says_why(tmp_path, edit, problem):
    record = finished_run(tmp_path)
    edit(record)
    (tmp_path / "result.json").write_text(json.dumps(record))
    result, why = loaded_result(tmp_path)
    assert result is None and problem in why
    assert read_result(tmp_path) is None and finished_config_hash(tmp_path) is None  # so a rerun runs it again


def test_an_edited_config_is_noticed(tmp_path):
    finished_run(tmp_path)
    (tmp_path / "config.yaml").write_text("robot:\n  mass_kg: 9.9\n")
    assert "config.yaml was edited" in loaded_result(tmp_path)[1]
    (tmp_path / "config.yaml").unlink()
    assert "config.yaml was edited or removed" in loaded_result(tmp_path)[1]


def test_a_record_from_before_checksums_is_still_read(tmp_path):
    (tmp_path / "result.json").write_text(json.dumps({"status": "ok", "config_hash": "abc", "metrics": {"x": 1.0}}))
    assert loaded_result(tmp_path)[1] is None and finished_config_hash(tmp_path) == "abc"


@pytest.mark.parametrize(
    ("plan", "problem"),
    [
        ({"study": "s", "profile": "full", "keys": []}, "runs must be a list"),
        ({"study": "s", "profile": "full", "keys": [], "runs": 5}, "runs must be a list"),
        ({"study": "s", "profile": "full", "keys": [], "runs": [1, 2]}, "runs must be run folder names"),
        ([1, 2], "a JSON object"),
        ("{", "not a bioswim sweep record"),
    ],
)
def test_a_damaged_sweep_record_is_one_line(tmp_path, plan, problem):
    (tmp_path / "sweep.json").write_text(plan if isinstance(plan, str) else json.dumps(plan))
    with pytest.raises(ConfigError, match=problem):
        read_plan(tmp_path)


def test_a_run_name_splits_into_its_key_value_parts_keeping_a_values_commas():
    from bioswim.records import name_parts
    from bioswim.study import params_of_name

    name = "algo=ppo,evaluate.frequencies_hz=[0.5,1.4],seed=3"
    assert name_parts(name) == ["algo=ppo", "evaluate.frequencies_hz=[0.5,1.4]", "seed=3"]
    assert params_of_name(name) == {"algo": "ppo", "evaluate.frequencies_hz": [0.5, 1.4], "seed": 3}
