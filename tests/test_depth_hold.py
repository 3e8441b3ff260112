"""The underwater hexapod's depth task: its profile, physics readouts and reward, and the PID that flies it."""

import numpy as np
import pytest

from bioswim.algos.missions import DepthMission
from bioswim.entries import make_robot, make_task
from bioswim.evaluate.episodes import run_episode
from bioswim.tasks.depth_hold import DepthProfile


def depth_task(**overrides):
    return make_task("depth_hold", make_robot("hexapod_water"), robot_entry="hexapod_water", **overrides)


def test_the_profile_steps_down_at_the_dive_and_up_at_the_surfacing():
    profile = DepthProfile(0.1, 0.5, 0.1, dive_at_s=5.0, surface_at_s=35.0)
    assert [profile.commanded(t) for t in (0.0, 4.99, 5.0, 34.9, 35.0, 60.0)] == [0.1, 0.1, 0.5, 0.5, 0.1, 0.1]


def test_the_profile_s_metrics_read_a_hand_made_series():
    profile = DepthProfile(0.1, 0.5, 0.1, dive_at_s=5.0, surface_at_s=35.0)
    t = np.arange(0.0, 55.0, 0.05)
    z = np.array([profile.commanded(s) for s in t])  # a perfect follower...
    z[(t > 25.0) & (t < 26.0)] += 0.015  # ...off by 1.5 cm for a second of the hold's second half
    z = np.where((t >= 5.0) & (t < 15.0), 0.1 + 0.04 * (t - 5.0), z)  # a 0.04 m/s dive, reaching 0.5 m at 15 s
    metrics = profile.metrics(t, z)
    assert metrics["hold_error_m"] == pytest.approx(0.015)
    assert metrics["descent_speed_m_s"] == pytest.approx(0.04, rel=0.02)
    assert metrics["min_depth_after_surfacing_m"] == pytest.approx(0.1)


def test_with_no_thrust_the_positive_net_buoyancy_floats_it_up_to_the_surface():
    task = depth_task()
    observation, _ = task.reset(seed=0)
    assert observation[2] == pytest.approx(0.1)  # at the start depth, at rest
    depths = []
    for _ in range(400):  # 20 s
        observation, reward, _, _, _ = task.step(np.zeros(1, dtype=np.float32))
        depths.append(float(observation[2]))
        assert reward == pytest.approx(-abs(float(observation[0])))  # −|z_d − z|
    assert np.all(np.diff(depths) <= 1e-12) and depths[-1] == 0.0  # it rises and stops at the surface


def test_full_heave_thrust_sinks_it_at_the_terminal_speed_of_its_heave_drag():
    task = depth_task(episode_s=30.0)
    robot = task.robot
    task.reset(seed=0)
    for _ in range(400):
        task.step(np.ones(1, dtype=np.float32))
    w = float(robot.body_velocity()[2])
    net = robot.thrust_limit[2] - robot.net_buoyancy_n  # down-force less buoyancy = linear + quadratic drag
    linear, quadratic = robot.linear_damping[2], robot.quadratic_damping[2]
    assert w == pytest.approx((-linear + np.sqrt(linear**2 + 4 * quadratic * net)) / (2 * quadratic), rel=1e-3)


def test_the_pid_dives_holds_and_surfaces_through_the_task():
    task = depth_task()
    metrics, tables = DepthMission(depth_gains=None).execute(task, seed=0, run_dir=None)
    series = tables["metrics"]
    assert metrics["hold_error_m"] <= 0.02
    assert 0.04 <= metrics["descent_speed_m_s"] <= 0.08
    assert np.all(series["z"] >= 0.0)
    assert metrics["min_depth_after_surfacing_m"] > 0.0  # it did not shoot up to the surface
    assert len(series["t"]) == task.episode_steps and series["t"][0] == 0.0  # a row per step, from its start


def test_a_surfacing_before_the_dive_is_refused():
    from bioswim.tasks.depth_hold import DepthHold

    with pytest.raises(ValueError, match=r"task\.surface_at_s=3 must come after task\.dive_at_s=5"):
        DepthHold.check_config(
            {"surface_at_s": 3.0, "dive_at_s": 5.0, "control_dt_s": 0.05},
            {"thrust_limit_heave_n": 1, "timestep_s": 0.01},
        )


def test_a_random_policy_episode_is_recorded_with_the_profile_s_columns():
    task = depth_task(episode_s=2.0)
    rng = np.random.default_rng(0)
    metrics, series = run_episode(task, lambda _: rng.uniform(-1, 1, 1).astype(np.float32), seed=1)
    assert set(series) == {"t", "z", "z_d", "w", "tau_z"} and len(series["t"]) == 40
    assert np.all(np.abs(series["tau_z"]) <= task.heave_limit_n)
    assert "episode_return" in metrics


def test_a_series_that_never_dives_has_no_descent_speed_rather_than_a_nan():
    profile = DepthProfile(0.1, 0.5, 0.1, dive_at_s=5.0, surface_at_s=35.0)
    t = np.arange(0.0, 55.0, 0.05)
    metrics = profile.metrics(t, np.zeros_like(t))  # it floated at the surface throughout
    assert metrics["descent_speed_m_s"] is None  # undefined; a NaN would mark the run diverged
    assert metrics["hold_error_m"] == pytest.approx(0.5)
    short = profile.metrics(t[t < 10.0], np.full((t < 10.0).sum(), 0.1))  # an episode over before the hold
    assert short["hold_error_m"] is None and short["min_depth_after_surfacing_m"] is None
