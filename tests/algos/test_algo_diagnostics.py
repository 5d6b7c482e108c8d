"""Training diagnostics: the critic's values against realised returns, and the charging
metrics in eval.csv (issue 28)."""

from __future__ import annotations

import csv
import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import torch
from algos_helpers import tiny_cfg

from mcec.algos import Trainer, bssn_factory
from mcec.algos.diagnostics import discounted_returns, horizon, q_calibration
from mcec.config import EnvConfig


def test_discounted_returns_by_hand() -> None:
    g = discounted_returns(np.array([[1.0], [2.0], [3.0]]), 0.5)
    np.testing.assert_allclose(g[:, 0], [1 + 0.5 * 2 + 0.25 * 3, 2 + 0.5 * 3, 3.0])


def test_horizon_is_where_the_weight_falls_below_one_percent() -> None:
    assert horizon(0.95) == 90
    assert 0.95**90 < 0.01 < 0.95**89


class ConstantCritic:
    """A learner stand-in: hover actions, and a critic that says ``value`` everywhere."""

    device = "cpu"

    def __init__(self, value: float, m: int) -> None:
        self.value, self.m = value, m

    def act(self, obs: np.ndarray) -> np.ndarray:
        return np.zeros((*obs.shape[:2], 3))

    def critic_input(self, obs: torch.Tensor, actions: torch.Tensor, state: Any) -> tuple[Any, ...]:
        return (obs.shape[1],)

    def critic(self, w: int) -> torch.Tensor:
        return torch.full((1, self.m, w), self.value)


def test_q_calibration_against_the_played_returns(env_cfg: EnvConfig) -> None:
    seeds, gamma = [5, 6], 0.9
    make = bssn_factory(env_cfg)
    out = q_calibration(ConstantCritic(3.0, 3), make(2), seeds, gamma,  # type: ignore[arg-type]
                        0.0, env_cfg.scenario.episode_steps)
    # The same episodes stepped here: 20 slots < the horizon, so every step counts.
    env = make(2)
    env.reset(seed=seeds)
    rewards = np.stack([env.step(np.zeros((2, 3, 3)))[1] for _ in range(20)])  # (T, B, M)
    want = np.mean([[sum(gamma**k * rewards[t + k, b, j] for k in range(20 - t))
                     for t in range(20)] for b in range(2) for j in range(3)])
    assert out["q_eval"] == pytest.approx(3.0)
    assert out["return_eval"] == pytest.approx(want, rel=1e-12)
    assert out["q_gap"] == pytest.approx(3.0 - want, rel=1e-12)


def test_eval_csv_carries_the_diagnostics(tmp_path: Path, env_cfg: EnvConfig) -> None:
    tr = Trainer(tiny_cfg(episodes=4, eval_interval=4), bssn_factory(env_cfg), tmp_path / "run",
                 env_cfg)
    tr.train()
    rows = list(csv.DictReader((tmp_path / "run" / "eval.csv").open()))
    assert rows
    for r in rows:
        q, g = float(r["q_eval"]), float(r["return_eval"])
        assert math.isfinite(q) and math.isfinite(g)
        assert float(r["q_gap"]) == pytest.approx(q - g, abs=1e-9)
        assert 0.0 <= float(r["charging_slot_fraction"]) <= 1.0
        assert float(r["needy_distance_m"]) >= 0.0
    train = list(csv.DictReader((tmp_path / "run" / "metrics.csv").open()))
    assert {"charging_slot_fraction", "needy_distance_m"} <= set(train[0])
