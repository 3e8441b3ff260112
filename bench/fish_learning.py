"""PPO on the fish: bioswim's learner against a bare SB3 script, and the batched VecEnv against DummyVecEnv.

Targets (issue 3): bioswim's PPO ≥ 0.95× the env-steps/s of a bare SB3 PPO script (same env and
hyperparameters); PPO with 16 envs on bioswim's batched VecEnv ≥ 2× SB3's DummyVecEnv of 16 fish envs.
All measured in this one process, one torch thread; to show what bounds the 16-env ratio, the env's share of
PPO's time and both VecEnvs' own step rates. Then DroQ's updates per second against its separate critics
before issue 20 (target ≥ 2×); `python bench/fish_learning.py droq` measures only that.
"""

from __future__ import annotations

import sys
import tempfile
import time
from pathlib import Path

import gymnasium as gym
import numpy as np
import torch
from stable_baselines3 import PPO, SAC
from stable_baselines3.common.env_util import make_vec_env
from stable_baselines3.common.policies import ContinuousCritic
from stable_baselines3.common.preprocessing import get_action_dim
from stable_baselines3.common.torch_layers import create_mlp
from stable_baselines3.common.vec_env import VecEnvWrapper
from stable_baselines3.sac.policies import SACPolicy
from timing import in_abba_order, rate, round_ratios
from torch import nn

import bioswim  # noqa: F401
from bioswim.entries import make_algo, make_task
from bioswim.learn.droq import DroQ
from bioswim.learn.vec_env import BatchedVecEnv

TASK = {"amplitude_deg": 60.0, "episode_s": 8.0, "transient_s": 4.0}


class TimedVecEnv(VecEnvWrapper):
    """A VecEnv that counts the seconds its env spends stepping and resetting."""

    def __init__(self, venv) -> None:
        super().__init__(venv)
        self.seconds = 0.0

    def reset(self):
        """Reset, timed."""
        start = time.perf_counter()
        observation = self.venv.reset()
        self.seconds += time.perf_counter() - start
        return observation

    def step_wait(self):
        """Step, timed."""
        start = time.perf_counter()
        result = self.venv.step_wait()
        self.seconds += time.perf_counter() - start
        return result


def main() -> None:
    """Print the rates and their ratios."""
    torch.set_num_threads(1)
    steps = 40_960
    bare_env = gym.make("bioswim/FishSpeed-v0", **TASK)

    def bare() -> float:
        return rate(lambda: PPO("MlpPolicy", bare_env, seed=0, device="cpu").learn(steps), steps)

    def ours() -> float:
        with tempfile.TemporaryDirectory() as tmp:
            learner = make_algo("ppo", total_steps=steps, eval_every_steps=5000)
            return rate(
                lambda: learner.execute(make_task("swim_speed", "fish_ode", **TASK), seed=0, run_dir=Path(tmp)),
                steps,
            )

    PPO("MlpPolicy", bare_env, seed=0, device="cpu").learn(4096)  # warm-up: the first run in a process is slower
    bare_rates, our_rates = in_abba_order(bare, ours)
    bare_rate, our_rate = sum(bare_rates) / 2, sum(our_rates) / 2
    print(f"bare SB3 PPO script, 1 env:              {bare_rate:7.0f} env-steps/s (two runs)")
    print(
        f"bioswim PPO (evaluation, TensorBoard):   {our_rate:7.0f} env-steps/s  ratio {our_rate / bare_rate:.3f} "
        "(target ≥ 0.95)"
    )

    n_envs, vec_steps = 16, 2 * 16 * 2048
    dummy_env = TimedVecEnv(make_vec_env("bioswim/FishSpeed-v0", n_envs=n_envs, env_kwargs=TASK))
    batched_env = BatchedVecEnv(make_task("swim_speed", "fish_ode", **TASK).vectorized(n_envs))

    def ppo_rate(env) -> float:
        return rate(lambda: PPO("MlpPolicy", env, seed=0, device="cpu").learn(vec_steps), vec_steps)

    dummy_rates, batched_rates = in_abba_order(lambda: ppo_rate(dummy_env), lambda: ppo_rate(batched_env))
    env_share = dummy_env.seconds / sum(vec_steps / r for r in dummy_rates)  # of both DummyVecEnv runs
    dummy, batched = sum(dummy_rates) / 2, sum(batched_rates) / 2
    print(f"PPO, 16 envs, SB3 DummyVecEnv:           {dummy:7.0f} env-steps/s (two runs)")
    ceiling = 1 / (1 - env_share)
    print(f"  of which stepping the 16 envs: {env_share:.0%}; a free env would make PPO {ceiling:.2f}× faster")
    print(
        f"PPO, 16 envs, bioswim BatchedVecEnv:     {batched:7.0f} env-steps/s  ratio {batched / dummy:.2f} (target ≥ 2)"
    )

    def collect(env) -> float:
        model = PPO("MlpPolicy", env, seed=0, device="cpu", n_steps=2048)
        _, callback = model._setup_learn(total_timesteps=n_envs * 2048)  # SB3's own set-up before collecting
        callback.on_training_start(locals(), globals())
        start = time.perf_counter()
        model.collect_rollouts(model.env, callback, model.rollout_buffer, n_rollout_steps=2048)
        return n_envs * 2048 / (time.perf_counter() - start)

    print(f"rollout collection alone, 16 envs: DummyVecEnv {collect(dummy_env):7.0f}, ", end="")
    print(f"BatchedVecEnv {collect(batched_env):7.0f} env-steps/s")
    actions = np.zeros((n_envs, 1), dtype=np.float32)
    for name, env in (("DummyVecEnv", dummy_env.venv), ("BatchedVecEnv", batched_env)):
        env.reset()
        steps_per_s = rate(lambda env=env: [env.step(actions) for _ in range(2000)], n_envs * 2000)
        print(f"the env alone, 16 envs, {name}: {steps_per_s:9.0f} env-steps/s")

    droq_updates(bare_env)


