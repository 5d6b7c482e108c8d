"""Eq. (14): the per-UAV reward, for all agents of all environments in one call."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from mcec.config.schema import RewardConfig


def rewards(
    mean_energy_frac: NDArray[np.float64],
    newly_dead: NDArray[np.int64],
    dead: NDArray[np.int64],
    colliding: NDArray[np.bool_],
    cfg: RewardConfig,
) -> NDArray[np.float64]:
    """r_u = w r_avg + r_dead + r_collision, (B, M).

    Args:
        mean_energy_frac: (B,) r_avg of (14a), mean of E/E_cap over all nodes (or, with
            ``avg_mode="delta"``, its change over the slot).
        newly_dead: (B,) nodes that died in this slot.
        dead: (B,) nodes dead after this slot.
        colliding: (B, M) UAV within D_safe of another (14c).

    r_avg and r_dead are shared by the team (the network's energy is a common good); r_collision is
    each UAV's own. (14b) is read as -lambda per node, at its death ('event') or in every slot it
    is dead ('per_slot'), see docs/model.md.
    """
    count = newly_dead if cfg.death_mode == "event" else dead
    team = cfg.avg_weight * mean_energy_frac - cfg.death_penalty * count
    return team[:, None] - cfg.collision_penalty * colliding
