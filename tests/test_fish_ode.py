"""Physics of the fish ODE (seed 001, eq. 2-5) against what the equations say."""

import math

import numpy as np
import pytest

from bioswim.entries import entry_values, make_robot
from bioswim.robots.divergence import Diverged
from bioswim.robots.fish_ode import FishODE


def simulate(robot: FishODE, commands_rad, nstep: int = 1) -> dict[str, np.ndarray]:
    """Step the scalar path and record the readouts after each command."""
    names = ("position", "forward_speed", "fin_angle", "fin_rate", "servo_angle", "thrust_per_mass")
    rows = []
    for command in commands_rad:
        robot.step(float(command), nstep)
        rows.append([getattr(robot, name)() for name in names])
    return dict(zip(names, np.array(rows).T, strict=True))


def square(frequency_hz: float, amplitude_rad: float, steps: int, dt: float = 0.02) -> np.ndarray:
    t = dt * np.arange(steps)
    return amplitude_rad * np.where(np.mod(frequency_hz * t, 1.0) < 0.5, 1.0, -1.0)


INTEGRATORS = ["exact", "backward_euler", "semi_implicit_euler"]


@pytest.mark.parametrize("integrator", INTEGRATORS)
@pytest.mark.parametrize("command_deg", [-40.0, 10.0, 55.0])
def test_constant_command_settles_the_fin_at_lambda_phi(command_deg, integrator):
    robot = make_robot("fish_ode", integrator=integrator)
    out = simulate(robot, np.full(500, math.radians(command_deg)))
    assert out["servo_angle"][-1] == pytest.approx(math.radians(command_deg), abs=1e-9)
    assert out["fin_angle"][-1] == pytest.approx(0.46 * math.radians(command_deg), abs=1e-9)


def test_servo_is_rate_limited_far_from_its_target_and_matches_eq2():
    robot = make_robot("fish_ode", timestep_s=0.001)
    out = simulate(robot, np.full(40, math.radians(60.0)))
    # far from the target, tanh ≈ 1: the servo turns at Ω = 5.8 rad/s
    assert out["servo_angle"][9] / 0.010 == pytest.approx(5.8, rel=5e-3)
    # against a fine explicit integration of eq. 2
    phi, dt, target = 0.0, 1e-6, math.radians(60.0)
    for _ in range(40_000):
        phi += dt * 5.8 * math.tanh((target - phi) / 0.29)
    assert out["servo_angle"][-1] == pytest.approx(phi, abs=1e-5)


@pytest.mark.parametrize(("omega0", "xi", "dt"), [(12.5, 1.2, 0.02), (11.8, 1.13, 0.005), (20.0, 0.4, 0.02)])
def test_free_fin_oscillation_decays_at_xi_omega0_over_two(omega0, xi, dt):
    robot = make_robot("fish_ode", fin_natural_frequency_rad_s=omega0, fin_damping=xi, timestep_s=dt)
    robot.set_state(fin_rad=0.3)
    steps = int(1.0 / dt)
    fin = simulate(robot, np.zeros(steps))["fin_angle"]
    t = dt * np.arange(1, steps + 1)
    damped = omega0 * math.sqrt(1 - (xi / 2) ** 2)
    # exact solution of α'' + ξω0 α' + ω0² α = 0 from α = 0.3, α' = 0
    decay = xi * omega0 / 2
    exact = 0.3 * np.exp(-decay * t) * (np.cos(damped * t) + decay / damped * np.sin(damped * t))
    np.testing.assert_allclose(fin, exact, atol=1e-10)


def test_no_fin_motion_gives_no_thrust_and_the_flow_carries_the_fish_back():
    robot = make_robot("fish_ode")
    out = simulate(robot, np.zeros(5000))
    assert np.all(out["thrust_per_mass"] == 0.0)
    assert np.all(out["fin_angle"] == 0.0)
    # quadratic drag alone: the speed relative to the water w = x' + U obeys w' = −(Cd/m) w², so from rest
    # w(t) = U / (1 + Cd U t / m)
    t = 0.02 * np.arange(1, 5001)
    np.testing.assert_allclose(out["forward_speed"] + 0.06, 0.06 / (1 + 0.254 * 0.06 * t), rtol=1e-5)


