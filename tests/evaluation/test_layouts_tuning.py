"""Held-out node layouts and the tuner: disjoint seed ranges, and a tuner that never plays a
held-out seed or map (every play recorded through its ``evaluator``)."""

from __future__ import annotations

import json
from typing import Any

import pytest

from mcec.config import ConfigError, load_env_config
from mcec.evaluation import (
    LAYOUT_TEST_BASE,
    TRAIN_LAYOUT_LIMIT,
    TRAIN_SEED_LIMIT,
    eval_seeds,
    evaluate,
    evaluate_layouts,
    heldout_layouts,
    train_layouts,
)
from mcec.evaluation.seeds import (
    LAYOUT_VALIDATION_START,
    check_train_layout,
    is_test_layout,
    validation_layouts,
)
from mcec.evaluation.tuning import (
    Tuning,
    check_env,
    load_tuning,
    tune,
    write_tuning,
)
from mcec.policies import make_policy

SHORT = {"scenario.episode_steps": 10}


def test_layout_ranges_are_disjoint() -> None:
    train = set(train_layouts(TRAIN_LAYOUT_LIMIT))
    val = set(validation_layouts(50))
    test = set(heldout_layouts(1000))
    assert not train & val and not train & test and not val & test
    assert max(train) < TRAIN_LAYOUT_LIMIT <= LAYOUT_TEST_BASE == min(test)
    assert min(val) == LAYOUT_TEST_BASE + LAYOUT_VALIDATION_START > max(test)
    assert all(is_test_layout(x) for x in test | val) and not any(is_test_layout(x) for x in train)
    assert 0 in train  # the paper's fixed map is a training map


def test_training_refuses_a_test_layout() -> None:
    check_train_layout("fixed", 3)
    with pytest.raises(ValueError, match="layout_seed"):
        check_train_layout("fixed", LAYOUT_TEST_BASE + 2)


def test_evaluate_layouts_tags_every_episode() -> None:
    cfg = load_env_config("paper", SHORT)
    res = evaluate_layouts(make_policy("njnp"), cfg, eval_seeds(2), heldout_layouts(3))
    ep = res.episodes
    assert len(ep) == 2 * (3 + 1)
    assert (ep["layout_set"] == "fixed").sum() == 2
    assert sorted(ep.loc[ep["layout_set"] == "heldout", "layout"].unique()) == heldout_layouts(3)
    # a held-out map is a different map: the episodes differ from the fixed map's
    fixed = ep[ep["layout_set"] == "fixed"]["avg_residual_energy_j"].to_numpy()
    other = ep[ep["layout"] == LAYOUT_TEST_BASE]["avg_residual_energy_j"].to_numpy()
    assert not (fixed == other).all()
    with pytest.raises(ValueError, match="training layouts"):
        evaluate_layouts(make_policy("njnp"), cfg, eval_seeds(1), [1])


def test_tuner_plays_only_training_seeds_and_maps() -> None:
    played: list[tuple[int, int]] = []

    def recorder(policy: Any, cfg: Any, seeds: list[int], *args: Any, **kw: Any) -> Any:
        played.extend((int(cfg.scenario.layout_seed), int(s)) for s in seeds)
        return evaluate(policy, cfg, seeds, *args, **kw)

    cfg = load_env_config("paper", SHORT)
    chosen, table = tune(["njnp", "edf"], {"request_threshold": [0.9, 0.95]}, cfg,
                         num_seeds=3, num_layouts=2, evaluator=recorder)
    assert played, "the tuner played nothing"
    assert all(0 <= s < TRAIN_SEED_LIMIT and s < 3 for _, s in played)
    assert {lay for lay, _ in played} == {0, 1}
    assert not any(is_test_layout(lay) for lay, _ in played)
    assert len(played) == 2 * 2 * 2 * 3  # controllers x candidates x maps x seeds
    assert set(chosen) == {"njnp", "edf"}
    assert table.groupby("controller")["chosen"].sum().tolist() == [1, 1]
    best = table[table["chosen"]].set_index("controller")
    for name in ("njnp", "edf"):
        rows = table[table["controller"] == name]
        assert best.loc[name, "mean"] == rows["mean"].max()
        assert chosen[name]["request_threshold"] == \
            json.loads(best.loc[name, "params"])["request_threshold"]


