"""`mcec bench train --against torchrl` at toy sizes: each measurement runs and is positive, and
TorchRL's MADDPG update does learn (its parameters and targets move)."""

from __future__ import annotations

import torch

from mcec.algos.config import TrainConfig
from mcec.bench.torchrl import TorchRLMADDPG, env_rates, mappo_rates
from mcec.bench.train import PAPER_SPEC


def test_torchrl_maddpg_update_moves_actor_critic_and_targets() -> None:
    m = TorchRLMADDPG(TrainConfig(), PAPER_SPEC, torch.Generator().manual_seed(0))
    before = m.loss.state_dict()
    before = {k: v.clone() for k, v in before.items()}
    m.update()
    after = m.loss.state_dict()
    moved = {k for k in before if not torch.equal(before[k], after[k])}
    assert any("actor_network" in k for k in moved)
    assert any(k.startswith("value_network") for k in moved)
    assert any("target_value_network" in k for k in moved)


def test_env_and_mappo_rates_at_toy_sizes() -> None:
    e = env_rates(0.05, num_envs=4)
    assert e["vec"] > 0 and e["torchrl"] > 0
    p = mappo_rates(num_envs=4, steps=3, rounds=1)
    assert p["loop"] > 0 and p["collect"] > 0
