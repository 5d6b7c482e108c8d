"""The paper's Figs. 2, 4, 5 and 6, drawn from run folders (:mod:`mcec.report.data`). Each
figure is written as PNG and PDF; bands follow :mod:`mcec.report.stats`."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from mcec.evaluation.seeds import LAYOUT_TEST_BASE
from mcec.report import style
from mcec.report.data import Group, eval_curves, learning_curves
from mcec.report.stats import band, units

BAND_NOTE = ("Band: ±1 standard deviation over training seeds (learned methods, each seed "
             "averaged over the held-out episodes) or over held-out episodes (heuristics).")


@dataclass(frozen=True)
class FigureFile:
    """A written figure: ``key`` (``fig2``, ...) names it in the report and the HTML."""

    key: str
    title: str
    caption: str
    png: Path
    pdf: Path
    figure: Figure | None = field(default=None, repr=False, compare=False)  # what was drawn


def save(fig: Figure, out_dir: Path, stem: str) -> tuple[Path, Path]:
    """Write ``stem.png`` (120 dpi) and ``stem.pdf``."""
    out_dir.mkdir(parents=True, exist_ok=True)
    png, pdf = out_dir / f"{stem}.png", out_dir / f"{stem}.pdf"
    fig.savefig(png, dpi=120)
    fig.savefig(pdf)
    return png, pdf


def new_figure(cols: int = 1, width: float = 6.4, height: float = 4.0) -> tuple[Figure,
                                                                                   list[Axes]]:
    fig = Figure(figsize=(width * cols, height), layout="constrained")
    axes = [fig.add_subplot(1, cols, i + 1) for i in range(cols)]
    for ax in axes:
        ax.grid(alpha=0.3)
    return fig, axes


def draw_band(ax: Axes, x: np.ndarray, mean: np.ndarray, std: np.ndarray, method: str,
              learned: bool, n: int, name: str | None = None) -> None:
    """A method's mean line and its ±std band (none where std is NaN: a single unit)."""
    unit = ("seed" if learned else "episode") + ("" if n == 1 else "s")
    c = style.colour(method)
    ax.plot(x, mean, style.linestyle(learned), color=c, lw=1.5,
            label=f"{name or style.label(method)} ({n} {unit})")
    if np.isfinite(std).any():
        ax.fill_between(x, mean - std, mean + std, color=c, alpha=0.18, lw=0)


def _legend(ax: Axes) -> None:
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=7, framealpha=0.8)


def _same_episode_length(group: Group) -> bool:
    """Whether the trainer's periodic evaluations (on the training env) have Table 2's episode
    length, so that Fig. 2 may draw them beside its curves."""
    for run_id in group.learned_runs()["run_id"]:
        spec = group.run_yaml(str(run_id))
        train_env = spec.get("train_env") or spec["env"]
        if train_env["scenario"]["episode_steps"] != spec["env"]["scenario"]["episode_steps"]:
            return False
    return True


def fig2_learning(group: Group, out_dir: Path, prefix: str = "") -> FigureFile | None:
    """Fig. 2: cumulative reward per training episode, mean and band over training seeds."""
    curves, window = learning_curves(group)
    if curves.empty:
        return None
    fig, (ax,) = new_figure()
    for m in style.ordered(curves["method"].unique()):
        c = curves[curves["method"] == m]
        g = c.groupby("episode")["episode_reward"]
        stats = g.agg(["mean", "std", "count"])
        draw_band(ax, stats.index.to_numpy(), stats["mean"].to_numpy(),
                  stats["std"].to_numpy(), m, True, int(c["seed"].nunique()),
                  style.label(m, group.labels))
    same = _same_episode_length(group)
    ev = eval_curves(group) if same else pd.DataFrame()
    for m in style.ordered(ev["method"].unique()) if len(ev) else []:
        e = ev[ev["method"] == m].groupby("episode")["episode_reward"].mean()
        ax.plot(e.index, e.to_numpy(), "o", color=style.colour(m), ms=4, mfc="white",
                label=f"{style.label(m, group.labels)}: held-out evaluation")
    ax.set_xlabel("training episode")
    ax.set_ylabel("cumulative reward per episode (sum over slots)")
    ax.set_title("Fig. 2: convergence", fontsize=10)
    _legend(ax)
    png, pdf = save(fig, out_dir, prefix + "fig2")
    circles = ("circles: the trainer's deterministic evaluations on held-out seeds, on "
               "episodes as long as Table 2's" if same else
               "the trainer's periodic evaluations are left out: they ran on the training "
               "env's episodes, shorter than Table 2's")
    caption = (f"Cumulative reward per training episode, trailing mean over {window} episodes; "
               f"{circles}. Band: ±1 std over training seeds.")
    return FigureFile("fig2", "Fig. 2: cumulative reward per training episode", caption, png,
                      pdf)


def _slot_seconds(group: Group) -> float:
    first = group.done["run_id"].iloc[0]
    return float(group.run_yaml(str(first))["env"]["scenario"]["slot_s"])


