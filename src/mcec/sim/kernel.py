"""A fused, compiled slot: the same model as the NumPy reference, in one pass per environment.

:meth:`mcec.sim.core.BatchedCore.step` runs either the NumPy reference (pure functions of
:mod:`mcec.sim.physics` over batched arrays, the readable specification) or this kernel, which
does the same arithmetic environment by environment, UAV by UAV, node by node, compiled by Numba.
NumPy's cost is per call (about a microsecond for each of ~150 array operations a slot), which
dominates at small batches; the kernel has no such cost. ``tests/sim/test_kernel.py`` checks the
two against each other slot by slot.

Numba is optional: without it (``sim.backend: auto``) the NumPy reference runs.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from mcec.sim.observation import HEAD_BASE, HEAD_DEPOT
from mcec.sim.rng import GOLDEN

try:
    from numba import njit, prange

    AVAILABLE = True
except ImportError:  # pragma: no cover - exercised only where numba is missing
    AVAILABLE = False

# Indices into the float parameter vector (filled by mcec.sim.params.PARAM_TABLE). V_max, the hover
# speed and the charging radius are per UAV: columns 0, 1, 2 of the (M, 3) ``uav_params`` array.
(P_DT, P_AREA, P_ZLO, P_ZHI, P_GAIN, P_PT, P_DELTA, P_ALPHA, P_CAP,
 P_P0, P_PI, P_UTIP, P_V0, P_PARASITE, P_DSAFE, P_SENSE, P_DECAY, P_STEPSTD, P_CMIN, P_CMAX,
 P_WAVG, P_LAMBDA, P_C, P_INV_L, P_INV_Z, P_INV_BATT, P_INV_T, P_RATE_KBPS, P_DEPOT_W, P_DOCK_R,
 P_SWAP_SLOTS, P_BATT, P_BURST_X, P_BURST_ON, P_BURST_OFF, P_WMIN, P_WFAIR, P_WTP,
 P_WLIFE, P_VNODE_MIN, P_VNODE_MAX, P_CH_A, P_CH_B, P_G_LOS, P_G_NLOS, P_JITTER, P_HM, P_HA,
 P_HB, P_NEEDY) = range(50)
NUM_PARAMS = 50
# Integer flags.
(I_FIXED_ALT, I_REVIVE, I_PROCESS, I_DEATH_EVENT, I_GLOBAL, I_SHARED, I_RELATIVE,
 I_TEAMMATES, I_AVG_DELTA, I_SWAP, I_MOBILE, I_CHANNEL, I_RAYLEIGH, I_LOGISTIC) = range(14)
NUM_FLAGS = 14
CHANNEL_SALT = 0xD1B54A32D192ED03
"""XORed into an episode's key for the charging-channel stream (LoS draw, fading, jitter)."""
MOBILITY_SALT = 0x5851F42D4C957F2D
"""XORed into an episode's key for the mobility stream (as mcec.sim.core uses it)."""
PROCESS_CODE = {"ou": 0, "constant": 1, "iid": 2, "bursty": 3}
# Columns of the metrics output, in SLOT_METRICS order: the kernel fills all but the safety
# filter's two (M_SAFETY, M_SAFETY + 1), which the caller fills.
NUM_METRICS = 17
M_SAFETY = 14
M_NEEDY = 16


def _mix64(x: Any) -> Any:
    """SplitMix64's output function on a uint64 (as :func:`mcec.sim.rng.mix64`)."""
    x = x ^ (x >> np.uint64(30))
    x = x * np.uint64(0xBF58476D1CE4E5B9)
    x = x ^ (x >> np.uint64(27))
    x = x * np.uint64(0x94D049BB133111EB)
    return x ^ (x >> np.uint64(31))


