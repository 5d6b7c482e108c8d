"""The batched update is MADDPG: equal to a per-agent loop, IDDPG equal to independent DDPG
learners written out, eq. (22)'s target with bootstrapping on truncation only, TD3's smoothing
inside the action bounds."""

from __future__ import annotations

from typing import Any

import pytest
import torch
from torch import nn

from mcec.algos import NetworkConfig, TrainConfig
from mcec.algos.buffer import Batch
from mcec.algos.learner import Learner, clip_grad_per_network
from mcec.algos.networks import StackedMLP
from mcec.algos.vecenv import AgentSpec
from mcec.bench.train import LoopMADDPG, random_batch

SPEC = AgentSpec(num_agents=3, obs_dim=7, act_dim=3, state_dim=5)


def cfg(**kw: object) -> TrainConfig:
    net = NetworkConfig(actor_hidden=(16, 16), critic_hidden=(16, 16), final_layer_init=0.3)
    return TrainConfig(network=net, **kw)  # type: ignore[arg-type]


def learner(c: TrainConfig, seed: int = 0) -> Learner:
    return Learner(c, SPEC, torch.Generator().manual_seed(seed))


def params_of(stacked: StackedMLP, g: int) -> list[torch.Tensor]:
    """Slice g as nn.Linear parameters (weight (out, in), bias), the critic's two-input first
    layer as one layer on the concatenated input."""
    out = []
    for i, layer in enumerate([*stacked.layers, stacked.out]):
        w = layer.weight[g]
        if i == 0 and stacked.extra is not None:
            w = torch.cat([w, stacked.extra.weight[g]], dim=0)
        assert layer.bias is not None
        out += [w.T, layer.bias[g, 0]]
    return out


def copy_into(stacked: StackedMLP, g: int, seq: nn.Sequential) -> None:
    with torch.no_grad():
        for t, p in zip(params_of(stacked, g), seq_params(seq), strict=True):
            p.copy_(t)


def seq_params(seq: nn.Sequential) -> list[torch.Tensor]:
    return [t for m in seq if isinstance(m, nn.Linear) for t in (m.weight, m.bias)]


def test_batched_update_equals_per_agent_loop() -> None:
    """Three MADDPG updates of the stacked learner and of M separate modules agree."""
    c = cfg(action_reg=0.0, grad_clip_norm=0.5)
    assert_updates_agree(learner(c), LoopMADDPG(c, SPEC, shared_targets=False), seed=5)


def assert_updates_agree(ours: Learner, loop: Any, seed: int) -> None:
    """Start ``loop`` (per-agent modules: actors, actor_t, critics, critic_t) from the stacked
    learner's weights, run three updates of both on the same batches, and compare every
    network."""
    nets = (("actor", "actors"), ("actor_target", "actor_t"), ("critic", "critics"),
            ("critic_target", "critic_t"))
    for j in range(SPEC.num_agents):
        for mine, theirs in nets:
            copy_into(getattr(ours, mine).mlp.net, j, getattr(loop, theirs)[j])
    gen = torch.Generator().manual_seed(seed)
    for _ in range(3):
        batch = random_batch(SPEC, 64, gen)
        ours.update(batch)
        loop.update(batch)
    for j in range(SPEC.num_agents):
        for mine, theirs in nets:
            pairs = zip(params_of(getattr(ours, mine).mlp.net, j),
                        seq_params(getattr(loop, theirs)[j]), strict=True)
            for a, b in pairs:
                torch.testing.assert_close(a, b, rtol=1e-5, atol=1e-6)


def _input_grads(algo: str) -> tuple[torch.Tensor, torch.Tensor]:
    lr = learner(cfg(algo=algo))
    gen = torch.Generator().manual_seed(1)
    obs = torch.randn(3, 4, 7, generator=gen, requires_grad=True)
    act = torch.randn(3, 4, 3, generator=gen, requires_grad=True)
    q = lr.critic(*lr.critic_input(obs, act, None))  # (1, M, W)
    q[0, 1].sum().backward()  # agent 1's critic only
    assert obs.grad is not None and act.grad is not None
    return obs.grad.abs().sum(dim=(1, 2)), act.grad.abs().sum(dim=(1, 2))


def test_iddpg_critic_sees_only_its_own_agent() -> None:
    g_obs, g_act = _input_grads("iddpg")
    assert g_obs[1] > 0 and g_act[1] > 0
    assert g_obs[0] == 0 and g_obs[2] == 0 and g_act[0] == 0 and g_act[2] == 0


def test_maddpg_critic_sees_every_agent() -> None:
    g_obs, g_act = _input_grads("maddpg")
    assert (g_obs > 0).all() and (g_act > 0).all()


