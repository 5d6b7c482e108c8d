"""The unit of variation: training seeds for learned methods, episodes for heuristics."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from mcec.report.stats import compare, describe, units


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
    # mean 3, sd sqrt(7), t(0.975, 2 df) = 4.302653: 3 -+ 4.302653 sqrt(7) / sqrt(3)
    half = 4.302653 * math.sqrt(7.0) / math.sqrt(3.0)
    assert (lo, hi) == pytest.approx((3.0 - half, 3.0 + half), abs=1e-5)
    half = 12.706205 * math.sqrt(8.0) / math.sqrt(2.0)  # maddpg: 2 seeds, 1 df, sd sqrt(8)
    assert (d.loc["maddpg", "ci95_low"], d.loc["maddpg", "ci95_high"]) == pytest.approx(
        (4.0 - half, 4.0 + half), abs=1e-5)


def _frame(groups: dict[str, list[float]], kind: str = "learned") -> pd.DataFrame:
    rows = [{"method": m, "kind": kind, "unit": f"{m}-{k}", "x": v}
            for m, vals in groups.items() for k, v in enumerate(vals)]
    return pd.DataFrame(rows)


def test_compare_by_hand() -> None:
    from scipy import stats

    c = compare(_frame({"a": [1.0, 2.0, 3.0], "b": [4.0, 5.0, 6.0]}), ["x"]).iloc[0]
    assert (c["method_a"], c["method_b"], c["n_a"], c["n_b"]) == ("a", "b", 3, 3)
    # Both variances are 1: se = sqrt(1/3 + 1/3), and Welch's df = (2/3)^2 / (2 (1/3)^2 / 2) = 4.
    se = np.sqrt(2.0 / 3.0)
    assert c["diff"] == pytest.approx(-3.0)
    assert c["t"] == pytest.approx(-3.0 / se) and c["df"] == pytest.approx(4.0)
    assert c["p_welch"] == pytest.approx(2.0 * stats.t.sf(3.0 / se, 4))
    half = stats.t.ppf(0.975, 4) * se
    assert (c["ci95_low"], c["ci95_high"]) == pytest.approx((-3.0 - half, -3.0 + half))
    # Of the 20 ways to split six values in two threes, only the observed split and its mirror
    # are as extreme: p = 2 / 20.
    assert c["p_permutation"] == pytest.approx(0.1)


def test_compare_pairs_learned_methods_only_in_the_given_order() -> None:
    frame = pd.concat([_frame({"m": [1.0, 2.0], "i": [0.0, 1.0], "p": [3.0, 3.5]}),
                       _frame({"h": [9.0, 9.0, 9.0]}, kind="heuristic")])
    c = compare(frame, ["x"], methods=["i", "m", "p"])
    assert list(zip(c["method_a"], c["method_b"], strict=True)) == [("i", "m"), ("i", "p"),
                                                                   ("m", "p")]
    assert c.iloc[0]["diff"] == pytest.approx(-1.0)


def test_compare_without_spread_or_with_one_seed_has_no_t() -> None:
    c = compare(_frame({"a": [1.0, 1.0, 1.0], "b": [1.0, 1.0 + 1e-15, 1.0]}), ["x"]).iloc[0]
    assert np.isnan(c["t"]) and np.isnan(c["p_welch"]) and np.isnan(c["ci95_low"])
    assert c["p_permutation"] == pytest.approx(1.0)
    # One side without spread (a deterministic actor) is an ordinary Welch test on the other.
    c = compare(_frame({"a": [1.0, 2.0, 3.0], "b": [5.0, 5.0, 5.0]}), ["x"]).iloc[0]
    assert c["t"] == pytest.approx(-3.0 / np.sqrt(1.0 / 3.0)) and c["df"] == pytest.approx(2.0)
    c = compare(_frame({"a": [1.0], "b": [4.0, 5.0, 6.0]}), ["x"]).iloc[0]
    assert c["diff"] == pytest.approx(-4.0)
    assert np.isnan(c["t"]) and np.isnan(c["p_permutation"])


def test_compare_draws_splits_reproducibly_beyond_the_exact_limit() -> None:
    gen = np.random.default_rng(3)
    groups = {"a": list(gen.normal(0.0, 1.0, 10)), "b": list(gen.normal(0.5, 1.0, 10))}
    first = compare(_frame(groups), ["x"]).iloc[0]
    again = compare(_frame(groups), ["x"]).iloc[0]
    assert first["p_permutation"] == again["p_permutation"]
    # 9,999 draws of the 184,756 splits: within a few hundredths of Welch's p here.
    assert abs(first["p_permutation"] - first["p_welch"]) < 0.05
