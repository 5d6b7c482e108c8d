"""A start by behaviour cloning (``ppo.clone``): a target- or job-action policy fitted to a
heuristic's decisions before PPO trains it (beyond the paper; named "cloned from NAME").

The teacher is a registered target heuristic (:class:`mcec.policies.heuristics.common.
TargetController`) with the parameters given, playing the velocity env on the training map and
on training seeds. Each slot its per-UAV state reads as a choice of :mod:`mcec.envs.target`:
its target node k -> k, returning to a depot -> the nearest depot (N + d), neither -> stay
(K - 1). A slot is a decision of UAV j, and a training example, where a job-action policy would
decide there: the first slot of a new choice, and every slot of stay (a one-slot job); with
target actions, every slot. The example's mask is the job env's: living nodes (as the
controller's state shows them) less the nodes that teammates' choices hold, every depot, stay.

:func:`fit` then minimises the cross-entropy of the policy's masked logits at the teacher's
choices (Adam, minibatches drawn from a seeded generator), so the cloned start is reproducible
from the run's seed.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
import torch
from numpy.typing import NDArray
from torch import nn

from mcec.algos.ppo_config import CloneConfig
from mcec.config import ConfigError, EnvConfig
from mcec.envs import target
from mcec.sim.state import EnvState

__all__ = ["Demonstrations", "collect", "fit", "teacher_choices"]


@dataclass(frozen=True)
class Demonstrations:
    """The teacher's decisions: D examples, each one UAV at one slot."""

    obs: torch.Tensor  # (D, M, obs_dim) float32: every UAV's observation at the slot
    agent: torch.Tensor  # (D,) int64: the deciding UAV
    mask: torch.Tensor  # (D, K) bool: its available choices
    choice: torch.Tensor  # (D,) int64: the teacher's choice
    teacher: dict[str, float]  # the teacher's mean episode metrics on these episodes

    def __len__(self) -> int:
        return int(self.choice.shape[0])


def teacher_choices(controller: Any, state: EnvState, cfg: EnvConfig) -> NDArray[np.int64]:
    """(B, M) a target heuristic's current decisions as choices of :mod:`mcec.envs.target`."""
    n, k = cfg.scenario.num_nodes, target.num_choices(cfg)
    out = np.where(controller.target >= 0, controller.target, k - 1).astype(np.int64)
    if cfg.depot_positions:
        depots = np.asarray(cfg.depot_positions, dtype=np.float64).reshape(-1, 2)
        d = np.linalg.norm(state.uav_pos[..., None, :2] - depots, axis=-1)  # (B, M, D)
        out = np.where(controller.returning, n + d.argmin(axis=-1), out)
    return out


def held_mask(state: EnvState, cfg: EnvConfig, choice: NDArray[np.int64]) -> NDArray[np.bool_]:
    """(B, M, K) the job env's mask for free UAVs: :func:`mcec.envs.target.action_mask` less
    the nodes the teammates' ``choice`` (B, M) hold."""
    out = target.action_mask(state, cfg)
    n, m = cfg.scenario.num_nodes, choice.shape[1]
    rows = np.arange(choice.shape[0])
    for j in range(m):
        for i in range(m):
            held = (choice[:, i] < n) & (i != j)
            out[rows[held], j, choice[held, i]] = False
    return out


