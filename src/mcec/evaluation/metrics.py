"""The comparison table: the paper's Table 2 columns, then the complementary metrics."""

from __future__ import annotations

import math
from dataclasses import dataclass

import pandas as pd


@dataclass(frozen=True)
class Metric:
    """An episode metric as reported: ``key`` of the episode summary, display label and scale."""

    key: str
    label: str
    scale: float = 1.0
    table2: bool = False  # one of the paper's Table 2 columns


REPORT_METRICS = (
    Metric("episode_reward", "Cumulative reward", table2=True),
    Metric("avg_residual_energy_j", "Avg residual energy (J)", table2=True),
    Metric("throughput_kbps", "Throughput (kbps)", table2=True),
    Metric("survival_rate", "Survival rate (%)", 100.0, table2=True),
    Metric("dead_nodes", "Dead nodes"),
    Metric("min_residual_energy_j", "Min energy (J)"),
    Metric("collisions", "Collisions"),
    Metric("jain_fairness", "Fairness (Jain)"),
    Metric("energy_delivered_j", "Energy delivered (kJ)", 1e-3),
    Metric("uav_energy_spent_j", "UAV energy spent (kJ)", 1e-3),
)
"""What ``mcec evaluate`` prints, in order. Time averages are over the slots of the episode
(eq. 2 for the residual energy); survival rate, dead nodes are at the episode's end."""


def _num(v: float) -> str:
    if math.isnan(v):
        return "-"
    return f"{v:.4g}" if abs(v) < 1e5 else f"{v:.3e}"


ROUNDING = 1e-9
"""A spread below this fraction of the mean (or below 1e-12) is float rounding, shown as 0: the
same controller's episodes summed in another order differ in the last bits."""


def cell(mean: float, std: float, lo: float, hi: float, scale: float = 1.0) -> str:
    """'mean ± std' over '[95% CI]', scaled for display."""
    if not math.isnan(std) and std <= max(ROUNDING * abs(mean), 1e-12):
        return f"{_num(mean * scale)} ± 0\n[{_num(mean * scale)}, {_num(mean * scale)}]"
    return (f"{_num(mean * scale)} ± {_num(std * scale)}\n"
            f"[{_num(lo * scale)}, {_num(hi * scale)}]")


def tables(summary: pd.DataFrame, title: str) -> list[object]:
    """Two rich tables (Table 2 metrics, then the others), one row per controller.

    Args:
        summary: :func:`mcec.evaluation.stats.summary_table` output.
    """
    from rich.table import Table

    n = int(summary["n"].min()) if len(summary) else 0
    out: list[object] = []
    for part, caption in ((True, "paper Table 2 metrics"), (False, "complementary metrics")):
        t = Table(title=f"{title}: {caption}",
                  caption=f"mean ± std over {n} episodes, [95% interval of the mean: Student-t "
                  "for the reward, percentile bootstrap for bounded metrics]")
        t.add_column("controller")
        metrics = [m for m in REPORT_METRICS if m.table2 == part]
        for m in metrics:
            t.add_column(m.label, justify="right")
        for name, group in summary.groupby("controller", sort=False):
            by = group.set_index("metric")
            row = [str(name)]
            for m in metrics:
                r = by.loc[m.key]
                row.append(cell(r["mean"], r["std"], r["ci95_low"], r["ci95_high"], m.scale))
            t.add_row(*row, end_section=True)
        out.append(t)
    return out
