"""Run records are written atomically and read back safely."""

import os

import numpy as np
import pytest

from bioswim.records import config_hash, finished_config_hash, read_result, write_atomic, write_result, write_series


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
