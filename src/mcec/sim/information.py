"""Information models: what controllers may know about the nodes (docs/model.md 'Information
models').

- ``global``: the paper's setting. Heuristics read the true state; learned actors read their
  observation (eq. 11), as configured under ``observation``.
- ``requests``: the on-demand model of the charging literature. A node reports its energy in the
  slot it falls below ``request_threshold * E_cap`` (and again after it has been charged above it
  and falls again); a UAV that senses a node reads it (a visit). Reports arrive after
  ``report_delay_slots`` and are lost with probability ``report_loss``. Arrived reports are written
  into every UAV's memory, so the actors' observations carry them.
- ``local``: only what the UAVs sense.

Under ``requests`` and ``local`` heuristics read :meth:`Knowledge.view`: node energies estimated
from the team's latest readings (a reading ages at the middle of the configured consumption range),
node positions (the deployment map) and the UAVs' own positions and batteries.
"""

from __future__ import annotations

import dataclasses

import numpy as np
from numpy.typing import NDArray

from mcec.config.schema import EnvConfig
from mcec.sim.rng import counter_uniform
from mcec.sim.state import EnvState

LOSS_SALT = np.uint64(0xA5A5_5A5A_C3C3_3C3C)
"""XORed into an episode's key: report losses draw from a stream apart from consumption's."""


def assumed_drain_j_per_slot(cfg: EnvConfig) -> float:
    """What an estimate assumes a node loses per slot, J: the middle of the consumption range
    times the slot length (consumption rates are not known to the controllers)."""
    nc = cfg.nodes
    return 0.5 * (nc.consumption_min_w + nc.consumption_max_w) * cfg.scenario.slot_s


class Knowledge:
    """The information model of B environments (one instance per :class:`BatchedCore`)."""

    def __init__(self, cfg: EnvConfig, num_envs: int) -> None:
        ic, nc = cfg.information, cfg.nodes
        self.cfg = cfg
        self.model = ic.model
        n = cfg.scenario.num_nodes
        self._threshold_j = ic.request_threshold * nc.capacitor_j
        self._slots = ic.report_delay_slots + 1
        self._armed = np.zeros((num_envs, n), dtype=bool)
        self._pending = np.zeros((num_envs, self._slots, n), dtype=bool)
        self._pending_e = np.zeros((num_envs, self._slots, n))
        self._pending_t = np.zeros((num_envs, self._slots, n), dtype=np.int64)
        self._rate_j_per_slot = assumed_drain_j_per_slot(cfg)
        self._prior_j = 0.5 * (nc.initial_energy_min_j + nc.initial_energy_max_j)

    @property
    def reports(self) -> bool:
        return self.model == "requests"

    def reset(self, state: EnvState, mask: NDArray[np.bool_]) -> None:
        """A new episode: every node is armed; those that start below the threshold report."""
        if not self.reports:
            return
        self._armed[mask] = True
        self._pending[mask] = False
        self.after_step(state, mask)

    def after_step(self, state: EnvState, mask: NDArray[np.bool_] | None = None) -> None:
        """Send this slot's reports, deliver those due, write them into the UAVs' memory.

        A node sends when it is armed, alive and below the threshold; it re-arms once it is at or
        above the threshold again. Called after the slot's sensing, with ``state.t`` the new slot.
        """
        if not self.reports:
            return
        rows = np.arange(state.energy.shape[0]) if mask is None else np.flatnonzero(mask)
        if rows.size == 0:
            return
        e, t = state.energy[rows], state.t[rows]
        below = state.alive[rows] & (e < self._threshold_j)
        send = self._armed[rows] & below
        self._armed[rows] = (self._armed[rows] & ~send) | (e >= self._threshold_j)
        loss = self.cfg.information.report_loss
        if loss > 0.0:
            send &= counter_uniform(state.key[rows] ^ LOSS_SALT, t, e.shape[1]) >= loss
        due = (t + self._slots - 1) % self._slots  # arrival slot t + delay, modulo the ring
        r = rows[:, None]
        ring = due[:, None]
        self._pending[r, ring, np.arange(e.shape[1])] |= send
        pe, pt = self._pending_e[rows, due], self._pending_t[rows, due]
        self._pending_e[rows, due] = np.where(send, e, pe)
        self._pending_t[rows, due] = np.where(send, t[:, None], pt)
        now = t % self._slots
        arrived = self._pending[rows, now]  # (R, N)
        if not arrived.any():
            return
        sent_e, sent_t = self._pending_e[rows, now], self._pending_t[rows, now]
        self._pending[rows, now] = False
        seen_e, seen_t = state.seen_energy[rows], state.seen_step[rows]  # (R, M|1, N)
        newer = arrived[:, None, :] & (sent_t[:, None, :] > seen_t)
        state.seen_energy[rows] = np.where(newer, sent_e[:, None, :], seen_e)
        state.seen_step[rows] = np.where(newer, sent_t[:, None, :], seen_t)

    def view(self, state: EnvState) -> EnvState:
        """The state as a heuristic may read it under this information model.

        ``global``: the true state itself. Otherwise node energy, alive and rate are replaced by
        estimates from the team's memory: the latest reading of any UAV, less the middle of the
        consumption range for every slot since (a node never read starts at the middle of the
        initial range); a node is believed dead only once read at zero. Under ``requests`` a node
        appears to need charge only while its latest reading is below the request threshold or is
        from this slot (a UAV over it reads it exactly); otherwise it shows E_cap: nothing is known
        to be wrong with it.
        """
        if self.model == "global":
            return state
        latest = state.seen_step.argmax(axis=1)[:, None, :]  # (B, 1, N): the freshest UAV row
        read_t = np.take_along_axis(state.seen_step, latest, axis=1)[:, 0]
        read_e = np.take_along_axis(state.seen_energy, latest, axis=1)[:, 0]
        never = read_t < 0
        age = state.t[:, None] - np.where(never, 0, read_t)
        start = np.where(never, self._prior_j, read_e)
        est = np.maximum(start - age * self._rate_j_per_slot, 0.0)
        alive = never | (read_e > 0.0)
        if self.reports:
            fresh = ~never & (read_t == state.t[:, None])
            known_need = ~never & (read_e < self._threshold_j)
            est = np.where(fresh | known_need, est, self.cfg.nodes.capacitor_j)
        est = np.where(alive, est, 0.0)
        rate = np.full_like(est, self._rate_j_per_slot / self.cfg.scenario.slot_s)
        return dataclasses.replace(state, energy=est, alive=alive, rate=rate)
