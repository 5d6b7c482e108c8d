"""The update's fast paths compute what the plain autograd formulation computes.

The reference below is the learner as it was before the throughput work: autograd through
out-of-place ``baddbmm`` layers and activations, ``expand``/``reshape`` rows, the per-parameter
``pow().sum()`` clip and ``Optimizer.step()``. Each test runs a few updates both ways on a small
random problem and compares every parameter and optimizer state.
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager

import pytest
import torch
from torch import Tensor, nn

import mcec.algos.flat as flat_mod
import mcec.algos.learner as learner_mod
from mcec.algos import NetworkConfig, TrainConfig
from mcec.algos.buffer import Batch
from mcec.algos.flat import fused_adam_step
from mcec.algos.learner import Learner, clip_grad_per_network
from mcec.algos.networks import AgentMLP, StackedLinear, StackedMLP
from mcec.algos.vecenv import AgentSpec
from mcec.bench.train import random_batch

SPEC = AgentSpec(num_agents=3, obs_dim=7, act_dim=3, state_dim=5)


# ----------------------------------------------------------------------------- the reference
def _ref_linear(self: StackedLinear, x: Tensor) -> Tensor:
    if self.bias is None:
        return torch.bmm(x, self.weight)
    return torch.baddbmm(self.bias, x, self.weight)


def _ref_mlp(self: StackedMLP, x: Tensor, extra: Tensor | None = None,
             extra2: tuple[Tensor, Tensor] | None = None) -> Tensor:
    assert extra2 is None  # the reference builds eq. 24's mixed actions (_ref_actor_values)
    for i, layer in enumerate(self.layers):
        h = _ref_linear(layer, x)
        if i == 0 and self.extra is not None:
            assert extra is not None
            h = torch.baddbmm(h, extra, self.extra.weight)
        x = self.act(h)
    return _ref_linear(self.out, x)


def _ref_rows(self: AgentMLP, x: Tensor, with_id: bool) -> Tensor:
    m, k = self.m, self.k
    if x.dim() == 2:
        x = x.unsqueeze(0).expand(m, -1, -1)
    b = x.shape[1]
    if self.shared:
        if with_id:
            x = torch.cat([x, self.agent_id.unsqueeze(1).expand(m, b, m)], dim=2)
        return x.reshape(1, m * b, -1).expand(k, -1, -1)
    return x.unsqueeze(0).expand(k, -1, -1, -1).reshape(k * m, b, -1)


def _ref_clip(params: list[nn.Parameter], max_norm: float) -> Tensor:
    grads = [p.grad for p in params if p.grad is not None]
    norm = torch.stack([g.pow(2).flatten(1).sum(1) for g in grads]).sum(0).sqrt()
    scale = (max_norm / (norm + 1e-6)).clamp(max=1.0)
    for g in grads:
        g.mul_(scale.view(-1, *([1] * (g.dim() - 1))))
    return norm


def _ref_actor_values(self: Learner, batch: Batch, mu: Tensor) -> Tensor:
    # eq. 24 on the M mixed joint actions, built explicitly
    return self.critic(*self.actor_critic_input(batch.obs, batch.actions, mu, batch.state))[0]


@contextmanager
def reference(monkeypatch: pytest.MonkeyPatch) -> Iterator[None]:
    with monkeypatch.context() as mp:
        mp.setattr(StackedLinear, "forward", _ref_linear)
        mp.setattr(StackedMLP, "forward", _ref_mlp)
        mp.setattr(AgentMLP, "_rows", _ref_rows)
        mp.setattr(learner_mod, "clip_grad_per_network", _ref_clip)
        mp.setattr(flat_mod, "fused_adam_step", lambda opt: opt.step())
        mp.setattr(Learner, "_params", lambda self, net: list(net.parameters()))
        mp.setattr(Learner, "_actor_values", _ref_actor_values)
        mp.setattr(Learner, "hand_backward_applies", lambda self: False)  # autograd throughout
        yield


# ----------------------------------------------------------------------------- helpers
def _cfg(activation: str = "relu", shared: bool = False, **kw: object) -> TrainConfig:
    net = NetworkConfig(actor_hidden=(16, 12), critic_hidden=(16, 12), final_layer_init=0.3,
                        activation=activation, share_parameters=shared)  # type: ignore[arg-type]
    kw.setdefault("hand_backward", True)  # the opt-in fast path, against the reference
    return TrainConfig(network=net, **kw)  # type: ignore[arg-type]


def _run(c: TrainConfig, dtype: torch.dtype, updates: int) -> tuple[Learner, list[dict]]:
    lr = Learner(c, SPEC, torch.Generator().manual_seed(0))
    for net in (lr.actor, lr.critic, lr.actor_target, lr.critic_target):
        net.to(dtype)
    gen = torch.Generator().manual_seed(7)
    outs = []
    for _ in range(updates):
        b = random_batch(SPEC, 32, gen)
        if c.critic_input == "state":  # global states for the critics
            b = b._replace(state=torch.rand(32, SPEC.state_dim, generator=gen),
                           next_state=torch.rand(32, SPEC.state_dim, generator=gen))
        b = b._replace(**{f: getattr(b, f).to(dtype) for f in b._fields
                          if getattr(b, f) is not None})
        outs.append(lr.update(b))
    return lr, outs


def _assert_same_learners(a: Learner, b: Learner, rtol: float, atol: float) -> None:
    for name in ("actor", "critic", "actor_target", "critic_target"):
        sa, sb = getattr(a, name).state_dict(), getattr(b, name).state_dict()
        for k in sa:
            torch.testing.assert_close(sa[k], sb[k], rtol=rtol, atol=atol, msg=f"{name}.{k}")
    for name in ("actor_opt", "critic_opt"):
        sa, sb = getattr(a, name).state_dict(), getattr(b, name).state_dict()
        assert sa["param_groups"] == sb["param_groups"]
        for i in sa["state"]:
            for k in ("step", "exp_avg", "exp_avg_sq"):
                torch.testing.assert_close(sa["state"][i][k], sb["state"][i][k], rtol=rtol,
                                           atol=atol, msg=f"{name}[{i}].{k}")


CASES = [
    pytest.param({}, id="maddpg-relu"),
    pytest.param({"algo": "matd3", "policy_delay": 2}, id="matd3-twin-smoothing"),
    pytest.param({"algo": "iddpg", "activation": "tanh"}, id="iddpg-tanh"),
    pytest.param({"shared": True, "activation": "tanh", "algo": "matd3"}, id="shared-matd3"),
    pytest.param({"activation": "elu"}, id="elu-out-of-place"),
    pytest.param({"grad_clip_norm": None}, id="no-clip"),
    pytest.param({"bc_alpha": 2.5}, id="td3bc-term"),
    pytest.param({"critic_input": "state", "algo": "matd3"}, id="state-critics-twin"),
    pytest.param({"algo": "iddpg", "bc_alpha": 1.0}, id="local-td3bc"),
]


# ----------------------------------------------------------------------------- the tests
@pytest.mark.parametrize("case", CASES)
def test_update_equals_reference_float64(case: dict, monkeypatch: pytest.MonkeyPatch) -> None:
    case = dict(case)
    activation, shared = case.pop("activation", "relu"), case.pop("shared", False)
    c = _cfg(activation, shared, **case)
    fast, fast_out = _run(c, torch.float64, 5)
    # the hand-written backward (mcec.algos.backprop) where it applies, autograd elsewhere
    assert fast.by_hand is (activation in ("relu", "tanh") and not shared)
    with reference(monkeypatch):
        ref, ref_out = _run(c, torch.float64, 5)
    _assert_same_learners(fast, ref, rtol=1e-10, atol=1e-12)
    for fo, ro in zip(fast_out, ref_out, strict=True):
        assert fo.keys() == ro.keys()
        for k in fo:
            torch.testing.assert_close(fo[k], ro[k], rtol=1e-10, atol=1e-12)


def test_update_equals_reference_float32(monkeypatch: pytest.MonkeyPatch) -> None:
    c = _cfg()
    fast, _ = _run(c, torch.float32, 5)
    with reference(monkeypatch):
        ref, _ = _run(c, torch.float32, 5)
    _assert_same_learners(fast, ref, rtol=1e-5, atol=1e-6)


def test_reference_is_not_vacuous(monkeypatch: pytest.MonkeyPatch) -> None:
    """The comparison notices a wrong gradient: a clip that forgets one network fails it."""
    c = _cfg()

    def broken_clip(params: list[nn.Parameter], max_norm: float) -> Tensor:
        norm = _ref_clip(params, max_norm)
        for p in params:
            assert p.grad is not None
            p.grad[0].mul_(1.5)
        return norm

    real_flat_clip = flat_mod.clip_

    def broken_flat_clip(flat: flat_mod.FlatNet, max_norm: float) -> Tensor:
        norm = real_flat_clip(flat, max_norm)
        assert flat.grad is not None
        flat.grad[0].mul_(1.5)
        return norm

    ref, _ = _run(c, torch.float64, 3)
    monkeypatch.setattr(learner_mod, "clip_grad_per_network", broken_clip)
    monkeypatch.setattr(flat_mod, "clip_", broken_flat_clip)
    broken, _ = _run(c, torch.float64, 3)
    with pytest.raises(AssertionError):
        _assert_same_learners(broken, ref, rtol=1e-10, atol=1e-12)


@pytest.mark.parametrize("activation", ["relu", "tanh", "elu", "leaky_relu"])
@pytest.mark.parametrize("extra_dim", [0, 4])
def test_stacked_mlp_gradients_equal_reference(activation: str, extra_dim: int) -> None:
    """Forward, parameter and input gradients of the in-place forward equal the reference's."""
    gen = torch.Generator().manual_seed(3)
    net = StackedMLP(3, 6, (10, 8), 2, activation, 0.5, gen, extra_dim=extra_dim).double()
    x = torch.randn(3, 5, 6, generator=gen, dtype=torch.float64, requires_grad=True)
    e = (torch.randn(3, 5, extra_dim, generator=gen, dtype=torch.float64, requires_grad=True)
         if extra_dim else None)
    w = torch.randn(3, 5, 2, generator=gen, dtype=torch.float64)
    inputs = [x, *([e] if e is not None else []), *net.parameters()]
    fast_out = net(x, e)
    fast = torch.autograd.grad((fast_out * w).sum(), inputs)
    ref_out = _ref_mlp(net, x, e)
    ref = torch.autograd.grad((ref_out * w).sum(), inputs)
    torch.testing.assert_close(fast_out, ref_out, rtol=1e-12, atol=1e-14)
    for a, b in zip(fast, ref, strict=True):
        torch.testing.assert_close(a, b, rtol=1e-12, atol=1e-14)


