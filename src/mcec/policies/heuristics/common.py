"""What the target-based heuristics share: their config, per-UAV targets, release and claiming,
and energy awareness.

Every heuristic here keeps one target node per UAV, a (B, M) int array (-1: none), flies to it with
:func:`mcec.policies.steering.steer_to_nodes`, hovers over it until the node reaches
``target_level * E_cap`` (or dies), then releases it. Subclasses only decide which available UAV
takes which requesting node, in :meth:`TargetController.assign`, among the pairs
:attr:`TargetController.feasible` allows. They read the state the environment's information model
allows (``env.core.controller_state()``: the true state under ``information.model: global``, as
the paper's baselines do).

Energy awareness (``energy_aware``, docs/baselines.md): a UAV takes a node only if its battery
covers the flight there, the charging job, the flight on to the node's nearest depot and a reserve
(:mod:`mcec.policies.energy`); a UAV whose battery is down to the flight home plus the reserve
drops its node and returns to its nearest depot, and stays docked until its battery is back at
``resume_level``. Without depots (the paper's system) the flight home costs nothing: a UAV
down to its reserve drops its node and stops where it is.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, ClassVar

import numpy as np
from numpy.typing import NDArray
from pydantic import BaseModel, ConfigDict, Field, model_validator

from mcec.config import EnvConfig, build
from mcec.policies import energy
from mcec.policies.base import Information
from mcec.policies.steering import ground_distance, steer
from mcec.sim.state import EnvState

if TYPE_CHECKING:
    from mcec.envs.vector import BSSNVecEnv

Int = NDArray[np.int64]
Bool = NDArray[np.bool_]
F = NDArray[np.float64]

ARRIVE_TOL_M = 1e-3
"""A UAV within this horizontal distance of its target is over it (the steering lands exactly)."""


class HeuristicConfig(BaseModel):
    """Parameters every target-based heuristic has (fractions of the capacitor E_cap)."""

    model_config = ConfigDict(frozen=True, extra="forbid", allow_inf_nan=False)

    request_threshold: float = Field(
        0.9, gt=0, lt=1, description="A living node requests charge when E < this * E_cap "
        "(tuned on training seeds, docs/baselines.md)."
    )
    target_level: float = Field(
        1.0, gt=0, le=1, description="A UAV hovers over its node until E >= this * E_cap."
    )
    energy_aware: bool = Field(
        True, description="Take a node only if the UAV can still reach a depot afterwards, and "
        "return to a depot in time (docs/baselines.md 'Energy awareness')."
    )
    reserve_fraction: float = Field(
        0.02, ge=0, lt=1, description="Battery kept in reserve beyond the flight home, as a "
        "fraction of the capacity (plus one slot of hovering and transmitting)."
    )
    resume_level: float = Field(
        0.3, gt=0, le=1, description="A returning UAV leaves the depot once its battery is at "
        "this fraction of the capacity (tuned on training seeds of the endurance preset: 0.3 "
        "beat 0.5 and 0.95 for EDF; docs/baselines.md)."
    )

    @model_validator(mode="after")
    def _levels(self) -> HeuristicConfig:
        if self.target_level <= self.request_threshold:  # else a released node requests again
            raise ValueError("target_level must exceed request_threshold")
        return self


def requests(state: EnvState, cfg: EnvConfig, threshold: float) -> Bool:
    """(B, N) living nodes whose energy is below ``threshold * E_cap``."""
    return state.alive & (state.energy < threshold * cfg.nodes.capacitor_j)


def greedy_match(cost: F, free: Bool) -> Int:
    """Greedy one-to-one matching, vectorized over environments.

    Repeatedly takes the cheapest (UAV, node) pair among free UAVs and unclaimed nodes, M rounds.

    Args:
        cost: (B, M, N) cost of UAV j taking node n; ``inf`` where it may not.
        free: (B, M) UAVs that may take a node.
    Returns:
        (B, M) node per UAV, -1 where a UAV got none; no node appears twice in an environment.
    """
    b, m, n = cost.shape
    c = np.where(free[..., None], cost, np.inf)
    out = np.full((b, m), -1, dtype=np.int64)
    rows = np.arange(b)
    for _ in range(m):
        flat = c.reshape(b, m * n).argmin(axis=1)
        j, k = flat // n, flat % n
        ok = np.isfinite(c[rows, j, k])
        if not ok.any():
            break
        out[rows[ok], j[ok]] = k[ok]
        c[rows[ok], j[ok], :] = np.inf
        c[rows[ok], :, k[ok]] = np.inf
    return out


class TargetController:
    """Base class: per-UAV targets, release at ``target_level``, steering.

    Subclasses set ``name``, ``config_cls`` and implement :meth:`assign`; :meth:`on_reset` lets
    them rebuild per-episode structures (zones, plans).
    """

    name: ClassVar[str] = "target"
    information: Information = "global"
    config_cls: ClassVar[type[HeuristicConfig]] = HeuristicConfig

    def __init__(self, **kwargs: Any) -> None:
        self.config = build(self.config_cls, kwargs, prefix="controller")
        self.target: Int = np.full((0, 0), -1, dtype=np.int64)  # (B, M), -1: none
        self.returning: Bool = np.zeros((0, 0), dtype=bool)  # (B, M): flying to / at a depot
        self.feasible: Bool = np.ones((0, 0, 0), dtype=bool)  # (B, M, N): UAV j may take node n

    # ------------------------------------------------------------------ protocol
    def reset(self, env: BSSNVecEnv, mask: Bool) -> None:
        """Drop the targets (and subclass memory) of the environments where ``mask`` is True."""
        mask = np.asarray(mask, dtype=bool)
        if self.target.shape != (env.num_envs, env.num_agents):
            self.target = np.full((env.num_envs, env.num_agents), -1, dtype=np.int64)
            self.returning = np.zeros((env.num_envs, env.num_agents), dtype=bool)
            mask = np.ones(env.num_envs, dtype=bool)
        self.target[mask] = -1
        self.returning[mask] = False
        self.on_reset(env, mask)

    def act(self, obs: NDArray[np.float32], env: BSSNVecEnv) -> F:
        """(B, M, obs_dim) observations (unused) -> (B, M, 3) actions; reads
        ``env.core.controller_state()``."""
        if self.target.shape != (env.num_envs, env.num_agents):
            self.reset(env, np.ones(env.num_envs, dtype=bool))
        s, cfg = env.core.controller_state(), env.cfg
        self.release(s, cfg)
        home, home_d = energy.depot_distance(s.uav_pos, cfg)
        if self.config.energy_aware:
            self.plan_energy(s, cfg, home_d)
        else:
            self.feasible = np.ones(s.energy.shape[:1] + self.target.shape[1:] + s.energy.shape[1:],
                                    dtype=bool)
        self.assign(s, cfg)
        b = s.energy.shape[0]
        goal = s.node_xy[np.arange(b)[:, None], np.maximum(self.target, 0)]  # (B, M, 2)
        goal = np.where(self.returning[..., None], home, goal)
        return steer(s.uav_pos, goal, (self.target >= 0) | self.returning, cfg)

    # ------------------------------------------------------------------ hooks
    def on_reset(self, env: BSSNVecEnv, mask: Bool) -> None:
        """Per-episode set-up of the masked environments (their state is the new episode's)."""

    def assign(self, state: EnvState, cfg: EnvConfig) -> None:
        """Fill ``self.target`` for the UAVs that need a node (in place)."""
        raise NotImplementedError

    # ------------------------------------------------------------------ energy
    def plan_energy(self, state: EnvState, cfg: EnvConfig, home_d: F) -> None:
        """Update :attr:`returning` and :attr:`feasible` from the batteries (in place).

        Args:
            home_d: (B, M) distance from each UAV to its nearest depot, m.
        """
        c = self.config
        reserve = energy.reserve_j(cfg, c.reserve_fraction)
        battery = state.battery
        docked = home_d <= min(cfg.depots.radius_m, ARRIVE_TOL_M + 1e-9)
        recovered = docked & (battery >= c.resume_level * cfg.uav.battery_j)
        low = battery <= energy.flight_energy_j(home_d, cfg) + reserve
        self.returning = (self.returning & ~recovered) | (low & (battery > 0.0))
        self.target[self.returning] = -1
        _, node_home = energy.depot_distance(state.node_xy, cfg)  # (B, N)
        after = (energy.job_energy_j(state.energy, cfg, c.target_level)
                 + energy.flight_energy_j(node_home, cfg))  # (B, N)
        need = energy.flight_energy_j(ground_distance(state), cfg) + after[:, None, :] + reserve
        self.feasible = battery[..., None] >= need

    def available(self, state: EnvState) -> Bool:
        """(B, M) UAVs that may take a node: airborne and not returning to a depot."""
        return (state.battery > 0.0) & ~self.returning

    # ------------------------------------------------------------------ helpers
    def done(self, state: EnvState, cfg: EnvConfig, nodes: Int) -> Bool:
        """Whether each entry of ``nodes`` (B, M) needs no (more) charge: none, dead, or at
        ``target_level``."""
        idx = np.maximum(nodes, 0)
        rows = np.arange(nodes.shape[0])[:, None]
        full = state.energy[rows, idx] >= self.config.target_level * cfg.nodes.capacitor_j - 1e-9
        return (nodes < 0) | ~state.alive[rows, idx] | full

    def release(self, state: EnvState, cfg: EnvConfig) -> None:
        """Clear finished targets and those of UAVs whose battery is empty."""
        drop = self.done(state, cfg, self.target) | (state.battery <= 0.0)
        self.target[drop] = -1

    def over_target(self, state: EnvState, cfg: EnvConfig) -> Bool:
        """(B, M) UAVs hovering over their target node (charging it or about to).

        A static node is landed on exactly; a mobile one (``nodes.mobility``) has walked on by
        the time the UAV arrives, so a UAV within its charging radius of it counts as over it:
        otherwise a deadline-ordered scheduler would re-match it every slot and never finish.
        """
        rows = np.arange(self.target.shape[0])[:, None]
        xy = state.node_xy[rows, np.maximum(self.target, 0)]
        d = xy - state.uav_pos[..., :2]
        tol = (np.array(cfg.charging_radii)[None, :] if cfg.nodes.mobility != "static"
               else ARRIVE_TOL_M)
        return (self.target >= 0) & (np.einsum("bmk,bmk->bm", d, d) <= tol * tol)

    def claimed(self, keep: Bool, n: int) -> Bool:
        """(B, N) nodes targeted by a UAV where ``keep`` (B, M) is True."""
        b = self.target.shape[0]
        out = np.zeros((b, n + 1), dtype=bool)
        out[np.arange(b)[:, None], np.where(keep & (self.target >= 0), self.target, n)] = True
        return out[:, :n]
