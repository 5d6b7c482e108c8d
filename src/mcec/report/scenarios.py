"""The method-by-scenario table of a sweep whose grid runs over presets (``grid: {preset:
[...]}``, docs/scenarios.md): survival rate and average and minimum residual energy, mean ± std
with the 95% t-interval, one column per scenario."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pandas as pd
import yaml

from mcec.experiments import runfolder as rf
from mcec.experiments.results import load_frames
from mcec.report import style
from mcec.report.stats import describe, units

METRICS = (
    ("survival_rate", "Survival rate (%)", 100.0),
    ("avg_residual_energy_j", "Average residual energy (J)", 1.0),
    ("min_residual_energy_j", "Minimum residual energy (J)", 1.0),
    ("stranded_uavs", "UAVs stranded away from a depot", 1.0),
)
"""(episode metric, table title, display scale)."""


def scenario_stats(index: pd.DataFrame) -> pd.DataFrame:
    """Long frame per (method, preset, metric): n, unit_of, mean, std, ci95 (raw units)."""
    ep = load_frames(index, "episodes.csv")
    if ep.empty or "preset" not in index:
        return pd.DataFrame()
    members = index[index["status"] == "done"][["run_id", "preset"]].drop_duplicates()
    ep = ep.merge(members, on="run_id")
    keys = [k for k, _, _ in METRICS if k in ep]
    return describe(units(ep, keys, keys=["preset"]), keys, keys=["preset"])


def _num(v: float) -> str:
    return f"{v:.3g}" if abs(v) < 1e4 else f"{v:.0f}"


def scenario_tables(stats: pd.DataFrame, presets: list[str],
                    labels: dict[str, str] | None = None) -> list[tuple[str, pd.DataFrame]]:
    """(title, display frame) per metric: a row per method, a column per scenario, cells
    'mean ± std [ci95]' and n."""
    out = []
    for key, title, scale in METRICS:
        st = stats[stats["metric"] == key]
        if st.empty:
            continue
        rows = []
        for m in style.ordered(st["method"].unique()):
            row: dict[str, Any] = {"Method": style.label(str(m), labels)}
            for p in presets:
                r = st[(st["method"] == m) & (st["preset"] == p)]
                if r.empty:
                    row[p] = "-"
                    continue
                x = r.iloc[0]
                row[p] = (f"{_num(x['mean'] * scale)} ± {_num(x['std'] * scale)} "
                          f"[{_num(x['ci95_low'] * scale)}, {_num(x['ci95_high'] * scale)}] "
                          f"(n={int(x['n'])})")
            rows.append(row)
        out.append((title, pd.DataFrame(rows)))
    return out


def scenario_facts(index: pd.DataFrame, presets: list[str]) -> pd.DataFrame:
    """Per scenario, what defines it: nodes, area, battery, charging power, consumption process
    and the information model, read from a run's resolved config."""
    rows = []
    for p in presets:
        sub = index[(index["preset"] == p) & (index["status"] == "done")]
        if sub.empty:
            continue
        env = (yaml.safe_load((Path(str(sub["path"].iloc[0])) / rf.RUN_YAML).read_text())
               or {})["env"]
        rows.append({"scenario": p, "N": env["scenario"]["num_nodes"],
                     "M": env["scenario"]["num_uavs"],
                     "area (m)": env["scenario"]["area_size_m"],
                     "battery (kJ)": env["uav"]["battery_j"] / 1e3,
                     "charging (W)": env["charging"]["effective_power_w"],
                     "consumption": f"{env['nodes']['consumption_process']} "
                                    f"{env['nodes']['consumption_min_w']}-"
                                    f"{env['nodes']['consumption_max_w']} J/s",
                     "information": env.get("information", {}).get("model", "global")})
    return pd.DataFrame(rows)
