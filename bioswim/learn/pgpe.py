"""PGPE, parameter-exploring policy gradients, as the µBot paper runs it (seed 003, §IV.B, eq. 2-4).

Each parameter is drawn from its own normal distribution; an episode evaluates N draws and moves [μ, σ] up the
policy gradient with the optimal baseline of eq. 4, at the paper's learning-rate schedule, until the normalized
reward variance falls below its stop threshold. Rewards are divided by `reward_scale` (the paper's unit was
mm/s); two guards the paper lacks bound each episode's change of σ (`max_std_change`) and of μ
(`max_mean_step`, in units of σ); infinite guards give the paper's update. `docs/algorithms.md` gives the
equations and every choice where the paper is silent, with its reason.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from bioswim.quantities import Coefficient, EpisodesOrZero, GrowthFactor, Samples


def log_density_gradients(parameters: np.ndarray, mean: np.ndarray, std: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """∇μ log p = (v − μ)/σ² and ∇σ log p = ((v − μ)² − σ²)/σ³ of N(μ, σ²) per component, at each row v."""
    deviation = np.asarray(parameters, dtype=float) - mean
    return deviation / std**2, (deviation**2 - std**2) / std**3


def optimal_baseline(rewards: np.ndarray, grad_log_p: np.ndarray) -> float:
    """Eq. 4's baseline Σ r_i ‖g_i‖² / Σ ‖g_i‖² for rewards (N,) and ∇ρ log p of each sample, g (N, k)."""
    weights = np.sum(np.asarray(grad_log_p, dtype=float) ** 2, axis=1)
    return float(np.dot(weights, rewards) / weights.sum())


def normalized_variance(rewards: np.ndarray) -> float:
    """The paper's normalized reward variance: sample variance over |mean|, infinite when the mean is 0."""
    mean = float(np.mean(rewards))
    variance = float(np.var(rewards, ddof=1))
    return variance / abs(mean) if mean != 0 else np.inf


