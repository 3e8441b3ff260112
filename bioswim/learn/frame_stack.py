"""Acting on single frames with a model trained on stacked ones (DrQ-v2's `make_drqv2_env`), one episode at a time."""

from __future__ import annotations

import numpy as np
from stable_baselines3.common.base_class import BaseAlgorithm


class FrameStackPolicy:
    """act(frame) on single channels-last frames for a model trained on `make_drqv2_env`'s stacked frames.

    Keeps as many of the last frames as the model's observation holds, as SB3's VecFrameStack does (zeros before
    an episode's first frame, newest last). Make one per episode, or call `reset()` at each episode's start.
    """

    def __init__(self, model: BaseAlgorithm, deterministic: bool = True) -> None:
        self.model = model
        self.deterministic = deterministic
        self._stack: np.ndarray | None = None

    def reset(self) -> None:
        """Forget the frames: the next call starts an episode."""
        self._stack = None

    def __call__(self, observation: np.ndarray) -> np.ndarray:
        """The model's action for this frame, stacked after the episode's previous frames."""
        frame = np.asarray(observation)
        channels = frame.shape[-1]
        if self._stack is None:
            stacked = self.model.observation_space.shape[0]  # channels first: frames × channels of one frame
            if stacked % channels:
                raise ValueError(f"frames of {channels} channels cannot make the model's {stacked} channels")
            self._stack = np.zeros((*frame.shape[:-1], stacked), dtype=frame.dtype)
        self._stack = np.concatenate([self._stack[..., channels:], frame], axis=-1)
        return self.model.predict(self._stack, deterministic=self.deterministic)[0]
