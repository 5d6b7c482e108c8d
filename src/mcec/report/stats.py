"""Error bars with an honest unit of variation.

A learned method's result varies with its *training seed*: each run is first averaged over its
held-out episodes, and the spread is over runs (training seeds). A heuristic has no training
seed: its spread is over the held-out episodes themselves. Both are summarized the same way:
mean, sample standard deviation (ddof = 1) and a 95% interval of the mean: Student-t for the
reward, and for a bounded metric one inside its bounds (:mod:`mcec.evaluation.stats`).
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Sequence

import numpy as np
import pandas as pd
from scipy import stats as st

from mcec.evaluation.stats import SUPPORT, summarize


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
            s = summarize(x, support=SUPPORT.get(v))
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


EXACT_PERMUTATIONS = 100_000
"""Up to this many distinct splits the permutation test enumerates them all (6 + 6 units:
924); beyond, it draws 9,999 with a fixed seed, so the report is the same on every build."""


def compare(unit_frame: pd.DataFrame, values: Sequence[str],
            methods: Sequence[str] | None = None) -> pd.DataFrame:
    """Every pair of learned methods, per metric: the difference of their means over training
    seeds, its Welch 95% interval, Welch's t test and a permutation test (exact up to
    :data:`EXACT_PERMUTATIONS` splits).

    Only learned methods are paired, since both sides then vary over the same unit (training
    seeds); a heuristic's spread is over episodes, a different population.

    Args:
        unit_frame: rows of :func:`units`.
        values: metric columns.
        methods: learned methods in pair order (default: order of appearance); pair (a, b)
            has a before b and ``diff = mean_a - mean_b``.

    Returns:
        Long frame: method_a, method_b, metric, n_a, n_b, mean_a, mean_b, diff, ci95_low,
        ci95_high, t, df, p_welch, p_permutation (two-sided). t, df, the interval and p_welch
        are NaN when a side has fewer than 2 seeds or neither side has any spread;
        p_permutation is NaN with fewer than 2 seeds on a side.
    """
    learned = unit_frame[unit_frame["kind"] == "learned"]
    order = list(methods) if methods is not None else list(dict.fromkeys(learned["method"]))
    samples = {m: learned[learned["method"] == m] for m in order}
    rows = []
    for i, a in enumerate(order):
        for b in order[i + 1:]:
            for v in values:
                xa = _finite(samples[a][v])
                xb = _finite(samples[b][v])
                if xa.size == 0 or xb.size == 0:
                    continue
                rows.append({"method_a": a, "method_b": b, "metric": v,
                             **_two_sample(xa, xb)})
    return pd.DataFrame(rows)


def _finite(s: pd.Series) -> np.ndarray:
    x = s.to_numpy(dtype=np.float64)
    return x[np.isfinite(x)]


def _constant(x: np.ndarray) -> bool:
    """No spread beyond rounding (a survival rate of 1.0 on every seed, a throughput that
    differs in the 15th digit): Welch's t is then undefined, not large."""
    return bool(np.ptp(x) <= 1e-9 * max(1.0, float(np.abs(x).max())))


def _two_sample(xa: np.ndarray, xb: np.ndarray) -> dict[str, float]:
    """Welch's t test (``scipy.stats.ttest_ind(equal_var=False)``, df by Welch-Satterthwaite)
    and a permutation test of the difference of means, both two-sided."""
    diff = float(xa.mean() - xb.mean())
    out = {"n_a": xa.size, "n_b": xb.size, "mean_a": float(xa.mean()),
           "mean_b": float(xb.mean()), "diff": diff, "ci95_low": np.nan, "ci95_high": np.nan,
           "t": np.nan, "df": np.nan, "p_welch": np.nan, "p_permutation": np.nan}
    if xa.size < 2 or xb.size < 2:
        return out
    if not (_constant(xa) and _constant(xb)):
        with warnings.catch_warnings():
            # a side with no spread (the untrained prior is deterministic) is exact, not lost
            warnings.filterwarnings("ignore", "Precision loss", RuntimeWarning)
            welch = st.ttest_ind(xa, xb, equal_var=False)
        ci = welch.confidence_interval(0.95)
        out.update(t=float(welch.statistic), df=float(welch.df), p_welch=float(welch.pvalue),
                   ci95_low=float(ci.low), ci95_high=float(ci.high))
    exact = math.comb(xa.size + xb.size, xa.size) <= EXACT_PERMUTATIONS
    res = st.permutation_test(
        (xa, xb), lambda x, y, axis: np.mean(x, axis=axis) - np.mean(y, axis=axis),
        permutation_type="independent", alternative="two-sided", vectorized=True,
        n_resamples=np.inf if exact else 9_999, rng=np.random.default_rng(0))
    out["p_permutation"] = float(res.pvalue)
    return out