def test_terminal_speed_matches_sqrt_of_mean_thrust_over_drag():
    robot = make_robot("fish_ode")
    out = simulate(robot, square(1.4, math.radians(60.0), 5000))
    steady = slice(2500, None)
    thrust = np.mean(out["thrust_per_mass"][steady]) * robot.mass_kg
    relative_speed = np.mean(out["forward_speed"][steady]) + 0.06
    assert thrust > 0
    assert relative_speed == pytest.approx(math.sqrt(thrust / 0.254), rel=0.01)


def test_mean_thrust_equals_ct_times_mean_squared_fin_rate():
    # −Ct ⟨α α''⟩ = Ct ⟨α'²⟩ over whole periods (integration by parts)
    robot = make_robot("fish_ode")
    out = simulate(robot, square(1.0, math.radians(40.0), 3000))
    steady = slice(1000, 3000)  # 40 whole periods of 50 steps
    mean_thrust = np.mean(out["thrust_per_mass"][steady])
    assert mean_thrust == pytest.approx(12.9e-3 * np.mean(out["fin_rate"][steady] ** 2), rel=0.02)


def test_coarse_step_agrees_with_a_fine_step():
    commands = square(1.4, math.radians(60.0), 2000)
    coarse = simulate(make_robot("fish_ode"), commands)
    fine = simulate(make_robot("fish_ode", timestep_s=0.001), commands, nstep=20)
    assert np.max(np.abs(coarse["fin_angle"] - fine["fin_angle"])) < 0.01
    assert coarse["forward_speed"][-1] == pytest.approx(fine["forward_speed"][-1], rel=0.01)


def test_command_is_clipped_to_the_servo_range():
    robot = make_robot("fish_ode", command_limit_deg=30.0)
    out = simulate(robot, np.full(500, math.radians(80.0)))
    assert out["servo_angle"][-1] == pytest.approx(math.radians(30.0), abs=1e-9)


@pytest.mark.parametrize("integrator", INTEGRATORS)
@pytest.mark.parametrize("nstep", [1, 3])
def test_batched_path_equals_scalar_path(nstep, integrator):
    t = 0.02 * np.arange(1500)[:, None]
    commands = np.radians(50.0) * np.sin(2 * np.pi * np.array([[0.3, 1.4, 2.5, 4.0]]) * t)
    fish = make_robot("fish_ode", integrator=integrator)
    batched = fish.rollout(commands.T[:, :, None], nstep=nstep)  # (B, T, 1) in, (B, T) out
    for j in range(commands.shape[1]):
        scalar = simulate(make_robot("fish_ode", integrator=integrator), commands[:, j], nstep=nstep)
        for name, values in scalar.items():
            np.testing.assert_allclose(batched[name][j], values, rtol=0, atol=1e-12, err_msg=name)


def test_leaving_the_speed_bound_is_divergence():
    robot = make_robot("fish_ode", thrust_coefficient=1e4, speed_bound_m_s=5.0)
    with pytest.raises(Diverged, match="bound"):
        simulate(robot, square(1.4, math.radians(60.0), 1000))


def test_non_finite_command_is_divergence():
    robot = make_robot("fish_ode")
    with pytest.raises(Diverged):
        robot.step(float("nan"))


# --- the step-by-step schemes (bioswim/robots/fish_ode_schemes.py) -------------------------------------------

START = {"servo_rad": 0.1, "fin_rad": 0.05, "fin_rate_rad_s": 0.3, "speed_m_s": 0.02}
COMMAND = 0.5  # rad


def one_step(integrator: str) -> tuple[FishODE, dict[str, float]]:
    """The paper's fish one step from START under COMMAND: the fish, and its state after it."""
    fish = make_robot("fish_ode", integrator=integrator)
    fish.set_state(**START)
    fish.step(COMMAND)
    state = {name: getattr(fish, name)() for name in ("servo_angle", "fin_angle", "fin_rate", "forward_speed")}
    return fish, {**state, "position": fish.position(), "thrust": fish.thrust_per_mass()}


