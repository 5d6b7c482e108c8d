"""Learned methods against heuristics, paired on the same episodes (a hand-computed example),
the verdict in words, and Table 2's paper column kept for the paper's methods."""

from __future__ import annotations

import math

import pandas as pd
import pytest

from mcec.report.stats import paired, verdict
from mcec.report.tables import is_paper_method

EPISODES = [(1_000_000, 1_000_000, 0), (1_000_000, 1_000_001, 0),
            (1_000_001, 1_000_000, 0), (1_000_001, 1_000_001, 0)]


def _rows(method: str, kind: str, run_id: str, values: list[float]) -> list[dict[str, object]]:
    return [{"method": method, "kind": kind, "run_id": run_id, "layout": lay, "eval_seed": s,
             "episode": e, "avg_residual_energy_j": v}
            for (lay, s, e), v in zip(EPISODES, values, strict=False)]


def test_paired_interval_on_a_hand_computed_example() -> None:
    frame = pd.DataFrame(
        _rows("njnp", "heuristic", "njnp-x", [10, 20, 30, 40])  # mean 25
        + _rows("maddpg", "learned", "a", [12, 22, 31, 43])  # 27: d = 2
        + _rows("maddpg", "learned", "b", [11, 20, 30, 43])  # 26: d = 1
        + _rows("maddpg", "learned", "c", [16, 24, 32, 40]))  # 28: d = 3
    r = paired(frame, ["avg_residual_energy_j"], "maddpg", "njnp").iloc[0]
    # d = (2, 1, 3): mean 2, sd 1, se 1/sqrt(3); t(0.975, 2 df) = 4.302653
    half = 4.302653 / math.sqrt(3)
    assert (r["n_seeds"], r["n_episodes"]) == (3, 4)
    assert r["diff"] == pytest.approx(2.0)
    assert (r["ci95_low"], r["ci95_high"]) == pytest.approx((2 - half, 2 + half), abs=1e-5)
    assert r["t"] == pytest.approx(2 * math.sqrt(3)) and r["df"] == 2
    assert r["p"] == pytest.approx(0.07417, abs=1e-4)


def test_paired_uses_only_the_episodes_both_played() -> None:
    frame = pd.DataFrame(
        _rows("njnp", "heuristic", "njnp-x", [10, 20, 30, 40])
        + _rows("maddpg", "learned", "a", [13, 23, 33])  # 3 shared episodes: d = 3, not 4
        + _rows("maddpg", "learned", "b", [10, 20, 30, 40]))  # d = 0
    r = paired(frame, ["avg_residual_energy_j"], "maddpg", "njnp").iloc[0]
    assert r["n_episodes"] == 3 and r["diff"] == pytest.approx(1.5)
    one = paired(frame[frame["run_id"] != "b"], ["avg_residual_energy_j"], "maddpg", "njnp")
    assert one["n_seeds"].iloc[0] == 1 and math.isnan(one["ci95_low"].iloc[0])


def test_verdict_in_words() -> None:
    assert verdict(3.0, 1.0, 5.0, "J", "NJNP tuned") == \
        "better than NJNP tuned by 3 J, 95% CI [1, 5]"
    assert verdict(-3.0, -5.0, -1.0, "J", "NJNP").startswith("worse than NJNP by 3 J")
    assert verdict(-2.0, -5.0, -1.0, "", "EDF", higher_is_better=False).startswith(
        "better than EDF")
    assert verdict(1.0, -1.0, 3.0, "J", "NJNP").startswith("not measurably different from NJNP")
    assert "no interval" in verdict(1.0, math.nan, math.nan, "J", "NJNP")


def test_table2_paper_column_is_for_the_papers_methods_only() -> None:
    assert is_paper_method("maddpg", {"maddpg": "MCEC-MADDPG"})
    assert not is_paper_method("maddpg", {"maddpg": "MADDPG [set, pointer]"})
    assert is_paper_method("kmeans", {}) and not is_paper_method("kmeans-tuned", {})
    assert not is_paper_method("njnp", {})  # the paper has no NJNP row


