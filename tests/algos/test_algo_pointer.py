"""The pointer actor head (``network.actor_head: pointer``) on hand-computed values, and how the
learner, the trainer and loaded policies use it."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import torch
from algos_helpers import tiny_cfg

from mcec.algos import FeatureConfig, NetworkConfig, Trainer, bssn_factory, load_policy
from mcec.algos.features import NodeFeatures, hover_deadzone
from mcec.algos.learner import Learner
from mcec.algos.networks import Actor
from mcec.algos.vecenv import AgentSpec
from mcec.config import EnvConfig, load_env_config
from mcec.envs.vector import BSSNVecEnv
from mcec.sim.observation import observation_dim, observation_layout

EGO = FeatureConfig(kind="egocentric", k_nearest=2, k_neediest=2)
POINTER = NetworkConfig(actor_hidden=(16, 16), critic_hidden=(16, 16), actor_head="pointer")


def _cfg() -> EnvConfig:
    return load_env_config("paper", {"scenario.num_nodes": 3, "scenario.num_uavs": 2,
                                     "observation.see_teammates": True})


def _obs(cfg: EnvConfig) -> np.ndarray:
    """(M = 2, 1, obs_dim): both UAVs see nodes 100 m east (energy 0.5), 10 m east (energy 0.3)
    and at (-200 m, +300 m) (energy 0.2); offsets / L, relative frame."""
    lay = observation_layout(cfg)
    o = np.zeros(observation_dim(cfg), dtype=np.float32)
    o[lay["position"]] = [0.5, 0.4, 1.0]
    o[lay["battery"]] = 0.9
    o[lay["energy"]], o[lay["age"]] = [0.5, 0.3, 0.2], [0.0, 0.0, 0.0]
    o[lay["node_x"]], o[lay["node_y"]] = [0.1, 0.01, -0.2], [0.0, 0.0, 0.3]
    return np.stack([o, o])[:, None]


D2 = float(np.hypot(0.2, 0.3))
# Listed rows: nearest node 1 (10 m), node 0 (100 m); neediest node 2 (0.2), node 1 (0.3).
REACH = np.array([[0.01 / 0.096, 0.0], [1.0, 0.0], [-0.2 / D2, 0.3 / D2], [0.01 / 0.096, 0.0]])


def _actor(cfg: EnvConfig, shared: bool = False, temperature: float = 1.0) -> Actor:
    feats = NodeFeatures.for_env(cfg, k_nearest=2, k_neediest=2)
    return Actor(2, observation_dim(cfg), 3, (8,), shared=shared, activation="relu",
                 final_init=3e-3, generator=torch.Generator().manual_seed(0), features=feats,
                 head="pointer", temperature=temperature)


def _set_output(actor: Actor, bias: list[float]) -> None:
    """Zero output weights and the given bias (K logits, then z): the head sees only ``bias``."""
    with torch.no_grad():
        actor.mlp.net.out.weight.zero_()
        assert actor.mlp.net.out.bias is not None
        actor.mlp.net.out.bias.copy_(torch.tensor(bias).expand_as(actor.mlp.net.out.bias))


@pytest.mark.parametrize("shared", [False, True])
@pytest.mark.parametrize("row", range(4))
def test_one_hot_pointer_is_the_node_s_reach_command(row: int, shared: bool) -> None:
    cfg = _cfg()
    actor = _actor(cfg, shared)
    logits = [0.0] * 4
    logits[row] = 60.0
    _set_output(actor, [*logits, 0.5])
    a = actor(torch.as_tensor(_obs(cfg))).detach().numpy()  # (M, 1, 3)
    np.testing.assert_allclose(a[..., :2], np.broadcast_to(REACH[row], (2, 1, 2)), atol=1e-6)
    np.testing.assert_allclose(a[..., 2], np.tanh(0.5), rtol=1e-6)


def test_uniform_pointer_averages_and_temperature_sharpens() -> None:
    cfg = _cfg()
    actor = _actor(cfg)
    _set_output(actor, [0.0, 0.0, 0.0, 0.0, 0.0])
    a = actor(torch.as_tensor(_obs(cfg))).detach().numpy()
    np.testing.assert_allclose(a[0, 0], [*REACH.mean(0), 0.0], atol=1e-6)
    # logits (1, 0, 0, 0) at temperature 0.5: weights proportional to (e^2, 1, 1, 1)
    cold = _actor(cfg, temperature=0.5)
    _set_output(cold, [1.0, 0.0, 0.0, 0.0, 0.0])
    w = np.array([np.e ** 2, 1.0, 1.0, 1.0])
    w /= w.sum()
    b = cold(torch.as_tensor(_obs(cfg))).detach().numpy()
    np.testing.assert_allclose(b[0, 0, :2], w @ REACH, atol=1e-6)


def test_pointer_action_norm_never_exceeds_one() -> None:
    env_cfg = load_env_config("paper")
    feats = NodeFeatures.for_env(env_cfg, 4, 4)
    actor = Actor(3, observation_dim(env_cfg), 3, (32,), shared=False, activation="relu",
                  final_init=30.0, generator=torch.Generator().manual_seed(1), features=feats,
                  head="pointer")
    env = BSSNVecEnv(env_cfg, 16)
    obs, _ = env.reset(seed=3)
    rng = np.random.default_rng(0)
    for _ in range(5):
        a = actor(torch.as_tensor(obs).transpose(0, 1)).detach().numpy()
        assert np.all(np.hypot(a[..., 0], a[..., 1]) <= 1.0 + 1e-6)
        assert np.all(np.abs(a) <= 1.0)
        obs, *_ = env.step(rng.uniform(-1, 1, (16, 3, 3)))


def test_gradients_flow_to_the_logits() -> None:
    cfg = _cfg()
    actor = _actor(cfg)
    _set_output(actor, [0.3, -0.2, 0.1, 0.0, 0.0])
    with torch.no_grad():
        actor.mlp.net.out.weight.normal_(0.0, 0.1, generator=torch.Generator().manual_seed(0))
    a, u = actor.act_and_pre(torch.as_tensor(_obs(cfg)))
    a[..., 0].sum().backward()  # push the x velocity: east-pointing rows must gain
    grad_b = actor.mlp.net.out.bias.grad
    assert grad_b is not None and actor.mlp.net.out.weight.grad is not None
    assert torch.count_nonzero(actor.mlp.net.out.weight.grad) > 0
    # d a_x / d u_i = w_i (reach_x,i - a_x): positive for the 100 m east row, negative for the
    # north-west one; hand-computed from the softmax weights of the actual logits
    w = torch.softmax(u[0, 0, :4].detach().double(), 0).numpy()
    ax = float(w @ REACH[:, 0])
    np.testing.assert_allclose(grad_b[0, 0, :4].numpy(), w * (REACH[:, 0] - ax), rtol=1e-4,
                               atol=1e-7)
    assert grad_b[0, 0, 1] > 0 > grad_b[0, 0, 2]
    assert u.shape == (2, 1, 5)


def test_pointer_needs_features() -> None:
    with pytest.raises(ValueError, match="pointer needs features"):
        tiny_cfg(network=POINTER)
    with pytest.raises(ValueError, match="needs node features"):
        Actor(2, 10, 3, (8,), shared=False, activation="relu", final_init=3e-3,
              generator=torch.Generator(), head="pointer")


def test_learner_update_moves_the_pointer_logits() -> None:
    cfg_env = _cfg()
    env = BSSNVecEnv(cfg_env, 4)
    spec = AgentSpec.of(env)
    cfg = tiny_cfg(features=EGO, network=POINTER)
    feats = NodeFeatures.for_env(cfg_env, 2, 2)
    learner = Learner(cfg, spec, torch.Generator().manual_seed(0), features=feats)
    assert learner.actor.mlp.net.out.weight.shape[-1] == 4 + 1  # K logits and z
    from mcec.bench.train import played_buffer

    buf = played_buffer(env, 10)
    before = learner.actor.mlp.net.out.weight.detach().clone()
    learner.update(buf.sample(32, learner.gen))
    assert not torch.equal(before, learner.actor.mlp.net.out.weight)


def test_loaded_pointer_policy_acts_as_the_trainer_s_actor(tmp_path: Path,
                                                         env_cfg: EnvConfig) -> None:
    cfg = tiny_cfg(episodes=4, hover_deadzone=0.1, features=EGO, network=POINTER,
                   eval_interval=0, warmup_steps=40)
    trainer = Trainer(cfg, bssn_factory(env_cfg), tmp_path / "run", env_cfg)
    trainer.train()
    env = BSSNVecEnv(env_cfg, 3)
    obs, _ = env.reset(seed=5)
    for _ in range(3):
        obs, *_ = env.step(trainer.policy().act(obs, env))
    expect = hover_deadzone(trainer.learner.act(obs), 0.1)
    pol = load_policy(tmp_path / "run", env_cfg)
    assert pol.actor.head == "pointer"
    np.testing.assert_array_equal(pol.act(obs, env), expect)
    assert np.all(np.hypot(expect[..., 0], expect[..., 1]) <= 1.0 + 1e-6)


def test_straight_through_weights_are_one_hot_with_the_softmax_gradient() -> None:
    from mcec.algos.networks import pointer_weights

    logits = torch.tensor([[0.5, 2.0, -1.0]], requires_grad=True)
    w = pointer_weights(logits, 2.0, straight_through=True)
    torch.testing.assert_close(w.detach(), torch.tensor([[0.0, 1.0, 0.0]]))
    (w * torch.tensor([1.0, 2.0, 3.0])).sum().backward()
    ref = logits.detach().clone().requires_grad_(True)
    (torch.softmax(ref / 2.0, dim=-1) * torch.tensor([1.0, 2.0, 3.0])).sum().backward()
    assert logits.grad is not None and ref.grad is not None
    torch.testing.assert_close(logits.grad, ref.grad)
    soft = pointer_weights(logits.detach(), 2.0, straight_through=False)
    torch.testing.assert_close(soft, torch.softmax(logits.detach() / 2.0, dim=-1))


def test_straight_through_pointer_flies_to_one_listed_node(env_cfg: EnvConfig) -> None:
    cfg = _cfg()
    feats = NodeFeatures.for_env(cfg, k_nearest=2, k_neediest=2)
    actor = Actor(2, observation_dim(cfg), 3, (8,), shared=False, activation="relu",
                  final_init=3e-3, generator=torch.Generator().manual_seed(0), features=feats,
                  head="pointer", straight_through=True)
    _set_output(actor, [0.0, 0.0, 3.0, 1.0, 0.0])  # row 2: the neediest node, 2
    a = actor(torch.as_tensor(_obs(cfg)))
    np.testing.assert_allclose(a[0, 0, :2].detach().numpy(), REACH[2], rtol=1e-6)
