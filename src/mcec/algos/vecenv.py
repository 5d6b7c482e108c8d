"""What the trainer needs from an environment: the batched interface and a fingerprint of its
spaces, which checkpoints store so that a policy is never loaded onto an env it does not fit."""

from __future__ import annotations

import hashlib
from dataclasses import dataclass
from typing import Any, Protocol

import numpy as np
from gymnasium import spaces
from numpy.typing import NDArray


class VecEnv(Protocol):
    """The batched multi-agent interface of :class:`mcec.envs.vector.BSSNVecEnv` (same-step
    autoreset; see that module), which :mod:`mcec.envs.pettingzoo_vec` also provides."""

    @property
    def num_envs(self) -> int: ...
    @property
    def num_agents(self) -> int: ...
    @property
    def obs_dim(self) -> int: ...
    @property
    def state_dim(self) -> int: ...
    @property
    def action_dim(self) -> int: ...
    @property
    def single_observation_space(self) -> spaces.Box[Any]: ...
    @property
    def single_action_space(self) -> spaces.Box[Any]: ...

    def reset(self, seed: Any = None) -> tuple[NDArray[np.float32], dict[str, Any]]: ...

    def step(self, actions: Any) -> tuple[NDArray[np.float32], NDArray[Any], NDArray[np.bool_],
                                          NDArray[np.bool_], dict[str, Any]]: ...


@dataclass(frozen=True)
class AgentSpec:
    """Agent count and per-agent dimensions."""

    num_agents: int
    obs_dim: int
    act_dim: int
    state_dim: int

    @classmethod
    def of(cls, env: VecEnv) -> AgentSpec:
        return cls(env.num_agents, env.obs_dim, env.action_dim, env.state_dim)


def _box_digest(box: spaces.Box[Any]) -> str:
    h = hashlib.sha256()
    for arr in (box.low, box.high):
        h.update(np.ascontiguousarray(arr, dtype=np.float64).tobytes())
    return h.hexdigest()[:16]


def space_fingerprint(env: VecEnv) -> dict[str, Any]:
    """Primitive description of the env's spaces; equal fingerprints mean a policy fits."""
    obs, act = env.single_observation_space, env.single_action_space
    return {
        "num_agents": int(env.num_agents),
        "obs_shape": [int(s) for s in obs.shape],
        "obs_dtype": str(obs.dtype),
        "obs_bounds": _box_digest(obs),
        "action_shape": [int(s) for s in act.shape],
        "action_bounds": _box_digest(act),
        "state_dim": int(env.state_dim),
    }


def fingerprint_mismatch(stored: dict[str, Any], actual: dict[str, Any]) -> list[str]:
    """Human-readable differences, empty when the fingerprints agree."""
    keys = sorted(set(stored) | set(actual))
    return [f"{k}: checkpoint {stored.get(k)!r}, env {actual.get(k)!r}" for k in keys
            if stored.get(k) != actual.get(k)]
