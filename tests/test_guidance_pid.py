"""PID, angle wrapping, LOS guidance and the underwater hexapod's pilots (seed 002)."""

import math
import time

import numpy as np
import pytest

from bioswim.control.guidance import PAPER_POINTS, LineOfSight, logistic_through, sigmoid_curve, sigmoid_path
from bioswim.control.hexapod_pilot import PathPilot, path_deviation, point_errors
from bioswim.control.pid import PID, wrap_angle
from bioswim.entries import make_robot


def first_order_loop(pid: PID, setpoint: float, gain: float, tau: float, steps: int) -> np.ndarray:
    """Close pid around x' = (−x + K u) / T, discretized exactly for u held over a sample."""
    decay = math.exp(-pid.dt / tau)
    x, out = 0.0, []
    for _ in range(steps):
        u = pid.update(setpoint, x)
        x = decay * x + (1.0 - decay) * gain * u
        out.append(x)
    return np.array(out)


# --- wrap_angle


@pytest.mark.parametrize(
    ("angle", "wrapped"),
    [(math.pi, math.pi), (-math.pi, math.pi), (3 * math.pi, math.pi), (-3 * math.pi, math.pi), (0.0, 0.0),
     (2 * math.pi, 0.0), (1.5 * math.pi, -0.5 * math.pi), (-0.5, -0.5)],
)  # fmt: skip
def test_wrap_angle_lands_in_minus_pi_exclusive_to_pi_inclusive(angle, wrapped):
    assert wrap_angle(angle) == pytest.approx(wrapped, abs=1e-12)
    assert -math.pi < wrap_angle(angle) <= math.pi


def test_wrap_angle_on_arrays():
    a = np.array([math.pi, -math.pi, 3 * math.pi, 0.25, -7.0])
    out = wrap_angle(a)
    assert np.all((out > -math.pi) & (out <= math.pi))
    np.testing.assert_allclose(np.cos(out), np.cos(a), atol=1e-12)


# --- PID


def test_p_only_step_matches_the_first_order_closed_loop():
    gain, tau, kp, setpoint, dt = 2.0, 0.5, 1.5, 1.0, 0.001
    x = first_order_loop(PID(kp, dt=dt), setpoint, gain, tau, 3000)
    t = dt * np.arange(1, 3001)
    final = gain * kp * setpoint / (1.0 + gain * kp)
    analytic = final * (1.0 - np.exp(-t * (1.0 + gain * kp) / tau))
    assert np.max(np.abs(x - analytic)) < 2e-3 * final


def test_pi_removes_the_steady_state_error():
    x = first_order_loop(PID(1.0, ki=2.0, dt=0.01), 1.0, 2.0, 0.5, 2000)
    assert x[-1] == pytest.approx(1.0, abs=1e-6)


def test_anti_windup_bounds_the_integral_and_the_overshoot_under_saturation():
    def run(**kwargs):
        pid = PID(0.5, ki=2.0, output_limit=0.6, dt=0.01, **kwargs)
        return first_order_loop(pid, 1.0, 2.0, 0.5, 3000)  # saturates: 1.0 needs u = 0.5 and the start asks more

    x_guarded = run(integral_limit=0.55)
    x_windup = run(integral_limit=math.inf, conditional_integration=False)
    assert np.max(x_guarded) - 1.0 < 0.05
    assert np.max(x_windup) - 1.0 > 2 * (np.max(x_guarded) - 1.0)  # the unguarded one winds up and overshoots
    assert x_guarded[-1] == pytest.approx(1.0, abs=1e-3)
    # an unreachable setpoint (the plant tops out at K u_max = 1.2): the integral stays bounded
    clamped = PID(0.5, ki=2.0, output_limit=0.6, dt=0.01)
    free = PID(0.5, ki=2.0, output_limit=0.6, dt=0.01, conditional_integration=False)
    first_order_loop(clamped, 10.0, 2.0, 0.5, 3000)
    first_order_loop(free, 10.0, 2.0, 0.5, 3000)
    assert abs(clamped.integral) <= 0.6
    assert free.integral == pytest.approx(0.6)  # the integral limit (default: the output limit) still caps it


def test_output_is_limited():
    pid = PID(100.0, ki=10.0, kd=1.0, output_limit=0.3)
    assert pid.update(5.0, 0.0) == 0.3
    assert pid.update(-5.0, 0.0) == -0.3


def test_no_derivative_kick_on_a_setpoint_step():
    pid = PID(2.0, kd=50.0, dt=0.01)
    assert pid.update(0.0, 0.0) == 0.0
    assert pid.update(1.0, 0.0) == pytest.approx(2.0)  # kp Δ setpoint only; no kd Δ setpoint / dt
    assert pid.update(1.0, 0.1) == pytest.approx(2.0 * 0.9 - 50.0 * 0.1 / 0.01)


def test_angle_error_and_measurement_derivative_are_wrapped():
    pid = PID(1.0, kd=1.0, dt=0.1, error_wrap=True)
    pid.update(math.radians(179.0), math.radians(179.0))
    out = pid.update(math.radians(179.0), math.radians(-179.0))  # crossed ±π: 2° apart, turning +2°
    assert pid.last_error == pytest.approx(math.radians(-2.0))
    assert out == pytest.approx(math.radians(-2.0) - math.radians(2.0) / 0.1)


