"""Mean, standard deviation and Student-t 95% confidence intervals over episodes."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import pandas as pd
from numpy.typing import ArrayLike
from scipy import stats


@dataclass(frozen=True)
class Summary:
    """Statistics of one metric over n episodes."""

    n: int
    mean: float
    std: float  # sample standard deviation (ddof = 1); NaN when n = 1
    ci_low: float  # mean -/+ t_{0.975, n-1} std / sqrt(n); NaN when n = 1
    ci_high: float


def summarize(values: ArrayLike, confidence: float = 0.95) -> Summary:
    """:class:`Summary` of a 1-D sample (NaNs are an error: every episode has every metric)."""
    x = np.asarray(values, dtype=np.float64).ravel()
    if x.size == 0:
        raise ValueError("cannot summarize an empty sample")
    if not np.isfinite(x).all():
        raise ValueError("sample contains non-finite values")
    n, mean = x.size, float(x.mean())
    if n == 1:
        return Summary(1, mean, math.nan, math.nan, math.nan)
    std = float(x.std(ddof=1))
    half = float(stats.t.ppf(0.5 + confidence / 2.0, n - 1)) * std / math.sqrt(n)
    return Summary(n, mean, std, mean - half, mean + half)


def summary_table(episodes: pd.DataFrame, metrics: Sequence[str],
                  by: str = "controller") -> pd.DataFrame:
    """Long table with one row per (``by`` value, metric): n, mean, std, ci95_low, ci95_high.

    Groups keep their order of first appearance in ``episodes``.
    """
    rows = []
    for key, group in episodes.groupby(by, sort=False):
        for m in metrics:
            s = summarize(group[m].to_numpy())
            rows.append({by: key, "metric": m, "n": s.n, "mean": s.mean, "std": s.std,
                         "ci95_low": s.ci_low, "ci95_high": s.ci_high})
    return pd.DataFrame(rows)