class SeparateCritics(ContinuousCritic):
    """DroQ's critics before issue 20: two SB3 MLPs (Linear → Dropout → LayerNorm → ReLU), one after the other."""

    def __init__(self, *args, **kwargs) -> None:
        super().__init__(*args, **kwargs)
        post_linear = [lambda features: nn.Dropout(0.05), nn.LayerNorm]
        inputs = kwargs["features_dim"] + get_action_dim(self.action_space)
        self.q_networks = []
        for index in range(self.n_critics):
            network = nn.Sequential(
                *create_mlp(inputs, 1, kwargs["net_arch"], nn.ReLU, post_linear_modules=post_linear)
            )
            self.add_module(f"qf{index}", network)
            self.q_networks.append(network)


class SeparateCriticsPolicy(SACPolicy):
    """SAC's policy with those critics, the target critics training as DroQ's do; trained by SB3's SAC.train."""

    def make_critic(self, features_extractor=None) -> SeparateCritics:
        """The separate critics."""
        return SeparateCritics(**self._update_features_extractor(self.critic_kwargs, features_extractor))

    def set_training_mode(self, mode: bool) -> None:
        """Training mode for the target critics too."""
        super().set_training_mode(mode)
        self.critic_target.set_training_mode(mode)


def droq_updates(env, updates: int = 200, rounds: int = 5) -> None:
    """DroQ's updates per second against the separate critics and SB3's SAC.train, on the same filled buffer.

    Then with DroQ's reference schedule (the actor and α once every 20 critic updates, `policy_delay=20`): not
    the same update, so apart from the ratio of the unchanged one.
    """
    settings = {"seed": 0, "device": "cpu", "gradient_steps": 20, "learning_starts": 100, "batch_size": 256}
    droq_kwargs = {"policy_kwargs": {"dropout_rate": 0.05}, **settings}
    models = {
        "before (separate critics, SB3's SAC.train)": SAC(SeparateCriticsPolicy, env, **settings),
        "now (stacked critics, fused Adam, bioswim's DroQ.train)": DroQ("MlpPolicy", env, **droq_kwargs),
        "now, the actor once every 20 updates (policy_delay=20)": DroQ(
            "MlpPolicy", env, policy_delay=20, **droq_kwargs
        ),
    }
    for model in models.values():
        model.learn(110)  # 100 random steps into the buffer, then ten env steps of updates

    def update_rate(model) -> float:
        return rate(lambda: model.train(updates, 256), updates)

    timed = [lambda model=model: update_rate(model) for model in models.values()]
    before, now = in_abba_order(*timed[:2], rounds)
    before_again, delayed = in_abba_order(timed[0], timed[2], rounds)
    for name, rates in zip(models, (before + before_again, now, delayed), strict=True):
        print(f"DroQ, {name}: {np.mean(rates):6.1f} updates/s ({len(rates)} runs)")
    print(f"  ratio {sum(now) / sum(before):.2f} (target ≥ 2, the same update; {round_ratios(before, now)}); "
          f"with policy_delay=20 {sum(delayed) / sum(before_again):.2f}")  # fmt: skip


if __name__ == "__main__":
    if sys.argv[1:] == ["droq"]:
        torch.set_num_threads(1)
        droq_updates(gym.make("bioswim/FishSpeed-v0", **TASK))
    else:
        main()
