"""DroQ (Hiraoka et al., 2022): SAC whose critics have dropout and layer norm, updated many times per env step.

Written in SB3's style, so that `DroQ("MlpPolicy", env, gradient_steps=20, policy_delay=20)` works outside
bioswim too: the algorithm is SB3's SAC, update for update, except that the actor and the entropy coefficient
may be updated once every `policy_delay` critic updates (TD3's and CrossQ's name; REDQ's and DroQ's reference
code, `policy_update_delay=20`, update them once per env step). Each hidden layer of each critic is Linear →
Dropout → LayerNorm → activation; the twin critics are one module (bioswim/learn/critic_ensemble.py). As in
DroQ's reference implementation, the target critics use dropout too while training (SB3 keeps its SAC target
critics in evaluation mode). Models saved with separate critics (`qf0`, `qf1`) load into the stacked ones.
"""

from typing import Annotated, Any, ClassVar

import numpy as np
import torch
from pydantic import Field
from stable_baselines3 import SAC
from stable_baselines3.common.policies import BaseModel, BasePolicy
from stable_baselines3.common.preprocessing import get_action_dim
from stable_baselines3.common.torch_layers import BaseFeaturesExtractor
from stable_baselines3.common.type_aliases import ReplayBufferSamples
from stable_baselines3.common.utils import polyak_update
from stable_baselines3.sac.policies import SACPolicy
from torch import nn
from torch.nn import functional

from bioswim.learn.critic_ensemble import CriticEnsemble


class DroQCritic(BaseModel):
    """SB3's twin critic (the same interface as `ContinuousCritic`), its critics one `CriticEnsemble`."""

    def __init__(
        self,
        observation_space,
        action_space,
        net_arch: list[int],
        features_extractor: BaseFeaturesExtractor,
        features_dim: int,
        activation_fn: type[nn.Module] = nn.ReLU,
        normalize_images: bool = True,
        n_critics: int = 2,
        share_features_extractor: bool = True,
        dropout_rate: float = 0.01,
        layer_norm: bool = True,
    ) -> None:
        super().__init__(
            observation_space, action_space, features_extractor=features_extractor, normalize_images=normalize_images
        )
        self.share_features_extractor = share_features_extractor
        self.n_critics = n_critics
        sizes = [features_dim + get_action_dim(action_space), *net_arch]
        self.q_values = CriticEnsemble(n_critics, sizes, dropout_rate, layer_norm, activation_fn)
        self.register_load_state_dict_pre_hook(self._stack_separate_critics)

    def forward(self, obs: torch.Tensor, actions: torch.Tensor) -> tuple[torch.Tensor, ...]:
        """Each critic's Q(s, a), as SB3's critics give them: a tuple of (batch, 1) tensors."""
        with torch.set_grad_enabled(not self.share_features_extractor):
            features = self.extract_features(obs, self.features_extractor)
        return tuple(self.q_values(torch.cat([features, actions], dim=1)).unbind(0))

    def q1_forward(self, obs: torch.Tensor, actions: torch.Tensor) -> torch.Tensor:
        """The first critic's Q(s, a) (TD3's policy loss uses only that one)."""
        return self(obs, actions)[0]

    def _stack_separate_critics(self, module, state_dict, prefix, *args) -> None:
        del module, args
        if f"{prefix}qf0.0.weight" not in state_dict:
            return
        stacked = self.q_values.stacked_state(state_dict, prefix)
        separate = tuple(f"{prefix}qf{index}." for index in range(self.n_critics))
        for key in [key for key in state_dict if key.startswith(separate)]:
            del state_dict[key]
        state_dict.update({f"{prefix}q_values.{name}": value for name, value in stacked.items()})


class DroQPolicy(SACPolicy):
    """SAC's policy with DroQ's critics; `dropout_rate` and `layer_norm` come through `policy_kwargs`.

    Adam runs fused (one kernel per optimizer step) unless `optimizer_class` or `optimizer_kwargs` say otherwise.
    """

    def __init__(self, *args: Any, dropout_rate: float = 0.01, layer_norm: bool = True, **kwargs: Any) -> None:
        self.dropout_rate = dropout_rate
        self.layer_norm = layer_norm
        if kwargs.get("optimizer_class", torch.optim.Adam) is torch.optim.Adam and not kwargs.get("optimizer_kwargs"):
            kwargs["optimizer_kwargs"] = {"fused": True}
        super().__init__(*args, **kwargs)

    def make_critic(self, features_extractor: BaseFeaturesExtractor | None = None) -> DroQCritic:
        """A DroQ critic (SAC builds the online and the target critic with this)."""
        critic_kwargs = self._update_features_extractor(self.critic_kwargs, features_extractor)
        return DroQCritic(**critic_kwargs, dropout_rate=self.dropout_rate, layer_norm=self.layer_norm).to(self.device)

    def set_training_mode(self, mode: bool) -> None:
        """Training or evaluation mode for the actor, the critics and (DroQ) the target critics."""
        super().set_training_mode(mode)
        self.critic_target.set_training_mode(mode)

    def _get_constructor_parameters(self) -> dict[str, Any]:
        data = super()._get_constructor_parameters()
        data.update(dropout_rate=self.dropout_rate, layer_norm=self.layer_norm)
        return data


