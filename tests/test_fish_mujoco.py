"""Physics of the MuJoCo fish (seed 001, Fig. 7-8): what flapping against a flow should do, and its two paths."""

import math

import mujoco
import numpy as np
import pytest

from bioswim.control.waveform import unit_wave
from bioswim.entries import make_robot, make_task
from bioswim.robots.divergence import Diverged
from bioswim.robots.fish_mujoco import ROOT, XML_PATH, FishMujoco
from bioswim.robots.slender_body_drag import axial_drag_parts

CONTROL_DT = 0.02  # the task's control step
SWIM_S, TRANSIENT_S = 20.0, 10.0  # the speed settles within a few seconds; it is measured over the last 10 s
FREQUENCIES = np.round(np.geomspace(0.2, 6.0, 12), 3)


def waves(shape: str, frequencies, amplitude_deg: float, seconds: float = SWIM_S) -> np.ndarray:
    """Commands (T, B): one wave of the given shape and amplitude per frequency, sampled every control step."""
    t = CONTROL_DT * np.arange(round(seconds / CONTROL_DT))
    return np.stack([math.radians(amplitude_deg) * unit_wave(shape, f * t) for f in frequencies], axis=1)


def swim(robot: FishMujoco, commands: np.ndarray) -> dict[str, np.ndarray]:
    """Readouts (T, B) of a batch of commands (T, B), each held one control step."""
    out = robot.rollout(commands.T[:, :, None], nstep=round(CONTROL_DT / robot.timestep_s))
    return {name: values.T for name, values in out.items()}


def mean_speed(out: dict[str, np.ndarray]) -> np.ndarray:
    """Mean speed over the ground (B,) from the transient to the end, from the positions."""
    x = out["position"]
    start = round(TRANSIENT_S / CONTROL_DT) - 1
    return (x[-1] - x[start]) / (CONTROL_DT * (len(x) - 1 - start))


def stepped(robot: FishMujoco, commands, nstep: int) -> np.ndarray:
    """The readouts (T, R) of one fish stepped command by command on the scalar path."""
    robot.reset()
    rows = []
    for command in commands:
        robot.step(float(command), nstep)
        rows.append([getattr(robot, name)() for name in robot.READOUTS])
    return np.array(rows)


@pytest.fixture(scope="module")
def robot() -> FishMujoco:
    return make_robot("fish_mujoco")


@pytest.fixture(scope="module")
def square_sweep(robot) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    out = swim(robot, waves("square", FREQUENCIES, 40.0))
    return mean_speed(out), out


def test_model_compiles_with_the_configured_water_servo_and_spring():
    assert mujoco.MjModel.from_xml_path(str(XML_PATH)).nu == 1  # the file stands on its own
    fish = make_robot("fish_mujoco", servo_stall_torque_nm=0.4, servo_speed_rad_s=5.0, servo_smoothing_rad=0.2,
                      tail_stiffness_nm_per_rad=4e-3, flow_speed_m_s=0.05)  # fmt: skip
    m = fish.model
    assert m.opt.integrator == mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    np.testing.assert_allclose(m.opt.wind, [-0.05, 0.0, 0.0])
    assert (m.opt.density, m.opt.viscosity) == (1000.0, 1e-3)
    hinge, slide = mujoco.mjtJoint.mjJNT_HINGE, mujoco.mjtJoint.mjJNT_SLIDE
    assert list(m.jnt_type) == [slide, hinge, hinge]
    np.testing.assert_allclose(m.jnt_axis, [[1, 0, 0], [0, 0, 1], [0, 0, 1]])
    fish_geoms = m.geom_bodyid > 0
    assert np.all(m.geom_fluid[fish_geoms, 0] == 1.0)  # fluidshape="ellipsoid" on every geom of the fish
    assert np.all(m.geom_fluid[:, 6:] == 0.0)  # the virtual mass lives in the bodies now
    assert sum(m.body_mass) > 1.2 * fish.mass_kg
    assert fish.mass_kg == pytest.approx(1000.0 * sum(4 / 3 * math.pi * np.prod(m.geom_size[fish_geoms], axis=1)))
    # servo: torque clip(kp e, ±τs) − (τs/Ω) φ', kp = τs/Δ; the fin hinge: a spring
    assert m.actuator_gainprm[0, 0] == pytest.approx(0.4 / 0.2)
    assert m.actuator_biasprm[0, 1] == pytest.approx(-0.4 / 0.2)
    np.testing.assert_allclose(m.actuator_forcerange[0], [-0.4, 0.4])
    assert m.dof_damping[1] == pytest.approx(0.4 / 5.0)
    assert m.jnt_stiffness[2] == pytest.approx(4e-3)