def _batch(terminated: list[float], rewards: list[float]) -> Batch:
    w = len(terminated)
    gen = torch.Generator().manual_seed(2)
    r = torch.tensor(rewards).expand(3, w).clone()
    return Batch(torch.randn(3, w, 7, generator=gen), torch.zeros(3, w, 3), r,
                 torch.randn(3, w, 7, generator=gen), torch.tensor(terminated), None, None)


@pytest.mark.parametrize("algo", ["maddpg", "iddpg", "matd3"])
def test_target_bootstraps_on_truncation_not_termination(algo: str) -> None:
    """With Q' == 2.5 everywhere: z = r + 0.95 * 2.5 unless terminated, where z = r."""
    lr = learner(cfg(algo=algo, gamma=0.95))
    with torch.no_grad():
        lr.critic_target.mlp.net.out.weight.zero_()
        lr.critic_target.mlp.net.out.bias.fill_(2.5)
    # transition 0 terminated, 1 truncated at the step limit (stored as not terminal), 2 ordinary
    z = lr.td_target(_batch([1.0, 0.0, 0.0], [1.0, -2.0, 0.5]))
    expected = torch.tensor([1.0, -2.0 + 0.95 * 2.5, 0.5 + 0.95 * 2.5]).expand(3, 3)
    torch.testing.assert_close(z, expected)


def test_n_step_transitions_bootstrap_with_their_own_discount() -> None:
    """With Q' == 2.5: z = R + gamma^h * 2.5 (batch.discount holds gamma^h), R unless terminated."""
    lr = learner(cfg(gamma=0.5))
    with torch.no_grad():
        lr.critic_target.mlp.net.out.weight.zero_()
        lr.critic_target.mlp.net.out.bias.fill_(2.5)
    batch = _batch([0.0, 0.0, 1.0], [1.75, 1.0, 3.0])._replace(
        discount=torch.tensor([0.125, 0.5, 0.25]))
    z = lr.td_target(batch)
    torch.testing.assert_close(z, torch.tensor([1.75 + 0.125 * 2.5, 1.0 + 0.5 * 2.5, 3.0])
                               .expand(3, 3))


def test_matd3_smoothing_stays_in_action_bounds() -> None:
    lr = learner(cfg(algo="matd3", target_noise=10.0, target_noise_clip=0.5))
    seen: list[torch.Tensor] = []
    lr.critic_target.register_forward_hook(lambda _m, inp, _o: seen.append(inp[1]))
    batch = _batch([0.0] * 64, [0.0] * 64)
    lr.td_target(batch)
    acts = seen[0]  # the joint target action, (W, M * A)
    assert acts.abs().max() <= 1.0
    clean = lr.actor_target(batch.next_obs).transpose(0, 1).reshape(64, 9)
    diff = (acts - clean).abs()
    assert diff.max() <= 0.5 + 1e-6 and diff.max() > 0.1


def test_matd3_delays_the_actor() -> None:
    lr = learner(cfg(algo="matd3", policy_delay=2))
    gen = torch.Generator().manual_seed(3)
    outs = [lr.update(random_batch(SPEC, 16, gen)) for _ in range(4)]
    assert ["actor_loss" in o for o in outs] == [False, True, False, True]


@pytest.mark.parametrize("algo", ["maddpg", "matd3"])
def test_critic_warmup_holds_the_actors_and_moves_the_critic_targets(algo: str) -> None:
    lr = learner(cfg(algo=algo, critic_warmup_updates=3))
    gen = torch.Generator().manual_seed(3)
    actor0 = {k: v.clone() for k, v in lr.actor.state_dict().items()}
    target0 = {k: v.clone() for k, v in lr.actor_target.state_dict().items()}
    critic_t0 = {k: v.clone() for k, v in lr.critic_target.state_dict().items()}
    outs = [lr.update(random_batch(SPEC, 16, gen)) for _ in range(3)]
    assert not any("actor_loss" in o for o in outs)
    for now, before in ((lr.actor, actor0), (lr.actor_target, target0)):
        assert all(torch.equal(v, before[k]) for k, v in now.state_dict().items())
    assert all(not torch.equal(v, critic_t0[k]) for k, v in lr.critic_target.state_dict().items())
    # after the warm-up the schedule is the usual one, counted from the first update
    outs = [lr.update(random_batch(SPEC, 16, gen)) for _ in range(2)]
    expect = [True, True] if algo == "maddpg" else [True, False]
    assert ["actor_loss" in o for o in outs] == expect
    assert any(not torch.equal(v, actor0[k]) for k, v in lr.actor.state_dict().items())


