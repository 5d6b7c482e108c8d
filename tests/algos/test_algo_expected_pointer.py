"""``pointer_gradient: expected``: the set critic evaluated at every node's command, and the
actor update that compares those values instead of following eq. 24's action-gradient."""

from __future__ import annotations

import pytest
import torch
from test_algo_set_networks import SET, _critic, _env, _learner, _random_obs

from mcec.algos import NetworkConfig, TrainConfig
from mcec.algos.buffer import Batch
from mcec.algos.features import SET_NODE_FEATURES, NodeFeatures, preimage_rows
from mcec.algos.learner import Learner
from mcec.algos.objectives import ExpectedPointer, PriorKL
from mcec.algos.set_networks import SetActor, SetCritic
from mcec.bench.train import played_buffer
from mcec.config import EnvConfig
from mcec.envs.vector import BSSNVecEnv

POINTER = NetworkConfig(actor_hidden=(8,), critic_hidden=(8,), actor_head="pointer",
                        pointer_mode="straight_through", set_embed=(4,))


def _joint(x: torch.Tensor) -> torch.Tensor:
    return x.transpose(0, 1).reshape(x.shape[1], -1)


def _readout_critic(cfg: EnvConfig, scope: str) -> SetCritic:
    return SetCritic(3, NodeFeatures.for_env(cfg, 0, 0), 3, (16,), (8,), heads=2, scope=scope,
                     activation="relu", final_init=0.5,
                     generator=torch.Generator().manual_seed(3), readout_scale=0.05, hover=0.1)


@pytest.mark.parametrize("readout", [False, True])
@pytest.mark.parametrize("scope", ["joint", "local"])
def test_candidate_values_equal_one_critic_call_per_candidate(scope: str, readout: bool) -> None:
    cfg = _env(n=5, m=3)
    obs = _random_obs(cfg, 3, 4, seed=2)  # (M, B, D)
    gen = torch.Generator().manual_seed(1)
    acts = torch.rand(3, 4, 3, generator=gen) * 2 - 1
    cand = torch.rand(3, 4, 6, 3, generator=gen) * 2 - 1  # (M, B, C, A)
    critic = _readout_critic(cfg, scope) if readout else _critic(cfg, scope, 3)
    if scope == "joint":
        x, a = _joint(obs), _joint(acts)[None].expand(3, -1, -1)  # eq. 24's per-agent copies
    else:
        x, a = obs, acts
    q = critic(x, a, own_candidates=cand)
    assert q.shape == (2, 3, 4, 6)
    for i in range(6):
        # agent j's own action set to candidate i, the teammates' left as they are
        if scope == "joint":
            per_agent = []
            for j in range(3):
                mixed = acts.clone()
                mixed[j] = cand[j, :, i]
                per_agent.append(_joint(mixed))
            a_i = torch.stack(per_agent)  # (M, B, M A)
        else:
            a_i = cand[:, :, i]
        torch.testing.assert_close(q[..., i], critic(x, a_i))


def test_candidates_are_every_nodes_command_with_the_softmax_weights() -> None:
    cfg = _env(n=5, m=3)
    obs = _random_obs(cfg, 3, 4, seed=2)
    feats = NodeFeatures.for_env(cfg, 0, 0)
    actor = SetActor(feats, 3, (8,), (4,), activation="relu", final_init=0.5,
                     generator=torch.Generator().manual_seed(0), head="pointer", prior=1.0,
                     straight_through=True, hover=0.1)
    a, pre, logits, cand = actor.candidates(obs)
    w = torch.softmax(logits, dim=-1)
    a2, pre2 = actor.act_and_pre(obs)
    torch.testing.assert_close(a, a2)
    torch.testing.assert_close(pre, pre2)
    assert w.shape == (3, 4, 5) and cand.shape == (3, 4, 5, 3)
    torch.testing.assert_close(w.sum(dim=-1), torch.ones(3, 4))
    # the executed action is the command toward the most probable node
    best = w.argmax(dim=-1, keepdim=True)
    chosen = torch.gather(cand, 2, best[..., None].expand(-1, -1, 1, 3)).squeeze(2)
    torch.testing.assert_close(a, chosen)
    # the non-horizontal component is the actor's own for every candidate
    torch.testing.assert_close(cand[..., 2], a[..., 2:3].expand(-1, -1, 5))
    with pytest.raises(ValueError, match="pointer head"):
        SetActor(feats, 3, (8,), (4,), activation="relu", final_init=0.5,
                 generator=torch.Generator().manual_seed(0)).candidates(obs)