def test_tuner_records_invalid_candidates_and_minimises_deaths() -> None:
    cfg = load_env_config("paper", SHORT)
    chosen, table = tune(["njnp"], {"request_threshold": [0.9, 1.0]}, cfg, metric="dead_nodes",
                         num_seeds=1, num_layouts=1)
    bad = table[table["n"] == 0]
    assert len(bad) == 1 and bad["note"].iloc[0]  # threshold 1.0 is not below target_level
    assert chosen["njnp"]["request_threshold"] == 0.9
    with pytest.raises(ConfigError, match="--metric"):
        tune(["njnp"], {}, cfg, metric="nope", num_seeds=1, num_layouts=1)
    with pytest.raises(ConfigError, match="--param"):
        tune(["njnp"], {"n_init": [1]}, cfg, num_seeds=1, num_layouts=1)


def test_tuning_file_round_trip_and_env_check(tmp_path: Any) -> None:
    cfg = load_env_config("paper", SHORT)
    t = Tuning(metric="avg_residual_energy_j", direction="max", preset="paper", overrides=SHORT,
               env=cfg.model_dump(mode="json"), seeds=[0], layouts=[0], episodes=1,
               grid={"request_threshold": [0.95]},
               controllers={"njnp": {"request_threshold": 0.95}})
    write_tuning(tmp_path / "t.yaml", t)
    back = load_tuning(tmp_path / "t.yaml")
    assert back == t and (tmp_path / "t.csv").is_file()
    check_env(back, load_env_config(cfg, {"scenario.layout_seed": LAYOUT_TEST_BASE}), "x")
    with pytest.raises(ConfigError, match="num_nodes"):
        check_env(back, load_env_config(cfg, {"scenario.num_nodes": 20}), "x")
    (tmp_path / "bad.yaml").write_text("kind: other\n")
    with pytest.raises(ConfigError, match=r"bad\.yaml"):
        load_tuning(tmp_path / "bad.yaml")


def test_tune_then_evaluate_tuned_from_the_command_line(
        tmp_path: Any, capsys: pytest.CaptureFixture[str]) -> None:
    from mcec.cli import main

    short = ["--set", "scenario.episode_steps=10"]
    tuning = tmp_path / "t.yaml"
    assert main(["tune", "--controller", "njnp", "--param", "request_threshold=0.9,0.95",
                 "--seeds", "2", "--layouts", "2", "--no-progress", "--out", str(tuning),
                 *short]) == 0
    assert "tuning file" in capsys.readouterr().out
    t = load_tuning(tuning)
    assert t.seeds == [0, 1] and t.layouts == [0, 1] and len(t.table) == 2
    out = tmp_path / "ev"
    assert main(["evaluate", "--controller", "njnp", "--tuned", str(tuning), "--layouts", "2",
                 "--seeds", "3", "--no-progress", "--out", str(out), *short]) == 0
    text = capsys.readouterr().out
    assert "2 held-out layouts x 3 seeds" in text and "over 6 episodes" in text
    import pandas as pd

    ep = pd.read_csv(out / "episodes.csv")
    assert ep.groupby("controller").size().to_dict() == {"njnp": 6, "njnp-tuned": 6}
    assert set(ep["layout_set"]) == {"heldout"}
    # bad input: one line naming the flag or the file
    assert main(["tune", "--controller", "njnp", "--param", "request_threshold", *short]) == 2
    assert "--param" in capsys.readouterr().err
    assert main(["evaluate", "--controller", "njnp", "--tuned", str(tuning), "--seeds", "1",
                 "--no-progress", "--out", str(out), "--set", "scenario.episode_steps=12"]) == 2
    assert "tuned on another environment" in capsys.readouterr().err