EPISODE_KEY = ("layout", "eval_seed", "episode")
"""What identifies a held-out episode across methods: the node map, the evaluation seed and the
episode within it (every method plays the same ones)."""


def paired(episodes: pd.DataFrame, values: Sequence[str], learned: str, heuristic: str
           ) -> pd.DataFrame:
    """A learned method against a heuristic on the same held-out episodes, per metric.

    For each training seed s: d_s = (the learned run's mean over the episodes both played) -
    (the heuristic's mean over those same episodes); then the mean of d over training seeds, its
    95% Student-t interval (n - 1 df) and the two-sided one-sample t test of mean d = 0. The unit
    of variation is the training seed, as for the learned method alone; pairing removes the
    episodes' variation that both sides share.

    Args:
        episodes: rows of :func:`mcec.experiments.load_frames` (``episodes.csv``).

    Returns:
        Long frame: learned, heuristic, metric, n_seeds, n_episodes (shared per seed, the
        smallest), diff, ci95_low, ci95_high, t, df, p. Interval, t and p are NaN with fewer than
        2 seeds or when every d_s is the same.
    """
    key = [k for k in EPISODE_KEY if k in episodes]
    h = episodes[episodes["method"] == heuristic]
    lr = episodes[episodes["method"] == learned]
    rows = []
    for v in values:
        diffs, shared = [], []
        hv = h.groupby(key)[v].mean()
        for _, run in lr.groupby("run_id", sort=False):
            lv = run.groupby(key)[v].mean()
            common = lv.index.intersection(hv.index)
            if len(common) == 0:
                continue
            diffs.append(float(lv.loc[common].mean() - hv.loc[common].mean()))
            shared.append(len(common))
        if not diffs:
            continue
        d = np.asarray(diffs)
        out = {"learned": learned, "heuristic": heuristic, "metric": v, "n_seeds": d.size,
               "n_episodes": min(shared), "diff": float(d.mean()), "ci95_low": np.nan,
               "ci95_high": np.nan, "t": np.nan, "df": np.nan, "p": np.nan}
        if d.size >= 2 and not _constant(d):
            res = st.ttest_1samp(d, 0.0)
            ci = res.confidence_interval(0.95)
            out.update(t=float(res.statistic), df=float(res.df), p=float(res.pvalue),
                       ci95_low=float(ci.low), ci95_high=float(ci.high))
        rows.append(out)
    return pd.DataFrame(rows)


def verdict(diff: float, low: float, high: float, unit: str, other: str,
            higher_is_better: bool = True) -> str:
    """'better than OTHER by X UNIT, 95% CI [a, b]', 'worse than ...', 'not measurably
    different from OTHER (...)' when the interval holds 0, or the difference alone when there
    is no interval (one training seed, or the same difference on every seed)."""
    u = f" {unit}" if unit else ""
    if math.isnan(low):
        return f"{diff:+.4g}{u} against {other}; no interval (one seed, or no spread)"
    ci = f"95% CI [{low:.4g}, {high:.4g}]"
    if low <= 0.0 <= high:
        return f"not measurably different from {other} ({diff:+.4g}{u}, {ci})"
    better = (diff > 0) == higher_is_better
    return f"{'better' if better else 'worse'} than {other} by {abs(diff):.4g}{u}, {ci}"
