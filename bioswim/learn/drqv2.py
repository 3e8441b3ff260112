"""DrQ-v2 (Yarats et al., 2021): DDPG from pixels with random-shift augmentation, n-step returns, scheduled noise.

Written in SB3's style, so that `DrQv2("CnnPolicy", env)` works outside bioswim too: SB3's off-policy loop,
replay buffer, callbacks, logger and save/load; what SB3 lacks is here: the random shift of the images, the
encoder that learns only through the critic, the actor and twin critics on a layer-normed trunk, the linearly
scheduled exploration noise and DrQ-v2's update.

Frames are stacked by SB3's `VecFrameStack` on the env side (`make_drqv2_env`), so the replay buffer stores
stacked observations (at 84 × 84 × 9, 64 kB each, twice per transition: size `buffer_size` with that in mind).
The n-step returns come from SB3's own `NStepReplayBuffer` (`n_steps=3`), which stops a return at an episode's
end and, for a time limit, bootstraps from the last observation before it.
"""

from __future__ import annotations

import functools
from typing import Any, ClassVar, TypeVar

import numpy as np
import torch as th
from gymnasium import spaces
from stable_baselines3.common.buffers import NStepReplayBuffer, ReplayBuffer
from stable_baselines3.common.off_policy_algorithm import OffPolicyAlgorithm
from stable_baselines3.common.policies import BasePolicy
from stable_baselines3.common.preprocessing import is_image_space, is_image_space_channels_first
from stable_baselines3.common.torch_layers import BaseFeaturesExtractor, create_mlp
from stable_baselines3.common.type_aliases import GymEnv, MaybeCallback, ReplayBufferSamples, Schedule
from stable_baselines3.common.utils import polyak_update
from stable_baselines3.common.vec_env import VecEnv, VecFrameStack, VecTransposeImage
from torch import nn
from torch.nn import functional

from bioswim.learn.frame_stack import FrameStackPolicy

SelfDrQv2 = TypeVar("SelfDrQv2", bound="DrQv2")
KERNEL = 3  # side of every convolution kernel of the encoder (px)


def make_drqv2_env(vec_env: VecEnv, frames: int = 3) -> VecEnv:
    """The image VecEnv as DrQ-v2 sees it: the last `frames` frames stacked on the channels, channels first."""
    if is_image_space(vec_env.observation_space) and is_image_space_channels_first(vec_env.observation_space):
        return VecFrameStack(vec_env, frames, channels_order="first")
    return VecTransposeImage(VecFrameStack(vec_env, frames, channels_order="last"))


def random_shift(images: th.Tensor, pad: int) -> th.Tensor:
    """Each image (N, C, H, W) moved by its own random integer shift in [−pad, pad] px per axis, edges replicated.

    The crops of the images padded by `pad` px of edge replication, gathered pixel by pixel (all C channels of
    a pixel at once) with clamped indices, in the images' own dtype and without a padded copy; the result is
    laid out channels-last, as the encoder reads it.
    """
    count, channels, height, width = images.shape
    device = images.device
    corners = th.randint(0, 2 * pad + 1, (count, 2)).to(device)  # each crop's top-left corner, drawn on the CPU
    rows = (corners[:, :1] - pad + th.arange(height, device=device)).clamp_(0, height - 1)
    columns = (corners[:, 1:] - pad + th.arange(width, device=device)).clamp_(0, width - 1)
    pixels = images.permute(0, 2, 3, 1).reshape(-1, channels)  # one row of C values per pixel
    first = th.arange(count, device=device)[:, None, None] * (height * width)
    taken = (first + rows[:, :, None] * width + columns[:, None, :]).view(-1)
    return pixels.index_select(0, taken).view(count, height, width, channels).permute(0, 3, 1, 2)


