"""The pixel observation: frames/s of the numpy drawing at 84 × 84, the pixel env's step rate, DrQ-v2's updates.

Target (issue 3): the drawing ≥ 5,000 frames/s at 84 × 84. Issue 20 asks DrQ-v2's update (cpu profile) ≥ 2×
faster: `python bench/fish_pixels.py drqv2` measures it against the update before issue 20's change (the
shift padded and cropped image by image on float copies, the encoder's input copied three times, ReLUs not in
place), the same numbers, in one process.
"""

from __future__ import annotations

import sys
import time
import types

import gymnasium as gym
import numpy as np
import torch
from stable_baselines3.common.logger import Logger
from stable_baselines3.common.vec_env import DummyVecEnv
from timing import in_abba_order, rate
from torch import nn
from torch.nn import functional

import bioswim  # noqa: F401
from bioswim.learn.drqv2 import DrQv2, make_drqv2_env
from bioswim.tasks.fish_drawing import FishDrawing

CPU_NETWORK = {"strides": [2, 2, 1, 1], "hidden_dim": 256}  # conf/algo/drqv2_cpu.yaml's policy_kwargs


def main() -> None:
    """Print the rates."""
    drawing = FishDrawing(84, 84)
    frames = 20_000
    positions, fins = np.linspace(0.0, 3.0, frames), 0.4 * np.sin(np.arange(frames) * 0.3)
    start = time.perf_counter()
    for x, a in zip(positions, fins, strict=True):
        drawing.draw(x, a)
    fps = frames / (time.perf_counter() - start)
    env = gym.make("bioswim/FishSpeedPixels-v0", episode_s=8.0, transient_s=4.0).unwrapped
    env.reset(seed=0)
    action = np.ones(1, dtype=np.float32)
    start = time.perf_counter()
    for i in range(frames):
        action[0] = 1.0 if (i // 18) % 2 else -1.0
        _, _, _, truncated, _ = env.step(action)
        if truncated:
            env.reset()
    steps = frames / (time.perf_counter() - start)
    print(f"fish drawing at 84×84:               {fps:8.0f} frames/s  (target ≥ 5,000)")
    print(f"FishSpeedPixels-v0 env.step:          {steps:8.0f} steps/s")


def padded_shift(images: torch.Tensor, pad: int) -> torch.Tensor:
    """The shift before issue 20: float copy, edge-replicated padding, one crop per image, stacked."""
    _, _, height, width = images.shape
    padded = functional.pad(images.float(), (pad, pad, pad, pad), mode="replicate")
    corners = torch.randint(0, 2 * pad + 1, (len(images), 2)).tolist()
    return torch.stack([padded[i, :, top : top + height, left : left + width] for i, (top, left) in enumerate(corners)])


def encode_before(encoder, observations: torch.Tensor) -> torch.Tensor:
    """The encoder's input before issue 20: channels-last copy, float, divided, shifted, each a new tensor."""
    return encoder.cnn(observations.contiguous(memory_format=torch.channels_last).float() / 255.0 - 0.5)


def drqv2_model(before: bool) -> DrQv2:
    """DrQ-v2 with the cpu profile's network on the 84-px fish, 300 random transitions in its buffer."""
    env = make_drqv2_env(DummyVecEnv([lambda: gym.make("bioswim/FishSpeedPixels-v0", episode_s=8.0)]))
    model = DrQv2("CnnPolicy", env, policy_kwargs=CPU_NETWORK, batch_size=64, buffer_size=1000, seed=0)
    model.set_logger(Logger(folder=None, output_formats=[]))
    rng = np.random.default_rng(0)
    for _ in range(300):
        obs, next_obs = rng.integers(0, 256, (2, 1, *model.observation_space.shape), dtype=np.uint8)
        model.replay_buffer.add(obs, next_obs, rng.uniform(-1, 1, (1, 1)), rng.normal(size=1), np.zeros(1), [{}])
    if before:
        model.shift_images = lambda images: padded_shift(images, model.shift_pad)
        model.encoder.forward = types.MethodType(encode_before, model.encoder)
        for module in model.encoder.modules():
            if isinstance(module, nn.ReLU):
                module.inplace = False
    return model


def drqv2_updates(updates: int = 30) -> None:
    """DrQ-v2's updates per second (cpu profile, batch 64) before and after issue 20's change, A B B A × 2."""
    before, now = drqv2_model(before=True), drqv2_model(before=False)
    for model in (before, now):
        model.train(3, 64)  # warm up oneDNN's kernels
    rates = in_abba_order(*(lambda m=m: rate(lambda: m.train(updates, 64), updates) for m in (before, now)), rounds=2)
    for name, measured in zip(("before", "now"), rates, strict=True):
        print(f"DrQ-v2 (cpu profile), {name}: {np.mean(measured):5.2f} updates/s ({len(measured)} runs)")
    print(f"  ratio {sum(rates[1]) / sum(rates[0]):.2f} (target ≥ 2)")


if __name__ == "__main__":
    torch.set_num_threads(1)
    if sys.argv[1:] == ["drqv2"]:
        drqv2_updates()
    else:
        main()