@pytest.mark.parametrize("out_dim", [1, 3, 15, 16])
@pytest.mark.parametrize("bias", [True, False])
@pytest.mark.parametrize("frozen", [False, True])
@pytest.mark.parametrize("layout", ["contiguous", "shared-rows", "transposed"])
def test_narrow_layer_equals_bmm(out_dim: int, bias: bool, frozen: bool, layout: str) -> None:
    """Layers of fewer than NARROW_OUT outputs compute their products transposed, forward and
    backward (a custom autograd Function); values and every gradient equal ``baddbmm``'s, and a
    frozen layer passes the input gradient only. Inputs may be stride-0 views (a joint input
    all networks read) or transposed."""
    gen = torch.Generator().manual_seed(10)
    layer = StackedLinear(3, 7, out_dim, gen, bias=bias).double()
    layer.requires_grad_(not frozen)
    shape = {"contiguous": (3, 5, 7), "shared-rows": (5, 7), "transposed": (3, 7, 5)}[layout]
    leaf = torch.randn(shape, generator=gen, dtype=torch.float64, requires_grad=True)
    if layout == "shared-rows":
        x = leaf.expand(3, -1, -1)
    elif layout == "transposed":
        x = leaf.transpose(1, 2)
    else:
        x = leaf
    g = torch.randn(3, 5, out_dim, generator=gen, dtype=torch.float64)
    params = [p for p in layer.parameters() if p.requires_grad]
    fast_out = layer(x)
    fast = torch.autograd.grad(fast_out, [leaf, *params], g)
    ref_out = _ref_linear(layer, x)
    ref = torch.autograd.grad(ref_out, [leaf, *params], g)
    torch.testing.assert_close(fast_out, ref_out, rtol=1e-12, atol=1e-14)
    for a, b in zip(fast, ref, strict=True):
        torch.testing.assert_close(a, b, rtol=1e-12, atol=1e-14)
    with torch.no_grad():
        torch.testing.assert_close(layer(x), ref_out, rtol=1e-12, atol=1e-14)
    h = layer(x)
    h.relu_()  # the result is not a view: later layers may work on it in place
    assert torch.autograd.grad(h.sum(), leaf)[0].shape == leaf.shape


