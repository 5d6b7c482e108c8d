"""mcec.make_env: PettingZoo conformance, determinism, action checks, rendering."""

from __future__ import annotations

import warnings
from typing import Any

import numpy as np
import pytest
from pettingzoo.utils.conversions import parallel_to_aec

import mcec
from mcec.sim.core import SLOT_METRICS

# Imported before the tests turn warnings into errors: the import itself emits a
# DeprecationWarning (PettingZoo's old environment-creation API), which is not ours.
with warnings.catch_warnings():
    warnings.simplefilter("ignore", DeprecationWarning)
    import pettingzoo.test as pz_test

SHORT = {"scenario.episode_steps": 40}


# ----------------------------------------------------------------------------- conformance
def test_parallel_api_test_passes_with_warnings_as_errors() -> None:
    env = mcec.make_env(overrides=SHORT)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        pz_test.parallel_api_test(env, num_cycles=100)


def test_aec_api_test_passes_with_warnings_as_errors() -> None:
    # api_test also checks that every observation lies in its space.
    env = mcec.make_env(overrides=SHORT)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        pz_test.api_test(parallel_to_aec(env), num_cycles=100)


def test_parallel_seed_test_passes_with_warnings_as_errors() -> None:
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        pz_test.parallel_seed_test(lambda: mcec.make_env(overrides=SHORT), num_cycles=50)


def test_spaces_are_cached_and_consistent() -> None:
    env = mcec.make_env()
    for agent in env.possible_agents:
        assert env.observation_space(agent) is env.observation_space(agent)
        assert env.action_space(agent) is env.action_space(agent)
        assert env.observation_space(agent).shape == (4 + 4 * 40,)  # eq. (11), no depot
        assert env.action_space(agent).shape == (3,)
        assert env.observation_space(agent).dtype == np.float32
    obs, infos = env.reset(seed=0)
    assert env.agents == env.possible_agents == ["uav_0", "uav_1", "uav_2"]
    assert set(obs) == set(infos) == set(env.agents)
    for agent, o in obs.items():
        assert env.observation_space(agent).contains(o)
    state = env.state()
    assert state.shape == env.state_space.shape
    assert env.state_space.contains(state)


# ----------------------------------------------------------------------------- determinism
def play(seed: int, steps: int | None = None) -> list[Any]:
    """Everything the env returns over an episode, under a seeded random policy."""
    env = mcec.make_env()
    obs, infos = env.reset(seed=seed)
    out: list[Any] = [obs, infos, env.state()]
    rng = np.random.default_rng(123)
    k = 0
    while env.agents and (steps is None or k < steps):
        actions = {a: rng.uniform(-1.0, 1.0, 3) for a in env.agents}
        out.append(env.step(actions))
        out.append(env.state())
        k += 1
    return out


def assert_same(a: Any, b: Any) -> None:
    if isinstance(a, dict):
        assert a.keys() == b.keys()
        for key in a:
            assert_same(a[key], b[key])
    elif isinstance(a, (tuple, list)):
        assert len(a) == len(b)
        for x, y in zip(a, b, strict=True):
            assert_same(x, y)
    elif isinstance(a, np.ndarray):
        np.testing.assert_array_equal(a, b)
    else:
        assert a == b


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_same_seed_same_full_episode(seed: int) -> None:
    a = play(seed)
    b = play(seed)
    assert len(a) == 3 + 2 * 500  # the full T = 500 slots
    assert_same(a, b)
    # the episode ended by truncation, for every agent
    _, _, term, trunc, _ = a[-2]
    assert all(trunc.values()) and not any(term.values())


def test_different_seeds_differ() -> None:
    a, b = play(0, steps=10), play(1, steps=10)
    with pytest.raises(AssertionError):
        assert_same(a, b)


def test_same_episode_as_environment_0_of_a_vec_env() -> None:
    env = mcec.make_env(overrides=SHORT)
    vec = mcec.make_vec_env(1, overrides=SHORT)
    obs, _ = env.reset(seed=42)
    vobs, _ = vec.reset(seed=42)
    rng = np.random.default_rng(0)
    for j, a in enumerate(env.possible_agents):
        np.testing.assert_array_equal(obs[a], vobs[0, j])
    for _ in range(SHORT["scenario.episode_steps"]):
        act = rng.uniform(-1.0, 1.0, (1, 3, 3))
        obs, rew, term, trunc, infos = env.step({a: act[0, j] for j, a in
                                                 enumerate(env.possible_agents)})
        vobs, vrew, vterm, vtrunc, vinfo = vec.step(act)
        for j, a in enumerate(env.possible_agents):
            if not vinfo["episode_done"][0]:
                np.testing.assert_array_equal(obs[a], vobs[0, j])
            else:
                np.testing.assert_array_equal(obs[a], vinfo["final_observation"][0, j])
            assert rew[a] == vrew[0, j]
            assert term[a] == vterm[0] and trunc[a] == vtrunc[0]
            for key in SLOT_METRICS:
                assert infos[a][key] == vinfo[key][0], key
    assert not env.agents


