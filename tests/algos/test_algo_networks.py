"""The batched networks equal a per-agent loop of ordinary modules, numerically."""

from __future__ import annotations

import pytest
import torch
from torch import nn

from mcec.algos.networks import AgentMLP, StackedMLP


def per_agent_modules(net: StackedMLP) -> list[nn.Sequential]:
    """Copy each stacked slice g into an ordinary nn.Sequential of nn.Linear + ReLU."""
    mods = []
    layers = [*net.layers, net.out]
    for g in range(net.groups):
        seq: list[nn.Module] = []
        for i, layer in enumerate(layers):
            lin = nn.Linear(layer.weight.shape[1], layer.weight.shape[2])
            with torch.no_grad():
                lin.weight.copy_(layer.weight[g].T)
                lin.bias.copy_(layer.bias[g, 0])
            seq.append(lin)
            if i < len(layers) - 1:
                seq.append(nn.ReLU())
        mods.append(nn.Sequential(*seq))
    return mods


def test_stacked_mlp_equals_per_agent_loop() -> None:
    gen = torch.Generator().manual_seed(0)
    net = StackedMLP(3, 7, (16, 8), 2, "relu", 3e-3, gen)
    x = torch.randn(3, 5, 7, generator=gen)
    loop = torch.stack([m(x[g]) for g, m in enumerate(per_agent_modules(net))])
    torch.testing.assert_close(net(x), loop, rtol=1e-6, atol=1e-6)


def test_gradients_equal_per_agent_loop() -> None:
    gen = torch.Generator().manual_seed(1)
    net = StackedMLP(3, 6, (8,), 1, "relu", 0.1, gen)
    mods = per_agent_modules(net)
    x = torch.randn(3, 4, 6, generator=gen)
    net(x).pow(2).sum().backward()
    for g, m in enumerate(mods):
        m(x[g]).pow(2).sum().backward()
        torch.testing.assert_close(net.layers[0].weight.grad[g], m[0].weight.grad.T)
        torch.testing.assert_close(net.out.bias.grad[g, 0], m[2].bias.grad)


def test_shared_input_broadcasts_to_every_agent() -> None:
    """A (B, in) input (centralized critic) equals passing the same rows to each agent."""
    gen = torch.Generator().manual_seed(2)
    net = AgentMLP(3, 5, (8,), 1, heads=2, generator=gen)
    x = torch.randn(4, 5, generator=gen)
    torch.testing.assert_close(net(x), net(x.unsqueeze(0).expand(3, -1, -1)))
    assert net(x).shape == (2, 3, 4, 1)


@pytest.mark.parametrize("heads", [1, 2])
def test_parameter_sharing_uses_agent_id(heads: int) -> None:
    gen = torch.Generator().manual_seed(3)
    net = AgentMLP(3, 5, (8,), 2, heads=heads, shared=True, final_init=1.0, generator=gen)
    assert net.net.groups == heads
    x = torch.randn(4, 5, generator=gen).unsqueeze(0).expand(3, -1, -1)
    out = net(x)
    assert out.shape == (heads, 3, 4, 2)
    assert not torch.allclose(out[:, 0], out[:, 1])  # same input, different agent id
    ids = torch.eye(3)[1].expand(4, 3)
    manual = net.net(torch.cat([x[1], ids], 1).unsqueeze(0).expand(heads, -1, -1))
    torch.testing.assert_close(out[:, 1], manual)


def test_two_input_first_layer_equals_layer_on_concatenation() -> None:
    gen = torch.Generator().manual_seed(4)
    net = StackedMLP(2, 5, (8,), 1, "relu", 0.5, gen, extra_dim=3)
    x, e = torch.randn(2, 4, 5, generator=gen), torch.randn(2, 4, 3, generator=gen)
    assert net.extra is not None and net.layers[0].bias is not None
    w = torch.cat([net.layers[0].weight, net.extra.weight], dim=1)
    h = torch.relu(torch.baddbmm(net.layers[0].bias, torch.cat([x, e], 2), w))
    torch.testing.assert_close(net(x, e), net.out(h))
