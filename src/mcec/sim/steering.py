"""Fly toward a ground goal, arrive exactly, then hover: the velocity command of eq. (12) that
heuristics and target actions (:mod:`mcec.envs.target`) send.

The command for a UAV at ``q`` with goal ``g`` is a = (g - q) / (V_max dt), scaled down to
||a|| <= 1, so a UAV moves at V_max while the goal is more than V_max dt (96 m in the paper
preset) away and lands exactly on it in the slot it is within reach; from then on the command is
zero, i.e. it hovers and charges the node below.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from mcec.config import EnvConfig


def steer(pos: NDArray[np.float64], goal_xy: NDArray[np.float64], has_goal: NDArray[np.bool_],
          cfg: EnvConfig) -> NDArray[np.float64]:
    """Normalized velocity commands toward ground goals, (B, M, 3) in [-1, 1].

    Args:
        pos: (B, M, 3) UAV positions, m.
        goal_xy: (B, M, 2) goal ground positions, m (ignored where ``has_goal`` is False).
        has_goal: (B, M) UAVs that fly to their goal; the others hover (command 0).
        cfg: the environment's config (V_max, slot length, altitude).

    The vertical command steers to the flight altitude ``uav.altitude_m`` (the hover reference of
    eq. 1); at fixed altitude it is zero.
    """
    reach = np.array(cfg.uav_speeds)[None, :, None] * cfg.scenario.slot_s  # per UAV, m per slot
    delta = np.zeros_like(pos)
    delta[..., :2] = goal_xy - pos[..., :2]
    if cfg.uav.altitude_mode == "free":
        delta[..., 2] = cfg.uav.altitude_m - pos[..., 2]
    a = delta / reach
    norm = np.sqrt(np.einsum("bmk,bmk->bm", a, a))
    a *= (np.minimum(1.0, 1.0 / np.maximum(norm, 1e-300)) * has_goal)[..., None]
    return a