def _step(
    node_xy: Any, energy: Any, alive: Any, rate: Any, rate_mean: Any, uav_pos: Any,
    battery: Any, dock_slots: Any, seen_energy: Any, seen_step: Any, t: Any, key: Any,
    node_goal: Any, node_speed: Any, actions: Any, depots: Any, uav_params: Any, p: Any,
    flags: Any, obs: Any, rewards: Any, metrics: Any, targets: Any, num_chunks: int,
) -> None:
    b_n, n = energy.shape
    m = uav_pos.shape[1]
    chunk = (b_n + num_chunks - 1) // num_chunks
    for ch in prange(num_chunks):
        _step_range(ch * chunk, min(b_n, (ch + 1) * chunk), n, m, node_xy, energy, alive, rate,
                    rate_mean, uav_pos, battery, dock_slots, seen_energy, seen_step, t, key,
                    node_goal, node_speed, actions, depots, uav_params, p, flags, obs, rewards,
                    metrics, targets)


def _step_range(
    lo: int, hi: int, n: int, m: int, node_xy: Any, energy: Any, alive: Any, rate: Any,
    rate_mean: Any, uav_pos: Any, battery: Any, dock_slots: Any, seen_energy: Any,
    seen_step: Any, t: Any, key: Any, node_goal: Any, node_speed: Any, actions: Any, depots: Any,
    uav_params: Any, p: Any, flags: Any, obs: Any, rewards: Any, metrics: Any, targets: Any,
) -> None:
    dt = p[P_DT]
    new_pos = np.empty((m, 3))
    speed = np.empty(m)
    flying = np.empty(m, dtype=np.bool_)
    nearest = np.empty(m, dtype=np.int64)
    near_d = np.empty(m)
    dx = np.empty((m, n))
    dy = np.empty((m, n))
    d2 = np.empty((m, n))
    charge = np.zeros(n)
    pen = np.empty(n)
    colliding = np.empty(m, dtype=np.bool_)
    v = np.empty(3)
    dep_dx = np.empty(m)
    dep_dy = np.empty(m)
    dep_d = np.empty(m)
    docked = np.empty(m, dtype=np.bool_)
    for b in range(lo, hi):
        # -- mobile nodes (docs/model.md 'Mobile nodes'): random waypoint, counter-based draws
        if flags[I_MOBILE]:
            base3 = np.uint64(t[b]) * np.uint64(3 * n)
            k2 = key[b] ^ np.uint64(MOBILITY_SALT)
            for i in range(n):
                ox = node_goal[b, i, 0] - node_xy[b, i, 0]
                oy = node_goal[b, i, 1] - node_xy[b, i, 1]
                dist = math.sqrt(ox * ox + oy * oy)
                travel = node_speed[b, i] * dt
                if travel >= dist:
                    node_xy[b, i, 0] = node_goal[b, i, 0]
                    node_xy[b, i, 1] = node_goal[b, i, 1]
                    for c in range(3):
                        counter = base3 + np.uint64(3 * i + c + 1)
                        h = _mix64_jit(k2 + counter * np.uint64(GOLDEN))
                        u = (float(h >> np.uint64(11)) + 0.5) * (1.0 / 9007199254740992.0)
                        if c < 2:
                            node_goal[b, i, c] = u * p[P_AREA]
                        else:
                            node_speed[b, i] = p[P_VNODE_MIN] + (p[P_VNODE_MAX]
                                                                 - p[P_VNODE_MIN]) * u
                else:
                    f = travel / max(dist, 1e-300)
                    node_xy[b, i, 0] = node_xy[b, i, 0] + ox * f
                    node_xy[b, i, 1] = node_xy[b, i, 1] + oy * f
        # -- move: eqs. (5), (6), (12), (13)
        for j in range(m):
            flying[j] = battery[b, j] > 0.0
            for c in range(3):
                v[c] = min(max(actions[b, j, c], -1.0), 1.0) * uav_params[j, 0]
            if flags[I_FIXED_ALT]:
                v[2] = 0.0
            sp = math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])
            scale = min(1.0, uav_params[j, 0] / max(sp, 1e-12))
            sq = 0.0
            for c in range(3):
                vc = v[c] * scale if flying[j] else 0.0
                q = uav_pos[b, j, c] + vc * dt
                lo_c, hi_c = (0.0, p[P_AREA]) if c < 2 else (p[P_ZLO], p[P_ZHI])
                q = min(max(q, lo_c), hi_c)
                new_pos[j, c] = q
                disp = q - uav_pos[b, j, c]
                sq += disp * disp
            speed[j] = math.sqrt(sq) * (1.0 / dt)
            for c in range(3):
                uav_pos[b, j, c] = new_pos[j, c]
        # -- charging: eq. (1), one-to-one (section 3.1)
        # needy nodes (alive, below the request threshold) cost 0, others inf: a branch-free min
        for i in range(n):
            pen[i] = 0.0 if alive[b, i] and energy[b, i] < p[P_NEEDY] else np.inf
        needy_sum = 0.0
        for j in range(m):
            best = np.inf
            arg = 0
            needy = np.inf
            for i in range(n):
                ox = node_xy[b, i, 0] - uav_pos[b, j, 0]
                oy = node_xy[b, i, 1] - uav_pos[b, j, 1]
                dx[j, i] = ox
                dy[j, i] = oy
                dd = ox * ox + oy * oy
                d2[j, i] = dd
                if dd < best:
                    best = dd
                    arg = i
                needy = min(needy, dd + pen[i])
            if needy < np.inf:
                needy_sum += math.sqrt(needy)
            nearest[j] = arg
            near_d[j] = math.sqrt(best)
            i = arg
            ok = near_d[j] <= uav_params[j, 2] and flying[j] and speed[j] <= uav_params[j, 1]
            ok = ok and (alive[b, i] or flags[I_REVIVE]) and energy[b, i] < p[P_CAP]
            targets[b, j] = arg if ok else -1
        for j in range(m):
            for k in range(j + 1, m):
                tj, tk = targets[b, j], targets[b, k]
                if tj >= 0 and tj == tk:
                    if near_d[k] < near_d[j]:
                        targets[b, j] = -1
                    else:
                        targets[b, k] = -1
        for i in range(n):
            charge[i] = 0.0
        n_charging = 0
        transmitted = 0.0
        spent_sum = 0.0
        added_sum = 0.0
        for j in range(m):
            # UAV battery: propulsion (Zeng et al. 2019) + transmitter; a battery that runs dry
            # within the slot powers only that fraction of it, charging too.
            vs = speed[j]
            v2 = vs * vs
            # nearest depot (docs/model.md 'Depots'), ties to the lower index; a UAV hovering
            # within its radius has landed on it: no propulsion power
            best = np.inf
            for k in range(depots.shape[0]):
                ox = depots[k, 0] - uav_pos[b, j, 0]
                oy = depots[k, 1] - uav_pos[b, j, 1]
                dd = ox * ox + oy * oy
                if dd < best:
                    best = dd
                    dep_dx[j] = ox
                    dep_dy[j] = oy
            dep_d[j] = math.sqrt(best)
            docked[j] = dep_d[j] <= p[P_DOCK_R] and speed[j] <= uav_params[j, 1]
            if docked[j]:
                power = 0.0
            else:
                blade = p[P_P0] * (1.0 + 3.0 * v2 / p[P_UTIP] ** 2)
                induced = p[P_PI] * math.sqrt(
                    math.sqrt(1.0 + v2 * v2 / (4.0 * p[P_V0] ** 4)) - v2 / (2.0 * p[P_V0] ** 2)
                )
                power = blade + induced + p[P_PARASITE] * v2 * vs
            if targets[b, j] >= 0:
                power += p[P_PT]
            cost = power * dt * (1.0 if flying[j] else 0.0)
            spent = min(cost, battery[b, j])
            powered = spent / max(cost, 1e-300) if cost > 0.0 else 0.0
            battery[b, j] = battery[b, j] - spent
            spent_sum += spent
            # depot service
            dock_slots[b, j] = dock_slots[b, j] + 1 if docked[j] else 0
            old = battery[b, j]
            if flags[I_SWAP]:
                if dock_slots[b, j] >= p[P_SWAP_SLOTS]:
                    battery[b, j] = p[P_BATT]
                    dock_slots[b, j] = 0
            elif docked[j]:
                battery[b, j] = min(battery[b, j] + p[P_DEPOT_W] * dt, p[P_BATT])
            added_sum += battery[b, j] - old
            if targets[b, j] >= 0:
                p_r = _charging_power(j, near_d[j], dx[j, targets[b, j]],
                                      dy[j, targets[b, j]], uav_pos[b, j, 2], t[b], key[b], m,
                                      p, flags)
                charge[targets[b, j]] = p_r * dt * powered
                n_charging += 1
                transmitted += powered
        # -- node energy and deaths: eq. (3)
        newly_dead = 0
        alive_n = 0
        stored_sum = 0.0
        before = 0.0
        for i in range(n):
            before += energy[b, i]
            active = alive[b, i] or flags[I_REVIVE]
            was = alive[b, i]
            gross = energy[b, i] + charge[i] - rate[b, i] * dt
            new = min(max(gross, 0.0), p[P_CAP])
            if active:
                overflow = max(gross - p[P_CAP], 0.0)
                stored_sum += charge[i] - min(overflow, charge[i])
            else:
                new = 0.0
            energy[b, i] = new
            alive[b, i] = new > 0.0
            if alive[b, i]:
                alive_n += 1
            elif was:
                newly_dead += 1
        # -- next slot's consumption rate (section 5.1), counter-based noise (mcec.sim.rng)
        t[b] += 1
        base = np.uint64(t[b]) * np.uint64(n)
        for i in range(n):
            if flags[I_PROCESS] == 1:
                rate[b, i] = rate_mean[b, i]
                continue
            counter = base + np.uint64(i + 1)
            h = _mix64_jit(key[b] + counter * np.uint64(GOLDEN))
            u = (float(h >> np.uint64(11)) + 0.5) * (1.0 / 9007199254740992.0)
            if flags[I_PROCESS] == 2:
                rate[b, i] = p[P_CMIN] + (p[P_CMAX] - p[P_CMIN]) * u
            elif flags[I_PROCESS] == 3:
                mu = rate_mean[b, i]
                if rate[b, i] > mu:
                    if u < p[P_BURST_OFF]:
                        rate[b, i] = mu
                elif u < p[P_BURST_ON]:
                    rate[b, i] = mu * p[P_BURST_X]
                else:
                    rate[b, i] = mu
            else:
                xi = (u - 0.5) * math.sqrt(12.0)
                mu = rate_mean[b, i]
                nxt = mu + (rate[b, i] - mu) * p[P_DECAY] + p[P_STEPSTD] * xi
                rate[b, i] = min(max(nxt, p[P_CMIN]), p[P_CMAX])
        # -- collisions: eqs. (4), (14c)
        pairs = 0
        depleted = 0
        stranded = 0
        for j in range(m):
            colliding[j] = False
        for j in range(m):
            if not battery[b, j] > 0.0:
                depleted += 1
                if dep_d[j] > p[P_DOCK_R]:
                    stranded += 1
                continue
            if docked[j]:
                continue
            for k in range(j + 1, m):
                if not battery[b, k] > 0.0 or docked[k]:
                    continue
                sq = 0.0
                for c in range(3):
                    dd = uav_pos[b, j, c] - uav_pos[b, k, c]
                    sq += dd * dd
                if sq <= p[P_DSAFE] * p[P_DSAFE]:
                    colliding[j] = True
                    colliding[k] = True
                    pairs += 1
        # -- sensing (eq. 11): exact readings within the sensing radius
        r2 = p[P_SENSE] * p[P_SENSE]
        for j in range(m):
            jm = 0 if flags[I_SHARED] else j
            for i in range(n):
                if d2[j, i] <= r2:
                    seen_energy[b, jm, i] = energy[b, i]
                    seen_step[b, jm, i] = t[b]
        # -- metrics and reward: eq. (14)
        s1 = 0.0
        s2 = 0.0
        emin = np.inf
        for i in range(n):
            e = energy[b, i]
            s1 += e
            s2 += e * e
            emin = min(emin, e)
        mean_e = s1 * (1.0 / n)
        dead = n - alive_n
        count = newly_dead if flags[I_DEATH_EVENT] else dead
        avg_term = mean_e - before * (1.0 / n) if flags[I_AVG_DELTA] else mean_e
        team = p[P_WAVG] * (avg_term * (1.0 / p[P_CAP])) - p[P_LAMBDA] * count
        jain = s1 * s1 / (n * s2) if s2 > 0 else 1.0
        team = (team + p[P_WMIN] * (emin * (1.0 / p[P_CAP])) + p[P_WFAIR] * jain
                + p[P_WTP] * (alive_n * (1.0 / n)) + p[P_WLIFE] * (1.0 if dead == 0 else 0.0))
        for j in range(m):
            rewards[b, j] = team - (p[P_C] if colliding[j] else 0.0)
        metrics[b, 0] = mean_e
        metrics[b, 1] = emin
        metrics[b, 2] = dead
        metrics[b, 3] = alive_n * (1.0 / n)
        metrics[b, 4] = alive_n * p[P_RATE_KBPS]
        metrics[b, 5] = pairs
        metrics[b, 6] = stored_sum
        metrics[b, 7] = p[P_PT] * dt * transmitted
        metrics[b, 8] = spent_sum
        metrics[b, 9] = n_charging
        metrics[b, 10] = depleted
        metrics[b, 11] = jain
        metrics[b, 12] = added_sum
        metrics[b, 13] = stranded
        metrics[b, M_NEEDY] = needy_sum * (1.0 / m)
        # -- observation (eq. 11); layout of mcec.sim.observation.observation_dim
        H = HEAD_DEPOT if depots.shape[0] > 0 else HEAD_BASE
        for j in range(m):
            jm = 0 if flags[I_SHARED] else j
            obs[b, j, 0] = uav_pos[b, j, 0] * p[P_INV_L]
            obs[b, j, 1] = uav_pos[b, j, 1] * p[P_INV_L]
            obs[b, j, 2] = uav_pos[b, j, 2] * p[P_INV_Z]
            obs[b, j, 3] = battery[b, j] * p[P_INV_BATT]
            if H == HEAD_DEPOT:
                obs[b, j, 4] = dep_dx[j] * p[P_INV_L]
                obs[b, j, 5] = dep_dy[j] * p[P_INV_L]
                obs[b, j, 6] = dep_d[j] * (p[P_INV_L] * 0.7071067811865476)
            for i in range(n):
                if flags[I_GLOBAL]:
                    obs[b, j, H + i] = energy[b, i] * (1.0 / p[P_CAP])
                    obs[b, j, H + n + i] = 0.0
                else:
                    obs[b, j, H + i] = seen_energy[b, jm, i] * (1.0 / p[P_CAP])
                    age = (t[b] - seen_step[b, jm, i]) * p[P_INV_T]
                    obs[b, j, H + n + i] = min(age, 1.0)
                if flags[I_RELATIVE]:
                    obs[b, j, H + 2 * n + i] = dx[j, i] * p[P_INV_L]
                    obs[b, j, H + 3 * n + i] = dy[j, i] * p[P_INV_L]
                else:
                    obs[b, j, H + 2 * n + i] = node_xy[b, i, 0] * p[P_INV_L]
                    obs[b, j, H + 3 * n + i] = node_xy[b, i, 1] * p[P_INV_L]
            if flags[I_TEAMMATES]:
                col = H + 4 * n
                for k in range(m):
                    if k != j:
                        obs[b, j, col] = (uav_pos[b, k, 0] - uav_pos[b, j, 0]) * p[P_INV_L]
                        obs[b, j, col + 1] = (uav_pos[b, k, 1] - uav_pos[b, j, 1]) * p[P_INV_L]
                        col += 2