def collect(clone: CloneConfig, env_cfg: EnvConfig, num_envs: int, seeds: list[int],
            jobs: bool) -> Demonstrations:
    """Play ``clone.controller`` for one episode per env from each seed of ``seeds`` (env b of
    a batch gets seed + b, training seeds) and keep its decisions."""
    from mcec.algos.rollout import summarize
    from mcec.envs.vector import BSSNVecEnv
    from mcec.policies import make_policy
    from mcec.policies.heuristics.common import TargetController

    try:
        teacher = make_policy(clone.controller, **clone.params)
    except (ValueError, TypeError) as e:  # one line, naming the parameter as configured
        why = " ".join(line.strip() for line in str(e).splitlines())
        raise ConfigError("ppo.clone: " + why.replace("controller.", "ppo.clone.params.")) \
            from None
    if not isinstance(teacher, TargetController):
        raise ConfigError(f"ppo.clone.controller: {clone.controller!r} keeps no per-UAV "
                          "targets to clone; a target heuristic (edf, njnp, two-layer, ...)")
    env = BSSNVecEnv(env_cfg, num_envs)
    obs_l, agent_l, mask_l, choice_l, episodes = [], [], [], [], []
    for seed in seeds:
        obs, _ = env.reset(seed=seed)
        teacher.reset(env, np.ones(num_envs, dtype=bool))
        prev = np.full((num_envs, env.num_agents), -1, dtype=np.int64)
        for _ in range(env_cfg.scenario.episode_steps):
            action = teacher.act(obs, env)
            state = env.core.controller_state()
            choice = teacher_choices(teacher, state, env_cfg)
            stay = choice == target.num_choices(env_cfg) - 1
            decide = (choice != prev) | stay if jobs else np.ones_like(stay)
            b, j = np.nonzero(decide)
            mask = held_mask(state, env_cfg, choice)[b, j]
            mask[np.arange(b.size), choice[b, j]] = True  # the teacher's own choice is open
            obs_l.append(obs[b])
            agent_l.append(j)
            mask_l.append(mask)
            choice_l.append(choice[b, j])
            prev = choice
            obs, _, _, _, info = env.step(action)
            for ended in np.flatnonzero(info["episode_done"]):
                episodes.append({k: float(v[ended]) for k, v in info["episode"].items()})
    teacher_stats = summarize(episodes) if episodes else {}
    return Demonstrations(torch.as_tensor(np.concatenate(obs_l), dtype=torch.float32),
                          torch.as_tensor(np.concatenate(agent_l), dtype=torch.int64),
                          torch.as_tensor(np.concatenate(mask_l)),
                          torch.as_tensor(np.concatenate(choice_l), dtype=torch.int64),
                          teacher_stats)


def _logits(net: nn.Module, demos: Demonstrations, idx: torch.Tensor) -> torch.Tensor:
    """(len(idx), K) the masked logits of each example's deciding UAV."""
    out = net(demos.obs[idx])  # (n, M, K)
    own = out[torch.arange(idx.numel()), demos.agent[idx]]
    return torch.where(demos.mask[idx], own, torch.finfo(own.dtype).min)


def accuracy(net: nn.Module, demos: Demonstrations, batch: int = 4096) -> float:
    """The fraction of examples where the policy's most probable choice is the teacher's."""
    hits = 0
    with torch.no_grad():
        for idx in torch.arange(len(demos)).split(batch):
            hits += int((_logits(net, demos, idx).argmax(-1) == demos.choice[idx]).sum())
    return hits / max(len(demos), 1)


def fit(net: nn.Module, demos: Demonstrations, clone: CloneConfig, seed: int
        ) -> dict[str, float]:
    """Minimise the cross-entropy of ``net``'s masked logits (the deciding UAV's) at the
    teacher's choices, ``clone.epochs`` passes of minibatches of ``clone.batch_size``. Returns
    the accuracy before and after, and the last pass's mean loss."""
    gen = torch.Generator().manual_seed(seed)
    optim = torch.optim.Adam(net.parameters(), lr=clone.lr)
    before = accuracy(net, demos)
    loss_sum, n = 0.0, 0
    for _ in range(clone.epochs):
        loss_sum, n = 0.0, 0
        for idx in torch.randperm(len(demos), generator=gen).split(clone.batch_size):
            loss = nn.functional.cross_entropy(_logits(net, demos, idx), demos.choice[idx])
            optim.zero_grad(set_to_none=True)
            loss.backward()
            optim.step()
            loss_sum, n = loss_sum + float(loss.detach()), n + 1
    return {"examples": float(len(demos)), "accuracy_before": before,
            "accuracy_after": accuracy(net, demos), "loss": loss_sum / max(n, 1)}
