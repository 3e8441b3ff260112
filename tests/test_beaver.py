"""The beaver-like robot in MuJoCo (seed 000): its build, buoyancy and trim, the webs, and paddling's effects."""

import math

import mujoco
import numpy as np
import pytest

from bioswim.control.paddling import (
    PaddlingGait,
    action_offsets_rad,
    ankle_trajectory,
    foot_angle,
)
from bioswim.entries import entry, make_part, make_robot
from bioswim.robots.beaver import JOINTS, Beaver
from bioswim.robots.divergence import Diverged

G = 9.81
TRANSIENT_S, SWIM_S = 5.0, 15.0  # the pitch settles within a few cycles; it is measured from 5 s to 15 s


def paddling_gait(gait: str = "synchronous", **overrides) -> PaddlingGait:
    """The beaver task's paddling gait as its studies build it (conf/task/pitch_hold_sync.yaml), with overrides."""
    return make_part("task", "pitch_hold_sync", "gait", robot_entry="beaver", gait=gait, **overrides)


@pytest.fixture(scope="module")
def robot() -> Beaver:
    beaver = make_robot("beaver")
    beaver.set_gait(paddling_gait().cycle_targets())  # trimmed for the gait's cycle, as pitch_hold trims it
    return beaver


def swim(robot: Beaver, gait: PaddlingGait, seconds: float = SWIM_S) -> dict[str, np.ndarray]:
    """Pitch (rad) and x (m) after each physics step under the open-loop gait, from reset."""
    robot.reset()
    dt = robot.timestep_s
    targets = gait.joint_targets(dt * np.arange(1, round(seconds / dt) + 1))
    pitch, x = np.empty(len(targets)), np.empty(len(targets))
    for k, row in enumerate(targets):
        robot.step(row)
        pitch[k], x[k] = robot.pitch(), robot.position()[0]
    start = round(TRANSIENT_S / dt)
    return {"pitch": pitch[start:], "speed": (x[-1] - x[start]) / (dt * (len(x) - 1 - start))}


@pytest.fixture(scope="module")
def swims(robot) -> dict[str, dict[str, np.ndarray]]:
    return {gait: swim(robot, paddling_gait(gait)) for gait in ("synchronous", "alternate")}


def mean_pose() -> np.ndarray:
    """The default gait's cycle-mean joint targets (the pose the trim is nearly for)."""
    return paddling_gait().cycle_targets().mean(axis=0)


# --- the build -------------------------------------------------------------------------------------------------


def test_the_model_has_seven_servos_two_passive_webs_and_the_papers_mass(robot):
    m = robot.model
    assert m.nu == 7 and m.nq == m.nv == 3 + 7 + 2
    for a, name in enumerate(JOINTS):
        assert m.actuator(a).name == name and m.joint(m.actuator_trnid[a, 0]).name == name
    for side in ("left", "right"):
        web = m.joint(f"web_{side}")
        assert web.id not in m.actuator_trnid[:, 0]
        fold = math.radians(entry("robot", "beaver").web_fold_deg)
        np.testing.assert_allclose(m.jnt_range[web.id], [0.0, fold])  # open stop at 0, folds back
    assert robot.joint_limits_rad.shape == (7, 2)
    np.testing.assert_allclose(robot.joint_limits_rad[3:6], -robot.joint_limits_rad[0:3, ::-1])  # mirror-mounted
    # the solid mass is the paper's 3.25 kg; the rest of the bodies' mass is the water they carry along
    solid = m.body_mass.sum() - sum(v for k, v in robot.added_mass_kg.items() if not k.startswith("cabin"))
    assert solid == pytest.approx(3.25, abs=1e-9)
    assert (robot.thigh_length_m, robot.calf_length_m) == (0.1, 0.1)
    assert robot.model.opt.integrator == mujoco.mjtIntegrator.mjINT_IMPLICITFAST


def test_reset_is_at_rest_at_the_gaits_start_at_its_still_water_pitch(robot):
    robot.step(np.zeros(7), nstep=50)
    robot.reset()
    still = robot.rest_pitch_rad(robot.rest_pose_rad)
    assert robot.time_s() == 0.0 and robot.pitch() == still and robot.pitch_rate() == 0.0
    assert math.degrees(still) < -1.0  # the legs forward at the kick's start put the CoM ahead of the CoB
    np.testing.assert_array_equal(robot.position(), [0.0, 0.0])
    np.testing.assert_allclose(robot.joint_angles(), paddling_gait().joint_targets(0.0)[0])
    np.testing.assert_array_equal(robot.web_angles(), [0.0, 0.0])


