"""Physics of the underwater hexapod's 4-DOF model (seed 002) against what the equations say."""

import math

import numpy as np
import pytest
from omegaconf import OmegaConf

from bioswim.config import CONF_DIR, validate_component
from bioswim.entries import make_robot
from bioswim.robots.divergence import Diverged


def terminal_speed(thrust: float, linear: float, quadratic: float) -> float:
    """The speed where linear + quadratic damping balance a constant force (positive force)."""
    return (-linear + math.sqrt(linear**2 + 4.0 * quadratic * thrust)) / (2.0 * quadratic)


def test_zero_thrust_decays_to_rest_and_energy_never_grows():
    robot = make_robot("hexapod_water", net_buoyancy_n=0.0)
    robot.reset(pose=(0.0, 0.0, 1.0, 0.3))
    robot.set_body_velocity(np.array([0.1, 0.05, 0.03, 0.5]))
    energies = [robot.kinetic_energy()]
    for _ in range(600):
        robot.step(np.zeros(4), 10)
        energies.append(robot.kinetic_energy())
    assert np.all(np.diff(energies) <= 1e-15)
    assert np.max(np.abs(robot.body_velocity())) < 1e-3


def test_coriolis_term_conserves_kinetic_energy_without_damping():
    names = [
        "linear_damping_surge_n_s_m",
        "linear_damping_sway_n_s_m",
        "linear_damping_heave_n_s_m",
        "linear_damping_yaw_n_m_s",
        "quadratic_damping_surge_n_s2_m2",
        "quadratic_damping_sway_n_s2_m2",
        "quadratic_damping_heave_n_s2_m2",
        "quadratic_damping_yaw_n_m_s2",
    ]
    robot = make_robot("hexapod_water", net_buoyancy_n=0.0, **dict.fromkeys(names, 0.0))
    robot.reset(pose=(0.0, 0.0, 1.0, 0.0))
    robot.set_body_velocity(np.array([0.1, 0.05, 0.02, 0.3]))
    start = robot.kinetic_energy()
    robot.step(np.zeros(4), 2000)
    assert robot.kinetic_energy() == pytest.approx(start, rel=1e-8)
    assert np.abs(robot.body_velocity()[1]) > 1e-3  # the energy did move between the degrees of freedom


def test_pure_surge_thrust_gives_no_sway_no_yaw_and_the_terminal_speed():
    robot = make_robot("hexapod_water", net_buoyancy_n=0.0)
    robot.reset(pose=(0.0, 0.0, 0.5, 0.2))
    robot.step(np.array([0.2, 0.0, 0.0, 0.0]), 3000)
    u, v, w, r = robot.body_velocity()
    assert (v, w, r) == (0.0, 0.0, 0.0)
    assert robot.heading() == pytest.approx(0.2, abs=1e-15)
    assert u == pytest.approx(terminal_speed(0.2, 1.0, 12.5), rel=1e-6)
    x, y = robot.position()
    assert y / x == pytest.approx(math.tan(0.2), rel=1e-9)  # J(ψ): the body moves along its heading


def test_full_thrust_speeds_are_those_the_config_promises():
    robot = make_robot("hexapod_water")
    robot.step(np.array([10.0, 0.0, 0.0, 0.0]), 2000)  # clipped to 0.3 N
    assert robot.applied_thrust()[0] == 0.3
    assert robot.body_velocity()[0] == pytest.approx(terminal_speed(0.3, 1.0, 12.5), rel=1e-6)
    assert 0.09 < robot.body_velocity()[0] < 0.13
    robot.reset(pose=(0.0, 0.0, 5.0, 0.0))
    robot.step(np.array([0.0, 0.0, 1.0, 0.0]), 2000)  # down, against the 0.05 N of buoyancy
    assert robot.body_velocity()[2] == pytest.approx(terminal_speed(0.35, 2.0, 37.5), rel=1e-6)
    assert 0.05 < robot.body_velocity()[2] < 0.08


def test_thrust_is_clipped_per_degree_of_freedom():
    robot = make_robot("hexapod_water")
    robot.step(np.array([-5.0, 5.0, -5.0, 5.0]))
    np.testing.assert_array_equal(robot.applied_thrust(), [-0.3, 0.15, -0.4, 0.04])


def test_buoyant_robot_stops_at_the_surface():
    robot = make_robot("hexapod_water", net_buoyancy_n=0.05)
    robot.reset(pose=(0.0, 0.0, 0.2, 0.0))
    depths = []
    for _ in range(300):
        robot.step(np.array([0.0, 0.0, -0.4, 0.0]), 5)  # full upward thrust
        depths.append(robot.depth())
    assert min(depths) == 0.0
    assert robot.depth() == 0.0
    assert robot.body_velocity()[2] == 0.0


def test_yaw_moment_turns_and_the_heading_stays_wrapped():
    robot = make_robot("hexapod_water")
    robot.step(np.array([0.0, 0.0, 0.0, 0.04]), 3000)
    assert -math.pi < robot.heading() <= math.pi
    assert robot.body_velocity()[3] == pytest.approx(terminal_speed(0.04, 0.02, 0.01), rel=1e-6)
    assert robot.time_s() == pytest.approx(30.0)


