"""keep_best: the validation-selected checkpoint is written, loaded by default, and ignored by
resume and the keep-k rotation."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pandas as pd
import pytest
import torch
from algos_helpers import tiny_cfg

from mcec.algos import Trainer, bssn_factory, load_policy
from mcec.algos.checkpoint import BEST, list_checkpoints, load_checkpoint
from mcec.algos.policy import actor_from_payload
from mcec.algos.trainer import selection_score
from mcec.config import EnvConfig


def test_selection_prefers_survival_then_energy() -> None:
    a = selection_score({"survival_rate": 0.9, "avg_residual_energy_j": 100.0})
    b = selection_score({"survival_rate": 0.8, "avg_residual_energy_j": 700.0})
    c = selection_score({"survival_rate": 0.9, "avg_residual_energy_j": 150.0})
    assert c > a > b
    assert selection_score({"episode_reward": -3.0}) > selection_score({"episode_reward": -4.0})


def test_best_checkpoint_is_the_best_validation(tmp_path: Path, env_cfg: EnvConfig,
                                                monkeypatch: Any) -> None:
    scores = iter([0.5, 0.8, 0.7, 0.6])  # the evaluations' survival rates, in order

    def fake_eval(policy: Any, cfg: Any, seeds: Any) -> dict[str, float]:
        return {"survival_rate": next(scores), "avg_residual_energy_j": 1.0}

    monkeypatch.setattr("mcec.algos.loop.evaluate_bssn", fake_eval)
    tr = Trainer(tiny_cfg(episodes=8, eval_interval=2, checkpoint_interval=2, keep_best=True,
                          keep_checkpoints=1), bssn_factory(env_cfg), tmp_path / "run", env_cfg)
    tr.train()
    best = tr.run_dir / "checkpoints" / BEST
    assert best.is_file()
    payload = load_checkpoint(best)
    assert payload["counters"]["episodes"] == 4  # the second evaluation, 0.8
    assert payload["buffer"] is None
    assert [p.name for p in list_checkpoints(best.parent)] == ["ckpt-00000008.pt"]
    assert tr.best_episode == 4
    policy = load_policy(tr.run_dir)  # the run folder -> best.pt, not the newest ckpt
    want, _, _ = actor_from_payload(payload)
    final, _, _ = actor_from_payload(load_checkpoint(list_checkpoints(best.parent)[-1]))
    got = policy.actor.state_dict()
    assert all(torch.equal(got[k], v) for k, v in want.state_dict().items())
    assert not all(torch.equal(got[k], v) for k, v in final.state_dict().items())
    assert Trainer.resume(tr.run_dir).episodes == 8  # resume takes the newest ckpt, not best
    ev = pd.read_csv(tr.run_dir / "eval.csv")
    assert list(ev["survival_rate"]) == pytest.approx([0.5, 0.8, 0.7, 0.6])