class PGPE:
    """Ask/tell PGPE optimizer (maximizes), with the µBot paper's baseline, learning-rate schedule and stop rule."""

    def __init__(
        self,
        initial_mean: Sequence[float] | np.ndarray,
        initial_std: float | Sequence[float] | np.ndarray,
        samples: Samples = 15,
        std_floor: Coefficient = 1e-4,
        warmup_episodes: EpisodesOrZero = 6,  # episodes run at warmup_learning_rate
        warmup_learning_rate: Coefficient = 0.5,  # nominal γ during the warm-up
        learning_rate: Coefficient = 1.0,  # nominal γ after it, and during it when rewards vary little
        protective_learning_rate: Coefficient = 0.2,  # warm-up γ when a step would take some σ below std_floor
        boost_variance: Coefficient = 0.2,  # warm-up episodes below this normalized reward variance use learning_rate
        stop_variance: Coefficient = 0.03,  # learning stops below this normalized reward variance
        max_std_change: GrowthFactor = 1.5,  # guard: σ changes by at most this factor an episode
        max_mean_step: Coefficient = 2.0,  # guard: μ moves by at most this many σ an episode
        reward_scale: Coefficient = 1.0,  # rewards are divided by this: the paper's unit (mm/s) for the thresholds
    ) -> None:
        self._mean = np.array(initial_mean, dtype=float)
        self._std = np.broadcast_to(np.asarray(initial_std, dtype=float), self._mean.shape).copy()
        if self._mean.ndim != 1 or self._mean.size == 0:
            raise ValueError(f"initial_mean must be a non-empty vector; got shape {self._mean.shape}")
        if not (np.all(np.isfinite(self._mean)) and np.all(np.isfinite(self._std)) and np.all(self._std >= std_floor)):
            raise ValueError(f"initial mean and std must be finite and every std at least std_floor = {std_floor}")
        self.samples = samples
        self.std_floor = std_floor
        self.warmup_episodes = warmup_episodes
        self.warmup_learning_rate = warmup_learning_rate
        self.learning_rate = learning_rate
        self.protective_learning_rate = protective_learning_rate
        self.boost_variance = boost_variance
        self.stop_variance = stop_variance
        self.max_std_change = max_std_change
        self.max_mean_step = max_mean_step
        self.reward_scale = reward_scale
        self._episodes = 0
        self._converged = False

    @property
    def mean(self) -> np.ndarray:
        """μ, the current mean of each parameter (a copy)."""
        return self._mean.copy()

    @property
    def std(self) -> np.ndarray:
        """σ, the current standard deviation of each parameter (a copy)."""
        return self._std.copy()

    @property
    def episodes(self) -> int:
        """Number of episodes told so far."""
        return self._episodes

    @property
    def converged(self) -> bool:
        """Whether the last episode's normalized reward variance was below the stop threshold."""
        return self._converged

    def ask(self, rng: np.random.Generator) -> np.ndarray:
        """One episode's parameter samples, shape (samples, d), drawn from N(μ, σ²)."""
        return self._mean + self._std * rng.standard_normal((self.samples, self._mean.size))

    def tell(self, parameters: np.ndarray, rewards: np.ndarray) -> dict[str, float | bool]:
        """Update μ and σ from an episode's samples (N, d) and rewards (N,); return the episode's statistics."""
        parameters, rewards = self._checked(parameters, rewards)
        scaled = rewards / self.reward_scale
        grad_mean, grad_std = log_density_gradients(parameters, self._mean, self._std)
        baseline = optimal_baseline(scaled, np.hstack([grad_mean, grad_std]))
        variance = normalized_variance(scaled)
        self._converged = variance < self.stop_variance
        rate = 0.0
        if not self._converged:
            advantages = (scaled - baseline)[:, None]
            step_mean = np.mean(advantages * grad_mean, axis=0)
            step_std = np.mean(advantages * grad_std, axis=0)
            rate = self.scheduled_learning_rate(self._episodes, variance, step_std)
            self._mean, self._std = self.guarded_update(rate * step_mean, rate * step_std)
        self._episodes += 1
        return {
            "episode": self._episodes,
            "mean_reward": float(rewards.mean()),
            "max_reward": float(rewards.max()),
            "baseline": baseline * self.reward_scale,
            "normalized_reward_variance": variance,
            "learning_rate": rate,
            "min_std": float(self._std.min()),
            "converged": self._converged,
        }

    def scheduled_learning_rate(self, episode: int, variance: float, step_std: np.ndarray) -> float:
        """The paper's γ for 0-based episode `episode`, given its normalized reward variance and unit-rate σ step."""
        if episode >= self.warmup_episodes:
            return self.learning_rate
        rate = self.learning_rate if variance < self.boost_variance else self.warmup_learning_rate
        if np.any(self._std + rate * step_std < self.std_floor):
            rate = self.protective_learning_rate
        return rate

    def guarded_update(self, step_mean: np.ndarray, step_std: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """New μ and σ from proposed steps: μ moves by at most max_mean_step σ, σ by at most a factor max_std_change."""
        reach = self.max_mean_step * self._std
        mean = self._mean + np.clip(step_mean, -reach, reach)
        low = np.maximum(self._std / self.max_std_change, self.std_floor)
        std = np.clip(self._std + step_std, low, self._std * self.max_std_change)
        return mean, std

    def _checked(self, parameters, rewards) -> tuple[np.ndarray, np.ndarray]:
        """The episode as float arrays of matching shapes; ValueError otherwise."""
        parameters = np.asarray(parameters, dtype=float)
        rewards = np.asarray(rewards, dtype=float)
        if parameters.ndim != 2 or parameters.shape[1] != self._mean.size or rewards.shape != (len(parameters),):
            raise ValueError(
                f"expected parameters (N, {self._mean.size}) and rewards (N,); got {parameters.shape}, {rewards.shape}"
            )
        if len(rewards) < 2 or not (np.all(np.isfinite(rewards)) and np.all(np.isfinite(parameters))):
            raise ValueError("an episode needs at least 2 samples, with finite parameters and rewards")
        return parameters, rewards
