"""The amphibious hexapod on land in MuJoCo (seed 002): its model, spawn on every terrain, contacts, servos, speed."""

import copy
import math

import mujoco
import numpy as np
import pytest
from hydra import compose
from hydra.utils import instantiate
from omegaconf import OmegaConf

from bioswim.config import validate_component
from bioswim.entries import make_robot
from bioswim.robots.hexapod import JOINTS, Hexapod
from bioswim.robots.terrain import window_relief

TERRAINS = (0.0, 0.5, 1.0, 1.5)  # roughness in units of H: flat, 0.5H, 1H, 1.5H rugged
FEMURS, TIBIAS = slice(1, 18, 3), slice(2, 18, 3)


@pytest.fixture(scope="module")
def robot() -> Hexapod:
    """One flat-ground robot for the module; tests deep-copy or reset it."""
    return make_robot("hexapod")


def settle(robot: Hexapod, seconds: float) -> None:
    """Command zero joint speeds for a while."""
    robot.step(np.zeros(18), nstep=round(seconds / robot.timestep_s))


def test_model(robot):
    m = robot.model
    assert robot.joint_count == len(JOINTS) == m.nu == 18
    assert m.nq == 7 + 18 and m.jnt_type[0] == mujoco.mjtJoint.mjJNT_FREE
    assert m.body_subtreemass[robot.model.body("body").id] == pytest.approx(3.1)
    assert robot.timestep_s == m.opt.timestep == 0.005
    assert m.opt.integrator == mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    assert np.all(m.actuator_biastype == mujoco.mjtBias.mjBIAS_AFFINE)  # velocity servos: −kv·q̇ bias
    back_emf = 2.0 / math.radians(300.0)  # stall torque / no-load speed
    np.testing.assert_allclose(m.dof_damping[6:], back_emf)
    np.testing.assert_allclose(m.actuator_gainprm[:, 0], back_emf - m.actuator_biasprm[:, 2])  # kv + the feed-forward
    assert np.all(m.jnt_limited[1:])
    assert robot.standing_height_m == pytest.approx(0.1, abs=1e-9)  # read off the model: the config's H
    print(f"\nbody mass {m.body_subtreemass[1]:.3f} kg, H = {robot.standing_height_m} m")


@pytest.mark.parametrize("roughness_h", TERRAINS)
def test_spawns_clear_of_every_terrain(robot, roughness_h):
    bot = copy.deepcopy(robot)
    bot.set_terrain(roughness_h, seed=7)
    bot.reset()
    m, d = bot.model, bot.data
    relief = window_relief(bot.heights_m, bot.relief_window) if roughness_h else np.zeros(1)
    assert np.median(relief) == pytest.approx(roughness_h * bot.standing_height_m)
    assert d.ncon == 0  # nothing touches the ground
    assert not bot.foot_contacts().any()
    geomid = np.array([-1], dtype=np.int32)
    ground_only = np.array([1, 0, 0, 0, 0, 0], dtype=np.uint8)  # the ground is geom group 0, the robot group 1
    for leg in bot.LEGS:
        foot = m.geom(f"{leg}_foot").id
        down = np.array([0.0, 0.0, -1.0])
        distance = mujoco.mj_ray(m, d, d.geom_xpos[foot], down, ground_only, 1, -1, geomid)
        assert geomid[0] == m.geom("ground").id
        assert distance >= m.geom_size[foot, 0]  # the foot's sphere is above the ground under it
    np.testing.assert_allclose(bot.body_rpy(), 0.0, atol=1e-12)
    np.testing.assert_allclose(bot.joint_angles(), bot.standing_pose_rad)
    assert bot.forward_distance() == 0.0 and bot.time_s() == 0.0
    settle(bot, 0.5)  # it lands upright on every terrain
    assert not bot.is_flipped()


