"""Input and output transforms of the learned policies on the BSSN env.

Both exist because the paper's raw interface is hard to explore and hard to read, not because the
method changes: the env, its observations and its rewards stay those of ``configs/paper.yaml``.

- :func:`hover_deadzone` maps the actor's (noisy) action before the env sees it. A UAV charges
  only while hovering (speed at most ``hover_speed_fraction * V_max``, ``||a_xy|| <= 0.1`` on the
  paper preset), a ball that Gaussian exploration noise almost never hits. The map sends a whole
  ball ``||a_xy|| <= d`` to zero velocity and rescales the rest, so hovering is a large, stable
  region of the action space. The replay buffer keeps the pre-map action and the critics learn
  Q over it: the map is part of the environment as the learner sees it.
- :class:`NodeFeatures` turns one UAV's raw observation (the unordered energies, ages and offsets
  of all N nodes, in units of the area side L) into an egocentric, sorted view: the k nearest
  nodes and the k neediest ones, each with its offset, distance, energy and age, and the offset
  as the velocity command that reaches it (``(dx, dy) / max(dist, V_max slot)``). "Fly to the
  neediest nearby node and stop over it" becomes a near-linear function of the first rows. It is
  a parameter-free torch module inside the actor (and the critics), so the buffer and checkpoints
  store raw observations and a loaded policy computes exactly what the trainer's actor did.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
import torch
from numpy.typing import NDArray
from torch import Tensor, nn

from mcec.config import EnvConfig
from mcec.sim.observation import HEAD_DEPOT

if TYPE_CHECKING:
    from mcec.algos.config import TrainConfig

NODE_FEATURES = ("reach_x", "reach_y", "dx", "dy", "dist", "energy", "age")
"""Per selected node: the velocity command that reaches it, (dx, dy) / max(dist, reach), then
its offset and distance / L, energy / E_cap (as observed, or the estimate of
``features.energy_estimate``) and reading age / T as observed."""
SET_NODE_FEATURES = (*NODE_FEATURES, "dead", "team_dist", "team_closer", "charging")
"""Per node of the set view (:meth:`NodeFeatures.set_view`): :data:`NODE_FEATURES`, then 1 for a
node known to be dead, the distance / L from the node to the nearest teammate (sqrt 2 without
teammates in the observation), 1 when that teammate is nearer to it than this UAV, and 1 when
this UAV, hovering, would charge the node now (section 3.1: it is the UAV's nearest node,
within the charging radius, alive and observed below E_cap)."""
TEAM_FEATURES = ("dx", "dy", "dx_fine", "dy_fine")
"""Per teammate of the set view: its offset / L and ``clip(offset L / reach, -1, 1)``."""


def hover_deadzone(actions: NDArray[np.float64], deadzone: float,
                   dims: int = 2) -> NDArray[np.float64]:
    """(..., A) -> (..., A): the first ``dims`` components (the horizontal velocity) shrink by
    ``d`` in norm, ``a' = a max(0, ||a|| - d) / ((1 - d) ||a||)``; the others pass unchanged.

    ``||a|| <= d`` becomes exactly 0 (hover), ``||a|| = 1`` stays 1, and the map is continuous.
    With ``deadzone == 0`` it returns ``actions`` itself.
    """
    if deadzone == 0.0:
        return actions
    out = np.array(actions, dtype=np.float64, copy=True)
    xy = out[..., :dims]
    r = np.sqrt(np.einsum("...k,...k->...", xy, xy))
    scale = np.maximum(r - deadzone, 0.0) / ((1.0 - deadzone) * np.maximum(r, 1e-12))
    xy *= scale[..., None]
    return out


def hover_preimage(actions: NDArray[np.float64], deadzone: float,
                   dims: int = 2) -> NDArray[np.float64]:
    """The inverse of :func:`hover_deadzone` on its range: an action whose map is ``actions``,
    0 for 0; the result is clipped to [-1, 1] (exact for ``||a_xy|| <= 1``).

    Used to store a controller's env actions (``warmup_controller``) as actor-space actions.
    """
    if deadzone == 0.0:
        return actions
    out = np.array(actions, dtype=np.float64, copy=True)
    xy = out[..., :dims]
    r = np.sqrt(np.einsum("...k,...k->...", xy, xy))
    scale = np.where(r > 0, (deadzone + r * (1.0 - deadzone)) / np.maximum(r, 1e-12), 0.0)
    xy *= scale[..., None]
    return np.clip(out, -1.0, 1.0, out=out)


def preimage_rows(reach: Tensor, deadzone: float) -> Tensor:
    """(..., 2) velocity commands of norm <= 1 -> their pre-images under
    :func:`hover_deadzone`, ``r -> d + r (1 - d)`` in norm, so that the env receives exactly
    ``reach`` (0 stays 0). A straight-through pointer emits these: without it the dead-zone
    would shorten every final approach by d V_max slot and the UAV would stop short of its
    node."""
    if deadzone == 0.0:
        return reach
    r = torch.sqrt((reach * reach).sum(-1, keepdim=True))
    scale = torch.where(r > 0, (deadzone + r * (1.0 - deadzone)) / r.clamp(min=1e-12),
                        torch.zeros_like(r))
    return reach * scale


def node_potential(obs: NDArray[np.float32], layout: dict[str, slice], relative: bool,
                   full: float) -> NDArray[np.float64]:
    """(..., obs_dim) -> (...): Phi(o) = -(distance / L to the nearest live node whose observed
    energy fraction is below ``full``), -sqrt(2) when there is none.

    A node is taken as dead when its reading is fresh (age < 1) and 0, as in
    :class:`NodeFeatures`; one never sensed counts as wanting charge.
    """
    dx = obs[..., layout["node_x"]].astype(np.float64)
    dy = obs[..., layout["node_y"]].astype(np.float64)
    if not relative:
        dx, dy = dx - obs[..., 0:1], dy - obs[..., 1:2]
    e, age = obs[..., layout["energy"]], obs[..., layout["age"]]
    want = (e < full) & ~((e <= 0) & (age < 1))
    d = np.where(want, np.hypot(dx, dy), np.sqrt(2.0))
    return -np.minimum(d.min(axis=-1), np.sqrt(2.0))


class NodeFeatures(nn.Module):
    """Raw observation (..., obs_dim) -> egocentric features (..., out_dim), no parameters.

    Output layout: own position, battery and depot entries as observed; then the teammates'
    offsets as observed and as ``clip(offset L / reach, -1, 1)`` (collisions happen at 10 m,
    0.01 of the raw scale); then ``k_nearest`` rows of :data:`NODE_FEATURES` for the nearest
    nodes by distance, nearest first; then ``k_neediest`` rows for the nodes of lowest observed
    energy, lowest first, where a node known to be dead (energy 0 on a fresh reading, age < 1)
    ranks last and one never sensed (energy 0, age 1) ranks first, so it gets visited.

    Args:
        layout: :func:`mcec.sim.observation.observation_layout` of the env config.
        area_m: the area side L, m.
        reach_m: one slot's flight at full speed, m (V_max x slot), the distance scale at which
            the reach command saturates.
        relative: whether node_x, node_y hold node-minus-UAV offsets (``node_frame: relative``)
            or node positions (``absolute``).
        radius_m: the charging radius, m (the set view's ``charging`` feature); None: no node
            is ever in range.
        energy_drain: what a node is assumed to lose per unit of reading age (age is slots
            since the reading / T), as a fraction of E_cap; its energy feature is then
            ``max(reading - energy_drain * age, 0)``. 0: the reading itself.
    """

    def __init__(self, layout: dict[str, slice], area_m: float, reach_m: float, relative: bool,
                 k_nearest: int, k_neediest: int, radius_m: float | None = None,
                 energy_drain: float = 0.0) -> None:
        super().__init__()
        n = layout["energy"].stop - layout["energy"].start
        if not 0 <= k_nearest <= n or not 0 <= k_neediest <= n:
            raise ValueError(f"features: k_nearest {k_nearest} and k_neediest {k_neediest} must "
                             f"lie in [0, {n}] (the node count)")
        self.layout = dict(layout)
        self.reach = reach_m / area_m  # in units of L
        self.fine = area_m / reach_m
        self.relative, self.k_near, self.k_need = relative, k_nearest, k_neediest
        self.radius = -1.0 if radius_m is None else radius_m / area_m  # in units of L
        if energy_drain < 0:
            raise ValueError(f"features: energy_drain {energy_drain} must be >= 0")
        self.drain = energy_drain
        self.head = layout["depot"].stop  # position, battery, depot: the entries before nodes
        team = layout["teammates"]
        self.team_dim = team.stop - team.start
        self.rows_start = self.head + 2 * self.team_dim
        self.num_rows = k_nearest + k_neediest
        self.out_dim = self.rows_start + self.num_rows * len(NODE_FEATURES)

    def with_rows(self, k_nearest: int, k_neediest: int) -> NodeFeatures:
        """The same geometry with other listed-row counts."""
        return NodeFeatures(self.layout, 1.0, self.reach, self.relative, k_nearest, k_neediest,
                            None if self.radius < 0 else self.radius, self.drain)

    @classmethod
    def for_env(cls, env_cfg: EnvConfig, k_nearest: int, k_neediest: int,
                energy_estimate: bool = False) -> NodeFeatures:
        """The features of this env; ``energy_estimate``: drain at the middle of the
        consumption range, as :meth:`mcec.sim.information.Knowledge.view` estimates."""
        from mcec.sim.observation import observation_layout

        # Per-UAV speeds and radii (uav.speeds_mps, charging.radii_m): the features do not know
        # the agent, so the largest of each (the fastest UAV's hop; a UAV with a smaller radius
        # sees a node as in range a little early). uav.max_speed_mps is not a UAV's speed when
        # speeds_mps is set.
        reach = max(env_cfg.uav_speeds) * env_cfg.scenario.slot_s
        ch = env_cfg.charging
        radius = max(ch.radii_m) if ch.radii_m else ch.radius_m
        drain = 0.0
        if energy_estimate:  # J per slot -> E_cap per unit of age (slots / T)
            from mcec.sim.information import assumed_drain_j_per_slot

            drain = (assumed_drain_j_per_slot(env_cfg) * env_cfg.scenario.episode_steps
                     / env_cfg.nodes.capacitor_j)
        return cls(observation_layout(env_cfg), env_cfg.scenario.area_size_m, reach,
                   env_cfg.observation.node_frame == "relative", k_nearest, k_neediest, radius,
                   drain)

    def nodes(self, obs: Tensor) -> Tensor:
        """(..., N, 7) rows of :data:`NODE_FEATURES` for every node, in observation order."""
        lay = self.layout
        dx, dy = obs[..., lay["node_x"]], obs[..., lay["node_y"]]
        if not self.relative:
            dx, dy = dx - obs[..., 0:1], dy - obs[..., 1:2]
        dist = torch.sqrt(dx * dx + dy * dy)
        den = dist.clamp(min=self.reach)
        energy, age = obs[..., lay["energy"]], obs[..., lay["age"]]
        if self.drain:
            energy = (energy - self.drain * age).clamp(min=0.0)
        return torch.stack([dx / den, dy / den, dx, dy, dist, energy, age], dim=-1)

    def _dead(self, obs: Tensor) -> Tensor:
        """(..., N) bool: known dead, a fresh reading (age < 1) of 0. Read from the observation,
        not the estimate, which reaches 0 on any old enough reading."""
        return (obs[..., self.layout["energy"]] <= 0) & (obs[..., self.layout["age"]] < 1)

    def set_view(self, obs: Tensor) -> tuple[Tensor, Tensor, Tensor]:
        """The observation as sets, for :mod:`mcec.algos.set_networks`: (..., obs_dim) ->

        - own entries (..., 7): position, battery and nearest depot, as observed (the depot
          entries 0 where the env has no depot, so one network serves both);
        - nodes (..., N, 11): :data:`SET_NODE_FEATURES` per node, in observation order;
        - teammates (..., M - 1, 4): :data:`TEAM_FEATURES`, (..., 0, 4) without
          ``see_teammates``.

        Nothing here depends on N or M beyond the set sizes.
        """
        rows = self.nodes(obs)
        energy = rows[..., 5]
        dead = self._dead(obs).to(rows.dtype)
        lead = obs.shape[:-1]
        team = obs[..., self.layout["teammates"]].unflatten(-1, (self.team_dim // 2, 2))
        if self.team_dim:
            # node offset minus teammate offset: the node as seen from each teammate (..., N, T, 2)
            rel = rows[..., None, 2:4] - team[..., None, :, :]
            td = torch.sqrt((rel * rel).sum(-1)).min(dim=-1).values
        else:
            td = torch.full(rows.shape[:-1], 2.0 ** 0.5, dtype=rows.dtype, device=rows.device)
        dist = rows[..., 4]
        closer = (td < dist).to(rows.dtype)
        nearest = dist == dist.amin(dim=-1, keepdim=True)
        charging = (nearest & (dist <= self.radius) & (dead == 0) & (energy < 1.0)).to(rows.dtype)
        nodes = torch.cat([rows, dead[..., None], td[..., None], closer[..., None],
                           charging[..., None]], dim=-1)
        mates = torch.cat([team, (team * self.fine).clamp(-1.0, 1.0)], dim=-1)
        own = obs[..., : self.head]
        if self.head < HEAD_DEPOT:
            own = torch.cat([own, own.new_zeros(*lead, HEAD_DEPOT - self.head)], dim=-1)
        return own, nodes, mates.reshape(*lead, -1, len(TEAM_FEATURES))

    def reach_rows(self, features: Tensor) -> Tensor:
        """(..., out_dim) features -> (..., K, 2): the reach commands of the K listed rows
        (nearest first, then neediest), each of norm at most 1."""
        rows = features[..., self.rows_start:].unflatten(-1, (self.num_rows, len(NODE_FEATURES)))
        return rows[..., :2]

    def forward(self, obs: Tensor) -> Tensor:
        rows = self.nodes(obs)
        energy, dist = rows[..., 5], rows[..., 4]
        parts = [obs[..., : self.head]]
        if self.team_dim:
            team = obs[..., self.layout["teammates"]]
            parts += [team, (team * self.fine).clamp(-1.0, 1.0)]
        lead = rows.shape[:-2]
        for k, key in ((self.k_near, dist),
                       (self.k_need, energy + 2.0 * self._dead(obs))):
            if k:
                idx = torch.topk(key, k, dim=-1, largest=False, sorted=True).indices
                width = rows.shape[-1]
                picked = torch.gather(rows, -2, idx.unsqueeze(-1).expand(*idx.shape, width))
                parts.append(picked.reshape(*lead, k * width))
        return torch.cat(parts, dim=-1)


def make_features(cfg: TrainConfig, env_cfg: EnvConfig | None) -> NodeFeatures | None:
    """The actors' input transform of ``cfg.features`` on this env (None for ``raw``)."""
    if cfg.uses_bssn_transforms and env_cfg is None:
        raise ValueError("hover_deadzone, features.kind=egocentric or set, warmup_controller and "
                         "node_shaping need the BSSN env config; on other envs leave them off "
                         "(0, raw, null, 0)")
    if cfg.features.kind == "raw" or env_cfg is None:
        return None
    est = cfg.features.energy_estimate
    if cfg.features.kind == "set":  # the set view reads every node: nothing is listed
        return NodeFeatures.for_env(env_cfg, 0, 0, energy_estimate=est)
    return NodeFeatures.for_env(env_cfg, cfg.features.k_nearest, cfg.features.k_neediest,
                                energy_estimate=est)