@pytest.mark.parametrize("shared", [False, True])
@pytest.mark.parametrize("heads", [1, 2])
@pytest.mark.parametrize("joint", [False, True])
def test_rows_equal_reference(shared: bool, heads: int, joint: bool) -> None:
    gen = torch.Generator().manual_seed(4)
    net = AgentMLP(3, 5, (8,), 1, heads=heads, shared=shared, generator=gen)
    x = torch.randn(4, 5, generator=gen) if joint else torch.randn(3, 4, 5, generator=gen)
    for with_id in (False, True):
        fast, ref = net._rows(x, with_id), _ref_rows(net, x, with_id)
        assert fast.shape == ref.shape and fast.stride() == ref.stride()
        assert torch.equal(fast, ref)


def test_clip_equals_reference() -> None:
    gen = torch.Generator().manual_seed(5)
    shapes = [(3, 7, 4), (3, 1, 4), (3, 4, 1), (3, 1, 1)]
    grads = [torch.randn(s, generator=gen, dtype=torch.float64) for s in shapes]
    grads[0][1] *= 1e-3  # network 1 is under the threshold, the others are clipped
    grads[1][1] *= 1e-3
    grads[2][1] *= 1e-3
    grads[3][1] *= 1e-3
    a = [nn.Parameter(torch.zeros_like(g)) for g in grads]
    b = [nn.Parameter(torch.zeros_like(g)) for g in grads]
    for p, q, g in zip(a, b, grads, strict=True):
        p.grad, q.grad = g.clone(), g.clone()
    torch.testing.assert_close(clip_grad_per_network(a, 0.5), _ref_clip(b, 0.5))
    for p, q in zip(a, b, strict=True):
        torch.testing.assert_close(p.grad, q.grad, rtol=1e-12, atol=1e-15)