class DroQ(SAC):
    """SAC with DroQ's critics, for a high update-to-data ratio: `train_freq=1, gradient_steps=20`.

    As DroQ's reference code does, update the actor and the entropy coefficient once per env step with
    `policy_delay=20` (each 20th update, counted over the run as TD3 and CrossQ count it; 1 is SAC's schedule).
    Or collect whole episodes and update after each, keeping the ratio: `train_freq=(1, "episode"),
    gradient_steps=-1, updates_per_env_step=20` (with `use_sde=True`, one exploration draw per episode).
    Each update is SAC's (SB3's `SAC.train`), with two savings that leave it unchanged: the minibatches of
    one call are drawn in one go, and the actor's loss does not compute gradients for the critics' weights.
    """

    policy_aliases: ClassVar[dict[str, type[BasePolicy]]] = {"MlpPolicy": DroQPolicy}

    def __init__(
        self,
        *args: Any,
        updates_per_env_step: Annotated[int, Field(ge=1)] = 1,
        policy_delay: Annotated[int, Field(ge=1)] = 1,
        **kwargs: Any,
    ) -> None:
        self.updates_per_env_step = updates_per_env_step
        self.policy_delay = policy_delay
        super().__init__(*args, **kwargs)

    def train(self, gradient_steps: int, batch_size: int = 64) -> None:
        """SAC's updates; with `gradient_steps=-1` (one per env step collected), `updates_per_env_step` per step."""
        if self.gradient_steps < 0:
            gradient_steps *= self.updates_per_env_step
        self.policy.set_training_mode(True)
        optimizers = [self.actor.optimizer, self.critic.optimizer]
        if self.ent_coef_optimizer is not None:
            optimizers.append(self.ent_coef_optimizer)
        self._update_learning_rate(optimizers)
        drawn = self.replay_buffer.sample(gradient_steps * batch_size, env=self._vec_normalize_env)
        losses = []
        for step in range(gradient_steps):
            rows = slice(step * batch_size, (step + 1) * batch_size)
            minibatch = ReplayBufferSamples(*(None if x is None else x[rows] for x in drawn))
            losses.append(self._update(minibatch, (self._n_updates + step + 1) % self.policy_delay == 0))
            if step % self.target_update_interval == 0:
                polyak_update(self.critic.parameters(), self.critic_target.parameters(), self.tau)
                polyak_update(self.batch_norm_stats, self.batch_norm_stats_target, 1.0)
        self._n_updates += gradient_steps
        means = torch.stack(losses).nanmean(dim=0).tolist() if losses else [np.nan] * 4
        self.logger.record("train/n_updates", self._n_updates, exclude="tensorboard")
        for name, value in zip(("ent_coef", "actor_loss", "critic_loss", "ent_coef_loss"), means, strict=True):
            if name != "ent_coef_loss" or self.ent_coef_optimizer is not None:
                self.logger.record(f"train/{name}", value)

    def _update(self, data: ReplayBufferSamples, update_policy: bool = True) -> torch.Tensor:
        """One update on one minibatch: the critics', then the actor's and the coefficient's if `update_policy`.

        Its entropy coefficient and its actor, critic and coefficient losses (NaN for what it did not update).
        """
        discounts = data.discounts if data.discounts is not None else self.gamma
        if self.use_sde:
            self.actor.reset_noise()
        if update_policy:
            actions_pi, log_prob = self.actor.action_log_prob(data.observations)
            log_prob = log_prob.reshape(-1, 1)
            ent_coef, ent_coef_loss = self._update_entropy_coefficient(log_prob)
        else:
            ent_coef, ent_coef_loss = self._entropy_coefficient(), torch.tensor(np.nan)
        with torch.no_grad():
            next_actions, next_log_prob = self.actor.action_log_prob(data.next_observations)
            next_q = torch.min(torch.cat(self.critic_target(data.next_observations, next_actions), dim=1), dim=1)[0]
            next_q = next_q.reshape(-1, 1) - ent_coef * next_log_prob.reshape(-1, 1)
            target_q = data.rewards + (1 - data.dones) * discounts * next_q
        current_q = self.critic(data.observations, data.actions)
        critic_loss = 0.5 * sum(functional.mse_loss(q, target_q) for q in current_q)
        self.critic.optimizer.zero_grad()
        critic_loss.backward()
        self.critic.optimizer.step()
        actor_loss = self._update_actor(data, actions_pi, log_prob, ent_coef) if update_policy else torch.tensor(np.nan)
        return torch.stack([ent_coef.reshape(()), actor_loss, critic_loss.detach(), ent_coef_loss])

    def _update_actor(self, data, actions_pi, log_prob, ent_coef) -> torch.Tensor:
        """One Adam step of the actor on SAC's loss against the critics just updated; the loss."""
        self.critic.q_values.requires_grad_(False)  # the actor's loss needs the critics' input gradients only
        q_pi = torch.cat(self.critic(data.observations, actions_pi), dim=1)
        self.critic.q_values.requires_grad_(True)
        actor_loss = (ent_coef * log_prob - torch.min(q_pi, dim=1, keepdim=True)[0]).mean()
        self.actor.optimizer.zero_grad()
        actor_loss.backward()
        self.actor.optimizer.step()
        return actor_loss.detach()

    def _entropy_coefficient(self) -> torch.Tensor:
        """The entropy coefficient as it stands (learned or fixed), out of any graph."""
        if self.log_ent_coef is None:
            return self.ent_coef_tensor
        return torch.exp(self.log_ent_coef.detach())

    def _update_entropy_coefficient(self, log_prob: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """The entropy coefficient of this update and, when it is learned, its loss after one Adam step on it."""
        if self.ent_coef_optimizer is None or self.log_ent_coef is None:
            return self._entropy_coefficient(), torch.tensor(np.nan)
        ent_coef = self._entropy_coefficient()
        ent_coef_loss = -(self.log_ent_coef * (log_prob + self.target_entropy).detach()).mean()
        self.ent_coef_optimizer.zero_grad()
        ent_coef_loss.backward()
        self.ent_coef_optimizer.step()
        return ent_coef, ent_coef_loss.detach()
