"""Mean, standard deviation, the Student-t 95% interval and the bounded intervals."""

from __future__ import annotations

import math

import numpy as np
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
    from mcec.evaluation.metrics import cell

    assert cell(1617.0, 2.852e-13, 1617.0 - 1e-12, 1617.0 + 1e-12) == "1617 ± 0\n[1617, 1617]"
    assert cell(10.0, 0.5, 9.0, 11.0) == "10 ± 0.5\n[9, 11]"


def test_bounded_metrics_get_intervals_inside_their_range() -> None:
    from mcec.evaluation.stats import SUPPORT, bootstrap_interval

    # Random's energy delivered: mostly 0, a few small deliveries. The t-interval reaches below 0.
    x = [0.0] * 45 + [0.5, 0.0, 1.2, 0.0, 0.3]
    t = summarize(x)
    assert t.ci_low < 0.0
    b = summarize(x, support=SUPPORT["energy_delivered_j"])
    assert 0.0 <= b.ci_low < b.mean < b.ci_high <= max(x)
    assert (b.ci_low, b.ci_high) == bootstrap_interval(np.asarray(x))  # fixed seed: reproducible
    # Three training seeds: too few to resample, the t-interval cut at the support.
    few = summarize([0.0, 0.1, 2.0], support=SUPPORT["dead_nodes"])
    plain = summarize([0.0, 0.1, 2.0])
    assert few.ci_low == 0.0 and few.ci_high == pytest.approx(plain.ci_high)
    rate = summarize([1.0, 1.0, 0.95], support=SUPPORT["survival_rate"])
    assert rate.ci_high == 1.0 and rate.ci_low == pytest.approx(plain_low([1.0, 1.0, 0.95]))
    assert "episode_reward" not in SUPPORT  # unbounded: Student-t


def test_bootstrap_interval_covers_a_known_mean() -> None:
    from mcec.evaluation.stats import bootstrap_interval

    rng = np.random.default_rng(1)
    hits = sum(lo <= 1.0 <= hi for lo, hi in (bootstrap_interval(rng.exponential(1.0, 60))
                                              for _ in range(200)))
    assert 0.88 <= hits / 200 <= 0.99  # nominal 95%, percentile bootstrap slightly under


def plain_low(x: list[float]) -> float:
    return summarize(x).ci_low
