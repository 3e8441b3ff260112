"""Learn a CPG gait by PGPE (seed 003): each episode swims N sampled CPGs at once and moves their distribution.

The policy is a Matsuoka CPG (`bioswim.control.matsuoka`) whose parameters are the paper's learned vector
v = [100τ, 100ω21/τ, 100ω32/τ, 100ω43/τ, u1/τ, ..., u4/τ] (τ*, ω*, u* in the paper's figures). PGPE searches
θ, in which τ* and the u* enter through their logarithms, so every sampled CPG is valid: τ > 0, and every
stimulus u > 0, which keeps every oscillator running (an oscillator with u ≤ 0 is silent). The CPG needs no
feedback, so an episode's N swims are open loop: the CPGs are integrated at the physics rate, sampled every
control step as the paper's 20 Hz controller did, and swum as one `mujoco.rollout` batch on several threads.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np

from bioswim.control.matsuoka import MatsuokaCPG, cpg_parameters
from bioswim.errors import ConfigError
from bioswim.evaluate.open_loop import ubot_batch
from bioswim.learn.pgpe import PGPE
from bioswim.quantities import (
    Coefficient,
    CoefficientOrZero,
    Duration,
    DurationOrZero,
    Episodes,
    EpisodesOrZero,
    GrowthFactor,
    Samples,
    SignedCoefficient,
    Voltage,
)

LEARNED = "cpg.json"  # a run's final mean CPG (the paper's learned vector), for replaying its gait


def parameter_names(modules: int) -> list[str]:
    """Names of the learned vector's components, as the paper writes them: tau, omega21 ..., u1 ... (starred)."""
    weights = [f"omega{i + 1}{i}_star" for i in range(1, modules)]
    return ["tau_star", *weights, *(f"u{i}_star" for i in range(1, modules + 1))]


