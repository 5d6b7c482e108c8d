"""Table cells as the report prints them."""

from __future__ import annotations

import math

import pandas as pd

from mcec.report.tables import display


def _long(mean: float, std: float) -> pd.DataFrame:
    return pd.DataFrame([{"method": "prior", "metric": "x", "n": 6, "unit_of": "training seeds",
                          "mean": mean, "std": std}])


def _cell(mean: float, std: float) -> str:
    return str(display(_long(mean, std), (("x", "X", 1.0),), paper=False).iloc[0]["X"])


def test_rounding_spread_prints_as_zero() -> None:
    # six runs of one deterministic policy: their means differ in the last bits only
    assert _cell(552.1952509213778, 1.2453769102311664e-13) == "552.2 ± 0"
    assert _cell(-4665.377968174137, 9.963015281849331e-13) == "-4665 ± 0"
    assert _cell(0.0, 3e-17) == "0 ± 0"  # a mean of 0: the floor, not the fraction


def test_real_spread_is_printed() -> None:
    assert _cell(552.1, 2.0) == "552.1 ± 2"
    assert _cell(0.001, 2e-6) == "0.001 ± 2e-06"  # small, but not rounding of the mean
    assert _cell(5.0, math.nan) == "5"


def test_a_label_that_differs_by_grid_point_names_no_points_parameters() -> None:
    import pandas as pd

    from mcec.report.data import labels_of

    index = pd.DataFrame({
        "method": ["two-layer-tuned", "two-layer-tuned", "mappo", "mappo"],
        "label": ["Two-Layer tuned (target_level=0.55)", "Two-Layer tuned (target_level=0.6)",
                  "MAPPO [job actions]", "MAPPO [job actions]"]})
    assert labels_of(index) == {"two-layer-tuned": "Two-Layer tuned (parameters per grid point)",
                                "mappo": "MAPPO [job actions]"}
