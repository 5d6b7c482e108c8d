"""The harness: determinism, seed policy, consecutive episodes, time series, the run folder."""

from __future__ import annotations

import json
from pathlib import Path

import pandas as pd
import pytest

from mcec.config import load_env_config
from mcec.evaluation import (
    EVAL_SEED_BASE,
    TRAIN_SEED_LIMIT,
    check_train_seeds,
    eval_seeds,
    evaluate,
    write_run,
)
from mcec.evaluation.harness import TIMESERIES_COLUMNS
from mcec.policies import make_policy
from mcec.sim.core import EPISODE_METRICS

SHORT = {"scenario.episode_steps": 40}


def test_eval_seeds_are_fixed_and_disjoint_from_training() -> None:
    assert eval_seeds(3) == [EVAL_SEED_BASE, EVAL_SEED_BASE + 1, EVAL_SEED_BASE + 2]
    assert eval_seeds(2, start=5) == [EVAL_SEED_BASE + 5, EVAL_SEED_BASE + 6]
    assert min(eval_seeds(100)) >= TRAIN_SEED_LIMIT
    check_train_seeds(0, 64)
    check_train_seeds(TRAIN_SEED_LIMIT - 8, 8)
    with pytest.raises(ValueError, match="reserved for evaluation"):
        check_train_seeds(TRAIN_SEED_LIMIT - 8, 9)


@pytest.mark.parametrize("name", ["two-layer", "edf", "random"])
def test_evaluation_is_deterministic_for_a_seed_list(name: str) -> None:
    cfg = load_env_config("paper", SHORT)
    a = evaluate(make_policy(name), cfg, eval_seeds(3), episodes=2)
    b = evaluate(make_policy(name), cfg, eval_seeds(3), episodes=2)
    pd.testing.assert_frame_equal(a.episodes, b.episodes)
    pd.testing.assert_frame_equal(a.timeseries, b.timeseries)


def test_a_seed_gives_the_same_episodes_in_any_batch() -> None:
    cfg = load_env_config("paper", SHORT)
    seeds = eval_seeds(3)
    together = evaluate(make_policy("njnp"), cfg, seeds, episodes=2).episodes
    alone = evaluate(make_policy("njnp"), cfg, seeds[2:], episodes=2).episodes
    pd.testing.assert_frame_equal(together[together.seed == seeds[2]].reset_index(drop=True),
                                  alone)


def test_episodes_and_time_series_shapes() -> None:
    cfg = load_env_config("paper", SHORT)
    res = evaluate(make_policy("kmeans"), cfg, eval_seeds(2), episodes=3, timeseries_episodes=2)
    ep = res.episodes
    assert len(ep) == 6
    assert ep[["seed", "episode"]].values.tolist() == [
        [s, e] for s in eval_seeds(2) for e in range(3)]
    assert set(EPISODE_METRICS) <= set(ep.columns)
    assert (ep["length"] == 40).all()
    assert ep.groupby("seed")["avg_residual_energy_j"].nunique().min() == 3  # fresh episodes
    ts = res.timeseries
    assert len(ts) == 2 * 2 * 40
    assert ts.groupby(["seed", "episode"])["slot"].apply(list).map(
        lambda s: s == list(range(1, 41))).all()
    assert set(TIMESERIES_COLUMNS) <= set(ts.columns)
    # The time series agrees with the episode summary (eq. 2: average over slots).
    first = ts[(ts.seed == eval_seeds(2)[0]) & (ts.episode == 0)]
    assert first["avg_residual_energy_j"].mean() == pytest.approx(
        ep.loc[0, "avg_residual_energy_j"])


def test_run_folder_reads_back(tmp_path: Path) -> None:
    cfg = load_env_config("paper", SHORT)
    seeds = eval_seeds(2)
    results = [evaluate(make_policy(n), cfg, seeds) for n in ("njnp", "idle")]
    summary = write_run(tmp_path, results, cfg, seeds, episodes=1)
    assert load_env_config(tmp_path / "config.yaml") == cfg  # the resolved config is a preset
    ep = pd.read_csv(tmp_path / "episodes.csv")
    assert ep["controller"].tolist() == ["njnp", "njnp", "idle", "idle"]
    ts = pd.read_csv(tmp_path / "timeseries.csv")
    assert len(ts) == 2 * 2 * 40
    assert json.loads((tmp_path / "seeds.json").read_text())["seeds"] == seeds
    back = pd.read_csv(tmp_path / "summary.csv")
    assert back[["controller", "metric"]].equals(summary[["controller", "metric"]])
    timings = json.loads((tmp_path / "timings.json").read_text())
    assert set(timings) == {"njnp", "idle"}
