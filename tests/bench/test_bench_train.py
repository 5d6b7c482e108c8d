"""The training benchmark's measuring tools: turn-taking rates, the FLOP count."""

from __future__ import annotations

import pytest
import torch
from torch import Tensor

from mcec.algos import NetworkConfig, TrainConfig
from mcec.algos.learner import Learner
from mcec.algos.networks import StackedLinear, StackedMLP
from mcec.algos.vecenv import AgentSpec
from mcec.bench.timing import rates
from mcec.bench.train import random_batch, update_flops


def test_rates_take_turns() -> None:
    order: list[str] = []
    r = rates({"a": lambda: order.append("a"), "b": lambda: order.append("b")}, 0.02, turn=0.005)
    assert set(r) == {"a", "b"} and all(v > 0 for v in r.values())
    runs = [k for i, k in enumerate(order[10:]) if i == 0 or order[10 + i - 1] != k]
    assert len(runs) >= 4  # a, b, a, b, ...: interleaved, not one after the other


def _out_of_place_linear(self: StackedLinear, x: Tensor) -> Tensor:
    assert self.bias is not None
    return torch.baddbmm(self.bias, x, self.weight)


def _out_of_place_mlp(self: StackedMLP, x: Tensor, extra: Tensor | None = None,
                      extra2: tuple[Tensor, Tensor] | None = None) -> Tensor:
    for i, layer in enumerate(self.layers):
        h = _out_of_place_linear(layer, x)
        if i == 0 and self.extra is not None:
            h = torch.baddbmm(h, extra, self.extra.weight)
            if extra2 is not None:
                h = torch.baddbmm(h, *extra2)
        x = self.act(h)
    return _out_of_place_linear(self.out, x)


def test_flop_count_includes_in_place_products(monkeypatch: pytest.MonkeyPatch) -> None:
    """The in-place layers (and the narrow layers' transposed products, written with
    ``out=``) count the same products as out-of-place baddbmm layers."""
    spec = AgentSpec(num_agents=3, obs_dim=7, act_dim=3, state_dim=5)
    cfg = TrainConfig(network=NetworkConfig(actor_hidden=(16, 8), critic_hidden=(16, 8)))
    batch = random_batch(spec, 32, torch.Generator().manual_seed(0))
    fast = update_flops(Learner(cfg, spec, torch.Generator().manual_seed(1)), batch)
    monkeypatch.setattr(StackedLinear, "forward", _out_of_place_linear)
    monkeypatch.setattr(StackedMLP, "forward", _out_of_place_mlp)
    ref = update_flops(Learner(cfg, spec, torch.Generator().manual_seed(1)), batch)
    # except the critics' value layers (8 -> 1): the input gradient of each, in the critic and
    # the actor step, is a broadcast multiply there, not a product: 2 x 2 G B h flops fewer
    assert fast == ref - 2 * (2 * 3 * 32 * 8) > 0
