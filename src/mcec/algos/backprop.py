"""Hand-written backward passes of the stacked MLPs, for the update's critic and actor steps.

The default networks are a few affine layers with ReLU or tanh, whose gradients are one or two
batched products and a mask per layer. Autograd computes the same kernels, but records a graph
node per operation, walks it, and accumulates every gradient through a node of its own: for
these small networks that bookkeeping costs more than the elementwise kernels
(docs/performance.md, fourteenth round). Here the forward keeps the layers' inputs on a
:class:`Tape` and :func:`mlp_backward` runs the products of the chain rule directly and sets
the parameters' ``.grad``.

The forward computes exactly what :meth:`mcec.algos.networks.StackedMLP.forward` computes (the
same kernels in the same order), and the backward the products that autograd's backward of it
runs, so gradients agree with autograd's to rounding (``tests/algos/test_algo_backprop.py``).
Call both under ``torch.no_grad()``.
"""

from __future__ import annotations

import weakref
from collections.abc import Callable
from typing import NamedTuple

import torch
from torch import Tensor, nn

from mcec.algos.networks import (
    NARROW_OUT,
    Actor,
    Critic,
    StackedLinear,
    StackedMLP,
    _narrow_forward,
    _transposed,
)

# Activations whose derivative is a function of their output (which the forward keeps).
BACKWARD: dict[str, Callable[[Tensor, Tensor], Tensor]] = {
    "relu": lambda g, y: torch.ops.aten.threshold_backward(g, y, 0),
    "tanh": lambda g, y: torch.ops.aten.tanh_backward(g, y),
}


class Tape(NamedTuple):
    """What :func:`mlp_forward` kept for the backward: the input of every affine layer
    (the rows, then each hidden layer after its activation), (G, B, .), the first layer's
    second input ``extra`` (G, B, e) and the correction ``extra2`` = (e2 (G, B, e2),
    W2 (G, e2, H))."""

    inputs: tuple[Tensor, ...]
    extra: Tensor | None
    extra2: tuple[Tensor, Tensor] | None
    groups: int


class Grads(NamedTuple):
    """:func:`mlp_backward`'s input gradients, (G, B, .), those not asked for None."""

    x: Tensor | None
    extra: Tensor | None
    extra2: Tensor | None


class _Layer(NamedTuple):
    weight: nn.Parameter  # (G, in, out)
    bias: nn.Parameter | None  # (G, 1, out)
    narrow: bool  # fewer than NARROW_OUT outputs: the transposed products on CPU


class _Plan(NamedTuple):
    """A network's parameters in the order its forward uses them, read once (the modules'
    attribute lookups cost more than the small kernels they feed)."""

    layers: tuple[_Layer, ...]  # the hidden layers, then the output layer
    extra: nn.Parameter | None  # the first layer's second-input weight
    act_: Callable[[Tensor], Tensor]  # the in-place activation
    backward: Callable[[Tensor, Tensor], Tensor]  # dL/d(pre-act.) from dL/d(output), output


_PLANS: weakref.WeakKeyDictionary[StackedMLP, _Plan] = weakref.WeakKeyDictionary()


def _plan(net: StackedMLP) -> _Plan:
    """The network's plan, made on first use and kept while the network lives. It holds the
    Parameter objects, so values and ``.data`` may change, but a parameter replaced by another
    object (``load_state_dict(assign=True)``, attribute assignment) is not seen: nothing in
    mcec does that."""
    plan = _PLANS.get(net)
    if plan is None:
        if net.activation not in BACKWARD:
            raise ValueError(f"no hand-written backward for activation {net.activation!r}")

        def layer(m: nn.Module) -> _Layer:
            assert isinstance(m, StackedLinear)
            return _Layer(m.weight, m.bias, m.weight.shape[2] < NARROW_OUT)

        extra = net.extra.weight if net.extra is not None else None
        plan = _PLANS[net] = _Plan(
            (*map(layer, net.layers), layer(net.out)), extra,
            torch.relu_ if net.activation == "relu" else torch.tanh_, BACKWARD[net.activation])
    return plan


