"""Table 2 (ours next to the paper's published values), the complementary metrics, and the
training budgets; each as a long CSV-ready frame and as a display frame of strings."""

from __future__ import annotations

import json
import math
from typing import Any

import pandas as pd

from mcec.report import style
from mcec.report.data import Group, train_dir
from mcec.report.stats import compare, describe, units

TABLE2_METRICS = (
    ("episode_reward", "Cumulative reward", 1.0),
    ("avg_residual_energy_j", "Avg residual energy (J)", 1.0),
    ("throughput_kbps", "Throughput (kbps)", 1.0),
    ("survival_rate", "Survival rate (%)", 100.0),
)
"""(episode metric, column label, display scale), in the paper's column order."""

EXTRA_METRICS = (
    ("dead_nodes", "Dead nodes", 1.0),
    ("min_residual_energy_j", "Min energy (J)", 1.0),
    ("final_avg_residual_energy_j", "Final avg energy (J)", 1.0),
    ("collisions", "Collisions", 1.0),
    ("jain_fairness", "Fairness (Jain)", 1.0),
    ("energy_delivered_j", "Energy delivered (kJ)", 1e-3),
    ("uav_energy_spent_j", "UAV energy spent (kJ)", 1e-3),
    ("charging_efficiency", "Charging efficiency", 1.0),
    ("stranded_uavs", "Stranded UAVs", 1.0),
    ("depot_energy_j", "Depot energy (kJ)", 1e-3),
    ("network_lifetime_s", "Lifetime to first death (s)", 1.0),
    ("charging_slot_fraction", "Slots with charging", 1.0),
    ("needy_distance_m", "Distance to nearest needy node (m)", 1.0),
)

PAPER_TABLE2: dict[str, dict[str, tuple[float, float]]] = {
    "maddpg": {"episode_reward": (90, 7.021), "avg_residual_energy_j": (3875, 575.342),
               "throughput_kbps": (732, 12.846), "survival_rate": (87.5, 1.849)},
    "iddpg": {"episode_reward": (-39, 70.531), "avg_residual_energy_j": (3750, 600.092),
              "throughput_kbps": (652, 12.506), "survival_rate": (79.5, 1.543)},
    "partition-greedy": {"episode_reward": (88, 9.223), "avg_residual_energy_j": (1300, 1000.245),
                         "throughput_kbps": (530, 10.443), "survival_rate": (69, 1.007)},
    "two-layer": {"episode_reward": (77, 15.662), "avg_residual_energy_j": (1400, 1000.553),
                  "throughput_kbps": (495, 10.247), "survival_rate": (64.5, 1.763)},
    "kmeans": {"episode_reward": (-114, 136.457), "avg_residual_energy_j": (1350, 1150.432),
               "throughput_kbps": (460, 10.398), "survival_rate": (61, 1.946)},
}
"""The paper's Table 2: (mean, ±) per method and metric, as printed (survival in %)."""

UNITS_NOTE = (
    "Units differ from the paper's. Its 'average remaining energy' (1300-3875 J) exceeds the "
    "800 J capacitor of its own Table 1, so it cannot be a per-node average in joules, and its "
    "throughput values (460-732, no unit given) do not match the ~75 kbps of its Fig. 5. Ours: "
    "average residual energy is the time average over the episode of the mean node energy in J "
    "(eq. 2, at most 800 J); throughput is nodes.data_rate_kbps (2 kbps) per living node, "
    "time-averaged (at most 2N kbps); cumulative reward is the sum over the episode's slots of "
    "the team reward of eq. 14, whose scale depends on T and on penalties the paper does not "
    "state. Compare orderings and survival rates, not the energy and throughput numbers.")


def num(v: float) -> str:
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "-"
    return f"{v:.4g}" if abs(v) < 1e5 else f"{v:.3e}"


def stats_frame(group: Group, metrics: tuple[tuple[str, str, float], ...]) -> pd.DataFrame:
    """Long frame: method, kind, metric, n, unit_of, mean, std, ci95_low, ci95_high (raw
    units, survival as a fraction)."""
    ep = group.episodes
    if ep.empty:
        return pd.DataFrame()
    keys = [k for k, _, _ in metrics if k in ep]
    return describe(units(ep, keys), keys)


