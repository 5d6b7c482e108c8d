"""Target actions: a UAV's action is a node, a depot or "stay", and the env flies it there.

The WRSN scheduling literature decides at this level; the paper's actors decide velocities
(eq. 12). Choice k of UAV j, with N nodes and D depots, K = N + D + 1 choices:

- k < N: fly to node k at full speed (:func:`mcec.sim.steering.steer`), land on it and
  hover, which charges it (the hover rule of eq. 13);
- N <= k < N + D: fly to depot k - N and dock there;
- k = N + D: stay, i.e. hover where it is.

The velocity commands go through the same core as every other action: speed limit, hover rule,
battery, collisions and the safety filter are unchanged. Node positions and which nodes are
alive are read from :meth:`mcec.sim.core.BatchedCore.controller_state`, the state the
information model lets the heuristics read, so a target policy knows no more than they do.

The action mask (B, M, K) marks dead nodes (as that state shows them) unavailable; depots and
"stay" are always available.

Job actions (``jobs=True``): target actions that a UAV keeps until the job is done.

With plain target actions a UAV re-decides every slot, so "fly to node k and charge it" is a
sequence of identical decisions that the policy must repeat for tens of slots. A job action is
decided once, when the UAV is free (the event-driven decisions of the WRSN scheduling
literature), and the env holds it:

- node k: fly there and hover (charging it) until the node, as the controller's state shows it,
  holds ``level * E_cap`` or has died, the release rule of the target heuristics
  (:class:`mcec.policies.heuristics.common.HeuristicConfig`, ``target_level``; the level is 1.0
  unless set, ``TrainConfig.ppo.job_level`` for a trainer);
- depot d: fly there and dock until the battery holds ``level * battery_j``;
- stay: hover for one slot.

Any job also ends when the UAV's battery is empty or after ``max_slots`` slots (a UAV kept from
its node, by the safety filter for example, is freed rather than stuck). A node held by a
teammate's job is not available to another UAV: what a heuristic's central assignment does
too, and a node picked by several free UAVs in one slot goes to the lowest index (the others
stay one slot and decide again). While a UAV is busy its mask allows only its job, so a
categorical policy's choice there has probability 1 (log-probability 0, no gradient): the
policy learns only at decisions.

:class:`JobBook` is the per-episode state, for B envs and M UAVs, shared by the envs
(:class:`TargetVecEnv` and :class:`mcec.envs.torchrl.BSSNTorchRLEnv` with job actions) and by
:class:`mcec.algos.policy.TargetPolicy`, which keeps its own in evaluation.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
from gymnasium import spaces
from numpy.typing import NDArray

from mcec.config import EnvConfig
from mcec.envs.vector import BSSNVecEnv
from mcec.sim.state import EnvState
from mcec.sim.steering import steer

__all__ = ["JOB_LEVEL", "JOB_MAX_SLOTS", "JobBook", "TargetVecEnv", "action_mask", "commands",
           "num_choices", "validate_choices"]


def num_choices(cfg: EnvConfig) -> int:
    """K = N nodes + D depots + 1 ("stay")."""
    return cfg.scenario.num_nodes + len(cfg.depot_positions) + 1


def action_mask(state: EnvState, cfg: EnvConfig) -> NDArray[np.bool_]:
    """(B, M, K) available choices: living nodes (as ``state`` shows them), every depot, stay."""
    b, m = state.uav_pos.shape[:2]
    mask = np.ones((b, m, num_choices(cfg)), dtype=bool)
    mask[:, :, :cfg.scenario.num_nodes] = state.alive[:, None, :]
    return mask


def commands(state: EnvState, cfg: EnvConfig, choice: NDArray[np.int64]) -> NDArray[np.float64]:
    """(B, M) choices -> (B, M, 3) velocity commands in [-1, 1] (eq. 12's actions).

    Args:
        state: the controller's state (node and UAV positions, m).
        cfg: the environment's config (N, the depots, V_max, the slot length).
        choice: (B, M) ints in [0, K).
    """
    n = cfg.scenario.num_nodes
    b = choice.shape[0]
    goal = np.zeros((*choice.shape, 2))
    node = choice < n
    rows = np.broadcast_to(np.arange(b)[:, None], choice.shape)
    goal[node] = state.node_xy[rows[node], choice[node]]
    depots = np.asarray(cfg.depot_positions, dtype=np.float64).reshape(-1, 2)
    depot = (choice >= n) & (choice < n + len(depots))
    if depot.any():
        goal[depot] = depots[choice[depot] - n]
    return steer(state.uav_pos, goal, node | depot, cfg)


def validate_choices(choice: Any, num_envs: int, num_uavs: int, k: int) -> NDArray[np.int64]:
    """Check shape (num_envs, num_uavs), integers in [0, k); name the first bad agent."""
    arr = np.asarray(choice)
    if arr.shape != (num_envs, num_uavs):
        raise ValueError(f"target actions must have shape {(num_envs, num_uavs)} (envs, UAVs), "
                         f"got {arr.shape}")
    if not np.issubdtype(arr.dtype, np.integer):
        raise TypeError(f"target actions must be integers (a node, a depot or stay), got "
                        f"{arr.dtype}")
    bad = (arr < 0) | (arr >= k)
    if bad.any():
        b, j = (int(v) for v in np.argwhere(bad)[0])
        raise ValueError(f"target action of agent uav_{j} in env {b} is {int(arr[b, j])}, "
                         f"outside [0, {k}) (nodes, then depots, then stay)")
    return arr.astype(np.int64)


JOB_LEVEL = 1.0
"""A node job ends at this fraction of E_cap, a depot job at this fraction of the battery."""
JOB_MAX_SLOTS = 60
"""A job ends after this many slots: more than a flight across the paper's area (about 11
slots at V_max) and a charge from empty (about 9 slots at 15 W)."""


class JobBook:
    """The jobs of B envs x M UAVs: ``job`` (B, M) the choice held (-1: free), ``age`` (B, M)
    slots since it was taken.

    Per step: :meth:`release` (the state after the last step ends finished jobs), :meth:`mask`
    for the decision, then :meth:`assign` of the choices of the free UAVs.
    """

    def __init__(self, cfg: EnvConfig, num_envs: int, level: float = JOB_LEVEL,
                 max_slots: int = JOB_MAX_SLOTS) -> None:
        if not 0.0 < level <= 1.0:
            raise ValueError(f"jobs: level {level} must lie in (0, 1]")
        if max_slots < 1:
            raise ValueError(f"jobs: max_slots {max_slots} must be >= 1")
        self.cfg, self.level, self.max_slots = cfg, level, max_slots
        m = cfg.scenario.num_uavs
        self.n, self.k = cfg.scenario.num_nodes, num_choices(cfg)
        self.job = np.full((num_envs, m), -1, dtype=np.int64)
        self.age = np.zeros((num_envs, m), dtype=np.int64)

    def reset(self, mask: NDArray[np.bool_] | None = None) -> None:
        """Free every UAV of the envs where ``mask`` (B,) is True (all when None)."""
        rows = slice(None) if mask is None else np.asarray(mask, dtype=bool)
        self.job[rows] = -1
        self.age[rows] = 0

    def release(self, state: EnvState) -> None:
        """End the jobs that ``state`` (the controller's, after the last step) shows done."""
        n, cfg = self.n, self.cfg
        job, b = self.job, self.job.shape[0]
        rows = np.arange(b)[:, None]
        node = (job >= 0) & (job < n)
        idx = np.where(node, job, 0)
        node_done = ~state.alive[rows, idx] | (
            state.energy[rows, idx] >= self.level * cfg.nodes.capacitor_j - 1e-9)
        depot = (job >= n) & (job < self.k - 1)
        depot_done = state.battery >= self.level * cfg.uav.battery_j - 1e-9
        done = ((node & node_done) | (depot & depot_done) | (job == self.k - 1)
                | (state.battery <= 0.0) | (self.age >= self.max_slots))
        self.job[done] = -1
        self.age[done] = 0

    def mask(self, state: EnvState) -> NDArray[np.bool_]:
        """(B, M, K) the choices open to each UAV: a busy UAV its job only; a free one the
        target mask (:func:`mcec.envs.target.action_mask`) less the nodes teammates hold."""
        out = action_mask(state, self.cfg)
        b, m = self.job.shape
        held = np.zeros((b, m, self.n + 1), dtype=bool)  # column n: no node held
        cols = np.where((self.job >= 0) & (self.job < self.n), self.job, self.n)
        for j in range(m):  # M is small; a node held by UAV j closes it to the others
            others = np.ones(m, dtype=bool)
            others[j] = False
            held[np.arange(b)[:, None], np.flatnonzero(others)[None, :], cols[:, j:j + 1]] = True
        out[:, :, :self.n] &= ~held[:, :, :self.n]
        busy = self.job >= 0
        if busy.any():
            out[busy] = False
            out[busy, self.job[busy]] = True
        return out

    def assign(self, choice: NDArray[np.int64]) -> NDArray[np.int64]:
        """Free UAVs take ``choice`` (B, M); busy ones keep their job whatever they chose. A
        node that a teammate holds, or that a lower-index UAV takes in the same slot, is not
        taken: that UAV stays for one slot and decides again (two UAVs on one node would hover
        together, colliding, until both are freed at once). Returns the (B, M) choices now
        held, which the env flies; every job ages one slot."""
        b, m = self.job.shape
        stay = self.k - 1
        rows = np.arange(b)
        for j in range(m):
            free = self.job[:, j] < 0
            c = choice[:, j]
            others = np.delete(self.job, j, axis=1)
            taken = (c < self.n) & (others == c[:, None]).any(axis=1)
            self.job[free, j] = np.where(taken, stay, c)[free]
            self.age[rows[free], j] = 0
        self.age += 1
        return self.job.copy()


class TargetVecEnv(BSSNVecEnv):
    """:class:`~mcec.envs.vector.BSSNVecEnv` with target actions: ``step`` takes (B, M) ints,
    ``single_action_space`` is ``Discrete(K)``, and ``infos["action_mask"]`` (also in
    ``reset``'s info) is the (B, M, K) mask for the observation returned (the next episode's,
    after an autoreset). Everything else is the vec env's.

    ``jobs=True``: job actions (the module docstring), each UAV keeps its choice until the job
    is done; a busy UAV's mask allows only its job, and what it is given meanwhile is ignored.
    """

    def __init__(self, cfg: EnvConfig, num_envs: int, jobs: bool = False,
                 job_level: float = JOB_LEVEL) -> None:
        super().__init__(cfg, num_envs)
        self.num_choices = num_choices(cfg)
        self.single_action_space = spaces.Discrete(self.num_choices)  # type: ignore[assignment]
        self.book = JobBook(cfg, num_envs, level=job_level) if jobs else None

    def _mask(self) -> NDArray[np.bool_]:
        state = self.core.controller_state()
        if self.book is None:
            return action_mask(state, self.cfg)
        self.book.release(state)
        return self.book.mask(state)

    def reset(self, seed: int | Sequence[int] | None = None,
              mask: NDArray[np.bool_] | None = None) -> tuple[NDArray[np.float32], dict[str, Any]]:
        obs, info = super().reset(seed, mask)
        if self.book is not None:
            self.book.reset(mask)
        info["action_mask"] = self._mask()
        return obs, info

    def step(self, actions: Any) -> tuple[NDArray[np.float32], NDArray[np.float64],
                                          NDArray[np.bool_], NDArray[np.bool_], dict[str, Any]]:
        if self._needs_reset:
            raise RuntimeError("call reset() before step()")
        choice = validate_choices(actions, self.num_envs, self.num_agents, self.num_choices)
        if self.book is not None:
            choice = self.book.assign(choice)
        out = super().step(commands(self.core.controller_state(), self.cfg, choice))
        if self.book is not None:  # envs that ended were reset: their UAVs start free
            self.book.reset(out[2] | out[3])
        out[4]["action_mask"] = self._mask()
        return out
