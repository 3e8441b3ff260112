"""System identification: recovery of known parameters, the CLI's outputs, and bad tables."""

import json
import subprocess
import sys

import lmfit
import numpy as np
import pandas as pd
import pytest

from bioswim.cli import main
from bioswim.config import CONF_DIR
from bioswim.fit.fin import fit_fin, quasi_static_gain
from bioswim.fit.synthesize import PAPER_VALUES, synthesize_drag, synthesize_fin, synthesize_thrust
from bioswim.fit.tables import FinTrace
from bioswim.fit.thrust_drag import fit_drag, fit_thrust

PARAMETER_SETS = [
    PAPER_VALUES,
    {**PAPER_VALUES, "lambda": 0.7, "Omega": 4.0, "Delta": 0.2, "omega0": 9.0, "xi": 0.8},
    {**PAPER_VALUES, "lambda": 0.3, "Omega": 8.0, "Delta": 0.4, "omega0": 16.0, "xi": 1.6},
]


def traces_of(table: pd.DataFrame) -> list[FinTrace]:
    return [
        FinTrace(str(run), rows["t"].to_numpy(), np.radians(rows["phi_c_deg"]), np.radians(rows["alpha_deg"]))
        for run, rows in table.groupby("run", sort=True)
    ]


@pytest.mark.parametrize("values", PARAMETER_SETS, ids=["paper", "soft", "stiff"])
def test_fin_parameters_are_recovered_from_noisy_traces(values):
    rng = np.random.default_rng(1)
    traces = traces_of(synthesize_fin(values, rng, noise_deg=0.5, duration_s=8.0))
    result = fit_fin(traces)
    for name in ("lambda", "Omega", "Delta", "omega0", "xi"):
        assert result.params[name]["value"] == pytest.approx(values[name], rel=0.05), name
        assert 0 < result.params[name]["stderr"] < 0.05 * values[name]
    assert np.degrees(result.residual_rms) == pytest.approx(0.5, rel=0.1)  # the fit leaves the noise


def test_quasi_static_gain_reads_lambda_from_settled_samples():
    traces = traces_of(synthesize_fin({**PAPER_VALUES, "lambda": 0.55}, np.random.default_rng(0), noise_deg=0.0))
    assert quasi_static_gain(traces) == pytest.approx(0.55, rel=1e-3)


@pytest.mark.parametrize("values", PARAMETER_SETS[1:], ids=["soft", "stiff"])
def test_thrust_and_drag_coefficients_are_recovered(values):
    rng = np.random.default_rng(2)
    fin = synthesize_fin(values, rng, duration_s=8.0)
    ct = {**values, "Ct": 0.02}["Ct"]
    assert fit_thrust(synthesize_thrust(fin, ct, rng)).params["Ct"]["value"] == pytest.approx(ct, rel=0.05)
    assert fit_drag(synthesize_drag(0.4, rng)).params["Cd"]["value"] == pytest.approx(0.4, rel=0.05)


@pytest.fixture(scope="module")
def synthesized(tmp_path_factory):
    folder = tmp_path_factory.mktemp("synth")
    assert main(["fit", "synthesize", "--out", str(folder), "--params", "Omega=6.5,Cd=0.3", "--seed", "3"]) == 0
    return folder