def test_same_seed_same_terrain_each_reset(robot):
    bot = copy.deepcopy(robot)
    bot.set_terrain(1.0, seed=3)
    bot.reset()
    first = bot.model.hfield_data.copy()
    settle(bot, 0.1)
    bot.reset()
    np.testing.assert_array_equal(bot.model.hfield_data, first)
    bot.set_terrain(1.0, seed=4)
    bot.reset()
    assert not np.array_equal(bot.model.hfield_data, first)


def test_feet_touch_when_standing_and_zero_command_holds_still(robot):
    bot = copy.deepcopy(robot)
    bot.reset()
    settle(bot, 1.0)
    assert bot.foot_contacts().all()
    forces = bot.foot_forces()
    assert forces.sum() == pytest.approx(3.1 * 9.81, rel=0.05)  # the feet carry the weight, ≈ 5 N each
    before, angles = bot.body_position(), bot.joint_angles()
    settle(bot, 1.0)
    after = bot.body_position()
    assert np.abs(after[:2] - before[:2]).max() < 1e-3
    assert 0 <= before[2] - after[2] < 0.005  # velocity servos sag slowly under the load at zero command
    assert np.abs(bot.joint_angles() - angles).max() < math.radians(3)
    assert np.abs(bot.body_rpy()[:2]).max() < math.radians(1)


def test_driving_femurs_and_tibias_moves_them(robot):
    for driven, speed in ((FEMURS, 1.0), (TIBIAS, -1.0)):
        bot = copy.deepcopy(robot)
        bot.reset()
        bot.data.qpos[2] += 1.0  # in the air, falling freely: only the servos move the legs
        start = bot.joint_angles()
        command = np.zeros(18)
        command[driven] = speed
        bot.step(command, nstep=40)  # 0.2 s
        moved = bot.joint_angles() - start
        np.testing.assert_allclose(moved[driven], 0.2 * speed, rtol=0.2)
        others = np.ones(18, dtype=bool)
        others[driven] = False
        assert np.abs(moved[others]).max() < 0.02


@pytest.mark.parametrize("speed_fraction", [-0.5, 0.0, 0.25, 0.5, 0.75, 1.0])
def test_servos_follow_a_dc_motors_torque_speed_line(robot, speed_fraction):
    """At full command a joint turning at ω gets stall · (1 − ω / no-load speed): 0 at no-load speed, 1.5× braking."""
    bot = copy.deepcopy(robot)
    bot.reset()
    no_load = bot.max_joint_speed_rad_s
    bot.data.qvel[6:] = speed_fraction * no_load
    bot.data.ctrl[:] = no_load
    mujoco.mj_forward(bot.model, bot.data)
    torque = bot.data.qfrc_actuator[6:] + bot.data.qfrc_damper[6:]
    np.testing.assert_allclose(torque, 2.0 * (1.0 - speed_fraction), atol=1e-9)
    assert np.all(torque * bot.data.qvel[6:] <= 2.0 * no_load / 4 + 1e-9)  # the motor's peak power, at half speed


def test_a_free_coxa_spins_up_with_the_motors_time_constant(robot):
    """In the air, coxas at full command: ω = ω₀(1 − e^(−t/T)), T = J ω₀ / stall, J at least the armature's."""
    bot = copy.deepcopy(robot)
    bot.reset()
    bot.data.qpos[2] += 1.0  # in the air, falling freely: no load on the yaw joints but their inertia
    coxas = [i for i, name in enumerate(JOINTS) if name.endswith("coxa")]
    command = np.zeros(18)
    command[coxas] = bot.max_joint_speed_rad_s
    constants = []
    for k in range(1, 5):  # every 25 ms up to 0.1 s, well inside the coxa's ±45°
        bot.step(command, nstep=5)
        fraction = bot.data.qvel[6:][coxas] / bot.max_joint_speed_rad_s
        assert np.all(fraction < 1.0)
        constants.append(0.025 * k / -np.log(1.0 - fraction))
    constants = np.array(constants)
    np.testing.assert_allclose(constants / constants[0], np.ones_like(constants), rtol=0.05)  # one exponential
    armature_only = 0.01 * bot.max_joint_speed_rad_s / 2.0
    assert np.all((armature_only < constants) & (constants < 1.5 * armature_only))


