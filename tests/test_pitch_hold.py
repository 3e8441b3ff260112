"""The beaver's pitch-hold task (seed 000): spec conformance, the reward of eq. 11-15, the baselines."""

import math

import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

from bioswim.algos.open_loop import GaitOnly
from bioswim.entries import make_algo, make_task
from bioswim.evaluate.episodes import mean_over_episodes, run_episode
from bioswim.evaluate.references import GaitAndTrim
from bioswim.tasks.pitch_hold import HISTORY, PitchHold, steps_to_stable


def task(gait: str = "sync", **options) -> PitchHold:
    """The beaver's pitch-hold task of conf/task/pitch_hold_<gait>.yaml, shortened."""
    return make_task(f"pitch_hold_{gait}", "beaver", **{"episode_steps": 12, "settle_s": 0.5, **options})


class StubRobot:
    """A robot whose pitch follows a script, one value per control step: to check the reward by hand."""

    timestep_s = 0.05
    rest_pose_rad = np.zeros(7)

    def __init__(self, pitches_deg):
        self.pitches = iter(np.radians(pitches_deg))
        self.current = 0.0

    def set_gait(self, cycle):
        del cycle

    def reset(self, rng=None, pitch_rad=None):
        del rng, pitch_rad

    def rest_pitch_rad(self, pose):
        del pose
        return 0.0

    def apply_pitch_moment(self, moment):
        assert moment == 0.0

    def time_s(self):
        return 0.0

    def step_trajectory(self, targets, substeps):
        del targets, substeps
        self.current = next(self.pitches)

    def pitch(self):
        return self.current

    def joint_angles(self):
        return np.zeros(7)


# a calm pool and an exact sensor reading at every physics step, for the stub
EXACT = {"disturbance_ratio": 0.0, "imu_noise_deg": 0.0, "imu_rate_hz": 1000.0, "initial_pitch_deg": 0.0}


def test_the_env_follows_gymnasiums_api():
    check_env(task(), skip_render_check=True)


def test_observation_is_joint_angles_pitch_done_and_on_goal():
    env = task()
    observation, _ = env.reset(seed=0)
    assert observation.shape == (10,)
    np.testing.assert_allclose(observation[:7], env.robot.joint_angles(), atol=1e-6)
    assert observation[7] == pytest.approx(env.robot.pitch(), abs=math.radians(2.0))  # the IMU's reading
    exact_env = task(**EXACT)
    exact, _ = exact_env.reset(seed=0)
    assert exact[7] == pytest.approx(exact_env.robot.pitch(), abs=1e-6)
    assert env.action_space.n == 10


def test_reward_terms_against_a_hand_computation():
    weights = {"weight_pitch": 1.0, "weight_reach": 1.0, "weight_stroke": 0.0, "weight_reward_trend": 0.2,
               "weight_pitch_trend": 0.5}  # fmt: skip
    pitches = [0.5, 0.5, 0.5, 0.5, 0.5, 2.0]
    env = make_task("pitch_hold_sync", StubRobot(pitches), "beaver", band_deg=1.0, settle_s=0.0, **weights, **EXACT)
    env.reset(seed=0)
    rewards, history = [], []
    for k, pitch in enumerate(pitches):
        _, reward, _, _, info = env.step(4)
        on_goal = k >= HISTORY - 1 and all(abs(p) <= 1.0 for p in pitches[k - HISTORY + 1 : k + 1])
        assert info["on_goal"] == on_goal
        base = 3.0 * math.exp(-(pitch**2)) + 2.0 * float(on_goal)
        trend = 0.2 * math.exp(base - np.mean(history[-HISTORY:])) if history else 0.2
        mean_pitch = np.mean(pitches[max(0, k - HISTORY) : k]) if k else pitch
        pitch_trend = 0.5 * math.exp(-abs(pitch - mean_pitch))
        assert reward == pytest.approx(base + trend + pitch_trend, rel=1e-12), k
        history.append(base)
        rewards.append(reward)
    assert rewards[4] > rewards[3]  # the goal reached after 5 steps in the band adds r_r


