"""UAV energy budgets for energy-aware controllers (docs/baselines.md 'Energy awareness').

Conservative estimates in J from the same propulsion model the simulator charges: flight is priced
at the larger of the hover and the full-speed power, and a charging job at the hover power plus the
transmitter for every slot it needs. A controller that takes a job only when its battery covers
the flight there, the job and the flight from there to the nearest depot, plus a reserve, never
strands a UAV if the estimates hold.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from mcec.config import EnvConfig
from mcec.policies.steering import slots_to_reach
from mcec.sim import physics

F = NDArray[np.float64]


def propulsion_w(cfg: EnvConfig, speed_mps: float) -> float:
    """Propulsion power at ``speed_mps`` (Zeng, Xu, Zhang 2019), W."""
    uc = cfg.uav
    return float(physics.propulsion_power(
        np.array(speed_mps), uc.blade_profile_power_w, uc.induced_power_w, uc.tip_speed,
        uc.induced_velocity_mps, uc.fuselage_drag_ratio, uc.air_density, uc.rotor_solidity,
        uc.rotor_disc_area_m2))


def flight_energy_j(distance_m: F, cfg: EnvConfig) -> F:
    """Battery energy to fly ``distance_m`` and arrive hovering, J (elementwise)."""
    power = max(propulsion_w(cfg, v) for v in (0.0, *cfg.uav_speeds))
    return slots_to_reach(distance_m, cfg) * (cfg.scenario.slot_s * power)


def charge_slots(energy_j: F, cfg: EnvConfig, target_level: float) -> F:
    """Slots of hover charging to lift a node from ``energy_j`` to ``target_level * E_cap`` at
    the hover-point power, net of the fastest consumption (elementwise)."""
    nc, dt = cfg.nodes, cfg.scenario.slot_s
    net = max(cfg.charging.effective_power_w - nc.consumption_max_w, 1e-9) * dt
    return np.ceil(np.maximum(target_level * nc.capacitor_j - energy_j, 0.0) / net)


def job_energy_j(energy_j: F, cfg: EnvConfig, target_level: float) -> F:
    """Battery energy of a charging job: hover plus transmitter for :func:`charge_slots`, J."""
    per_slot = (propulsion_w(cfg, 0.0) + cfg.charging.transmit_power_w) * cfg.scenario.slot_s
    return charge_slots(energy_j, cfg, target_level) * per_slot


def reserve_j(cfg: EnvConfig, fraction: float) -> float:
    """A safety margin: ``fraction`` of the battery plus one slot of hovering and transmitting."""
    slot = (propulsion_w(cfg, 0.0) + cfg.charging.transmit_power_w) * cfg.scenario.slot_s
    return fraction * cfg.uav.battery_j + slot


def depot_distance(xy: F, cfg: EnvConfig) -> tuple[F, F]:
    """Nearest-depot ground position (…, 2) and distance (…) for points ``xy`` (…, 2 or 3).

    With no depot there is nowhere to return to: the point itself at distance 0, so a budget
    prices no return flight and a UAV low on battery stops where it is.
    """
    if not cfg.depot_positions:
        return np.array(xy[..., :2], dtype=np.float64), np.zeros(xy.shape[:-1])
    depots = np.array(cfg.depot_positions, dtype=np.float64).reshape(-1, 2)
    dx, dy, d = physics.nearest_depot(xy, depots)
    goal = np.stack([xy[..., 0] + dx, xy[..., 1] + dy], axis=-1)
    return goal, d