def _first(t: Tensor, groups: int) -> Tensor:
    """The first ``groups`` networks' slice of a stacked parameter (itself when all)."""
    return t if t.shape[0] == groups else t[:groups]


def _layer_forward(layer: _Layer, x: Tensor, groups: int, cpu: bool) -> Tensor:
    """:meth:`StackedLinear.forward` of the first ``groups`` networks, without autograd."""
    w = _first(layer.weight, groups)
    b = None if layer.bias is None else _first(layer.bias, groups)
    if layer.narrow and cpu:
        return _narrow_forward(x, _transposed(w), b)
    out = torch.bmm(x, w)
    return out if b is None else out.add_(b)


def mlp_forward(net: StackedMLP, x: Tensor, extra: Tensor | None = None,
                extra2: tuple[Tensor, Tensor] | None = None,
                groups: int | None = None) -> tuple[Tensor, Tape]:
    """``net.forward(x, extra, extra2)`` of the first ``groups`` networks (all by default),
    (G, B, in) -> (G, B, out), and its :class:`Tape`."""
    plan = _plan(net)
    g = net.groups if groups is None else groups
    cpu = x.device.type == "cpu"
    inputs = [x]
    *hidden, last = plan.layers
    for i, layer in enumerate(hidden):
        h = _layer_forward(layer, x, g, cpu)
        if i == 0 and plan.extra is not None:
            assert extra is not None, "this network's first layer takes a second input"
            h = h.baddbmm_(extra, _first(plan.extra, g))
            if extra2 is not None:
                h = h.baddbmm_(*extra2)
        x = plan.act_(h)
        inputs.append(x)
    return _layer_forward(last, x, g, cpu), Tape(tuple(inputs), extra, extra2, g)


def _sum_into(bias: nn.Parameter | None, g: Tensor) -> None:
    """The bias gradient, sum_B g (G, 1, out), into ``bias.grad``."""
    if bias is None:
        return
    if bias.grad is None:
        bias.grad = g.sum(dim=1, keepdim=True)
    else:
        torch.sum(g, dim=1, keepdim=True, out=bias.grad)


def _layer_backward(layer: _Layer, x: Tensor, g: Tensor, groups: int, params: bool,
                    need_x: bool, cpu: bool) -> Tensor | None:
    """Gradients of ``x W + b`` for upstream ``g`` (G, B, out): W's and b's into the
    parameters' ``.grad`` (``params``; written into the tensors there, where there are any),
    and x's returned (``need_x``). Narrow layers as
    :class:`mcec.algos.networks._NarrowLinear`'s backward, wide ones as autograd's ``bmm``."""
    narrow = layer.narrow and cpu
    if params:
        w, gw = layer.weight, layer.weight.grad
        if narrow:  # (g^T x)^T, the product in MKL's fast orientation
            if gw is None:
                gw = w.grad = torch.empty_like(w, memory_format=torch.contiguous_format)
            torch.bmm(g.transpose(1, 2), x, out=gw.transpose(1, 2))
        elif gw is None:
            w.grad = torch.bmm(x.transpose(1, 2), g)
        else:
            torch.bmm(x.transpose(1, 2), g, out=gw)
        _sum_into(layer.bias, g)
    if not need_x:
        return None
    wg = _first(layer.weight, groups)
    if narrow:
        wt = _transposed(wg)
        return g * wt if wt.shape[1] == 1 else torch.bmm(g, wt)
    return torch.bmm(g, wg.transpose(1, 2))


