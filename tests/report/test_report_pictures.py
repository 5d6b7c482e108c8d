"""The pictures a reader sees: no text leaves the animation's frames, and Fig. 3(b) says so when
no node was charged."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from mcec.config import load_env_config
from mcec.envs.render import clipped_texts, field_figure


def test_no_text_is_clipped_in_a_frame_with_a_long_title() -> None:
    cfg = load_env_config("paper")
    rng = np.random.default_rng(0)
    xy = rng.uniform(0, 1000, size=(40, 2))
    pos = np.column_stack([rng.uniform(0, 1000, size=(3, 2)), np.full(3, 10.0)])
    title = ("MADDPG [set, pointer, prior, KL, guided, deadzone, global obs, teammates, delta "
             "reward], training seed 0: t = 53.3 min, dead 15/40")
    for size in (420, 640):
        fig = field_figure(cfg, xy, rng.uniform(0, 800, 40), np.ones(40, bool), pos,
                           [pos[j : j + 1, :2] for j in range(3)], np.zeros(3, bool), title, size)
        assert clipped_texts(fig) == [], size
        legend = fig.axes[0].get_legend()
        assert [t.get_text() for t in legend.get_texts()][-3:] == ["UAV 1", "UAV 2", "UAV 3"]
    # the check can fail: a title far wider than the canvas, unwrapped, is reported
    fig.axes[0].set_title("x" * 400)
    assert clipped_texts(fig)


def test_fig4_draws_each_methods_mean_and_band(sweep_root: Path, tmp_path: Path) -> None:
    """Fig. 4's lines are the per-slot means of the table's units (training seeds for a learned
    method, episodes for a heuristic), and its bands are ±1 std of them."""
    from matplotlib.collections import PolyCollection

    from mcec.experiments import load_results
    from mcec.report import style
    from mcec.report.data import paper_groups
    from mcec.report.figures import fig4_energy
    from mcec.report.stats import band, units

    groups = [g for g in paper_groups(sweep_root, load_results(sweep_root)) if g.name == "tiny"]
    group = groups[0]
    made = fig4_energy(group, tmp_path)
    assert made is not None and made.figure is not None
    ax = made.figure.axes[0]
    lines = {ln.get_label().split(" (")[0]: ln for ln in ax.get_lines()}
    bands = [c for c in ax.collections if isinstance(c, PolyCollection)]
    u = units(group.timeseries, ["avg_residual_energy_j"], keys=["slot"])
    methods = sorted(u["method"].unique())
    assert len(methods) == 4 and len(bands) == len(methods)
    for m in methods:
        b = band(u[u["method"] == m], "avg_residual_energy_j", "slot")
        line = lines[style.label(m, group.labels)]
        np.testing.assert_allclose(line.get_ydata(), b["mean"].to_numpy(), rtol=1e-12)
    # each band spans mean ± std: at every slot its height is twice the std there
    from matplotlib.colors import to_rgb

    for m in methods:
        b = band(u[u["method"] == m], "avg_residual_energy_j", "slot")
        if not np.isfinite(b["std"]).any():
            continue
        poly = next(c for c in bands
                    if np.allclose(c.get_facecolor()[0][:3], to_rgb(style.colour(m))))
        v = poly.get_paths()[0].vertices
        heights = {}
        for x, y in v:
            lo, hi = heights.get(round(float(x), 9), (np.inf, -np.inf))
            heights[round(float(x), 9)] = (min(lo, y), max(hi, y))
        got = np.array([hi - lo for _, (lo, hi) in sorted(heights.items())])
        np.testing.assert_allclose(got, 2 * b["std"].to_numpy(), rtol=1e-9, atol=1e-9)