def test_at_rest_the_flow_drags_it_downstream_and_a_held_command_lets_it_drift(robot):
    robot.reset()
    drag = robot.water_force_n()
    assert drag < 0.0  # the flow pushes the fish downstream from the start
    robot.step(0.0)
    total_mass = sum(robot.model.body_mass)  # with the water's added mass
    assert robot.forward_speed() == pytest.approx(drag * robot.timestep_s / total_mass, rel=1e-2)
    out = swim(robot, np.zeros((round(SWIM_S / CONTROL_DT), 1)))
    speed = out["forward_speed"][:, 0]
    assert np.all(np.diff(speed) < 0)  # it only ever speeds up downstream, towards the flow's speed
    # under a quadratic drag k u² the speed through the water decays as u(t) = U / (1 + k U t / M)
    flow = -robot.model.opt.wind[0]
    k = -drag / flow**2
    expected = flow / (1.0 + k * flow * SWIM_S / total_mass)
    assert flow + speed[-1] == pytest.approx(expected, rel=0.1)  # MuJoCo's small linear viscous term aside
    assert np.all(out["fin_angle"] == 0.0) and np.all(out["servo_angle"] == 0.0)


def test_its_drag_held_in_the_flow_is_the_slender_body_estimate():
    """The torso's drag is its skin friction and form drag; a fin link's its skin friction and broadside term."""
    fish = make_robot("fish_mujoco")
    model = fish.model
    flow, rho, nu = -model.opt.wind[0], model.opt.density, model.opt.viscosity / model.opt.density
    expected = 0.0
    for geom in np.flatnonzero(model.geom_bodyid > 0):
        semi_axes = tuple(model.geom_size[geom])
        friction, form = axial_drag_parts(semi_axes, 0.06, nu)  # the config's reference speed
        name = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, geom)
        frontal = math.pi * semi_axes[1] * semi_axes[2]
        expected += friction + (form if name == "torso" else model.geom_fluid[geom, 1] * frontal)
    with_viscous_term = fish.water_force_n()
    model.opt.viscosity = 0.0  # MuJoCo's own linear (Stokes) term off: the quadratic terms are left
    mujoco.mj_forward(model, fish.data)
    assert -fish.water_force_n() == pytest.approx(rho * expected * flow**2, rel=1e-6)
    assert with_viscous_term == pytest.approx(fish.water_force_n(), rel=0.1)
    bluff = make_robot("fish_mujoco", drag_model="mujoco_default")
    assert bluff.water_force_n() < 5.0 * with_viscous_term  # MuJoCo's defaults make a bluff body of it


@pytest.mark.parametrize("amplitude_deg", [20.0, 30.0, 40.0])
def test_flapping_pushes_it_upstream_against_the_flow(robot, amplitude_deg):
    speeds = mean_speed(swim(robot, waves("square", [1.4, 1.6, 1.8], amplitude_deg)))
    assert np.all(speeds > 0.0)


@pytest.mark.parametrize("frequency_hz", [1.0, 1.5])
def test_speed_grows_with_amplitude_at_a_moderate_frequency(robot, frequency_hz):
    commands = np.concatenate([waves("square", [frequency_hz], a) for a in (20.0, 40.0, 60.0)], axis=1)
    out = swim(robot, commands)
    assert np.all(np.diff(mean_speed(out)) > 0.0)
    fin_amplitude = np.max(np.abs(out["fin_angle"][-100:]), axis=0)
    assert np.all(np.diff(fin_amplitude) > 0.0)


