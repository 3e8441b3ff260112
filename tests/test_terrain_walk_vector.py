"""The land walk's batched path: each env's transitions are TerrainWalk's alone, number for number.

PPO learns on it, to the last bit, what it learns on SB3's DummyVecEnv of Monitored copies.
"""

import copy

import gymnasium as gym
import numpy as np
import pytest
import torch
from gymnasium.vector import AutoresetMode
from stable_baselines3.common.monitor import Monitor
from stable_baselines3.common.vec_env import DummyVecEnv

import bioswim  # noqa: F401
from bioswim.entries import make_algo, make_robot, make_task
from bioswim.learn.vec_env import BatchedVecEnv
from bioswim.robots.divergence import Diverged
from bioswim.robots.hexapod_fleet import HexapodFleet
from bioswim.tasks.terrain_walk import TerrainWalk

ENVS = 5


def short_walk(**robot_keys) -> TerrainWalk:
    """A walk of 7-step episodes; with a 2° "flip" tilt, random joint speeds end some episodes early, apart."""
    return make_task("terrain_walk", make_robot("hexapod", **robot_keys), episode_steps=7)


def random_actions(steps: int) -> np.ndarray:
    """Joint-speed actions past their range too (the task clips them), envs × 18 a step."""
    return np.random.default_rng(0).uniform(-1.5, 1.5, size=(steps, ENVS, 18)).astype(np.float32)


@pytest.mark.parametrize("threads", [1, 2, 3])
def test_batched_walk_steps_like_sb3s_dummy_vec_env(threads):
    task = short_walk(flip_tilt_deg=2.0)
    batched = BatchedVecEnv(task.vectorized(ENVS, threads))
    dummy = DummyVecEnv([lambda: Monitor(copy.deepcopy(task)) for _ in range(ENVS)])
    np.testing.assert_array_equal(batched.reset(), dummy.reset())
    ends = {"terminated": 0, "truncated": 0}
    for action in random_actions(30):
        (b_obs, b_rew, b_done, b_info), (d_obs, d_rew, d_done, d_info) = batched.step(action), dummy.step(action)
        np.testing.assert_array_equal(b_obs, d_obs)
        np.testing.assert_array_equal(b_rew, d_rew)
        np.testing.assert_array_equal(b_done, d_done)
        for b, d in zip(b_info, d_info, strict=True):
            assert b.keys() == d.keys()
            assert (b["legs_lifted"], b["x_m"], b["TimeLimit.truncated"]) == (
                d["legs_lifted"],
                d["x_m"],
                d["TimeLimit.truncated"],
            )
            if "episode" in d:
                np.testing.assert_array_equal(b["terminal_observation"], d["terminal_observation"])
                assert b["episode"]["l"] == d["episode"]["l"]
                assert b["episode"]["r"] == pytest.approx(d["episode"]["r"], abs=1e-6)  # Monitor rounds it to 1e-6
                ends["truncated" if d["TimeLimit.truncated"] else "terminated"] += 1
    assert ends["terminated"] > 0 and ends["truncated"] > 0  # both kinds of end, at different steps
    batched.close()


def test_the_vector_env_resets_an_ended_env_in_the_same_step():
    vector = short_walk().vectorized(2, 1)
    assert vector.metadata["autoreset_mode"] == AutoresetMode.SAME_STEP
    first, _ = vector.reset(seed=0)
    for _ in range(7):
        observations, _, terminated, truncated, info = vector.step(np.zeros((2, 18), dtype=np.float32))
    assert truncated.all() and not terminated.any()
    np.testing.assert_array_equal(observations, first)  # the new episodes' first observations
    assert info["_final_obs"].all() and info["final_obs"][0].shape == (31,)
    assert not np.array_equal(info["final_obs"][0], first[0])  # the robot had moved by the episode's end
    np.testing.assert_array_equal(info["final_info"]["x_m"], [final[0] for final in info["final_obs"]])
    assert not info["_x_m"].any()  # the step's own values are the new episodes' (none yet), as Gymnasium's
    vector.close()


def test_gymnasium_builds_the_vector_env_from_its_id():
    vector = gym.make_vec("bioswim/HexapodTerrain-v0", num_envs=3, vectorization_mode="vector_entry_point", threads=2)
    observations, _ = vector.reset(seed=0)
    assert observations.shape == (3, 31) and vector.fleet._threads.threads == 2
    observations, rewards, *_ = vector.step(np.zeros((3, 18), dtype=np.float32))
    assert rewards.shape == (3,) and vector.observation_space.contains(observations)
    vector.close()


@pytest.mark.parametrize("env_id", ["bioswim/HexapodTerrain-v0", "bioswim/FishSpeed-v0"])
def test_a_vector_env_takes_gymnasiums_seeds_one_per_env(env_id):
    vector = gym.make_vec(env_id, num_envs=3, vectorization_mode="vector_entry_point")
    by_list, _ = vector.reset(seed=[5, 6, 7])
    assert vector.unwrapped.np_random_seed == 5
    np.testing.assert_array_equal(by_list, vector.reset(seed=5)[0])  # the envs start as they do from one seed
    with pytest.raises(ValueError, match="seed: one int, or a list of 3 seeds"):
        vector.reset(seed=[1, 2])
    vector.close()


def test_the_vector_entry_point_refuses_a_render_mode():
    with pytest.raises(ValueError, match="render_mode"):
        gym.make_vec(
            "bioswim/HexapodTerrain-v0", num_envs=2, vectorization_mode="vector_entry_point", render_mode="rgb_array"
        )


def test_a_diverged_copy_stops_the_fleet():
    fleet = HexapodFleet(make_robot("hexapod"), 3, 2)
    fleet.robots[1].data.qvel[0] = np.nan  # a blown-up copy
    with pytest.raises(Diverged):
        fleet.step(np.zeros((3, 18)), 1)
    fleet.close()


def test_ppo_learns_on_the_batched_walk_what_it_learns_on_monitored_copies(monkeypatch):
    """Two rollouts and their updates, episodes ending apart: the same policy to the last bit, either env under it."""
    parameters = []
    for batched in (True, False):
        if not batched:
            monkeypatch.delattr(TerrainWalk, "vectorized")
        model = make_algo("ppo_hexapod", hyperparameters={"n_steps": 32}).build(short_walk(flip_tilt_deg=2.0), seed=0)
        assert isinstance(model.get_env().venv, BatchedVecEnv) == batched
        model.learn(2 * 32 * model.n_envs)
        parameters.append([p.detach().clone() for p in model.policy.parameters()])
        model.get_env().close()
    for on_batched, on_copies in zip(*parameters, strict=True):
        assert torch.equal(on_batched, on_copies)
