"""The hand-written backward passes (mcec.algos.backprop) against a hand computation and
against autograd through StackedMLP.forward."""

from __future__ import annotations

import pytest
import torch
from torch import nn

from mcec.algos import NetworkConfig, TrainConfig
from mcec.algos.backprop import mlp_backward, mlp_forward
from mcec.algos.learner import Learner
from mcec.algos.networks import StackedMLP
from mcec.algos.vecenv import AgentSpec
from mcec.bench.train import random_batch

SPEC = AgentSpec(num_agents=3, obs_dim=7, act_dim=3, state_dim=5)


def _set(p: torch.Tensor, *values: float) -> None:
    with torch.no_grad():
        p.copy_(torch.tensor(values, dtype=p.dtype).view(p.shape))


def test_one_unit_network_by_hand() -> None:
    """f(x) = w2 relu(w1 x + b1) + b2 at x = 2, w1 = 3, b1 = -1, w2 = 0.5, b2 = 0.25:
    pre-activation 5, f = 2.75; df/dw2 = 5, df/db2 = 1, df/dw1 = 0.5 * 2, df/db1 = 0.5,
    df/dx = 0.5 * 3."""
    net = StackedMLP(1, 1, (1,), 1, "relu", 1.0, torch.Generator().manual_seed(0)).double()
    _set(net.layers[0].weight, 3.0)
    _set(net.layers[0].bias, -1.0)
    _set(net.out.weight, 0.5)
    _set(net.out.bias, 0.25)
    x = torch.tensor([[[2.0]]], dtype=torch.float64)
    with torch.no_grad():
        out, tape = mlp_forward(net, x)
        grads = mlp_backward(net, tape, torch.ones_like(out), x=True)
    assert out.item() == 2.75
    assert net.out.weight.grad.item() == 5.0 and net.out.bias.grad.item() == 1.0
    assert net.layers[0].weight.grad.item() == 1.0 and net.layers[0].bias.grad.item() == 0.5
    assert grads.x is not None and grads.x.item() == 1.5
    # the unit switched off (pre-activation < 0): nothing reaches the first layer
    with torch.no_grad():
        out, tape = mlp_forward(net, -x)
        grads = mlp_backward(net, tape, torch.ones_like(out), x=True)
    assert out.item() == 0.25 and net.layers[0].weight.grad.item() == 0.0
    assert grads.x is not None and grads.x.item() == 0.0


@pytest.mark.parametrize("activation", ["relu", "tanh"])
@pytest.mark.parametrize("hidden", [(10,), (18, 12), (8, 20, 6)])
@pytest.mark.parametrize("out_dim", [1, 3, 16])
def test_forward_and_gradients_equal_autograd(activation: str, hidden: tuple[int, ...],
                                              out_dim: int) -> None:
    """Values bit for bit; every parameter's and input's gradient as autograd's, with and
    without the first layer's two extra inputs, narrow (under 16) and wide outputs."""
    gen = torch.Generator().manual_seed(1)
    g, b, d, e, e2 = 3, 5, 6, 4, 2
    net = StackedMLP(g, d, hidden, out_dim, activation, 0.5, gen, extra_dim=e).double()
    x = torch.randn(g, b, d, generator=gen, dtype=torch.float64, requires_grad=True)
    ex = torch.randn(g, b, e, generator=gen, dtype=torch.float64, requires_grad=True)
    own = torch.randn(g, b, e2, generator=gen, dtype=torch.float64, requires_grad=True)
    w_own = torch.randn(g, e2, hidden[0], generator=gen, dtype=torch.float64)
    up = torch.randn(g, b, out_dim, generator=gen, dtype=torch.float64)
    params = list(net.parameters())

    # parameters, x and the second input
    want_out = net(x, ex)
    want = torch.autograd.grad(want_out, [x, ex, *params], up)
    with torch.no_grad():
        out, tape = mlp_forward(net, x, ex)
        got = mlp_backward(net, tape, up, x=True, extra=True)
    assert torch.equal(out, want_out)
    torch.testing.assert_close(got.x, want[0], rtol=1e-12, atol=1e-14)
    torch.testing.assert_close(got.extra, want[1], rtol=1e-12, atol=1e-14)
    for p, w in zip(params, want[2:], strict=True):
        assert p.grad is not None and p.grad.is_contiguous()
        torch.testing.assert_close(p.grad, w, rtol=1e-12, atol=1e-14)

    # the correction input of eq. 24 (frozen network: inputs' gradients only)
    want_out = net(x, ex, (own, w_own))
    want = torch.autograd.grad(want_out, [ex, own], up)
    with torch.no_grad():
        out, tape = mlp_forward(net, x, ex, (own, w_own))
        got = mlp_backward(net, tape, up, params=False, extra=True, extra2=True)
    assert torch.equal(out, want_out)
    assert got.x is None
    torch.testing.assert_close(got.extra, want[0], rtol=1e-12, atol=1e-14)
    torch.testing.assert_close(got.extra2, want[1], rtol=1e-12, atol=1e-14)


