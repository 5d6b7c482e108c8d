"""Scaling figures for sweeps with a grid: survival rate and average residual energy against
each grid key, per method (the scalability study the paper's section 5.1 defers)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from mcec.experiments.results import load_frames
from mcec.report import style
from mcec.report.data import Group, labels_of
from mcec.report.figures import FigureFile, new_figure, save
from mcec.report.stats import describe, units

AXIS_LABELS = {
    "scenario.num_nodes": "number of sensor nodes N",
    "scenario.num_uavs": "number of UAVs M",
    "uav.max_speed_mps": "UAV speed V_max (m/s)",
    "charging.radius_m": "charging radius (m)",
    "charging.effective_power_w": "effective charging power (W)",
    "safety.filter": "safety filter",
    "charging.channel": "air-to-ground channel",
    "charging.fading": "small-scale fading",
    "charging.harvester": "energy harvester",
    "charging.hover_jitter_m": "hover jitter (m)",
    "nodes.mobility": "node mobility",
    "reward.min_weight": "reward weight of the minimum energy",
}
PANELS = (("survival_rate", "survival rate at the end (%)", 100.0),
          ("avg_residual_energy_j", "average residual energy (J)", 1.0))
TABLE_EXTRA = ("min_residual_energy_j", "collisions", "safety_interventions")
"""Episode metrics the scaling tables add to the panels' two."""


def scaling_stats(index: pd.DataFrame, axis: str) -> pd.DataFrame:
    """Long frame per (method, axis value, metric): n, mean, std, CI (raw units)."""
    ep = load_frames(index, "episodes.csv")
    if ep.empty or axis not in index:
        return pd.DataFrame()
    members = index[index["status"] == "done"][["run_id", axis]]
    ep = ep.merge(members, on="run_id")  # a run shared by several values counts at each
    keys = [k for k, _, _ in PANELS] + [k for k in TABLE_EXTRA if k in ep]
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
                        capsize=3, lw=1.2, label=style.label(m, labels_of(index)))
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


def _label(v: Any) -> str:
    """A grid value as written in the sweep file (the index stores numbers as floats)."""
    if isinstance(v, float) and v.is_integer():
        return str(int(v))
    return str(v)


def tradeoff_figure(manifest: dict[str, Any], index: pd.DataFrame, out_dir: Path
                    ) -> tuple[FigureFile | None, pd.DataFrame]:
    """Average against minimum residual energy, one point per (method, grid point) of the
    sweep: the trade-off between the mean node and the worst-off node. Error bars ±1 std over
    units (training seeds or held-out episodes)."""
    name = str(manifest["_key"])
    axes_keys = [k for k in manifest.get("grid", []) if k != "preset"]
    sub = index[(index["sweep"] == name) & (index["status"] == "done")]
    ep = load_frames(sub, "episodes.csv")
    if ep.empty or not axes_keys:
        return None, pd.DataFrame()
    members = sub[["run_id", *axes_keys]].drop_duplicates("run_id")
    ep = ep.merge(members, on="run_id")
    ep["point"] = ep[axes_keys].apply(lambda col: col.map(_label)).agg(", ".join, axis=1)
    keys = ["avg_residual_energy_j", "min_residual_energy_j"]
    st = describe(units(ep, keys, keys=["point"]), keys, keys=["point"])
    wide = st.pivot_table(index=["method", "kind", "point"], columns="metric",
                          values=["mean", "std"]).reset_index()
    fig, (ax,) = new_figure(1, width=6.0, height=4.4)
    for m in style.ordered(wide["method"].unique()):
        w = wide[wide["method"] == m].sort_values(("mean", "avg_residual_energy_j"))
        learned = bool((w["kind"] == "learned").any())
        ax.errorbar(w[("mean", "avg_residual_energy_j")], w[("mean", "min_residual_energy_j")],
                    xerr=np.nan_to_num(w[("std", "avg_residual_energy_j")].to_numpy(float)),
                    yerr=np.nan_to_num(w[("std", "min_residual_energy_j")].to_numpy(float)),
                    fmt=style.linestyle(learned) + "o", color=style.colour(m), ms=4, capsize=2,
                    lw=1.0, label=style.label(m, labels_of(index)))
    ax.set_xlabel("average residual energy (J)")
    ax.set_ylabel("minimum residual energy (J)")
    ax.legend(fontsize=7)
    fig.suptitle(f"{name}: average against minimum residual energy", fontsize=10)
    stem = f"tradeoff-{name.replace('/', '_')}"
    png, pdf = save(fig, out_dir, stem)
    caption = (f"Sweep {name}: each point is one method at one grid point ({', '.join(axes_keys)})"
               "; points of a method are joined in order of their average energy. Error bars "
               "±1 std over training seeds (learned) or held-out episodes (heuristics).")
    return FigureFile(stem, f"Trade-off: {name}", caption, png, pdf), st


def point_groups(manifest: dict[str, Any], index: pd.DataFrame) -> list[tuple[str, Group]]:
    """One :class:`Group` per grid point of the sweep (its runs at that point, the sweep's
    manifest, so its hypothesis), labelled as "key = value, ...", in grid order."""
    name = str(manifest["_key"])
    keys = list(manifest.get("grid", []))
    sub = index[index["sweep"] == name]
    if sub.empty or not keys or any(k not in sub for k in keys):
        return []
    out = []
    for values, rows in sub.groupby(keys, sort=False, dropna=False):
        vals = values if isinstance(values, tuple) else (values,)
        point = ", ".join(f"{k} = {_label(v)}" for k, v in zip(keys, vals, strict=True))
        if (rows["status"] == "done").any():
            out.append((point, Group(f"{name} at {point}", rows, manifest).load()))
    return out


def grid_paired(manifest: dict[str, Any], index: pd.DataFrame) -> pd.DataFrame:
    """:func:`mcec.report.tables.paired_frame` at every grid point of the sweep, on the
    point's own episodes (a grid that changes the physics has heuristics per point), with a
    ``point`` column; empty where no point has a learned method."""
    from mcec.report.tables import paired_frame, paired_metrics

    frames = []
    for point, group in point_groups(manifest, index):
        if group.episodes.empty or not (group.episodes["kind"] == "learned").any():
            continue
        f = paired_frame(group, paired_metrics(group))
        if not f.empty:
            frames.append(f.assign(point=point))
    return pd.concat(frames, ignore_index=True) if frames else pd.DataFrame()
