"""The safety filter (docs/model.md 'Safety filter'): a hard collision shield that every
controller's actions pass through before the slot is simulated (``safety.filter``)."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from mcec.config.schema import EnvConfig
from mcec.sim.params import ModelParams
from mcec.sim.physics import Bool, F, commanded_velocity, move, nearest_depot
from mcec.sim.state import EnvState


def safety_filter(pos: F, vel: F, active: Bool, d_safe: float, margin: float, dt: float,
                  area_m: float, z_min: float, z_max: float, v_max: float | F,
                  iterations: int = 8) -> tuple[F, Bool, NDArray[np.int64]]:
    """A hard collision shield for single-integrator UAVs (docs/model.md 'Safety filter').

    Projects the commanded velocities so that every pair of ``active`` UAVs ends the slot more
    than ``d_safe`` apart (horizontally, which bounds the 3-D distance from below):
    1. predicted end positions ``q = clip(p + v dt)``;
    2. ``iterations`` rounds of pairwise projection: a pair closer than ``d_safe + margin`` is
       pushed apart symmetrically along the line between them (their current offset when the
       predictions coincide), then each step is cut back to ``v_max dt`` and the area;
    3. fallback: while a pair is still within ``d_safe``, its higher-index UAV hovers
       (``q = p``), or its lower-index one when the other already does. A hovering pair keeps
       its current distance, so the fallback succeeds whenever the UAVs start the slot apart,
       within M rounds; and the lowest-index UAV of a jam keeps its step (liveness).

    Args:
        pos: (B, M, 3) positions; vel: (B, M, 3) commanded velocities (norm <= v_max), m/s;
        active: (B, M) UAVs the shield protects (airborne, not landing on a depot).
        v_max: one V_max, or (M,) one per UAV.
    Returns:
        (velocities (B, M, 3), changed (B, M): the shield altered the command, infeasible (B,):
        pairs still within d_safe, i.e. those that started the slot within it).
    """
    b, m, _ = pos.shape
    q0 = move(pos, vel, dt, area_m, z_min, z_max)
    q = q0.copy()
    if m < 2:
        return vel, np.zeros((b, m), dtype=bool), np.zeros(b, dtype=np.int64)
    want = d_safe + margin
    reach = np.asarray(v_max, dtype=np.float64) * dt  # scalar or (M,): broadcasts over (B, M)
    pairs = [(j, k) for j in range(m) for k in range(j + 1, m)]
    for _ in range(iterations):
        for j, k in pairs:
            dx = q[:, j, :2] - q[:, k, :2]
            dist = np.sqrt((dx * dx).sum(axis=1))
            viol = (dist < want) & active[:, j] & active[:, k]
            if not viol.any():
                continue
            now = pos[:, j, :2] - pos[:, k, :2]
            base = np.where((dist > 1e-9)[:, None], dx, now)
            norm = np.sqrt((base * base).sum(axis=1))
            unit = base / np.maximum(norm, 1e-12)[:, None]
            unit[norm <= 1e-12] = (1.0, 0.0)
            push = (0.5 * (want - dist) * viol)[:, None] * unit
            q[:, j, :2] += push
            q[:, k, :2] -= push
        step = q - pos
        length = np.sqrt((step * step).sum(axis=2))
        step *= np.minimum(1.0, reach / np.maximum(length, 1e-12))[..., None]
        q = move(pos, step, 1.0, area_m, z_min, z_max)
    limit = d_safe * d_safe
    for _ in range(m):
        # Priority by index: in a pair still too close, the higher-index UAV that moves yields
        # (hovers); the lower keeps its step unless it has to yield to a hovering one. At least
        # one UAV stops each round, so this ends within M rounds, and the lowest-index UAV of a
        # jam keeps moving: the swarm cannot freeze whole, as hovering both of every pair did.
        moves = np.abs(q - pos).sum(axis=2) > 0.0
        yield_ = np.zeros((b, m), dtype=bool)
        for j, k in pairs:
            dx = q[:, j, :2] - q[:, k, :2]
            viol = ((dx * dx).sum(axis=1) <= limit) & active[:, j] & active[:, k]
            yield_[:, k] |= viol & moves[:, k]
            yield_[:, j] |= viol & moves[:, j] & ~moves[:, k]
        if not yield_.any():
            break
        q[yield_] = pos[yield_]
    infeasible = np.zeros(b, dtype=np.int64)
    for j, k in pairs:
        dx = q[:, j, :2] - q[:, k, :2]
        infeasible += ((dx * dx).sum(axis=1) <= limit) & active[:, j] & active[:, k]
    changed = np.abs(q - q0).max(axis=2) > 1e-9
    new = (q - pos) * (1.0 / dt)
    return np.where(changed[..., None], new, vel), changed, infeasible


def shield(s: EnvState, cfg: EnvConfig, actions: NDArray[np.float64], params: ModelParams
           ) -> tuple[NDArray[np.float64], NDArray[np.bool_], NDArray[np.int64]]:
    """The safety filter (``safety.filter``, :func:`safety_filter`) applied to
    normalized actions: (filtered actions (B, M, 3), changed (B, M), infeasible pairs (B,));
    ``params``: :func:`mcec.sim.params.derive` of ``cfg``.

    The shield protects airborne UAVs; one whose command docks it (hovering within a depot's
    radius at the end of the slot) is exempt, as docked UAVs use separate pads.
    """
    uc = cfg.uav
    vmax, hover_speed, depots = params.vmax, params.hover_speed, params.depots
    fixed_alt, z_lo, z_hi = params.fixed_altitude, params.z_lo, params.z_hi
    flying = s.battery > 0.0
    a = np.maximum(np.minimum(actions, 1.0), -1.0)
    vel = commanded_velocity(a, vmax, fixed_alt) * flying[..., None]
    end = move(s.uav_pos, vel, cfg.scenario.slot_s, cfg.scenario.area_size_m,
                       z_lo, z_hi)
    speed = np.sqrt(((end - s.uav_pos) ** 2).sum(axis=2)) * (1.0 / cfg.scenario.slot_s)
    _, _, depot_d = nearest_depot(end, depots)
    landing = (depot_d <= cfg.depots.radius_m) & (speed <= hover_speed)
    new, changed, infeasible = safety_filter(
        s.uav_pos, vel, flying & ~landing, uc.safe_distance_m, cfg.safety.margin_m,
        cfg.scenario.slot_s, cfg.scenario.area_size_m, z_lo, z_hi, vmax)
    out = np.where(changed[..., None], new * (1.0 / vmax)[None, :, None], a)
    return out, changed, infeasible