def _adam_pair() -> tuple[list[nn.Parameter], list[nn.Parameter], torch.optim.Adam,
                          torch.optim.Adam]:
    gen = torch.Generator().manual_seed(6)
    init = [torch.randn(3, 5, 4, generator=gen), torch.randn(3, 1, 4, generator=gen)]
    a = [nn.Parameter(t.clone()) for t in init]
    b = [nn.Parameter(t.clone()) for t in init]
    return (a, b, torch.optim.Adam(a, lr=1e-2, fused=True),
            torch.optim.Adam(b, lr=1e-2, fused=True))


def test_adam_step_is_optimizer_step_bit_for_bit() -> None:
    a, b, opt_a, opt_b = _adam_pair()
    gen = torch.Generator().manual_seed(8)
    for _ in range(6):  # the first step creates the state through opt.step() itself
        for p, q in zip(a, b, strict=True):
            g = torch.randn(p.shape, generator=gen)
            p.grad, q.grad = g.clone(), g.clone()
        fused_adam_step(opt_a)
        opt_b.step()
        for p, q in zip(a, b, strict=True):
            assert torch.equal(p, q)
    sa, sb = opt_a.state_dict(), opt_b.state_dict()
    for i in sb["state"]:
        for k, v in sb["state"][i].items():
            assert torch.equal(sa["state"][i][k], v), k


