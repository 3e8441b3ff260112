"""SB3 callbacks: periodic evaluation of the policy on a separate copy of the task, and a training record."""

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
    curve is in `curve` (the return and each of `curve_metrics` as `eval_<name>`); the best evaluation in
    `best` and, when `best_model_path` is given, on disk (`on_new_best` is called then, to save what goes with
    the model).
    """

    def __init__(
        self,
        evaluate: Callable[[Any], Evaluation],
        every_steps: int,
        best_model_path: Path | None = None,
        on_new_best: Callable[[], None] | None = None,
        curve_metrics: tuple[str, ...] = (),
    ):
        super().__init__()
        self.evaluate = evaluate
        self.every_steps = every_steps
        self.best_model_path = best_model_path
        self.on_new_best = on_new_best
        self.curve_metrics = curve_metrics
        self.curve: dict[str, list[float]] = {"env_steps": [], "eval_return": []}
        self.curve.update({f"eval_{name}": [] for name in curve_metrics})
        self.curve["wall_s"] = []
        self.best: Evaluation | None = None
        self._next = every_steps
        self._started = time.perf_counter()

    def state(self) -> dict[str, Any]:
        """What a resumed run needs of this evaluation: the curve, the best so far, the next step, the seconds."""
        return {
            "curve": self.curve,
            "best": self.best,
            "next": self._next,
            "wall_s": time.perf_counter() - self._started,
        }

    def load_state(self, state: dict[str, Any]) -> None:
        """Go on from a `state()` (its wall-clock seconds go on from where it stopped)."""
        self.curve, self.best, self._next = state["curve"], state["best"], state["next"]
        self._started = time.perf_counter() - state["wall_s"]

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
        self.logger.record("eval/episode_return", metrics["episode_return"])
        for name in self.curve_metrics:
            self.curve[f"eval_{name}"].append(metrics[name])
            self.logger.record(f"eval/{name}", metrics[name])
        self.curve["wall_s"].append(time.perf_counter() - self._started)
        if self.best is None or metrics["episode_return"] > self.best[0]["episode_return"]:
            self.best = ({**metrics, "best_at_env_steps": float(self.num_timesteps)}, series)
            if self.best_model_path is not None:
                self.model.save(self.best_model_path)
            if self.on_new_best is not None:
                self.on_new_best()


class TrainingRecord(BaseCallback):
    """Every training step of the first env: its reward and the task's named info values; every episode's return.

    `steps` holds, per env step, `env_step`, `episode` (from 1), `reward` and each of `readouts` (keys of the
    step's info dict); `episodes` holds each finished episode's `episode`, `episode_return` and `length`.
    """

    def __init__(self, readouts: tuple[str, ...] = ()):
        super().__init__()
        self.readouts = readouts
        self.steps: dict[str, list[float]] = {"env_step": [], "episode": [], "reward": []}
        self.steps.update({name: [] for name in readouts})
        self.episodes: dict[str, list[float]] = {"episode": [], "episode_return": [], "length": []}
        self._episode, self._return, self._length = 1, 0.0, 0
        self._normalizer = None  # the learner's VecNormalize, if any: it sees scaled rewards, the record the task's

    def _init_callback(self) -> None:
        self._normalizer = self.model.get_vec_normalize_env()

    def state(self) -> dict[str, Any]:
        """What a resumed run needs of this record: its steps, its episodes and the episode under way."""
        return {"steps": self.steps, "episodes": self.episodes, "episode": self._episode}

    def load_state(self, state: dict[str, Any]) -> None:
        """Go on from a `state()`; the episode under way when it was taken starts again (SB3 resets the envs)."""
        self.steps, self.episodes, self._episode = state["steps"], state["episodes"], state["episode"]
        self._return, self._length = 0.0, 0

    def _on_step(self) -> bool:
        info = self.locals["infos"][0]
        rewards = self.locals["rewards"] if self._normalizer is None else self._normalizer.get_original_reward()
        reward = float(rewards[0])
        self.steps["env_step"].append(self.num_timesteps)
        self.steps["episode"].append(self._episode)
        self.steps["reward"].append(reward)
        for name in self.readouts:
            self.steps[name].append(float(info.get(name, np.nan)))
        self._return += reward
        self._length += 1
        if self.locals["dones"][0]:
            self.episodes["episode"].append(self._episode)
            self.episodes["episode_return"].append(self._return)
            self.episodes["length"].append(self._length)
            self._episode, self._return, self._length = self._episode + 1, 0.0, 0
        return True


class CheckpointEvery(BaseCallback):
    """At the first rollout end after every `every_steps` env steps, call `save()`.

    An off-policy run waits for a rollout that ends its episodes, so that a resumed run loses no transition
    of its replay buffer; an on-policy run saves at its next rollout end (a resumed run collects that anew).
    """

    def __init__(self, every_steps: int, save: Callable[[], None], first_at: int = 0) -> None:
        super().__init__()
        self.every_steps = every_steps
        self.save = save
        self._next = first_at + every_steps

    def _on_step(self) -> bool:
        return True

    def _on_rollout_end(self) -> None:
        if self.num_timesteps < self._next:
            return
        off_policy = getattr(self.model, "replay_buffer", None) is not None
        if off_policy and not np.all(self.locals.get("dones", True)):
            return
        self.save()
        self._next = self.num_timesteps + self.every_steps
