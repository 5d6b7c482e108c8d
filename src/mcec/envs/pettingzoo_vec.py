"""Any PettingZoo ``ParallelEnv`` with Box action spaces, behind the trainer's batched interface.

So the algorithm can be checked on environments nobody here wrote, e.g. the continuous-action
tasks of ``mpe2``::

    from mpe2 import simple_spread_v4
    env = PettingZooVecEnv([simple_spread_v4.parallel_env(continuous_actions=True)
                            for _ in range(4)])

Conventions: agents are ``possible_agents`` in order; observations are flattened and zero-padded
to the largest agent's size, actions are in [-1, 1] for every agent and rescaled to each agent's
Box (the first ``k`` components for an agent with ``k`` < ``action_dim``). The env ends when all
its agents are done: ``terminated`` if all terminated, else ``truncated``. An agent that leaves
early observes zeros and gets reward 0 until then. Autoreset is same-step, as in
:mod:`mcec.envs.vector`. The global state is ``env.state()`` when the env has a ``state_space``,
otherwise the concatenated observations.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
from gymnasium import spaces
from numpy.typing import NDArray
from pettingzoo import ParallelEnv


class PettingZooVecEnv:
    """B copies of a ParallelEnv stepped in turn (a Python loop over environments: these envs are
    not batched themselves)."""

    def __init__(self, envs: ParallelEnv | Sequence[ParallelEnv],
                 episode_steps: int | None = None) -> None:
        self.envs = [envs] if isinstance(envs, ParallelEnv) else list(envs)
        if not self.envs:
            raise ValueError("need at least one environment")
        first = self.envs[0]
        self.agents = list(first.possible_agents)
        self.num_envs, self.num_agents = len(self.envs), len(self.agents)
        self._low, self._high, self._adim, self._odim = [], [], [], []
        for a in self.agents:
            box = first.action_space(a)
            if not isinstance(box, spaces.Box):
                raise TypeError(f"agent {a}: action space {box} is not a gymnasium Box")
            if not (np.isfinite(box.low).all() and np.isfinite(box.high).all()):
                raise ValueError(f"agent {a}: action space {box} has infinite bounds")
            self._low.append(box.low.reshape(-1).astype(np.float64))
            self._high.append(box.high.reshape(-1).astype(np.float64))
            self._adim.append(int(np.prod(box.shape)))
            self._odim.append(int(np.prod(first.observation_space(a).shape)))
        self.obs_dim, self.action_dim = max(self._odim), max(self._adim)
        self._has_state = getattr(first, "state_space", None) is not None
        self.state_dim = (int(np.prod(first.state_space.shape)) if self._has_state
                          else self.num_agents * self.obs_dim)
        self.single_observation_space = spaces.Box(-np.inf, np.inf, (self.obs_dim,), np.float32)
        self.single_action_space = spaces.Box(-1.0, 1.0, (self.action_dim,), np.float32)
        steps = episode_steps or getattr(getattr(first, "unwrapped", first), "max_cycles", None)
        if steps is None:
            raise ValueError("pass episode_steps: the env has no max_cycles attribute")
        self.episode_steps = int(steps)
        self._ret = np.zeros((self.num_envs, self.num_agents))
        self._len = np.zeros(self.num_envs, dtype=np.int64)

    # ------------------------------------------------------------------ helpers
    def _obs(self, d: dict[str, Any]) -> NDArray[np.float32]:
        out = np.zeros((self.num_agents, self.obs_dim), dtype=np.float32)
        for j, a in enumerate(self.agents):
            if a in d:
                o = np.asarray(d[a], dtype=np.float32).reshape(-1)
                out[j, : o.size] = o
        return out

    def _state(self, b: int, obs: NDArray[np.float32]) -> NDArray[np.float32]:
        if self._has_state:
            return np.asarray(self.envs[b].state(), dtype=np.float32).reshape(-1)
        return obs.reshape(-1)

    # ------------------------------------------------------------------ API
    def reset(self, seed: int | Sequence[int] | None = None
              ) -> tuple[NDArray[np.float32], dict[str, Any]]:
        """Reset every env; env b is seeded with ``seed + b`` (or ``seed[b]``)."""
        if seed is None:
            seeds: list[int | None] = [None] * self.num_envs
        elif isinstance(seed, (int, np.integer)):
            seeds = [int(seed) + b for b in range(self.num_envs)]
        else:
            seeds = [int(s) for s in seed]
        obs = np.zeros((self.num_envs, self.num_agents, self.obs_dim), dtype=np.float32)
        state = np.zeros((self.num_envs, self.state_dim), dtype=np.float32)
        for b, env in enumerate(self.envs):
            o, _ = env.reset(seed=seeds[b])
            obs[b] = self._obs(o)
            state[b] = self._state(b, obs[b])
        self._ret[:] = 0.0
        self._len[:] = 0
        return obs, {"state": state}

    def step(self, actions: Any) -> tuple[NDArray[np.float32], NDArray[np.float64],
                                          NDArray[np.bool_], NDArray[np.bool_], dict[str, Any]]:
        """Same-step autoreset; see the module docstring."""
        acts = np.asarray(actions, dtype=np.float64)
        expected = (self.num_envs, self.num_agents, self.action_dim)
        if acts.shape != expected:
            raise ValueError(f"actions must have shape {expected}, got {acts.shape}")
        acts = np.clip(acts, -1.0, 1.0)
        b_n, m = self.num_envs, self.num_agents
        obs = np.zeros((b_n, m, self.obs_dim), dtype=np.float32)
        final_obs = np.zeros_like(obs)
        state = np.zeros((b_n, self.state_dim), dtype=np.float32)
        final_state = np.zeros_like(state)
        rew = np.zeros((b_n, m))
        term = np.zeros(b_n, dtype=bool)
        trunc = np.zeros(b_n, dtype=bool)
        ep_ret, ep_len = np.zeros(b_n), np.zeros(b_n)
        for b, env in enumerate(self.envs):
            live = list(env.agents)
            act = {}
            for a in live:
                j = self.agents.index(a)
                k = self._adim[j]
                lo, hi = self._low[j], self._high[j]
                act[a] = (lo + (acts[b, j, :k] + 1.0) * 0.5 * (hi - lo)).astype(np.float32)
            o, r, te, tr, _ = env.step(act)
            for a, v in r.items():
                rew[b, self.agents.index(a)] = float(v)
            final_obs[b] = obs[b] = self._obs(o)
            final_state[b] = state[b] = self._state(b, obs[b])
            self._ret[b] += rew[b]
            self._len[b] += 1
            if not env.agents or all(te.get(a, False) or tr.get(a, False) for a in live):
                term[b] = all(te.get(a, False) for a in live)
                trunc[b] = not term[b]
                ep_ret[b], ep_len[b] = self._ret[b].mean(), self._len[b]
                self._ret[b], self._len[b] = 0.0, 0
                o, _ = env.reset()
                obs[b] = self._obs(o)
                state[b] = self._state(b, obs[b])
        done = term | trunc
        infos: dict[str, Any] = {
            "final_observation": final_obs, "final_state": final_state, "state": state,
            "episode_done": done,
        }
        if done.any():
            infos["episode"] = {"episode_reward": ep_ret, "length": ep_len}
        return obs, rew, term, trunc, infos

    def close(self) -> None:
        for env in self.envs:
            env.close()
