"""D3QN (seed 000, eq. 20–22): SB3's DQN with the double-DQN target and a dueling Q-network, each switchable.

Written in SB3's style, so that `D3QN("MlpPolicy", env)` works outside bioswim too. What differs from SB3's
DQN: the double-DQN target (`double=True`, computed by `double_q_targets`), the dueling head
(`policy_kwargs={"dueling": True}`, `aggregate_dueling`), an exploration rate that may fall by a fixed amount
per step (`exploration_decay_per_step`: the paper's 0.95 falling by 0.005 to 0.05), and each gradient step's
loss kept in `loss_history` (Fig. 8). Soft target updates are SB3's own (`tau`, `target_update_interval`).
`docs/algorithms.md` says how the paper's wording was read.
"""

from __future__ import annotations

from typing import Any, ClassVar

import numpy as np
import torch as th
from stable_baselines3 import DQN
from stable_baselines3.common.buffers import ReplayBuffer
from stable_baselines3.common.policies import BasePolicy
from stable_baselines3.common.torch_layers import create_mlp
from stable_baselines3.common.type_aliases import GymEnv, PyTorchObs, Schedule
from stable_baselines3.dqn.policies import DQNPolicy, QNetwork
from torch import nn


def aggregate_dueling(value: th.Tensor, advantage: th.Tensor) -> th.Tensor:
    """Q = V + A − mean over actions of A, for V of shape (batch, 1) and A of shape (batch, n_actions)."""
    return value + advantage - advantage.mean(dim=1, keepdim=True)


def double_q_targets(
    rewards: th.Tensor,
    dones: th.Tensor,
    gamma: float | th.Tensor,
    next_q_online: th.Tensor | None,
    next_q_target: th.Tensor,
    double: bool,
) -> th.Tensor:
    """TD targets r + γ (1 − done) Q_target(s', a*), a* from the online net (double) or the target net (plain).

    rewards, dones (and gamma, when a tensor of per-sample discounts) have shape (batch, 1); the next-state
    Q-values have shape (batch, n_actions). With `double=False`, a* = argmax Q_target, i.e. max_a Q_target(s', a),
    and `next_q_online` is not used (it may be None).
    """
    if double:
        if next_q_online is None:
            raise ValueError("double_q_targets: the double-DQN target needs next_q_online")
        best_actions = next_q_online.argmax(dim=1, keepdim=True)
        next_values = th.gather(next_q_target, dim=1, index=best_actions)
    else:
        next_values = next_q_target.max(dim=1, keepdim=True).values
    return rewards + (1 - dones) * gamma * next_values


def per_step_exploration_rate(step: int, initial: float, final: float, decay: float) -> float:
    """ε after `step` ε-greedy steps: max(final, initial − decay · step)."""
    return max(final, initial - decay * max(step, 0))


class DuelingHead(nn.Module):
    """Shared hidden layers, then a value stream (1 output) and an advantage stream (one output per action)."""

    def __init__(self, features_dim: int, n_actions: int, net_arch: list[int], activation_fn: type[nn.Module]) -> None:
        super().__init__()
        self.shared = nn.Sequential(*create_mlp(features_dim, -1, net_arch, activation_fn))
        hidden_dim = net_arch[-1] if net_arch else features_dim
        self.value = nn.Linear(hidden_dim, 1)
        self.advantage = nn.Linear(hidden_dim, n_actions)

    def streams(self, features: th.Tensor) -> tuple[th.Tensor, th.Tensor]:
        """V of shape (batch, 1) and A of shape (batch, n_actions)."""
        hidden = self.shared(features)
        return self.value(hidden), self.advantage(hidden)

    def forward(self, features: th.Tensor) -> th.Tensor:
        """Q-values of shape (batch, n_actions), aggregated as V + A − mean A."""
        return aggregate_dueling(*self.streams(features))


class DuelingQNetwork(QNetwork):
    """SB3's `QNetwork` whose `q_net` is a dueling head: Q = V + A − mean_a A."""

    q_net: DuelingHead  # type: ignore[assignment]

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        # replaces SB3's plain MLP of the same name: QNetwork's forward, _predict (greedy: argmax Q = argmax A) and
        # _get_constructor_parameters work as they are
        self.q_net = DuelingHead(self.features_dim, int(self.action_space.n), self.net_arch, self.activation_fn)

    def value_and_advantage(self, obs: PyTorchObs) -> tuple[th.Tensor, th.Tensor]:
        """The two streams, V (batch, 1) and A (batch, n_actions), before aggregation."""
        return self.q_net.streams(self.extract_features(obs, self.features_extractor))


class D3QNPolicy(DQNPolicy):
    """DQN's policy whose online and target Q-networks are dueling (`dueling=True`) or SB3's plain ones."""

    def __init__(self, *args: Any, dueling: bool = True, **kwargs: Any) -> None:
        self.dueling = dueling  # before DQNPolicy.__init__, which builds the networks
        super().__init__(*args, **kwargs)

    def make_q_net(self) -> QNetwork:
        """A dueling or a plain Q-network (DQNPolicy builds q_net and q_net_target with this)."""
        net_args = self._update_features_extractor(self.net_args, features_extractor=None)
        network = DuelingQNetwork if self.dueling else QNetwork
        return network(**net_args).to(self.device)

    def _get_constructor_parameters(self) -> dict[str, Any]:
        data = super()._get_constructor_parameters()
        data.update(dueling=self.dueling)
        return data