def test_best_frequency_is_interior_where_the_servo_starts_to_saturate(square_sweep):
    speeds, out = square_sweep
    best = int(np.argmax(speeds))
    assert 0 < best < len(FREQUENCIES) - 1
    assert np.all(np.diff(speeds[: best + 1]) > -1e-3)  # grows with frequency below the best (small wiggles aside)
    assert np.all(np.diff(speeds[best:]) < 0.0)  # and falls beyond it
    assert speeds[best] > max(speeds[0], speeds[-1]) + 0.02
    servo_amplitude = np.degrees(np.max(np.abs(out["servo_angle"][-250:]), axis=0))
    assert servo_amplitude[0] == pytest.approx(40.0, abs=0.5)  # a slow square wave: full strokes
    assert np.all(servo_amplitude[FREQUENCIES >= 3.0] < 0.85 * 40.0)  # the servo can no longer keep up


def test_square_wave_is_fastest_at_most_frequencies(robot, square_sweep):
    square, _ = square_sweep
    sine = mean_speed(swim(robot, waves("sine", FREQUENCIES, 40.0)))
    triangle = mean_speed(swim(robot, waves("triangle", FREQUENCIES, 40.0)))
    assert np.mean((square >= sine) & (square >= triangle)) >= 0.75
    assert square.max() > max(sine.max(), triangle.max())


def clamped_thrust(robot: FishMujoco, amplitude_deg: float, frequency_hz: float, periods: int = 3):
    """Thrust (N) and the fin's largest angle (rad) of square waves, the body held still in the flow.

    The thrust is the mean water force over the periods after the first, less the force with the fin at rest.
    """

    def mean_force(amplitude_rad: float) -> tuple[float, float]:
        robot.reset()
        per_period = round(1.0 / (frequency_hz * robot.timestep_s))
        force, fin = [], []
        for step in range(per_period * (periods + 1)):
            robot.data.ctrl[0] = amplitude_rad * (1.0 if step % per_period < per_period / 2 else -1.0)
            mujoco.mj_step(robot.model, robot.data)
            robot.data.qpos[ROOT] = robot.data.qvel[ROOT] = 0.0  # the body held still, as on a force sensor
            if step >= per_period:
                force.append(robot.water_force_n())
                fin.append(abs(robot.fin_angle()))
        return float(np.mean(force)), max(fin)

    thrust, fin_max = mean_force(math.radians(amplitude_deg))
    return thrust - mean_force(0.0)[0], fin_max


def test_clamped_mean_thrust_is_linear_in_omega_squared_alpha_max_squared(robot):
    """The paper's law behind eq. 5 (Ct fitted over φc = 20°, 40°, 50° and f = 0.2-1.2 Hz): F̄ ∝ ω² α*max²."""
    rows = [(*clamped_thrust(robot, phi, f), f) for phi in (20, 40, 50) for f in (0.2, 0.4, 0.6, 0.8, 1.0, 1.2)]
    thrust, fin_max, frequency = (np.array(column) for column in zip(*rows, strict=True))
    law = (2 * math.pi * frequency) ** 2 * fin_max**2
    slope = float(law @ thrust / (law @ law))  # a line through the origin, as eq. 5 has no thrust offset
    r_squared = 1.0 - np.sum((thrust - slope * law) ** 2) / np.sum((thrust - thrust.mean()) ** 2)
    assert slope > 0.0
    assert r_squared >= 0.9


def test_servo_follows_a_slow_command_and_lags_a_fast_one(robot):
    dt = robot.timestep_s
    gains, lags = [], []
    for frequency in (0.2, 5.0):
        t = dt * np.arange(round(6.0 / dt))
        command = math.radians(20.0) * np.sin(2 * np.pi * frequency * t)
        servo = robot.rollout(command[None, :, None], nstep=1)["servo_angle"][0]
        settled = t >= 1.0
        # the servo's response at the command's frequency; the servo is read a step after its command is set
        servo_phasor = np.sum(servo[settled] * np.exp(-2j * np.pi * frequency * (t[settled] + dt)))
        command_phasor = np.sum(command[settled] * np.exp(-2j * np.pi * frequency * t[settled]))
        response = servo_phasor / command_phasor
        gains.append(abs(response))
        lags.append(-math.degrees(np.angle(response)))
    assert gains[0] == pytest.approx(1.0, abs=0.02) and 0 < lags[0] < 5.0
    assert gains[1] < 0.7 and lags[1] > 30.0