def test_commands_are_clipped_to_the_servo_speed(robot):
    bot = copy.deepcopy(robot)
    bot.reset()
    command = np.full(18, 100.0)
    bot.step(command)
    assert np.all(bot.data.ctrl == bot.max_joint_speed_rad_s)
    assert np.all(command == 100.0)


def test_flip_detection(robot):
    bot = copy.deepcopy(robot)
    bot.reset()
    assert not bot.is_flipped()
    bot.data.qpos[3:7] = [0.0, 1.0, 0.0, 0.0]  # rolled 180°
    mujoco.mj_forward(bot.model, bot.data)
    assert bot.is_flipped()
    assert abs(bot.body_rpy()[0]) == pytest.approx(math.pi)


def test_deepcopy_steps_independently(robot):
    bot = copy.deepcopy(robot)
    bot.reset()
    twin = copy.deepcopy(bot)
    command = np.zeros(18)
    command[FEMURS] = 1.0
    twin.step(command, nstep=20)
    np.testing.assert_array_equal(bot.joint_angles(), bot.standing_pose_rad)
    assert twin.joint_angles()[1] > bot.joint_angles()[1] + 0.05
    bot.step(command, nstep=20)
    np.testing.assert_array_equal(bot.joint_angles(), twin.joint_angles())
    np.testing.assert_array_equal(bot.foot_forces(), twin.foot_forces())


def test_terrain_configs_compose(hydra_conf):
    names = {"hexapod": 0.0, "hexapod_rugged_0_5h": 0.5, "hexapod_rugged_1h": 1.0, "hexapod_rugged_1_5h": 1.5}
    nodes = {}
    for name, roughness in names.items():
        cfg = compose("config", overrides=[f"robot={name}"])
        nodes[name] = OmegaConf.to_container(cfg.robot)
        params = validate_component("robot", nodes[name])
        assert params["terrain_roughness_h"] == roughness
    flat = nodes["hexapod"]
    for name in names:
        assert {key for key in nodes[name] if nodes[name][key] != flat[key]} <= {"terrain_roughness_h"}
    bot = instantiate(nodes["hexapod_rugged_1h"])
    assert np.median(window_relief(bot.heights_m, bot.relief_window)) == pytest.approx(bot.standing_height_m)


@pytest.mark.parametrize("roughness_h", TERRAINS[1:])
def test_relief_under_the_footprint_is_the_label(robot, roughness_h):
    """Roughness xH is the relief the robot meets: peak-to-peak within its footprint along its path, ±15%."""
    bot = copy.deepcopy(robot)
    x, y = bot.vertex_xy()
    along = (x >= bot.start_xy_m[0]) & (x <= bot.start_xy_m[0] + 8.0)  # the walks stay within 8 m
    path = np.abs(y) <= 0.5  # and within half a metre of the start line
    reliefs = []
    for seed in (0, 1, 2, 1000, 1001, 1002):  # training terrains and the cross-evaluation's
        bot.set_terrain(roughness_h, seed)
        reliefs.append(window_relief(bot.heights_m, bot.relief_window)[np.ix_(path, along)].ravel())
    ratio = np.concatenate(reliefs) / (roughness_h * bot.standing_height_m)
    low, median, high = np.percentile(ratio, [5, 50, 95])
    assert median == pytest.approx(1.0, abs=0.03)
    assert low >= 0.85 and high <= 1.15  # 90% of the footprint windows within ±15% of the label
    window_m = (np.array(bot.relief_window) - 1) * bot.cell_m
    np.testing.assert_allclose(window_m[::-1], 2 * bot.feet_half_m, atol=bot.cell_m / 2)
