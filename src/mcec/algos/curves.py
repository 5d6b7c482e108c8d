"""Learning curves from run folders: the paper's Fig. 2 (cumulative reward per episode) and Fig. 6
(dead nodes and survival rate per episode), read from each run's ``metrics.csv``.

    from mcec.algos.curves import plot_learning_curves
    plot_learning_curves(["runs/train/maddpg-s0", "runs/train/iddpg-s0"], "curves.png")
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import pandas as pd
import yaml

from mcec.algos.logger import metrics_file

FIGURE_METRICS = (
    ("episode_reward", "cumulative reward (Fig. 2)"),
    ("dead_nodes", "dead nodes (Fig. 6a)"),
    ("survival_rate", "survival rate (Fig. 6b)"),
    ("avg_residual_energy_j", "average residual energy, J (Fig. 4)"),
)


def learning_curves(run_dirs: Sequence[str | Path], window: int = 50) -> pd.DataFrame:
    """One row per (run, episode): algo, seed, episode and each figure metric, smoothed by a
    trailing mean over ``window`` episodes (the raw value in ``<metric>_raw``)."""
    frames = []
    for run in map(Path, run_dirs):
        cfg = yaml.safe_load((run / "config.yaml").read_text())["train"]
        path = metrics_file(run)
        if path is None:
            raise FileNotFoundError(f"{run}: no metrics.csv")
        df = pd.read_csv(path)
        out = pd.DataFrame({"run": run.name, "algo": cfg["algo"], "seed": cfg["seed"],
                            "episode": df["episode"]})
        for key, _ in FIGURE_METRICS:
            if key in df:
                out[f"{key}_raw"] = df[key]
                out[key] = df[key].rolling(window, min_periods=1).mean()
        frames.append(out)
    return pd.concat(frames, ignore_index=True)


def plot_learning_curves(run_dirs: Sequence[str | Path], out: str | Path,
                         window: int = 50) -> Path:
    """Draw the curves of every algorithm (mean over its seeds, band from min to max) to ``out``."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    df = learning_curves(run_dirs, window)
    metrics = [(k, t) for k, t in FIGURE_METRICS if k in df]
    fig, axes = plt.subplots(1, len(metrics), figsize=(4.2 * len(metrics), 3.4))
    for ax, (key, title) in zip(axes, metrics, strict=True):
        for algo, group in df.groupby("algo"):
            stats = group.groupby("episode")[key].agg(["mean", "min", "max"])
            ax.plot(stats.index, stats["mean"], label=f"{algo} ({group['seed'].nunique()} seeds)")
            ax.fill_between(stats.index, stats["min"], stats["max"], alpha=0.2)
        ax.set_title(title, fontsize=10)
        ax.set_xlabel("episode")
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8)
    fig.tight_layout()
    path = Path(out)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
