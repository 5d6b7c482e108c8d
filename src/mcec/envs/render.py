"""Drawing the field (``render_mode="rgb_array"``) with matplotlib's Agg backend."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from matplotlib.axes import Axes
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.patches import Circle
from matplotlib.text import Text
from numpy.typing import NDArray

from mcec.config import EnvConfig

UAV_COLOURS = ("tab:red", "tab:orange", "tab:purple", "tab:brown", "tab:pink", "tab:cyan",
               "tab:olive", "tab:blue")
"""One colour per UAV, shared by every picture of the field."""


def draw_field(
    cfg: EnvConfig,
    node_xy: NDArray[np.float64],
    energy: NDArray[np.float64],
    alive: NDArray[np.bool_],
    uav_pos: NDArray[np.float64],
    trails: Sequence[NDArray[np.float64]],
    charging: NDArray[np.bool_],
    title: str = "",
    size_px: int = 640,
) -> NDArray[np.uint8]:
    """An (H, W, 3) uint8 image: nodes coloured by energy, dead nodes as black crosses, UAVs with
    their recent trails and charging radius (filled while charging)."""
    fig = field_figure(cfg, node_xy, energy, alive, uav_pos, trails, charging, title, size_px)
    canvas = fig.canvas
    assert isinstance(canvas, FigureCanvasAgg)
    canvas.draw()
    return np.asarray(canvas.buffer_rgba())[..., :3].copy()


def field_figure(
    cfg: EnvConfig,
    node_xy: NDArray[np.float64],
    energy: NDArray[np.float64],
    alive: NDArray[np.bool_],
    uav_pos: NDArray[np.float64],
    trails: Sequence[NDArray[np.float64]],
    charging: NDArray[np.bool_],
    title: str = "",
    size_px: int = 640,
) -> Figure:
    """The figure :func:`draw_field` renders (a square of ``size_px`` pixels). Room is left for
    the axis labels, and a long title wraps, so that no text leaves the canvas."""
    import textwrap

    dpi = 100
    fig = Figure(figsize=(size_px / dpi, size_px / dpi), dpi=dpi)
    FigureCanvasAgg(fig)
    # margins in pixels (tick and axis labels need the same room at any size); the field is
    # square, the colour bar beside it as tall, the title wrapped to the field's width
    lines = textwrap.wrap(title, width=max(20, int((size_px - 170) / 6.0))) or [""]
    field = min(size_px - 70 - 100, size_px - 50 - (14 + 14 * len(lines)))
    px = 1.0 / size_px
    ax = fig.add_axes((70 * px, 50 * px, field * px, field * px))
    cax = fig.add_axes(((70 + field + 12) * px, 50 * px, 14 * px, field * px))
    side = cfg.scenario.area_size_m
    live = alive
    sc = ax.scatter(node_xy[live, 0], node_xy[live, 1], c=energy[live], cmap="viridis",
                    vmin=0.0, vmax=cfg.nodes.capacitor_j, s=28, edgecolors="k", linewidths=0.3)
    ax.scatter(node_xy[~live, 0], node_xy[~live, 1], marker="x", c="k", s=30, label="dead node")
    fig.colorbar(sc, cax=cax, label="node energy (J)")
    colours = UAV_COLOURS
    radii = cfg.charging_radii
    for j in range(uav_pos.shape[0]):
        r = radii[j]
        c = colours[j % len(colours)]
        tr = trails[j] if j < len(trails) else uav_pos[j : j + 1]
        ax.plot(tr[:, 0], tr[:, 1], "-", color=c, lw=0.8, alpha=0.7)
        ax.add_patch(_circle(uav_pos[j, :2], max(r, side / 200), c, bool(charging[j])))
        ax.plot(uav_pos[j, 0], uav_pos[j, 1], marker="^", color=c, ms=8, mec="k",
                label=f"UAV {j + 1}")
    style_field_axes(ax, side, "\n".join(lines))
    return fig


def clipped_texts(fig: Figure) -> list[str]:
    """The visible texts of a drawn figure that reach outside its canvas (none is the aim)."""
    canvas = fig.canvas
    assert isinstance(canvas, FigureCanvasAgg)
    canvas.draw()
    renderer = canvas.get_renderer()
    width, height = canvas.get_width_height()
    out = []
    for text in fig.findobj(Text):
        if not text.get_visible() or not text.get_text().strip():
            continue
        box = text.get_window_extent(renderer)
        if box.x0 < -0.5 or box.y0 < -0.5 or box.x1 > width + 0.5 or box.y1 > height + 0.5:
            out.append(text.get_text())
    return out


def style_field_axes(ax: Axes, side_m: float, title: str) -> None:
    """The square field in metres, equal aspect, labelled axes, title and legend."""
    ax.set_xlim(0, side_m)
    ax.set_ylim(0, side_m)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(title, fontsize=9)
    ax.legend(loc="upper right", fontsize=7, framealpha=0.75)


def _circle(xy: NDArray[np.float64], radius: float, colour: str, filled: bool) -> Circle:
    return Circle((float(xy[0]), float(xy[1])), radius, fill=filled, color=colour,
                  alpha=0.35 if filled else 0.8, lw=1.0)
