"""The unit of variation: training seeds for learned methods, episodes for heuristics."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from mcec.report.stats import describe, units


def test_learned_runs_are_averaged_first_heuristic_episodes_are_units() -> None:
    frame = pd.DataFrame({
        "run_id": ["a", "a", "b", "b", "h", "h", "h"],
        "method": ["maddpg"] * 4 + ["njnp"] * 3,
        "kind": ["learned"] * 4 + ["heuristic"] * 3,
        "eval_seed": [0, 1, 0, 1, 0, 1, 2],
        "episode": [0] * 7,
        "x": [1.0, 3.0, 5.0, 7.0, 1.0, 2.0, 6.0],
    })
    d = describe(units(frame, ["x"]), ["x"]).set_index("method")
    assert d.loc["maddpg", "n"] == 2 and d.loc["maddpg", "unit_of"] == "training seeds"
    assert d.loc["maddpg", "mean"] == pytest.approx(4.0)  # runs 2.0 and 6.0
    assert d.loc["maddpg", "std"] == pytest.approx(np.std([2.0, 6.0], ddof=1))
    assert d.loc["njnp", "n"] == 3 and d.loc["njnp", "unit_of"] == "episodes"
    assert d.loc["njnp", "std"] == pytest.approx(np.std([1.0, 2.0, 6.0], ddof=1))
    lo, hi = d.loc["njnp", "ci95_low"], d.loc["njnp", "ci95_high"]
    assert lo < 3.0 < hi