def _against_baseline(baseline: str, runs: list[tuple[str, str, str, list[float]]]
                      ) -> tuple[pd.DataFrame, pd.DataFrame]:
    """The episodes of ``runs`` (method, kind, run_id, values) and their paired rows under a
    hypothesis on the residual energy that names ``baseline``."""
    from mcec.report.data import Group
    from mcec.report.tables import paired_frame

    frame = pd.DataFrame([row for run in runs for row in _rows(*run)])
    hyp = {"claim": "c", "metric": "avg_residual_energy_j", "baseline": baseline}
    group = Group("g", pd.DataFrame(), {"spec": {"hypothesis": hyp}}, episodes=frame)
    return frame, paired_frame(group, (("avg_residual_energy_j", "Avg (J)", 1.0),))


def test_the_hypothesis_baseline_gets_a_paired_row() -> None:
    from mcec.report.data import Group
    from mcec.report.tables import paired_frame

    frame, rows = _against_baseline("idle", [
        ("njnp", "heuristic", "njnp-x", [10, 20, 30, 40]),
        ("idle", "heuristic", "idle-x", [1, 2, 3, 4]),
        ("maddpg", "learned", "a", [2, 3, 4, 5]), ("maddpg", "learned", "b", [3, 4, 5, 6])])
    assert list(rows["heuristic"]) == ["njnp", "idle"]  # idle is a floor: only as the baseline
    assert rows.iloc[1]["diff"] == pytest.approx(1.5)
    plain = paired_frame(Group("g", pd.DataFrame(), None, episodes=frame),
                         (("avg_residual_energy_j", "Avg (J)", 1.0),))
    assert list(plain["heuristic"]) == ["njnp"]


def test_a_learned_baseline_is_compared_with_the_others_not_with_itself() -> None:
    """A hypothesis against another learned method (its earlier configuration): a row for the
    new one against it, none for the baseline against itself."""
    _, rows = _against_baseline("old", [
        ("njnp", "heuristic", "njnp-x", [10, 20, 30, 40]),
        ("old", "learned", "o1", [2, 3, 4, 5]), ("old", "learned", "o2", [4, 5, 6, 7]),
        ("new", "learned", "n1", [5, 6, 7, 8]), ("new", "learned", "n2", [7, 8, 9, 10])])
    pairs = sorted(zip(rows["learned"], rows["heuristic"], strict=True))
    assert pairs == [("new", "njnp"), ("new", "old"), ("old", "njnp")]
    against_old = rows[(rows["learned"] == "new") & (rows["heuristic"] == "old")].iloc[0]
    assert against_old["diff"] == pytest.approx(3.0)  # 6.5 and 8.5 against old's mean 4.5


def test_grid_sweeps_get_a_paired_table_per_point_from_that_points_runs(tmp_path) -> None:
    """Two grid points, each with its own idle run and two learned seeds: each point's paired
    row uses its own episodes only (the values differ by point, so mixing them would show)."""
    from mcec.report.scaling import grid_paired

    index = []
    for radius, offset in ((30.0, 100.0), (10.0, 0.0)):
        runs = [("idle", "heuristic", None, [0.0] * 4),
                ("maddpg", "learned", 0, [offset + 1] * 4),
                ("maddpg", "learned", 1, [offset + 3] * 4)]
        for method, kind, seed, values in runs:
            run_id = f"{method}-{seed}-{int(radius)}"
            ev = tmp_path / run_id / "eval"
            ev.mkdir(parents=True)
            pd.DataFrame([{"layout": lay, "seed": s, "episode": e, "energy_delivered_j": v}
                          for (lay, s, e), v in zip(EPISODES, values, strict=True)]
                         ).to_csv(ev / "episodes.csv", index=False)
            index.append({"run_id": run_id, "method": method, "kind": kind, "seed": seed,
                          "status": "done", "path": str(tmp_path / run_id), "sweep": "g",
                          "charging.radius_m": radius})
    hyp = {"claim": "c", "metric": "energy_delivered_j", "baseline": "idle"}
    man = {"_key": "g", "grid": {"charging.radius_m": [30.0, 10.0]},
           "spec": {"hypothesis": hyp}}
    long = grid_paired(man, pd.DataFrame(index))
    vs_idle = long[(long["heuristic"] == "idle") & (long["metric"] == "energy_delivered_j")]
    got = dict(zip(vs_idle["point"], vs_idle["diff"], strict=True))
    assert got == pytest.approx({"charging.radius_m = 30": 102.0, "charging.radius_m = 10": 2.0})
    assert set(vs_idle["n_seeds"]) == {2} and set(vs_idle["n_episodes"]) == {4}