def test_held_at_a_pose_the_robot_stays_at_its_still_water_pitch(robot):
    """The CoB straight above the CoM is the pose's equilibrium: a robot left there stays (the servos sag a little)."""
    robot.reset()
    still = robot.rest_pitch_rad(robot.rest_pose_rad)
    for _ in range(20):
        robot.step(robot.rest_pose_rad, nstep=100)
        assert abs(robot.pitch() - still) < math.radians(0.5)
    robot.reset(pitch_rad=0.1)
    assert robot.pitch() == 0.1


def test_an_applied_pitch_moment_turns_the_robot_nose_up(robot):
    robot.reset()
    start = robot.pitch()
    robot.apply_pitch_moment(0.05)
    robot.step(robot.rest_pose_rad, nstep=100)
    assert robot.pitch() > start + math.radians(1.0)
    robot.reset()
    assert robot.data.qfrc_applied[2] == 0.0


def test_the_model_puts_the_ankle_and_foot_where_the_gaits_kinematics_says(robot):
    """The robot's joints follow the command convention of `bioswim.control.paddling`, both legs."""
    gait = paddling_gait("alternate")
    m, d = robot.model, mujoco.MjData(robot.model)
    for t in np.linspace(0.0, 1.0, 9, endpoint=False):
        d.qpos[:] = 0.0
        for name, value in zip(JOINTS, gait.joint_targets(t)[0], strict=True):
            d.qpos[m.jnt_qposadr[m.joint(name).id]] = value
        mujoco.mj_kinematics(m, d)
        for side, phase in (("left", t), ("right", t - 0.5)):
            hip, ankle, toe = (d.site(f"{s}_{side}").xpos for s in ("hip", "ankle", "toe"))
            # leg frame: X back (world −x), Y down (world −z)
            np.testing.assert_allclose([hip[0] - ankle[0], hip[2] - ankle[2]], ankle_trajectory(phase), atol=1e-9)
            foot = math.atan2(ankle[2] - toe[2], ankle[0] - toe[0])
            expected = foot_angle(phase, math.radians(110), math.radians(20), 0.4, 0.5)
            assert foot == pytest.approx(float(expected), abs=1e-9)


def test_k_alter_offsets_move_both_feet_the_same_way_k_syn_opposite(robot):
    m, d = robot.model, mujoco.MjData(robot.model)

    def toes(pose):
        d.qpos[:] = 0.0
        for name, value in zip(JOINTS, pose, strict=True):
            d.qpos[m.jnt_qposadr[m.joint(name).id]] = value
        mujoco.mj_kinematics(m, d)
        return np.array([d.site(f"toe_{side}").xpos[[0, 2]] for side in ("left", "right")])

    pose = mean_pose()
    base = toes(pose)
    moved = toes(pose + action_offsets_rad(0, "alternate")) - base
    assert np.linalg.norm(moved[0]) > 0.01
    np.testing.assert_allclose(moved[0], moved[1], atol=1e-9)
    moved = toes(pose + action_offsets_rad(0, "synchronous", authority=0.05)) - base
    assert np.dot(moved[0], moved[1]) < -0.8 * np.linalg.norm(moved[0]) * np.linalg.norm(moved[1])


def test_the_gaits_stay_inside_the_joint_limits_and_the_servos_track_them(robot):
    for gait in ("synchronous", "alternate"):
        targets = paddling_gait(gait).cycle_targets()
        for action in (0, 9):
            shifted = targets + action_offsets_rad(action, gait)
            assert np.all(shifted >= robot.joint_limits_rad[:, 0]) and np.all(shifted <= robot.joint_limits_rad[:, 1])
    gait = paddling_gait()
    robot.reset()
    dt = robot.timestep_s
    error, torque = [], []
    for row in gait.joint_targets(dt * np.arange(1, round(3.0 / dt) + 1)):
        robot.step(row)
        error.append(robot.joint_angles() - row)
        torque.append(robot.data.actuator_force.copy())
    assert np.max(np.abs(np.degrees(error[round(1.0 / dt) :]))) < 5.0
    assert np.max(np.abs(torque)) < robot.model.actuator_forcerange[0, 1]  # below the stall torque


