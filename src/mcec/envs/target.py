"""Target actions: a UAV's action is a node, a depot or "stay", and the env flies it there.

The WRSN scheduling literature decides at this level; the paper's actors decide velocities
(eq. 12). Choice k of UAV j, with N nodes and D depots, K = N + D + 1 choices:

- k < N: fly to node k at full speed (:func:`mcec.sim.steering.steer`), land on it and
  hover, which charges it (the hover rule of eq. 13);
- N <= k < N + D: fly to depot k - N and dock there;
- k = N + D: stay, i.e. hover where it is.

The velocity commands go through the same core as every other action: speed limit, hover rule,
battery, collisions and the safety filter are unchanged. Node positions and which nodes are
alive are read from :meth:`mcec.sim.core.BatchedCore.controller_state`, the state the
information model lets the heuristics read, so a target policy knows no more than they do.

The action mask (B, M, K) marks dead nodes (as that state shows them) unavailable; depots and
"stay" are always available.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
from gymnasium import spaces
from numpy.typing import NDArray

from mcec.config import EnvConfig
from mcec.envs.vector import BSSNVecEnv
from mcec.sim.state import EnvState
from mcec.sim.steering import steer

__all__ = ["TargetVecEnv", "action_mask", "commands", "num_choices", "validate_choices"]


def num_choices(cfg: EnvConfig) -> int:
    """K = N nodes + D depots + 1 ("stay")."""
    return cfg.scenario.num_nodes + len(cfg.depot_positions) + 1


def action_mask(state: EnvState, cfg: EnvConfig) -> NDArray[np.bool_]:
    """(B, M, K) available choices: living nodes (as ``state`` shows them), every depot, stay."""
    b, m = state.uav_pos.shape[:2]
    mask = np.ones((b, m, num_choices(cfg)), dtype=bool)
    mask[:, :, :cfg.scenario.num_nodes] = state.alive[:, None, :]
    return mask


def commands(state: EnvState, cfg: EnvConfig, choice: NDArray[np.int64]) -> NDArray[np.float64]:
    """(B, M) choices -> (B, M, 3) velocity commands in [-1, 1] (eq. 12's actions).

    Args:
        state: the controller's state (node and UAV positions, m).
        cfg: the environment's config (N, the depots, V_max, the slot length).
        choice: (B, M) ints in [0, K).
    """
    n = cfg.scenario.num_nodes
    b = choice.shape[0]
    goal = np.zeros((*choice.shape, 2))
    node = choice < n
    rows = np.broadcast_to(np.arange(b)[:, None], choice.shape)
    goal[node] = state.node_xy[rows[node], choice[node]]
    depots = np.asarray(cfg.depot_positions, dtype=np.float64).reshape(-1, 2)
    depot = (choice >= n) & (choice < n + len(depots))
    if depot.any():
        goal[depot] = depots[choice[depot] - n]
    return steer(state.uav_pos, goal, node | depot, cfg)


def validate_choices(choice: Any, num_envs: int, num_uavs: int, k: int) -> NDArray[np.int64]:
    """Check shape (num_envs, num_uavs), integers in [0, k); name the first bad agent."""
    arr = np.asarray(choice)
    if arr.shape != (num_envs, num_uavs):
        raise ValueError(f"target actions must have shape {(num_envs, num_uavs)} (envs, UAVs), "
                         f"got {arr.shape}")
    if not np.issubdtype(arr.dtype, np.integer):
        raise TypeError(f"target actions must be integers (a node, a depot or stay), got "
                        f"{arr.dtype}")
    bad = (arr < 0) | (arr >= k)
    if bad.any():
        b, j = (int(v) for v in np.argwhere(bad)[0])
        raise ValueError(f"target action of agent uav_{j} in env {b} is {int(arr[b, j])}, "
                         f"outside [0, {k}) (nodes, then depots, then stay)")
    return arr.astype(np.int64)


class TargetVecEnv(BSSNVecEnv):
    """:class:`~mcec.envs.vector.BSSNVecEnv` with target actions: ``step`` takes (B, M) ints,
    ``single_action_space`` is ``Discrete(K)``, and ``infos["action_mask"]`` (also in
    ``reset``'s info) is the (B, M, K) mask for the observation returned (the next episode's,
    after an autoreset). Everything else is the vec env's."""

    def __init__(self, cfg: EnvConfig, num_envs: int) -> None:
        super().__init__(cfg, num_envs)
        self.num_choices = num_choices(cfg)
        self.single_action_space = spaces.Discrete(self.num_choices)  # type: ignore[assignment]

    def reset(self, seed: int | Sequence[int] | None = None,
              mask: NDArray[np.bool_] | None = None) -> tuple[NDArray[np.float32], dict[str, Any]]:
        obs, info = super().reset(seed, mask)
        info["action_mask"] = action_mask(self.core.controller_state(), self.cfg)
        return obs, info

    def step(self, actions: Any) -> tuple[NDArray[np.float32], NDArray[np.float64],
                                          NDArray[np.bool_], NDArray[np.bool_], dict[str, Any]]:
        if self._needs_reset:
            raise RuntimeError("call reset() before step()")
        choice = validate_choices(actions, self.num_envs, self.num_agents, self.num_choices)
        out = super().step(commands(self.core.controller_state(), self.cfg, choice))
        out[4]["action_mask"] = action_mask(self.core.controller_state(), self.cfg)
        return out