def test_fit_writes_fit_json_robot_yaml_and_a_figure_and_the_robot_runs(synthesized, tmp_path):
    out = tmp_path / "fin"
    assert main(["fit", "fin", str(synthesized / "traces.csv"), "--out", str(out)]) == 0
    fit = json.loads((out / "fit.json").read_text())
    assert set(fit["params"]) == {"lambda", "Omega", "Delta", "omega0", "xi"}
    assert set(fit["params"]["Omega"]) == {"value", "stderr", "min", "max"}
    assert fit["params"]["Omega"]["value"] == pytest.approx(6.5, rel=0.05)
    assert fit["n_samples"] == 18 * 1000 and fit["residual_rms"] > 0
    assert (out / "figure.png").stat().st_size > 0
    drag = tmp_path / "drag"
    assert (
        main(["fit", "drag", str(synthesized / "drag.csv"), "--out", str(drag), "--robot", str(out / "robot.yaml")])
        == 0
    )
    robot = (drag / "robot.yaml").read_text()
    assert "servo_speed_rad_s: 6.4" in robot or "servo_speed_rad_s: 6.5" in robot
    assert "fitted by `bioswim fit` on drag.csv" in robot
    study = tmp_path / "study"
    args = ["run", "study=fish_speed", "profile=smoke", f"robot={drag / 'robot.yaml'}", f"hydra.sweep.dir={study}"]
    assert main(args) == 0
    config = next((study / "runs").iterdir()) / "config.yaml"
    assert "drag_coefficient: 0.3" in config.read_text() or "drag_coefficient: 0.29" in config.read_text()


def test_thrust_fit_through_the_cli(synthesized, tmp_path):
    assert main(["fit", "thrust", str(synthesized / "thrust.csv"), "--out", str(tmp_path)]) == 0
    assert json.loads((tmp_path / "fit.json").read_text())["params"]["Ct"]["value"] == pytest.approx(12.9e-3, rel=0.05)


def test_a_fit_that_does_not_converge_is_exit_1_with_lmfits_message_and_writes_nothing(
    synthesized, tmp_path, monkeypatch, capsys
):
    real = lmfit.minimize

    def stalled(*args, **kwargs):
        result = real(*args, **{**kwargs, "max_nfev": 2})
        result.success = False
        return result

    monkeypatch.setattr(lmfit, "minimize", stalled)
    out = tmp_path / "fin"
    assert main(["fit", "fin", str(synthesized / "traces.csv"), "--out", str(out)]) == 1
    assert "did not converge" in capsys.readouterr().err
    assert not out.exists()


def fin_table(**changes) -> pd.DataFrame:
    t = np.arange(100) * 0.02
    command = 30.0 * np.sign(np.sin(2 * np.pi * 0.5 * t) + 1e-9)
    table = pd.DataFrame({"run": "a", "t": t, "phi_c_deg": command, "alpha_deg": 0.4 * command})
    for column, value in changes.items():
        table[column] = value
    return table


BAD_TABLES = {
    "missing_column": (lambda: fin_table().drop(columns="alpha_deg"), ["missing column alpha_deg"]),
    "non_numeric": (
        lambda: (
            fin_table()
            .astype({"alpha_deg": object})
            .assign(alpha_deg=lambda d: d["alpha_deg"].where(d.index != 7, "abc"))
        ),
        ["column alpha_deg", "row 9", "abc"],
    ),
    "nan": (
        lambda: fin_table().assign(phi_c_deg=lambda d: d["phi_c_deg"].where(d.index != 3, np.nan)),
        ["column phi_c_deg", "row 5"],
    ),
    "time_not_increasing": (
        lambda: fin_table().assign(t=lambda d: d["t"].where(d.index != 10, 0.0)),
        ["run a", "row 12", "does not increase"],
    ),
    "too_few_samples": (lambda: fin_table().iloc[:49], ["run a", "49 samples", "at least 50"]),
    "no_motion": (lambda: fin_table(alpha_deg=0.0), ["run a", "no motion"]),
}


@pytest.mark.parametrize("case", list(BAD_TABLES))
def test_bad_fin_table_is_one_line_exit_2_and_writes_nothing(case, tmp_path):
    make, pieces = BAD_TABLES[case]
    path = tmp_path / "traces.csv"
    make().to_csv(path, index=False)
    completed = subprocess.run(
        [sys.executable, "-m", "bioswim.cli", "fit", "fin", str(path), "--out", str(tmp_path / "out")],
        capture_output=True,
        text=True,
    )
    lines = completed.stderr.strip().splitlines()
    assert completed.returncode == 2, completed.stderr
    assert len(lines) == 1 and lines[0].startswith("bioswim: error:") and str(path) in lines[0]
    for piece in pieces:
        assert piece in lines[0]
    assert not (tmp_path / "out").exists()


