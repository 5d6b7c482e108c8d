"""Actors and critics that read the nodes, and the teammates, as sets (``features.kind: set``).

The fixed-length networks of :mod:`mcec.algos.networks` read N nodes and M - 1 teammates as one
vector, so their weights fit one (N, M) only. Here every node is a token: one shared encoder maps
each node's :data:`~mcec.algos.features.SET_NODE_FEATURES`, with the UAV's own entries, to an
embedding, and the network reads the mean and the maximum of the embeddings over the set (Deep
Sets, Zaheer et al. 2017); teammates get an encoder of their own. No weight has a shape that
depends on N or M, and all UAVs share one network (a UAV's identity is its own observation, not
an agent id), so a policy trained with N = 40 and M = 3 runs unchanged on N = 160 or M = 5.

The pointer head keeps its meaning over the whole set: each node gets a logit from additive
attention between its embedding and the UAV's context (Bahdanau et al. 2015; the pointer network
of Vinyals et al. 2015), and the horizontal velocity is the softmax-weighted mean of the nodes'
reach commands. Nodes known to be dead get no weight.

Shapes: the leading dims of the fixed-length networks are kept, (M, B, obs_dim) in, (M, B, A)
out for actors and (K, M, B) for K critic heads. Inside, a set of S tokens per row is
(G, R, S, F) with G stacked networks (1 for the actor, K critic heads) and R = M B rows.
"""

from __future__ import annotations

import itertools
from collections.abc import Mapping, Sequence

import torch
from torch import Tensor, nn

from mcec.algos.features import SET_NODE_FEATURES, TEAM_FEATURES, NodeFeatures, preimage_rows
from mcec.algos.model_config import DEFAULT_PRIOR_WEIGHTS
from mcec.algos.networks import _ACTIVATIONS, StackedLinear, StackedMLP, pointer_weights
from mcec.sim.observation import HEAD_DEPOT

OWN = HEAD_DEPOT
"""Own entries of the set view: position (3), battery (1), nearest depot (3; zeros without
depots, see :meth:`mcec.algos.features.NodeFeatures.set_view`)."""
DEAD_LOGIT = 1e4
"""Subtracted from a dead node's pointer logit: exp(-1e4) is 0, so it gets no weight."""


def pool(tokens: Tensor) -> Tensor:
    """(G, R, S, d) -> (G, R, 2d): the mean and the maximum over the set; zeros for S = 0."""
    if tokens.shape[-2] == 0:
        return tokens.new_zeros((*tokens.shape[:-2], 2 * tokens.shape[-1]))
    return torch.cat([tokens.mean(dim=-2), tokens.amax(dim=-2)], dim=-1)


def node_commands(nodes: Tensor, hover: float) -> tuple[Tensor, Tensor]:
    """Every node's command as the straight-through pointer emits it: node tokens (..., N, F)
    of :meth:`NodeFeatures.set_view` -> the (pre-imaged) reach commands (..., N, 2) and the
    dead-node mask (..., N)."""
    return (preimage_rows(nodes[..., 0:2], hover),
            nodes[..., SET_NODE_FEATURES.index("dead")] > 0)