def test_adam_step_falls_back_where_it_must() -> None:
    """A parameter without a gradient is skipped, as Optimizer.step skips it."""
    a, b, opt_a, opt_b = _adam_pair()
    for opt, ps in ((opt_a, a), (opt_b, b)):
        for p in ps:
            p.grad = torch.ones_like(p)
        opt.step()
        ps[1].grad = None
    fused_adam_step(opt_a)
    opt_b.step()
    for p, q in zip(a, b, strict=True):
        assert torch.equal(p, q)
    hooked, _, opt_h, _ = _adam_pair()
    calls: list[int] = []
    opt_h.register_step_post_hook(lambda *_: calls.append(1))
    for _ in range(2):
        for p in hooked:
            p.grad = torch.ones_like(p)
        fused_adam_step(opt_h)
    assert calls == [1, 1]  # hooks make it take Optimizer.step


def test_shared_step_counts_survive_the_fallback() -> None:
    """After the fast path has made the step counts one tensor, a step that falls back to
    Optimizer.step (a parameter without a gradient) still counts every parameter once."""
    a, b, opt_a, opt_b = _adam_pair()
    gen = torch.Generator().manual_seed(9)
    for skip in (None, None, None, 1, None, 1, None, None):
        for i, (p, q) in enumerate(zip(a, b, strict=True)):
            g = torch.randn(p.shape, generator=gen)
            p.grad, q.grad = (None, None) if i == skip else (g.clone(), g.clone())
        fused_adam_step(opt_a)
        opt_b.step()
    steps_a = [opt_a.state[p]["step"] for p in a]
    assert [float(s) for s in steps_a] == [float(opt_b.state[q]["step"]) for q in b]
    assert len({float(s) for s in steps_a}) > 1  # the skips made the counts differ
    for p, q in zip(a, b, strict=True):
        assert torch.equal(p, q)


class _PublicTorch:
    """``torch`` as a module of ours sees it, refusing its private names (``torch._x``)."""

    def __init__(self, real: object) -> None:
        self.real = real

    def __getattr__(self, name: str) -> object:
        if name.startswith("_") and not name.startswith("__"):
            raise AssertionError(f"torch.{name} on the default path")
        return getattr(self.real, name)


@pytest.mark.parametrize("algo", ["maddpg", "iddpg", "matd3"])
def test_the_default_update_calls_no_private_torch_api(algo: str,
                                                       monkeypatch: pytest.MonkeyPatch) -> None:
    """hand_backward is opt-in: without it an update (critics, actors, clipping, Adam, the soft
    update) reaches no private torch name from mcec's own modules (PyTorch's Optimizer.step
    uses its own kernels, which is its business)."""
    import mcec.algos.buffer as buffer_mod
    import mcec.algos.models as models_mod
    import mcec.algos.networks as networks_mod

    c = TrainConfig(algo=algo, network=NetworkConfig(actor_hidden=(16,), critic_hidden=(16,)))
    assert not c.hand_backward
    lr = Learner(c, SPEC, torch.Generator().manual_seed(0))
    gen = torch.Generator().manual_seed(3)
    for mod in (learner_mod, flat_mod, networks_mod, models_mod, buffer_mod):
        monkeypatch.setattr(mod, "torch", _PublicTorch(torch))
    monkeypatch.setattr(learner_mod, "_module", _PublicTorch(None))  # the hooks' registries
    before = [p.clone() for p in lr.actor_target.parameters()]
    for _ in range(3):
        lr.update(random_batch(SPEC, 16, gen))
    assert not lr.by_hand
    assert any(not torch.equal(a, b) for a, b in zip(before, lr.actor_target.parameters(),
                                                     strict=True))
