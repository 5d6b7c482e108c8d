"""A TorchRL ``EnvBase`` over the batched core: ``mcec.envs.torchrl.BSSNTorchRLEnv``.

Needs the optional extra ``mcec[torchrl]`` (TorchRL and TensorDict 0.14).

Keys follow TorchRL's multi-agent convention (as its VMAS and PettingZoo wrappers), for a
batch of B environments and M UAVs:

- ``("agents", "observation")``: (B, M, obs_dim) float32, eq. (11);
- ``("agents", "action")``: (B, M, 3) float32 in [-1, 1], eq. (12) (values outside are clipped by
  the core, as in the vec env; non-finite values and wrong shapes are refused);
- ``("agents", "reward")``: (B, M, 1) float32, eq. (14);
- ``"state"``: (B, state_dim) float32, the global state of eqs. (8)-(10);
- ``"done"``, ``"terminated"``, ``"truncated"``: (B, 1) bool, shared by the team;
- ``"episode"``: (B, K) float64, the ended episode's summary where ``done`` (0 elsewhere), its
  columns named by :data:`BSSNTorchRLEnv.episode_keys` (:data:`mcec.sim.core.EPISODE_METRICS`).

With ``actions="target"`` (:mod:`mcec.envs.target`), ``("agents", "action")`` is (B, M) int64 in
[0, K), a node, a depot or "stay", and ``("agents", "action_mask")`` (B, M, K) bool says which
choices are available, as TorchRL's ``MaskedCategorical`` reads it. ``actions="job"`` is the
same with each UAV holding its choice until the job is done (:class:`mcec.envs.target.JobBook`):
a busy UAV's mask allows only its job.

Unlike :class:`mcec.envs.vector.BSSNVecEnv`, this env does not reset itself: TorchRL's
collectors and ``rollout`` reset ended environments through ``_reset``, as for any ``EnvBase``.

Seeding is the vec env's: ``set_seed(s)`` gives environment b the generator
``default_rng(s + b)``, so ``set_seed(s)`` then ``reset()`` starts the episodes that
``BSSNVecEnv.reset(seed=s)`` starts, and the same actions give the same steps.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
import torch
from tensordict import TensorDict, TensorDictBase
from torchrl.data import Bounded, Categorical, Composite, Unbounded
from torchrl.envs import EnvBase

from mcec.config import EnvConfig, load_env_config
from mcec.envs import target
from mcec.envs.vector import ACTION_DIM, env_seeds, validate_actions
from mcec.sim.core import EPISODE_METRICS, BatchedCore

__all__ = ["BSSNTorchRLEnv", "VecTorchRLEnv", "delivery_credit", "make_torchrl_env"]


class BSSNTorchRLEnv(EnvBase):
    """B BSSN environments as one TorchRL env with ``batch_size`` (B,); see the module docstring.

    Args:
        cfg: the environment config.
        num_envs: B.
        device: where the output tensors live (the simulator itself runs on the CPU).
        actions: ``"velocity"`` (eq. 12, the paper's), ``"target"`` (:mod:`mcec.envs.target`)
            or ``"job"`` (target actions held until the job is done, the same module).
        delivery_weight: w of a training reward added to eq. 14's, per UAV:
            :func:`delivery_credit` (beyond the paper; 0 leaves eq. 14 alone). The
            ``"episode"`` metrics, the reward reported, are eq. 14's either way.
        job_level: ``actions="job"``: the fraction of E_cap at which a node job ends.
    """

    episode_keys = EPISODE_METRICS
    """The columns of ``"episode"``."""

    def __init__(self, cfg: EnvConfig, num_envs: int, device: str | torch.device = "cpu",
                 actions: str = "velocity", delivery_weight: float = 0.0,
                 job_level: float = 1.0) -> None:
        if not delivery_weight >= 0:
            raise ValueError(f"delivery_weight must be >= 0, got {delivery_weight!r}")
        self.delivery_weight = float(delivery_weight)
        if actions not in ("velocity", "target", "job"):
            raise ValueError(f"actions must be 'velocity', 'target' or 'job', got {actions!r}")
        if isinstance(num_envs, bool) or not isinstance(num_envs, (int, np.integer)) \
                or num_envs < 1:
            raise ValueError(f"num_envs must be a positive int, got {num_envs!r}")
        super().__init__(device=device, batch_size=torch.Size([int(num_envs)]))
        self.cfg = cfg
        self.num_envs = int(num_envs)
        self.core = BatchedCore(cfg, self.num_envs)
        self.num_agents = cfg.scenario.num_uavs
        self.obs_dim, self.state_dim = self.core.obs_dim, self.core.state_dim
        self.episode_steps = cfg.scenario.episode_steps
        self.actions = actions
        self.num_choices = target.num_choices(cfg)
        self.book = (target.JobBook(cfg, self.num_envs, level=job_level) if actions == "job"
                     else None)
        self._seeded = False
        self._make_specs()

    def _make_specs(self) -> None:
        b, m, dev = self.num_envs, self.num_agents, self.device
        agents = (b, m)

        def box(shape: tuple[int, ...]) -> Bounded:
            return Bounded(-1.0, 1.0, shape=shape, dtype=torch.float32, device=dev)

        def flag() -> Bounded:
            return Bounded(False, True, shape=(b, 1), dtype=torch.bool, device=dev)

        seen = {"observation": box((*agents, self.obs_dim))}
        act: Any = box((*agents, ACTION_DIM))
        if self.actions != "velocity":
            k = self.num_choices
            seen["action_mask"] = Bounded(False, True, shape=(*agents, k), dtype=torch.bool,
                                          device=dev)
            act = Categorical(k, shape=agents, dtype=torch.int64, device=dev)
        self.observation_spec = Composite(
            agents=Composite(seen, shape=agents, device=dev),
            state=box((b, self.state_dim)),
            episode=Unbounded(shape=(b, len(EPISODE_METRICS)), dtype=torch.float64, device=dev),
            shape=(b,), device=dev)
        self.action_spec = Composite(
            agents=Composite(action=act, shape=agents, device=dev),
            shape=(b,), device=dev)
        self.reward_spec = Composite(
            agents=Composite(reward=Unbounded(shape=(*agents, 1), dtype=torch.float32,
                                              device=dev), shape=agents, device=dev),
            shape=(b,), device=dev)
        # done, terminated and truncated (B, 1) bool at the root: the team's.
        self.done_spec = Composite(done=flag(), terminated=flag(), truncated=flag(), shape=(b,),
                                   device=dev)

    # ------------------------------------------------------------------ EnvBase
    def _set_seed(self, seed: int | None) -> None:
        self.core.seed(env_seeds(seed, self.num_envs))
        self._seeded = True

    def _reset(self, tensordict: TensorDictBase | None = None, **kwargs: Any) -> TensorDictBase:
        mask = None
        if tensordict is not None and "_reset" in tensordict:
            mask = tensordict.get("_reset").reshape(self.num_envs).cpu().numpy().astype(bool)
        if not self._seeded:  # fresh entropy, as the vec env's reset(seed=None)
            self._set_seed(None)
        self.core.reset(mask)
        if self.book is not None:
            self.book.reset(mask)
        return self._output(self.core.observations(), np.zeros(self.num_envs, bool),
                            np.zeros(self.num_envs, bool), None)

    def _step(self, tensordict: TensorDictBase) -> TensorDictBase:
        action = tensordict.get(("agents", "action")).detach().cpu().numpy()
        if self.actions != "velocity":
            choice = target.validate_choices(action, self.num_envs, self.num_agents,
                                             self.num_choices)
            if self.book is not None:
                choice = self.book.assign(choice)
            actions = target.commands(self.core.controller_state(), self.cfg, choice)
        else:
            actions = validate_actions(action, self.num_envs, self.num_agents)
        before = self.core.state.energy.copy() if self.delivery_weight else None
        res = self.core.step(actions)
        done = res.terminated | res.truncated
        summary = self.core.episode_summary(res.metrics) if done.any() else None
        out = self._output(res.obs, res.terminated, res.truncated, summary, done)
        r = res.rewards
        if before is not None:
            r = r + self.delivery_weight * delivery_credit(
                before, res.targets, res.metrics["energy_delivered_j"], self.cfg)
        out.set(("agents", "reward"), torch.as_tensor(
            r[..., None], dtype=torch.float32, device=self.device))
        return out

    def _output(self, obs: np.ndarray, terminated: np.ndarray, truncated: np.ndarray,
                summary: Mapping[str, np.ndarray] | None,
                done: np.ndarray | None = None) -> TensorDictBase:
        b, dev = self.num_envs, self.device
        if done is None:
            done = terminated | truncated
        episode = np.zeros((b, len(EPISODE_METRICS)))
        if summary is not None:
            episode[done] = np.stack([summary[k] for k in EPISODE_METRICS], axis=1)[done]
        seen = {"observation": torch.as_tensor(obs, device=dev)}
        if self.actions != "velocity":
            state = self.core.controller_state()
            if self.book is None:
                mask = target.action_mask(state, self.cfg)
            else:
                self.book.release(state)
                mask = self.book.mask(state)
            seen["action_mask"] = torch.as_tensor(mask, device=dev)
        return TensorDict({
            "agents": TensorDict(seen, batch_size=(b, self.num_agents), device=dev),
            "state": torch.as_tensor(self.core.global_state(), device=dev),
            "episode": torch.as_tensor(episode, device=dev),
            "done": torch.as_tensor(done, device=dev).reshape(b, 1),
            "terminated": torch.as_tensor(terminated, device=dev).reshape(b, 1),
            "truncated": torch.as_tensor(truncated, device=dev).reshape(b, 1),
        }, batch_size=(b,), device=dev)


def delivery_credit(before_j: np.ndarray, targets: np.ndarray, delivered_j: np.ndarray,
                    cfg: EnvConfig) -> np.ndarray:
    """(B, M) each UAV's share of the energy stored in the nodes in a slot, priced by need:
    ``delivered / E_cap / c x 2 (1 - E_k / E_cap)`` for a UAV charging node k, with c the UAVs
    charging in that env in the slot and E_k node k's energy before the slot; 0 for the others.

    Eq. 14 pays a charge only through the team's mean level, 1/N of it per node, which every
    other event of the slot (a death is -lambda) drowns; this pays the UAV that charged, more for
    a node nearer empty (the deadline).

    Args:
        before_j: (B, N) node energies before the slot, J.
        targets: (B, M) the node each UAV charged in the slot, -1 for none.
        delivered_j: (B,) energy stored in the nodes in the slot, J.
    """
    charging = targets >= 0
    count = np.maximum(charging.sum(axis=1, keepdims=True), 1)
    rows = np.arange(targets.shape[0])[:, None]
    level = before_j[rows, np.maximum(targets, 0)] / cfg.nodes.capacitor_j
    share = delivered_j[:, None] / cfg.nodes.capacitor_j / count
    return np.where(charging, share * 2.0 * (1.0 - np.clip(level, 0.0, 1.0)), 0.0)


def make_torchrl_env(
    num_envs: int,
    preset: str | Path | EnvConfig = "paper",
    overrides: Mapping[str, Any] | None = None,
    device: str | torch.device = "cpu",
    actions: str = "velocity",
) -> BSSNTorchRLEnv:
    """``num_envs`` BSSN environments of a preset (name or YAML path, with dotted overrides) as
    one TorchRL env, with velocity (the paper's) or target actions."""
    return BSSNTorchRLEnv(load_env_config(preset, overrides), num_envs, device, actions)


class VecTorchRLEnv(EnvBase):
    """Any mcec vec env (:class:`mcec.algos.vecenv.VecEnv`, e.g. a PettingZoo env through
    :class:`mcec.envs.pettingzoo_vec.PettingZooVecEnv`) as a TorchRL env, with the keys of
    :class:`BSSNTorchRLEnv`.

    The vec env resets an ended environment in the same step; this wrapper returns that step's
    true last observation and keeps the fresh one for the ``_reset`` TorchRL calls next, so the
    collector sees ordinary episodes. ``"episode"`` holds ``episode_keys`` of the vec env's
    ``infos["episode"]``.
    """

    def __init__(self, vec: Any, episode_keys: tuple[str, ...] = ("episode_reward", "length"),
                 device: str | torch.device = "cpu") -> None:
        b = int(vec.num_envs)
        super().__init__(device=device, batch_size=torch.Size([b]))
        self.vec, self.num_envs, self.num_agents = vec, b, int(vec.num_agents)
        self.episode_keys = tuple(episode_keys)
        self.episode_steps = getattr(vec, "episode_steps", None)
        self._seed: int | None = None
        self._fresh: tuple[np.ndarray, np.ndarray] | None = None
        agents, dev = (b, self.num_agents), self.device
        obs, act = vec.single_observation_space, vec.single_action_space

        def box(space: Any, shape: tuple[int, ...]) -> Any:
            lo, hi = np.broadcast_to(space.low, shape), np.broadcast_to(space.high, shape)
            if np.isfinite(lo).all() and np.isfinite(hi).all():
                return Bounded(torch.as_tensor(lo.copy(), dtype=torch.float32),
                               torch.as_tensor(hi.copy(), dtype=torch.float32), shape=shape,
                               dtype=torch.float32, device=dev)
            return Unbounded(shape=shape, dtype=torch.float32, device=dev)

        self.observation_spec = Composite(
            agents=Composite(observation=box(obs, (*agents, *obs.shape)), shape=agents,
                             device=dev),
            state=Unbounded(shape=(b, int(vec.state_dim)), dtype=torch.float32, device=dev),
            episode=Unbounded(shape=(b, len(self.episode_keys)), dtype=torch.float64,
                              device=dev),
            shape=(b,), device=dev)
        self.action_spec = Composite(
            agents=Composite(action=box(act, (*agents, *act.shape)), shape=agents, device=dev),
            shape=(b,), device=dev)
        self.reward_spec = Composite(
            agents=Composite(reward=Unbounded(shape=(*agents, 1), dtype=torch.float32,
                                              device=dev), shape=agents, device=dev),
            shape=(b,), device=dev)
        self.done_spec = Composite(
            {k: Bounded(False, True, shape=(b, 1), dtype=torch.bool, device=dev)
             for k in ("done", "terminated", "truncated")}, shape=(b,), device=dev)

    def _set_seed(self, seed: int | None) -> None:
        self._seed, self._fresh = seed, None

    def _reset(self, tensordict: TensorDictBase | None = None, **kwargs: Any) -> TensorDictBase:
        partial = tensordict is not None and "_reset" in tensordict \
            and not bool(tensordict.get("_reset").all())
        if partial and self._fresh is not None:  # the vec env reset these in the last step
            obs, state = self._fresh
        else:
            obs, info = self.vec.reset(seed=self._seed)
            self._seed, state = None, info["state"]
        self._fresh = None
        zeros = np.zeros(self.num_envs, bool)
        return self._output(obs, state, zeros, zeros, np.zeros((self.num_envs,
                                                                len(self.episode_keys))))

    def _step(self, tensordict: TensorDictBase) -> TensorDictBase:
        action = tensordict.get(("agents", "action")).detach().cpu().numpy()
        obs, rewards, term, trunc, infos = self.vec.step(action.astype(np.float64))
        done = np.asarray(infos["episode_done"], bool)
        episode = np.zeros((self.num_envs, len(self.episode_keys)))
        if done.any():
            self._fresh = (obs, infos["state"])
            episode[done] = np.stack([np.asarray(infos["episode"][k], np.float64)
                                      for k in self.episode_keys], axis=1)[done]
        out = self._output(infos["final_observation"], infos["final_state"], term, trunc,
                           episode)
        out.set(("agents", "reward"), torch.as_tensor(
            np.asarray(rewards)[..., None], dtype=torch.float32, device=self.device))
        return out

    def _output(self, obs: np.ndarray, state: np.ndarray, terminated: np.ndarray,
                truncated: np.ndarray, episode: np.ndarray) -> TensorDictBase:
        b, dev = self.num_envs, self.device
        terminated, truncated = np.asarray(terminated, bool), np.asarray(truncated, bool)
        return TensorDict({
            "agents": TensorDict({"observation": torch.as_tensor(obs, dtype=torch.float32,
                                                                 device=dev)},
                                 batch_size=(b, self.num_agents), device=dev),
            "state": torch.as_tensor(state, dtype=torch.float32, device=dev),
            "episode": torch.as_tensor(episode, device=dev),
            "done": torch.as_tensor(terminated | truncated, device=dev).reshape(b, 1),
            "terminated": torch.as_tensor(terminated, device=dev).reshape(b, 1),
            "truncated": torch.as_tensor(truncated, device=dev).reshape(b, 1),
        }, batch_size=(b,), device=dev)
