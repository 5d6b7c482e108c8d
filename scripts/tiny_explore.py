"""The tiny known-answer task (one UAV, one node, charging at any speed within 30 m, T = 50 slots,
480 episodes) under exploration and reward variants; exploratory, for issue 28.

    .venv/bin/python scripts/tiny_explore.py train --area 200 --variants base ou const ouconst \
        delta deltaconst --out runs/tiny-explore
    .venv/bin/python scripts/tiny_explore.py summary runs/tiny-explore > summary.csv

Each run is ``mcec train`` with the flags of VARIANTS on top of the task's; a run folder that has
a summary.json is skipped. The summary has one row per run: the deterministic policy's energy
delivered at every evaluation (every 96 episodes) and at the end, its distance to the node, and
the mean delivered per training episode over the first and the last 48.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
from pathlib import Path

import pandas as pd

TASK = ["scenario.num_nodes=1", "scenario.num_uavs=1", "scenario.episode_steps=50",
        "charging.hover_speed_fraction=1.0", "charging.radius_m=30", "episodes=480",
        "eval_interval=96", "eval_episodes=8", "warmup_steps=2000"]
DELTA = ["reward.avg_mode=delta", "reward.avg_weight=100"]
VARIANTS = {"base": [], "ou": ["noise.kind=ou"], "const": ["noise.sigma_end=0.3"],
            "ouconst": ["noise.kind=ou", "noise.sigma_end=0.3"], "delta": DELTA,
            "deltaconst": [*DELTA, "noise.sigma_end=0.3"]}


def train(area: int, variants: list[str], seeds: list[int], out: Path) -> None:
    for seed in seeds:
        for v in variants:
            run = out / f"a{area}-{v}-s{seed}"
            if (run / "summary.json").is_file():
                continue
            sets = [*TASK, f"scenario.area_size_m={area}", f"seed={seed}", *VARIANTS[v]]
            cmd = [str(Path(sys.executable).parent / "mcec"), "train", "--out", str(run)]
            for s in sets:
                cmd += ["--set", s]
            subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)


def summary(folder: Path) -> pd.DataFrame:
    rows = []
    for run in sorted(p for p in folder.iterdir() if (p / "summary.json").is_file()):
        area, variant, seed = run.name.split("-")
        final = json.loads((run / "summary.json").read_text())["final_eval"]
        metrics = next(run / n for n in ("metrics.csv", "metrics.csv.gz") if (run / n).is_file())
        delivered = pd.read_csv(metrics)["energy_delivered_j"]
        ev = pd.read_csv(run / "eval.csv")
        rows.append({"area_m": int(area[1:]), "variant": variant, "seed": int(seed[1:]),
                     "final_delivered_j": round(final["energy_delivered_j"], 1),
                     "final_needy_distance_m": round(final["needy_distance_m"], 1),
                     "train_first48_j": round(delivered.head(48).mean(), 1),
                     "train_last48_j": round(delivered.tail(48).mean(), 1),
                     "eval_delivered_j": " ".join(f"{v:.0f}" for v in ev["energy_delivered_j"])})
    return pd.DataFrame(rows)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    t = sub.add_parser("train")
    t.add_argument("--area", type=int, required=True)
    t.add_argument("--variants", nargs="+", choices=sorted(VARIANTS), required=True)
    t.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    t.add_argument("--out", type=Path, required=True)
    s = sub.add_parser("summary")
    s.add_argument("folder", type=Path)
    a = ap.parse_args()
    if a.cmd == "train":
        train(a.area, a.variants, a.seeds, a.out)
    else:
        summary(a.folder).to_csv(sys.stdout, index=False)


if __name__ == "__main__":
    main()