_METRIC_ROWS = {row[0]: row for row in (*TABLE2_METRICS, *EXTRA_METRICS)}
COMPARE_METRICS = tuple(_METRIC_ROWS[k] for k in (
    "avg_residual_energy_j", "survival_rate", "min_residual_energy_j", "throughput_kbps",
    "episode_reward"))
"""Metrics of the pairwise comparison of learned methods (Table 2's and the complementary
metrics' rows), the issue's two first."""

COMPARE_NOTE = ("Each pair of learned methods, over their training seeds (each run first "
                "averaged over its held-out episodes). Difference: mean of the first minus mean "
                "of the second, with Welch's 95% interval. p: two-sided, Welch's t test and a "
                "permutation test of the difference of means over every split of the seeds "
                "(9,999 drawn ones beyond 100,000 splits). Heuristics are not in it: their "
                "spread is over episodes, not training seeds; the paired table above compares "
                "learned methods with them.")


def compare_note(pairs: pd.DataFrame) -> str:
    """:data:`COMPARE_NOTE` with the smallest p the permutation test can give at the seed
    counts of ``pairs`` (2 / C(n_a + n_b, n_a): the two most extreme splits)."""
    from mcec.report.stats import EXACT_PERMUTATIONS

    sizes = sorted({(int(a), int(b)) for a, b in zip(pairs["n_a"], pairs["n_b"], strict=True)})
    floors = []
    for a, b in sizes:
        if a < 2 or b < 2:  # the test is not run (p is empty)
            continue
        splits = math.comb(a + b, a)
        floor = 2 / splits if splits <= EXACT_PERMUTATIONS else 2 / (9_999 + 1)
        floors.append(f"with {a} + {b} seeds p cannot go below {min(1.0, floor):.2g}")
    return COMPARE_NOTE + (f" Here, {'; '.join(floors)}." if floors else "")


def comparison_frame(group: Group,
                     metrics: tuple[tuple[str, str, float], ...] = COMPARE_METRICS
                     ) -> pd.DataFrame:
    """Long frame of :func:`mcec.report.stats.compare` for the group's learned methods, in
    the report's method order (raw units, survival as a fraction)."""
    ep = group.episodes
    if ep.empty:
        return pd.DataFrame()
    keys = [k for k, _, _ in metrics if k in ep]
    learned = ep[ep["kind"] == "learned"]["method"].unique()
    return compare(units(ep, keys), keys, style.ordered(learned))


def _p(v: float) -> str:
    return "-" if math.isnan(v) else f"{v:.3g}"


def _metric_info(metrics: tuple[tuple[str, str, float], ...], key: str) -> tuple[str, float]:
    """(column label, display scale) of a metric key (the key itself and 1 if not listed)."""
    return next(((lab, scale) for k, lab, scale in metrics if k == key), (key, 1.0))


def _interval(low: float, high: float, scale: float) -> str:
    return "-" if math.isnan(low) else f"[{num(low * scale)}, {num(high * scale)}]"


def comparison_display(long: pd.DataFrame,
                       metrics: tuple[tuple[str, str, float], ...] = COMPARE_METRICS,
                       labels: dict[str, str] | None = None) -> pd.DataFrame:
    """One row per pair and metric, as strings."""
    if long.empty:
        return pd.DataFrame()
    rows = []
    for r in long.itertuples():
        lab, scale = _metric_info(metrics, str(r.metric))
        ci = _interval(r.ci95_low, r.ci95_high, scale)
        rows.append({"Pair": f"{style.label(str(r.method_a), labels)} - "
                             f"{style.label(str(r.method_b), labels)}",
                     "Metric": lab, "Seeds": f"{r.n_a} + {r.n_b}",
                     "Difference": num(r.diff * scale), "95% CI": ci,
                     "Welch t (df)": "-" if math.isnan(r.t) else f"{r.t:.2f} ({r.df:.1f})",
                     "p (Welch)": _p(r.p_welch), "p (permutation)": _p(r.p_permutation)})
    return pd.DataFrame(rows)


