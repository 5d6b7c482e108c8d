"""The simulator's metrics: the per-slot ones (:data:`SLOT_METRICS`) and the episode summary
(:data:`EPISODE_METRICS`), summed per environment by :class:`EpisodeSums`."""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import NDArray

__all__ = ["EPISODE_METRICS", "INT_METRICS", "SHIELD_COLS", "SLOT_METRICS", "EpisodeSums"]

SLOT_METRICS = (
    "avg_residual_energy_j",
    "min_residual_energy_j",
    "dead_nodes",
    "survival_rate",
    "throughput_kbps",
    "collisions",
    "energy_delivered_j",
    "energy_transmitted_j",
    "uav_energy_spent_j",
    "charging_uavs",
    "depleted_uavs",
    "jain_fairness",
    "depot_energy_j",
    "stranded_uavs",
    "safety_interventions",
    "safety_infeasible",
    "needy_distance_m",
)
"""Keys of the per-slot metrics (each a (B,) array), see :meth:`mcec.sim.core.BatchedCore.step`."""

EPISODE_METRICS = (
    "episode_reward",
    "avg_residual_energy_j",
    "min_residual_energy_j",
    "final_avg_residual_energy_j",
    "dead_nodes",
    "survival_rate",
    "throughput_kbps",
    "collisions",
    "energy_delivered_j",
    "uav_energy_spent_j",
    "charging_efficiency",
    "jain_fairness",
    "depleted_uavs",
    "stranded_uavs",
    "depot_energy_j",
    "safety_interventions",
    "safety_infeasible",
    "charging_slot_fraction",
    "needy_distance_m",
    "network_lifetime_s",
    "length",
)
"""Keys of the episode summary emitted when an episode ends."""


INT_METRICS = ("dead_nodes", "collisions", "charging_uavs", "depleted_uavs", "stranded_uavs",
               "safety_interventions", "safety_infeasible")
_ACC_KEYS = ("reward", "energy", "throughput", "collisions", "delivered", "transmitted", "spent",
             "fairness", "depot", "interventions", "infeasible", "needy", "charging_slots")
"""Episode sums: the team reward, then these slot metrics (same order as _ACC_COLS)."""
_ACC_COLS = np.array([SLOT_METRICS.index(k) for k in (
    "avg_residual_energy_j", "throughput_kbps", "collisions", "energy_delivered_j",
    "energy_transmitted_j", "uav_energy_spent_j", "jain_fairness", "depot_energy_j",
    "safety_interventions", "safety_infeasible", "needy_distance_m")])
_CHARGING_COL = SLOT_METRICS.index("charging_uavs")
SHIELD_COLS = [SLOT_METRICS.index("safety_interventions"), SLOT_METRICS.index("safety_infeasible")]
_MIN_COL = SLOT_METRICS.index("min_residual_energy_j")
_DEAD_COL = SLOT_METRICS.index("dead_nodes")




class EpisodeSums:
    """Per-environment sums of the slot metrics over the episode so far, for B environments."""

    def __init__(self, num_envs: int) -> None:
        self.sums = np.zeros((num_envs, len(_ACC_KEYS)))
        self.min_energy = np.full(num_envs, np.inf)
        self.first_death = np.full(num_envs, -1, dtype=np.int64)  # slot of the first death
        self.by_key: dict[str, NDArray[np.float64]] = {
            **{k: self.sums[:, i] for i, k in enumerate(_ACC_KEYS)},
            "min_energy": self.min_energy,
        }

    def reset(self, mask: NDArray[np.bool_]) -> None:
        """Start the sums of the environments where ``mask`` (B,) is True."""
        self.sums[mask] = 0.0
        self.min_energy[mask] = np.inf
        self.first_death[mask] = -1

    def add(self, r: NDArray[np.float64], rows: NDArray[np.float64],
            t: NDArray[np.int64]) -> None:
        """Add one slot: rewards ``r`` (B, M), its metrics ``rows`` (B, len(SLOT_METRICS)), the
        slot counter ``t`` (B,) after it."""
        m = r.shape[1]
        self.sums[:, 0] += r.sum(axis=1) * (1.0 / m)
        self.sums[:, 1:-1] += rows[:, _ACC_COLS]
        self.sums[:, -1] += rows[:, _CHARGING_COL] > 0
        np.minimum(self.min_energy, rows[:, _MIN_COL], out=self.min_energy)
        first = (self.first_death < 0) & (rows[:, _DEAD_COL] > 0)
        self.first_death[first] = t[first]

    def summary(self, metrics: dict[str, NDArray[Any]], t: NDArray[np.int64],
                slot_s: float) -> dict[str, NDArray[np.float64]]:
        """Episode metrics so far, (B,) each (see :data:`EPISODE_METRICS`); ``metrics`` are the
        last slot's, ``t`` (B,) the slots played, ``slot_s`` the slot length in s.

        Time averages are over the slots played, eq. (2) for the residual energy; ``episode_reward``
        is the team's cumulative reward, averaged over UAVs.
        """
        a = self.by_key
        steps = np.maximum(t, 1).astype(np.float64)
        tx = a["transmitted"]
        return {
            "episode_reward": a["reward"].copy(),
            "avg_residual_energy_j": a["energy"] / steps,
            "min_residual_energy_j": a["min_energy"].copy(),
            "final_avg_residual_energy_j": metrics["avg_residual_energy_j"].astype(np.float64),
            "dead_nodes": metrics["dead_nodes"].astype(np.float64),
            "survival_rate": metrics["survival_rate"].astype(np.float64),
            "throughput_kbps": a["throughput"] / steps,
            "collisions": a["collisions"].copy(),
            "energy_delivered_j": a["delivered"].copy(),
            "uav_energy_spent_j": a["spent"].copy(),
            "charging_efficiency": np.where(tx > 0, a["delivered"] / np.maximum(tx, 1e-12), 0.0),
            "jain_fairness": a["fairness"] / steps,
            "depleted_uavs": metrics["depleted_uavs"].astype(np.float64),
            "stranded_uavs": metrics["stranded_uavs"].astype(np.float64),
            "depot_energy_j": a["depot"].copy(),
            "safety_interventions": a["interventions"].copy(),
            "safety_infeasible": a["infeasible"].copy(),
            "charging_slot_fraction": a["charging_slots"] / steps,
            "needy_distance_m": a["needy"] / steps,
            "network_lifetime_s": np.where(self.first_death < 0, t, self.first_death) * slot_s,
            "length": t.astype(np.float64),
        }
