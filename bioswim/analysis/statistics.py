"""Statistics across seeds: a statistic's estimate and its 95% interval, and the verdict it supports.

The unit of replication is a run (one seed of one configuration). Intervals follow one rule everywhere:
a percentile bootstrap over runs where there are at least 5 (`scipy.stats.bootstrap`), a t-interval (Welch's
for a difference, the delta method for a ratio) where there are 2 to 4, and none for a single run. The
estimate is the mean, or the interquartile mean (IQM, the mean of the middle half) where there are at least 10.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

RESAMPLES = 2000  # bootstrap resamples of the runs
CONFIDENCE = 0.95  # every interval is a 95% interval
BOOTSTRAP_MIN_RUNS = 5  # fewer runs than this get a t-interval (a bootstrap of 2-4 values has too few resamples)
IQM_MIN_RUNS = 10  # from this many runs the estimate is the IQM, robust to one outlying seed
HOLDS, FAILS, INCONCLUSIVE = "holds", "fails", "inconclusive"
OPERATORS = (">=", ">", "<=", "<", "within")


@dataclass(frozen=True)
class Interval:
    """An estimate over runs with its 95% interval: how many runs, and how the interval was made."""

    estimate: float
    low: float
    high: float
    n: int
    method: str  # "bootstrap", "t", or "one run" (no interval)
    statistic: str = "mean"  # "mean", "IQM", "difference of means" or "ratio of means"

    def as_dict(self) -> dict:
        """The interval as claims.json holds it."""
        return {
            "estimate": round(self.estimate, 6),
            "interval": [round(self.low, 6), round(self.high, 6)],
            "n": self.n,
            "method": self.method,
            "statistic": self.statistic,
        }


def iqm(values: np.ndarray, axis: int = -1) -> np.ndarray:
    """The interquartile mean: the mean of the middle 50% of the values."""
    from scipy import stats  # here, not at the top: study files import OPERATORS, and scipy.stats takes a second

    return stats.trim_mean(values, 0.25, axis=axis)


def bootstrap_interval(samples: tuple[np.ndarray, ...], statistic) -> tuple[float, float]:
    """The percentile 95% interval of statistic(*samples, axis=-1) over runs (each sample's last axis), resampled apart.

    `scipy.stats.bootstrap` draws the RESAMPLES resamples (seeded, so reports are reproducible); the interval's
    ends are quantiles of its bootstrap distribution read by the inverted CDF (values it holds), so that an
    infinite statistic (a ratio to a resampled reference that is not positive) stays infinite.
    """
    from scipy import stats

    with np.errstate(invalid="ignore"):  # scipy's own interval of a distribution with infinities: not used
        result = stats.bootstrap(
            samples,
            statistic,
            n_resamples=RESAMPLES,
            confidence_level=CONFIDENCE,
            method="percentile",
            paired=False,
            vectorized=True,
            axis=-1,
            rng=np.random.default_rng(0),
        )
    tail = 100.0 * (1.0 - CONFIDENCE) / 2.0
    distribution = result.bootstrap_distribution
    low = np.percentile(distribution, tail, method="inverted_cdf")
    return float(low), float(np.percentile(distribution, 100.0 - tail, method="inverted_cdf"))


def mean_of(values: np.ndarray, axis: int = -1) -> np.ndarray:
    """The mean along an axis (the bootstrap's statistic)."""
    return values.mean(axis=axis)


def t_quantile(dof: float) -> float:
    """The two-sided 95% quantile of Student's t with dof degrees of freedom."""
    from scipy import stats

    return float(stats.t.ppf(0.5 + CONFIDENCE / 2.0, dof))


def mean_interval(values) -> Interval:
    """The mean (IQM from 10 runs) of per-run values, with its 95% interval."""
    data = np.asarray(values, dtype=float)
    n = len(data)
    if n == 0:
        raise ValueError("no values")
    if n >= IQM_MIN_RUNS:
        low, high = bootstrap_interval((data,), iqm)
        return Interval(float(iqm(data)), low, high, n, "bootstrap", "IQM")
    mean = float(data.mean())
    if n >= BOOTSTRAP_MIN_RUNS:
        low, high = bootstrap_interval((data,), mean_of)
        return Interval(mean, low, high, n, "bootstrap")
    if n == 1:
        return Interval(mean, mean, mean, 1, "one run")
    half = t_quantile(n - 1) * float(data.std(ddof=1)) / math.sqrt(n)
    return Interval(mean, mean - half, mean + half, n, "t")


def welch(a: np.ndarray, b: np.ndarray, scale_a: float = 1.0, scale_b: float = 1.0) -> tuple[float, float]:
    """Standard error and Welch–Satterthwaite degrees of freedom of scale_a·mean(a) − scale_b·mean(b)."""
    va, vb = (scale_a**2) * a.var(ddof=1) / len(a), (scale_b**2) * b.var(ddof=1) / len(b)
    se = math.sqrt(va + vb)
    if se == 0.0:
        return 0.0, 1.0
    dof = (va + vb) ** 2 / (va**2 / (len(a) - 1) + vb**2 / (len(b) - 1))
    return se, dof


def two_sample_interval(a: np.ndarray, b: np.ndarray, of_means, scales: tuple[float, float], statistic: str):
    """of_means(mean(a), mean(b)) of two independent sets of runs, with its 95% interval.

    A bootstrap of both sets from 5 runs each; below, Welch's t on scales[0]·mean(a) − scales[1]·mean(b), the
    statistic's linearization (1, 1 for a difference; the delta method's slopes for a ratio).
    """
    estimate = float(of_means(a.mean(), b.mean()))
    n = min(len(a), len(b))
    if n >= BOOTSTRAP_MIN_RUNS:
        low, high = bootstrap_interval((a, b), lambda x, y, axis: of_means(x.mean(axis=axis), y.mean(axis=axis)))
        return Interval(estimate, low, high, n, "bootstrap", statistic)
    if n < 2:
        return Interval(estimate, estimate, estimate, n, "one run", statistic)
    se, dof = welch(a, b, *scales)
    half = t_quantile(dof) * se
    return Interval(estimate, estimate - half, estimate + half, n, "t", statistic)


def difference_interval(a, b) -> Interval:
    """mean(a) − mean(b) of two independent sets of runs, with its 95% interval (bootstrap or Welch's t)."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    return two_sample_interval(a, b, np.subtract, (1.0, 1.0), "difference of means")


def ratio_of_means(top, bottom):
    """Top / bottom, and −inf where a (resampled) reference is not positive: no fraction of it."""
    return np.where(bottom > 0.0, top / np.where(bottom > 0.0, bottom, 1.0), -np.inf)


def ratio_interval(a, b) -> Interval | None:
    """mean(a) / mean(b) of two independent sets of runs with its 95% interval; None when mean(b) ≤ 0.

    A ratio to a reference that is not positive says nothing about "a fraction of the reference".
    For 2-4 runs the interval is the delta method's, with Welch's degrees of freedom.
    """
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    if not b.mean() > 0.0:
        return None
    slopes = (1.0 / b.mean(), a.mean() / b.mean() ** 2)
    return two_sample_interval(a, b, ratio_of_means, slopes, "ratio of means")


def decide(interval: Interval, op: str, threshold, exact: bool = False) -> str:
    """holds, fails or inconclusive: the interval against the threshold (inconclusive when it straddles).

    A single run decides only where the study is exact (deterministic: every seed gives the same result);
    otherwise one run is inconclusive. For `within`, threshold is (low, high).
    """
    if interval.method == "one run" and not exact:
        return INCONCLUSIVE
    low, high = interval.low, interval.high
    if op == "within":
        lower, upper = threshold
        if lower <= low and high <= upper:
            return HOLDS
        return FAILS if high < lower or low > upper else INCONCLUSIVE
    rules = {
        ">=": (low >= threshold, high < threshold),
        ">": (low > threshold, high <= threshold),
        "<=": (high <= threshold, low > threshold),
        "<": (high < threshold, low >= threshold),
    }
    if op not in rules:
        raise ValueError(f"op {op!r}; allowed: {', '.join(OPERATORS)}")
    holds, fails = rules[op]
    return HOLDS if holds else FAILS if fails else INCONCLUSIVE


def combine(verdicts) -> str:
    """One verdict from several (one per group): fails if any fails, holds if all hold, else inconclusive."""
    verdicts = list(verdicts)
    if FAILS in verdicts:
        return FAILS
    return HOLDS if verdicts and all(v == HOLDS for v in verdicts) else INCONCLUSIVE
