"""DroQ (Hiraoka et al., 2022): SAC whose critics have dropout and layer norm, updated many times per env step.

Written in SB3's style, so that `DroQ("MlpPolicy", env, gradient_steps=20)` works outside bioswim too: the
algorithm is SB3's SAC; only the critic differs. Each hidden layer of each critic is
Linear → Dropout → LayerNorm → activation. As in DroQ's reference implementation, the target critics use
dropout too while training (SB3 keeps its SAC target critics in evaluation mode).
"""

from __future__ import annotations

import functools
from typing import Any, ClassVar

from stable_baselines3 import SAC
from stable_baselines3.common.policies import BasePolicy, ContinuousCritic
from stable_baselines3.common.preprocessing import get_action_dim
from stable_baselines3.common.torch_layers import BaseFeaturesExtractor, create_mlp
from stable_baselines3.sac.policies import SACPolicy
from torch import nn


class FeatureDropout(nn.Dropout):
    """Dropout built from a layer's feature count, as SB3's `create_mlp` builds its post-linear modules."""

    def __init__(self, features: int, p: float) -> None:
        del features
        super().__init__(p)


class DroQCritic(ContinuousCritic):
    """SB3's twin critic with dropout and layer norm after every hidden linear layer."""

    def __init__(self, *args: Any, dropout_rate: float = 0.01, layer_norm: bool = True, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        post_linear: list[Any] = [functools.partial(FeatureDropout, p=dropout_rate)] if dropout_rate > 0 else []
        if layer_norm:
            post_linear.append(nn.LayerNorm)
        inputs = kwargs["features_dim"] + get_action_dim(self.action_space)
        activation = kwargs.get("activation_fn", nn.ReLU)
        self.q_networks = []
        for idx in range(self.n_critics):
            layers = create_mlp(inputs, 1, kwargs["net_arch"], activation, post_linear_modules=post_linear)
            q_net = nn.Sequential(*layers)
            self.add_module(f"qf{idx}", q_net)  # replaces SB3's plain critic of the same name
            self.q_networks.append(q_net)


class DroQPolicy(SACPolicy):
    """SAC's policy with DroQ's critics; `dropout_rate` and `layer_norm` come through `policy_kwargs`."""

    def __init__(self, *args: Any, dropout_rate: float = 0.01, layer_norm: bool = True, **kwargs: Any) -> None:
        self.dropout_rate = dropout_rate
        self.layer_norm = layer_norm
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
    """SAC with DroQ's critics. Use it with a high update-to-data ratio: `train_freq=1, gradient_steps=20`.

    Or collect whole episodes and update after each, keeping the ratio: `train_freq=(1, "episode"),
    gradient_steps=-1, updates_per_env_step=20` (with `use_sde=True`, one exploration draw per episode).
    """

    policy_aliases: ClassVar[dict[str, type[BasePolicy]]] = {"MlpPolicy": DroQPolicy}

    def __init__(self, *args: Any, updates_per_env_step: int = 1, **kwargs: Any) -> None:
        self.updates_per_env_step = updates_per_env_step
        super().__init__(*args, **kwargs)

    def train(self, gradient_steps: int, batch_size: int = 64) -> None:
        """SAC's updates; with `gradient_steps=-1` (one per env step collected), `updates_per_env_step` per step."""
        if self.gradient_steps < 0:
            gradient_steps *= self.updates_per_env_step
        super().train(gradient_steps, batch_size)
