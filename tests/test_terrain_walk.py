"""The hexapod's terrain walk (seed 002): spec conformance, the reward, the cross-evaluation."""

import copy

import mujoco
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

from bioswim.entries import make_reference, make_robot, make_task
from bioswim.tasks.terrain_walk import TerrainWalk


def walk(**options) -> TerrainWalk:
    return make_task("terrain_walk", "hexapod", episode_steps=20, **options)


def test_the_env_follows_gymnasiums_api():
    check_env(walk(), skip_render_check=True)


def test_observation_holds_pose_joints_and_contacts():
    env = walk()
    observation, _ = env.reset(seed=0)
    for _ in range(30):  # until it stands on some feet
        observation, *_ = env.step(np.zeros(18, dtype=np.float32))
    robot = env.robot
    assert observation.shape == (3 + 4 + 18 + 6,)
    readouts = [robot.body_position(), robot.body_quaternion(), robot.joint_angles(), robot.foot_contacts()]
    np.testing.assert_array_equal(observation, np.concatenate(readouts).astype(np.float32))
    assert 0 < observation[25:].sum() <= 6


def test_an_action_past_its_range_commands_the_servos_limit():
    """Actions are clipped to ±1 of the joints' speed limit."""
    env = walk()
    env.reset(seed=0)
    action = np.array([5.0, -5.0, 1.0, -1.0, 0.5, -0.25] * 3, dtype=np.float32)
    env.step(action)
    limit = env.robot.max_joint_speed_rad_s
    np.testing.assert_allclose(env.robot.data.ctrl, np.clip(action, -1.0, 1.0).astype(np.float64) * limit, rtol=1e-6)
    assert np.abs(env.robot.data.ctrl).max() == limit


def test_reward_is_progress_plus_the_leg_count_term():
    env = walk(tripod_bonus=1.0, many_lifted_penalty=-1.0, other_legs_bonus=0.0, gait_weight=0.001)
    env.reset(seed=0)
    x = env.robot.body_position()[0]
    _, reward, _, _, info = env.step(np.zeros(18))
    progress = env.robot.body_position()[0] - x
    case = {3: 1.0}.get(info["legs_lifted"], -1.0 if info["legs_lifted"] > 3 else 0.0)
    assert reward == pytest.approx(progress + 0.001 * case, abs=1e-12)


def test_cross_evaluation_walks_every_terrain_and_restores_the_trained_one():
    env = walk()
    trained = (env.robot.terrain_roughness_h, env.robot.terrain_seed)
    summary, tables = make_reference("terrains", roughness_h=[0.0, 1.0], episodes=2)(
        env, {}, lambda: lambda observation: np.zeros(18)
    )
    table = tables["cross_eval"]
    assert list(table["eval_roughness_h"]) == [0.0, 0.0, 1.0, 1.0]
    assert np.all(table["train_roughness_h"] == trained[0])
    assert set(summary) == {"distance_on_0h_m", "distance_on_1h_m"}
    assert (env.robot.terrain_roughness_h, env.robot.terrain_seed) == trained


def test_a_walk_ends_at_the_fields_edge_before_it_falls_off():
    """On the first 10 m field a learned gait walked off its end and fell (diverged): the walk ends at the edge."""
    robot = make_robot("hexapod", arena_length_m=2.0, start_margin_m=0.5)
    task = make_task("terrain_walk", robot)
    task.reset(seed=0)
    assert not robot.is_off_field()
    robot.data.qpos[0] = robot.arena_length_m / 2 - robot.footprint_half_m[0] + 0.01  # a step from the edge
    mujoco.mj_forward(robot.model, robot.data)
    _, _, terminated, truncated, _ = task.step(np.zeros(robot.joint_count, dtype=np.float32))
    assert robot.is_off_field() and terminated and not truncated


def test_a_copys_configuration_reads_its_own_qpos_and_cannot_write_it():
    original = walk()
    original.reset(seed=0)
    duplicate = copy.deepcopy(original)
    duplicate.step(np.ones(18, dtype=np.float32))
    for env in (original, duplicate):
        configuration = env.robot.configuration()
        assert np.shares_memory(configuration, env.robot.data.qpos) and not configuration.flags.writeable
    assert not np.array_equal(original.robot.configuration(), duplicate.robot.configuration())
