"""The MuJoCo fish's bench recordings against what its physics says, and the ODE twin fitted to them."""

import math

import numpy as np
import pytest

from bioswim.algos.twin_fit import OdeTwinFit
from bioswim.entries import make_algo, make_robot, make_task
from bioswim.errors import ConfigError
from bioswim.fit.recordings import held_body_recordings, held_body_run, surge_mass_kg, towed_drag
from bioswim.robots.fish_mujoco import ROOT


@pytest.fixture(scope="module")
def fish():
    return make_robot("fish_mujoco")


def test_a_held_body_with_its_fin_at_rest_feels_the_flows_drag_and_does_not_move(fish):
    trace, force = held_body_run(fish, 0.0, 1.0, 4.0)
    assert np.all(trace["alpha_deg"] == 0.0)
    assert fish.data.qpos[ROOT] == 0.0 and fish.data.qvel[ROOT] == 0.0
    fish.reset()
    assert force == pytest.approx(fish.water_force_n(), rel=1e-6)  # the drag at rest in the flow, all along


def test_a_slow_square_wave_holds_the_fin_across_the_flow_and_a_faster_one_pushes_upstream(fish):
    trace, slow = held_body_run(fish, 40.0, 0.2, 6.0)
    settled = trace["t"].between(2.0, 2.4)  # the last 0.4 s of the first half-period (+Φ from 0 s to 2.5 s)
    fin, command = trace.loc[settled, "alpha_deg"], trace.loc[settled, "phi_c_deg"]
    assert np.all((0.9 * command < fin) & (fin < command))  # on the command, pushed back a little by the flow
    _, at_rest = held_body_run(fish, 0.0, 0.2, 6.0)
    _, fast = held_body_run(fish, 40.0, 1.2, 6.0)
    assert slow < at_rest < fast  # a fin held across the flow is a plate that adds drag; flapping it adds thrust


def test_thrust_grows_with_frequency_and_amplitude(fish):
    _, table = held_body_recordings(fish, (20.0, 40.0), (0.4, 0.8, 1.2), 6.0)
    by_amplitude = table["thrust_n"].to_numpy().reshape(2, 3)
    assert np.all(np.diff(by_amplitude, axis=1) > 0) and np.all(by_amplitude[1] > by_amplitude[0])
    slowest = table["alpha_max_deg"].to_numpy().reshape(2, 3)[:, 0]
    assert np.all(slowest > [20.0, 40.0])  # the lightly damped fin overshoots each switch of the command


def test_towed_drag_is_zero_at_rest_in_the_water_and_about_quadratic(fish):
    table = towed_drag(fish, [0.0, 0.1, 0.2])
    drag = table["drag_n"].to_numpy()
    assert drag[0] == pytest.approx(0.0, abs=1e-12)
    assert 3.5 < drag[2] / drag[1] < 4.0  # quadratic, less a small linear (viscous) part


def test_surge_mass_is_the_fish_with_the_water_it_carries(fish):
    assert surge_mass_kg(fish) == pytest.approx(sum(fish.model.body_mass))
    assert surge_mass_kg(fish) > fish.mass_kg


def fin_natural_frequency(fish) -> float:
    """√(k / I) of the fin link about its hinge: its inertia about its centre (with added mass), plus m d²."""
    body = fish.model.jnt_bodyid[2]
    lever = float(np.linalg.norm(fish.model.body_ipos[body]))
    inertia = fish.model.body_inertia[body][2] + fish.model.body_mass[body] * lever**2
    return math.sqrt(fish.model.jnt_stiffness[2] / inertia)


@pytest.mark.parametrize("stiffness", [2.8e-3, 1.0e-2])
def test_the_twin_fitted_to_the_recordings_finds_the_fins_resonance_and_the_drag(stiffness):
    fish = make_robot("fish_mujoco", tail_stiffness_nm_per_rad=stiffness)
    algo = make_algo("ode_twin_fit", record_s=4.0)
    twin, metrics, overlay = algo.fit_twin(fish, 0.02)
    assert metrics["omega0_fitted"] == pytest.approx(fin_natural_frequency(fish), rel=0.1)
    assert metrics["lambda_fitted"] == pytest.approx(1.0, abs=0.05)  # the fin link follows the servo at rest
    drag = towed_drag(fish, [0.1, 0.2])["drag_n"].to_numpy()
    assert metrics["Cd_fitted"] == pytest.approx((drag[1] - drag[0]) / (0.2**2 - 0.1**2), rel=0.1)
    assert twin.mass_kg == surge_mass_kg(fish)
    assert list(overlay) == ["t_s", "command_deg", "fin_measured_deg", "fin_fitted_deg"]


def test_the_run_compares_the_two_fishes_best_frequencies():
    fish = make_robot("fish_mujoco")
    task = make_task("swim_speed", robot=fish, robot_entry="fish_mujoco", amplitude_deg=40.0, episode_s=6.0,
                     transient_s=3.0)  # fmt: skip
    algo = make_algo("ode_twin_fit", record_s=4.0, sweep_low_hz=1.0, sweep_high_hz=2.5, sweep_step_hz=0.5)
    metrics, tables = algo.execute(task, 0, None)
    sweep = tables["sweep"]
    assert list(sweep["frequency_hz"]) == [1.0, 1.5, 2.0, 2.5] * 2
    for model, best in (("mujoco", "mujoco_best_frequency_hz"), ("ode_twin", "twin_best_frequency_hz")):
        rows = sweep["model"] == model
        assert metrics[best] == sweep["frequency_hz"][rows][np.argmax(sweep["mean_speed"][rows])]
    gap = metrics["twin_best_frequency_hz"] - metrics["mujoco_best_frequency_hz"]
    assert metrics["best_frequency_gap_hz"] == abs(gap)


def test_only_a_fish_with_a_bench_and_a_rising_grid_are_allowed():
    values = {"sweep_low_hz": 0.5, "sweep_high_hz": 6.0}
    with pytest.raises(ConfigError, match="allowed robots: fish_mujoco"):
        OdeTwinFit.check_config(values, {"fin_gain": 0.46})
    with pytest.raises(ConfigError, match="sweep_high_hz"):
        OdeTwinFit.check_config({"sweep_low_hz": 2.0, "sweep_high_hz": 1.0}, {"drag_model": "slender_body"})


def test_the_held_fins_thrust_falls_as_the_water_past_it_speeds_up():
    """Eq. 5's thrust does not depend on the speed; the MuJoCo fin's does: what a twin fitted on the bench misses."""
    thrusts = []
    for flow in (0.0, 0.06, 0.125):
        fish = make_robot("fish_mujoco", flow_speed_m_s=flow)
        thrusts.append(held_body_run(fish, 40.0, 1.8, 4.0)[1] - held_body_run(fish, 0.0, 1.8, 4.0)[1])
    assert thrusts[0] > thrusts[1] > thrusts[2] > 0.0