def noisy_action(mean: th.Tensor, std: float, clip: float | None = None) -> th.Tensor:
    """The action mean + N(0, std²) noise (clipped at ±clip if given), kept in [−1, 1], straight-through gradient."""
    noise = th.randn_like(mean) * std
    if clip is not None:
        noise = noise.clamp(-clip, clip)
    action = mean + noise
    return action - action.detach() + action.detach().clamp(-1.0, 1.0)


class DrQv2Encoder(BaseFeaturesExtractor):
    """Stacked frames with pixel values in [0, 255] → [−0.5, 0.5] → 3×3 convolutions, each with ReLU → flat."""

    def __init__(self, observation_space: spaces.Box, channels: int = 32, strides: tuple[int, ...] = (2, 1, 1, 1)):
        in_channels, height, width = observation_space.shape
        for stride in strides:
            height, width = (height - KERNEL) // stride + 1, (width - KERNEL) // stride + 1
        if height < 1 or width < 1:
            raise ValueError(
                f"images of {observation_space.shape[1:]} px are too small for convolution strides {strides}"
            )
        super().__init__(observation_space, channels * height * width)
        layers: list[nn.Module] = []
        for stride in strides:
            layers += [nn.Conv2d(in_channels, channels, KERNEL, stride=stride), nn.ReLU(inplace=True)]
            in_channels = channels
        self.cnn = nn.Sequential(*layers, nn.Flatten())

    def forward(self, observations: th.Tensor) -> th.Tensor:
        """Flat features of a batch (N, C, H, W) of raw pixel values (any dtype; not divided by 255 before)."""
        # one float copy, channels-last (about 1.5× faster convolutions on a CPU, oneDNN), scaled in place
        pixels = observations.to(th.float32, memory_format=th.channels_last, copy=True)
        return self.cnn(pixels.div_(255.0).sub_(0.5))


def trunk(features_dim: int, feature_dim: int) -> nn.Sequential:
    """DrQ-v2's trunk on the encoder's features: linear → layer norm → tanh."""
    return nn.Sequential(nn.Linear(features_dim, feature_dim), nn.LayerNorm(feature_dim), nn.Tanh())


class DrQv2Actor(nn.Module):
    """Encoder features → trunk → two hidden ReLU layers → tanh: the deterministic action in [−1, 1]."""

    def __init__(self, features_dim: int, action_dim: int, feature_dim: int, hidden_dim: int) -> None:
        super().__init__()
        self.trunk = trunk(features_dim, feature_dim)
        self.mu = nn.Sequential(*create_mlp(feature_dim, action_dim, [hidden_dim, hidden_dim], squash_output=True))

    def forward(self, features: th.Tensor) -> th.Tensor:
        """The mean action of each row of features."""
        return self.mu(self.trunk(features))


class DrQv2Critic(nn.Module):
    """Encoder features → trunk, joined with the action → two Q-value networks of two hidden ReLU layers."""

    def __init__(self, features_dim: int, action_dim: int, feature_dim: int, hidden_dim: int) -> None:
        super().__init__()
        self.trunk = trunk(features_dim, feature_dim)
        self.q_networks = nn.ModuleList(
            nn.Sequential(*create_mlp(feature_dim + action_dim, 1, [hidden_dim, hidden_dim])) for _ in range(2)
        )

    def forward(self, features: th.Tensor, actions: th.Tensor) -> tuple[th.Tensor, th.Tensor]:
        """Q1 and Q2, each (N, 1)."""
        joined = th.cat([self.trunk(features), actions], dim=1)
        first, second = (q_net(joined) for q_net in self.q_networks)
        return first, second


