"""Flat (G, P) buffers of a stacked network (mcec.algos.flat): views, clip, Adam, release, and
the learner's use of them across checkpoints and hooks."""

from __future__ import annotations

import copy
import io

import pytest
import torch
from torch import nn

from mcec.algos import TrainConfig
from mcec.algos.flat import FlatNet, adam_step, clip_
from mcec.algos.learner import Learner, clip_grad_per_network
from mcec.algos.vecenv import AgentSpec
from mcec.bench.train import random_batch

SHAPES = [(3, 5, 4), (3, 1, 4), (3, 4, 1), (3, 1, 1)]
SPEC = AgentSpec(num_agents=3, obs_dim=7, act_dim=3, state_dim=5)


def _params(seed: int = 0) -> list[nn.Parameter]:
    gen = torch.Generator().manual_seed(seed)
    return [nn.Parameter(torch.randn(s, generator=gen)) for s in SHAPES]


def _grads(params: list[nn.Parameter], seed: int) -> list[torch.Tensor]:
    gen = torch.Generator().manual_seed(seed)
    return [torch.randn(p.shape, generator=gen) for p in params]


def test_parameters_become_views_with_their_values() -> None:
    params = _params()
    before = [p.detach().clone() for p in params]
    flat = FlatNet(params)
    assert flat.data.shape == (3, 20 + 4 + 4 + 1)
    for i, (p, b) in enumerate(zip(params, before, strict=True)):
        assert torch.equal(p, b) and p.data_ptr() == flat.view(flat.data, i).data_ptr()
        assert p.grad is not None and p.grad.data_ptr() == flat.view(flat.grad, i).data_ptr()
    assert flat.intact()
    # network 1's block of parameter 0 is row 1, columns 0..19
    assert torch.equal(flat.data[1, :20], before[0][1].reshape(-1))
    params[2].data = params[2].data.clone()
    assert not flat.intact()


def test_release_gives_contiguous_parameters_back() -> None:
    params = _params()
    opt = torch.optim.Adam(params, lr=0.1, fused=True)
    flat = FlatNet(params)
    for p, g in zip(params, _grads(params, 1), strict=True):
        p.grad.copy_(g)  # type: ignore[union-attr]
    assert adam_step(opt, flat)
    values = [p.detach().clone() for p in params]
    grads = [p.grad.clone() for p in params]  # type: ignore[union-attr]
    flat.release(opt)
    for p, v, g in zip(params, values, grads, strict=True):
        assert p.is_contiguous() and torch.equal(p, v)
        assert p.grad is not None and p.grad.is_contiguous() and torch.equal(p.grad, g)
        for k in ("exp_avg", "exp_avg_sq"):
            assert opt.state[p][k].is_contiguous()
    assert not flat.intact()


def test_clip_equals_the_per_parameter_clip() -> None:
    a, b = _params(), _params()
    flat = FlatNet(a)
    grads = _grads(a, 2)
    grads[0][1] *= 1e-3  # network 1 is under the threshold, the others are clipped
    for p, q, g in zip(a, b, grads, strict=True):
        p.grad.copy_(g)  # type: ignore[union-attr]
        q.grad = g.clone()
    torch.testing.assert_close(clip_(flat, 0.5), clip_grad_per_network(b, 0.5))
    for p, q in zip(a, b, strict=True):
        torch.testing.assert_close(p.grad, q.grad)


def test_adam_step_equals_optimizer_step() -> None:
    """Flat Adam from the first step, and flat Adam taking over an optimizer that already
    stepped parameter by parameter, both equal ``opt.step()``; its state is the optimizer's."""
    ref, fresh, late = _params(), _params(), _params()
    opts = [torch.optim.Adam(ps, lr=1e-2, fused=True) for ps in (ref, fresh, late)]
    flat = FlatNet(fresh)
    late_flat: FlatNet | None = None
    for step in range(6):
        grads = _grads(ref, 10 + step)
        for ps in (ref, fresh, late):
            for p, g in zip(ps, grads, strict=True):
                if p.grad is None:
                    p.grad = g.clone()
                else:
                    p.grad.copy_(g)
        opts[0].step()
        assert adam_step(opts[1], flat)
        if step < 3:
            opts[2].step()
        else:
            late_flat = late_flat or FlatNet(late)
            assert adam_step(opts[2], late_flat)
        for ps in (fresh, late):
            for p, q in zip(ps, ref, strict=True):
                torch.testing.assert_close(p, q, rtol=1e-6, atol=1e-7)
    sr = opts[0].state_dict()["state"]
    for opt in opts[1:]:
        so = opt.state_dict()["state"]
        for i in sr:
            assert float(so[i]["step"]) == float(sr[i]["step"]) == 6.0
            for k in ("exp_avg", "exp_avg_sq"):
                torch.testing.assert_close(so[i][k], sr[i][k], rtol=1e-6, atol=1e-9)


def test_adam_step_adopts_loaded_moments_and_declines_what_it_cannot_do() -> None:
    ref, new = _params(), _params()
    opt_ref = torch.optim.Adam(ref, lr=1e-2, fused=True)
    for p, g in zip(ref, _grads(ref, 3), strict=True):
        p.grad = g
    opt_ref.step()
    with torch.no_grad():
        for p, q in zip(new, ref, strict=True):
            p.copy_(q)
    opt_new = torch.optim.Adam(new, lr=1e-2, fused=True)
    flat = FlatNet(new)
    opt_new.load_state_dict(copy.deepcopy(opt_ref.state_dict()))  # a checkpoint's moments
    for ps in (ref, new):
        for p, g in zip(ps, _grads(ref, 4), strict=True):
            if p.grad is None:
                p.grad = g.clone()
            else:
                p.grad.copy_(g)
    opt_ref.step()
    assert adam_step(opt_new, flat)
    for p, q in zip(new, ref, strict=True):
        torch.testing.assert_close(p, q, rtol=1e-6, atol=1e-7)
    handle = opt_new.register_step_post_hook(lambda *_: None)
    assert not adam_step(opt_new, flat)  # hooks: Optimizer.step, after a release
    handle.remove()
    opt_new.state[new[1]]["step"] = torch.tensor(99.0)  # counts that differ
    flat.moments = None
    assert not adam_step(opt_new, flat)


