"""All M agents' actors and critics as one batched computation.

Each layer holds stacked weights of shape (G, in, out), one slice per network, and computes
``x @ W + b`` for all G networks with one ``torch.bmm`` and an in-place bias add (layers of
fewer than 16 outputs with the transposed product, :class:`_NarrowLinear`): there is no Python
loop over agents.
With ``share_parameters`` there is one network (G = 1) and a one-hot agent id is appended to its
input, so it can still act differently per UAV.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence
from typing import Any

import torch
from torch import Tensor, nn

from mcec.algos.features import NodeFeatures, preimage_rows

_ACTIVATIONS = {
    "relu": torch.relu,
    "tanh": torch.tanh,
    "elu": nn.functional.elu,
    "leaky_relu": nn.functional.leaky_relu,
}
# In-place forms of the activations whose backward reads only their result.
_INPLACE = {"relu": torch.relu_, "tanh": torch.tanh_}


class StackedLinear(nn.Module):
    """G independent affine maps. ``weight``: (G, in, out), ``bias``: (G, 1, out) or none.

    Initialised as ``torch.nn.Linear`` is (uniform in +-1/sqrt(fan_in)), or uniform in
    +-``init_scale`` when given, from the caller's generator.
    """

    def __init__(self, groups: int, in_dim: int, out_dim: int, generator: torch.Generator,
                 init_scale: float | None = None, bias: bool = True,
                 fan_in: int | None = None) -> None:
        super().__init__()
        bound = init_scale if init_scale is not None else 1.0 / math.sqrt(fan_in or in_dim)
        w = (torch.rand(groups, in_dim, out_dim, generator=generator) * 2 - 1) * bound
        self.weight = nn.Parameter(w)
        self.bias: nn.Parameter | None = None
        if bias:
            b = (torch.rand(groups, 1, out_dim, generator=generator) * 2 - 1) * bound
            self.bias = nn.Parameter(b)

    def forward(self, x: Tensor) -> Tensor:
        """(G, B, in) -> (G, B, out)."""
        w = self.weight
        if w.shape[2] < NARROW_OUT and x.device.type == "cpu":
            if torch.is_grad_enabled() and (x.requires_grad or w.requires_grad or (
                    self.bias is not None and self.bias.requires_grad)):
                return _NarrowLinear.apply(x, w, self.bias)
            return _narrow_forward(x, _transposed(w), self.bias)
        out = torch.bmm(x, w)
        # bias added in place: 10-20% faster than baddbmm's broadcast copy + accumulating GEMM
        return out if self.bias is None else out.add_(self.bias)


# Below this many outputs a layer's products run in the orientation MKL is fast at on CPU:
# (G, B, 64) x (G, 64, k) is several times slower than (G, k, 64) x (G, 64, B) for small k, and
# as fast at k = 16 (scripts/bench_narrow_gemm.py prints both; docs/performance.md).
NARROW_OUT = 16


def _transposed(w: Tensor) -> Tensor:
    """(G, in, k) -> (G, k, in), contiguous (a copy of k * in values; for k = 1 a free view)."""
    wt = w.transpose(1, 2)
    return wt if w.shape[2] == 1 else wt.contiguous()


def _narrow_forward(x: Tensor, wt: Tensor, bias: Tensor | None) -> Tensor:
    """``x @ W + b`` as ``(W^T x^T)^T``: (G, B, in), (G, k, in), (G, 1, k) -> (G, B, k) laid out
    column-major in each group (for k = 1 the same as contiguous). The result is not a view, so
    later layers may work on it in place."""
    g, b, k = x.shape[0], x.shape[1], wt.shape[1]
    out = torch.empty_strided((g, b, k), (k * b, 1, b), dtype=x.dtype, device=x.device)
    torch.bmm(wt, x.transpose(1, 2), out=out.transpose(1, 2))
    return out if bias is None else out.add_(bias)


class _NarrowLinear(torch.autograd.Function):
    """A layer of fewer than :data:`NARROW_OUT` outputs with every product in MKL's fast
    orientation, forward and backward: dx = g W^T (for k = 1 a broadcast multiply, which no
    GEMM beats), dW = (g^T x)^T, db = sum_B g. Autograd's own backward of ``bmm(x, W)`` computes
    dx and dW as narrow products, 4-8x slower."""

    @staticmethod
    def forward(ctx: Any, x: Tensor, w: Tensor, bias: Tensor | None) -> Tensor:
        wt = _transposed(w)
        ctx.save_for_backward(x, wt)
        return _narrow_forward(x, wt, bias)

    @staticmethod
    @torch.autograd.function.once_differentiable
    def backward(ctx: Any, g: Tensor) -> tuple[Tensor | None, ...]:
        x, wt = ctx.saved_tensors
        need_x, need_w, need_b = ctx.needs_input_grad  # need_b only with a bias
        gx = gw = gb = None
        if need_x:
            gx = g * wt if wt.shape[1] == 1 else torch.bmm(g, wt)
        if need_w:
            gw = torch.bmm(g.transpose(1, 2), x).transpose(1, 2)
        if need_b:
            gb = g.sum(dim=1, keepdim=True)
        return gx, gw, gb


class StackedMLP(nn.Module):
    """G MLPs of identical shape evaluated together: (G, B, in) -> (G, B, out).

    With ``extra_dim`` > 0 the first layer has a second input, ``h1 = x W + e W_e + b``: the same
    as one layer on ``cat([x, e])``, but autograd computes no gradient for ``x`` when only ``e``
    needs one (the actor update differentiates a critic w.r.t. the actions only).
    """

    def __init__(self, groups: int, in_dim: int, hidden: Sequence[int], out_dim: int,
                 activation: str, final_init: float, generator: torch.Generator,
                 extra_dim: int = 0) -> None:
        super().__init__()
        dims = [in_dim, *hidden]
        fan0 = in_dim + extra_dim
        self.layers = nn.ModuleList(
            StackedLinear(groups, a, b, generator, fan_in=fan0 if i == 0 else None)
            for i, (a, b) in enumerate(itertools.pairwise(dims))
        )
        self.extra = (StackedLinear(groups, extra_dim, dims[1], generator, bias=False,
                                    fan_in=fan0) if extra_dim and hidden else None)
        self.out = StackedLinear(groups, dims[-1], out_dim, generator, init_scale=final_init)
        self.act = _ACTIVATIONS[activation]
        self.activation = activation
        self.groups = groups

    def forward(self, x: Tensor, extra: Tensor | None = None,
                extra2: tuple[Tensor, Tensor] | None = None) -> Tensor:
        """``extra2`` = (e2, W2) adds ``e2 W2`` to the first layer as well (a correction to the
        second input: :meth:`AgentMLP.forward`'s ``own``)."""
        # In place where autograd allows it (each layer's output is a fresh tensor that its own
        # backward does not read; relu and tanh save their result): no new allocations.
        act_ = _INPLACE.get(self.activation)
        # The layers' forward is called directly, not through Module.__call__ (~4 us of hook
        # bookkeeping each, ~20 times per update): hooks on the stacked layers do not run.
        for i, layer in enumerate(self.layers):
            h = layer.forward(x)
            if i == 0 and self.extra is not None:
                assert extra is not None, "this network's first layer takes a second input"
                h = h.baddbmm_(extra, self.extra.weight)
                if extra2 is not None:
                    h = h.baddbmm_(*extra2)
            x = act_(h) if act_ is not None else self.act(h)
        return self.out.forward(x)


class AgentMLP(nn.Module):
    """K x M networks (K heads per agent, e.g. twin critics) over agent-major inputs.

    ``forward(x, extra)`` takes (M, B, in), or (B, in) for an input all agents share (a
    centralized critic's joint input), likewise ``extra`` (a critic's actions), and returns
    (K, M, B, out). Unshared: K*M stacked networks. Shared: K networks applied to all agents' rows
    at once, with the agent's one-hot id appended to ``x``.
    """

    agent_id: Tensor  # (M, M) one-hot ids

    def __init__(self, num_agents: int, in_dim: int, hidden: Sequence[int], out_dim: int, *,
                 heads: int = 1, shared: bool = False, activation: str = "relu",
                 final_init: float = 3e-3, generator: torch.Generator,
                 extra_dim: int = 0) -> None:
        super().__init__()
        self.m, self.k, self.shared = num_agents, heads, shared
        groups = heads if shared else heads * num_agents
        net_in = in_dim + (num_agents if shared else 0)
        self.net = StackedMLP(groups, net_in, hidden, out_dim, activation, final_init, generator,
                              extra_dim=extra_dim)
        self.register_buffer("agent_id", torch.eye(num_agents), persistent=False)

    def _rows(self, x: Tensor, with_id: bool) -> Tensor:
        """(M, B, d) or (B, d) -> (G, B', d') rows for the stacked networks."""
        m, k = self.m, self.k
        if x.dim() == 2 and not self.shared:  # every network reads the same rows: a free view
            return x.expand(k * m, -1, -1)
        if x.dim() == 2:
            x = x.unsqueeze(0).expand(m, -1, -1)
        b = x.shape[1]
        if self.shared:
            if with_id:
                x = torch.cat([x, self.agent_id.unsqueeze(1).expand(m, b, m)], dim=2)
            return x.reshape(1, m * b, -1).expand(k, -1, -1)
        if k == 1:
            return x
        return x.unsqueeze(0).expand(k, -1, -1, -1).reshape(k * m, b, -1)

    def forward(self, x: Tensor, extra: Tensor | None = None, own: Tensor | None = None
                ) -> Tensor:
        """``own`` (M, B, e) (unshared networks with a second input of M blocks of e, a joint
        action): agent j's network reads ``extra`` with its own block j moved by ``own[j]``,
        ``(A + own_j in block j) W_e = A W_e + own_j W_e[block j]``. The shared A W_e is one
        product with a free view of A, and the gradient reaches ``own`` through a product
        e wide, where building the M mixed copies of A would cost a ``where`` and a gradient
        product e * M wide."""
        b = x.shape[-2]
        e = self._rows(extra, with_id=False) if extra is not None else None
        rows = self._rows(x, with_id=True)
        extra2 = None
        if own is not None:
            extra2 = (self._rows(own, with_id=False), self.own_weights())
        # forward, not __call__: no hooks, as above
        return self.net.forward(rows, e, extra2).reshape(self.k, self.m, b, -1)

    def own_weights(self) -> Tensor:
        """The rows of every network's second-input weight that read its own agent's block,
        (K M, e, H) with e = extra_dim / M: network (k, j)'s rows j e .. (j + 1) e."""
        assert self.net.extra is not None and not self.shared, "own needs unshared networks"
        w = self.net.extra.weight  # (K M, M e, H): agent j's block j of rows is its own
        e = w.shape[1] // self.m
        blocks = w.view(self.k, self.m, self.m, e, w.shape[-1])
        w_own = blocks.diagonal(dim1=1, dim2=2).permute(0, 3, 1, 2)  # (K, M, e, H)
        return w_own.reshape(self.k * self.m, e, w.shape[-1])


def pointer_weights(logits: Tensor, temperature: float, straight_through: bool) -> Tensor:
    """(..., K) logits -> (..., K) weights of the pointer head's convex combination.

    Soft: ``softmax(logits / temperature)``. Straight-through (the estimator that MADDPG's
    discrete actions use with Gumbel-softmax, Lowe et al. 2017; Bengio et al. 2013): the value
    is the one-hot argmax, so the UAV flies to one node and stops exactly on it, and the
    gradient is the softmax's, ``hard + soft - soft.detach()``.
    """
    soft = torch.softmax(logits / temperature, dim=-1)
    if not straight_through:
        return soft
    hard = nn.functional.one_hot(soft.argmax(dim=-1), soft.shape[-1]).to(soft.dtype)
    return hard + soft - soft.detach()


class Actor(nn.Module):
    """mu_j(o_j) for every UAV j: (M, B, obs_dim) -> (M, B, act_dim) in [-1, 1] (eq. 12).

    ``features`` is a parameter-free input transform (:class:`mcec.algos.features.NodeFeatures`)
    applied to the raw observation first; the MLP's input width is then ``features.out_dim``.

    ``head`` is how the MLP's output u becomes the action:

    - ``"mlp"``: ``tanh(u)``, the paper's eq. 12.
    - ``"pointer"`` (needs ``features``): the horizontal velocity is a convex combination of
      the K = k_nearest + k_neediest listed nodes' reach commands,
      ``a_xy = sum_i softmax(u_{1..K} / temperature)_i reach_i``, and the remaining components
      (z) are ``tanh(u_{K+1..})``. A one-hot softmax on row i is exactly the command that flies
      to node i and stops on it, so "keep pointing at one node" charges it; ``||a_xy|| <= 1``
      since every reach command has norm <= 1. The action is still a velocity and the critics
      still read velocities: this parameterizes the deterministic actor, like tanh does. With
      ``straight_through`` the executed weights are one-hot (:func:`pointer_weights`) and the
      reach commands their pre-images under the hover dead-zone ``hover``
      (:func:`mcec.algos.features.preimage_rows`).

    :meth:`act_and_pre` also returns u, which the action regularizer penalises.
    """

    def __init__(self, num_agents: int, obs_dim: int, act_dim: int, hidden: Sequence[int], *,
                 shared: bool, activation: str, final_init: float,
                 generator: torch.Generator, features: NodeFeatures | None = None,
                 head: str = "mlp", temperature: float = 1.0,
                 straight_through: bool = False, hover: float = 0.0) -> None:
        super().__init__()
        self.features = features
        self.head, self.temperature = head, temperature
        self.straight_through, self.hover = straight_through, hover
        in_dim = features.out_dim if features is not None else obs_dim
        out_dim = act_dim
        if head == "pointer":
            if features is None or act_dim < 2:
                raise ValueError("actor head 'pointer' needs node features (features.kind: "
                                 "egocentric) and a horizontal velocity action")
            out_dim = features.num_rows + act_dim - 2
        elif head != "mlp":
            raise ValueError(f"unknown actor head {head!r} (mlp or pointer)")
        self.mlp = AgentMLP(num_agents, in_dim, hidden, out_dim, shared=shared,
                            activation=activation, final_init=final_init, generator=generator)

    def act_and_pre(self, obs: Tensor) -> tuple[Tensor, Tensor]:
        """(M, B, obs_dim) -> the actions (M, B, act_dim) and the MLP outputs u (M, B, out)."""
        x = self.features(obs) if self.features is not None else obs
        u = self.mlp(x)[0]
        if self.head == "mlp":
            return torch.tanh(u), u
        assert self.features is not None
        k = self.features.num_rows
        w = pointer_weights(u[..., :k], self.temperature, self.straight_through)  # (M, B, K)
        reach = self.features.reach_rows(x)
        if self.straight_through:
            reach = preimage_rows(reach, self.hover)
        xy = (w.unsqueeze(-1) * reach).sum(dim=-2)  # (M, B, 2)
        return torch.cat([xy, torch.tanh(u[..., k:])], dim=-1), u

    def forward(self, obs: Tensor) -> Tensor:
        return self.act_and_pre(obs)[0]


class Critic(nn.Module):
    """Q_j for every UAV j, with K heads (K = 2 for twin critics): ``forward(x, a)`` -> (K, M, B).

    Centralized (eqs. 20-22): Q_j(X, A) with X the joint observation O, flattened (or the global
    state) and A the joint action, (B, x_dim) and (B, M*act_dim), or (M, B, M*act_dim) when each
    agent's copy of A differs (eq. 24 where :meth:`own_action_values` does not apply). Local
    (IDDPG): Q_j(o_j, a_j) on (M, B, obs_dim) and (M, B, act_dim). The first layer is
    ``x W_x + a W_a + b``, i.e. one layer on the concatenation.
    """

    def __init__(self, num_agents: int, x_dim: int, a_dim: int, hidden: Sequence[int], *,
                 heads: int, shared: bool, activation: str, generator: torch.Generator,
                 final_init: float) -> None:
        super().__init__()
        self.mlp = AgentMLP(num_agents, x_dim, hidden, 1, heads=heads, shared=shared,
                            activation=activation, final_init=final_init, generator=generator,
                            extra_dim=a_dim)

    def forward(self, x: Tensor, a: Tensor) -> Tensor:
        return self.mlp(x, a).squeeze(-1)

    def own_action_values(self, x: Tensor, a: Tensor, own: Tensor) -> Tensor:
        """Eq. (24)'s values: Q_j(X, A with a_{u_j} replaced by a_{u_j} + own_j) for every j,
        (K, M, B), from the joint X (B, x_dim), A (B, M*act_dim) and own (M, B, act_dim):
        for ``own = mu - a`` the same as :meth:`forward` on the M mixed joint actions."""
        return self.mlp.forward(x, a, own).squeeze(-1)