def _series(ax: Axes, group: Group, metric: str, scale: float) -> None:
    ts = group.timeseries
    u = units(ts, [metric], keys=["slot"])
    u[metric] = u[metric] * scale
    minutes = _slot_seconds(group) / 60.0
    for m in style.ordered(u["method"].unique()):
        sub = u[u["method"] == m]
        b = band(sub, metric, "slot")
        learned = bool((sub["kind"] == "learned").any())
        draw_band(ax, b["slot"].to_numpy() * minutes, b["mean"].to_numpy(), b["std"].to_numpy(),
                  m, learned, int(sub["unit"].nunique()), style.label(m, group.labels))
    ax.set_xlabel("time in the episode (min)")


def _timeseries_figure(group: Group, out_dir: Path, key: str, prefix: str,
                       panels: list[tuple[str, str, float, str]], title: str,
                       caption: str) -> FigureFile | None:
    if group.timeseries.empty:
        return None
    fig, axes = new_figure(len(panels))
    for ax, (metric, ylabel, scale, sub) in zip(axes, panels, strict=True):
        _series(ax, group, metric, scale)
        ax.set_ylabel(ylabel)
        ax.set_title(sub, fontsize=10)
        _legend(ax)
    png, pdf = save(fig, out_dir, prefix + key)
    return FigureFile(key, title, f"{caption} {_series_map(group)}{BAND_NOTE}", png, pdf,
                      figure=fig)


def _series_map(group: Group) -> str:
    """Which node map the slot-by-slot series come from, when Table 2 is on held-out maps."""
    if not group.heldout:
        return ""
    ts = group.timeseries
    if "layout" in ts:
        maps = sorted({int(x) for x in ts["layout"].dropna()})
        if maps and all(x >= LAYOUT_TEST_BASE for x in maps):
            return (f"The series are those of held-out map{'s' if len(maps) > 1 else ''} "
                    f"{', '.join(f'{x:,}' for x in maps)}, the first one played. ")
    return ("The series are those of the configuration's own map, while Table 2 is on the "
            "held-out maps. ")


def fig4_energy(group: Group, out_dir: Path, prefix: str = "") -> FigureFile | None:
    return _timeseries_figure(
        group, out_dir, "fig4", prefix,
        [("avg_residual_energy_j", "average residual energy per node (J)", 1.0,
          "Fig. 4: average residual energy")],
        "Fig. 4: average residual energy over an episode",
        "Mean node energy (eq. 2; dead nodes count as 0 J) at each slot of the held-out "
        "episodes.")


def fig5_throughput(group: Group, out_dir: Path, prefix: str = "") -> FigureFile | None:
    return _timeseries_figure(
        group, out_dir, "fig5", prefix,
        [("throughput_kbps", "network throughput (kbps)", 1.0, "Fig. 5: network throughput")],
        "Fig. 5: network throughput over an episode",
        "Throughput at each slot: the living nodes times nodes.data_rate_kbps (docs/model.md).")


def fig6_nodes(group: Group, out_dir: Path, prefix: str = "") -> FigureFile | None:
    return _timeseries_figure(
        group, out_dir, "fig6", prefix,
        [("dead_nodes", "dead nodes", 1.0, "Fig. 6a: dead nodes"),
         ("survival_rate", "survival rate (%)", 100.0, "Fig. 6b: survival rate")],
        "Fig. 6: dead nodes and survival rate over an episode",
        "Dead nodes (a) and the share of living nodes (b) at each slot of the held-out "
        "episodes.")


def fig6_training(group: Group, out_dir: Path, prefix: str = "") -> FigureFile | None:
    """Dead nodes and survival rate per training episode (the paper's Fig. 6 x-axis)."""
    curves, window = learning_curves(group)
    if curves.empty or "dead_nodes" not in curves or not (curves["dead_nodes"] > 0).any():
        return None  # no training episode long enough for a death: nothing to show
    fig, axes = new_figure(2)
    for ax, (metric, ylabel, scale) in zip(
            axes, [("dead_nodes", "dead nodes at the episode's end", 1.0),
                   ("survival_rate", "survival rate (%)", 100.0)], strict=True):
        for m in style.ordered(curves["method"].unique()):
            c = curves[curves["method"] == m]
            st = c.groupby("episode")[metric].agg(["mean", "std"]) * scale
            draw_band(ax, st.index.to_numpy(), st["mean"].to_numpy(), st["std"].to_numpy(), m,
                      True, int(c["seed"].nunique()), style.label(m, group.labels))
        ax.set_xlabel("training episode")
        ax.set_ylabel(ylabel)
        _legend(ax)
    png, pdf = save(fig, out_dir, prefix + "fig6-training")
    caption = (f"Training episodes, trailing mean over {window} episodes; band ±1 std over "
               "training seeds. These are the exploring behaviour's episodes (with noise and any "
               "guide controller, on the training environment), not held-out evaluations: "
               "Table 2 and Fig. 6 are the policies' results.")
    return FigureFile("fig6-training", "Dead nodes and survival rate per training episode",
                      caption, png, pdf)
