"""The beaver's identification (seed 000, §3.2): its residuals, the fitted default robot, and `bioswim fit beaver`."""

import json

import numpy as np
import pytest
import yaml

from bioswim.cli import main
from bioswim.config import CONF_DIR
from bioswim.entries import make_robot
from bioswim.fit.beaver import (
    FIT_PARAMETERS,
    PAPER_RANGES_DEG,
    OpenLoop,
    observation_residuals,
    open_loop,
    prior_residuals,
    starting_points,
)

TOLERANCE = 0.25  # the issue's: the fitted model's open-loop ranges within ±25% of the paper's


def swims_with(ranges: dict[str, tuple[float, float]], speeds: dict[str, float]) -> dict[str, OpenLoop]:
    """Hand-made test swims whose pitch spans the given ranges."""
    return {
        gait: OpenLoop(np.array([low, 0.5 * (low + high), high]), speeds[gait]) for gait, (low, high) in ranges.items()
    }


def test_the_residuals_are_the_range_ends_off_the_papers_and_the_speed_order():
    at_paper = swims_with(PAPER_RANGES_DEG, {"synchronous": 0.07, "alternate": 0.06})
    np.testing.assert_allclose(observation_residuals(at_paper), 0.0)
    shifted = swims_with(
        {"synchronous": (-1.0, 16.0), "alternate": (-1.0, 18.0)}, {"synchronous": 0.05, "alternate": 0.055}
    )
    residual = observation_residuals(shifted)
    np.testing.assert_allclose(residual[:4], [2.0, 0.0, 0.0, 2.0])
    assert residual[4] == pytest.approx(0.005 / (0.1 * 0.05))  # alternate 10% faster weighs as 1°


def test_the_prior_pulls_each_parameter_toward_its_chosen_value():
    priors = {key: prior for key, (_, _, prior) in FIT_PARAMETERS.items()}
    np.testing.assert_allclose(prior_residuals(priors), 0.0)
    for key, (low, high, prior) in FIT_PARAMETERS.items():
        assert low < prior < high, key
        moved = prior_residuals({**priors, key: high})
        assert moved[list(FIT_PARAMETERS).index(key)] == pytest.approx((high - prior) / (high - low))
    points = starting_points(3)
    assert points[0] == priors and all(low <= points[2][k] <= high for k, (low, high, _) in FIT_PARAMETERS.items())


def test_the_default_beaver_pitches_open_loop_as_the_papers_robot():
    """conf/robot/beaver.yaml's fitted robot, in the paper's test of its plain gaits: ranges within ±25%."""
    for gait, swim in open_loop().items():
        low, high = swim.range_deg
        paper_low, paper_high = PAPER_RANGES_DEG[gait]
        span = paper_high - paper_low
        assert abs((high - low) - span) <= TOLERANCE * span, (gait, swim.range_deg)
        assert abs(low - paper_low) <= TOLERANCE * span and abs(high - paper_high) <= TOLERANCE * span, gait
        assert swim.speed_m_s > 0.01


def test_the_default_beaver_is_the_fitted_one():
    lines = {line.split(":")[0]: line for line in (CONF_DIR / "robot" / "beaver.yaml").read_text().splitlines()}
    for key, (low, high, _) in FIT_PARAMETERS.items():
        assert "fitted" in lines[key] and "bioswim fit" in lines[key], key
        value = yaml.safe_load(lines[key])[key]
        assert low <= value <= high, key


def test_fit_beaver_writes_the_fit_its_robot_entry_and_figure(tmp_path, capsys):
    out = tmp_path / "fit"
    assert main(["fit", "beaver", "--out", str(out), "--starts", "1", "--max-evals", "2"]) == 0
    fit = json.loads((out / "fit.json").read_text())
    assert set(fit["params"]) == set(FIT_PARAMETERS)
    assert set(fit["observed"]) == {"synchronous", "alternate"}
    assert fit["observed"]["alternate"]["paper_range_deg"] == [-1.0, 16.0]
    entry = yaml.safe_load((out / "robot.yaml").read_text())
    robot = make_robot("beaver", **{key: entry[key] for key in FIT_PARAMETERS})
    assert robot.cob_above_com_m == entry["cob_above_com_m"]
    assert (out / "figure.png").stat().st_size > 1000
    assert "synchronous: pitch [" in capsys.readouterr().out


@pytest.mark.parametrize("arguments", [["--starts", "0"], ["--max-evals", "0"]])
def test_fit_beaver_rejects_bad_counts_and_writes_nothing(tmp_path, capsys, arguments):
    out = tmp_path / "fit"
    assert main(["fit", "beaver", "--out", str(out), *arguments]) == 2
    assert not out.exists()
    assert "must be at least 1" in capsys.readouterr().err
