"""The hover dead-zone action map and the egocentric node features, on hand-computed values,
and how the trainer, the learner and loaded policies use them."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pytest
import torch
from algos_helpers import tiny_cfg

from mcec.algos import FeatureConfig, Trainer, bssn_factory, load_policy
from mcec.algos.features import (
    NODE_FEATURES,
    NodeFeatures,
    hover_deadzone,
    hover_preimage,
    make_features,
    node_potential,
)
from mcec.algos.learner import Learner
from mcec.algos.vecenv import AgentSpec
from mcec.algos.wrappers import NodeShaping
from mcec.config import EnvConfig, load_env_config
from mcec.envs.vector import BSSNVecEnv
from mcec.sim.observation import observation_dim, observation_layout

# ---------------------------------------------------------------- hover dead-zone


def test_deadzone_hand_computed() -> None:
    a = np.array([[0.3, 0.4, 0.7],     # ||a_xy|| = 0.5 = d: hovers, z untouched
                  [0.6, 0.8, -0.2],    # ||a_xy|| = 1 stays 1
                  [0.45, 0.6, 0.0],    # 0.75 -> (0.75 - 0.5) / 0.5 = 0.5: scale 2/3
                  [0.1, 0.0, 0.0],     # inside: 0
                  [1.0, 1.0, 1.0]])    # sqrt(2) -> (sqrt(2) - 0.5) / 0.5, same direction
    out = hover_deadzone(a, 0.5)
    r = (np.sqrt(2.0) - 0.5) / 0.5 / np.sqrt(2.0)
    expect = np.array([[0.0, 0.0, 0.7], [0.6, 0.8, -0.2], [0.3, 0.4, 0.0], [0.0, 0.0, 0.0],
                       [r, r, 1.0]])
    np.testing.assert_allclose(out, expect, atol=1e-12)
    np.testing.assert_array_equal(a[0], [0.3, 0.4, 0.7])  # the input is not modified
    assert hover_deadzone(a, 0.0) is a


def test_preimage_inverts_the_deadzone() -> None:
    u = np.array([[0.3, 0.4, 0.7], [0.0, 0.0, -0.5], [0.6, 0.8, 0.0], [0.05, 0.0, 0.0]])
    pre = hover_preimage(u, 0.5)
    # ||u|| = 0.5 -> 0.5 + 0.5 * 0.5 = 0.75; 0 -> 0; 1 -> 1; 0.05 -> 0.525
    expect = np.array([[0.45, 0.6, 0.7], [0.0, 0.0, -0.5], [0.6, 0.8, 0.0], [0.525, 0.0, 0.0]])
    np.testing.assert_allclose(pre, expect, atol=1e-12)
    np.testing.assert_allclose(hover_deadzone(pre, 0.5), u, atol=1e-12)


def test_deadzone_makes_noisy_stops_hover_in_the_simulator() -> None:
    # Commanded stop plus sigma-0.2 noise: without the map the UAV's speed exceeds the paper's
    # hover limit 1.5 m/s almost always, with d = 0.5 it almost never does.
    rng = np.random.default_rng(0)
    a = rng.normal(0.0, 0.2, (10_000, 3))
    speed = lambda x: 15.0 * np.minimum(np.hypot(x[:, 0], x[:, 1]), 1.0)  # noqa: E731
    assert (speed(a) <= 1.5).mean() < 0.2
    assert (speed(hover_deadzone(a, 0.5)) <= 1.5).mean() > 0.95


# ---------------------------------------------------------------- node features


def _cfg(**over: Any) -> EnvConfig:
    return load_env_config("paper", {"scenario.num_nodes": 3, "scenario.num_uavs": 2,
                                     "observation.see_teammates": True, **over})


def _obs(cfg: EnvConfig, pos: tuple[float, float], energy: list[float], age: list[float],
         dx: list[float], dy: list[float], team: list[float]) -> np.ndarray:
    """One UAV's observation by the layout's names; x, y of nodes are offsets / L."""
    lay = observation_layout(cfg)
    o = np.zeros(observation_dim(cfg), dtype=np.float32)
    o[lay["position"]] = [pos[0], pos[1], 1.0]
    o[lay["battery"]] = 0.9
    o[lay["depot"]] = np.linspace(0.1, 0.3, lay["depot"].stop - lay["depot"].start)
    o[lay["energy"]], o[lay["age"]] = energy, age
    if cfg.observation.node_frame == "relative":
        o[lay["node_x"]], o[lay["node_y"]] = dx, dy
    else:
        o[lay["node_x"]] = np.add(dx, pos[0])
        o[lay["node_y"]] = np.add(dy, pos[1])
    o[lay["teammates"]] = team
    return o


# Nodes 100 m east (energy 0.5), 10 m east (dead: energy 0 on a fresh reading), and at
# (-200 m, +300 m) (energy 0.2); the teammate 5 m east, 20 m south. L = 1000 m, reach 96 m.
NODES = dict(energy=[0.5, 0.0, 0.2], age=[0.0, 0.0, 0.0], dx=[0.1, 0.01, -0.2],
             dy=[0.0, 0.0, 0.3], team=[0.005, -0.02])
D2 = float(np.hypot(0.2, 0.3))
ROW0 = [1.0, 0.0, 0.1, 0.0, 0.1, 0.5, 0.0]  # 100 m > 96 m: full speed east
ROW1 = [0.01 / 0.096, 0.0, 0.01, 0.0, 0.01, 0.0, 0.0]  # reach in one slot at 10/96 speed
ROW2 = [-0.2 / D2, 0.3 / D2, -0.2, 0.3, D2, 0.2, 0.0]


@pytest.mark.parametrize("frame", ["relative", "absolute"])
def test_node_features_hand_computed(frame: str) -> None:
    cfg = _cfg(**{"observation.node_frame": frame})
    feats = NodeFeatures.for_env(cfg, k_nearest=2, k_neediest=2)
    lay = observation_layout(cfg)
    raw = _obs(cfg, (0.5, 0.4), **NODES)
    out = feats(torch.as_tensor(raw)).numpy()
    head = raw[: lay["depot"].stop]
    team_fine = [0.005 * 1000 / 96, -0.02 * 1000 / 96]
    # nearest: node 1 (10 m), node 0 (100 m); neediest: node 2 (0.2), node 0 (0.5), and the
    # dead node 1 last
    expect = np.concatenate([head, NODES["team"], team_fine, ROW1, ROW0, ROW2, ROW0])
    assert feats.out_dim == len(expect) == len(head) + 4 + 4 * len(NODE_FEATURES)
    np.testing.assert_allclose(out, expect, rtol=1e-5, atol=1e-6)


def test_reach_is_the_fastest_uavs_hop_under_per_uav_speeds() -> None:
    """With uav.speeds_mps the features scale distances by the fastest UAV's hop, as they take
    the largest per-UAV radius, not by uav.max_speed_mps (no UAV's speed then)."""
    per_l = _cfg().scenario.slot_s / _cfg().scenario.area_size_m  # reach is in units of L
    assert NodeFeatures.for_env(_cfg(), 0, 1).reach == pytest.approx(15.0 * per_l)
    mixed = _cfg(**{"uav.speeds_mps": [5.0, 12.0], "uav.max_speed_mps": 15.0})
    assert NodeFeatures.for_env(mixed, 0, 1).reach == pytest.approx(12.0 * per_l)


def test_never_sensed_nodes_rank_neediest_and_batches_match_single_rows() -> None:
    cfg = _cfg()
    feats = NodeFeatures.for_env(cfg, k_nearest=1, k_neediest=1)
    # Local observations: node 1 never sensed (energy 0, age 1), node 2 seen at 0.2 long ago.
    unseen = _obs(cfg, (0.5, 0.4), energy=[0.5, 0.0, 0.2], age=[0.0, 1.0, 0.5],
                  dx=[0.1, 0.01, -0.2], dy=[0.0, 0.0, 0.3], team=[0.0, 0.0])
    seen = _obs(cfg, (0.5, 0.4), **NODES)
    out = feats(torch.as_tensor(np.stack([unseen, seen]))).numpy()
    k = len(NODE_FEATURES)
    np.testing.assert_allclose(out[0, -k:], [*ROW1[:6], 1.0], rtol=1e-5)  # unknown: visit it
    np.testing.assert_allclose(out[1, -k:], ROW2, rtol=1e-5)
    np.testing.assert_allclose(out[1], feats(torch.as_tensor(seen)).numpy())


def test_energy_estimate_drains_old_readings_by_hand() -> None:
    cfg = _cfg()
    # Paper preset: 0.05-0.15 W, 6.4 s slots, T = 500, E_cap = 800 J: 0.1 W x 3200 s = 320 J
    # per unit of age, 0.4 E_cap.
    feats = NodeFeatures.for_env(cfg, k_nearest=0, k_neediest=3, energy_estimate=True)
    assert feats.drain == pytest.approx(0.4)
    # Node 0 read at 0.5 a quarter episode ago (0.5 - 0.1), node 1 dead on a fresh reading,
    # node 2 read at 0.2 three quarters ago (0.2 - 0.3, clipped to 0; not known dead, which
    # takes a fresh reading of 0).
    raw = _obs(cfg, (0.5, 0.4), energy=[0.5, 0.0, 0.2], age=[0.25, 0.0, 0.75],
               dx=[0.1, 0.01, -0.2], dy=[0.0, 0.0, 0.3], team=[0.0, 0.0])
    rows = feats.nodes(torch.as_tensor(raw)).numpy()
    np.testing.assert_allclose(rows[:, 5], [0.4, 0.0, 0.0], atol=1e-6)
    np.testing.assert_allclose(rows[:, 6], [0.25, 0.0, 0.75])  # ages as observed
    # Neediest first: node 2 (estimated 0), node 0 (0.4), and the dead node 1 last; node 2's
    # estimate of 0 does not make it dead.
    k = len(NODE_FEATURES)
    out = feats(torch.as_tensor(raw)).numpy()[-3 * k:].reshape(3, k)
    np.testing.assert_allclose(out[:, 2], [-0.2, 0.1, 0.01], atol=1e-6)
    _, nodes, _ = feats.set_view(torch.as_tensor(raw))
    np.testing.assert_array_equal(nodes[:, 7].numpy(), [0.0, 1.0, 0.0])  # dead
    # Without the option (and with every age 0, as under global_nodes) the reading itself.
    plain = NodeFeatures.for_env(cfg, k_nearest=0, k_neediest=3).nodes(torch.as_tensor(raw))
    np.testing.assert_allclose(plain[:, 5].numpy(), [0.5, 0.0, 0.2])
    fresh = _obs(cfg, (0.5, 0.4), **NODES)
    torch.testing.assert_close(feats(torch.as_tensor(fresh)),
                               NodeFeatures.for_env(cfg, 0, 3)(torch.as_tensor(fresh)))
    assert make_features(tiny_cfg(features=FeatureConfig(kind="set", energy_estimate=True)),
                         cfg).drain == pytest.approx(0.4)  # type: ignore[union-attr]


def test_features_do_not_depend_on_the_node_order() -> None:
    cfg = _cfg()
    feats = NodeFeatures.for_env(cfg, k_nearest=2, k_neediest=2)
    perm = [2, 0, 1]
    shuffled = {k: [v[i] for i in perm] if k != "team" else v for k, v in NODES.items()}
    a = feats(torch.as_tensor(_obs(cfg, (0.5, 0.4), **NODES)))
    b = feats(torch.as_tensor(_obs(cfg, (0.5, 0.4), **shuffled)))
    torch.testing.assert_close(a, b)


def test_node_potential_hand_computed() -> None:
    cfg = _cfg()
    lay = observation_layout(cfg)
    seen = _obs(cfg, (0.5, 0.4), **NODES)
    # node 0 (0.5, 100 m) attracts; node 1 is dead; with full = 0.4 only node 2 (0.2) does
    np.testing.assert_allclose(node_potential(seen, lay, True, 0.9), -0.1, rtol=1e-6)
    np.testing.assert_allclose(node_potential(seen, lay, True, 0.4), -D2, rtol=1e-6)
    # none below 0.1: the floor -sqrt(2); a never-sensed node 10 m away attracts
    np.testing.assert_allclose(node_potential(seen, lay, True, 0.1), -np.sqrt(2.0))
    unseen = _obs(cfg, (0.5, 0.4), energy=[0.5, 0.0, 0.2], age=[0.0, 1.0, 0.0],
                  dx=[0.1, 0.01, -0.2], dy=[0.0, 0.0, 0.3], team=[0.0, 0.0])
    np.testing.assert_allclose(node_potential(np.stack([unseen, seen]), lay, True, 0.9),
                               [-0.01, -0.1], rtol=1e-5)


def test_shaping_is_gamma_phi_next_minus_phi(tmp_path: Path, env_cfg: EnvConfig) -> None:
    env = BSSNVecEnv(env_cfg, 2)
    shaped = NodeShaping(BSSNVecEnv(env_cfg, 2), env_cfg, 3.0, 0.9, 0.9)
    obs, _ = env.reset(seed=0)
    nxt, *_ = env.step(np.full((2, 3, 3), 0.5))
    lay = observation_layout(env_cfg)
    phi0, phi1 = node_potential(obs, lay, True, 0.9), node_potential(nxt, lay, True, 0.9)
    term = np.array([False, True])
    got = shaped.shaping(obs, nxt, term)
    np.testing.assert_allclose(got[0], 0.9 * phi1[0] - phi0[0])
    np.testing.assert_allclose(got[1], -phi0[1])  # after a termination Phi = 0
    assert np.all(phi0 < 0) and not np.allclose(phi0, phi1)
    # the wrapper adds 3 x that to the env's own reward, from the observations it saw
    shaped.reset(seed=0)
    _, r_shaped, term1, _, info = shaped.step(np.full((2, 3, 3), 0.5))
    env.reset(seed=0)
    _, r, *_ = env.step(np.full((2, 3, 3), 0.5))
    np.testing.assert_allclose(r_shaped - r,
                               3.0 * shaped.shaping(obs, info["final_observation"], term1))


def test_features_reject_more_rows_than_nodes() -> None:
    with pytest.raises(ValueError, match="k_nearest 4"):
        NodeFeatures.for_env(_cfg(), k_nearest=4, k_neediest=0)


# ---------------------------------------------------------------- learner, trainer, policy

EGO = FeatureConfig(kind="egocentric", k_nearest=2, k_neediest=2)


@pytest.mark.parametrize("algo, critic_input, critic_reads",
                         [("maddpg", "joint-obs", "joint"), ("iddpg", "joint-obs", "own"),
                          ("maddpg", "state", "state")])
def test_learner_reads_features_in_actor_and_critic(algo: str, critic_input: str,
                                                    critic_reads: str) -> None:
    cfg_env = _cfg()
    env = BSSNVecEnv(cfg_env, 1)
    spec = AgentSpec.of(env)
    cfg = tiny_cfg(algo=algo, critic_input=critic_input, features=EGO)
    feats = make_features(cfg, cfg_env)
    assert feats is not None
    # head (position, battery, depot), teammate offsets raw and fine (2 x 2), 4 rows of 7
    f = observation_layout(cfg_env)["depot"].stop + 4 + 4 * 7
    assert feats.out_dim == f
    learner = Learner(cfg, spec, torch.Generator().manual_seed(0), features=feats)
    assert learner.actor.mlp.net.layers[0].weight.shape[1] == f
    expect = {"joint": 2 * f, "own": f, "state": spec.state_dim}[critic_reads]
    assert learner.critic.mlp.net.layers[0].weight.shape[1] == expect
    with pytest.raises(ValueError, match="needs exactly"):
        Learner(cfg, spec, torch.Generator(), features=None)


def test_bssn_options_need_the_bssn_config() -> None:
    for over in ({"hover_deadzone": 0.5}, {"node_shaping": 1.0}, {"features": EGO},
                 {"warmup_controller": "njnp"}):
        with pytest.raises(ValueError, match="need the BSSN env config"):
            make_features(tiny_cfg(**over), None)
    assert make_features(tiny_cfg(), None) is None


class RecordingEnv(BSSNVecEnv):
    """BSSNVecEnv that keeps every action it is stepped with."""

    sent: list[np.ndarray]

    def step(self, actions: Any) -> Any:
        self.sent.append(np.array(actions))
        return super().step(actions)


def test_env_gets_mapped_actions_buffer_keeps_the_actor_s(tmp_path: Path,
                                                          env_cfg: EnvConfig) -> None:
    envs: list[RecordingEnv] = []

    def make(n: int) -> RecordingEnv:
        env = RecordingEnv(env_cfg, n)
        env.sent = []
        envs.append(env)
        return env

    cfg = tiny_cfg(episodes=4, hover_deadzone=0.5, features=EGO, eval_interval=0)
    trainer = Trainer(cfg, make, tmp_path / "run", env_cfg)
    trainer._round()
    stored = trainer.buffer.actions[: len(trainer.buffer)].numpy().astype(np.float64)
    sent = np.concatenate(envs[0].sent)  # (T B, M, 3) in the buffer's step-major order
    np.testing.assert_allclose(sent, hover_deadzone(stored, 0.5), atol=1e-6)
    inside = np.hypot(stored[..., 0], stored[..., 1]) < 0.5
    assert inside.any() and np.all(sent[inside][:, :2] == 0.0)


def test_loaded_policy_acts_as_the_trainer_s_actor(tmp_path: Path, env_cfg: EnvConfig) -> None:
    cfg = tiny_cfg(episodes=4, hover_deadzone=0.4, features=EGO, eval_interval=0,
                   warmup_steps=40)
    trainer = Trainer(cfg, bssn_factory(env_cfg), tmp_path / "run", env_cfg)
    trainer.train()
    env = BSSNVecEnv(env_cfg, 3)
    obs, _ = env.reset(seed=5)
    for _ in range(3):  # a few slots in, so that the UAVs are spread out
        obs, *_ = env.step(trainer.policy().act(obs, env))
    expect = hover_deadzone(trainer.learner.act(obs), 0.4)
    pol = load_policy(tmp_path / "run", env_cfg)
    assert pol.hover == 0.4 and pol.actor.features is not None
    np.testing.assert_array_equal(pol.act(obs, env), expect)
    np.testing.assert_array_equal(trainer.policy().act(obs, env), expect)


def test_warmup_controller_plays_and_guided_envs_keep_playing(tmp_path: Path,
                                                             env_cfg: EnvConfig) -> None:
    from mcec.policies.registry import make_policy

    envs: list[RecordingEnv] = []

    def make(n: int) -> RecordingEnv:
        env = RecordingEnv(env_cfg, n)
        env.sent = []
        envs.append(env)
        return env

    # Round 1 (40 env steps = 20 slots of 2 envs) is warm-up: both envs play NJNP. Round 2:
    # env 0 still does, env 1 plays the actor.
    cfg = tiny_cfg(episodes=4, hover_deadzone=0.5, warmup_controller="njnp", guided_envs=1,
                   warmup_steps=40, eval_interval=0)
    trainer = Trainer(cfg, make, tmp_path / "run", env_cfg)
    trainer._round()
    trainer._round()
    sent = np.stack(envs[0].sent)  # (2T, B, M, 3)
    ref_env = BSSNVecEnv(env_cfg, 2)
    njnp = make_policy("njnp")
    obs, _ = ref_env.reset(seed=trainer_seed(0, 0))
    njnp.reset(ref_env, np.ones(2, dtype=bool))
    for t in range(20):
        a = njnp.act(obs, ref_env)
        np.testing.assert_allclose(sent[t], a, atol=1e-9)
        obs, *_ = ref_env.step(a)
    stored = trainer.buffer.actions[: len(trainer.buffer)].numpy().reshape(40, 2, 3, 3)
    np.testing.assert_allclose(hover_deadzone(stored[:20].astype(np.float64), 0.5), sent[:20],
                               atol=1e-6)
    # Round 2: env 0 still follows NJNP, env 1 does not.
    obs, _ = ref_env.reset(seed=trainer_seed(0, 1))
    njnp.reset(ref_env, np.ones(2, dtype=bool))
    a = njnp.act(obs, ref_env)
    np.testing.assert_allclose(sent[20, 0], a[0], atol=1e-9)
    assert not np.allclose(sent[20, 1], a[1])


def trainer_seed(seed: int, round_index: int) -> int:
    from mcec.algos.trainer import round_seed

    return round_seed(seed, round_index, 2)