def mlp_backward(net: StackedMLP, tape: Tape, g: Tensor, *, params: bool = True,
                 x: bool = False, extra: bool = False, extra2: bool = False) -> Grads:
    """Back-propagate ``g`` = dL/d(output) (G, B, out) through the forward that made ``tape``.

    ``params``: dL/d(every parameter) into its ``.grad``, in place where it has one (a
    :class:`mcec.algos.flat.FlatNet` gradient buffer), else as a new tensor. This needs a tape
    of all G networks without ``extra2``: W2 is a view of blocks of ``extra``'s weight, whose
    gradient would need W2's added into those blocks, which is not done. ``x``, ``extra``,
    ``extra2``: return dL/d(that input); for ``extra2`` = (e2, W2) the gradient of e2.
    """
    groups = tape.groups
    if params and (groups != net.groups or tape.extra2 is not None):
        raise ValueError("parameter gradients need a forward of all networks without extra2")
    plan = _plan(net)
    cpu = g.device.type == "cpu"
    *hidden, last = plan.layers
    inputs = tape.inputs
    # the output layer, then the hidden layers from the last: g becomes dL/d(layer input)
    gin = _layer_backward(last, inputs[-1], g, groups, params, True, cpu)
    for i in range(len(hidden) - 1, 0, -1):
        assert gin is not None
        gh = plan.backward(gin, inputs[i + 1])  # dL/d(pre-activation)
        gin = _layer_backward(hidden[i], inputs[i], gh, groups, params, True, cpu)
    assert gin is not None
    gh = plan.backward(gin, inputs[1])
    gx = _layer_backward(hidden[0], inputs[0], gh, groups, params, x, cpu)
    ge = ge2 = None
    if plan.extra is not None:
        assert tape.extra is not None
        if params:
            if plan.extra.grad is None:
                plan.extra.grad = torch.bmm(tape.extra.transpose(1, 2), gh)
            else:
                torch.bmm(tape.extra.transpose(1, 2), gh, out=plan.extra.grad)
        if extra:
            ge = torch.bmm(gh, _first(plan.extra, groups).transpose(1, 2))
        if extra2 and tape.extra2 is not None:
            ge2 = torch.bmm(gh, tape.extra2[1].transpose(1, 2))
    return Grads(gx, ge, ge2)


# ----------------------------------------------------------------------------- the update's steps
def actor_loss(q_pi: Tensor, mu: Tensor, pre: Tensor, actions: Tensor, action_reg: float,
               bc_alpha: float | None) -> tuple[Tensor, Tensor | None]:
    """Eq. (24)'s actor loss summed over the agents, -sum_j mean_n Q_j, or with TD3+BC
    (Fujimoto & Gu 2021) -sum_j (lambda_j mean_n Q_j - mean_n ||mu_j - a_j||^2) with
    lambda_j = bc_alpha / mean_n |Q_j| (detached, so the pull toward the buffer's actions keeps
    its weight at any Q scale), plus action_reg times the mean over (n, i) of pre^2 per agent
    (keeps tanh, or the pointer's softmax, unsaturated). ``q_pi`` (M, W), ``mu``, ``actions``
    (M, W, act_dim), ``pre`` (M, W, .). Returns the loss and lambda (M,) (None without
    TD3+BC). The learner's autograd update differentiates it; :func:`actor_loss_grads` uses
    its value."""
    lam = None
    if bc_alpha is not None:
        lam = bc_alpha / q_pi.abs().mean(dim=-1).detach().clamp(min=1e-6)
        bc = (mu - actions).pow(2).sum(dim=-1).mean(dim=-1)  # (M,)
        neg_q = -(lam * q_pi.mean(dim=-1) - bc).sum()
    else:  # -sum_j mean_n q_j as one sum: every agent has the same W rows
        neg_q = q_pi.sum() * (-1.0 / q_pi.shape[-1])
    reg = action_reg / (pre.shape[1] * pre.shape[2])
    return neg_q + pre.pow(2).sum() * reg, lam


def actor_forward(actor: Actor, obs: Tensor) -> tuple[Tensor, Tensor, Tape]:
    """``actor.act_and_pre(obs)`` of an unshared MLP-head actor: mu (M, W, act_dim), the MLP
    outputs u and the tape."""
    x = actor.features(obs) if actor.features is not None else obs
    u, tape = mlp_forward(actor.mlp.net, x)  # unshared, one head: the rows are x
    return torch.tanh(u), u, tape