@pytest.mark.parametrize("algo", ["maddpg", "iddpg", "matd3"])
def test_expected_update_raises_the_expected_value_under_a_fixed_critic(algo: str) -> None:
    env_cfg = _env(n=5, m=3)
    cfg = TrainConfig(algo=algo, features=SET, batch_size=32, warmup_steps=8, buffer_size=256,
                      network=POINTER, pointer_gradient="expected", actor_lr=3e-3,
                      action_reg=0.0, grad_clip_norm=None)
    learner = _learner(cfg, env_cfg)
    assert isinstance(learner.objective, ExpectedPointer)
    batch = played_buffer(BSSNVecEnv(env_cfg, 4), 16).sample(32, learner.gen)
    with torch.no_grad():
        q0 = learner.objective.values(learner, batch)[0]
    a0 = {k: v.clone() for k, v in learner.actor.state_dict().items()}
    for _ in range(5):
        learner._actor_step(batch)
    with torch.no_grad():
        q1 = learner.objective.values(learner, batch)[0]
    # the critic did not move, so the actor's steps must have raised sum_i w_i Q_i for every agent
    assert torch.all(q1.mean(dim=-1) > q0.mean(dim=-1))
    changed = {k for k, v in learner.actor.state_dict().items() if not torch.equal(a0[k], v)}
    assert {"key.weight", "query.weight", "score.weight", "prior.weight"} <= changed


def test_expected_value_is_the_softmax_mean_of_the_candidates_values() -> None:
    env_cfg = _env(n=5, m=3)
    cfg = TrainConfig(algo="maddpg", features=SET, batch_size=8, warmup_steps=8,
                      buffer_size=64, network=POINTER, pointer_gradient="expected")
    learner = _learner(cfg, env_cfg)
    batch = played_buffer(BSSNVecEnv(env_cfg, 4), 4).sample(8, learner.gen)
    with torch.no_grad():
        q = learner.objective.values(learner, batch)[0]
        _, _, logits, cand = learner.actor.candidates(batch.obs)
        w = torch.softmax(logits, dim=-1)
        values = []
        for i in range(5):
            x, mixed = learner.actor_critic_input(batch.obs, batch.actions, cand[:, :, i],
                                                  batch.state)
            values.append(learner.critic(x, mixed)[0])  # (M, W)
    torch.testing.assert_close(q, (w * torch.stack(values, dim=-1)).sum(dim=-1))


def test_expected_gradient_needs_set_critics_and_the_pointer() -> None:
    with pytest.raises(ValueError, match="pointer_gradient"):
        TrainConfig(features=SET, pointer_gradient="expected")
    with pytest.raises(ValueError, match="pointer_gradient"):
        TrainConfig(features={"kind": "set", "critic_view": "egocentric"}, network=POINTER,
                    pointer_gradient="expected")
    with pytest.raises(ValueError, match="pointer_gradient"):
        TrainConfig(features={"kind": "egocentric"}, network=POINTER,
                    pointer_gradient="expected")


def _cql_learner(alpha: float) -> tuple[Learner, Batch]:
    env_cfg = _env(n=5, m=3)
    cfg = TrainConfig(algo="maddpg", features=SET, batch_size=16, warmup_steps=8,
                      buffer_size=64, network=POINTER, cql_alpha=alpha)
    learner = _learner(cfg, env_cfg)
    return learner, played_buffer(BSSNVecEnv(env_cfg, 4), 4).sample(16, learner.gen)


def test_conservative_term_is_logsumexp_over_live_nodes_minus_the_buffer_value() -> None:
    learner, batch = _cql_learner(1.0)
    with torch.no_grad():
        q = learner.critic(*learner.critic_input(batch.obs, batch.actions, None))  # (K, M, W)
        got = learner.critic_terms[0](learner, batch, q)
        _, nodes, _ = learner.actor.features.set_view(batch.obs)
        expect = torch.zeros(())
        for j in range(3):
            for w in range(16):
                values = []
                for i in range(5):
                    if nodes[j, w, i, SET_NODE_FEATURES.index("dead")] > 0:  # not a move
                        continue
                    own = batch.actions[:, w].clone()  # (M, A)
                    own[j, :2] = learner.actor.candidates(batch.obs)[3][j, w, i, :2]
                    x, a = learner.critic_input(batch.obs[:, w:w + 1], own[:, None], None)
                    values.append(learner.critic(x, a)[0, j, 0])
                expect += torch.logsumexp(torch.stack(values), dim=0) - q[0, j, w]
    torch.testing.assert_close(got, expect / 16)


def test_conservative_step_lowers_the_other_nodes_values_against_the_buffers() -> None:
    learner, batch = _cql_learner(1.0)
    learner.cfg = learner.cfg.model_copy(update={"gamma": 0.0})  # isolate the penalty's pull

    def gap() -> float:
        with torch.no_grad():
            q = learner.critic(*learner.critic_input(batch.obs, batch.actions, None))
            return float(learner.critic_terms[0](learner, batch, q))

    before = gap()
    for _ in range(20):
        out = learner.update(batch)
    assert "cql_gap" in out and gap() < before


def test_conservative_critics_need_the_straight_through_set_pointer() -> None:
    with pytest.raises(ValueError, match="cql_alpha"):
        TrainConfig(features=SET, network=NetworkConfig(actor_head="pointer"), cql_alpha=1.0)
    with pytest.raises(ValueError, match="cql_alpha"):
        TrainConfig(features={"kind": "egocentric"}, network=POINTER, cql_alpha=1.0)


