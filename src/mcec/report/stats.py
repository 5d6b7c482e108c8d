"""Error bars with an honest unit of variation.

A learned method's result varies with its *training seed*: each run is first averaged over its
held-out episodes, and the spread is over runs (training seeds). A heuristic has no training
seed: its spread is over the held-out episodes themselves. Both are summarized the same way:
mean, sample standard deviation (ddof = 1) and the 95% Student-t interval of the mean.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pandas as pd

from mcec.evaluation.stats import summarize


def units(frame: pd.DataFrame, values: Sequence[str], keys: Sequence[str] = ()) -> pd.DataFrame:
    """Collapse rows to units: learned rows are averaged per (run_id, *keys); heuristic rows are
    kept. Output columns: method, kind, unit (run id or run id/eval seed/episode), *keys, values.

    Args:
        frame: rows of :func:`mcec.experiments.load_frames` (episodes or timeseries).
        keys: extra grouping columns kept apart (``slot`` for a time series, grid keys).
    """
    cols = list(values)
    learned = frame[frame["kind"] == "learned"]
    heur = frame[frame["kind"] != "learned"]
    parts = []
    if len(learned):
        g = learned.groupby(["method", "kind", "run_id", *keys], sort=False, dropna=False)
        lp = g[cols].mean().reset_index().rename(columns={"run_id": "unit"})
        parts.append(lp)
    if len(heur):
        hp = heur[["method", "kind", *keys, *cols]].copy()
        hp.insert(2, "unit", (heur["run_id"].astype(str) + "/" + heur["eval_seed"].astype(str)
                              + "/" + heur["episode"].astype(str)).to_numpy())
        parts.append(hp)
    return pd.concat(parts, ignore_index=True) if parts else pd.DataFrame()


def describe(unit_frame: pd.DataFrame, values: Sequence[str],
             keys: Sequence[str] = ()) -> pd.DataFrame:
    """Long table: method, kind, *keys, metric, n, unit_of (training seeds / episodes), mean,
    std, ci95_low, ci95_high."""
    rows = []
    for gkey, g in unit_frame.groupby(["method", "kind", *keys], sort=False, dropna=False):
        gk = gkey if isinstance(gkey, tuple) else (gkey,)
        base = dict(zip(["method", "kind", *keys], gk, strict=True))
        for v in values:
            x = g[v].to_numpy(dtype=np.float64)
            x = x[np.isfinite(x)]
            if x.size == 0:
                continue
            s = summarize(x)
            rows.append({**base, "metric": v, "n": s.n,
                         "unit_of": "training seeds" if base["kind"] == "learned" else "episodes",
                         "mean": s.mean, "std": s.std, "ci95_low": s.ci_low,
                         "ci95_high": s.ci_high})
    return pd.DataFrame(rows)


def band(unit_frame: pd.DataFrame, value: str, x: str) -> pd.DataFrame:
    """Per method and ``x``: mean and std of ``value`` over units (NaN std for a single unit);
    columns method, kind, x, mean, std, n."""
    g = unit_frame.groupby(["method", "kind", x], sort=False)[value]
    out = g.agg(mean="mean", std=lambda s: s.std(ddof=1), n="count").reset_index()
    return out.sort_values(["method", x], ignore_index=True)