class SetEncoder(nn.Module):
    """G stacked token encoders: tokens (G, R, S, F) and a per-row context (G, R, C) ->
    embeddings (G, R, S, d), ``d = widths[-1]``, activation after every layer.

    The first layer is ``token W_t + context W_c + b``, the context part computed once per row
    and broadcast over the set (the same as one layer on the concatenation, without the copies).
    """

    def __init__(self, groups: int, token_dim: int, context_dim: int, widths: Sequence[int],
                 activation: str, generator: torch.Generator) -> None:
        super().__init__()
        fan0 = token_dim + context_dim
        self.first = StackedLinear(groups, token_dim, widths[0], generator, fan_in=fan0)
        self.context = (StackedLinear(groups, context_dim, widths[0], generator, bias=False,
                                      fan_in=fan0) if context_dim else None)
        self.rest = nn.ModuleList(StackedLinear(groups, a, b, generator)
                                  for a, b in itertools.pairwise(widths))
        self.act = _ACTIVATIONS[activation]
        self.out_dim = widths[-1]

    def forward(self, tokens: Tensor, context: Tensor | None = None) -> Tensor:
        g, r, s, f = tokens.shape
        if s == 0:
            return tokens.new_zeros((g, r, 0, self.out_dim))
        h = self.first(tokens.reshape(g, r * s, f)).view(g, r, s, -1)
        if self.context is not None:
            assert context is not None, "this encoder's first layer takes a per-row context"
            h = h + self.context(context).unsqueeze(2)
        h = self.act(h)
        for layer in self.rest:
            h = self.act(layer(h.reshape(g, r * s, -1)).view(g, r, s, -1))
        return h