def test_reset_without_seed_draws_the_next_episode() -> None:
    a, b = mcec.make_env(), mcec.make_env()
    a.reset(seed=9)
    first = a.state()
    a.reset()
    second = a.state()
    assert not np.array_equal(first, second)
    b.reset(seed=9)
    b.reset()
    np.testing.assert_array_equal(b.state(), second)


# ----------------------------------------------------------------------------- stepping
def test_infos_carry_the_slot_metrics_and_charging() -> None:
    env = mcec.make_env()
    env.reset(seed=0)
    _, rewards, terms, truncs, infos = env.step({a: np.zeros(3) for a in env.agents})
    for agent in env.possible_agents:
        info = infos[agent]
        assert set(SLOT_METRICS) <= set(info)
        assert isinstance(info["charging"], bool)
        assert isinstance(rewards[agent], float)
        assert isinstance(terms[agent], bool) and isinstance(truncs[agent], bool)
        for key in SLOT_METRICS:
            assert info[key] == infos["uav_0"][key]  # the network's metrics, shared


def test_truncation_at_episode_steps_then_no_agents() -> None:
    env = mcec.make_env(overrides={"scenario.episode_steps": 3})
    env.reset(seed=0)
    for k in range(3):
        _, _, term, trunc, _ = env.step({a: np.zeros(3) for a in env.agents})
        assert not any(term.values())
        assert all(trunc.values()) == (k == 2)
    assert env.agents == []
    with pytest.raises(RuntimeError, match="reset"):
        env.step({a: np.zeros(3) for a in env.possible_agents})
    env.reset()
    assert env.agents == env.possible_agents


def test_termination_when_every_node_is_dead() -> None:
    env = mcec.make_env(overrides={"scenario.num_nodes": 1, "nodes.initial_energy_min_j": 1.0,
                                   "nodes.initial_energy_max_j": 1.0})
    env.reset(seed=0)
    for _ in range(4):  # 1 J at 0.05-0.15 J/s over 6.4 s slots
        _, _, term, trunc, infos = env.step({a: np.zeros(3) for a in env.agents})
        if all(term.values()):
            break
    assert all(term.values()) and not any(trunc.values())
    assert infos["uav_0"]["dead_nodes"] == 1
    assert env.agents == []


def test_step_before_reset_raises() -> None:
    env = mcec.make_env()
    with pytest.raises(RuntimeError, match="reset"):
        env.step({a: np.zeros(3) for a in env.possible_agents})


# ----------------------------------------------------------------------------- bad actions
def actions_with(agent: str, value: Any) -> dict[str, Any]:
    acts: dict[str, Any] = {a: np.zeros(3) for a in ("uav_0", "uav_1", "uav_2")}
    acts[agent] = value
    return acts


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_non_finite_action_names_the_agent(bad: float) -> None:
    env = mcec.make_env()
    env.reset(seed=0)
    with pytest.raises(ValueError, match=r"uav_1\b"):
        env.step(actions_with("uav_1", np.array([0.0, bad, 0.0])))


@pytest.mark.parametrize("value", [np.zeros(2), np.zeros(4), np.zeros((1, 3)), 0.5])
def test_wrong_action_shape_names_the_agent(value: Any) -> None:
    env = mcec.make_env()
    env.reset(seed=0)
    with pytest.raises(ValueError, match=r"uav_1\b"):
        env.step(actions_with("uav_1", value))


def test_missing_agent_is_named() -> None:
    env = mcec.make_env()
    env.reset(seed=0)
    acts = actions_with("uav_0", np.zeros(3))
    del acts["uav_2"]
    with pytest.raises(ValueError, match=r"uav_2\b"):
        env.step(acts)


def test_unknown_agent_is_named() -> None:
    env = mcec.make_env()
    env.reset(seed=0)
    acts = actions_with("uav_0", np.zeros(3))
    acts["uav_7"] = np.zeros(3)
    with pytest.raises(ValueError, match=r"uav_7\b"):
        env.step(acts)


def test_a_rejected_step_does_not_advance_the_episode() -> None:
    env = mcec.make_env()
    env.reset(seed=0)
    before = env.state()
    with pytest.raises(ValueError):
        env.step(actions_with("uav_2", np.array([np.nan, 0.0, 0.0])))
    np.testing.assert_array_equal(env.state(), before)


# ----------------------------------------------------------------------------- rendering
def test_rgb_array_render() -> None:
    env = mcec.make_env(render_mode="rgb_array")
    env.reset(seed=0)
    for _ in range(3):
        env.step({a: np.array([1.0, 0.0, 0.0]) for a in env.agents})
    img = env.render()
    assert isinstance(img, np.ndarray)
    assert img.ndim == 3 and img.shape[2] == 3
    assert img.shape[0] > 100 and img.shape[1] > 100
    assert img.dtype == np.uint8
    assert img.min() < img.max()  # something was drawn


def test_render_without_mode_returns_none_and_bad_mode_is_rejected() -> None:
    env = mcec.make_env()
    env.reset(seed=0)
    assert env.render() is None
    with pytest.raises(ValueError, match="render_mode"):
        mcec.make_env(render_mode="human")
