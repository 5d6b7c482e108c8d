"""The pictures a reader sees: no text leaves the animation's frames, and Fig. 3(b) says so when
no node was charged."""

from __future__ import annotations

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
