"""Learners: the batched SB3 VecEnv, periodic evaluation, learning on a tiny budget, save and load."""

import gymnasium as gym
import numpy as np
import pytest
from stable_baselines3.common.monitor import Monitor
from stable_baselines3.common.vec_env import DummyVecEnv

import bioswim  # noqa: F401
from bioswim.algos.sb3 import SB3Learner, load_model
from bioswim.entries import make_algo, make_task
from bioswim.evaluate.episodes import run_episode
from bioswim.evaluate.references import compare_to_square_sweep
from bioswim.learn.vec_env import BatchedVecEnv
from bioswim.tasks.gait_metrics import dominant_frequency
from bioswim.tasks.swim_speed import SwimSpeed


def fish_task(**kwargs) -> SwimSpeed:
    return make_task(
        "swim_speed", "fish_ode", **{"amplitude_deg": 60.0, "episode_s": 2.0, "transient_s": 1.0, **kwargs}
    )


@pytest.mark.parametrize("observation", ["state", "state_command"])
@pytest.mark.parametrize("action", ["continuous", "discrete"])
def test_batched_vec_env_steps_like_sb3_dummy_vec_env(action, observation):
    n = 4
    batched = BatchedVecEnv(fish_task(action=action, observation=observation).vectorized(n))
    dummy = DummyVecEnv([lambda: Monitor(fish_task(action=action, observation=observation)) for _ in range(n)])
    rng = np.random.default_rng(0)
    np.testing.assert_array_equal(batched.reset(), dummy.reset())
    for _ in range(250):  # past the end of the 100-step episodes, twice
        if action == "discrete":
            actions = rng.integers(0, 3, size=n)
        else:
            actions = rng.uniform(-1, 1, size=(n, 1)).astype(np.float32)
        b_obs, b_rew, b_done, b_info = batched.step(actions)
        d_obs, d_rew, d_done, d_info = dummy.step(actions)
        np.testing.assert_allclose(b_obs, d_obs, rtol=1e-6, atol=1e-7)
        np.testing.assert_allclose(b_rew, d_rew, rtol=1e-6, atol=1e-9)
        np.testing.assert_array_equal(b_done, d_done)
        for bi, di in zip(b_info, d_info, strict=True):
            assert ("terminal_observation" in bi) == ("terminal_observation" in di)
            if "episode" in di:
                assert bi["episode"]["l"] == di["episode"]["l"]
                assert bi["episode"]["r"] == pytest.approx(di["episode"]["r"], rel=1e-5)
                np.testing.assert_allclose(bi["terminal_observation"], di["terminal_observation"], rtol=1e-6)


@pytest.mark.parametrize(
    "action, command, held", [("continuous", np.array([0.25], dtype=np.float32), 0.25), ("discrete", 0, -1.0)]
)
def test_state_command_observation_ends_with_the_command_just_held(action, command, held):
    task, plain = fish_task(action=action, observation="state_command"), fish_task(action=action)
    observation, _ = task.reset(seed=0)
    plain.reset(seed=0)
    assert observation.shape == (5,) and observation[4] == 0.0
    observation, *_ = task.step(command)
    assert observation[4] == held  # φc / Φ
    assert task.observation_space.contains(observation)
    np.testing.assert_array_equal(observation[:4], plain.step(command)[0])  # the state, as without the command


def test_dominant_frequency_of_a_known_signal():
    t = 0.02 * np.arange(400)
    assert dominant_frequency(np.sign(np.sin(2 * np.pi * 1.4 * t)), 0.02) == pytest.approx(1.4, abs=0.02)
    assert dominant_frequency(np.sin(2 * np.pi * 2.3 * t + 0.4), 0.02) == pytest.approx(2.3, abs=0.02)
    assert dominant_frequency(np.zeros(400), 0.02) == 0.0


def test_comparison_with_the_square_sweep():
    sweep = {"frequency_hz": np.array([0.5, 1.0, 1.5, 2.0]), "mean_speed": np.array([0.1, 0.3, 0.4, 0.2])}
    result = compare_to_square_sweep(0.36, 1.2, sweep)
    assert result == {
        "best_square_speed": 0.4,
        "best_square_frequency_hz": 1.5,
        "speed_ratio_to_best_square": pytest.approx(0.9),
        "frequency_ratio_to_best_square": pytest.approx(0.8),
    }


def random_policy_return(task: SwimSpeed, episodes: int = 5) -> float:
    rng = np.random.default_rng(0)
    returns = [run_episode(task, lambda obs: rng.uniform(-1, 1, (1,)))[0]["episode_return"] for _ in range(episodes)]
    return float(np.mean(returns))


