"""SB3 callbacks: periodic evaluation of the policy on a separate copy of the task."""

from __future__ import annotations

import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
from stable_baselines3.common.callbacks import BaseCallback

Evaluation = tuple[dict[str, float], dict[str, np.ndarray]]


class PeriodicEvaluation(BaseCallback):
    """Every `every_steps` env steps (and at the end), evaluate the policy; keep the best episode and model.

    `evaluate(model)` returns an episode's metrics (with `episode_return`) and its time series. The learning
    curve is in `curve`; the best evaluation in `best` and, when `best_model_path` is given, on disk
    (`on_new_best` is called then, to save what goes with the model).
    """

    def __init__(
        self,
        evaluate: Callable[[Any], Evaluation],
        every_steps: int,
        best_model_path: Path | None = None,
        on_new_best: Callable[[], None] | None = None,
    ):
        super().__init__()
        self.evaluate = evaluate
        self.every_steps = every_steps
        self.best_model_path = best_model_path
        self.on_new_best = on_new_best
        self.curve: dict[str, list[float]] = {"env_steps": [], "eval_return": [], "eval_mean_speed": [], "wall_s": []}
        self.best: Evaluation | None = None
        self._next = every_steps
        self._started = time.perf_counter()

    def _on_step(self) -> bool:
        if self.num_timesteps >= self._next:
            self._next += self.every_steps
            self.run_evaluation()
        return True

    def _on_training_end(self) -> None:
        if not self.curve["env_steps"] or self.curve["env_steps"][-1] != self.num_timesteps:
            self.run_evaluation()

    def run_evaluation(self) -> None:
        """Evaluate now, log to SB3's logger, and keep the episode if it is the best so far."""
        metrics, series = self.evaluate(self.model)
        self.curve["env_steps"].append(self.num_timesteps)
        self.curve["eval_return"].append(metrics["episode_return"])
        self.curve["eval_mean_speed"].append(metrics["mean_speed"])
        self.curve["wall_s"].append(time.perf_counter() - self._started)
        self.logger.record("eval/episode_return", metrics["episode_return"])
        self.logger.record("eval/mean_speed", metrics["mean_speed"])
        if self.best is None or metrics["episode_return"] > self.best[0]["episode_return"]:
            self.best = ({**metrics, "best_at_env_steps": float(self.num_timesteps)}, series)
            if self.best_model_path is not None:
                self.model.save(self.best_model_path)
            if self.on_new_best is not None:
                self.on_new_best()