def test_per_network_clipping_equals_clip_grad_norm() -> None:
    gen = torch.Generator().manual_seed(4)
    net = StackedMLP(3, 5, (8,), 2, "relu", 1.0, gen)
    x = torch.randn(3, 6, 5, generator=gen) * torch.tensor([0.01, 1.0, 100.0]).view(3, 1, 1)
    net(x).pow(2).sum().backward()
    ref = [[p.grad[g].clone() for p in net.parameters()] for g in range(3)]  # type: ignore[index]
    clip_grad_per_network(list(net.parameters()), 1.0)
    for g in range(3):
        grads = [r.clone().requires_grad_(False) for r in ref[g]]
        params = [nn.Parameter(torch.zeros_like(r)) for r in grads]
        for p, gr in zip(params, grads, strict=True):
            p.grad = gr
        nn.utils.clip_grad_norm_(params, 1.0)
        for p, q in zip(params, net.parameters(), strict=True):
            torch.testing.assert_close(p.grad, q.grad[g])  # type: ignore[index]


def test_td3_bc_actor_loss_on_hand_computed_terms() -> None:
    lr = learner(cfg(bc_alpha=2.5, action_reg=0.0))
    batch = random_batch(SPEC, 32, torch.Generator().manual_seed(4))
    with torch.no_grad():
        mu = lr.actor(batch.obs)
        q = lr.critic(*lr.actor_critic_input(batch.obs, batch.actions, mu, batch.state))[0]
    lam = 2.5 / q.abs().mean(dim=-1)
    bc = (mu - batch.actions).pow(2).sum(dim=-1).mean(dim=-1)
    want = -(lam * q.mean(dim=-1) - bc).sum() / 3
    got = lr._actor_step(batch)
    torch.testing.assert_close(got, want)
    # the pull toward the buffer's actions: with the critic's term negligible, actor steps move
    # mu(o) toward the stored actions
    tiny = learner(cfg(bc_alpha=1e-6, action_reg=0.0, actor_lr=1e-2))
    before = (tiny.actor(batch.obs) - batch.actions).pow(2).mean()
    for _ in range(30):
        tiny._actor_step(batch)
    assert (tiny.actor(batch.obs) - batch.actions).pow(2).mean() < 0.8 * before


class LoopIDDPG:
    """Independent DDPG learners, written out: agent j's critic reads only (o_j, a_j) and its
    target only (o'_j, mu'_j(o'_j)) (the paper's IDDPG baseline, section 5.1)."""

    def __init__(self, c: TrainConfig) -> None:
        from mcec.bench.train import _mlp

        m, d, a = SPEC.num_agents, SPEC.obs_dim, SPEC.act_dim
        h_a, h_c = c.network.actor_hidden, c.network.critic_hidden
        self.c, self.m = c, m
        self.actors = [_mlp([d, *h_a, a], nn.Tanh()) for _ in range(m)]
        self.critics = [_mlp([d + a, *h_c, 1], None) for _ in range(m)]
        self.actor_t = [_mlp([d, *h_a, a], nn.Tanh()) for _ in range(m)]
        self.critic_t = [_mlp([d + a, *h_c, 1], None) for _ in range(m)]
        self.a_opt = [torch.optim.Adam(x.parameters(), lr=c.actor_lr) for x in self.actors]
        self.c_opt = [torch.optim.Adam(x.parameters(), lr=c.critic_lr) for x in self.critics]

    def update(self, b: Batch) -> None:
        c = self.c
        for j in range(self.m):
            o, a, no = b.obs[j], b.actions[j], b.next_obs[j]
            with torch.no_grad():
                q_next = self.critic_t[j](torch.cat([no, self.actor_t[j](no)], 1)).squeeze(1)
                z = b.rewards[j] + c.gamma * (1 - b.terminated) * q_next
            loss = (self.critics[j](torch.cat([o, a], 1)).squeeze(1) - z).pow(2).mean()
            self.c_opt[j].zero_grad()
            loss.backward()
            nn.utils.clip_grad_norm_(self.critics[j].parameters(), c.grad_clip_norm)
            self.c_opt[j].step()
            a_loss = -self.critics[j](torch.cat([o, self.actors[j](o)], 1)).mean()
            self.a_opt[j].zero_grad()
            a_loss.backward()
            nn.utils.clip_grad_norm_(self.actors[j].parameters(), c.grad_clip_norm)
            self.a_opt[j].step()
        with torch.no_grad():
            for src, dst in zip(self.actors + self.critics, self.actor_t + self.critic_t,
                                strict=True):
                for p, t in zip(src.parameters(), dst.parameters(), strict=True):
                    t.lerp_(p, c.tau)


def test_iddpg_update_equals_independent_learners() -> None:
    """Three IDDPG updates of the stacked learner and of M independent DDPG learners agree."""
    c = cfg(algo="iddpg", action_reg=0.0, grad_clip_norm=0.5)
    assert_updates_agree(learner(c), LoopIDDPG(c), seed=6)