def _charging_power(j: int, near_d: float, ox: float, oy: float, z: float, t: Any,
                    key: Any, m: int, p: Any, flags: Any) -> float:
    """As :meth:`mcec.sim.core.BatchedCore._charging_power`, for one UAV."""
    u = np.zeros(4)
    if p[P_JITTER] > 0.0 or flags[I_RAYLEIGH] or flags[I_CHANNEL] == 2:
        k2 = key ^ np.uint64(CHANNEL_SALT)
        base = np.uint64(t) * np.uint64(4 * m)
        for c in range(4):
            counter = base + np.uint64(4 * j + c + 1)
            h = _mix64_jit(k2 + counter * np.uint64(GOLDEN))
            u[c] = (float(h >> np.uint64(11)) + 0.5) * (1.0 / 9007199254740992.0)
    d_h = near_d
    if p[P_JITTER] > 0.0:
        jx = ox + (u[2] - 0.5) * (math.sqrt(12.0) * p[P_JITTER])
        jy = oy + (u[3] - 0.5) * (math.sqrt(12.0) * p[P_JITTER])
        d_h = math.sqrt(jx * jx + jy * jy)
    d3 = math.sqrt(d_h * d_h + z * z)
    p_r = p[P_GAIN] * p[P_PT] / (d3 + p[P_DELTA]) ** p[P_ALPHA]
    if flags[I_CHANNEL] > 0:
        theta = math.atan2(z, d_h) * (180.0 / math.pi)
        p_los = 1.0 / (1.0 + p[P_CH_A] * math.exp(-p[P_CH_B] * (theta - p[P_CH_A])))
        if flags[I_CHANNEL] == 1:
            p_r = p_r * (p_los * p[P_G_LOS] + (1.0 - p_los) * p[P_G_NLOS])
        else:
            p_r = p_r * (p[P_G_LOS] if u[0] < p_los else p[P_G_NLOS])
    if flags[I_RAYLEIGH]:
        p_r = p_r * -math.log(u[1])
    p_r = min(p_r, p[P_PT])  # received <= transmitted (see mcec.sim.power.charging_power)
    if flags[I_LOGISTIC]:
        omega = 1.0 / (1.0 + math.exp(p[P_HA] * p[P_HB]))
        psi = p[P_HM] / (1.0 + math.exp(-p[P_HA] * (p_r - p[P_HB])))
        p_r = max((psi - p[P_HM] * omega) / (1.0 - omega), 0.0)
    return p_r


PARALLEL_MIN_ENVS = 256
"""Batches at least this large run the kernel in chunks on all of Numba's threads."""

_mix64_jit: Any = _mix64
step_serial: Any = None
step_parallel: Any = None
if AVAILABLE:
    _mix64_jit = njit(cache=True, nogil=True)(_mix64)
    _charging_power = njit(cache=True, nogil=True)(_charging_power)
    _step_range = njit(cache=True, nogil=True)(_step_range)
    step_serial = njit(cache=True, nogil=True)(_step)
    step_parallel = njit(cache=True, nogil=True, parallel=True)(_step)


def step_kernel(*args: Any) -> None:
    """Run the fused slot over all environments (arguments as :func:`_step`, less the chunks)."""
    import numba

    b = args[1].shape[0]
    threads = numba.get_num_threads() if b >= PARALLEL_MIN_ENVS else 1  # ~4 us: skip when small
    if threads > 1:
        step_parallel(*args, threads)
    else:
        step_serial(*args, 1)
