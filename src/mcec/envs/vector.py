"""The batched interface trainers and evaluators use: ``mcec.make_vec_env``.

Autoreset: same-step. When environment b ends (terminated or truncated) in :meth:`BSSNVecEnv.step`,
the returned observation of b is already the first of its next episode; the last observation and
state of the ended episode are in ``infos["final_observation"]`` and ``infos["final_state"]``
(arrays for all environments; where no environment ended they may be the very arrays returned),
and the ended episode's summary is in ``infos["episode"]`` with ``infos["episode_done"]`` marking
which rows are valid. Trainers store ``final_observation`` as the next observation and bootstrap on
truncation, not on termination.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
from gymnasium import spaces
from numpy.typing import NDArray

from mcec.config import EnvConfig, load_env_config
from mcec.sim.core import BatchedCore

ACTION_DIM = 3


def validate_actions(actions: Any, num_envs: int, num_uavs: int) -> NDArray[np.float64]:
    """Check shape (num_envs, num_uavs, 3) and finiteness; name the first bad agent.

    Values outside [-1, 1] are not an error: the core clips them (eq. 12's range).
    """
    if np.iscomplexobj(actions):
        raise TypeError("actions must be real numbers, got complex ones")
    arr = np.asarray(actions, dtype=np.float64)
    expected = (num_envs, num_uavs, ACTION_DIM)
    if arr.shape != expected:
        raise ValueError(f"actions must have shape {expected} (envs, UAVs, v_x/v_y/v_z), "
                         f"got {arr.shape}")
    bad = ~np.isfinite(arr).all(axis=2)
    if bad.any():
        b, j = (int(v) for v in np.argwhere(bad)[0])
        raise ValueError(f"action of agent uav_{j} in env {b} is not finite: {arr[b, j].tolist()}")
    return arr


def env_seeds(seed: int | Sequence[int] | None, num_envs: int) -> list[int | None]:
    """Per-environment seeds: an int s gives s, s+1, ..., a sequence is used as is."""
    if seed is None:
        return [None] * num_envs
    if isinstance(seed, (bool, float, str, bytes)):
        raise ValueError(f"seed must be a non-negative int, a sequence of them or None, got "
                         f"{seed!r}")
    if isinstance(seed, (int, np.integer)):
        if seed < 0:
            raise ValueError(f"seed must be a non-negative int, got {seed}")
        return [int(seed) + b for b in range(num_envs)]
    bad = [s for s in seed if isinstance(s, bool) or not isinstance(s, (int, np.integer))
           or s < 0]
    if bad:
        raise ValueError(f"seeds must be non-negative ints, got {bad[:3]}")
    seeds = [int(s) for s in seed]
    if len(seeds) != num_envs:
        raise ValueError(f"expected {num_envs} seeds, got {len(seeds)}")
    return list(seeds)


class BSSNVecEnv:
    """B BSSN environments stepped as one batch.

    Arrays: observations (B, M, obs_dim) float32, global state (B, state_dim) float32, rewards
    (B, M) float64, terminated/truncated (B,) bool, per-slot metrics in ``infos`` as (B,) arrays.
    """

    def __init__(self, cfg: EnvConfig, num_envs: int) -> None:
        if isinstance(num_envs, bool) or not isinstance(num_envs, (int, np.integer)) \
                or num_envs < 1:
            raise ValueError(f"num_envs must be a positive int, got {num_envs!r}")
        self.cfg = cfg
        self.num_envs = num_envs
        self.core = BatchedCore(cfg, num_envs)
        self.num_agents = cfg.scenario.num_uavs
        self.agents = [f"uav_{j}" for j in range(self.num_agents)]
        self.obs_dim = self.core.obs_dim
        self.state_dim = self.core.state_dim
        self.action_dim = ACTION_DIM
        self.single_observation_space = spaces.Box(-1.0, 1.0, (self.obs_dim,), np.float32)
        self.single_action_space = spaces.Box(-1.0, 1.0, (ACTION_DIM,), np.float32)
        self.state_space = spaces.Box(-1.0, 1.0, (self.state_dim,), np.float32)
        self._needs_reset = True

    def reset(
        self, seed: int | Sequence[int] | None = None, mask: NDArray[np.bool_] | None = None
    ) -> tuple[NDArray[np.float32], dict[str, Any]]:
        """Start new episodes in all environments, or only where ``mask`` is True.

        ``seed``: environment b is seeded with ``seed + b`` (an int), ``seed[b]`` (a sequence), or
        fresh entropy (None). With ``mask``, only the masked environments are re-seeded (when a
        seed is given) and reset; the very first reset always starts every environment.
        """
        if mask is None or self._needs_reset:  # the first reset starts every environment
            mask = np.ones(self.num_envs, dtype=bool)
        else:
            mask = np.asarray(mask, dtype=bool)
            if mask.shape != (self.num_envs,):
                raise ValueError(f"mask must have shape ({self.num_envs},), got {mask.shape}")
        if seed is not None or self._needs_reset:
            self.core.seed(env_seeds(seed, self.num_envs), None if self._needs_reset else mask)
        self.core.reset(mask)
        self._needs_reset = False
        return self.core.observations(), {"state": self.core.global_state()}

    def step(
        self, actions: Any
    ) -> tuple[NDArray[np.float32], NDArray[np.float64], NDArray[np.bool_], NDArray[np.bool_],
               dict[str, Any]]:
        """One slot in every environment; see the module docstring for autoreset."""
        if self._needs_reset:
            raise RuntimeError("call reset() before step()")
        a = validate_actions(actions, self.num_envs, self.num_agents)
        res = self.core.step(a)
        done = res.terminated | res.truncated
        infos: dict[str, Any] = dict(res.metrics)
        infos["charging_target"] = res.targets
        state = self.core.global_state()
        obs = res.obs
        infos["final_observation"] = obs
        infos["final_state"] = state
        infos["episode_done"] = done
        if done.any():
            infos["episode"] = self.core.episode_summary(res.metrics)
            self.core.reset(done)
            obs = obs.copy()
            state = state.copy()
            fresh_obs = self.core.observations()
            fresh_state = self.core.global_state()
            obs[done] = fresh_obs[done]
            state[done] = fresh_state[done]
        infos["state"] = state
        return obs, res.rewards, res.terminated, res.truncated, infos

    def state(self) -> NDArray[np.float32]:
        """(B, state_dim) global state for centralized critics (eqs. 8-10)."""
        return self.core.global_state()

    def close(self) -> None:
        """Nothing to release; present for API symmetry."""


def make_vec_env(
    num_envs: int,
    preset: str | Path | EnvConfig = "paper",
    overrides: Mapping[str, Any] | None = None,
) -> BSSNVecEnv:
    """``num_envs`` batched environments of a preset (name or YAML path) with dotted overrides."""
    return BSSNVecEnv(load_env_config(preset, overrides), num_envs)
