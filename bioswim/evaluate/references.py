"""What a finished run is measured against: a study chooses one (`evaluate: NAME`, from `conf/evaluate/`).

Each reference is called after the run's algorithm, with a copy of the task as it was built, the run's
metrics and a function giving the run's policy afresh (`algo.load_policy`); it returns metrics added to the
run's and tables written beside its own (`reference.csv`, `cross_eval.csv`, ...).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Annotated, Any

import numpy as np
from pydantic import Field

from bioswim.control.waveform import unit_wave
from bioswim.evaluate.episodes import best_loop, mean_over_episodes, run_episode, try_loops
from bioswim.evaluate.open_loop import swim_episode
from bioswim.quantities import SEED_LIMIT, CoefficientOrZero, Episodes, Seed, WaveFrequency
from bioswim.tasks.base import Metrics, Policy, Tables

PolicyFactory = Callable[[], Policy]


def square_wave_sweep(task, frequencies_hz: list[float]) -> dict[str, np.ndarray]:
    """Mean speed of the task under square waves of amplitude Φ at each frequency (the open-loop reference)."""
    times = task.command_times()
    speeds = [swim_episode(task, unit_wave("square", f * times))[0]["mean_speed"] for f in frequencies_hz]
    return {"frequency_hz": np.asarray(frequencies_hz, dtype=float), "mean_speed": np.asarray(speeds)}


def compare_to_square_sweep(mean_speed_m_s: float, frequency_hz: float, sweep: dict[str, np.ndarray]) -> dict:
    """A learned gait against the best square wave of a sweep of the same task: speed and frequency ratios."""
    speeds = np.asarray(sweep["mean_speed"], dtype=float)
    best = int(np.argmax(speeds))
    best_frequency = float(np.asarray(sweep["frequency_hz"], dtype=float)[best])
    return {
        "best_square_speed": float(speeds[best]),
        "best_square_frequency_hz": best_frequency,
        "speed_ratio_to_best_square": float(mean_speed_m_s / speeds[best]),
        "frequency_ratio_to_best_square": float(frequency_hz / best_frequency),
    }


class Reference:
    """A reference fits the robots whose config has `ROBOT_KEY`: `bioswim.config` refuses the others (exit 2)."""

    ROBOT_KEY = ""  # a robot parameter only the robots this reference is for have

    @classmethod
    def check_config(cls, evaluate: dict[str, Any], robot: dict[str, Any]) -> None:
        """Reject a robot without ROBOT_KEY: the KeyError becomes a one-line error naming the robot and the key."""
        del evaluate
        if cls.ROBOT_KEY not in robot:
            raise KeyError(cls.ROBOT_KEY)


class SquareWaves(Reference):
    """The fish's learned gait against the best square wave of the very same task (episode, window, Φ)."""

    ROBOT_KEY = "command_limit_deg"  # a fish: the square waves drive its servo

    def __init__(self, *, frequencies_hz: Annotated[list[WaveFrequency], Field(min_length=1)]) -> None:
        self.frequencies_hz = list(frequencies_hz)

    def __call__(self, task, metrics: Metrics, make_policy: PolicyFactory) -> tuple[Metrics, Tables]:
        """Speed and frequency ratios to the best square wave, and the sweep as the `reference` table."""
        del make_policy  # the learned episode's speed and frequency are in its metrics
        reference = square_wave_sweep(task, self.frequencies_hz)
        comparison = compare_to_square_sweep(metrics["mean_speed"], metrics["dominant_frequency_hz"], reference)
        return comparison, {"reference": reference}


def gait_comparison(metrics: Metrics, gait: Metrics) -> dict[str, float]:
    """A learned episode's pitch range and speed against the plain gait's."""
    return {
        "gait_pitch_min_deg": gait["pitch_min_deg"],
        "gait_pitch_max_deg": gait["pitch_max_deg"],
        "pitch_range_ratio_to_gait": metrics["pitch_range_deg"] / gait["pitch_range_deg"],
        "speed_ratio_to_gait": metrics["mean_forward_speed"] / gait["mean_forward_speed"],
    }


