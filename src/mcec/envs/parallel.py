"""PettingZoo ``ParallelEnv`` adapter over the batched core with B = 1: ``mcec.make_env``."""

from __future__ import annotations

from collections import deque
from collections.abc import Mapping
from pathlib import Path
from typing import Any, ClassVar

import numpy as np
from gymnasium import spaces
from numpy.typing import NDArray
from pettingzoo import ParallelEnv

from mcec.config import EnvConfig, load_env_config
from mcec.envs.vector import ACTION_DIM
from mcec.sim.core import INT_METRICS, SLOT_METRICS, BatchedCore

TRAIL_SLOTS = 60


class BSSNParallelEnv(ParallelEnv):
    """One BSSN environment with agents ``uav_0 ... uav_{M-1}``.

    Observations follow eq. (11) (see :func:`mcec.sim.observation.observation_dim` for the layout);
    :meth:`state` is the global state of eqs. (8)-(10). Each step's ``infos[agent]`` holds that
    slot's metrics (``dead_nodes``, ``survival_rate``, ``avg_residual_energy_j``, ...), the same
    for every agent, plus ``charging`` (whether this UAV charged a node). Episodes end by
    truncation at ``scenario.episode_steps`` slots, or by termination when every node is dead
    (without revival); then ``agents`` is empty until :meth:`reset`.
    """

    metadata: ClassVar[dict[str, Any]] = {
        "render_modes": ["rgb_array"], "name": "mcec_bssn_v0", "is_parallelizable": True,
    }

    def __init__(self, cfg: EnvConfig, render_mode: str | None = None) -> None:
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode must be None or 'rgb_array', got {render_mode!r}")
        self.cfg = cfg
        self.render_mode = render_mode
        self._core = BatchedCore(cfg, 1)
        self.possible_agents = [f"uav_{j}" for j in range(cfg.scenario.num_uavs)]
        self.agents: list[str] = []
        self._obs_space = spaces.Box(-1.0, 1.0, (self._core.obs_dim,), np.float32)
        self._act_space = spaces.Box(-1.0, 1.0, (ACTION_DIM,), np.float32)
        self.observation_spaces = {a: self._obs_space for a in self.possible_agents}
        self.action_spaces = {a: self._act_space for a in self.possible_agents}
        self.state_space = spaces.Box(-1.0, 1.0, (self._core.state_dim,), np.float32)
        self._seeded = False
        self._trails: list[deque[NDArray[np.float64]]] = []
        self._charging = np.zeros(len(self.possible_agents), dtype=bool)
        self._actions = np.zeros((1, len(self.possible_agents), ACTION_DIM))

    def observation_space(self, agent: str) -> spaces.Box:
        return self.observation_spaces[self._known(agent)]

    def action_space(self, agent: str) -> spaces.Box:
        return self.action_spaces[self._known(agent)]

    def _known(self, agent: str) -> str:
        if agent not in self.observation_spaces:
            raise KeyError(f"unknown agent {agent!r}; the agents are {self.possible_agents}")
        return agent

    def reset(
        self, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[dict[str, NDArray[np.float32]], dict[str, dict[str, Any]]]:
        """New episode. ``seed`` re-seeds the environment's generator; without one, the next
        episode of the current generator is drawn (fresh entropy on the very first reset)."""
        if seed is not None and (isinstance(seed, bool) or not isinstance(seed, (int, np.integer))
                                 or seed < 0):
            raise ValueError(f"seed must be a non-negative int or None, got {seed!r}")
        if seed is not None or not self._seeded:
            self._core.seed([seed])
            self._seeded = True
        self._core.reset()
        self.agents = list(self.possible_agents)
        pos = self._core.state.uav_pos[0]
        self._trails = [deque([pos[j, :2].copy()], maxlen=TRAIL_SLOTS) for j in range(len(pos))]
        self._charging[:] = False
        obs = self._core.observations()[0]
        return ({a: obs[j] for j, a in enumerate(self.agents)},
                {a: {} for a in self.agents})

    def step(self, actions: Mapping[str, Any]) -> tuple[
        dict[str, NDArray[np.float32]], dict[str, float], dict[str, bool], dict[str, bool],
        dict[str, dict[str, Any]]
    ]:
        if not self.agents:
            raise RuntimeError("the episode is over (or reset() was never called); call reset()")
        if not isinstance(actions, Mapping):
            raise TypeError(f"actions must be a dict agent -> action of shape ({ACTION_DIM},), "
                            f"e.g. {{'uav_0': ...}}; got {type(actions).__name__}")
        arr = self._actions
        for j, agent in enumerate(self.agents):
            if agent not in actions:
                raise ValueError(f"missing action for agent {agent}")
            a = actions[agent]
            if np.iscomplexobj(a):
                raise TypeError(f"action of agent {agent} must be real numbers, got complex ones")
            if np.shape(a) != (ACTION_DIM,):
                raise ValueError(f"action of agent {agent} must have shape ({ACTION_DIM},), "
                                 f"got {np.shape(a)}")
            arr[0, j] = a
        if len(actions) != len(self.agents):
            unknown = set(actions) - set(self.agents)
            raise ValueError(f"actions for unknown agents: {sorted(unknown)}")
        if not np.isfinite(arr).all():
            j = int(np.flatnonzero(~np.isfinite(arr[0]).all(axis=1))[0])
            raise ValueError(f"action of agent {self.agents[j]} is not finite: "
                             f"{arr[0, j].tolist()}")
        res = self._core.step(arr)
        obs, rew = res.obs[0], res.rewards[0]
        term, trunc = bool(res.terminated[0]), bool(res.truncated[0])
        info: dict[str, Any] = dict(zip(SLOT_METRICS, res.metric_rows[0].tolist(), strict=True))
        for k in INT_METRICS:
            info[k] = int(info[k])
        self._charging = res.targets[0] >= 0
        pos = self._core.state.uav_pos[0]
        for j, tr in enumerate(self._trails):
            tr.append(pos[j, :2].copy())
        agents = self.agents
        out = (
            {a: obs[j] for j, a in enumerate(agents)},
            {a: float(rew[j]) for j, a in enumerate(agents)},
            {a: term for a in agents},
            {a: trunc for a in agents},
            {a: {**info, "charging": bool(self._charging[j])} for j, a in enumerate(agents)},
        )
        if term or trunc:
            self.agents = []
        return out

    def state(self) -> NDArray[np.float32]:
        """Global state (eqs. 8-10), shape ``state_space.shape``."""
        return self._core.global_state()[0]

    def render(self) -> NDArray[np.uint8] | None:
        if self.render_mode is None:
            return None
        from mcec.envs.render import draw_field

        s = self._core.state
        sc = self.cfg.scenario
        dead = int((~s.alive[0]).sum())
        return draw_field(
            self.cfg, s.node_xy[0], s.energy[0], s.alive[0], s.uav_pos[0],
            [np.array(tr) for tr in self._trails], self._charging,
            title=f"slot {int(s.t[0])}/{sc.episode_steps}  dead {dead}/{sc.num_nodes}",
        )

    def close(self) -> None:
        """Nothing to release."""


def make_env(
    preset: str | Path | EnvConfig = "paper",
    overrides: Mapping[str, Any] | None = None,
    render_mode: str | None = None,
) -> BSSNParallelEnv:
    """A PettingZoo ``ParallelEnv`` of a preset (name or YAML path) with dotted overrides."""
    return BSSNParallelEnv(load_env_config(preset, overrides), render_mode=render_mode)