def test_first_groups_only() -> None:
    """A forward of the first networks (a critic's first head) equals the full forward's rows
    and passes gradients to its inputs; parameter gradients need every network."""
    gen = torch.Generator().manual_seed(2)
    net = StackedMLP(6, 4, (8, 8), 1, "relu", 0.5, gen, extra_dim=3).double()
    x = torch.randn(6, 5, 4, generator=gen, dtype=torch.float64)
    ex = torch.randn(6, 5, 3, generator=gen, dtype=torch.float64, requires_grad=True)
    up = torch.randn(3, 5, 1, generator=gen, dtype=torch.float64)
    full = net(x, ex)
    want = torch.autograd.grad(full[:3], ex, up)[0][:3]
    with torch.no_grad():
        out, tape = mlp_forward(net, x[:3], ex[:3], groups=3)
        got = mlp_backward(net, tape, up, params=False, extra=True)
        assert torch.equal(out, full[:3])
        torch.testing.assert_close(got.extra, want, rtol=1e-12, atol=1e-14)
        with pytest.raises(ValueError, match="all networks"):
            mlp_backward(net, tape, up)


def test_unsupported_activation_is_refused() -> None:
    net = StackedMLP(2, 3, (4,), 1, "elu", 0.5, torch.Generator().manual_seed(0))
    with pytest.raises(ValueError, match="elu"):
        mlp_forward(net, torch.zeros(2, 1, 3))


def _learner(**kw: object) -> Learner:
    net = {"actor_hidden": (16, 12)}
    net |= {k: kw.pop(k) for k in ("activation", "share_parameters", "actor_hidden") if k in kw}
    kw.setdefault("hand_backward", True)  # opt-in
    cfg = TrainConfig(network=NetworkConfig(**net), **kw)  # type: ignore[arg-type]
    return Learner(cfg, SPEC, torch.Generator().manual_seed(0))


@pytest.mark.parametrize(("kw", "applies"), [
    ({}, True),
    ({"algo": "matd3"}, True),
    ({"algo": "iddpg", "activation": "tanh"}, True),
    ({"critic_input": "state"}, True),
    ({"bc_alpha": 2.5}, True),
    ({"activation": "elu"}, False),
    ({"share_parameters": True}, False),
    ({"hand_backward": False}, False),
    ({"actor_hidden": ()}, False),
])
def test_where_the_hand_backward_applies(kw: dict, applies: bool) -> None:
    assert _learner(**dict(kw)).by_hand is applies


def test_hooks_make_the_learner_use_the_modules() -> None:
    """The hand-written passes call neither the modules nor autograd; with a module hook on
    one of the four networks or inside one, or a gradient hook on a trained parameter, the
    update goes through them, so the hook runs."""
    lr = _learner()
    assert lr._hand()
    calls: list[int] = []
    handle = lr.critic.register_forward_hook(lambda *_: calls.append(1))
    assert not lr._hand()
    lr.update(random_batch(SPEC, 8, torch.Generator().manual_seed(1)))
    assert calls  # the critic step and the actor step called it
    handle.remove()
    assert lr._hand()
    pre = nn.modules.module.register_module_forward_pre_hook(lambda *_: None)
    try:
        assert not lr._hand()
    finally:
        pre.remove()
    inner = lr.actor.mlp.register_forward_pre_hook(lambda *_: calls.append(2))
    assert not lr._hand()  # a hook inside a network counts too
    lr.update(random_batch(SPEC, 8, torch.Generator().manual_seed(3)))
    assert 2 in calls
    inner.remove()
    assert lr._hand()
    grads: list[torch.Tensor] = []
    tensor_hook = lr.actor.mlp.net.out.weight.register_hook(lambda g: grads.append(g))
    assert not lr._hand()
    lr.update(random_batch(SPEC, 8, torch.Generator().manual_seed(2)))
    assert grads  # autograd ran the actor's backward
    tensor_hook.remove()
    assert lr._hand()


def test_no_hidden_layer_actor_trains_through_autograd() -> None:
    lr = _learner(actor_hidden=())
    assert not lr.by_hand
    lr.update(random_batch(SPEC, 8, torch.Generator().manual_seed(4)))
