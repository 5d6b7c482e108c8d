"""The set networks (``features.kind: set``): the set view on hand-computed values, the
invariances that make a policy independent of N and M, and the learner and policy loading."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import torch
from algos_helpers import tiny_cfg

from mcec.algos import (
    CheckpointError,
    FeatureConfig,
    NetworkConfig,
    TrainConfig,
    Trainer,
    bssn_factory,
    load_policy,
)
from mcec.algos.features import SET_NODE_FEATURES, NodeFeatures
from mcec.algos.learner import Learner
from mcec.algos.models import make_actor
from mcec.algos.set_networks import SetActor, SetCritic, pool
from mcec.algos.vecenv import AgentSpec
from mcec.config import EnvConfig, load_env_config
from mcec.envs.vector import BSSNVecEnv
from mcec.sim.observation import observation_dim, observation_layout, state_dim

SET = FeatureConfig(kind="set")
OBS_FLAGS = {"observation.see_teammates": True, "observation.global_nodes": True}


def _env(n: int = 3, m: int = 2, **kw: object) -> EnvConfig:
    return load_env_config("paper", {"scenario.num_nodes": n, "scenario.num_uavs": m,
                                     "scenario.episode_steps": 20, **OBS_FLAGS, **kw})


def _obs(cfg: EnvConfig) -> np.ndarray:
    """(1, obs_dim) for UAV 0 of :func:`_env`: nodes 100 m east (energy 0.5), 10 m east
    (0.3) and dead at (-200 m, +300 m) (0 on a fresh reading); the teammate 120 m east."""
    lay = observation_layout(cfg)
    o = np.zeros(observation_dim(cfg), dtype=np.float32)
    o[lay["position"]] = [0.5, 0.4, 1.0]
    o[lay["battery"]] = 0.9
    o[lay["energy"]], o[lay["age"]] = [0.5, 0.3, 0.0], [0.0, 0.0, 0.0]
    o[lay["node_x"]], o[lay["node_y"]] = [0.1, 0.01, -0.2], [0.0, 0.0, 0.3]
    o[lay["teammates"]] = [0.12, 0.0]
    return o[None]


def test_set_view_on_hand_computed_values() -> None:
    cfg = _env()
    feats = NodeFeatures.for_env(cfg, 0, 0)
    own, nodes, team = feats.set_view(torch.as_tensor(_obs(cfg)))
    assert own.shape == (1, 7) and nodes.shape == (1, 3, len(SET_NODE_FEATURES))
    assert team.shape == (1, 1, 4)
    col = {k: i for i, k in enumerate(SET_NODE_FEATURES)}
    n = nodes[0].numpy()
    np.testing.assert_allclose(n[:, col["dead"]], [0, 0, 1])
    # the teammate sits 20 m beyond node 0 and 110 m beyond node 1 (units of L = 1000 m)
    d2 = np.hypot(0.32, 0.3)
    np.testing.assert_allclose(n[:, col["team_dist"]], [0.02, 0.11, d2], rtol=1e-5)
    np.testing.assert_allclose(n[:, col["team_closer"]], [1, 0, 0])
    # reach commands saturate at one slot's flight (V_max 20 m/s x 1 s... = reach / L)
    reach = cfg.uav.max_speed_mps * cfg.scenario.slot_s / cfg.scenario.area_size_m
    np.testing.assert_allclose(n[1, 0], 0.01 / max(0.01, reach), rtol=1e-5)
    np.testing.assert_allclose(team[0, 0].numpy(),
                               [0.12, 0.0, min(1.0, 0.12 / reach), 0.0], rtol=1e-5)


def test_set_view_without_teammates_reports_them_far() -> None:
    cfg = load_env_config("paper", {"scenario.num_nodes": 3, "scenario.num_uavs": 2})
    feats = NodeFeatures.for_env(cfg, 0, 0)
    obs = torch.zeros(2, observation_dim(cfg))
    _, nodes, team = feats.set_view(obs)
    assert team.shape == (2, 0, 4)
    assert torch.all(nodes[..., SET_NODE_FEATURES.index("team_dist")] == 2.0 ** 0.5)


def test_pool_is_mean_and_max_and_zero_for_an_empty_set() -> None:
    x = torch.tensor([[[[1.0, -2.0], [3.0, 0.0]]]])  # (1, 1, 2, 2)
    np.testing.assert_allclose(pool(x)[0, 0].numpy(), [2.0, -1.0, 3.0, 0.0])
    assert torch.equal(pool(torch.zeros(1, 4, 0, 3)), torch.zeros(1, 4, 6))


def _actor(cfg: EnvConfig, head: str, seed: int = 0) -> SetActor:
    return SetActor(NodeFeatures.for_env(cfg, 0, 0), 3, (16,), (8,), activation="relu",
                    final_init=0.5, generator=torch.Generator().manual_seed(seed), head=head)


def _random_obs(cfg: EnvConfig, m: int, b: int, seed: int) -> torch.Tensor:
    env = BSSNVecEnv(cfg, b)
    obs, _ = env.reset(seed=seed)
    rng = np.random.default_rng(seed)
    for _ in range(3):
        obs, *_ = env.step(rng.uniform(-1, 1, (b, m, 3)))
    return torch.as_tensor(obs).transpose(0, 1)  # (M, B, D)


def _permute_nodes(cfg: EnvConfig, obs: torch.Tensor, perm: np.ndarray) -> torch.Tensor:
    lay, out = observation_layout(cfg), obs.clone()
    for key in ("energy", "age", "node_x", "node_y"):
        block = obs[..., lay[key]]
        out[..., lay[key]] = block[..., torch.as_tensor(perm)]
    return out


def _duplicate_nodes(cfg: EnvConfig, big: EnvConfig, obs: torch.Tensor) -> torch.Tensor:
    """Observations of ``cfg`` (N nodes) as ``big`` (2N) sees them with every node twice."""
    lay, lay2 = observation_layout(cfg), observation_layout(big)
    out = torch.zeros(*obs.shape[:-1], observation_dim(big))
    out[..., :7] = obs[..., :7]
    for key in ("energy", "age", "node_x", "node_y"):
        out[..., lay2[key]] = obs[..., lay[key]].repeat(1, 1, 2)
    out[..., lay2["teammates"]] = obs[..., lay["teammates"]]
    return out


@pytest.mark.parametrize("head", ["mlp", "pointer"])
def test_actor_ignores_node_order_and_duplicated_nodes(head: str) -> None:
    cfg, big = _env(n=6, m=3), _env(n=12, m=3)
    actor = _actor(cfg, head)
    obs = _random_obs(cfg, 3, 4, seed=1)
    a = actor(obs)
    perm = np.random.default_rng(0).permutation(6)
    torch.testing.assert_close(actor(_permute_nodes(cfg, obs, perm)), a)
    # mean and max pooling, and a softmax over two copies of each logit, see no difference:
    # the same weights on twice the nodes give the same actions
    bigger = _actor(big, head)
    bigger.load_state_dict(actor.state_dict())
    torch.testing.assert_close(bigger(_duplicate_nodes(cfg, big, obs)), a)


def test_one_actor_runs_on_any_node_and_uav_count() -> None:
    actor = _actor(_env(n=6, m=3), "pointer")
    for n, m in ((6, 3), (24, 3), (6, 1), (24, 5)):
        cfg = _env(n=n, m=m)
        moved = _actor(cfg, "pointer")
        moved.load_state_dict(actor.state_dict())
        a = moved(_random_obs(cfg, m, 2, seed=n + m))
        assert a.shape == (m, 2, 3) and torch.isfinite(a).all()
        assert torch.all(torch.hypot(a[..., 0], a[..., 1]) <= 1.0 + 1e-6)


def test_pointer_gives_dead_nodes_no_weight() -> None:
    cfg = _env()
    actor = _actor(cfg, "pointer")
    obs = torch.as_tensor(_obs(cfg))[None].expand(2, 1, -1).clone()
    lay = observation_layout(cfg)
    obs[..., lay["energy"].start + 1] = 0.0  # node 1 dies too: only node 0 is alive
    a = actor(obs)
    torch.testing.assert_close(a[..., :2], torch.tensor([1.0, 0.0]).expand(2, 1, 2))


def _critic(cfg: EnvConfig, scope: str, m: int) -> SetCritic:
    return SetCritic(m, NodeFeatures.for_env(cfg, 0, 0), 3, (16,), (8,), heads=2, scope=scope,
                     activation="relu", final_init=0.5,
                     generator=torch.Generator().manual_seed(3))


def test_joint_set_critic_is_equivariant_to_the_agents_order() -> None:
    cfg = _env(n=5, m=3)
    obs = _random_obs(cfg, 3, 4, seed=2)  # (M, B, D)
    acts = torch.rand(3, 4, 3, generator=torch.Generator().manual_seed(0)) * 2 - 1
    critic = _critic(cfg, "joint", 3)

    def joint(x: torch.Tensor) -> torch.Tensor:
        return x.transpose(0, 1).reshape(x.shape[1], -1)

    q = critic(joint(obs), joint(acts))  # (K, M, B)
    assert q.shape == (2, 3, 4)
    # swapping UAVs 0 and 2 swaps their values; the teammate offsets in the observation
    # are not read by the joint critic (it takes the positions), so nothing else must move
    p = torch.tensor([2, 1, 0])
    torch.testing.assert_close(critic(joint(obs[p]), joint(acts[p])), q[:, p])
    # eq. 24's per-agent copies of the joint action: equal copies give the same values
    copies = joint(acts)[None].expand(3, -1, -1)
    torch.testing.assert_close(critic(joint(obs), copies), q)


def test_joint_set_critic_reads_teammates_actions_and_positions() -> None:
    cfg = _env(n=5, m=3)
    obs = _random_obs(cfg, 3, 4, seed=2)
    x = obs.transpose(0, 1).reshape(4, -1)
    acts = torch.zeros(4, 9)
    critic = _critic(cfg, "joint", 3)
    q = critic(x, acts)
    moved = acts.clone()
    moved[:, 3] = 1.0  # UAV 1's x velocity
    q2 = critic(x, moved)
    assert torch.all(q2[:, 0] != q[:, 0]) and torch.all(q2[:, 2] != q[:, 2])


def test_set_learner_trains_and_a_policy_transfers(tmp_path: Path) -> None:
    env_cfg = _env(n=6, m=2)
    cfg = tiny_cfg(algo="matd3", episodes=4, hover_deadzone=0.1, features=SET,
                   network=NetworkConfig(actor_hidden=(16,), critic_hidden=(16,),
                                         actor_head="pointer", set_embed=(8,)),
                   eval_interval=0, env_overrides={})
    trainer = Trainer(cfg, bssn_factory(env_cfg), tmp_path / "run", env_cfg)
    before = {k: v.clone() for k, v in trainer.learner.actor.state_dict().items()}
    trainer.train()
    after = trainer.learner.actor.state_dict()
    assert any(not torch.equal(before[k], after[k]) for k in before)
    env = BSSNVecEnv(env_cfg, 2)
    obs, _ = env.reset(seed=5)
    expect = trainer.policy().act(obs, env)
    np.testing.assert_array_equal(load_policy(tmp_path / "run", env_cfg).act(obs, env), expect)
    for n, m in ((12, 2), (6, 3), (18, 4)):
        other = _env(n=n, m=m)
        pol = load_policy(tmp_path / "run", other)
        env2 = BSSNVecEnv(other, 2)
        obs2, _ = env2.reset(seed=1)
        assert pol.act(obs2, env2).shape == (2, m, 3)
    with pytest.raises(CheckpointError, match="observations"):
        load_policy(tmp_path / "run", _env(n=12, m=2, **{"observation.global_nodes": False}))


def test_fixed_length_policy_still_refuses_another_size(tmp_path: Path) -> None:
    env_cfg = _env(n=6, m=2)
    cfg = tiny_cfg(episodes=2, eval_interval=0, features=FeatureConfig(kind="egocentric",
                   k_nearest=2, k_neediest=2))
    Trainer(cfg, bssn_factory(env_cfg), tmp_path / "run", env_cfg).train()
    with pytest.raises(CheckpointError, match="num_agents"):
        load_policy(tmp_path / "run", _env(n=6, m=3))


def _learner(cfg: TrainConfig, env_cfg: EnvConfig) -> Learner:
    """The learner of ``cfg`` for M = 3 UAVs on ``env_cfg``, features built for it."""
    from mcec.algos.features import make_features

    spec = AgentSpec(3, observation_dim(env_cfg), 3, state_dim(env_cfg))
    return Learner(cfg, spec, torch.Generator().manual_seed(0),
                   features=make_features(cfg, env_cfg))


@pytest.mark.parametrize("algo", ["maddpg", "iddpg", "matd3"])
def test_set_learner_update_changes_every_network(algo: str) -> None:
    env_cfg = _env(n=5, m=3)
    cfg = TrainConfig(algo=algo, features=SET, batch_size=8, warmup_steps=8, buffer_size=64,
                      network=NetworkConfig(actor_hidden=(8,), critic_hidden=(8,),
                                            actor_head="pointer", set_embed=(4,)))
    learner = _learner(cfg, env_cfg)
    assert isinstance(learner.actor, SetActor) and isinstance(learner.critic, SetCritic)
    from mcec.bench.train import played_buffer

    buf = played_buffer(BSSNVecEnv(env_cfg, 4), 4)
    a0 = {k: v.clone() for k, v in learner.actor.state_dict().items()}
    c0 = {k: v.clone() for k, v in learner.critic.state_dict().items()}
    for _ in range(2):
        out = learner.update(buf.sample(8, learner.gen))
    assert torch.isfinite(out["critic_loss"])
    assert all(not torch.equal(c0[k], v) for k, v in learner.critic.state_dict().items())
    changed = [k for k, v in learner.actor.state_dict().items() if not torch.equal(a0[k], v)]
    # every actor weight gets a gradient except none: the team encoder reads offsets, the
    # pointer reads keys and queries
    assert set(changed) == set(a0)


def test_pointer_prior_prefers_near_needy_nodes_no_teammate_is_nearer_to() -> None:
    cfg = _env()
    actor = SetActor(NodeFeatures.for_env(cfg, 0, 0), 3, (16,), (8,), activation="relu",
                     final_init=0.5, generator=torch.Generator().manual_seed(0), head="pointer",
                     prior=10.0)
    with torch.no_grad():
        actor.score.weight.zero_()  # only the prior term is left
    obs = torch.as_tensor(_obs(cfg))[None]
    a = actor(obs)[0, 0]
    # node 0: 100 m, energy 0.5, the teammate is nearer; node 1: 10 m, energy 0.3; node 2 dead
    logits = torch.tensor([-10.0 * (0.1 + 0.5 + 1.0), -10.0 * (0.01 + 0.3)])
    w = torch.softmax(logits, dim=0)
    reach = cfg.uav.max_speed_mps * cfg.scenario.slot_s / cfg.scenario.area_size_m
    reach_x = torch.tensor([1.0, 0.01 / max(0.01, reach)])
    torch.testing.assert_close(a[0], (w * reach_x).sum())
    torch.testing.assert_close(a[1], torch.tensor(0.0))


def _charging_obs(cfg: EnvConfig, energy: list[float], east_m: list[float]) -> torch.Tensor:
    """(1, 1, obs_dim) for UAV 0 of :func:`_env`: the nodes ``east_m`` east of it (L = 1000 m),
    fresh readings, no teammate near."""
    lay = observation_layout(cfg)
    o = np.zeros(observation_dim(cfg), dtype=np.float32)
    o[lay["position"]], o[lay["battery"]] = [0.5, 0.5, 1.0], 0.9
    o[lay["energy"]], o[lay["age"]] = energy, 0.0
    o[lay["node_x"]] = np.asarray(east_m) / cfg.scenario.area_size_m
    o[lay["teammates"]] = [0.4, 0.4]
    return torch.as_tensor(o)[None, None]


def test_charging_feature_marks_the_node_a_hovering_uav_would_charge() -> None:
    cfg = _env()  # charging radius 10 m
    col = SET_NODE_FEATURES.index("charging")
    feats = NodeFeatures.for_env(cfg, 0, 0)

    def charging(energy: list[float], east_m: list[float]) -> list[float]:
        return feats.set_view(_charging_obs(cfg, energy, east_m))[1][0, 0, :, col].tolist()

    assert charging([0.5, 0.5, 0.5], [4.0, 6.0, 300.0]) == [1, 0, 0]  # the nearest only
    assert charging([0.5, 0.5, 0.5], [300.0, -6.0, 200.0]) == [0, 1, 0]
    assert charging([1.0, 0.5, 0.5], [4.0, 6.0, 300.0]) == [0, 0, 0]  # full: nothing to charge
    assert charging([0.0, 0.5, 0.5], [4.0, 6.0, 300.0]) == [0, 0, 0]  # dead (fresh reading 0)
    assert charging([0.5, 0.5, 0.5], [15.0, 20.0, 300.0]) == [0, 0, 0]  # out of range
    big = _env(**{"charging.radius_m": 20.0})
    feats = NodeFeatures.for_env(big, 0, 0)
    assert charging([0.5, 0.5, 0.5], [15.0, 20.0, 300.0]) == [1, 0, 0]


def test_charging_prior_stays_on_the_node_until_it_is_full() -> None:
    """dist -0.5, energy -4, team_closer -3, charging +4 (configs/train/maddpg-set-charge.yaml):
    a UAV 4 m from a node at 0.95 E_cap stays there, though a node 100 m east is at 0.1 and the
    default nearest-neediest prior would leave for it; once the node is full it leaves."""
    cfg = _env()
    weights = {"dist": -0.5, "energy": -4.0, "team_closer": -3.0, "charging": 4.0}

    def pick(energy: list[float], prior_weights: dict[str, float] | None) -> int:
        actor = SetActor(NodeFeatures.for_env(cfg, 0, 0), 3, (16,), (8,), activation="relu",
                         final_init=0.5, generator=torch.Generator().manual_seed(0),
                         head="pointer", prior=1.0, prior_weights=prior_weights)
        with torch.no_grad():
            actor.score.weight.zero_()  # only the prior term is left
        _, _, logits, _ = actor.candidates(_charging_obs(cfg, energy, [4.0, 100.0, 600.0]))
        return int(logits[0, 0].argmax())

    # stay: 4 - 4 * 0.95 - 0.5 * 0.004 = 0.198 > leave: -4 * 0.1 - 0.5 * 0.1 = -0.45
    assert pick([0.95, 0.1, 0.5], weights) == 0
    # full: -4 - 0.002 < -0.45
    assert pick([1.0, 0.1, 0.5], weights) == 1
    # the default: stay -0.95 - 0.004 < leave -0.1 - 0.1
    assert pick([0.95, 0.1, 0.5], None) == 1


def test_prior_weights_reach_the_actor_and_unknown_features_are_named() -> None:
    weights = {"dist": -0.5, "charging": 4.0}
    cfg = TrainConfig(features=SET, network={"actor_head": "pointer", "pointer_prior": 2.0,
                                             "pointer_prior_weights": weights})
    env_cfg = _env()
    actor = make_actor(cfg, AgentSpec.of(BSSNVecEnv(env_cfg, 1)),
                       NodeFeatures.for_env(env_cfg, 0, 0), torch.Generator().manual_seed(0))
    assert isinstance(actor, SetActor)
    w = dict(zip(SET_NODE_FEATURES, actor.prior.weight[0, :, 0].tolist(), strict=True))
    assert w == {k: 2.0 * weights.get(k, 0.0) for k in SET_NODE_FEATURES}
    with pytest.raises(ValueError, match=r"pointer_prior_weights.*'charge'"):
        TrainConfig(network={"pointer_prior_weights": {"charge": 1.0}})


def test_straight_through_pointer_hands_the_env_the_exact_reach_command() -> None:
    from mcec.algos.features import hover_deadzone, preimage_rows

    reach = torch.tensor([[0.0, 0.0], [0.3, 0.4], [0.6, 0.8], [0.05, 0.0]])
    pre = preimage_rows(reach, 0.1)
    np.testing.assert_allclose(np.linalg.norm(pre.numpy(), axis=-1), [0.0, 0.55, 1.0, 0.145],
                               rtol=1e-6)
    np.testing.assert_allclose(hover_deadzone(pre.numpy().astype(np.float64), 0.1),
                               reach.numpy(), atol=1e-7)
    cfg = _env()
    actor = SetActor(NodeFeatures.for_env(cfg, 0, 0), 3, (16,), (8,), activation="relu",
                     final_init=0.5, generator=torch.Generator().manual_seed(0), head="pointer",
                     prior=10.0, straight_through=True, hover=0.1)
    obs = torch.as_tensor(_obs(cfg))[None]
    a = actor(obs).detach().numpy().astype(np.float64)
    reach_1 = 0.01 / max(0.01, cfg.uav.max_speed_mps * cfg.scenario.slot_s
                         / cfg.scenario.area_size_m)
    # the prior picks node 1 (10 m east, no teammate nearer); the env receives its reach exactly
    np.testing.assert_allclose(hover_deadzone(a, 0.1)[0, 0, :2], [reach_1, 0.0], atol=1e-6)


def test_set_actor_with_egocentric_critics() -> None:
    from mcec.algos.networks import Critic

    env_cfg = _env(n=6, m=3)
    cfg = TrainConfig(algo="maddpg", batch_size=8, warmup_steps=8, buffer_size=64,
                      features=FeatureConfig(kind="set", critic_view="egocentric", k_nearest=2,
                                             k_neediest=1),
                      network=NetworkConfig(actor_hidden=(8,), critic_hidden=(8,),
                                            actor_head="pointer", set_embed=(4,)))
    learner = _learner(cfg, env_cfg)
    assert isinstance(learner.actor, SetActor) and isinstance(learner.critic, Critic)
    assert learner.critic_features is not None and learner.critic_features.num_rows == 3
    obs = _random_obs(env_cfg, 3, 4, seed=0)
    x, a = learner.critic_input(obs, torch.zeros(3, 4, 3), None)
    assert x.shape == (4, 3 * learner.critic_features.out_dim) and a.shape == (4, 9)
    assert learner.critic(x, a).shape == (1, 3, 4)


def _per_uav(cfg: EnvConfig, m: int, head: str = "mlp") -> SetActor:
    return SetActor(NodeFeatures.for_env(cfg, 0, 0), 3, (16,), (8,), activation="relu",
                    final_init=0.5, generator=torch.Generator().manual_seed(4), head=head,
                    prior=1.0, groups=m)


@pytest.mark.parametrize("head", ["mlp", "pointer"])
def test_per_uav_set_actor_is_m_shared_actors_side_by_side(head: str) -> None:
    cfg = _env(n=6, m=3)
    actor = _per_uav(cfg, 3, head)
    obs = _random_obs(cfg, 3, 4, seed=1)
    a = actor(obs)
    for j in range(3):
        one = _actor(cfg, head)
        one.load_state_dict({k: v[j:j + 1] for k, v in actor.state_dict().items()})
        torch.testing.assert_close(one(obs[j:j + 1]), a[j:j + 1])
    # the pointer prior is the same for every UAV; the learned weights start apart
    if head == "pointer":
        w = actor.prior.weight
        assert torch.equal(w[0], w[1]) and torch.equal(w[0], w[2])
    assert not torch.equal(actor.out.weight[0], actor.out.weight[1])


def test_per_uav_set_actor_breaks_the_tie_of_co_located_uavs() -> None:
    cfg = _env(n=6, m=3)
    same = _random_obs(cfg, 3, 2, seed=1)[:1].expand(3, -1, -1)  # three UAVs, one observation
    shared = _actor(cfg, "mlp")(same)
    assert torch.equal(shared[0], shared[1]) and torch.equal(shared[0], shared[2])
    apart = _per_uav(cfg, 3)(same)
    assert not torch.allclose(apart[0], apart[1]) and not torch.allclose(apart[1], apart[2])


def test_untrained_per_uav_pointers_still_agree_where_the_prior_decides() -> None:
    # the default small output layer: the prior's term decides the straight-through argmax,
    # and it is the same for every UAV, so untrained they still fly to the same node
    cfg = _env(n=6, m=3)
    actor = SetActor(NodeFeatures.for_env(cfg, 0, 0), 3, (16,), (8,), activation="relu",
                     final_init=3e-3, generator=torch.Generator().manual_seed(4),
                     head="pointer", prior=1.0, straight_through=True, groups=3)
    same = _random_obs(cfg, 3, 4, seed=1)[:1].expand(3, -1, -1)
    a = actor(same)
    torch.testing.assert_close(a[0, :, :2], a[1, :, :2])
    torch.testing.assert_close(a[0, :, :2], a[2, :, :2])


def test_per_uav_set_actor_fits_any_n_but_only_its_m(tmp_path: Path) -> None:
    actor = _per_uav(_env(n=6, m=3), 3, "pointer")
    big = _env(n=24, m=3)
    moved = _per_uav(big, 3, "pointer")
    moved.load_state_dict(actor.state_dict())
    assert moved(_random_obs(big, 3, 2, seed=0)).shape == (3, 2, 3)
    with pytest.raises(ValueError, match=r"one network per UAV for 3 UAVs.*has 2"):
        actor(_random_obs(_env(n=6, m=2), 2, 2, seed=0))
    env_cfg = _env(n=6, m=2)
    cfg = tiny_cfg(episodes=2, hover_deadzone=0.1, features=SET, eval_interval=0,
                   network=NetworkConfig(actor_hidden=(16,), critic_hidden=(16,),
                                         actor_head="pointer", set_embed=(8,),
                                         set_actor="per_uav"), env_overrides={})
    Trainer(cfg, bssn_factory(env_cfg), tmp_path / "run", env_cfg).train()
    bigger = _env(n=12, m=2)
    env = BSSNVecEnv(bigger, 2)
    obs, _ = env.reset(seed=1)
    assert load_policy(tmp_path / "run", bigger).act(obs, env).shape == (2, 2, 3)
    with pytest.raises(CheckpointError, match=r"num_agents: checkpoint 2, env 3.*per_uav"):
        load_policy(tmp_path / "run", _env(n=6, m=3))


def test_per_uav_set_actor_needs_set_features() -> None:
    with pytest.raises(ValueError, match=r"set_actor: per_uav needs features\.kind: set"):
        TrainConfig(network=NetworkConfig(set_actor="per_uav"))


def test_per_uav_set_learner_moves_each_uav_s_actor() -> None:
    env_cfg = _env(n=5, m=3)
    cfg = TrainConfig(algo="maddpg", features=SET, batch_size=8, warmup_steps=8, buffer_size=64,
                      network=NetworkConfig(actor_hidden=(8,), critic_hidden=(8,),
                                            actor_head="pointer", set_embed=(4,),
                                            set_actor="per_uav"))
    learner = _learner(cfg, env_cfg)
    assert isinstance(learner.actor, SetActor) and learner.actor.groups == 3
    from mcec.bench.train import played_buffer

    buf = played_buffer(BSSNVecEnv(env_cfg, 4), 4)
    w0 = learner.actor.out.weight.detach().clone()
    learner.update(buf.sample(8, learner.gen))
    moved = (learner.actor.out.weight.detach() - w0).flatten(1).abs().amax(dim=1)
    assert torch.all(moved > 0)  # every UAV's own network took a step