# --- buoyancy and trim -----------------------------------------------------------------------------------------


def static_force(robot: Beaver, pitch_rad: float, pose: np.ndarray) -> np.ndarray:
    """Generalized static force (weight, buoyancy) on the root (x, z, pitch) at rest in a pose."""
    d = mujoco.MjData(robot.model)
    for name, value in zip(JOINTS, pose, strict=True):
        d.qpos[robot.model.jnt_qposadr[robot.model.joint(name).id]] = value
    d.qpos[2] = pitch_rad
    mujoco.mj_forward(robot.model, d)
    return (d.qfrc_passive - d.qfrc_bias)[:3]


def test_neutral_buoyancy_with_the_cob_above_the_cycle_averaged_com(robot):
    for pose in (np.zeros(7), mean_pose(), robot.rest_pose_rad):
        assert static_force(robot, 0.0, pose)[1] == pytest.approx(0.0, abs=1e-9)  # buoyancy = weight
    com, cob = np.mean([robot.centres(pose) for pose in paddling_gait().cycle_targets()], axis=0)
    assert cob[0] - com[0] == pytest.approx(0.0, abs=1e-9)
    assert cob[1] - com[1] == pytest.approx(robot.cob_above_com_m, abs=1e-9)


def test_trim_places_the_cob_over_the_mean_com_of_other_poses():
    robot = make_robot("beaver")
    poses = paddling_gait(stroke_center_x_m=0.02).cycle_targets()
    robot.trim(poses)
    com, cob = np.mean([robot.centres(pose) for pose in poses], axis=0)
    np.testing.assert_allclose(cob - com, [0.0, robot.cob_above_com_m], atol=1e-9)
    assert static_force(robot, 0.0, poses.mean(axis=0))[1] == pytest.approx(0.0, abs=1e-9)


def test_tilted_the_body_feels_a_restoring_moment_and_returns(robot):
    pose = mean_pose()
    for tilt in (-10.0, 10.0):
        moment = static_force(robot, math.radians(tilt), pose)[2]
        assert moment == pytest.approx(-3.25 * G * robot.cob_above_com_m * math.sin(math.radians(tilt)), rel=0.05)
    robot.reset(pose_rad=pose)
    robot.data.qpos[2] = math.radians(10.0)
    pitch = []
    for _ in range(200):  # 20 s, sampled every 0.1 s
        robot.step(pose, nstep=round(0.1 / robot.timestep_s))
        pitch.append(math.degrees(robot.pitch()))
    assert min(pitch[:30]) < 0.0  # it swings back through level within 3 s
    assert max(np.abs(pitch[-50:])) < 0.4 * 10.0  # and the swing decays (the water damps it)


def test_with_legs_still_the_body_stays_still(robot):
    pose = mean_pose()
    robot.reset(pose_rad=pose)
    pitch = []
    for _ in range(50):
        robot.step(pose, nstep=round(0.1 / robot.timestep_s))
        pitch.append(robot.pitch())
    assert robot.time_s() == pytest.approx(5.0)
    assert max(np.abs(np.degrees(pitch))) < 1.0
    assert np.linalg.norm(robot.position()) < 0.002


# --- the webs --------------------------------------------------------------------------------------------------


def test_the_web_opens_on_the_kick_and_folds_on_the_recovery(robot):
    """The hip swung back and forth at one speed from the gait's mean pose: more drag backward (kick)."""
    pose = mean_pose()
    amplitude, speed = math.radians(20.0), 2.0  # rad, rad/s: a triangle wave
    period = 4 * amplitude / speed
    dt = robot.timestep_s
    t = dt * np.arange(1, round(4 * period / dt) + 1)
    hip = amplitude * (2 / math.pi) * np.arcsin(np.sin(2 * math.pi * t / period))  # triangle, starts backward
    swing = np.zeros((len(t), 7))
    swing[:, 0], swing[:, 3] = hip, -hip  # both thighs back together (mirror-mounted servos)
    robot.reset(pose_rad=pose)
    hip_dof = robot.model.jnt_dofadr[robot.model.joint("hip_left").id]
    torque, web, kick, recovery = [], [], [], []
    for k in range(len(t)):
        robot.step(pose + swing[k])
        if t[k] > period:
            torque.append(robot.data.qfrc_fluid[hip_dof])  # the water's torque on the whole leg about the hip
            web.append(math.degrees(robot.web_angles()[0]))
            moving_back = hip[min(k + 1, len(hip) - 1)] > hip[k]
            mid = abs(hip[k]) < 0.5 * amplitude
            kick.append(mid and moving_back)
            recovery.append(mid and not moving_back)
    torque, web, kick, recovery = (np.array(v) for v in (torque, web, kick, recovery))
    # mid-stroke the water's torque opposes the leg's motion, and is larger on the kick
    assert np.mean(-torque[kick]) > 0 and np.mean(torque[recovery]) > 0
    assert np.mean(-torque[kick]) > 1.5 * np.mean(torque[recovery])
    assert np.mean(web[kick]) < 5.0 and np.mean(web[recovery]) > 30.0


