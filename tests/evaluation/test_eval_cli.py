"""``mcec evaluate`` end to end with a tiny budget."""

from __future__ import annotations

import sys
from pathlib import Path

import pandas as pd
import pytest
import yaml

from mcec.cli import main

TINY = ["--seeds", "2", "--set", "scenario.episode_steps=25", "--no-progress"]


def test_evaluate_one_controller_writes_a_run_folder(tmp_path: Path,
                                                      capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "run"
    rc = main(["evaluate", "--controller", "njnp", *TINY, "--set",
               "controller.request_threshold=0.6", "--out", str(out)])
    assert rc == 0
    text = capsys.readouterr().out
    assert "Survival rate (%)" in text and "Cumulative reward" in text and "njnp" in text
    cfg = yaml.safe_load((out / "config.yaml").read_text())
    assert cfg["env"]["scenario"]["episode_steps"] == 25
    assert cfg["evaluation"]["controllers"]["njnp"]["request_threshold"] == 0.6
    for f in ("episodes.csv", "timeseries.csv", "summary.csv", "seeds.json", "timings.json"):
        assert (out / f).is_file()


def test_same_command_same_numbers(tmp_path: Path) -> None:
    for d in ("a", "b"):
        assert main(["evaluate", "--controller", "two-layer", *TINY,
                     "--out", str(tmp_path / d)]) == 0
    a, b = (pd.read_csv(tmp_path / d / "episodes.csv") for d in ("a", "b"))
    pd.testing.assert_frame_equal(a, b)


def test_all_compares_every_heuristic(tmp_path: Path) -> None:
    from mcec.policies.heuristics import BASELINES

    rc = main(["evaluate", "--controller", "all", *TINY, "--set", "controller.target_level=0.95",
               "--set", "controller.two-layer.period_slots=5", "--out", str(tmp_path)])
    assert rc == 0
    ep = pd.read_csv(tmp_path / "episodes.csv")
    assert list(dict.fromkeys(ep["controller"])) == list(BASELINES)
    ctl = yaml.safe_load((tmp_path / "config.yaml").read_text())["evaluation"]["controllers"]
    assert ctl["njnp"]["target_level"] == 0.95 and ctl["two-layer"]["period_slots"] == 5
    assert ctl["idle"] == {}


@pytest.mark.parametrize("bad", [
    ["--controller", "njnp", "--set", "controller.bogus=1"],
    ["--controller", "all", "--set", "controller.bogus=1"],
    ["--controller", "nope"],
    ["--controller", "njnp", "--set", "scenario.num_node=3"],
])
def test_bad_arguments_are_reported(bad: list[str], tmp_path: Path,
                                    capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["evaluate", *bad, *TINY, "--out", str(tmp_path)]) == 2
    assert "mcec:" in capsys.readouterr().err


def test_policy_without_the_trainers_package_says_so(monkeypatch: pytest.MonkeyPatch,
                                                     tmp_path: Path,
                                                     capsys: pytest.CaptureFixture[str]) -> None:
    monkeypatch.setitem(sys.modules, "mcec.algos.policy", None)  # as if it were not installed
    rc = main(["evaluate", "--policy", str(tmp_path), *TINY, "--out", str(tmp_path / "o")])
    assert rc == 2
    assert "mcec.algos.policy" in capsys.readouterr().err