class CPGSearch:
    """PGPE over a Matsuoka CPG's learned vector, on a task that swims batches of open-loop voltage sequences."""

    def __init__(
        self,
        *,
        initial_vector: list[SignedCoefficient],
        initial_std: list[Coefficient],
        initial_spread: CoefficientOrZero,
        samples: Samples,
        max_episodes: Episodes,
        steady_swim_s: DurationOrZero,
        tau_bounds_s: list[Duration],
        adaptation: Coefficient,
        inhibition: Coefficient,
        voltage_gain_v: Voltage,
        std_floor: Coefficient,
        warmup_episodes: EpisodesOrZero,
        warmup_learning_rate: Coefficient,
        learning_rate: Coefficient,
        protective_learning_rate: Coefficient,
        boost_variance: Coefficient,
        stop_variance: Coefficient,
        max_std_change: GrowthFactor,
        max_mean_step: Coefficient,
        reward_scale: Coefficient,
    ) -> None:
        self.initial_vector = np.asarray(initial_vector, dtype=float)
        self.initial_std = np.asarray(initial_std, dtype=float)
        self.initial_spread = initial_spread
        self.samples = samples
        self.max_episodes = max_episodes
        self.steady_swim_s = steady_swim_s
        self.tau_bounds_s = tuple(tau_bounds_s)
        self.modules = len(initial_vector) // 2
        self.cpg_options = {"adaptation": adaptation, "inhibition": inhibition, "voltage_gain_v": voltage_gain_v}
        self.pgpe_options = {
            "std_floor": std_floor,
            "warmup_episodes": warmup_episodes,
            "warmup_learning_rate": warmup_learning_rate,
            "learning_rate": learning_rate,
            "protective_learning_rate": protective_learning_rate,
            "boost_variance": boost_variance,
            "stop_variance": stop_variance,
            "max_std_change": max_std_change,
            "max_mean_step": max_mean_step,
            "reward_scale": reward_scale,
        }
        self.names = parameter_names(self.modules)
        self._logarithmic = np.zeros(2 * self.modules, dtype=bool)
        self._logarithmic[0] = True  # τ*
        self._logarithmic[self.modules :] = True  # u*

    @classmethod
    def check_config(cls, algo: dict[str, Any], robot: dict[str, Any]) -> None:
        """Reject a learned vector that does not fit the robot's actuators or starts an invalid CPG."""
        vector, std = algo["initial_vector"], algo["initial_std"]
        if "segment_count" not in robot:
            raise ConfigError("algo=pgpe drives a chain of segments' coils: allowed robots: ubot_rect, ubot_inclined")
        actuators = robot["segment_count"] - 1
        if len(vector) != 2 * actuators:
            raise ConfigError(
                f"algo.initial_vector has {len(vector)} values; allowed: 2 per actuator, {2 * actuators} for this robot"
            )
        if len(std) != len(vector):
            raise ConfigError(f"algo.initial_std has {len(std)} values; allowed: one per initial_vector value")
        positive = [vector[0], *vector[actuators:]]
        if min(positive) <= 0:
            raise ConfigError("algo.initial_vector: tau* and every u* must be positive (a CPG needs τ > 0, u > 0)")
        bounds = algo["tau_bounds_s"]
        if len(bounds) != 2 or bounds[0] >= bounds[1]:
            raise ConfigError(f"algo.tau_bounds_s={bounds}: allowed: [low, high] with 0 < low < high")

    def to_search(self, vectors: np.ndarray) -> np.ndarray:
        """Learned vectors v to the search space θ (logarithms of τ* and the u*)."""
        vectors = np.array(vectors, dtype=float)
        vectors[..., self._logarithmic] = np.log(vectors[..., self._logarithmic])
        return vectors

    def to_vector(self, search: np.ndarray) -> np.ndarray:
        """Search-space points θ to learned vectors v, τ kept within tau_bounds_s."""
        vectors = np.array(search, dtype=float)
        vectors[..., self._logarithmic] = np.exp(vectors[..., self._logarithmic])
        low, high = self.tau_bounds_s
        vectors[..., 0] = np.clip(vectors[..., 0], 100.0 * low, 100.0 * high)
        return vectors

    def cpg(self, task) -> MatsuokaCPG:
        """The CPG for the task's robot: one module per actuator, its voltages clipped at the coils' limit."""
        return MatsuokaCPG(self.modules, voltage_limit_v=task.robot.voltage_limit_v, **self.cpg_options)

    def normalized_voltages(self, task, vectors: np.ndarray) -> np.ndarray:
        """The voltages over their limit (B, control steps, actuators) of the CPGs of learned vectors (B, 2n)."""
        tau_s, weights, stimuli = cpg_parameters(vectors)
        cpg = self.cpg(task)
        steps = task.episode_steps * task.nstep
        outputs = cpg.simulate(tau_s, weights, stimuli, task.robot.timestep_s, steps)
        return cpg.voltages(outputs[:, :: task.nstep]) / task.robot.voltage_limit_v

    def execute(self, task, seed: int, run_dir: Path) -> tuple[dict[str, Any], dict[str, dict[str, np.ndarray]]]:
        """Learn until PGPE's stop rule or the episode cap; then swim the final mean CPG and analyse its gait."""
        rng = np.random.default_rng(seed)
        start = self.to_search(self.initial_vector)
        std = self.initial_std
        start = start + self.initial_spread * std * rng.standard_normal(start.shape)
        search = PGPE(start, std, samples=self.samples, **self.pgpe_options)
        (initial,), _ = ubot_batch(task, self.normalized_voltages(task, self.to_vector(start)[None]))
        episodes, samples = [], []
        while search.episodes < self.max_episodes and not search.converged:
            points = search.ask(rng)
            vectors = self.to_vector(points)
            metrics, _ = ubot_batch(task, self.normalized_voltages(task, vectors))
            rewards = np.array([m["mean_speed"] for m in metrics])
            stats = search.tell(points, rewards)
            episodes.append(self.episode_row(search, rewards, stats))
            for i, (vector, reward) in enumerate(zip(vectors, rewards, strict=True)):
                samples.append({"episode": stats["episode"], "sample": i, "reward_m_s": reward, **self.named(vector)})
        final = self.to_vector(search.mean)
        (Path(run_dir) / LEARNED).write_text(json.dumps(self.named(final), indent=1) + "\n")
        (metrics,), (gait,) = ubot_batch(task, self.normalized_voltages(task, final[None]))
        first_speed = episodes[0]["mean_reward_m_s"]
        result = {
            "tail": task.robot.tail_shape,
            "started_without_wave": not initial["travelling_wave"],  # the start is no backward travelling wave
            **gait_summary(metrics),
            "episodes": search.episodes,
            "converged": search.converged,
            "first_episode_speed_mm_s": 1e3 * first_speed,
            "final_speed_mm_s": 1e3 * metrics["mean_speed"],
            "beats_first_episode": bool(metrics["mean_speed"] > episodes[0]["max_reward_m_s"]),
            **self.named(final),
        }
        if self.steady_swim_s > task.episode_steps * task.control_dt_s:
            steady = task.lengthened(self.steady_swim_s)
            (long_swim,), _ = ubot_batch(steady, self.normalized_voltages(steady, final[None]))
            result["steady_speed_mm_s"] = 1e3 * long_swim["mean_speed"]
        columns = {name: np.array([row[name] for row in episodes]) for name in episodes[0]}
        sample_columns = {name: np.array([row[name] for row in samples]) for name in samples[0]}
        return result, {"metrics": columns, "samples": sample_columns, "gait": gait}

    def named(self, vector: np.ndarray) -> dict[str, float]:
        """A learned vector as {tau_star: ..., omega21_star: ..., u1_star: ...}."""
        return {name: float(value) for name, value in zip(self.names, vector, strict=True)}

    def episode_row(self, search: PGPE, rewards: np.ndarray, stats: dict) -> dict[str, float]:
        """One row of metrics.csv: the episode's rewards, PGPE's statistics, and each parameter's mean and ±3σ.

        The mean and band are those of the distribution after the episode's update, mapped back to v.
        """
        row = {
            "episode": stats["episode"],
            "mean_reward_m_s": float(np.mean(rewards)),
            "reward_std_m_s": float(np.std(rewards, ddof=1)),
            "max_reward_m_s": float(np.max(rewards)),
            "baseline": stats["baseline"],
            "normalized_reward_variance": stats["normalized_reward_variance"],
            "learning_rate": stats["learning_rate"],
        }
        mean, std = search.mean, search.std
        for k, name in enumerate(self.names):
            band = self.to_vector(np.array([mean - 3.0 * std, mean, mean + 3.0 * std]))[:, k]
            row[f"{name}_low"], row[name], row[f"{name}_high"] = (float(v) for v in band)
        return row

    def load_policy(self, task, run_dir: Path):
        """The run's final mean CPG as an open-loop policy of the task: its next voltages at each call."""
        learned = Path(run_dir) / LEARNED
        if not learned.is_file():
            raise ConfigError(f"{run_dir}: no {LEARNED}; the run has not finished learning its CPG")
        metrics = json.loads(learned.read_text())
        vector = np.array([metrics[name] for name in self.names])
        commands = iter(self.normalized_voltages(task, vector[None])[0])
        return lambda observation: next(commands)


def gait_summary(metrics: dict[str, Any]) -> dict[str, Any]:
    """The final swim's gait as the study reports it: frequency, joint amplitudes and peak phases, the wave."""
    keep = ("frequency_hz", "travelling_wave", "lateral_drift_m", "heading_change_deg")
    gait = {name: metrics[name] for name in keep}
    gait.update({k: v for k, v in metrics.items() if k.startswith(("joint_amplitude_deg_", "peak_phase_", "flap_"))})
    return gait
