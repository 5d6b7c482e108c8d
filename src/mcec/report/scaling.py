"""Scaling figures for sweeps with a grid: survival rate and average residual energy against
each grid key, per method (the scalability study the paper's section 5.1 defers)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from mcec.experiments.results import load_frames
from mcec.report import style
from mcec.report.figures import FigureFile, new_figure, save
from mcec.report.stats import describe, units

AXIS_LABELS = {
    "scenario.num_nodes": "number of sensor nodes N",
    "scenario.num_uavs": "number of UAVs M",
    "uav.max_speed_mps": "UAV speed V_max (m/s)",
    "charging.radius_m": "charging radius (m)",
    "charging.effective_power_w": "effective charging power (W)",
}
PANELS = (("survival_rate", "survival rate at the end (%)", 100.0),
          ("avg_residual_energy_j", "average residual energy (J)", 1.0))


def scaling_stats(index: pd.DataFrame, axis: str) -> pd.DataFrame:
    """Long frame per (method, axis value, metric): n, mean, std, CI (raw units)."""
    ep = load_frames(index, "episodes.csv")
    if ep.empty or axis not in index:
        return pd.DataFrame()
    members = index[index["status"] == "done"][["run_id", axis]]
    ep = ep.merge(members, on="run_id")  # a run shared by several values counts at each
    keys = [k for k, _, _ in PANELS]
    return describe(units(ep, keys, keys=[axis]), keys, keys=[axis])


def _x(values: pd.Series) -> tuple[np.ndarray, list[str] | None]:
    num = pd.to_numeric(values, errors="coerce")
    if num.notna().all():
        return num.to_numpy(dtype=float), None
    cats = list(dict.fromkeys(values.astype(str)))
    return np.array([cats.index(v) for v in values.astype(str)], dtype=float), cats


def scaling_figure(manifest: dict[str, Any], index: pd.DataFrame, axis: str, out_dir: Path,
                   ) -> tuple[FigureFile | None, pd.DataFrame]:
    """Two panels (survival, residual energy) against ``axis``; error bars ±1 std over units
    (training seeds or episodes), other grid keys averaged over."""
    name = str(manifest["_key"])
    st = scaling_stats(index[index["sweep"] == name], axis)
    if st.empty:
        return None, st
    fig, axes = new_figure(2, width=5.4, height=3.8)
    for ax, (metric, ylabel, scale) in zip(axes, PANELS, strict=True):
        sub = st[st["metric"] == metric]
        for m in style.ordered(sub["method"].unique()):
            s = sub[sub["method"] == m].copy()
            x, cats = _x(s[axis])
            order = np.argsort(x)
            learned = bool((s["kind"] == "learned").any())
            ax.errorbar(x[order], s["mean"].to_numpy()[order] * scale,
                        yerr=np.nan_to_num(s["std"].to_numpy()[order] * scale),
                        fmt=style.linestyle(learned) + "o", color=style.colour(m), ms=4,
                        capsize=3, lw=1.2, label=style.label(m))
            if cats is not None:
                ax.set_xticks(range(len(cats)), cats)
        ax.set_xlabel(AXIS_LABELS.get(axis, axis))
        ax.set_ylabel(ylabel)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    others = [k for k in manifest.get("grid", []) if k != axis]
    fig.suptitle(f"{name}: against {axis}", fontsize=10)
    stem = f"scaling-{name.replace('/', '_')}-{axis.replace('.', '_')}"
    png, pdf = save(fig, out_dir, stem)
    caption = (f"Sweep {name}: survival rate and average residual energy against {axis}. "
               "Error bars ±1 std over training seeds (learned) or held-out episodes "
               "(heuristics)" + (f"; averaged over {others}." if others else "."))
    return FigureFile(stem, f"Scaling: {name} against {axis}", caption, png, pdf), st