# --- paddling ----------------------------------------------------------------------------------------------------


def test_synchronous_paddling_pitches_the_body_and_swims_forward(swims):
    sync = swims["synchronous"]
    assert np.ptp(np.degrees(sync["pitch"])) > 4.0
    assert sync["speed"] > 0.01


def cycle_swing(pitch: np.ndarray, robot: Beaver) -> float:
    """The pitch's mean peak-to-peak swing within one paddling cycle (the gait's own), over whole cycles (rad)."""
    cycle = round(1.0 / (paddling_gait().frequency_hz * robot.timestep_s))
    whole = len(pitch) // cycle * cycle
    return float(np.ptp(pitch[:whole].reshape(-1, cycle), axis=1).mean())


def test_alternate_paddling_pitches_less_than_synchronous(swims, robot):
    """Within a stroke: the legs half a cycle apart cancel much of each other's pitch moment."""
    sync, alternate = swims["synchronous"], swims["alternate"]
    assert cycle_swing(alternate["pitch"], robot) < 0.5 * cycle_swing(sync["pitch"], robot)
    assert alternate["speed"] > 0.01


def test_webs_work_on_the_kick_in_the_gait(robot):
    gait = paddling_gait("alternate")
    robot.reset()
    dt = robot.timestep_s
    t = dt * np.arange(1, round(4.0 / dt) + 1)
    direction = gait.stroke_direction(t)
    webs = np.empty((len(t), 2))
    for k, row in enumerate(gait.joint_targets(t)):
        robot.step(row)
        webs[k] = robot.web_angles()
    late = t > 2.0
    for leg in range(2):
        kick = late & (direction[:, leg] > 0)
        recovery = late & (direction[:, leg] < 0)
        assert np.degrees(webs[kick, leg]).mean() + 10.0 < np.degrees(webs[recovery, leg]).mean()


# --- the step paths ------------------------------------------------------------------------------------------


def test_step_trajectory_equals_stepping_row_by_row(robot):
    gait = paddling_gait("alternate")
    rows = gait.joint_targets(np.arange(40) * 0.025) + 0.5  # some rows beyond the joint limits: clipped
    robot.reset()
    robot.step_trajectory(rows, substeps=3)
    state_a = np.concatenate([robot.data.qpos, robot.data.qvel, robot.data.ctrl, [robot.data.time]])
    robot.reset()
    for row in rows:
        robot.step(row, nstep=3)
    state_b = np.concatenate([robot.data.qpos, robot.data.qvel, robot.data.ctrl, [robot.data.time]])
    np.testing.assert_array_equal(state_a, state_b)
    assert np.all(robot.data.ctrl <= robot.joint_limits_rad[:, 1])


def test_targets_are_clipped_to_the_joint_limits(robot):
    robot.reset()
    robot.step(np.full(7, 10.0))
    np.testing.assert_array_equal(robot.data.ctrl, robot.joint_limits_rad[:, 1])


def test_a_non_finite_state_raises_diverged(robot, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # MuJoCo logs the bad state to MUJOCO_LOG.TXT in the working directory
    robot.reset()
    robot.data.qvel[2] = np.nan
    with pytest.raises(Diverged):
        robot.step(robot.rest_pose_rad)
    robot.reset()
    robot.data.qvel[0] = np.nan
    with pytest.raises(Diverged):
        robot.step_trajectory(np.tile(robot.rest_pose_rad, (3, 1)), substeps=2)
    robot.reset()
    assert math.isfinite(robot.pitch())
