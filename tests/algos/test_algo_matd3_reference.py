"""MATD3's update equal to one written out per agent (issue 27's independent reference): twin
critics whose target takes the minimum of the two target heads, the actor on the first head,
actor and target updates only every ``policy_delay`` critic updates; with ``bc_alpha``, TD3+BC's
actor loss (Fujimoto & Gu 2021) written out per agent. Target smoothing is off
(its noise comes from the learner's generator; tests/algos/test_algo_learner.py checks it stays
inside the action bounds)."""

from __future__ import annotations

import torch
from test_algo_learner import SPEC, cfg, copy_into, learner, params_of, seq_params
from torch import nn

from mcec.algos.buffer import Batch
from mcec.algos.config import TrainConfig
from mcec.algos.learner import Learner
from mcec.algos.networks import StackedMLP
from mcec.bench.train import _mlp, random_batch


class LoopMATD3:
    """Per agent j: actor mu_j, critics Q1_j and Q2_j on the joint observation and action, and
    their targets; one Adam per network."""

    def __init__(self, c: TrainConfig) -> None:
        m, d, a = SPEC.num_agents, SPEC.obs_dim, SPEC.act_dim
        h_a, h_c = c.network.actor_hidden, c.network.critic_hidden
        self.c, self.m, self.n = c, m, 0
        self.actors = [_mlp([d, *h_a, a], nn.Tanh()) for _ in range(m)]
        self.actor_t = [_mlp([d, *h_a, a], nn.Tanh()) for _ in range(m)]
        # critics[k][j]: head k of agent j
        self.critics = [[_mlp([m * (d + a), *h_c, 1], None) for _ in range(m)] for _ in (0, 1)]
        self.critic_t = [[_mlp([m * (d + a), *h_c, 1], None) for _ in range(m)] for _ in (0, 1)]
        self.a_opt = [torch.optim.Adam(x.parameters(), lr=c.actor_lr) for x in self.actors]
        self.c_opt = [[torch.optim.Adam(x.parameters(), lr=c.critic_lr) for x in head]
                      for head in self.critics]

    def update(self, b: Batch) -> None:
        c, m = self.c, self.m
        self.n += 1
        obs, nobs, acts = list(b.obs), list(b.next_obs), list(b.actions)
        joint_o, joint_no = torch.cat(obs, 1), torch.cat(nobs, 1)
        with torch.no_grad():
            na = [self.actor_t[k](nobs[k]) for k in range(m)]
            target_in = torch.cat([joint_no, *na], 1)
            z = [b.rewards[j] + c.gamma * (1 - b.terminated) * torch.minimum(
                self.critic_t[0][j](target_in), self.critic_t[1][j](target_in)).squeeze(1)
                for j in range(m)]
        x = torch.cat([joint_o, *acts], 1)
        for k in (0, 1):
            for j in range(m):
                loss = (self.critics[k][j](x).squeeze(1) - z[j]).pow(2).mean()
                self.c_opt[k][j].zero_grad()
                loss.backward()
                nn.utils.clip_grad_norm_(self.critics[k][j].parameters(), c.grad_clip_norm)
                self.c_opt[k][j].step()
        if self.n % c.matd3.policy_delay:
            return
        for j in range(m):
            mixed = [self.actors[j](obs[j]) if k == j else acts[k] for k in range(m)]
            q = self.critics[0][j](torch.cat([joint_o, *mixed], 1)).squeeze(1)
            if c.experimental.bc_alpha is None:
                a_loss = -q.mean()
            else:  # TD3+BC: lambda Q - ||mu - a||^2, lambda = alpha / mean |Q| held fixed
                lam = c.experimental.bc_alpha / q.abs().mean().detach()
                a_loss = -(lam * q.mean() - (mixed[j] - acts[j]).pow(2).sum(1).mean())
            self.a_opt[j].zero_grad()
            a_loss.backward()
            nn.utils.clip_grad_norm_(self.actors[j].parameters(), c.grad_clip_norm)
            self.a_opt[j].step()
        with torch.no_grad():
            online = self.actors + self.critics[0] + self.critics[1]
            target = self.actor_t + self.critic_t[0] + self.critic_t[1]
            for src, dst in zip(online, target, strict=True):
                for p, t in zip(src.parameters(), dst.parameters(), strict=True):
                    t.lerp_(p, c.tau)


def _pairs(ours: Learner, loop: LoopMATD3) -> list[tuple[StackedMLP, int, nn.Sequential]]:
    """(stacked network, group, per-agent module) for every network; critic groups are
    head-major (group k M + j)."""
    m = SPEC.num_agents
    net = {name: getattr(ours, name).mlp.net
           for name in ("actor", "actor_target", "critic", "critic_target")}
    out = []
    for j in range(m):
        out += [(net["actor"], j, loop.actors[j]), (net["actor_target"], j, loop.actor_t[j])]
        for k in (0, 1):
            out += [(net["critic"], k * m + j, loop.critics[k][j]),
                    (net["critic_target"], k * m + j, loop.critic_t[k][j])]
    return out


def test_matd3_update_equals_twin_critics_written_out() -> None:
    c = cfg(algo="matd3", action_reg=0.0, grad_clip_norm=0.5, target_noise=0.0)
    assert c.twin_critics and not c.smoothing and c.actor_delay == 2
    ours, loop = learner(c), LoopMATD3(c)
    for stacked, g, seq in _pairs(ours, loop):
        copy_into(stacked, g, seq)
    before = [t.clone() for t in seq_params(loop.actors[0])]
    gen = torch.Generator().manual_seed(7)
    for n in range(1, 5):
        batch = random_batch(SPEC, 64, gen)
        ours.update(batch)
        loop.update(batch)
        if n == 1:  # the first update moves no actor: the delay
            for a, b in zip(params_of(ours.actor.mlp.net, 0), before, strict=True):
                torch.testing.assert_close(a, b)
    for stacked, g, seq in _pairs(ours, loop):
        for a, b in zip(params_of(stacked, g), seq_params(seq), strict=True):
            torch.testing.assert_close(a, b, rtol=1e-5, atol=1e-6)


def test_td3_bc_update_equals_the_loss_written_out() -> None:
    c = cfg(algo="matd3", action_reg=0.0, grad_clip_norm=0.5, target_noise=0.0, bc_alpha=2.5)
    ours, loop = learner(c), LoopMATD3(c)
    plain = LoopMATD3(cfg(algo="matd3", action_reg=0.0, grad_clip_norm=0.5, target_noise=0.0))
    for stacked, g, seq in _pairs(ours, loop):
        copy_into(stacked, g, seq)
    for stacked, g, seq in _pairs(ours, plain):
        copy_into(stacked, g, seq)
    gen = torch.Generator().manual_seed(11)
    for _ in range(4):
        batch = random_batch(SPEC, 64, gen)
        ours.update(batch)
        loop.update(batch)
        plain.update(batch)
    for stacked, g, seq in _pairs(ours, loop):
        for a, b in zip(params_of(stacked, g), seq_params(seq), strict=True):
            torch.testing.assert_close(a, b, rtol=1e-5, atol=1e-6)
    moved = [not torch.allclose(a, b) for a, b in zip(seq_params(loop.actors[0]),
                                                      seq_params(plain.actors[0]), strict=True)]
    assert any(moved)  # the BC term changes the actor's update
