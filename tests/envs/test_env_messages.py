"""Wrong calls to the env API get a message that says what is expected, not numpy's."""

from __future__ import annotations

import numpy as np
import pytest

import mcec


@pytest.fixture
def env() -> mcec.BSSNParallelEnv:
    e = mcec.make_env("paper", overrides={"scenario.episode_steps": 5})
    e.reset(seed=0)
    return e


@pytest.mark.parametrize("actions", [[np.zeros(3)] * 3, None, np.zeros((3, 3))])
def test_actions_that_are_not_a_dict(env: mcec.BSSNParallelEnv, actions: object) -> None:
    with pytest.raises(TypeError, match=r"actions must be a dict agent -> action of shape \(3,\)"):
        env.step(actions)  # type: ignore[arg-type]


@pytest.mark.parametrize("seed", [1.5, "3", True, -1])
def test_bad_seeds(env: mcec.BSSNParallelEnv, seed: object) -> None:
    with pytest.raises(ValueError, match="seed must be a non-negative int"):
        env.reset(seed=seed)  # type: ignore[arg-type]
    vec = mcec.make_vec_env(2, "paper", {"scenario.episode_steps": 5})
    with pytest.raises(ValueError, match="non-negative int"):
        vec.reset(seed=seed)  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="seeds must be non-negative ints"):
        vec.reset(seed=[0, seed])  # type: ignore[list-item]


def test_unknown_agent_and_bad_batch_size(env: mcec.BSSNParallelEnv) -> None:
    with pytest.raises(KeyError, match=r"unknown agent 'uav_9'; the agents are \['uav_0'"):
        env.observation_space("uav_9")
    with pytest.raises(KeyError, match="unknown agent"):
        env.action_space("uav_9")
    assert env.observation_space("uav_0").shape == (env._core.obs_dim,)
    for n in ("4", 0, 2.0):
        with pytest.raises(ValueError, match="num_envs must be a positive int"):
            mcec.make_vec_env(n)  # type: ignore[arg-type]


def test_complex_actions_are_refused(env: mcec.BSSNParallelEnv) -> None:
    with pytest.raises(TypeError, match="uav_0 must be real numbers"):
        env.step({a: np.zeros(3) + 1j for a in env.agents})
    vec = mcec.make_vec_env(1, "paper", {"scenario.episode_steps": 5})
    vec.reset(seed=0)
    with pytest.raises(TypeError, match="real numbers"):
        vec.step(np.zeros((1, 3, 3), dtype=complex))
