"""Fly toward a target, arrive exactly, then hover: the velocity commands heuristics send.

Heuristics fly through the same action interface as learned policies (eqs. 12, 13), so they obey
the same speed limit (5), hover rule and battery and collision accounting. The command for a UAV at
``q`` with goal ``g`` is

    a = (g - q) / (V_max dt), scaled down to ||a|| <= 1,

so a UAV moves at V_max while the goal is more than V_max dt (96 m in the paper preset) away and
lands exactly on it in the slot it is within reach; from then on the command is zero, i.e. it
hovers (speed <= ``charging.hover_speed_fraction * V_max``) and charges the node below.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from mcec.config import EnvConfig
from mcec.sim.state import EnvState
from mcec.sim.steering import steer

__all__ = ["ground_distance", "slots_to_reach", "steer", "steer_to_nodes"]


def steer_to_nodes(state: EnvState, target: NDArray[np.int64], cfg: EnvConfig
                   ) -> NDArray[np.float64]:
    """Commands that fly each UAV to (and then hover over) its target node, (B, M, 3).

    Args:
        state: the simulator state (node positions, UAV positions).
        target: (B, M) node index per UAV, -1 to hover in place.
    """
    b = target.shape[0]
    has = target >= 0
    goal = state.node_xy[np.arange(b)[:, None], np.maximum(target, 0)]  # (B, M, 2)
    return steer(state.uav_pos, goal, has, cfg)


def ground_distance(state: EnvState) -> NDArray[np.float64]:
    """(B, M, N) horizontal UAV-node distances, m."""
    d = state.node_xy[:, None, :, :] - state.uav_pos[:, :, None, :2]
    return np.sqrt(np.einsum("bmnk,bmnk->bmn", d, d))


def slots_to_reach(distance_m: NDArray[np.float64], cfg: EnvConfig) -> NDArray[np.float64]:
    """Steps until the first slot in which a UAV ``distance_m`` away charges the node, counting it.

    The UAV flies ceil(d / (V_max dt)) slots at V_max; it charges in the slot it lands when that
    last hop is short enough to count as hovering (at most ``hover_speed_fraction * V_max * dt``),
    else in the next one. A UAV already on the spot charges in the next slot (1). With UAVs of
    different speeds (``uav.speeds_mps``) the slowest one's reach is used: an estimate on the
    safe side for every UAV.
    """
    reach = min(cfg.uav_speeds) * cfg.scenario.slot_s
    hover_hop = cfg.charging.hover_speed_fraction * reach
    n = np.ceil(distance_m * (1.0 / reach) - 1e-9)
    last = distance_m - np.maximum(n - 1.0, 0.0) * reach
    return np.maximum(n, 1.0) + ((n >= 1.0) & (last > hover_hop + 1e-9))
