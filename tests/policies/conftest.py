"""Hand-made scenarios for the heuristics: a reset vec env whose state the test then overwrites.

Consumption is ``constant``, so each node loses exactly ``rate * 6.4`` J per slot.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import pytest

import mcec
from mcec.envs.vector import BSSNVecEnv
from mcec.policies.base import Policy

H = 10.0  # uav.altitude_m of the paper preset


def hand_env(node_xy: Sequence[Sequence[float]], energy: Sequence[float], rate: Sequence[float],
             uav_xy: Sequence[Sequence[float]], overrides: Mapping[str, Any] | None = None
             ) -> BSSNVecEnv:
    """One environment with the given nodes (m, J, J/s) and UAVs (ground positions, m)."""
    ov = {"scenario.num_nodes": len(node_xy), "scenario.num_uavs": len(uav_xy),
          "nodes.consumption_process": "constant", **(overrides or {})}
    env = mcec.make_vec_env(1, overrides=ov)
    env.reset(seed=0)
    s = env.core.state
    s.node_xy[0] = np.asarray(node_xy, dtype=np.float64)
    s.energy[0] = np.asarray(energy, dtype=np.float64)
    s.alive[0] = s.energy[0] > 0
    s.rate_mean[0] = np.asarray(rate, dtype=np.float64)
    s.rate[0] = s.rate_mean[0]
    s.uav_pos[0] = np.array([[x, y, H] for x, y in uav_xy])
    return env


def run(env: BSSNVecEnv, policy: Policy, slots: int, reset: bool = True
        ) -> list[dict[str, Any]]:
    """Step ``slots`` slots under ``policy``; return each slot's info (with the policy's targets
    as ``info["policy_target"]`` when it has them)."""
    if reset:
        policy.reset(env, np.ones(env.num_envs, dtype=bool))
    obs = env.core.observations()
    out = []
    for _ in range(slots):
        a = policy.act(obs, env)
        target = np.array(getattr(policy, "target", np.zeros(0)), copy=True)
        obs, _, _, _, info = env.step(a)
        info["policy_target"] = target
        out.append(info)
        policy.reset(env, info["episode_done"])
    return out


@pytest.fixture
def hand() -> Any:
    """:func:`hand_env` as a fixture."""
    return hand_env


@pytest.fixture
def drive() -> Any:
    """:func:`run` as a fixture."""
    return run


@pytest.fixture
def paper_env() -> BSSNVecEnv:
    """Four environments of the paper preset, reset on evaluation-like seeds."""
    env = mcec.make_vec_env(4, "paper")
    env.reset(seed=[7, 8, 9, 10])
    return env