class SetActor(nn.Module):
    """mu(o_j) for every UAV j with one shared set network: (M, B, obs_dim) -> (M, B, A).

    With ``groups`` = M, each UAV has a set network of its own (stacked weights, initialised
    apart, the prior alike): still any N, but only this M. UAVs on one spot with the same
    observation then need not act alike (``network.set_actor: per_uav``).

    Context c = MLP(own entries, pool(node embeddings), pool(teammate embeddings)), widths
    ``hidden``. Heads, as :class:`mcec.algos.networks.Actor`'s:

    - ``"mlp"``: ``a = tanh(W c)``.
    - ``"pointer"``: logit_i = v . act(W_e e_i + W_c c) + w_p . x_i for every node i (x_i its
      :data:`~mcec.algos.features.SET_NODE_FEATURES`), minus :data:`DEAD_LOGIT` for a dead
      one; ``a_xy = sum_i softmax(logit / temperature)_i reach_i`` and the other components
      ``tanh(W c)`` (with ``straight_through``, the executed weights are the one-hot argmax,
      see :func:`mcec.algos.networks.pointer_weights`, and the reach commands are their
      pre-images under the trainer's hover dead-zone ``hover``,
      :func:`mcec.algos.features.preimage_rows`, so the env gets the exact command). The
      linear term w_p is learned and starts at ``prior`` times ``prior_weights`` (feature name
      -> weight, 0 for the unnamed; default :data:`~mcec.algos.config.DEFAULT_PRIOR_WEIGHTS`,
      -1 on the distance, the energy and "a teammate is nearer"): the untrained actor prefers
      near, needy nodes that no teammate is closer to, a soft nearest-job-next, where a
      uniform softmax over N nodes would send every UAV to the nodes' centroid, into each
      other. A positive weight on "charging" keeps a UAV on the node it charges until full.

    :meth:`act_and_pre` returns the pre-activations u (the learned logits without the prior,
    and the tanh inputs), which the action regularizer penalises.
    """

    def __init__(self, features: NodeFeatures, act_dim: int, hidden: Sequence[int],
                 embed: Sequence[int], *, activation: str, final_init: float,
                 generator: torch.Generator, head: str = "mlp",
                 temperature: float = 1.0, prior: float = 0.0,
                 prior_weights: Mapping[str, float] | None = None,
                 straight_through: bool = False, hover: float = 0.0, groups: int = 1) -> None:
        super().__init__()
        if groups < 1:
            raise ValueError(f"groups must be at least 1, got {groups}")
        if head not in ("mlp", "pointer"):
            raise ValueError(f"unknown actor head {head!r} (mlp or pointer)")
        if head == "pointer" and act_dim < 2:
            raise ValueError("actor head 'pointer' needs a horizontal velocity action")
        self.features, self.head, self.temperature = features, head, temperature
        self.straight_through, self.hover, self.groups = straight_through, hover, groups
        g = groups
        self.nodes = SetEncoder(g, len(SET_NODE_FEATURES), OWN, embed, activation, generator)
        self.team = SetEncoder(g, len(TEAM_FEATURES), 0, embed, activation, generator)
        d = self.nodes.out_dim
        ctx_widths = list(hidden) or [d]
        self.ctx = SetEncoder(g, OWN + 4 * d, 0, ctx_widths, activation, generator)
        c = self.ctx.out_dim
        tanh_out = act_dim - 2 if head == "pointer" else act_dim
        self.out = StackedLinear(g, c, tanh_out, generator, init_scale=final_init)
        if head == "pointer":
            self.key = StackedLinear(g, d, d, generator, fan_in=d + c)
            self.query = StackedLinear(g, c, d, generator, bias=False, fan_in=d + c)
            self.score = StackedLinear(g, d, 1, generator, init_scale=final_init, bias=False)
            self.prior = StackedLinear(g, len(SET_NODE_FEATURES), 1, generator, bias=False)
            with torch.no_grad():
                self.prior.weight.zero_()
                weights = DEFAULT_PRIOR_WEIGHTS if prior_weights is None else prior_weights
                for name, w in weights.items():
                    self.prior.weight[:, SET_NODE_FEATURES.index(name), 0] = prior * w
        self.act = _ACTIVATIONS[activation]

    def act_and_pre(self, obs: Tensor) -> tuple[Tensor, Tensor]:
        """(M, B, obs_dim) -> actions (M, B, A) and pre-activations (M, B, N + A - 2) for the
        pointer head, (M, B, A) for mlp."""
        a, pre, _, _ = self._heads(obs, candidates=False)
        return a, pre

    def candidates(self, obs: Tensor) -> tuple[Tensor, Tensor, Tensor, Tensor]:
        """The pointer's choices, for ``pointer_gradient: expected``: actions
        (M, B, A), pre-activations as :meth:`act_and_pre`, the pointer's masked logits over
        its temperature (M, B, N), whose softmax weighs the nodes even with
        ``straight_through``, and every node's command (M, B, N, A): its (pre-imaged) reach
        command with the actor's own tanh components."""
        if self.head != "pointer":
            raise ValueError("candidates: only the pointer head chooses among nodes")
        a, pre, logits, cand = self._heads(obs, candidates=True)
        assert logits is not None and cand is not None
        return a, pre, logits, cand

    def _heads(self, obs: Tensor, *, candidates: bool
               ) -> tuple[Tensor, Tensor, Tensor | None, Tensor | None]:
        """Actions and pre-activations; with ``candidates`` also the pointer's scaled logits
        and every node's command (see :meth:`candidates`)."""
        m, b = obs.shape[0], obs.shape[1]
        g = self.groups
        if g not in (1, m):
            raise ValueError(f"this set actor has one network per UAV for {g} UAVs, but the "
                             f"observation has {m} (network.set_actor: per_uav fits one M)")
        r = m * b // g  # rows per network: all UAVs' for a shared one, one UAV's otherwise
        own, nodes, team = self.features.set_view(obs.reshape(g, r, -1))
        e = self.nodes(nodes, own)  # (G, R, N, d)
        ctx = torch.cat([own, pool(e), pool(self.team(team))], dim=-1)
        c = self.ctx(ctx.unsqueeze(2)).squeeze(2)  # (G, R, c)
        u_out = self.out(c)
        if self.head == "mlp":
            return torch.tanh(u_out).view(m, b, -1), u_out.view(m, b, -1), None, None
        n = e.shape[2]
        k = self.key(e.reshape(g, -1, e.shape[-1])).view(g, r, n, -1)
        logits = self.score(self.act(k + self.query(c).unsqueeze(2)).reshape(g, r * n, -1))
        logits = logits.view(g, r, n)
        prior = self.prior(nodes.reshape(g, r * n, -1)).view(g, r, n)
        masked = logits + prior - DEAD_LOGIT * nodes[..., SET_NODE_FEATURES.index("dead")]
        w = pointer_weights(masked, self.temperature, self.straight_through)
        reach = nodes[..., 0:2]
        if self.straight_through:
            reach = preimage_rows(reach, self.hover)
        xy = (w.unsqueeze(-1) * reach).sum(dim=-2)
        rest = torch.tanh(u_out)
        a = torch.cat([xy, rest], dim=-1).view(m, b, -1)
        pre = torch.cat([logits, u_out], dim=-1).view(m, b, -1)
        if not candidates:
            return a, pre, None, None
        cand = torch.cat([reach, rest.unsqueeze(2).expand(-1, -1, n, -1)], dim=-1)
        return a, pre, (masked / self.temperature).view(m, b, n), cand.view(m, b, n, -1)

    def forward(self, obs: Tensor) -> Tensor:
        return self.act_and_pre(obs)[0]