# --- LOS guidance


def test_los_aims_at_the_active_waypoint_and_switches_inside_the_circle():
    los = LineOfSight(np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0]]))
    assert los.heading(np.array([0.0, 0.0])) == pytest.approx(0.0)  # waypoint 0 accepted at once
    assert los.active_index == 1
    assert los.heading(np.array([0.5, -0.5])) == pytest.approx(math.atan2(0.5, 0.5))
    assert los.heading(np.array([0.9, 0.05])) == pytest.approx(math.atan2(0.95, 0.1))
    assert los.active_index == 2
    assert los.switches == [(0, "circle"), (1, "circle")]
    los.heading(np.array([1.05, 0.9]))
    assert los.finished


def test_along_track_fallback_switches_once_the_waypoint_is_passed():
    points = np.array([[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]])
    los = LineOfSight(points)
    los.update(np.array([0.0, 0.0]))
    los.update(np.array([1.2, 0.4]))  # 0.45 m from waypoint 1, beyond it along the segment
    assert los.active_index == 2
    assert los.switches[-1] == (1, "passed")
    strict = LineOfSight(points, along_track_fallback=False)
    strict.update(np.array([0.0, 0.0]))
    strict.update(np.array([1.2, 0.4]))
    assert strict.active_index == 1


def test_cross_track_error_is_signed_left_positive():
    los = LineOfSight(np.array([[0.0, 0.0], [1.0, 0.0]]))
    los.update(np.array([0.0, 0.0]))
    assert los.cross_track_error(np.array([0.5, 0.2])) == pytest.approx(0.2)
    assert los.cross_track_error(np.array([0.5, -0.3])) == pytest.approx(-0.3)


def fly_unicycle(waypoints, fallback: bool, turn_rate: float = 0.2, speed: float = 0.1, seconds: float = 200.0):
    """A kinematic vehicle whose turning radius (0.5 m) exceeds R, steered by LOS; the time it finishes or None."""
    los = LineOfSight(np.array(waypoints), 0.13, fallback)
    p, psi, dt = np.zeros(2), 0.0, 0.05
    for i in range(int(seconds / dt)):
        heading = los.heading(p)
        if los.finished:
            return i * dt, los
        psi += float(np.clip(2.0 * wrap_angle(heading - psi), -turn_rate, turn_rate)) * dt
        p = p + speed * dt * np.array([math.cos(psi), math.sin(psi)])
    return None, los


def test_a_corner_sharper_than_the_vehicle_can_turn_finishes_with_the_fallback_only():
    corner = [(0.0, 0.0), (1.0, 0.0), (1.1, 0.3), (2.0, 0.3)]
    finished_at, los = fly_unicycle(corner, fallback=True)
    assert finished_at is not None and finished_at < 60.0
    assert (2, "passed") in los.switches  # the circle of waypoint 2 was missed
    never, stuck = fly_unicycle(corner, fallback=False)
    assert never is None and stuck.active_index == 2  # without the fallback it circles waypoint 2 for ever


def test_the_hexapod_finishes_a_hairpin_path():
    hairpin = np.array([[0.0, 0.0], [0.6, 0.0], [0.65, 0.1], [0.0, 0.15]])
    series = PathPilot(waypoints=hairpin, hold_depth_m=0.3).run(make_robot("hexapod_water"), 120.0)
    assert bool(series["finished"])


# --- the sigmoid path


def test_sigmoid_path_runs_through_the_paper_points():
    for x, y in PAPER_POINTS.values():
        assert float(sigmoid_curve(x)) == pytest.approx(y, abs=1e-9)
    height, rate, middle = logistic_through()
    assert (height, rate, middle) == pytest.approx((1.3213, 5.8792, 1.3768), abs=1e-3)
    path = sigmoid_path(spacing_m=0.2)
    steps = np.hypot(*np.diff(path, axis=0).T)
    assert np.all(steps <= 0.2 + 1e-3)
    assert np.all(steps > 0.15)
    np.testing.assert_allclose(path[0], [0.0, float(sigmoid_curve(0.0))], atol=1e-9)


# --- the pilots (the studies' numbers; printed with -s)


def test_path_pilot_tracks_the_sigmoid_path_within_the_circle_of_acceptance():
    start = time.perf_counter()
    series = PathPilot().run(make_robot("hexapod_water"), 120.0)
    wall = time.perf_counter() - start
    assert bool(series["finished"])
    errors = point_errors(series)
    for name, e in errors.items():
        los_deg, path_deg = math.degrees(e["heading_error_los_rad"]), math.degrees(e["heading_error_path_rad"])
        print(f"{name}: tracking {e['tracking_error_m']:.3f} m, LOS {los_deg:.1f}°, tangent {path_deg:.1f}°")
        assert e["tracking_error_m"] < 0.13
        assert math.degrees(e["heading_error_los_rad"]) < 10.0
    deviation = path_deviation(series).max()
    print(f"max deviation {deviation:.3f} m, mission {series['t'][-1]:.1f} s sim, {wall:.2f} s wall")
    assert deviation < 0.13  # between the points too, the hexapod stays as close to the path as at them