def test_ppo_learns_to_swim_faster_than_a_random_policy_and_reloads(tmp_path):
    task = fish_task(episode_s=8.0, transient_s=4.0)
    learner = make_algo("ppo", total_steps=20_480, eval_every_steps=4096, n_envs=4, hyperparameters={"n_steps": 512})
    metrics, tables = learner.execute(task, seed=0, run_dir=tmp_path)
    assert metrics["episode_return"] > random_policy_return(fish_task(episode_s=8.0, transient_s=4.0)) + 5.0
    assert list(tables) == ["metrics", "episode", "training", "training_episodes"]
    assert tables["metrics"]["env_steps"][-1] >= 20_480
    training, episodes = tables["training"], tables["training_episodes"]
    assert len(training["reward"]) == 20_480 // 4  # every step of the first of the 4 envs
    assert np.all(episodes["length"] == 400)  # 8 s episodes of 20 ms steps
    np.testing.assert_allclose(episodes["episode_return"][0], training["reward"][:400].sum())
    model = load_model(tmp_path, "stable_baselines3.PPO")
    observation, _ = task.reset(seed=0)
    (tmp_path / "config.yaml").write_text("algo:\n  algorithm: stable_baselines3.PPO\n")
    again = load_model(tmp_path)  # the algorithm read from the run's config
    for _ in range(50):
        action, _ = model.predict(observation, deterministic=True)
        np.testing.assert_array_equal(action, again.predict(observation, deterministic=True)[0])
        observation, *_ = task.step(action)
    assert any((tmp_path / "tensorboard").rglob("events.out.tfevents.*"))


@pytest.mark.parametrize("name", ["sac", "droq", "crossq"])
def test_each_off_policy_algo_trains_evaluates_and_reloads_its_best_policy(tmp_path, name):
    task = fish_task(episode_s=0.4, transient_s=0.2)  # 20-step episodes
    learner = make_algo(name, total_steps=60, eval_every_steps=30, hyperparameters={"learning_starts": 20})
    metrics, _ = learner.execute(task, seed=0, run_dir=tmp_path)
    assert np.isfinite(metrics["episode_return"])
    model = load_model(tmp_path, algorithm=learner.algorithm, best=False)
    assert model.num_timesteps == 60 and model._n_updates > 0
    assert type(model).__name__ == {"sac": "SAC", "droq": "DroQ", "crossq": "CrossQ"}[name]


def test_train_freq_from_yaml_counts_episodes():
    from stable_baselines3.common.type_aliases import TrainFrequencyUnit

    learner = make_algo("droq", hyperparameters={"train_freq": [1, "episode"], "gradient_steps": 4})
    model = learner.build(fish_task(), seed=0)
    assert model.train_freq.frequency == 1 and model.train_freq.unit == TrainFrequencyUnit.EPISODE


def test_unknown_hyperparameter_is_rejected():
    from bioswim.entries import entry, resolved
    from bioswim.errors import ConfigError

    params = {**resolved("algo", "ppo", {"profile": entry("profile", "smoke")}), "hyperparameters": {"n_stepz": 3}}
    with pytest.raises(ConfigError, match=r"algo\.hyperparameters\.n_stepz"):
        SB3Learner.check_config(params, {})


def test_discrete_task_maps_actions_to_minus_zero_plus_phi():
    env = gym.make("bioswim/FishSpeedDiscrete-v0", amplitude_deg=40.0).unwrapped
    env.reset(seed=0)
    assert [env.normalized_command(a) for a in range(3)] == [-1.0, 0.0, 1.0]
    assert env.action_space == gym.spaces.Discrete(3)


def test_normalized_run_replays_its_best_episode_from_the_saved_files(tmp_path):
    task = fish_task()
    learner = make_algo(
        "ppo",
        total_steps=2048,
        eval_every_steps=1024,
        hyperparameters={"n_steps": 512},
        normalize_observations=True,
        normalize_rewards=True,
    )
    _, tables = learner.execute(task, seed=0, run_dir=tmp_path)
    assert (tmp_path / "vecnormalize.pkl").is_file()
    _, replay = run_episode(fish_task(), learner.load_policy(fish_task(), tmp_path))
    np.testing.assert_array_equal(replay["command_deg"], tables["episode"]["command_deg"])


@pytest.mark.parametrize("name", ["ppo", "sac"])
def test_a_model_built_without_a_tensorboard_folder_writes_nothing(tmp_path, monkeypatch, name):
    """SB3 logs to a new folder /tmp/SB3-<time> when given none: a learner built for the API or a bench must not."""
    import getpass
    import tempfile

    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path))
    monkeypatch.delenv("SB3_LOGDIR", raising=False)  # the test session's (conftest): SB3's own choice is under test
    hyperparameters = {"learning_starts": 10} if name == "sac" else {"n_steps": 64, "batch_size": 64}
    task = fish_task(episode_s=0.4, transient_s=0.2)
    model = make_algo(name, n_envs=1, hyperparameters=hyperparameters).build(task, seed=0)
    model.learn(64)
    assert model.num_timesteps == 64
    torch_cache = f"torchinductor_{getpass.getuser()}"  # torch's compile cache, made when torch._dynamo is imported
    assert {entry.name for entry in tmp_path.iterdir()} <= {torch_cache}


def test_the_training_record_keeps_the_task_s_rewards_when_the_learner_sees_normalized_ones(tmp_path):
    """With normalize_rewards (DroQ's default) the record once held VecNormalize's scaled rewards, 100-1000× them."""
    learner = make_algo("droq", total_steps=100, eval_every_steps=100, hyperparameters={"learning_starts": 20})
    assert learner.normalize_rewards
    _, tables = learner.execute(fish_task(episode_s=0.4, transient_s=0.2), seed=0, run_dir=tmp_path)
    model = load_model(tmp_path, algorithm=learner.algorithm, best=False)
    monitored = [episode["r"] for episode in model.ep_info_buffer]  # Monitor's returns: the task's own rewards
    np.testing.assert_allclose(tables["training_episodes"]["episode_return"], monitored, rtol=1e-5, atol=1e-6)