class DrQv2Policy(BasePolicy):
    """DrQ-v2's networks: the encoder, a deterministic actor, twin critics and their target, each with an optimizer.

    The target critic shares the online encoder, as in DrQ-v2. `noise_std` is the std of the exploration noise of
    `predict(deterministic=False)`; DrQv2 sets it from its schedule.
    """

    def __init__(
        self,
        observation_space: spaces.Box,
        action_space: spaces.Box,
        lr_schedule: Schedule,
        feature_dim: int = 50,
        hidden_dim: int = 1024,
        channels: int = 32,
        strides: tuple[int, ...] | list[int] = (2, 1, 1, 1),
        optimizer_class: type[th.optim.Optimizer] = th.optim.Adam,
        optimizer_kwargs: dict[str, Any] | None = None,
    ) -> None:
        super().__init__(
            observation_space,
            action_space,
            features_extractor_class=DrQv2Encoder,
            features_extractor_kwargs={"channels": channels, "strides": tuple(strides)},
            optimizer_class=optimizer_class,
            optimizer_kwargs=optimizer_kwargs,
            squash_output=True,
        )
        self.feature_dim = feature_dim
        self.hidden_dim = hidden_dim
        self.channels = channels
        self.strides = tuple(strides)
        self.noise_std = 1.0
        self.encoder = self.make_features_extractor()
        action_dim = int(np.prod(action_space.shape))
        self.actor = DrQv2Actor(self.encoder.features_dim, action_dim, feature_dim, hidden_dim)
        self.critic = DrQv2Critic(self.encoder.features_dim, action_dim, feature_dim, hidden_dim)
        self.encoder.apply(functools.partial(self.init_weights, gain=nn.init.calculate_gain("relu")))
        self.actor.apply(self.init_weights)
        self.critic.apply(self.init_weights)
        self.critic_target = DrQv2Critic(self.encoder.features_dim, action_dim, feature_dim, hidden_dim)
        self.critic_target.load_state_dict(self.critic.state_dict())
        self.critic_target.requires_grad_(False)
        for part in (self.encoder, self.actor, self.critic):
            part.optimizer = optimizer_class(part.parameters(), lr=lr_schedule(1), **self.optimizer_kwargs)

    def forward(self, observation: th.Tensor, deterministic: bool = False) -> th.Tensor:
        """The action of each observation: the actor's mean, or with deterministic=False the noisy one."""
        return self._predict(observation, deterministic=deterministic)

    def _predict(self, observation: th.Tensor, deterministic: bool = False) -> th.Tensor:
        mean = self.actor(self.encoder(observation))
        return mean if deterministic else noisy_action(mean, self.noise_std)

    def _get_constructor_parameters(self) -> dict[str, Any]:
        data = super()._get_constructor_parameters()
        data.update(
            lr_schedule=self._dummy_schedule,
            feature_dim=self.feature_dim,
            hidden_dim=self.hidden_dim,
            channels=self.channels,
            strides=self.strides,
            optimizer_class=self.optimizer_class,
            optimizer_kwargs=self.optimizer_kwargs,
        )
        return data