def paper_constants(fish: FishODE) -> dict[str, float]:
    """h, Ω, Δ, λ, ω0², ξω0, Ct/m, Cd/m, U of the fish, from its config (not from the integrator's)."""
    p = entry_values("robot", "fish_ode")
    omega0 = p["fin_natural_frequency_rad_s"]
    return {
        "h": fish.timestep_s, "Omega": p["servo_speed_rad_s"], "Delta": p["servo_smoothing_rad"],
        "lam": p["fin_gain"], "k": omega0**2, "c": p["fin_damping"] * omega0,
        "ct": p["thrust_coefficient"] / p["mass_kg"], "cd": p["drag_coefficient"] / p["mass_kg"],
        "U": p["flow_speed_m_s"],
    }  # fmt: skip


def test_semi_implicit_euler_is_its_closed_form_step():
    """Each stage's rate from the step's start, its position from the new rate, in the order servo, fin, body."""
    fish, after = one_step("semi_implicit_euler")
    q = paper_constants(fish)
    h = q["h"]
    servo = START["servo_rad"] + h * q["Omega"] * math.tanh((COMMAND - START["servo_rad"]) / q["Delta"])
    fin_accel = -q["c"] * START["fin_rate_rad_s"] - q["k"] * (START["fin_rad"] - q["lam"] * servo)
    fin_rate = START["fin_rate_rad_s"] + h * fin_accel
    fin = START["fin_rad"] + h * fin_rate
    thrust = -q["ct"] * fin_accel * fin
    relative = START["speed_m_s"] + q["U"]
    speed = START["speed_m_s"] + h * (thrust - q["cd"] * abs(relative) * relative)
    expected = {"servo_angle": servo, "fin_angle": fin, "fin_rate": fin_rate, "forward_speed": speed,
                "position": h * speed, "thrust": thrust}  # fmt: skip
    for name, value in expected.items():
        assert after[name] == pytest.approx(value, rel=1e-12, abs=1e-15), name


def test_backward_euler_satisfies_its_implicit_equations():
    """Every rate at the step's end: the new state solves the backward-Euler equations of eq. 2-5."""
    fish, after = one_step("backward_euler")
    q = paper_constants(fish)
    h = q["h"]
    servo, fin, fin_rate, speed = (after[n] for n in ("servo_angle", "fin_angle", "fin_rate", "forward_speed"))
    assert servo - START["servo_rad"] - h * q["Omega"] * math.tanh((COMMAND - servo) / q["Delta"]) == pytest.approx(
        0.0, abs=1e-14
    )
    fin_accel = -q["c"] * fin_rate - q["k"] * (fin - q["lam"] * servo)
    assert fin_rate - START["fin_rate_rad_s"] - h * fin_accel == pytest.approx(0.0, abs=1e-13)
    assert fin - START["fin_rad"] - h * fin_rate == pytest.approx(0.0, abs=1e-15)
    assert after["thrust"] == pytest.approx(-q["ct"] * fin_accel * fin, rel=1e-9)
    relative = speed + q["U"]
    drag = q["cd"] * abs(relative) * relative
    assert speed - START["speed_m_s"] - h * (after["thrust"] - drag) == pytest.approx(0.0, abs=1e-13)
    assert after["position"] == pytest.approx(h * speed, rel=1e-12)


@pytest.mark.parametrize("integrator", ["backward_euler", "semi_implicit_euler"])
def test_the_schemes_converge_to_the_exact_fish_as_the_step_shrinks(integrator):
    """First-order schemes: the swim's distance error falls about tenfold for a tenfold finer step."""
    commands = square(1.5, math.radians(30.0), 200)  # 4 s at 20 ms
    exact = simulate(make_robot("fish_ode", timestep_s=0.001), commands, nstep=20)["position"][-1]
    errors = []
    for substeps in (2, 20):
        fish = make_robot("fish_ode", integrator=integrator, timestep_s=0.02 / substeps)
        errors.append(abs(simulate(fish, commands, nstep=substeps)["position"][-1] - exact))
    assert errors[1] < 0.2 * errors[0]
    assert errors[1] < 0.02 * abs(exact)
