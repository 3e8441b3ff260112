"""Every registered bioswim environment: spec conformance, determinism and the task's reward."""

from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env as gym_check_env
from stable_baselines3.common.env_checker import check_env as sb3_check_env

import bioswim  # noqa: F401
from bioswim.tasks.registry import ENVS

ENV_IDS = sorted(ENVS)


def rollout(env, seed: int, steps: int) -> tuple[np.ndarray, np.ndarray]:
    observation, _ = env.reset(seed=seed)
    env.action_space.seed(seed)
    observations, rewards = [observation], []
    for _ in range(steps):
        observation, reward, terminated, truncated, _ = env.step(env.action_space.sample())
        observations.append(observation)
        rewards.append(reward)
        if terminated or truncated:
            observation, _ = env.reset()
            observations.append(observation)
    return np.array(observations), np.array(rewards)


@pytest.mark.parametrize("env_id", ENV_IDS)
def test_env_passes_gymnasium_and_sb3_checkers(env_id):
    gym_check_env(gym.make(env_id).unwrapped, skip_render_check=True)
    sb3_check_env(gym.make(env_id), warn=False)


@pytest.mark.parametrize("env_id", ENV_IDS)
def test_env_is_deterministic(env_id):
    first = rollout(gym.make(env_id), seed=3, steps=200)
    second = rollout(gym.make(env_id), seed=3, steps=200)
    for a, b in zip(first, second, strict=True):
        np.testing.assert_array_equal(a, b)


@pytest.mark.parametrize("env_id", ENV_IDS)
def test_env_observations_stay_in_their_space(env_id):
    env = gym.make(env_id)
    observations, _ = rollout(env, seed=0, steps=100)
    assert all(env.observation_space.contains(o) for o in observations)


@pytest.mark.parametrize("env_id", ENV_IDS)
def test_env_renders_its_robot_as_an_rgb_array(env_id):
    env = gym.make(env_id, render_mode="rgb_array", width=96, height=64)
    assert env.render_mode == "rgb_array"
    env.reset(seed=0)
    first = env.render()
    assert first.shape == (64, 96, 3) and first.dtype == np.uint8
    assert first.std() > 0  # a picture, not a blank
    space = env.action_space
    full = space.n - 1 if isinstance(space, gym.spaces.Discrete) else space.high  # every joint to one end
    for _ in range(50):
        env.step(full)
    assert not np.array_equal(env.render(), first)  # the robot moved
    env.close()


@pytest.mark.filterwarnings("ignore:.*render_mode='human3d'")  # Gymnasium's warning before bioswim's error
def test_the_task_and_robot_keys_go_to_the_env_as_gym_make_kwargs():
    env = gym.make("bioswim/FishSpeed-v0", amplitude_deg=30.0, robot={"integrator": "backward_euler"}).unwrapped
    assert env.amplitude_rad == pytest.approx(np.radians(30.0))
    assert env.robot.coefficients.integrator == "backward_euler"
    rugged = gym.make("bioswim/HexapodTerrain-v0", robot_entry="hexapod_rugged_1h").unwrapped
    flat = gym.make("bioswim/HexapodTerrain-v0").unwrapped
    assert rugged.robot.model.hfield_data.std() > flat.robot.model.hfield_data.std()
    with pytest.raises(ValueError, match="render_mode='human3d'"):
        gym.make("bioswim/UBotSwim-v0", render_mode="human3d")


def test_fish_speed_reward_is_the_speed_over_the_last_second():
    env = gym.make("bioswim/FishSpeed-v0", episode_s=4.0, transient_s=1.0).unwrapped
    env.reset(seed=0)
    positions, rewards = [0.0], []
    for i in range(200):
        _, reward, terminated, truncated, _ = env.step(np.array([1.0 if (i // 18) % 2 else -1.0], dtype=np.float32))
        positions.append(env.robot.position())
        rewards.append(reward)
        assert not terminated
        assert truncated == (i == 199)
    window = 50  # 1 s of 20 ms steps
    for i in (10, 49, 120, 199):
        start = max(0, i + 1 - window)
        expected = (positions[i + 1] - positions[start]) / ((i + 1 - start) * 0.02)
        assert rewards[i] == pytest.approx(expected, rel=1e-9, abs=1e-12)


def test_fish_speed_vector_env_matches_the_single_env():
    vector = gym.make_vec("bioswim/FishSpeed-v0", num_envs=3, vectorization_mode="vector_entry_point", episode_s=2.0)
    single = gym.make("bioswim/FishSpeed-v0", episode_s=2.0).unwrapped
    vector.reset(seed=0)
    single.reset(seed=0)
    actions = np.sign(np.sin(0.25 * np.arange(101)))
    for step, a in enumerate(actions):
        batch = np.array([[a], [-a], [0.5 * a]], dtype=np.float32)
        v_obs, v_rew, _, v_trunc, _ = vector.step(batch)
        s_obs, s_rew, _, s_trunc, _ = single.step(batch[0])
        if step < 100:
            np.testing.assert_allclose(v_obs[0], s_obs, rtol=1e-6)
            assert v_rew[0] == pytest.approx(s_rew, rel=1e-9, abs=1e-12)
            assert bool(v_trunc[0]) == s_trunc
        else:  # the step after the episode's end resets every env
            assert not v_trunc.any()
            np.testing.assert_array_equal(v_obs, 0.0)


def test_the_readme_s_plain_sb3_example_runs_as_it_stands(tmp_path, monkeypatch, capsys):
    readme = (Path(__file__).parents[1] / "README.md").read_text()
    section = readme.split("## Use the envs without bioswim", 1)[1].split("\n## ", 1)[0]
    example = section.split("Plain Stable-Baselines3", 1)[1].split("```python\n", 1)[1].split("```", 1)[0]
    monkeypatch.chdir(tmp_path)  # its model.save writes here
    exec(compile(example, "README.md", "exec"), {})
    assert capsys.readouterr().out.startswith("return of the deterministic policy: ")
    assert (tmp_path / "ppo_fish.zip").is_file()