def table2_frame(group: Group) -> pd.DataFrame:
    """Long Table 2: ours (scaled for display) with the paper's value beside each row."""
    st = stats_frame(group, TABLE2_METRICS)
    if st.empty:
        return st
    scale = {k: s for k, _, s in TABLE2_METRICS}
    for c in ("mean", "std", "ci95_low", "ci95_high"):
        st[c] = st[c] * st["metric"].map(scale)
    labels = group.labels
    paper = {m: PAPER_TABLE2.get(m, {}) if is_paper_method(m, labels) else {}
             for m in st["method"].unique()}
    st["paper_mean"] = [paper[m].get(k, (math.nan, math.nan))[0]
                        for m, k in zip(st["method"], st["metric"], strict=True)]
    st["paper_std"] = [paper[m].get(k, (math.nan, math.nan))[1]
                       for m, k in zip(st["method"], st["metric"], strict=True)]
    return st


def is_paper_method(method: str, labels: dict[str, str]) -> bool:
    """Whether ``method`` is what the paper ran, so its Table 2 value may sit beside ours: a
    learned method whose configuration carries the paper's name, or an untuned heuristic."""
    from mcec.experiments.names import HEURISTIC_NAMES, PAPER_NAMES

    if method in PAPER_NAMES:
        return labels.get(method, PAPER_NAMES[method]) == PAPER_NAMES[method]
    return method in PAPER_TABLE2 and labels.get(method, HEURISTIC_NAMES.get(method)) == \
        HEURISTIC_NAMES.get(method)


ROUNDING = 1e-9
"""A spread below this fraction of the mean (or below 1e-12 for a mean near 0) is float
rounding (the same policy's runs summed in another order differ in the last bits), shown as 0."""


def _cell(mean: float, std: float) -> str:
    if math.isnan(std):
        return num(mean)
    rounding = max(ROUNDING * abs(mean), 1e-12)
    return f"{num(mean)} ± {'0' if std <= rounding else num(std)}"


def display(long: pd.DataFrame, metrics: tuple[tuple[str, str, float], ...],
            paper: bool, labels: dict[str, str] | None = None) -> pd.DataFrame:
    """One row per method: n, then 'mean ± std' per metric (and the paper's value)."""
    if long.empty:
        return pd.DataFrame()
    rows = []
    for m in style.ordered(long["method"].unique()):
        g = long[long["method"] == m].set_index("metric")
        first = g.iloc[0]
        row = {"Method": style.label(m, labels), "n": f"{int(first['n'])} {first['unit_of']}"}
        for key, lab, scale in metrics:
            if key not in g.index:
                continue
            r = g.loc[key]
            s = 1.0 if paper else scale  # table2_frame is already scaled
            row[lab] = _cell(float(r["mean"]) * s, float(r["std"]) * s)
            if paper:
                pm, ps = float(r["paper_mean"]), float(r["paper_std"])
                row[f"{lab}, paper"] = "-" if math.isnan(pm) else f"{num(pm)} ± {num(ps)}"
        rows.append(row)
    return pd.DataFrame(rows)


def training_frame(group: Group) -> pd.DataFrame:
    """One row per learned run: its budget and cost (``train/summary.json``)."""
    rows = []
    for _, r in group.learned_runs().sort_values(["method", "seed"]).iterrows():
        p = train_dir(r) / "summary.json"
        s = json.loads(p.read_text()) if p.is_file() else {}
        rows.append({"Method": style.label(str(r["method"]), group.labels),
                     "seed": int(r["seed"]),
                     "episodes": s.get("episodes"), "env steps": s.get("env_steps"),
                     "updates": s.get("updates"), "train wall (s)": s.get("wall_s"),
                     "env steps/s": s.get("env_steps_per_s")})
    return pd.DataFrame(rows)