def test_an_episode_ends_when_the_pitch_passes_its_limit():
    env = make_task("pitch_hold_sync", StubRobot([10.0, 50.0]), "beaver", settle_s=0.0, **EXACT)
    env.reset(seed=0)
    assert not env.step(0)[2]
    observation, _, terminated, _, _ = env.step(0)
    assert terminated
    assert observation[8] == 1.0  # done is observed


def test_steps_to_stable():
    assert steps_to_stable(np.array([False, True, True, True, True, True])) == 1
    assert steps_to_stable(np.array([True] * 6 + [False])) is None
    assert steps_to_stable(np.array([False, False, True, True])) is None  # fewer than 5 steps in the band


def test_action_loops_shift_the_pitch_and_the_plain_gait_is_none():
    env = task("alternate", episode_steps=40, **EXACT)
    plain, _ = run_episode(env, lambda observation: None)
    first, _ = run_episode(env, lambda observation: 0)
    middle, _ = run_episode(env, lambda observation: 5)
    last, _ = run_episode(env, lambda observation: 9)
    assert first["pitch_max_deg"] == plain["pitch_max_deg"]  # eq. 17: loop 0 is the planned gait
    assert first["pitch_max_deg"] > middle["pitch_max_deg"] > last["pitch_max_deg"]  # the loops have authority
    assert plain["mean_forward_speed"] > 0


def test_baselines_report_the_plain_gait_and_the_best_constant_loop(tmp_path):
    env = task("alternate", episode_steps=20)
    plain, _ = GaitOnly().execute(env, seed=0, run_dir=tmp_path)
    best, tables = make_algo("best_constant").execute(env, seed=0, run_dir=tmp_path)
    assert len(tables["metrics"]["action"]) == 10
    assert best["in_band_fraction"] == max(tables["metrics"]["in_band_fraction"])
    replay = make_algo("best_constant").load_policy(env, tmp_path)
    assert replay(None) == best["action"]
    seeds = [1001, 1002]
    comparison, references = GaitAndTrim(test_seeds=seeds)(env, plain, make_policy=lambda: replay)
    assert list(references["controllers"]["controller"]) == ["gait_only", "best_constant", "learned"]
    # the replayed loop is tested on the held-out episodes: its row equals a constant loop's there
    held, _ = mean_over_episodes(env, lambda: replay, seeds)
    assert comparison["in_band_fraction"] == held["in_band_fraction"]
    assert references["controllers"]["in_band_fraction"][2] == held["in_band_fraction"]
    assert references["controllers"]["in_band_fraction"][1] >= held["in_band_fraction"]  # the best of the 10 there
    gait_only = GaitAndTrim(test_seeds=seeds)(env, plain, make_policy=lambda: lambda observation: None)[0]
    assert gait_only["pitch_range_ratio_to_gait"] == pytest.approx(1.0)  # the plain gait against itself


def test_test_episodes_average_each_metric_and_differ_from_the_training_evaluation():
    env = task("alternate", episode_steps=10)
    mean, series = mean_over_episodes(env, lambda: lambda observation: 3, [1001, 1002, 1003])
    each = [run_episode(env, lambda observation: 3, seed=seed)[0] for seed in (1001, 1002, 1003)]
    assert mean["in_band_fraction"] == pytest.approx(np.mean([m["in_band_fraction"] for m in each]))
    assert mean["stable"] == pytest.approx(np.mean([float(m["stable"]) for m in each]))
    assert mean["gait"] == "alternate"
    np.testing.assert_array_equal(
        series["pitch_deg"], run_episode(env, lambda observation: 3, seed=1001)[1]["pitch_deg"]
    )
    assert each[0]["pitch_min_deg"] != run_episode(env, lambda observation: 3, seed=0)[0]["pitch_min_deg"]