class DrQv2(OffPolicyAlgorithm):
    """DrQ-v2 on an image VecEnv whose frames are stacked: wrap the env with `make_drqv2_env` (or `wrap_env`).

    Each update (one per `train_freq` env steps): both obs and next obs of a batch randomly shifted by up to
    `shift_pad` px; the critics and the encoder regress on the n-step target with the target critics at the
    actor's next action plus noise clipped at `noise_clip`; then the actor maximizes min(Q1, Q2) of its own noisy
    action on the detached features; then the target critics move by `tau`. The exploration noise's std goes
    linearly from `noise_start` to `noise_end` over `noise_schedule_steps` env steps; the first
    `learning_starts` actions are uniform. For single frames (evaluation), use `frame_stack_policy()`.
    """

    policy_aliases: ClassVar[dict[str, type[BasePolicy]]] = {"CnnPolicy": DrQv2Policy}
    frame_stack: ClassVar[int] = 3  # frames per observation, stacked by wrap_env
    policy: DrQv2Policy
    encoder: DrQv2Encoder
    actor: DrQv2Actor
    critic: DrQv2Critic
    critic_target: DrQv2Critic

    def __init__(
        self,
        policy: str | type[DrQv2Policy],
        env: GymEnv | str | None,
        learning_rate: float | Schedule = 1e-4,
        buffer_size: int = 100_000,
        learning_starts: int = 2000,
        batch_size: int = 256,
        tau: float = 0.01,
        gamma: float = 0.99,
        train_freq: int | tuple[int, str] = 2,
        gradient_steps: int = 1,
        n_steps: int = 3,
        noise_start: float = 1.0,
        noise_end: float = 0.1,
        noise_schedule_steps: int = 100_000,
        noise_clip: float = 0.3,
        shift_pad: int = 4,
        replay_buffer_class: type[ReplayBuffer] | None = None,
        replay_buffer_kwargs: dict[str, Any] | None = None,
        stats_window_size: int = 100,
        tensorboard_log: str | None = None,
        policy_kwargs: dict[str, Any] | None = None,
        verbose: int = 0,
        seed: int | None = None,
        device: th.device | str = "auto",
        _init_setup_model: bool = True,
    ) -> None:
        super().__init__(
            policy,
            env,
            learning_rate,
            buffer_size,
            learning_starts,
            batch_size,
            tau,
            gamma,
            train_freq,
            gradient_steps,
            replay_buffer_class=replay_buffer_class,
            replay_buffer_kwargs=replay_buffer_kwargs,
            n_steps=n_steps,
            policy_kwargs=policy_kwargs,
            stats_window_size=stats_window_size,
            tensorboard_log=tensorboard_log,
            verbose=verbose,
            device=device,
            seed=seed,
            sde_support=False,
            supported_action_spaces=(spaces.Box,),
            support_multi_env=True,
        )
        self.noise_start = noise_start
        self.noise_end = noise_end
        self.noise_schedule_steps = noise_schedule_steps
        self.noise_clip = noise_clip
        self.shift_pad = shift_pad
        if _init_setup_model:
            self._setup_model()

    @classmethod
    def wrap_env(cls, vec_env: VecEnv) -> VecEnv:
        """The VecEnv of single image frames as this algorithm learns from it: `make_drqv2_env` with 3 frames."""
        return make_drqv2_env(vec_env, cls.frame_stack)

    def frame_stack_policy(self, deterministic: bool = True) -> FrameStackPolicy:
        """act(frame) for one episode of single channels-last frames, stacked as `make_drqv2_env` stacks them."""
        return FrameStackPolicy(self, deterministic)

    def _setup_model(self) -> None:
        space = self.observation_space
        if not (is_image_space(space) and is_image_space_channels_first(space)):
            raise ValueError(
                f"DrQv2 learns from images (uint8, 0–255, channels first); got {space}: "
                "make the env's observations pixels and wrap the VecEnv with make_drqv2_env"
            )
        if self.replay_buffer_class is NStepReplayBuffer and self.replay_buffer_kwargs.get("n_steps") == self.n_steps:
            self.replay_buffer_class = None  # the class SB3 chose itself, restored by load: let it choose again
        super()._setup_model()
        self.encoder = self.policy.encoder
        self.actor = self.policy.actor
        self.critic = self.policy.critic
        self.critic_target = self.policy.critic_target

    def noise_std(self, step: int) -> float:
        """The exploration noise's std after `step` env steps: linear from noise_start to noise_end, then held."""
        fraction = min(step / max(self.noise_schedule_steps, 1), 1.0)
        return self.noise_start + fraction * (self.noise_end - self.noise_start)

    def predict(
        self,
        observation: np.ndarray | dict[str, np.ndarray],
        state: tuple[np.ndarray, ...] | None = None,
        episode_start: np.ndarray | None = None,
        deterministic: bool = False,
    ) -> tuple[np.ndarray, tuple[np.ndarray, ...] | None]:
        """SB3's predict: the actor's mean, or (deterministic=False) with the noise of the current env step."""
        self.policy.noise_std = self.noise_std(self.num_timesteps)
        return super().predict(observation, state, episode_start, deterministic)

    def shift_images(self, images: th.Tensor) -> th.Tensor:
        """DrQ-v2's augmentation of a batch of stacked frames: `random_shift` by up to `shift_pad` px."""
        return random_shift(images, self.shift_pad)

    def td_target(
        self, next_features: th.Tensor, rewards: th.Tensor, dones: th.Tensor, discounts: th.Tensor | float
    ) -> th.Tensor:
        """The n-step target r + (1 − done) γᵏ min(Q1′, Q2′) at the actor's next action with clipped noise."""
        next_actions = noisy_action(self.actor(next_features), self.noise_std(self.num_timesteps), self.noise_clip)
        first, second = self.critic_target(next_features, next_actions)
        return rewards + (1.0 - dones) * discounts * th.min(first, second)

    def critic_loss(self, data: ReplayBufferSamples) -> tuple[th.Tensor, th.Tensor]:
        """Both critics' squared TD errors on randomly shifted obs and next obs; also the encoded (shifted) obs."""
        features = self.encoder(self.shift_images(data.observations))
        with th.no_grad():
            next_features = self.encoder(self.shift_images(data.next_observations))
            discounts = self.gamma if data.discounts is None else data.discounts
            target = self.td_target(next_features, data.rewards, data.dones, discounts)
        first, second = self.critic(features, data.actions)
        return functional.mse_loss(first, target) + functional.mse_loss(second, target), features

    def actor_loss(self, features: th.Tensor) -> th.Tensor:
        """−min(Q1, Q2) of the actor's action with clipped noise, on detached features: no gradient to the encoder."""
        features = features.detach()
        actions = noisy_action(self.actor(features), self.noise_std(self.num_timesteps), self.noise_clip)
        self.critic.requires_grad_(False)  # the actor's loss trains the actor only
        first, second = self.critic(features, actions)
        self.critic.requires_grad_(True)
        return -th.min(first, second).mean()

    def train(self, gradient_steps: int, batch_size: int = 256) -> None:
        """DrQ-v2's update, gradient_steps times: critics and encoder, then actor, then the target critics."""
        self.policy.set_training_mode(True)
        self._update_learning_rate([self.encoder.optimizer, self.critic.optimizer, self.actor.optimizer])
        critic_losses, actor_losses = [], []
        for _ in range(gradient_steps):
            self._n_updates += 1
            data = self.replay_buffer.sample(batch_size, env=self._vec_normalize_env)  # type: ignore[union-attr]
            critic_loss, features = self.critic_loss(data)
            self.encoder.optimizer.zero_grad()
            self.critic.optimizer.zero_grad()
            critic_loss.backward()
            self.critic.optimizer.step()
            self.encoder.optimizer.step()
            actor_loss = self.actor_loss(features)
            self.actor.optimizer.zero_grad()
            actor_loss.backward()
            self.actor.optimizer.step()
            polyak_update(self.critic.parameters(), self.critic_target.parameters(), self.tau)
            critic_losses.append(critic_loss.item())
            actor_losses.append(actor_loss.item())
        self.logger.record("train/n_updates", self._n_updates, exclude="tensorboard")
        self.logger.record("train/critic_loss", np.mean(critic_losses))
        self.logger.record("train/actor_loss", np.mean(actor_losses))
        self.logger.record("train/noise_std", self.noise_std(self.num_timesteps))

    def learn(
        self: SelfDrQv2,
        total_timesteps: int,
        callback: MaybeCallback = None,
        log_interval: int = 4,
        tb_log_name: str = "DrQv2",
        reset_num_timesteps: bool = True,
        progress_bar: bool = False,
    ) -> SelfDrQv2:
        """SB3's off-policy learning loop (logged to TensorBoard as DrQv2)."""
        return super().learn(total_timesteps, callback, log_interval, tb_log_name, reset_num_timesteps, progress_bar)

    def _excluded_save_params(self) -> list[str]:
        return [*super()._excluded_save_params(), "encoder", "actor", "critic", "critic_target"]

    def _get_torch_save_params(self) -> tuple[list[str], list[str]]:
        return ["policy", "encoder.optimizer", "critic.optimizer", "actor.optimizer"], []
