"""Mean, standard deviation and the Student-t 95% interval."""

from __future__ import annotations

import math

import pandas as pd
import pytest

from mcec.evaluation import summarize, summary_table


def test_t_interval_by_hand() -> None:
    s = summarize([1.0, 2.0, 3.0, 4.0])
    std = math.sqrt(5.0 / 3.0)  # sample std of 1..4
    half = 3.182446305284263 * std / 2.0  # t_{0.975, 3} * std / sqrt(4)
    assert (s.n, s.mean, s.std) == (4, 2.5, pytest.approx(std))
    assert (s.ci_low, s.ci_high) == (pytest.approx(2.5 - half), pytest.approx(2.5 + half))


def test_degenerate_samples() -> None:
    one = summarize([7.0])
    assert one.mean == 7.0 and math.isnan(one.std) and math.isnan(one.ci_low)
    flat = summarize([3.0, 3.0, 3.0])
    assert (flat.std, flat.ci_low, flat.ci_high) == (0.0, 3.0, 3.0)
    with pytest.raises(ValueError):
        summarize([])
    with pytest.raises(ValueError):
        summarize([1.0, math.nan])


def test_summary_table_keeps_controller_order() -> None:
    df = pd.DataFrame({"controller": ["b", "b", "a", "a"], "x": [1.0, 3.0, 5.0, 5.0]})
    t = summary_table(df, ["x"])
    assert t["controller"].tolist() == ["b", "a"]
    assert t["mean"].tolist() == [2.0, 5.0]


def test_a_spread_of_float_rounding_prints_as_zero() -> None:
    from mcec.evaluation.report import cell

    assert cell(1617.0, 2.852e-13, 1617.0 - 1e-12, 1617.0 + 1e-12) == "1617 ± 0\n[1617, 1617]"
    assert cell(10.0, 0.5, 9.0, 11.0) == "10 ± 0.5\n[9, 11]"