def test_target_readout_is_the_embedding_of_the_node_the_command_flies_to() -> None:
    cfg = _env(n=5, m=3)
    obs = _random_obs(cfg, 3, 4, seed=2)
    critic = _readout_critic(cfg, "local")
    own, nodes, _ = critic.features.set_view(obs)
    e = critic.nodes(nodes.reshape(1, 12, 5, -1), own.reshape(1, 12, -1)).view(3, 4, 5, -1)
    cmd = preimage_rows(nodes[..., 0:2], 0.1)  # (M, B, N, 2)
    live = nodes[..., SET_NODE_FEATURES.index("dead")] == 0
    acts = torch.cat([cmd, torch.zeros(3, 4, 5, 1)], dim=-1)  # every node's command
    got = critic._target(nodes, e, acts)  # (M, B, C = N, d)
    gaps = (cmd[..., :, None, :] - cmd[..., None, :, :]).norm(dim=-1)  # (M, B, N, N)
    gaps = gaps + torch.eye(5) * 10  # a node's own command is not a rival
    # where a live node's command is at least 0.3 from every other live node's, it alone is read
    rivals = torch.where(live[..., None, :], gaps, torch.full_like(gaps, 10.0))
    alone = live & (rivals.min(dim=-1).values > 0.3)
    assert alone.sum() >= 10
    torch.testing.assert_close(got[alone], e[alone], atol=1e-6, rtol=0)


def test_target_readout_needs_set_critics() -> None:
    with pytest.raises(ValueError, match="critic_readout"):
        TrainConfig(features={"kind": "set", "critic_view": "egocentric"},
                    network=NetworkConfig(critic_readout="target"))
    TrainConfig(features=SET, network=NetworkConfig(critic_readout="target"))


@pytest.mark.parametrize("gradient", ["expected", "deterministic"])
def test_prior_kl_is_zero_at_the_start_and_anchors_the_pointer(gradient: str) -> None:
    """KL(pi || pi_0) against the frozen initial actor: 0 before any step, equal to the hand
    formula after some, and with a large weight the actor's steps leave the pointer's softmax
    closer to its start than without."""
    env_cfg = _env(n=5, m=3)

    def make(kl: float) -> Learner:
        cfg = TrainConfig(algo="maddpg", features=SET, batch_size=32, warmup_steps=8,
                          buffer_size=256, network=POINTER, pointer_gradient=gradient,
                          actor_lr=3e-2, action_reg=0.0, grad_clip_norm=None, prior_kl=kl)
        return _learner(cfg, env_cfg)

    batch = played_buffer(BSSNVecEnv(env_cfg, 4), 16).sample(32, torch.Generator().manual_seed(0))
    free, anchored = make(1e-9), make(10.0)
    start = torch.log_softmax(free.actor.candidates(batch.obs)[2], dim=-1).detach()

    def learner_kl(lr: Learner) -> torch.Tensor:
        with torch.no_grad():
            return PriorKL.divergence(lr, batch.obs, lr.actor.candidates(batch.obs)[2])

    assert float(learner_kl(anchored).abs().max()) < 1e-6
    stats: dict[str, torch.Tensor] = {}
    for _ in range(10):
        free._actor_step(batch)
        anchored._actor_step(batch, stats)

    def kl(lr: Learner) -> torch.Tensor:
        with torch.no_grad():
            logp = torch.log_softmax(lr.actor.candidates(batch.obs)[2], dim=-1)
        return (logp.exp() * (logp - start)).sum(dim=-1).mean(dim=-1)  # (M,)

    torch.testing.assert_close(learner_kl(anchored), kl(anchored))
    assert torch.all(kl(anchored) < kl(free)) and float(kl(free).min()) > 0
    assert "prior_kl" in stats


def test_prior_kl_reference_survives_a_checkpoint_and_is_required() -> None:
    from mcec.algos import CheckpointError

    env_cfg = _env(n=5, m=3)
    cfg = TrainConfig(algo="maddpg", features=SET, batch_size=32, warmup_steps=8,
                      buffer_size=256, network=POINTER, actor_lr=3e-2, prior_kl=1.0)
    lr = _learner(cfg, env_cfg)
    batch = played_buffer(BSSNVecEnv(env_cfg, 4), 16).sample(32, torch.Generator().manual_seed(0))
    ref = {k: v.clone() for k, v in lr.actor.state_dict().items()}
    for _ in range(3):
        lr.update(batch)
    state = lr.state_dict()
    again = _learner(cfg.model_copy(update={"seed": 5}), env_cfg)
    again.load_state_dict(state)
    assert again.actor_ref is not None
    for k, v in again.actor_ref.state_dict().items():
        assert torch.equal(v, ref[k])  # the start, not the trained actor
    del state["actor_ref"]
    with pytest.raises(CheckpointError, match="actor_ref"):
        again.load_state_dict(state)
    with pytest.raises(ValueError, match="prior_kl"):
        TrainConfig(prior_kl=1.0)