class D3QN(DQN):
    """SB3's DQN with the double-DQN target (`double`), D3QNPolicy's dueling head and a per-step ε schedule.

    `exploration_decay_per_step`: when set, ε = max(exploration_final_eps, exploration_initial_eps − decay · k)
    where k counts the ε-greedy env steps, those after `learning_starts` (with `train_freq=1, gradient_steps=1`
    these are the training steps); `exploration_fraction` is then unused. None: SB3's linear schedule over
    `exploration_fraction` of the run. `loss_history` holds every gradient step's Huber loss, in order, across
    `learn` calls; it is saved and loaded with the model.
    """

    policy_aliases: ClassVar[dict[str, type[BasePolicy]]] = {"MlpPolicy": D3QNPolicy}
    policy: D3QNPolicy

    def __init__(
        self,
        policy: str | type[DQNPolicy],
        env: GymEnv | str,
        learning_rate: float | Schedule = 1e-4,
        buffer_size: int = 1_000_000,
        learning_starts: int = 100,
        batch_size: int = 32,
        tau: float = 1.0,
        gamma: float = 0.99,
        train_freq: int | tuple[int, str] = 4,
        gradient_steps: int = 1,
        replay_buffer_class: type[ReplayBuffer] | None = None,
        replay_buffer_kwargs: dict[str, Any] | None = None,
        optimize_memory_usage: bool = False,
        n_steps: int = 1,
        target_update_interval: int = 10000,
        exploration_fraction: float = 0.1,
        exploration_initial_eps: float = 1.0,
        exploration_final_eps: float = 0.05,
        max_grad_norm: float = 10,
        stats_window_size: int = 100,
        tensorboard_log: str | None = None,
        policy_kwargs: dict[str, Any] | None = None,
        verbose: int = 0,
        seed: int | None = None,
        device: th.device | str = "auto",
        double: bool = True,
        exploration_decay_per_step: float | None = None,
        _init_setup_model: bool = True,
    ) -> None:
        if exploration_decay_per_step is not None and not exploration_decay_per_step > 0:
            raise ValueError(f"exploration_decay_per_step={exploration_decay_per_step!r}: expected > 0 or None")
        self.double = double
        self.exploration_decay_per_step = exploration_decay_per_step
        self.loss_history: list[float] = []
        super().__init__(
            policy,
            env,
            learning_rate=learning_rate,
            buffer_size=buffer_size,
            learning_starts=learning_starts,
            batch_size=batch_size,
            tau=tau,
            gamma=gamma,
            train_freq=train_freq,
            gradient_steps=gradient_steps,
            replay_buffer_class=replay_buffer_class,
            replay_buffer_kwargs=replay_buffer_kwargs,
            optimize_memory_usage=optimize_memory_usage,
            n_steps=n_steps,
            target_update_interval=target_update_interval,
            exploration_fraction=exploration_fraction,
            exploration_initial_eps=exploration_initial_eps,
            exploration_final_eps=exploration_final_eps,
            max_grad_norm=max_grad_norm,
            stats_window_size=stats_window_size,
            tensorboard_log=tensorboard_log,
            policy_kwargs=policy_kwargs,
            verbose=verbose,
            seed=seed,
            device=device,
            _init_setup_model=_init_setup_model,
        )

    def current_exploration_rate(self) -> float:
        """ε for the next action: the per-step schedule when set, else SB3's schedule of the run's progress."""
        if self.exploration_decay_per_step is None:
            return float(self.exploration_schedule(self._current_progress_remaining))
        return per_step_exploration_rate(
            self.num_timesteps - self.learning_starts,
            self.exploration_initial_eps,
            self.exploration_final_eps,
            self.exploration_decay_per_step,
        )

    def _setup_learn(self, *args: Any, **kwargs: Any) -> Any:
        result = super()._setup_learn(*args, **kwargs)
        if self.exploration_decay_per_step is not None:  # the first ε-greedy action already uses the schedule
            self.exploration_rate = self.current_exploration_rate()
        return result

    def _on_step(self) -> None:
        super()._on_step()  # soft target update every target_update_interval steps; SB3's ε
        if self.exploration_decay_per_step is not None:
            self.exploration_rate = self.current_exploration_rate()
            self.logger.record("rollout/exploration_rate", self.exploration_rate)

    def train(self, gradient_steps: int, batch_size: int = 100) -> None:
        """SB3's DQN update with the double-DQN (or plain) target; each step's loss goes to `loss_history`."""
        self.policy.set_training_mode(True)
        self._update_learning_rate(self.policy.optimizer)

        losses = []
        for _ in range(gradient_steps):
            replay_data = self.replay_buffer.sample(batch_size, env=self._vec_normalize_env)  # type: ignore[union-attr]
            # for n-step replay the discount is gamma**n_steps (when no early termination)
            discounts = replay_data.discounts if replay_data.discounts is not None else self.gamma

            with th.no_grad():
                next_q_target = self.q_net_target(replay_data.next_observations)
                next_q_online = self.q_net(replay_data.next_observations) if self.double else None
                target_q_values = double_q_targets(
                    replay_data.rewards, replay_data.dones, discounts, next_q_online, next_q_target, self.double
                )

            current_q_values = self.q_net(replay_data.observations)
            current_q_values = th.gather(current_q_values, dim=1, index=replay_data.actions.long())

            loss = nn.functional.smooth_l1_loss(current_q_values, target_q_values)  # Huber, as SB3's DQN
            losses.append(loss.item())

            self.policy.optimizer.zero_grad()
            loss.backward()
            th.nn.utils.clip_grad_norm_(self.policy.parameters(), self.max_grad_norm)
            self.policy.optimizer.step()

        self.loss_history.extend(losses)
        self._n_updates += gradient_steps

        self.logger.record("train/n_updates", self._n_updates, exclude="tensorboard")
        self.logger.record("train/loss", np.mean(losses))
