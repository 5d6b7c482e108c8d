"""Eq. (11): per-UAV observations, and the global state of eqs. (8)-(10) for critics."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from mcec.config.schema import EnvConfig
from mcec.sim.physics import nearest_depot
from mcec.sim.state import EnvState

SQRT_HALF = 0.7071067811865476
"""1 / sqrt 2: the depot distance is scaled by the area's diagonal."""
HEAD_BASE = 4
"""Entries before the node block: own position (3), battery (1)."""
HEAD_DEPOT = 7
"""The same where depots exist, with the nearest depot's offset and distance (3)."""


def head_dim(cfg: EnvConfig) -> int:
    """Entries before the node block: :data:`HEAD_DEPOT` where depots exist, else
    :data:`HEAD_BASE` (eq. 11 has no depot)."""
    return HEAD_DEPOT if cfg.depot_positions else HEAD_BASE


def observation_layout(cfg: EnvConfig) -> dict[str, slice]:
    """Named slices of one UAV's observation vector (see :func:`observation_dim`); ``depot`` is
    empty when there is no depot."""
    n, h = cfg.scenario.num_nodes, head_dim(cfg)
    out = {
        "position": slice(0, 3), "battery": slice(3, 4), "depot": slice(4, h),
        "energy": slice(h, h + n), "age": slice(h + n, h + 2 * n),
        "node_x": slice(h + 2 * n, h + 3 * n), "node_y": slice(h + 3 * n, h + 4 * n),
    }
    out["teammates"] = slice(h + 4 * n, observation_dim(cfg))
    return out


def observation_dim(cfg: EnvConfig) -> int:
    """Length of one UAV's observation vector.

    Layout: own position (3: x/L, y/L, z/z_max), own battery fraction (1), where depots exist
    the nearest depot (3: offset depot minus UAV / L as dx, dy, then its horizontal distance /
    (L sqrt 2)), node
    energies as last sensed / E_cap (N), age of each reading / T, clipped to 1, which also marks
    a node never sensed (N), node map as x then y (2N: offsets node minus UAV / L, or positions
    / L), then with ``see_teammates`` the others' offsets / L as (dx, dy) pairs (2(M-1)).
    :func:`observation_layout` names the slices.
    """
    n, m = cfg.scenario.num_nodes, cfg.scenario.num_uavs
    extra = 2 * (m - 1) if cfg.observation.see_teammates else 0
    return head_dim(cfg) + 4 * n + extra


def state_dim(cfg: EnvConfig) -> int:
    """Length of the global state: E/E_cap (N), node map / L (2N), UAV positions (3M),
    UAV battery fractions (M), elapsed fraction t/T (1)."""
    n, m = cfg.scenario.num_nodes, cfg.scenario.num_uavs
    return 3 * n + 4 * m + 1


def z_scale(cfg: EnvConfig) -> float:
    return cfg.uav.max_altitude_m if cfg.uav.altitude_mode == "free" else cfg.uav.altitude_m


def never_seen(cfg: EnvConfig) -> int:
    """Sentinel slot of a reading never taken: far enough back that its age clips to 1."""
    return -cfg.scenario.episode_steps


def sense(state: EnvState, dist2: NDArray[np.float64], radius_m: float, shared: bool) -> None:
    """Record, in place, the true energy of every node within ``radius_m`` of a UAV.

    Args:
        dist2: (B, M, N) squared horizontal UAV-node distances, m^2.
    """
    mask: NDArray[np.bool_] = dist2 <= radius_m * radius_m
    if shared:
        mask = np.any(mask, axis=1, keepdims=True)
    np.copyto(state.seen_energy, state.energy[:, None, :], where=mask)
    np.copyto(state.seen_step, state.t[:, None, None], where=mask)


def observe(
    state: EnvState,
    cfg: EnvConfig,
    dx: NDArray[np.float64] | None = None,
    dy: NDArray[np.float64] | None = None,
    depot: tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]] | None = None,
) -> NDArray[np.float32]:
    """(B, M, observation_dim) float32; every entry is finite, in [-1, 1].

    Args:
        dx, dy: (B, M, N) node-minus-UAV ground offsets, if the caller has them already.
        depot: (dx, dy, distance) to the nearest depot, each (B, M), if the caller has them.
    """
    sc, oc = cfg.scenario, cfg.observation
    b, m, _ = state.uav_pos.shape
    n = sc.num_nodes
    inv_l = 1.0 / sc.area_size_m
    out = np.empty((b, m, observation_dim(cfg)), dtype=np.float32)
    np.multiply(state.uav_pos, np.array((inv_l, inv_l, 1.0 / z_scale(cfg))), out=out[..., 0:3])
    np.multiply(state.battery, 1.0 / cfg.uav.battery_j, out=out[..., 3])
    h = head_dim(cfg)
    if h == HEAD_DEPOT:
        if depot is None:
            depot = nearest_depot(state.uav_pos, np.array(cfg.depot_positions, dtype=np.float64))
        np.multiply(depot[0], inv_l, out=out[..., 4])
        np.multiply(depot[1], inv_l, out=out[..., 5])
        np.multiply(depot[2], inv_l * SQRT_HALF, out=out[..., 6])
    e_out, age_out = out[..., h : h + n], out[..., h + n : h + 2 * n]
    if oc.global_nodes:
        np.multiply(state.energy[:, None, :], 1.0 / cfg.nodes.capacitor_j, out=e_out)
        age_out[...] = 0.0
    else:
        np.multiply(state.seen_energy, 1.0 / cfg.nodes.capacitor_j, out=e_out)
        np.subtract(state.t[:, None, None], state.seen_step, out=age_out, casting="unsafe")
        np.multiply(age_out, 1.0 / sc.episode_steps, out=age_out)
        np.minimum(age_out, 1.0, out=age_out)
    x_out, y_out = out[..., h + 2 * n : h + 3 * n], out[..., h + 3 * n : h + 4 * n]
    if oc.node_frame == "relative":
        if dx is None or dy is None:
            dx = state.node_xy[:, None, :, 0] - state.uav_pos[:, :, 0, None]
            dy = state.node_xy[:, None, :, 1] - state.uav_pos[:, :, 1, None]
        np.multiply(dx, inv_l, out=x_out)
        np.multiply(dy, inv_l, out=y_out)
    else:
        np.multiply(state.node_xy[:, None, :, 0], inv_l, out=x_out)
        np.multiply(state.node_xy[:, None, :, 1], inv_l, out=y_out)
    if oc.see_teammates and m > 1:
        xy = state.uav_pos[..., :2]
        off = (xy[:, None, :, :] - xy[:, :, None, :]) * inv_l  # (B, j, k, 2): k relative to j
        keep = ~np.eye(m, dtype=bool)
        out[..., h + 4 * n :] = off[:, keep].reshape(b, m, 2 * (m - 1))
    return out


def global_state(state: EnvState, cfg: EnvConfig) -> NDArray[np.float32]:
    """(B, state_dim) float32: eqs. (8)-(10) plus the node map and the elapsed fraction."""
    sc = cfg.scenario
    b = state.energy.shape[0]
    inv_l = 1.0 / sc.area_size_m
    pos = state.uav_pos * np.array([inv_l, inv_l, 1.0 / z_scale(cfg)])
    return np.concatenate(
        [
            state.energy / cfg.nodes.capacitor_j,
            state.node_xy.reshape(b, -1) * inv_l,
            pos.reshape(b, -1),
            state.battery / cfg.uav.battery_j,
            (state.t / sc.episode_steps)[:, None],
        ],
        axis=1,
        dtype=np.float32,
    )
