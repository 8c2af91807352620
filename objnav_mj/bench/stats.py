"""Confidence intervals for SR and SPL, so a reader of a comparison sees whether a gap is real.

SR is a binomial proportion: Wilson score interval (scipy's `binomtest`). SPL is a bounded mean
of a skewed per-episode score: percentile bootstrap with a fixed seed (scipy's `bootstrap`), so
the same records always give the same interval. Two runs on the same episodes are compared
by the per-episode differences (a paired bootstrap): episode difficulty, which dominates the
spread of either run alone, cancels out. `minimum_detectable_difference` says how small a
paired difference that many episodes could show at all (80% power, the normal approximation
of a two-sided paired test).
"""

from __future__ import annotations

import numpy as np
from scipy import stats

BOOTSTRAP_SEED = 0
BOOTSTRAP_RESAMPLES = 2000


def wilson_interval(successes: int, n: int, confidence: float = 0.95) -> tuple[float, float]:
    """Wilson score interval of a success proportion; (nan, nan) for n = 0."""
    if n <= 0:
        return (float("nan"), float("nan"))
    ci = stats.binomtest(int(successes), int(n)).proportion_ci(
        confidence_level=confidence, method="wilson"
    )
    return (float(ci.low), float(ci.high))


def bootstrap_mean_interval(
    values: np.ndarray | list[float],
    confidence: float = 0.95,
    seed: int = BOOTSTRAP_SEED,
    n_resamples: int = BOOTSTRAP_RESAMPLES,
) -> tuple[float, float]:
    """Percentile-bootstrap interval of the mean with a fixed seed (deterministic)."""
    x = np.asarray(values, dtype=float)
    if x.size == 0:
        return (float("nan"), float("nan"))
    if x.size == 1 or np.all(x == x[0]):
        return (float(x[0]), float(x[0]))
    res = stats.bootstrap(
        (x,),
        np.mean,
        confidence_level=confidence,
        n_resamples=n_resamples,
        method="percentile",
        rng=np.random.default_rng(seed),
    )
    return (float(res.confidence_interval.low), float(res.confidence_interval.high))


def paired_difference(
    a: np.ndarray | list[float],
    b: np.ndarray | list[float],
    confidence: float = 0.95,
    seed: int = BOOTSTRAP_SEED,
    n_resamples: int = BOOTSTRAP_RESAMPLES,
) -> tuple[float, float, float]:
    """(mean of a - b, interval low, interval high) over paired episodes: a percentile
    bootstrap that resamples episodes, keeping each episode's two scores together."""
    x, y = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    if x.shape != y.shape:
        raise ValueError(f"paired samples differ in size: {x.shape} vs {y.shape}")
    if x.size == 0:
        return (float("nan"), float("nan"), float("nan"))
    d = x - y
    lo, hi = bootstrap_mean_interval(d, confidence, seed, n_resamples)
    return (float(d.mean()), lo, hi)


def minimum_detectable_difference(
    a: np.ndarray | list[float],
    b: np.ndarray | list[float],
    alpha: float = 0.05,
    power: float = 0.8,
) -> float:
    """Smallest true mean difference a two-sided paired test at level `alpha` detects with
    probability `power` on these episodes: (z_{1-alpha/2} + z_{power}) * sd(a - b) / sqrt(n),
    with the spread of the observed differences; nan for fewer than two episodes."""
    d = np.asarray(a, dtype=float) - np.asarray(b, dtype=float)
    if d.size < 2:
        return float("nan")
    z = stats.norm.ppf(1.0 - alpha / 2.0) + stats.norm.ppf(power)
    return float(z * d.std(ddof=1) / np.sqrt(d.size))