def test_a_stiffer_fin_peaks_at_a_higher_frequency():
    frequencies = np.round(np.geomspace(0.6, 5.0, 10), 3)
    best = []
    for stiffness in (1.5e-3, 1.0e-2):
        speeds = mean_speed(
            swim(make_robot("fish_mujoco", tail_stiffness_nm_per_rad=stiffness), waves("square", frequencies, 40.0))
        )
        best.append(frequencies[int(np.argmax(speeds))])
    assert best[1] > 1.5 * best[0]


@pytest.mark.parametrize("nstep", [1, 10])
def test_batch_equals_the_same_commands_stepped_one_by_one(nstep):
    rng = np.random.default_rng(3)
    commands = np.concatenate([waves("square", [0.7, 2.5], 50.0, seconds=2.0), rng.uniform(-1.2, 1.2, (100, 1))], 1)
    for threads in (1, 2):
        fish = make_robot("fish_mujoco", threads=threads)
        out = fish.rollout(commands.T[:, :, None], nstep=nstep)
        assert set(out) == set(fish.READOUTS)
        for b in range(commands.shape[1]):
            rows = stepped(fish, commands[:, b], nstep)
            for k, name in enumerate(fish.READOUTS):
                np.testing.assert_allclose(out[name][b], rows[:, k], rtol=0, atol=1e-9, err_msg=name)


def test_commands_beyond_the_servos_range_are_clipped():
    fish = make_robot("fish_mujoco", command_limit_deg=30.0)
    for _ in range(100):
        fish.step(2.0, 10)
    assert fish.servo_angle() == pytest.approx(math.radians(30.0), abs=1e-3)


def test_runs_are_deterministic(robot):
    commands = waves("sine", [1.3], 45.0, seconds=3.0)[:, 0]
    first = stepped(robot, commands, 10)
    again = stepped(robot, commands, 10)
    other = stepped(make_robot("fish_mujoco"), commands, 10)
    np.testing.assert_array_equal(first, again)
    np.testing.assert_array_equal(first, other)


def test_non_finite_state_or_a_speed_beyond_the_bound_raises_diverged(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # MuJoCo logs its instability warning to MUJOCO_LOG.TXT in the working directory
    fish = make_robot("fish_mujoco")
    fish.data.qvel[0] = np.nan
    with pytest.raises(Diverged):
        fish.step(0.0)
    fish.reset()
    fish.step(0.1)  # a reset fish runs again
    bounded = make_robot("fish_mujoco", speed_bound_m_s=0.01)  # the flow carries it past 1 cm/s within a few seconds
    with pytest.raises(Diverged):
        for _ in range(500):
            bounded.step(0.0, 10)
    batch = make_robot("fish_mujoco")
    batch.model.opt.wind[0] = np.nan
    out = batch.rollout(np.zeros((2, 5, 1)), nstep=10)
    assert np.all(np.isnan(out["forward_speed"]))  # the batched path leaves it for the caller to judge


def test_serves_the_swim_speed_task():
    task = make_task(
        "swim_speed",
        "fish_mujoco",
        amplitude_deg=40.0,
        control_dt_s=CONTROL_DT,
        episode_s=10.0,
        transient_s=5.0,
    )
    observation, _ = task.reset(seed=0)
    np.testing.assert_array_equal(observation, np.zeros(4))
    for _ in range(10):
        observation, reward, terminated, truncated, _ = task.step(np.array([1.0], dtype=np.float32))
    assert task.observation_space.contains(observation)
    assert observation[2] > 0.1  # the fin has swung to the positive side
    assert np.isfinite(reward) and not terminated and not truncated