def _learner(**kw: object) -> Learner:
    kw.setdefault("hand_backward", True)  # the opt-in fast path
    return Learner(TrainConfig(**kw), SPEC, torch.Generator().manual_seed(0))  # type: ignore[arg-type]


def _batches(n: int) -> list:
    gen = torch.Generator().manual_seed(5)
    return [random_batch(SPEC, 16, gen) for _ in range(n)]


def _assert_same(a: Learner, b: Learner) -> None:
    for name in ("actor", "critic", "actor_target", "critic_target"):
        for (k, x), y in zip(getattr(a, name).state_dict().items(),
                             getattr(b, name).state_dict().values(), strict=True):
            torch.testing.assert_close(x, y, rtol=1e-5, atol=1e-6, msg=f"{name}.{k}")


def test_learner_checkpoint_round_trip_continues_the_same_run() -> None:
    """A state dict taken mid-run (flat buffers live) loads into a fresh learner, which then
    takes the same steps as the original."""
    batches = _batches(6)
    a = _learner()
    for b in batches[:3]:
        a.update(b)
    assert a._flats and all(f.intact() for f in a._flats.values())
    file = io.BytesIO()
    torch.save(a.state_dict(), file)  # as a checkpoint does
    file.seek(0)
    c = _learner()
    c.load_state_dict(torch.load(file, weights_only=True))
    for b in batches[3:]:
        a.update(b)
        c.update(b)
    for name in ("actor", "critic", "actor_target", "critic_target"):
        for x, y in zip(getattr(a, name).state_dict().values(),
                        getattr(c, name).state_dict().values(), strict=True):
            assert torch.equal(x, y)


@pytest.mark.parametrize("kw", [{}, {"algo": "matd3"}, {"algo": "iddpg"}])
def test_leaving_and_rejoining_the_flat_update(kw: dict) -> None:
    """Updates with a hook in between (autograd, parameter-wise Adam, flats released) and
    without (flats made anew) equal a learner that never used the flat buffers."""
    batches = _batches(6)
    ref = _learner(hand_backward=False, **kw)
    mixed = _learner(**kw)
    for i, b in enumerate(batches):
        ref.update(b)
        if i == 2:
            handle = mixed.critic.register_forward_hook(lambda *_: None)
            mixed.update(b)
            assert not mixed._flats and all(p.is_contiguous() for p in mixed.critic.parameters())
            handle.remove()
        else:
            mixed.update(b)
    _assert_same(mixed, ref)


def test_learner_moved_to_another_dtype_makes_new_buffers() -> None:
    lr = _learner()
    lr.update(_batches(1)[0])
    old = lr._flats["critic"]
    lr.critic.double()  # the flat buffers no longer hold the critic's parameters
    lr.critic_target.double()
    lr.critic_opt.state.clear()
    b = _batches(1)[0]
    b = b._replace(**{f: getattr(b, f).double() for f in b._fields if getattr(b, f) is not None})
    lr.actor.double()
    lr.actor_target.double()
    lr.actor_opt.state.clear()
    lr.update(b)
    assert lr._flats["critic"] is not old and lr._flats["critic"].data.dtype == torch.float64


def test_a_step_the_flat_adam_cannot_take_falls_back_mid_update() -> None:
    """Step counts that differ (a step that skipped a parameter) make the flat Adam decline;
    the update then takes Optimizer.step on the clipped gradients, as without flat buffers."""
    batches = _batches(4)
    ref, lr = _learner(hand_backward=False), _learner()
    for learner in (ref, lr):
        for b in batches[:2]:
            learner.update(b)
        first = learner._params(learner.critic)[0]
        learner.critic_opt.state[first]["step"] = torch.tensor(7.0)
        for b in batches[2:]:
            learner.update(b)
    _assert_same(lr, ref)
    assert float(lr.critic_opt.state[lr._params(lr.critic)[0]]["step"]) == 9.0


def test_a_hand_checkpoint_resumes_into_the_autograd_update() -> None:
    """A checkpoint written while the flat buffers were live holds contiguous tensors, so a
    learner that resumes it with ``hand_backward: false`` (Optimizer.step's fused kernel)
    takes the same steps as one that resumes a copy made contiguous by hand."""
    batches = _batches(6)
    a = _learner()
    for b in batches[:3]:
        a.update(b)
    file = io.BytesIO()
    torch.save(a.state_dict(), file)
    file.seek(0)
    state = torch.load(file, weights_only=True)

    def tensors(x: object) -> list[torch.Tensor]:
        if isinstance(x, torch.Tensor):
            return [x]
        if isinstance(x, dict):
            return [t for v in x.values() for t in tensors(v)]
        return []

    assert all(t.is_contiguous() for t in tensors(state))
    assert state["critic"]._metadata == a.critic.state_dict()._metadata  # module versions kept
    resumed, plain = _learner(hand_backward=False), _learner(hand_backward=False)
    resumed.load_state_dict(state)
    plain.load_state_dict(copy.deepcopy(state))
    for b in batches[3:]:
        resumed.update(b)
        plain.update(b)
        a.update(b)
    _assert_same(resumed, plain)
    _assert_same(resumed, a)  # and the flat update itself, to rounding
