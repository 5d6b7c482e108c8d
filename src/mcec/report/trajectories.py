"""Fig. 3 (the UAVs' paths over the node map) and the animation of one evaluated episode, from
a run's ``trajectory.npz`` (:mod:`mcec.experiments.trajectory`)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
from matplotlib.colors import ListedColormap

from mcec.config import EnvConfig
from mcec.envs.render import UAV_COLOURS, style_field_axes
from mcec.experiments import runfolder as rf
from mcec.experiments.trajectory import load_trajectory
from mcec.report import style
from mcec.report.data import Group, trajectory_run
from mcec.report.figures import FigureFile, new_figure, save


def _load(group: Group) -> tuple[Any, dict[str, np.ndarray], EnvConfig] | None:
    row = trajectory_run(group)
    if row is None:
        return None
    traj = load_trajectory(Path(str(row["path"])) / rf.TRAJECTORY)
    cfg = EnvConfig.model_validate(group.run_yaml(str(row["run_id"]))["env"])
    return row, traj, cfg


def _who(row: Any) -> str:
    """'MCEC-MADDPG, training seed 0' (heuristics have no training seed)."""
    seed = row["seed"]
    tag = "" if seed is None or pd.isna(seed) else f", training seed {int(seed)}"
    name = row.get("label")
    name = str(name) if isinstance(name, str) else style.label(str(row["method"]))
    return f"{name}{tag}"


def fig3_trajectories(group: Group, out_dir: Path, prefix: str = "") -> FigureFile | None:
    """(a) every UAV's path over the node map, nodes coloured by their final energy; (b) each
    node coloured by the UAV that charged it longest (the division of labour)."""
    loaded = _load(group)
    if loaded is None:
        return None
    row, traj, cfg = loaded
    xy, pos, targets = traj["node_xy"], traj["uav_pos"], traj["charging_target"]
    energy, alive = traj["energy"][-1], traj["alive"][-1]
    m = pos.shape[1]
    side = cfg.scenario.area_size_m
    fig, (ax, bx) = new_figure(2, width=5.6, height=5.2)
    sc = ax.scatter(xy[alive, 0], xy[alive, 1], c=energy[alive], cmap="viridis", vmin=0.0,
                    vmax=cfg.nodes.capacitor_j, s=22, edgecolors="k", linewidths=0.3)
    ax.scatter(xy[~alive, 0], xy[~alive, 1], marker="x", c="k", s=26, label="dead node")
    fig.colorbar(sc, ax=ax, label="node energy at the end (J)", shrink=0.8)
    for j in range(m):
        c = UAV_COLOURS[j % len(UAV_COLOURS)]
        ax.plot(pos[:, j, 0], pos[:, j, 1], "-", color=c, lw=0.9, alpha=0.85, label=f"UAV {j + 1}")
        ax.plot(pos[0, j, 0], pos[0, j, 1], "o", color=c, ms=5, mec="k")
        ax.plot(pos[-1, j, 0], pos[-1, j, 1], "^", color=c, ms=7, mec="k")
    # (b) slots each UAV spent charging each node -> the node's main charger
    counts = np.zeros((xy.shape[0], m))
    for j in range(m):
        t = targets[:, j]
        np.add.at(counts[:, j], t[t >= 0], 1)
    main = np.where(counts.sum(1) > 0, counts.argmax(1), -1)
    cmap = ListedColormap([UAV_COLOURS[j % len(UAV_COLOURS)] for j in range(m)])
    served = main >= 0
    if (~served).any():
        bx.scatter(xy[~served, 0], xy[~served, 1], c="lightgray", s=22, edgecolors="k",
                   linewidths=0.3, label="never charged")
    if served.any():
        bx.scatter(xy[served, 0], xy[served, 1], c=main[served], cmap=cmap, vmin=-0.5,
                   vmax=m - 0.5, s=30, edgecolors="k", linewidths=0.3)
        for j in np.unique(main[served]):
            bx.plot([], [], "o", color=UAV_COLOURS[int(j) % len(UAV_COLOURS)],
                    label=f"UAV {int(j) + 1}")
    else:
        bx.text(0.5, 0.5, "no node was charged", transform=bx.transAxes, ha="center",
                va="center", fontsize=10)
    for a, title in ((ax, "(a) trajectories (o start, ^ end)"),
                     (bx, "(b) nodes by the UAV that charged them most")):
        style_field_axes(a, side, title)
    fig.suptitle(f"Fig. 3: {_who(row)}, held-out seed {int(traj['seed'])}", fontsize=10)
    png, pdf = save(fig, out_dir, prefix + "fig3")
    minutes = pos.shape[0] * float(traj["slot_s"]) / 60.0
    caption = (f"One held-out episode ({pos.shape[0]} slots, {minutes:.0f} min) of {_who(row)}: "
               "UAV paths projected on the ground plane over the node map.")
    return FigureFile("fig3", "Fig. 3: UAV trajectories", caption, png, pdf)


def animation(group: Group, out_dir: Path, prefix: str = "", max_frames: int = 60,
              size_px: int = 640, fps: float = 8.0) -> tuple[Path, str] | None:
    """A GIF of the episode of Fig. 3 (at most ``max_frames`` frames, evenly spaced slots);
    returns (path, caption)."""
    import imageio.v3 as iio

    from mcec.envs.render import draw_field

    loaded = _load(group)
    if loaded is None:
        return None
    row, traj, cfg = loaded
    pos, energy, alive = traj["uav_pos"], traj["energy"], traj["alive"]
    targets, slot_s = traj["charging_target"], float(traj["slot_s"])
    t_count, m = pos.shape[0], pos.shape[1]
    frames = []
    for t in np.unique(np.linspace(0, t_count - 1, min(t_count, max_frames)).round().astype(int)):
        title = (f"{_who(row)}: t = {t * slot_s / 60:.1f} min, "
                 f"dead {int((~alive[t]).sum())}/{alive.shape[1]}")
        frames.append(draw_field(cfg, traj["node_xy"].astype(np.float64),
                                 energy[t].astype(np.float64), alive[t],
                                 pos[t].astype(np.float64),
                                 [pos[: t + 1, j].astype(np.float64) for j in range(m)],
                                 targets[t] >= 0, title=title, size_px=size_px))
    out_dir.mkdir(parents=True, exist_ok=True)
    path = out_dir / f"{prefix}animation.gif"
    iio.imwrite(path, np.stack(frames), extension=".gif", duration=int(1000 / fps), loop=0)
    caption = (f"{_who(row)} on held-out seed {int(traj['seed'])}: {len(frames)} frames of "
               f"{t_count} slots; nodes coloured by energy, dead nodes as crosses, a filled disc "
               "while a UAV charges.")
    return path, caption
