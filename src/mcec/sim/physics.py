"""The paper's system model as pure functions over batched arrays.

Shapes: B environments, N nodes, M UAVs. Units: metres, seconds, joules, watts.
Equation numbers refer to ``shared/paper/MCEC-MADDPG.txt``; ``docs/model.md`` maps each one here.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

F = NDArray[np.float64]
Bool = NDArray[np.bool_]


def received_power(distance_m: F, gain: float, transmit_power_w: float, delta_m: float,
                   alpha: float) -> F:
    """Eq. (1): P_r(d) = eta_0 P_t / (d + Delta)^alpha, in W, elementwise."""
    return gain * transmit_power_w / (distance_m + delta_m) ** alpha


def propulsion_power(speed_mps: F, p0_w: float, pi_w: float, tip_speed_mps: float,
                     v0_mps: float, d0: float, rho: float, s: float, area_m2: float) -> F:
    """Rotary-wing propulsion power of Zeng, Xu, Zhang (2019), eq. (12) there, in W.

    P(V) = P0 (1 + 3V^2/U_tip^2) + Pi (sqrt(1 + V^4/(4 v0^4)) - V^2/(2 v0^2))^(1/2)
           + 1/2 d0 rho s A V^3
    """
    v2 = speed_mps * speed_mps
    blade = p0_w * (1.0 + 3.0 * v2 / tip_speed_mps**2)
    induced = pi_w * np.sqrt(np.sqrt(1.0 + v2 * v2 / (4.0 * v0_mps**4)) - v2 / (2.0 * v0_mps**2))
    parasite = 0.5 * d0 * rho * s * area_m2 * v2 * speed_mps
    return blade + induced + parasite


def commanded_velocity(actions: F, max_speed_mps: float | F, fixed_altitude: bool) -> F:
    """Eqs. (12), (13) with the speed limit (5): v = a V_max, projected onto ||v|| <= V_max.

    Args:
        actions: (B, M, 3) normalized velocities in [-1, 1].
        max_speed_mps: V_max, one for all UAVs or (M,) one per UAV.
    Returns:
        (B, M, 3) velocities in m/s; v_z is zero at fixed altitude.
    """
    vm = np.asarray(max_speed_mps, dtype=np.float64)
    vm_bm = vm[None, :] if vm.ndim == 1 else vm
    v = actions * vm_bm[..., None]
    if fixed_altitude:
        v[..., 2] = 0.0
    speed = np.sqrt(np.einsum("bmk,bmk->bm", v, v))
    scale = np.minimum(1.0, vm_bm / np.maximum(speed, 1e-12))
    return v * scale[..., None]


def move(pos: F, vel: F, dt: float, area_m: float, z_min: float, z_max: float) -> F:
    """Eq. (6): q(t+1) = q(t) + v dt, clamped to the area (a UAV stops at the edge)."""
    new = pos + vel * dt
    np.clip(new[..., :2], 0.0, area_m, out=new[..., :2])
    np.clip(new[..., 2], z_min, z_max, out=new[..., 2])
    return new


def ground_offsets(uav_pos: F, node_x: F, node_y: F) -> tuple[F, F]:
    """Node-minus-UAV ground offsets (dx, dy), each (B, M, N), m.

    Args:
        uav_pos: (B, M, 2 or 3) UAV positions; node_x, node_y: (B, N) node coordinates
            (contiguous rows: the broadcast's inner axis is then the N nodes).
    """
    dx = node_x[:, None, :] - uav_pos[:, :, 0, None]
    dy = node_y[:, None, :] - uav_pos[:, :, 1, None]
    return dx, dy


def assign_charging(nearest: NDArray[np.int64], dist_m: F, ok: Bool) -> NDArray[np.int64]:
    """One-to-one assignment (section 3.1).

    A UAV may charge only the node nearest to it (the one it hovers over) and only if ``ok``
    (within the charging radius, hovering, node alive and not full). Each node is charged by at
    most one UAV: of UAVs over the same node the nearest wins, ties going to the lower UAV index;
    a UAV that loses charges nothing in that slot.

    Args:
        nearest: (B, M) index of each UAV's nearest node.
        dist_m: (B, M) horizontal distance to it.
        ok: (B, M) whether the UAV may charge it.
    Returns:
        (B, M) node index per UAV, -1 where it charges nothing.
    """
    target = np.where(ok, nearest, -1)
    m = target.shape[1]
    loses = np.zeros(target.shape, dtype=bool)
    for j in range(m):  # pairs of (B,)-vectors, as in pairwise_collisions
        for k in range(j + 1, m):
            same = (target[:, j] == target[:, k]) & (target[:, j] >= 0)
            k_wins = dist_m[:, k] < dist_m[:, j]  # a tie goes to j, the lower index
            loses[:, j] |= same & k_wins
            loses[:, k] |= same & ~k_wins
    return np.where(loses, -1, target)


def node_energy_update(energy: F, alive: Bool, charge_j: F, rate_w: F, dt: float,
                       capacitor_j: float, revive: bool) -> tuple[F, Bool, F]:
    """One slot of node energy (section 3.1, eq. 3): E' = clip(E + charge - c dt, 0, E_cap).

    A node at zero energy is dead. Without revival a dead node stays dead, at zero, and takes no
    charge; with revival it is alive again whenever its energy is positive.

    Returns:
        (new energy (B, N), new alive (B, N), stored charge (B, N)): the charge that entered the
        capacitor, i.e. ``charge_j`` less what overflowed E_cap.
    """
    active = np.ones_like(alive) if revive else alive
    gross = energy + charge_j - rate_w * dt
    new = np.clip(gross, 0.0, capacitor_j)
    overflow = np.maximum(gross - capacitor_j, 0.0)
    stored = np.where(active, charge_j - np.minimum(overflow, charge_j), 0.0)
    new = np.where(active, new, 0.0)
    new_alive = new > 0.0
    return new, new_alive, stored


def consumption_step(rate_w: F, mean_w: F, noise: F, process: str, dt: float,
                     reversion_s: float, std_w: float, lo: float, hi: float,
                     burst: tuple[float, float, float] = (4.0, 0.0, 1.0)) -> F:
    """Next slot's consumption rate, J/s, kept within [lo, hi] (section 5.1), except in bursts.

    - ``ou``: Ornstein-Uhlenbeck around each node's own mean, exact discretisation
      c' = m + (c - m) e^(-dt/tau) + std sqrt(1 - e^(-2 dt/tau)) xi, clipped to [lo, hi], where
      ``noise`` holds zero-mean, unit-variance innovations xi;
    - ``constant``: c' = m;
    - ``iid``: a fresh uniform draw on [lo, hi] each slot (``noise`` holds uniforms then);
    - ``bursty``: a two-state Markov chain per node (docs/model.md 'Consumption'): at its mean
      outside a burst, at ``factor * mean`` inside one; with ``burst = (factor, p_start,
      p_end)`` and a uniform u in ``noise``, a burst starts when u < p_start and ends when
      u < p_end.
    """
    if process == "constant":
        return mean_w
    if process == "iid":
        return lo + (hi - lo) * noise
    if process == "bursty":
        factor, p_start, p_end = burst
        in_burst = rate_w > mean_w
        return np.where(in_burst, np.where(noise < p_end, mean_w, rate_w),
                        np.where(noise < p_start, mean_w * factor, mean_w))
    decay = np.exp(-dt / reversion_s)
    step_std = std_w * np.sqrt(1.0 - decay * decay)
    nxt = mean_w + (rate_w - mean_w) * decay + step_std * noise
    return np.minimum(np.maximum(nxt, lo), hi)


def pairwise_collisions(
    pos: F, active: Bool, safe_distance_m: float
) -> tuple[Bool, NDArray[np.int64]]:
    """Eqs. (4), (14c): UAVs closer than or at D_safe.

    Args:
        pos: (B, M, 3) positions; active: (B, M) airborne UAVs (a depleted UAV has landed).
    Returns:
        (per-UAV flag (B, M): within D_safe of another, colliding pairs per environment (B,)).
    """
    b, m, _ = pos.shape
    flag = np.zeros((b, m), dtype=bool)
    pairs = np.zeros(b, dtype=np.int64)
    limit = safe_distance_m * safe_distance_m
    # A loop over the M(M-1)/2 pairs of (B,)-vectors: a (B, M, M) broadcast has an inner axis of
    # length M, which numpy walks at ~30 ns per row.
    for j in range(m):
        for k in range(j + 1, m):
            d = pos[:, j] - pos[:, k]
            close = ((d * d).sum(axis=1) <= limit) & active[:, j] & active[:, k]
            flag[:, j] |= close
            flag[:, k] |= close
            pairs += close
    return flag, pairs


def jain_fairness(energy: F) -> F:
    """Jain's index (sum E)^2 / (N sum E^2) over nodes, (B,); 1 when all nodes are empty."""
    s = energy.sum(axis=1)
    s2 = np.einsum("bn,bn->b", energy, energy)
    n = energy.shape[1]
    return np.where(s2 > 0, s * s / (n * np.maximum(s2, 1e-300)), 1.0)


def needy_distance(dist2: F, energy_j: F, alive: Bool, threshold_j: float) -> F:
    """Mean over UAVs of the ground distance to the nearest needy node (alive, below
    ``threshold_j``), m, (B,); a UAV counts 0 where no node is needy (a diagnostic, not eq. 2).

    Args:
        dist2: (B, M, N) squared UAV-node ground distances, m^2; energy_j, alive: (B, N).
    """
    needy = alive & (energy_j < threshold_j)  # (B, N)
    d2 = np.where(needy[:, None, :], dist2, np.inf).min(axis=2)  # (B, M), inf: none needy
    return np.sqrt(np.where(np.isfinite(d2), d2, 0.0)).mean(axis=1)


def nearest_depot(uav_xy: F, depots: F) -> tuple[F, F, F]:
    """Offsets to each UAV's nearest depot (docs/model.md 'Depots').

    Args:
        uav_xy: (B, M, 2 or 3) UAV positions, m; depots: (K, 2) depot ground positions, m.
    Returns:
        (dx, dy, distance), each (B, M): depot minus UAV, m; ties go to the lower depot index.
        With no depot (K = 0): offsets 0 and distance inf, so nothing is ever docked.
    """
    if depots.shape[0] == 0:
        zero = np.zeros(uav_xy.shape[:-1])
        return zero, zero.copy(), np.full(uav_xy.shape[:-1], np.inf)
    ox = depots[None, None, :, 0] - uav_xy[..., 0, None]  # (B, M, K)
    oy = depots[None, None, :, 1] - uav_xy[..., 1, None]
    d2 = ox * ox + oy * oy
    k = d2.argmin(axis=2)[..., None]
    dx = np.take_along_axis(ox, k, axis=2)[..., 0]
    dy = np.take_along_axis(oy, k, axis=2)[..., 0]
    return dx, dy, np.sqrt(np.take_along_axis(d2, k, axis=2)[..., 0])


def depot_service(battery_j: F, docked: Bool, dock_slots: NDArray[np.int64], capacity_j: float,
                  swap: bool, power_w: float, dt: float, swap_slots: int
                  ) -> tuple[F, NDArray[np.int64], F]:
    """One slot at the depots (docs/model.md 'Depots').

    ``recharge``: a docked UAV gains ``power_w * dt``, up to the capacity. ``swap``: a UAV docked
    for ``swap_slots`` consecutive slots gets a full battery (and its count restarts).

    Args:
        battery_j: (B, M) battery after the slot's spending, J; docked: (B, M) hovering within
            the depot radius; dock_slots: (B, M) consecutive docked slots before this one.
    Returns:
        (battery (B, M), dock_slots (B, M), energy added (B, M), J).
    """
    slots = np.where(docked, dock_slots + 1, 0)
    if swap:
        done = slots >= swap_slots
        new = np.where(done, capacity_j, battery_j)
        slots = np.where(done, 0, slots)
    else:
        new = np.where(docked, np.minimum(battery_j + power_w * dt, capacity_j), battery_j)
    return new, slots, new - battery_j



def random_waypoint(xy: F, goal: F, speed: F, uniforms: F, dt: float, area_m: float,
                    v_min: float, v_max: float) -> tuple[F, F, F]:
    """One slot of the random-waypoint model (Johnson and Maltz 1996), elementwise over nodes.

    A node walks straight toward its goal at its speed; one that reaches the goal within the slot
    stops there and draws its next goal uniformly in the area and its next speed uniformly in
    [v_min, v_max] (no pause).

    Args:
        xy, goal: (B, N, 2) positions and goals, m; speed: (B, N) m/s;
        uniforms: (B, N, 3) uniforms on (0, 1): goal x, goal y, speed of the next leg.
    Returns:
        (positions, goals, speeds).
    """
    off = goal - xy
    dist = np.sqrt((off * off).sum(axis=2))
    travel = speed * dt
    arrive = travel >= dist
    frac = np.where(arrive, 1.0, travel / np.maximum(dist, 1e-300))
    new = xy + off * frac[..., None]
    new = np.where(arrive[..., None], goal, new)
    next_goal = uniforms[..., :2] * area_m
    next_speed = v_min + (v_max - v_min) * uniforms[..., 2]
    return (new, np.where(arrive[..., None], next_goal, goal),
            np.where(arrive, next_speed, speed))


CHANNELS: dict[str, tuple[float, float, float, float]] = {
    "suburban": (4.88, 0.43, 0.1, 21.0),
    "urban": (9.61, 0.16, 1.0, 20.0),
    "dense_urban": (12.08, 0.11, 1.6, 23.0),
    "highrise_urban": (27.23, 0.08, 2.3, 34.0),
}
"""Al-Hourani, Kandeepan, Lardner (IEEE WCL 2014), Table I: (a, b, eta_LoS dB, eta_NLoS dB)."""

DEG_PER_RAD = 180.0 / np.pi


def los_probability(horizontal_m: F, height_m: F, a: float, b: float) -> F:
    """P_LoS = 1 / (1 + a exp(-b (theta - a))), theta the elevation angle in degrees."""
    theta = np.arctan2(height_m, horizontal_m) * DEG_PER_RAD
    return 1.0 / (1.0 + a * np.exp(-b * (theta - a)))


def channel_multiplier(p_los: F, g_los: float, g_nlos: float, u: F | None) -> F:
    """Power multiplier of the LoS/NLoS channel: the expected one (``u`` None) or a draw."""
    if u is None:
        return p_los * g_los + (1.0 - p_los) * g_nlos
    return np.where(u < p_los, g_los, g_nlos)


def harvest_logistic(p_in: F, m_w: float, a: float, b: float) -> F:
    """Boshkovska et al. (2015): Phi = (Psi - M Omega) / (1 - Omega), Psi = M / (1 + exp(-a (P -
    b))), Omega = 1 / (1 + exp(a b)), so that Phi(0) = 0 and Phi saturates at M (W)."""
    omega = 1.0 / (1.0 + np.exp(a * b))
    psi = m_w / (1.0 + np.exp(-a * (p_in - b)))
    return np.maximum((psi - m_w * omega) / (1.0 - omega), 0.0)
