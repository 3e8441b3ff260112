"""Algorithms that act open loop or hold one choice: periodic waves, a batch of them, the plain gait, a held loop.

Waveform and WaveformSweep drive the fish's servo with square, sine and triangle waves (seed 001, Fig. 5);
GaitOnly and ConstantAction are the beaver's baselines (seed 000, Fig. 11): the paddling gait with no action
loop, and the best of the 10 loops held for a whole episode (does learning add more than a trim?).
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Annotated

import numpy as np
from pydantic import Field

from bioswim.algos.base import Metrics, Tables
from bioswim.control.waveform import Shape, unit_wave
from bioswim.errors import ConfigError
from bioswim.evaluate.episodes import best_loop, run_episode, try_loops
from bioswim.evaluate.open_loop import swim_batch, swim_episode
from bioswim.quantities import Phase, WaveFrequency
from bioswim.tasks.pitch_hold import ACTIONS

CHOSEN = "action.json"  # a ConstantAction run's chosen loop, for replaying it


class Waveform:
    """An open-loop controller that drives the command between −Φ and Φ with a periodic wave."""

    def __init__(
        self,
        *,
        waveform: Shape,
        frequency_hz: WaveFrequency,
        phase_deg: Phase,
    ) -> None:
        self.waveform = waveform
        self.frequency_hz = frequency_hz
        self.phase_cycles = phase_deg / 360.0

    def normalized_commands(self, times_s: np.ndarray) -> np.ndarray:
        """The wave in [−1, 1] at the given times; the task scales it by its amplitude Φ."""
        return unit_wave(self.waveform, self.frequency_hz * times_s + self.phase_cycles)

    def execute(self, task, seed: int, run_dir) -> tuple[Metrics, Tables]:
        """Drive the task open loop for one episode: its metrics and its time series (metrics.csv)."""
        del seed, run_dir  # an open-loop wave is deterministic and saves nothing of its own
        metrics, series = swim_episode(task, self.normalized_commands(task.command_times()))
        return metrics, {"metrics": series}

    def load_policy(self, task, run_dir):
        """The wave as a policy of the task: the next command at each call, whatever the observation."""
        del run_dir
        commands = iter(self.normalized_commands(task.command_times()))
        return lambda observation: np.array([next(commands)], dtype=np.float32)


class WaveformSweep:
    """Open-loop waves of several shapes × frequencies, simulated together on the robot's batched path.

    One run sweeps a whole batch: the MuJoCo fish's rollouts go through `mujoco.rollout` on several threads.
    Its `sweep` table has one row per (waveform, frequency) with that episode's metrics (a study with
    `summary_rows: sweep` gets these rows in its summary); `metrics.csv` holds every episode's time series.
    """

    def __init__(
        self,
        *,
        waveforms: list[Shape],
        frequencies_hz: list[WaveFrequency],
        phase_deg: Phase,
    ) -> None:
        self.points = [(shape, frequency) for shape in waveforms for frequency in frequencies_hz]
        self.phase_deg = phase_deg

    def execute(self, task, seed: int, run_dir) -> tuple[Metrics, Tables]:
        """Simulate every (waveform, frequency) in one batch: the sweep table and the episodes' series."""
        del seed, run_dir  # open-loop waves are deterministic and save nothing of their own
        times = task.command_times()
        waves = [Waveform(waveform=shape, frequency_hz=f, phase_deg=self.phase_deg) for shape, f in self.points]
        commands = np.stack([wave.normalized_commands(times) for wave in waves], axis=1)
        metrics, series = swim_batch(task, commands)
        shapes = np.array([shape for shape, _ in self.points])
        frequencies = np.array([f for _, f in self.points])
        sweep = {"waveform": shapes, "frequency_hz": frequencies}
        sweep.update({name: np.array([m[name] for m in metrics]) for name in metrics[0]})
        lengths = [len(s["t_s"]) for s in series]
        episodes = {"waveform": np.repeat(shapes, lengths), "frequency_hz": np.repeat(frequencies, lengths)}
        episodes.update({name: np.concatenate([s[name] for s in series]) for name in series[0]})
        return {}, {"sweep": sweep, "metrics": episodes}


class GaitOnly:
    """The open-loop paddling gait with no action loop: the paper's "bionic swimming trajectory only"."""

    def execute(self, task, seed: int, run_dir: Path) -> tuple[Metrics, Tables]:
        """One test episode of the plain gait: its pitch metrics and its series (the `episode` table)."""
        del run_dir
        metrics, series = run_episode(task, self.load_policy(task, None), seed=seed)
        return metrics, {"metrics": series, "episode": series}

    def load_policy(self, task, run_dir: Path | None):
        """The plain gait as a policy: no action loop at any step."""
        del task, run_dir
        return lambda observation: None


class ConstantAction:
    """One action loop held for the whole episode; with `action: null`, the best of all 10 (tried in turn).

    The best is the loop with the largest in-band fraction (ties: the smaller pitch range).
    """

    def __init__(self, *, action: Annotated[int, Field(ge=0, le=ACTIONS - 1)] | None) -> None:
        self.action = action

    def execute(self, task, seed: int, run_dir: Path) -> tuple[Metrics, Tables]:
        """Try the loop (or every loop), keep the best: its metrics, its episode and the table of all tried."""
        tried = try_loops(task, range(task.action_space.n) if self.action is None else [self.action], [seed])
        best_action, best, episode = best_loop(tried)
        table = {"action": np.array([a for a, _, _ in tried])}
        for name in ("pitch_min_deg", "pitch_max_deg", "in_band_fraction", "mean_forward_speed"):
            table[name] = np.array([m[name] for _, m, _ in tried])
        (Path(run_dir) / CHOSEN).write_text(json.dumps({"action": best_action}) + "\n")
        return {**best, "action": best_action}, {"metrics": table, "episode": episode}

    def load_policy(self, task, run_dir: Path | None):
        """The run's loop as a policy: the configured one, or the best one the run found (its action.json)."""
        del task
        action = self.action
        if action is None:
            chosen = Path(run_dir or ".") / CHOSEN
            if not chosen.is_file():
                raise ConfigError(f"{run_dir}: no {CHOSEN}; the run has not chosen its action loop yet")
            action = int(json.loads(chosen.read_text())["action"])
        return lambda observation: action
