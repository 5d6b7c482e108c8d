"""Mean, standard deviation and 95% confidence intervals of the mean.

Unbounded metrics (the reward) get the Student-t interval. A metric with a known support
(:data:`SUPPORT`: energies, counts and times are non-negative, rates and fractions lie in
[0, 1]) gets an interval that stays inside it: with at least :data:`BOOTSTRAP_MIN` values, the
percentile bootstrap of the mean (Efron and Tibshirani 1993; as Agarwal et al. 2021 recommend for
RL results), which lies between the sample's extremes; with fewer (a few training seeds, too few
to resample), the t-interval intersected with the support, which keeps its coverage since the
mean cannot lie outside it.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import pandas as pd
from numpy.typing import ArrayLike, NDArray
from scipy import stats


@dataclass(frozen=True)
class Summary:
    """Statistics of one metric over n episodes."""

    n: int
    mean: float
    std: float  # sample standard deviation (ddof = 1); NaN when n = 1
    ci_low: float  # mean -/+ t_{0.975, n-1} std / sqrt(n); NaN when n = 1
    ci_high: float


_NONNEG = (0.0, math.inf)
_UNIT = (0.0, 1.0)
SUPPORT: dict[str, tuple[float, float]] = {
    **{k: _NONNEG for k in (
        "avg_residual_energy_j", "min_residual_energy_j", "final_avg_residual_energy_j",
        "dead_nodes", "throughput_kbps", "collisions", "energy_delivered_j",
        "uav_energy_spent_j", "depleted_uavs", "stranded_uavs", "depot_energy_j",
        "safety_interventions", "safety_infeasible", "needy_distance_m", "network_lifetime_s",
        "length")},
    **{k: _UNIT for k in ("survival_rate", "charging_efficiency", "jain_fairness",
                          "charging_slot_fraction")},
}
"""Where each bounded episode metric lies; the reward has no bound."""
BOOTSTRAP_MIN = 10
"""Fewest values for the bootstrap interval; below it, the t-interval cut to the support."""
BOOTSTRAP_RESAMPLES = 4000


def summarize(values: ArrayLike, confidence: float = 0.95,
              support: tuple[float, float] | None = None) -> Summary:
    """:class:`Summary` of a 1-D sample (NaNs are an error: every episode has every metric).

    Args:
        support: the metric's range (:data:`SUPPORT`); None: the Student-t interval.
    """
    x = np.asarray(values, dtype=np.float64).ravel()
    if x.size == 0:
        raise ValueError("cannot summarize an empty sample")
    if not np.isfinite(x).all():
        raise ValueError("sample contains non-finite values")
    n, mean = x.size, float(x.mean())
    if n == 1:
        return Summary(1, mean, math.nan, math.nan, math.nan)
    std = float(x.std(ddof=1))
    if support is not None and std == 0.0:
        return Summary(n, mean, std, mean, mean)
    if support is not None and n >= BOOTSTRAP_MIN:
        lo, hi = bootstrap_interval(x, confidence)
        return Summary(n, mean, std, lo, hi)
    half = float(stats.t.ppf(0.5 + confidence / 2.0, n - 1)) * std / math.sqrt(n)
    lo, hi = mean - half, mean + half
    if support is not None:
        lo, hi = max(lo, support[0]), min(hi, support[1])
    return Summary(n, mean, std, lo, hi)


def bootstrap_interval(x: NDArray[np.float64], confidence: float = 0.95,
                       seed: int = 0) -> tuple[float, float]:
    """Percentile bootstrap interval of the mean of ``x`` (:data:`BOOTSTRAP_RESAMPLES`
    resamples from a fixed seed, so a table is the same each time it is built)."""
    res = stats.bootstrap((x,), np.mean, confidence_level=confidence, method="percentile",
                          n_resamples=BOOTSTRAP_RESAMPLES, vectorized=True,
                          random_state=np.random.default_rng(seed))
    ci = res.confidence_interval
    return float(ci.low), float(ci.high)


def summary_table(episodes: pd.DataFrame, metrics: Sequence[str],
                  by: str = "controller") -> pd.DataFrame:
    """Long table with one row per (``by`` value, metric): n, mean, std, ci95_low, ci95_high.

    Groups keep their order of first appearance in ``episodes``.
    """
    rows = []
    for key, group in episodes.groupby(by, sort=False):
        for m in metrics:
            s = summarize(group[m].to_numpy(), support=SUPPORT.get(m))
            rows.append({by: key, "metric": m, "n": s.n, "mean": s.mean, "std": s.std,
                         "ci95_low": s.ci_low, "ci95_high": s.ci_high})
    return pd.DataFrame(rows)