class PlainGait(Reference):
    """The beaver's learned pitch against its plain paddling gait, tested on held-out episodes (seed 000, Fig. 11).

    The learned policy and the plain gait each swim one test episode per `test_seeds` (the task's random start
    and disturbance drawn from that seed, none of which training saw: its evaluations use seed 0); the run's
    metrics become the learned policy's means over them, and `reference.csv` the gait's first test episode.
    """

    ROBOT_KEY = "web_fold_deg"  # the beaver: the plain gait is its paddling

    def __init__(
        self, *, test_seeds: Annotated[list[Annotated[int, Field(ge=1, lt=SEED_LIMIT)]], Field(min_length=1)]
    ) -> None:
        self.test_seeds = list(test_seeds)

    def __call__(self, task, metrics: Metrics, make_policy: PolicyFactory) -> tuple[Metrics, Tables]:
        """The learned policy's test metrics, with its pitch range and speed as ratios to the plain gait's."""
        del metrics  # the best training evaluation's, on seed 0: replaced by the held-out test's
        learned, _, tables = self.tested(task, make_policy)
        return learned, tables

    def tested(self, task, make_policy: PolicyFactory) -> tuple[Metrics, Metrics, Tables]:
        """The learned policy's test metrics (with the ratios to the gait's), the plain gait's, and their episodes."""
        learned, episode = mean_over_episodes(task, make_policy, self.test_seeds)
        gait, series = mean_over_episodes(task, lambda: lambda observation: None, self.test_seeds)
        return {**learned, **gait_comparison(learned, gait)}, gait, {"reference": series, "test_episode": episode}


class GaitAndTrim(PlainGait):
    """The learned pitch against the plain gait and the best constant loop: the `controllers` table, one row each.

    All three swim the same held-out test episodes (`PlainGait`); the best constant loop is the one of the 10
    that holds the band longest over them. With `summary_rows: controllers` a study gets one summary row per
    controller (gait only, best constant, learned).
    """

    def __call__(self, task, metrics: Metrics, make_policy: PolicyFactory) -> tuple[Metrics, Tables]:
        """The plain gait's comparison, the best constant loop, and the three controllers side by side."""
        del metrics  # the best training evaluation's, on seed 0: replaced by the held-out test's
        learned_and_ratios, gait, tables = self.tested(task, make_policy)
        best_action, best, _ = best_loop(try_loops(task, range(task.action_space.n), self.test_seeds))
        rows = {"gait_only": gait, "best_constant": best, "learned": learned_and_ratios}
        names = [name for name, value in gait.items() if not isinstance(value, str)]
        table = {"controller": np.array(list(rows))}
        table.update({name: np.array([row[name] for row in rows.values()]) for name in names})
        table["action"] = np.array([-1, best_action, -1])
        return {**learned_and_ratios, "best_constant_action": best_action}, {**tables, "controllers": table}


class Terrains(Reference):
    """The hexapod's policy walked on every terrain, `episodes` terrains (seeds) each (seed 002, Table 1)."""

    ROBOT_KEY = "terrain_roughness_h"  # the hexapod on land: only it walks on terrains

    def __init__(
        self,
        *,
        roughness_h: Annotated[list[CoefficientOrZero], Field(min_length=1)],
        episodes: Episodes,
        first_seed: Seed,
    ) -> None:
        self.roughness_h = list(roughness_h)
        self.episodes = episodes
        self.first_seed = first_seed

    def __call__(self, task, metrics: Metrics, make_policy: PolicyFactory) -> tuple[Metrics, Tables]:
        """The mean distance on each terrain, and the `cross_eval` table (a study with `summary_rows: cross_eval`).

        One row per (terrain, episode), with the terrain the policy was trained on.
        """
        del metrics  # the cross-evaluation walks the policy itself
        trained_h = float(task.robot.terrain_roughness_h)
        trained_seed = task.robot.terrain_seed
        rows: dict[str, list[Any]] = {"eval_roughness_h": [], "episode": [], "distance_m": [], "flipped": []}
        for roughness in self.roughness_h:
            for episode in range(self.episodes):
                task.robot.set_terrain(roughness, self.first_seed + episode)
                result, _ = run_episode(task, make_policy(), seed=episode)
                rows["eval_roughness_h"].append(roughness)
                rows["episode"].append(episode)
                rows["distance_m"].append(result["distance_m"])
                rows["flipped"].append(result["flipped"])
        task.robot.set_terrain(trained_h, trained_seed)
        table = {name: np.asarray(values, dtype=float) for name, values in rows.items()}
        table["train_roughness_h"] = np.full(len(table["episode"]), trained_h)
        distances = table["distance_m"]
        summary = {
            f"distance_on_{h:g}h_m": float(np.mean(distances[table["eval_roughness_h"] == h])) for h in self.roughness_h
        }
        return summary, {"cross_eval": table}
