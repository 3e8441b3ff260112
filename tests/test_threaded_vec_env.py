"""ThreadedVecEnv gives DummyVecEnv's transitions (resets included), a slow env stalling no other.

Also ppo_hexapod's other speed lever that is not the batched walk: its fused Adam takes SB3's Adam's steps.
"""

import copy
import threading

import gymnasium as gym
import numpy as np
import pytest
from stable_baselines3.common.monitor import Monitor
from stable_baselines3.common.vec_env import DummyVecEnv

from bioswim.entries import make_algo, make_robot, make_task
from bioswim.learn.threaded_vec_env import ThreadedVecEnv


def copies(n: int) -> list:
    """Factories of n copies of a short hexapod walk (episodes of 7 steps, so resets happen within the test)."""
    task = make_task("terrain_walk", make_robot("hexapod"), episode_steps=7)
    return [lambda: Monitor(copy.deepcopy(task)) for _ in range(n)]


@pytest.mark.parametrize("threads", [2, 3])
def test_threaded_steps_match_dummy_vec_env(threads):
    serial, threaded = DummyVecEnv(copies(5)), ThreadedVecEnv(copies(5), threads)
    serial.seed(3)
    threaded.seed(3)
    np.testing.assert_array_equal(serial.reset(), threaded.reset())
    actions = np.random.default_rng(0).uniform(-1, 1, size=(16, 5, 18)).astype(np.float32)
    for action in actions:
        (obs_a, rew_a, done_a, info_a), (obs_b, rew_b, done_b, info_b) = serial.step(action), threaded.step(action)
        np.testing.assert_array_equal(obs_a, obs_b)
        np.testing.assert_array_equal(rew_a, rew_b)
        np.testing.assert_array_equal(done_a, done_b)
        for a, b in zip(info_a, info_b, strict=True):
            assert a.keys() == b.keys()
            if "terminal_observation" in a:
                np.testing.assert_array_equal(a["terminal_observation"], b["terminal_observation"])
    for serial_env, threaded_env in zip(serial.envs, threaded.envs, strict=True):  # 16 steps: 2 episodes of 7
        assert serial_env.get_episode_rewards() == threaded_env.get_episode_rewards()
        assert len(threaded_env.get_episode_rewards()) == 2
    threaded.close()


def test_a_later_step_leaves_earlier_infos_alone():
    env = ThreadedVecEnv(copies(2), 2)
    env.reset()
    actions = np.zeros((2, 18), dtype=np.float32)
    first = env.step(actions)[3]
    kept = [dict(info) for info in first]
    for _ in range(7):  # past the episodes' end, so the envs write terminal observations into their infos
        env.step(actions)
    assert first == kept
    env.close()


def test_an_env_error_reaches_the_caller():
    env = ThreadedVecEnv(copies(2), 2)
    env.reset()
    with pytest.raises(ValueError):
        env.step(np.zeros((2, 3), dtype=np.float32))  # the wrong action shape fails inside a thread
    env.close()


class Waits(gym.Env):
    """A one-number env whose step waits (up to 10 s) for an event: a slow env; it records whether the event came."""

    observation_space = gym.spaces.Box(-1.0, 1.0, shape=(1,))
    action_space = gym.spaces.Box(-1.0, 1.0, shape=(1,))

    def __init__(self, wait_for: threading.Event | None = None, sets: threading.Event | None = None) -> None:
        self.wait_for, self.sets, self.came = wait_for, sets, []

    def reset(self, *, seed=None, options=None):
        return np.zeros(1, dtype=np.float32), {}

    def step(self, action):
        if self.wait_for is not None:
            self.came.append(self.wait_for.wait(timeout=10.0))
        if self.sets is not None:
            self.sets.set()
        return np.zeros(1, dtype=np.float32), 0.0, False, False, {}


def test_a_slow_env_holds_up_no_other():
    """Env 0 waits for env 2: fixed slices (0, 2 in one thread) would stall it; taking envs as they come does not."""
    stepped = threading.Event()
    envs = [Waits(wait_for=stepped), Waits(), Waits(sets=stepped), Waits()]
    vec_env = ThreadedVecEnv([lambda env=env: env for env in envs], 2)
    vec_env.reset()
    vec_env.step(np.zeros((4, 1), dtype=np.float32))
    vec_env.close()
    assert envs[0].came == [True]


def test_threads_must_be_positive():
    with pytest.raises(ValueError, match="threads"):
        ThreadedVecEnv(copies(1), 0)


def test_ppo_hexapods_fused_adam_takes_the_steps_of_sb3s_adam():
    """algo=ppo_hexapod's Adam runs fused (one kernel a step): the same update as SB3's default, to rounding."""
    import torch

    model = make_algo("ppo_hexapod", profile="smoke").build(make_task("terrain_walk", make_robot("hexapod")), seed=0)
    assert model.policy.optimizer.defaults["fused"]
    model.get_env().close()
    torch.manual_seed(0)
    start = [torch.randn(64, 31), torch.randn(64)]
    grads = [[torch.randn_like(p) for p in start] for _ in range(20)]
    finals = []
    for fused in (False, True):
        params = [torch.nn.Parameter(p.clone()) for p in start]
        optimizer = torch.optim.Adam(params, lr=3e-4, eps=1e-5, fused=fused)  # SB3's PPO: eps 1e-5
        for step in grads:
            for param, grad in zip(params, step, strict=True):
                param.grad = grad.clone()
            optimizer.step()
        finals.append([p.detach() for p in params])
    for plain, fused in zip(*finals, strict=True):
        torch.testing.assert_close(fused, plain, rtol=1e-6, atol=1e-7)
    assert all((final - first).abs().mean() > 1e-4 for final, first in zip(finals[1], start, strict=True))  # it moved