class SetCritic(nn.Module):
    """K heads of one shared set critic per UAV j: ``forward(x, a)`` -> (K, M, B).

    Agent j's value reads its own entries and action, pool(its node embeddings) and
    pool(teammate embeddings), through an MLP of widths ``hidden``. The K heads share the node
    encoder, as image-based twin critics share their encoder (DrQ, Kostrikov et al. 2020): it
    is the costly part (M B N tokens), and the heads' own team encoders and MLPs keep their
    estimates apart. The actions join after the node pooling, so the actor update (eq. 24)
    differentiates only the small part of the critic.

    - ``scope="joint"`` (MADDPG, MATD3): x is the joint raw observation (B, M obs_dim) and a the
      joint action (B, M A), or (M, B, M A) with agent j's own copy (eq. 24). A teammate token
      is (its position minus j's / L, its battery fraction, its action), taken from the joint
      observation and action: the centralized critic of eq. (20), with j's own view of the nodes.
    - ``scope="local"`` (IDDPG): x (M, B, obs_dim), a (M, B, A); teammate tokens are the
      offsets j observes (none without ``see_teammates``).

    With ``readout_scale`` s (``network.critic_readout: target``) the MLP also reads the
    embedding of the node j's action flies to (:meth:`_target`), so that a command's value can
    depend on what its node needs; the pooled summary is the same for every command.
    """

    def __init__(self, num_agents: int, features: NodeFeatures, act_dim: int,
                 hidden: Sequence[int], embed: Sequence[int], *, heads: int, scope: str,
                 activation: str, final_init: float, generator: torch.Generator,
                 readout_scale: float | None = None, hover: float = 0.0) -> None:
        super().__init__()
        if scope not in ("joint", "local"):
            raise ValueError(f"unknown critic scope {scope!r}")
        self.m, self.k, self.a, self.scope = num_agents, heads, act_dim, scope
        self.features, self.readout_scale, self.hover = features, readout_scale, hover
        self.nodes = SetEncoder(1, len(SET_NODE_FEATURES), OWN, embed, activation, generator)
        team_in = 3 + act_dim if scope == "joint" else len(TEAM_FEATURES)
        self.team = SetEncoder(heads, team_in, 0, embed, activation, generator)
        d = self.nodes.out_dim
        q_in = OWN + act_dim + 4 * d + (d if readout_scale is not None else 0)
        self.q = StackedMLP(heads, q_in, hidden, 1, activation, final_init, generator)
        others = [[k for k in range(num_agents) if k != j] for j in range(num_agents)]
        self.register_buffer("others", torch.tensor(others, dtype=torch.long).view(
            num_agents, num_agents - 1), persistent=False)

    others: Tensor  # (M, M - 1) teammate indices of each agent

    def _joint_team(self, obs: Tensor, acts: Tensor) -> Tensor:
        """Teammate tokens (M, B, M - 1, 3 + A) from raw obs (M, B, D) and each agent's copy of
        the joint action (M, B, M, A)."""
        m, b = obs.shape[0], obs.shape[1]
        xy, bat = obs[..., 0:2], obs[..., 3:4]  # (M, B, 2), (M, B, 1)
        idx = self.others  # (M, M - 1)
        mate_xy = xy.transpose(0, 1)[:, idx].permute(1, 0, 2, 3)  # (M, B, M - 1, 2)
        mate_bat = bat.transpose(0, 1)[:, idx].permute(1, 0, 2, 3)
        mate_a = torch.gather(acts, 2, idx.view(m, 1, -1, 1).expand(m, b, -1, self.a))
        return torch.cat([mate_xy - xy.unsqueeze(2), mate_bat, mate_a], dim=-1)

    def forward(self, x: Tensor, a: Tensor, own_candidates: Tensor | None = None) -> Tensor:
        """(K, M, B) values; with ``own_candidates`` (M, B, C, A), agent j's own action is
        replaced by each of its C candidates (the teammates' actions stay as in ``a``) and the
        values are (K, M, B, C). The node encoding is computed once for all candidates."""
        m, k = self.m, self.k
        if self.scope == "joint":
            b = x.shape[0]
            obs = x.view(b, m, -1).transpose(0, 1)  # (M, B, D)
            acts = (a.view(b, m, self.a).unsqueeze(0).expand(m, -1, -1, -1) if a.dim() == 2
                    else a.view(m, b, m, self.a))  # (M, B, M, A): agent j's copy
            own_a = torch.diagonal(acts, dim1=0, dim2=2).permute(2, 0, 1)  # (M, B, A)
        else:
            obs, own_a = x, a
            b = x.shape[1]
        own, nodes, team = self.features.set_view(obs)
        if self.scope == "joint":
            team = self._joint_team(obs, acts)
        r = m * b

        def rows(t: Tensor) -> Tensor:  # (M, B, ...) -> (K, R, ...), shared by the K heads
            return t.reshape(1, r, *t.shape[2:]).expand(k, *([-1] * (t.dim() - 1)))

        e = self.nodes(nodes.reshape(1, r, *nodes.shape[2:]), own.reshape(1, r, -1))
        g, t = pool(e), self.team(rows(team))
        acts = own_a.unsqueeze(2) if own_candidates is None else own_candidates  # (M, B, C, A)
        c = acts.shape[2]
        own_sa = torch.cat([own.unsqueeze(2).expand(-1, -1, c, -1), acts], dim=-1)
        parts = [rows(own_sa), torch.cat([g.expand(k, -1, -1), pool(t)], dim=-1)
                 .unsqueeze(2).expand(-1, -1, c, -1)]
        if self.readout_scale is not None:
            parts.append(rows(self._target(nodes, e.view(m, b, *e.shape[2:]), acts)))
        q = self.q(torch.cat(parts, dim=-1).reshape(k, r * c, -1))
        return q.view(k, m, b) if own_candidates is None else q.view(k, m, b, c)

    def _target(self, nodes: Tensor, e: Tensor, acts: Tensor) -> Tensor:
        """The embedding of the node each action flies to, (M, B, C, d): nodes (M, B, N, F),
        their embeddings e (M, B, N, d), actions (M, B, C, A); softmax weights over the live
        nodes by the squared distance of the action's horizontal part to each node's command
        (the straight-through pointer's pre-imaged reach command)."""
        assert self.readout_scale is not None
        cmd, dead = node_commands(nodes, self.hover)  # (M, B, N, 2), (M, B, N)
        d2 = (acts[..., None, :2] - cmd[..., None, :, :]).pow(2).sum(dim=-1)  # (M, B, C, N)
        # a finite penalty, not -inf: a network whose nodes are all dead still has a value
        w = torch.softmax(-d2 / self.readout_scale ** 2 - DEAD_LOGIT * dead[..., None, :],
                          dim=-1)
        return w @ e  # zeros for N = 0