PAIRED_NOTE = ("Each learned method against a heuristic on the same held-out episodes (node map, "
               "evaluation seed, episode): per training seed, the run's mean minus the "
               "heuristic's mean over those episodes, then the mean over training seeds with its "
               "95% t-interval (n - 1 df) and a one-sample t test of zero. The heuristic is the "
               "best one on that metric among the tuned heuristics (mcec tune, on training seeds "
               "and layouts) and, in a second row, among the untuned ones (their names give "
               "any parameter set by hand); on the hypothesis's metric also the baseline it "
               "names, if any.")


def best_heuristics(group: Group, metric: str) -> list[str]:
    """The best tuned heuristic on ``metric`` (if any were run) and the best paper-default one
    (floors excluded), by their mean over the group's episodes."""
    from mcec.evaluation.tuning import MINIMIZED, TUNED_SUFFIX
    from mcec.policies.heuristics import FLOORS

    ep = group.episodes
    h = ep[(ep["kind"] != "learned") & ~ep["method"].isin(FLOORS)]
    if h.empty or metric not in h:
        return []
    means = h.groupby("method")[metric].mean()
    out = []
    for tuned in (True, False):
        sub = means[means.index.str.endswith(TUNED_SUFFIX) == tuned]
        if len(sub):
            out.append(str(sub.idxmin() if metric in MINIMIZED else sub.idxmax()))
    return out


def _hypothesis(group: Group) -> dict[str, Any]:
    return ((group.manifest or {}).get("spec") or {}).get("hypothesis") or {}


def paired_metrics(group: Group) -> tuple[tuple[str, str, float], ...]:
    """:data:`COMPARE_METRICS`, and the hypothesis's metric where it is not one of them."""
    key = _hypothesis(group).get("metric")
    known = {k for k, _, _ in COMPARE_METRICS}
    if key in _METRIC_ROWS and key not in known:
        return (_METRIC_ROWS[key], *COMPARE_METRICS)
    return COMPARE_METRICS


def paired_frame(group: Group,
                 metrics: tuple[tuple[str, str, float], ...] = COMPARE_METRICS) -> pd.DataFrame:
    """Long frame of :func:`mcec.report.stats.paired`: every learned method against
    :func:`best_heuristics` per metric (raw units, survival as a fraction), and against the
    hypothesis's baseline on its metric."""
    from mcec.report.stats import paired

    ep = group.episodes
    if ep.empty:
        return pd.DataFrame()
    learned = style.ordered(ep[ep["kind"] == "learned"]["method"].unique())
    hyp = _hypothesis(group)
    extra = str(hyp.get("baseline") or "")

    def against(key: str) -> list[str]:
        best = best_heuristics(group, key)
        named = key == hyp.get("metric") and extra in set(ep["method"])
        return [*best, extra] if named and extra not in best else best

    frames = [paired(ep, [key], m, h) for key, _, _ in metrics if key in ep
              for m in learned for h in against(key) if h != m]
    frames = [f for f in frames if not f.empty]
    return pd.concat(frames, ignore_index=True) if frames else pd.DataFrame()


def paired_display(long: pd.DataFrame, labels: dict[str, str] | None = None,
                   metrics: tuple[tuple[str, str, float], ...] = COMPARE_METRICS
                   ) -> pd.DataFrame:
    """One row per (learned, heuristic, metric), as strings, with the verdict in words."""
    from mcec.evaluation.tuning import MINIMIZED
    from mcec.report.stats import verdict

    if long.empty:
        return pd.DataFrame()
    rows = []
    for r in long.itertuples():
        lab, scale = _metric_info(metrics, str(r.metric))
        unit = lab[lab.rfind("(") + 1:-1] if lab.endswith(")") else ""
        unit = "points" if unit == "%" else unit  # a difference of rates
        other = style.label(str(r.heuristic), labels)
        rows.append({"Learned": style.label(str(r.learned), labels), "Against": other,
                     "Metric": lab, "Seeds x episodes": f"{r.n_seeds} x {r.n_episodes}",
                     "Paired difference": num(r.diff * scale),
                     "95% CI": _interval(r.ci95_low, r.ci95_high, scale),
                     "p": _p(r.p),
                     "In words": verdict(r.diff * scale, r.ci95_low * scale, r.ci95_high * scale,
                                         unit, other, str(r.metric) not in MINIMIZED)})
    return pd.DataFrame(rows)