def test_non_finite_thrust_or_runaway_speed_raises_diverged():
    robot = make_robot("hexapod_water")
    with pytest.raises(Diverged):
        robot.step(np.array([math.nan, 0.0, 0.0, 0.0]))
    robot.reset(pose=(0.0, 0.0, 1.0, 0.0))
    robot.set_body_velocity(np.array([50.0, 0.0, 0.0, 0.0]))
    with pytest.raises(Diverged):
        robot.step(np.zeros(4))


def test_config_file_validates_and_builds_the_default_robot():
    node = OmegaConf.to_container(OmegaConf.load(CONF_DIR / "robot" / "hexapod_water.yaml"))
    params = validate_component("robot", node)
    default = make_robot("hexapod_water")
    built = make_robot("hexapod_water", **params)
    np.testing.assert_array_equal(built.mass_matrix, default.mass_matrix)
    np.testing.assert_array_equal(built.thrust_limit, default.thrust_limit)
    lines = (CONF_DIR / "robot" / "hexapod_water.yaml").read_text().splitlines()
    keyed = [line for line in lines if line and not line.startswith(("#", "_target_"))]
    assert all("  # " in line for line in keyed)  # every key says where its value comes from


def test_with_no_thrust_the_body_drifts_with_the_current():
    """The damping acts on the velocity through the water: at rest in it, the body moves over ground at V_c."""
    current = 0.02 * np.array([math.cos(math.radians(-30.0)), math.sin(math.radians(-30.0))])
    robot = make_robot("hexapod_water_pool", net_buoyancy_n=0.0, current_speed_m_s=0.02, current_heading_deg=-30.0)
    robot.reset(pose=(0.0, 0.0, 0.5, 0.7))  # heading 0.7 rad: the current is seen obliquely in the body frame
    robot.step(np.zeros(4), 6000)  # 60 s: many damping time constants
    start = robot.position()
    robot.step(np.zeros(4), 100)
    np.testing.assert_allclose((robot.position() - start) / 1.0, current, atol=1e-4)
    assert robot.heading() == pytest.approx(0.7, abs=1e-9)  # a uniform current turns nothing


def test_the_thrust_pulse_averages_to_the_command():
    """Over whole stroke cycles the pulsing thrust gives the still-thrust run's mean force: the same impulse."""
    names = [f"quadratic_damping_{axis}_n_s2_m2" for axis in ("surge", "sway", "heave")]
    undamped = {name: 0.0 for name in names} | {"linear_damping_surge_n_s_m": 0.0, "net_buoyancy_n": 0.0}
    momentum = []
    for ripple in (0.0, 0.5):
        robot = make_robot("hexapod_water", **undamped, thrust_ripple_fraction=ripple, paddle_frequency_hz=2.0)
        robot.reset(pose=(0.0, 0.0, 0.5, 0.0))
        robot.step(np.array([0.2, 0.0, 0.0, 0.0]), 200)  # 2 s: four whole cycles at 2 Hz
        momentum.append(robot.body_velocity()[0] * robot.mass_matrix[0])
    assert momentum[0] == pytest.approx(0.2 * 2.0, rel=1e-9)  # no damping: impulse = force × time
    assert momentum[1] == pytest.approx(momentum[0], rel=1e-3)


def test_the_yaw_rate_sensor_is_noisy_around_the_true_rate_and_seeded():
    robot = make_robot("hexapod_water_pool")
    robot.reset(np.random.default_rng(4), pose=(0.0, 0.0, 0.5, 0.0))
    robot.set_body_velocity(np.array([0.0, 0.0, 0.0, 0.3]))
    readings = np.array([robot.measured_yaw_rate() for _ in range(4000)])
    assert readings.mean() == pytest.approx(0.3, abs=3 * robot.yaw_rate_noise_rad_s / math.sqrt(4000))
    assert readings.std() == pytest.approx(robot.yaw_rate_noise_rad_s, rel=0.05)
    robot.reset(np.random.default_rng(4), pose=(0.0, 0.0, 0.5, 0.0))
    robot.set_body_velocity(np.array([0.0, 0.0, 0.0, 0.3]))
    assert robot.measured_yaw_rate() == readings[0]
    still = make_robot("hexapod_water")  # the default sensor is ideal
    still.set_body_velocity(np.array([0.0, 0.0, 0.0, 0.3]))
    assert still.measured_yaw_rate() == 0.3


def test_an_open_current_heading_is_drawn_per_seed():
    robot = make_robot("hexapod_water_pool")
    headings = []
    for seed in (0, 1, 0):
        robot.reset(np.random.default_rng(seed))
        headings.append(math.atan2(robot.current_m_s[1], robot.current_m_s[0]))
        assert math.hypot(*robot.current_m_s) == pytest.approx(robot.current_speed_m_s)
    assert headings[0] == headings[2] != headings[1]