def critic_forward(critic: Critic, x: Tensor, a: Tensor) -> tuple[Tensor, Tape]:
    """``critic(x, a)`` of an unshared critic, (K, M, W), and the tape (of (K M, W, 1))."""
    mlp = critic.mlp
    out, tape = mlp_forward(mlp.net, mlp._rows(x, with_id=True), mlp._rows(a, with_id=False))
    return out.view(mlp.k, mlp.m, out.shape[1]), tape


def critic_loss_grads(critic: Critic, x: Tensor, a: Tensor, z: Tensor) -> tuple[Tensor, Tensor]:
    """Eq. (21) summed over heads and agents, sum (Q - z)^2 / W, with its gradient written
    into the critic's ``.grad``: returns Q (K, M, W) and the loss. ``x``, ``a``: the critic
    input (:meth:`mcec.algos.learner.Learner.critic_input`), ``z``: the targets (M, W)."""
    q, tape = critic_forward(critic, x, a)
    w = q.shape[-1]
    d = q - z
    loss = d.pow(2).sum() / w
    mlp_backward(critic.mlp.net, tape, d.mul_(2.0 / w).view(-1, w, 1), params=True)
    return q, loss


def actor_loss_grads(actor: Actor, critic: Critic, obs: Tensor, x: Tensor, a: Tensor,
                     actions: Tensor, action_reg: float,
                     bc_alpha: float | None) -> tuple[Tensor, Tensor]:
    """Eq. (24)'s actor loss as :meth:`mcec.algos.learner.Learner._actor_step` forms it, with
    its gradient written into the actor's ``.grad`` (the critic's parameters untouched):
    returns the loss and the first head's values Q_j(X, A with a_{u_j} = mu_j(o_j)) (M, W).

    ``obs`` (M, W, obs_dim) raw observations, ``x``, ``a`` the critic input of the buffer's
    joint action (a joint X (W, x_dim) and A (W, M act_dim), or local (M, W, .)), ``actions``
    (M, W, act_dim) the buffer's actions. Joint critics read A with agent j's block moved by
    mu_j - a_j (:meth:`Critic.own_action_values`), local ones mu_j in place of a_j.
    """
    cm = critic.mlp
    m = cm.m
    mu, u, tape_a = actor_forward(actor, obs)
    joint = x.dim() == 2
    if joint:
        own = mu - actions
        q, tape_c = mlp_forward(cm.net, x.expand(m, -1, -1), a.expand(m, -1, -1),
                                (own, cm.own_weights()[:m]), groups=m)
    else:
        q, tape_c = mlp_forward(cm.net, x, mu, groups=m)
    q_pi = q.squeeze(-1)  # (M, W): the first head's networks are the first M
    w = q_pi.shape[-1]
    loss, lam = actor_loss(q_pi, mu, u, actions, action_reg, bc_alpha)
    # dL/dQ_jn = -lambda_j / W (TD3+BC) or -1 / W
    gq = (q_pi.new_full((1, 1, 1), -1.0 / w) if lam is None
          else (lam * (-1.0 / w)).view(m, 1, 1)).expand(m, w, 1)
    grads = mlp_backward(cm.net, tape_c, gq, params=False, extra=not joint, extra2=joint)
    g_mu = grads.extra2 if joint else grads.extra
    assert g_mu is not None
    if lam is not None:  # d/dmu of the mean over W of (mu - a)^2
        g_mu = g_mu.add_(mu - actions, alpha=2.0 / w)
    reg = action_reg / (u.shape[1] * u.shape[2])
    g_u = torch.ops.aten.tanh_backward(g_mu, mu)
    if reg:
        g_u = g_u.add_(u, alpha=2.0 * reg)
    mlp_backward(actor.mlp.net, tape_a, g_u, params=True)
    return loss, q_pi