def test_empty_file_is_bad_input(tmp_path, capsys):
    path = tmp_path / "thrust.csv"
    path.write_text("")
    assert main(["fit", "thrust", str(path), "--out", str(tmp_path / "out")]) == 2
    assert "empty" in capsys.readouterr().err
    assert not (tmp_path / "out").exists()


def test_fit_refuses_a_base_robot_without_the_fitted_key(synthesized, tmp_path, capsys):
    """D9 of issue 23: a µBot entry has no drag_coefficient; the fit would write a robot.yaml without its value."""
    out = tmp_path / "fitted"
    ubot = CONF_DIR / "robot" / "ubot_rect.yaml"
    assert main(["fit", "drag", str(synthesized / "drag.csv"), "--out", str(out), "--robot", str(ubot)]) == 2
    assert "no drag_coefficient to hold the fitted value" in capsys.readouterr().err
    assert not out.exists()


def test_fit_refuses_an_out_that_is_a_file(synthesized, tmp_path, capsys):
    taken = tmp_path / "taken"
    taken.write_text("not a folder")
    assert main(["fit", "drag", str(synthesized / "drag.csv"), "--out", str(taken)]) == 2
    assert "a file, not a folder" in capsys.readouterr().err
    assert taken.read_text() == "not a folder"


def test_fit_refuses_a_fin_table_without_run_ids_and_cells_beyond_any_reading(synthesized, tmp_path, capsys):
    """D13 of issue 23: both ended in tracebacks inside the fit."""
    traces = pd.read_csv(synthesized / "traces.csv").assign(run=np.nan)
    traces.to_csv(tmp_path / "no_runs.csv", index=False)
    assert main(["fit", "fin", str(tmp_path / "no_runs.csv"), "--out", str(tmp_path / "a")]) == 2
    assert "column run is empty" in capsys.readouterr().err
    drag = pd.read_csv(synthesized / "drag.csv")
    drag.loc[0, "drag_n"] = 1e308
    drag.to_csv(tmp_path / "huge.csv", index=False)
    assert main(["fit", "drag", str(tmp_path / "huge.csv"), "--out", str(tmp_path / "b")]) == 2
    assert "beyond ±1e+06" in capsys.readouterr().err
    assert not (tmp_path / "a").exists() and not (tmp_path / "b").exists()


def test_fit_refuses_to_replace_an_earlier_fit_unless_forced(synthesized, tmp_path, capsys):
    out = tmp_path / "drag"
    args = ["fit", "drag", str(synthesized / "drag.csv"), "--out", str(out)]
    assert main(args) == 0
    written = {path.name: path.read_bytes() for path in out.iterdir()}
    (out / "fit.json").write_text("my edits\n")
    capsys.readouterr()
    assert main(args) == 2
    error = capsys.readouterr().err
    assert error.startswith("bioswim: error: --out") and "fit.json" in error and "--force" in error
    assert (out / "fit.json").read_text() == "my edits\n"
    assert main([*args, "--force"]) == 0
    assert {path.name: path.read_bytes() for path in out.iterdir()} == written


def test_synthesize_refuses_a_seed_numpy_cannot_take_and_its_own_tables_unless_forced(synthesized, capsys):
    assert main(["fit", "synthesize", "--out", str(synthesized / "new"), "--seed", "-1"]) == 2
    assert "--seed -1: expected an integer from 0 to 2**32 - 1" in capsys.readouterr().err
    assert not (synthesized / "new").exists()
    assert main(["fit", "synthesize", "--out", str(synthesized)]) == 2
    assert "already holds traces.csv, thrust.csv, drag.csv" in capsys.readouterr().err
