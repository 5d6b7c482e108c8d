"""The batched BSSN simulator: orchestrates the pure functions of :mod:`mcec.sim.physics`.

B independent environments step at once. There is no Python loop over environments, nodes or UAVs
in :meth:`BatchedCore.step`; :meth:`BatchedCore.reset` loops over the environments being reset,
because each owns a ``numpy.random.Generator``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np
from numpy.typing import NDArray

from mcec.config.schema import EnvConfig
from mcec.sim import kernel, physics, safety
from mcec.sim.information import Knowledge
from mcec.sim.metrics import (  # the metric names are re-exported: the core's interface
    EPISODE_METRICS,
    INT_METRICS,
    SHIELD_COLS,
    SLOT_METRICS,
    EpisodeSums,
)
from mcec.sim.observation import (
    global_state,
    never_seen,
    observation_dim,
    observe,
    sense,
    state_dim,
)
from mcec.sim.params import derive, kernel_vectors
from mcec.sim.power import charging_power
from mcec.sim.reward import rewards
from mcec.sim.rng import counter_innovation, counter_uniform
from mcec.sim.state import EnvState

__all__ = ["EPISODE_METRICS", "INT_METRICS", "SLOT_METRICS", "BatchedCore", "StepResult",
           "resolve_backend"]

MOBILITY_SALT = np.uint64(kernel.MOBILITY_SALT)

@dataclass(frozen=True)
class StepResult:
    obs: NDArray[np.float32]  # (B, M, obs_dim)
    rewards: NDArray[np.float64]  # (B, M)
    terminated: NDArray[np.bool_]  # (B,) every node dead and revival off: nothing left to do
    truncated: NDArray[np.bool_]  # (B,) the T-slot limit
    metrics: dict[str, NDArray[Any]]  # SLOT_METRICS, each (B,)
    targets: NDArray[np.int64]  # (B, M) node each UAV charged in the slot, -1 for none
    metric_rows: NDArray[np.float64]  # (B, len(SLOT_METRICS)) the same metrics as one array


Backend = Literal["auto", "numpy", "numba"]


def resolve_backend(backend: str) -> Literal["numpy", "numba"]:
    """``auto`` is the compiled kernel where Numba is installed, else the NumPy reference."""
    if backend == "auto":
        return "numba" if kernel.AVAILABLE else "numpy"
    if backend == "numba" and not kernel.AVAILABLE:
        raise ValueError("backend='numba' needs the numba package (pip install 'mcec[fast]')")
    if backend not in ("numpy", "numba"):
        raise ValueError(f"backend must be 'auto', 'numpy' or 'numba', got {backend!r}")
    return "numba" if backend == "numba" else "numpy"


class BatchedCore:
    """B environments of one :class:`EnvConfig`.

    Seeding: environment b is seeded with ``seeds[b]``; its episodes (the first and every later
    one) are drawn from ``numpy.random.default_rng(seeds[b])``, so the same seeds give the same
    episodes whatever the batch size.

    Backend: ``numpy`` steps with the pure functions of :mod:`mcec.sim.physics` (the reference);
    ``numba`` with the fused kernel of :mod:`mcec.sim.kernel`, which computes the same model and
    agrees with the reference to rounding (checked slot by slot in the tests).
    """

    def __init__(self, cfg: EnvConfig, num_envs: int, backend: Backend = "auto") -> None:
        if num_envs < 1:
            raise ValueError(f"num_envs must be >= 1, got {num_envs}")
        self.cfg = cfg
        self.num_envs = num_envs
        self.backend = resolve_backend(backend)
        sc = cfg.scenario
        self.n, self.m = sc.num_nodes, sc.num_uavs
        self.obs_dim = observation_dim(cfg)
        self.state_dim = state_dim(cfg)
        self._memory_m = 1 if cfg.observation.share_memory else self.m
        self.params = derive(cfg)  # derived once: the reference step, the shield, the kernel
        d = self.params
        self._fixed_alt, self._z_lo, self._z_hi = d.fixed_altitude, d.z_lo, d.z_hi
        self._gain, self._depots, self._swap_slots = d.gain, d.depots, d.swap_slots
        self._vmax, self._hover_speed, self._radius = d.vmax, d.hover_speed, d.radius
        self._needy_j, self._prop = d.needy_j, d.prop
        self._uav_params = d.uav_params
        self._fixed_layout = (
            np.random.default_rng(sc.layout_seed).uniform(0.0, sc.area_size_m, size=(self.n, 2))
            if sc.layout == "fixed" else None
        )
        self._start = self._start_positions()
        self.state = EnvState.zeros(num_envs, self.n, self.m, self._memory_m)
        self._rows = np.arange(num_envs)[:, None]
        self._cols = np.arange(self.m)[None, :]
        self._rngs = [np.random.default_rng() for _ in range(num_envs)]  # until seed() is called
        self._params, self._flags = kernel_vectors(cfg, self.params)
        self.knowledge = Knowledge(cfg, num_envs)
        self.episode = EpisodeSums(num_envs)

    # ----------------------------------------------------------------------------- reset
    def _start_positions(self) -> NDArray[np.float64]:
        """(M, 3): a ring around the centre whose neighbours are ``start_spacing_m`` apart."""
        sc, uc = self.cfg.scenario, self.cfg.uav
        c = sc.area_size_m / 2.0
        pos = np.tile([c, c, uc.altitude_m], (self.m, 1))
        if self.m > 1 and uc.start_spacing_m > 0:
            radius = uc.start_spacing_m / (2.0 * math.sin(math.pi / self.m))
            ang = 2.0 * math.pi * np.arange(self.m) / self.m
            pos[:, 0] += radius * np.cos(ang)
            pos[:, 1] += radius * np.sin(ang)
        return pos

    def seed(self, seeds: list[int | None], mask: NDArray[np.bool_] | None = None) -> None:
        """Give environment b its own generator, ``default_rng(seeds[b])`` (None: fresh entropy),
        for every b (or every b where ``mask`` is True)."""
        if len(seeds) != self.num_envs:
            raise ValueError(f"expected {self.num_envs} seeds, got {len(seeds)}")
        if mask is None:
            self._rngs = [np.random.default_rng(s) for s in seeds]
        else:
            for b in np.flatnonzero(mask):
                self._rngs[b] = np.random.default_rng(seeds[b])

    def reset(self, mask: NDArray[np.bool_] | None = None) -> None:
        """Start a new episode in every environment where ``mask`` is True (all by default)."""
        if mask is None:
            mask = np.ones(self.num_envs, dtype=bool)
        sc, nc = self.cfg.scenario, self.cfg.nodes
        s = self.state
        for b in np.flatnonzero(mask):
            rng = self._rngs[b]
            if self._fixed_layout is None:
                s.node_xy[b] = rng.uniform(0.0, sc.area_size_m, size=(self.n, 2))
            else:
                s.node_xy[b] = self._fixed_layout
            s.energy[b] = rng.uniform(nc.initial_energy_min_j, nc.initial_energy_max_j, self.n)
            s.rate_mean[b] = rng.uniform(nc.consumption_min_w, nc.consumption_max_w, self.n)
            s.key[b] = rng.integers(0, 2**64, dtype=np.uint64)
            if nc.mobility == "random_waypoint":  # drawn only then: static episodes unchanged
                s.node_goal[b] = rng.uniform(0.0, sc.area_size_m, size=(self.n, 2))
                s.node_speed[b] = rng.uniform(nc.speed_min_mps, nc.speed_max_mps, self.n)
        s.rate[mask] = s.rate_mean[mask]
        s.alive[mask] = s.energy[mask] > 0.0
        s.uav_pos[mask] = self._start
        s.battery[mask] = self.cfg.uav.battery_j
        s.dock_slots[mask] = 0
        s.t[mask] = 0
        s.seen_step[mask] = never_seen(self.cfg)
        s.seen_energy[mask] = 0.0
        sub = s.select(np.flatnonzero(mask))
        dx, dy = physics.ground_offsets(sub.uav_pos, sub.node_xy[..., 0], sub.node_xy[..., 1])
        sense(sub, dx * dx + dy * dy, self.cfg.observation.sensing_radius_m, self._memory_m == 1)
        s.seen_energy[mask], s.seen_step[mask] = sub.seen_energy, sub.seen_step
        self.knowledge.reset(s, mask)
        self.episode.reset(mask)

    # ----------------------------------------------------------------------------- step
    def step(self, actions: NDArray[np.float64]) -> StepResult:
        """Advance every environment by one slot of ``scenario.slot_s`` seconds (see
        :meth:`step_reference` for the order of events)."""
        shield = self.shield(actions) if self.cfg.safety.filter else None
        if shield is not None:
            actions = shield[0]
        if self.backend == "numpy":
            return self.step_reference(actions, shield)
        s, b, m = self.state, self.num_envs, self.m
        obs = np.empty((b, m, self.obs_dim), dtype=np.float32)
        r = np.empty((b, m))
        mt = np.zeros((b, len(SLOT_METRICS)))
        targets = np.empty((b, m), dtype=np.int64)
        kernel.step_kernel(
            s.node_xy, s.energy, s.alive, s.rate, s.rate_mean, s.uav_pos, s.battery,
            s.dock_slots, s.seen_energy, s.seen_step, s.t, s.key, s.node_goal, s.node_speed,
            np.ascontiguousarray(actions, np.float64), self._depots, self._uav_params,
            self._params, self._flags, obs, r, mt, targets,
        )
        if shield is not None:
            mt[:, SHIELD_COLS[0]] = shield[1].sum(axis=1)
            mt[:, SHIELD_COLS[1]] = shield[2]
        metrics: dict[str, NDArray[Any]] = dict(zip(SLOT_METRICS, mt.T, strict=True))
        for k in INT_METRICS:
            metrics[k] = metrics[k].astype(np.int64)
        self.episode.add(r, mt, self.state.t)
        if self.knowledge.reports:
            self.knowledge.after_step(s)
            obs = observe(s, self.cfg)
        alive_n = self.n - metrics["dead_nodes"]
        terminated = (alive_n == 0) & (not self.cfg.nodes.revive_on_charge)
        truncated = (s.t >= self.cfg.scenario.episode_steps) & ~terminated
        return StepResult(obs, r, terminated, truncated, metrics, targets, mt)

    def shield(self, actions: NDArray[np.float64]
               ) -> tuple[NDArray[np.float64], NDArray[np.bool_], NDArray[np.int64]]:
        """The safety filter on normalized actions (:func:`mcec.sim.safety.shield`)."""
        return safety.shield(self.state, self.cfg, actions, self.params)

    def step_reference(
        self, actions: NDArray[np.float64],
        shield: tuple[NDArray[np.float64], NDArray[np.bool_], NDArray[np.int64]] | None = None,
    ) -> StepResult:
        """Advance every environment by one slot of ``scenario.slot_s`` seconds.

        Order within a slot: mobile nodes walk (if enabled), UAVs move (eqs. 5, 6, 13), charge
        at the new position (eq. 1, section 3.1), node energy and deaths (eq. 3), UAV battery
        (propulsion + transmit), depot service, consumption rate of the next slot, collisions
        (eq. 4), sensing, reward (eq. 14).

        Args:
            actions: (B, M, 3) finite normalized velocities (eq. 12); values outside [-1, 1] are
                clipped. Validation is the callers' (see :mod:`mcec.envs.vector`).
        """
        cfg, s = self.cfg, self.state
        sc, nc, cc, uc = cfg.scenario, cfg.nodes, cfg.charging, cfg.uav
        dt, n = sc.slot_s, self.n
        flying = s.battery > 0.0  # (B, M)
        if nc.mobility == "random_waypoint":
            u = counter_uniform(s.key ^ MOBILITY_SALT, s.t, 3 * n).reshape(-1, n, 3)
            s.node_xy, s.node_goal, s.node_speed = physics.random_waypoint(
                s.node_xy, s.node_goal, s.node_speed, u, dt, sc.area_size_m, nc.speed_min_mps,
                nc.speed_max_mps)

        a = np.maximum(np.minimum(actions, 1.0), -1.0)
        vel = physics.commanded_velocity(a, self._vmax, self._fixed_alt)
        vel *= flying[..., None]
        old = s.uav_pos
        s.uav_pos = physics.move(old, vel, dt, sc.area_size_m, self._z_lo, self._z_hi)
        disp = s.uav_pos - old
        speed = np.sqrt((disp * disp).sum(axis=2)) * (1.0 / dt)

        node_x = np.ascontiguousarray(s.node_xy[..., 0])  # contiguous rows: see ground_offsets
        node_y = np.ascontiguousarray(s.node_xy[..., 1])
        dx, dy = physics.ground_offsets(s.uav_pos, node_x, node_y)  # (B, M, N)
        dist2 = dx * dx + dy * dy
        nearest = dist2.argmin(axis=2)  # (B, M)
        rows = self._rows
        near_d = np.sqrt(dist2[rows, self._cols, nearest])
        near_e = s.energy[rows, nearest]
        needy_d = physics.needy_distance(dist2, s.energy, s.alive, self._needy_j)
        takes = s.alive[rows, nearest] | nc.revive_on_charge
        ok = (near_d <= self._radius) & flying & (speed <= self._hover_speed)
        ok &= takes & (near_e < nc.capacitor_j)
        target = physics.assign_charging(nearest, near_d, ok)  # (B, M)
        charging = target >= 0
        p_r = charging_power(s, cfg, self._gain, near_d, dx[rows, self._cols, nearest],
                                   dy[rows, self._cols, nearest])
        # A UAV hovering within a depot's radius has landed on it: no propulsion power.
        ddx, ddy, depot_d = physics.nearest_depot(s.uav_pos, self._depots)
        docked = (depot_d <= cfg.depots.radius_m) & (speed <= self._hover_speed)
        power = (physics.propulsion_power(speed, **self._prop) * ~docked
                 + cc.transmit_power_w * charging)
        cost = power * dt * flying
        spent = np.minimum(cost, s.battery)
        # A battery that runs dry within the slot powers only that fraction of it, charging too.
        powered = np.where(cost > 0.0, spent / np.maximum(cost, 1e-300), 0.0)
        # Scatter each winner's energy onto its node; non-chargers write to a spare column N.
        buf = np.zeros((self.num_envs, n + 1))
        buf[rows, np.where(charging, target, n)] = p_r * dt * powered
        charge = buf[:, :n]

        was_alive = s.alive
        mean_before = s.energy.mean(axis=1)
        s.energy, s.alive, stored = physics.node_energy_update(
            s.energy, s.alive, charge, s.rate, dt, nc.capacitor_j, nc.revive_on_charge
        )
        alive_n = s.alive.sum(axis=1)
        newly_dead = was_alive.sum(axis=1) - alive_n if not nc.revive_on_charge else (
            (was_alive & ~s.alive).sum(axis=1)
        )
        dead = n - alive_n
        s.battery = s.battery - spent
        s.battery, s.dock_slots, added = physics.depot_service(
            s.battery, docked, s.dock_slots, uc.battery_j, cfg.depots.mode == "swap",
            cfg.depots.recharge_power_w, dt, self._swap_slots)

        s.t = s.t + 1
        s.rate = self._next_rate()

        airborne = s.battery > 0.0
        # Landed UAVs (empty, or docked on a depot's pads) are out of the collision check.
        colliding, pairs = physics.pairwise_collisions(s.uav_pos, airborne & ~docked,
                                                       uc.safe_distance_m)
        sense(s, dist2, cfg.observation.sensing_radius_m, self._memory_m == 1)

        mean_e = s.energy.mean(axis=1)  # row by row: the same result whatever the batch
        avg_term = mean_e - mean_before if cfg.reward.avg_mode == "delta" else mean_e
        e_min, jain = s.energy.min(axis=1), physics.jain_fairness(s.energy)
        extra = (e_min * (1.0 / nc.capacitor_j), jain, alive_n * (1.0 / n))
        r = rewards(avg_term * (1.0 / nc.capacitor_j), newly_dead, dead, colliding, cfg.reward,
                    extra)
        n_charging = charging.sum(axis=1)
        metrics: dict[str, NDArray[Any]] = {
            "avg_residual_energy_j": mean_e,
            "min_residual_energy_j": e_min,
            "dead_nodes": dead,
            "survival_rate": alive_n * (1.0 / n),
            "throughput_kbps": alive_n * nc.data_rate_kbps,
            "collisions": pairs,
            "energy_delivered_j": stored.sum(axis=1),
            "energy_transmitted_j": (cc.transmit_power_w * dt) * (charging * powered).sum(axis=1),
            "uav_energy_spent_j": spent.sum(axis=1),
            "charging_uavs": n_charging,
            "depleted_uavs": self.m - airborne.sum(axis=1),
            "jain_fairness": jain,
            "depot_energy_j": added.sum(axis=1),
            "stranded_uavs": (~airborne & (depot_d > cfg.depots.radius_m)).sum(axis=1),
            "safety_interventions": (np.zeros(self.num_envs, dtype=np.int64) if shield is None
                                     else shield[1].sum(axis=1)),
            "safety_infeasible": (np.zeros(self.num_envs, dtype=np.int64) if shield is None
                                  else shield[2]),
            "needy_distance_m": needy_d,
        }
        metric_rows = np.stack(
            [np.asarray(metrics[k], dtype=np.float64) for k in SLOT_METRICS], axis=1
        ).astype(np.float64)
        self.episode.add(r, metric_rows, self.state.t)
        terminated = (alive_n == 0) & (not nc.revive_on_charge)
        truncated = (s.t >= sc.episode_steps) & ~terminated
        self.knowledge.after_step(s)
        obs = observe(s, cfg, dx, dy, (ddx, ddy, depot_d))
        return StepResult(obs, r, terminated, truncated, metrics, target, metric_rows)

    def _next_rate(self) -> NDArray[np.float64]:
        nc, s = self.cfg.nodes, self.state
        if nc.consumption_process == "constant":
            return s.rate_mean.copy()
        if nc.consumption_process in ("iid", "bursty"):
            noise = counter_uniform(s.key, s.t, self.n)
        else:
            noise = counter_innovation(s.key, s.t, self.n)
        return physics.consumption_step(
            s.rate, s.rate_mean, noise, nc.consumption_process, self.cfg.scenario.slot_s,
            nc.consumption_reversion_s, nc.consumption_std_w, nc.consumption_min_w,
            nc.consumption_max_w, (nc.burst_factor, nc.burst_start_prob, 1.0 / nc.burst_mean_slots),
        )

    # ----------------------------------------------------------------------------- metrics
    def episode_summary(self, metrics: dict[str, NDArray[Any]]) -> dict[str, NDArray[np.float64]]:
        """Episode metrics so far, (B,) each (:data:`EPISODE_METRICS`,
        :meth:`mcec.sim.metrics.EpisodeSums.summary`)."""
        return self.episode.summary(metrics, self.state.t, self.cfg.scenario.slot_s)

    # ----------------------------------------------------------------------------- views
    def observations(self) -> NDArray[np.float32]:
        """(B, M, obs_dim) current observations (eq. 11)."""
        return observe(self.state, self.cfg)

    def controller_state(self) -> EnvState:
        """The state as heuristics may read it under ``cfg.information`` (see
        :meth:`mcec.sim.information.Knowledge.view`); the true state under ``global``."""
        return self.knowledge.view(self.state)

    def global_state(self) -> NDArray[np.float32]:
        """(B, state_dim) global state for centralized critics (eqs. 8-10)."""
        return global_state(self.state, self.cfg)
