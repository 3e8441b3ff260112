"""The pixel observation: frames/s of the numpy drawing at 84 × 84, and the pixel env's step rate.

Target (issue 3): the drawing ≥ 5,000 frames/s at 84 × 84.
"""

from __future__ import annotations

import time

import gymnasium as gym
import numpy as np

import bioswim  # noqa: F401
from bioswim.tasks.fish_drawing import FishDrawing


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


if __name__ == "__main__":
    main()
