"""Trained actors behind mcec's :class:`~mcec.policies.base.Policy` protocol, so that learned
policies and heuristics run through one evaluator on identical seeds."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
import torch
from numpy.typing import NDArray

from mcec.algos.checkpoint import (
    BEST,
    CheckpointError,
    load_checkpoint,
    load_weights,
    resolve_checkpoint,
    run_folder,
)
from mcec.algos.config import TrainConfig
from mcec.algos.features import hover_deadzone, make_features
from mcec.algos.models import AnyActor, make_actor
from mcec.algos.vecenv import AgentSpec
from mcec.config import EnvConfig
from mcec.policies.base import Information

if TYPE_CHECKING:
    from mcec.envs.vector import BSSNVecEnv


class LearnedPolicy:
    """Deterministic decentralized execution: a_{u_j} = mu_j(o_j) (eq. 24's actors, no noise).

    ``information`` is ``"local"``: the actors read only each UAV's observation (eq. 11).
    ``env_config`` is the environment the policy was trained on (its observation options fix the
    input size); evaluate on that config, or on one with the same spaces. ``hover`` is the
    training run's ``hover_deadzone``: the returned actions are the map of mu_j(o_j) that the
    env received in training (:func:`mcec.algos.features.hover_deadzone`).
    """

    information: Information = "local"

    def __init__(self, actor: AnyActor | torch.nn.Module, name: str, obs_dim: int,
                 num_agents: int,
                 env_config: EnvConfig | None = None, device: str | torch.device = "cpu",
                 hover: float = 0.0) -> None:
        self.actor, self.name = actor, name
        self.obs_dim, self.num_agents = obs_dim, num_agents
        self.env_config = env_config
        self.device = torch.device(device)
        self.hover = hover

    def reset(self, env: BSSNVecEnv | Any, mask: NDArray[np.bool_]) -> None:
        """Stateless: feed-forward actors keep no per-episode memory."""

    @torch.no_grad()
    def act(self, obs: NDArray[np.float32], env: BSSNVecEnv | Any = None) -> NDArray[np.float64]:
        """(B, M, obs_dim) -> (B, M, act_dim) in [-1, 1], after the hover map."""
        if obs.ndim != 3 or obs.shape[1:] != (self.num_agents, self.obs_dim):
            raise ValueError(f"policy {self.name!r} expects observations (B, {self.num_agents}, "
                             f"{self.obs_dim}), got {tuple(obs.shape)}: evaluate it on the env "
                             f"config it was trained on (policy.env_config)")
        x = torch.as_tensor(obs, dtype=torch.float32, device=self.device).transpose(0, 1)
        a = self.actor(x).transpose(0, 1).cpu().numpy().astype(np.float64)
        return hover_deadzone(a, self.hover)


class TargetPolicy(LearnedPolicy):
    """A target-action policy (``action_mode: target``, :mod:`mcec.envs.target`) behind the same
    protocol: the argmax of its logits over the choices available in the controller's state
    (dead nodes masked), or with ``sample_seed`` a draw from their softmax, flown there with
    the velocity commands of that module.

    ``actor`` maps (B, M, obs_dim) to (B, M, K) logits. It reads the env's controller state
    (:meth:`mcec.sim.core.BatchedCore.controller_state`, the information model's view) as the
    heuristics do, so it needs the env in :meth:`act`. With ``jobs`` (``action_mode: job``) it
    keeps a :class:`mcec.envs.target.JobBook` as the training env did: a UAV decides only when
    its job is done.
    """

    information: Information = "global"

    def __init__(self, actor: torch.nn.Module, name: str, obs_dim: int, num_agents: int,
                 env_config: EnvConfig | None = None, device: str | torch.device = "cpu",
                 jobs: bool = False, sample_seed: int | None = None,
                 job_level: float = 1.0) -> None:
        super().__init__(actor, name, obs_dim, num_agents, env_config, device)
        self.jobs, self.job_level = jobs, job_level
        self.book: Any = None
        self.sample_seed = sample_seed
        self.gen = None if sample_seed is None else torch.Generator().manual_seed(sample_seed)

    def reset(self, env: BSSNVecEnv | Any, mask: NDArray[np.bool_]) -> None:
        """Free every UAV of the envs that start a new episode; a batch that starts afresh
        re-seeds the sampling generator (``sample_seed``), so its draws repeat."""
        if self.gen is not None and np.all(mask):
            self.gen.manual_seed(self.sample_seed or 0)
        if self.book is not None and len(mask) == self.book.job.shape[0]:
            self.book.reset(mask)
        else:
            self.book = None  # another batch size: made afresh at the next act()

    @torch.no_grad()
    def act(self, obs: NDArray[np.float32], env: BSSNVecEnv | Any = None) -> NDArray[np.float64]:
        from mcec.envs import target

        if obs.ndim != 3 or obs.shape[1:] != (self.num_agents, self.obs_dim):
            raise ValueError(f"policy {self.name!r} expects observations (B, {self.num_agents}, "
                             f"{self.obs_dim}), got {tuple(obs.shape)}")
        if env is None or self.env_config is None:
            raise ValueError(f"policy {self.name!r} picks targets: act() needs the env")
        state = env.core.controller_state()
        if self.jobs:
            if self.book is None or self.book.job.shape[0] != obs.shape[0]:
                self.book = target.JobBook(self.env_config, obs.shape[0], level=self.job_level)
            self.book.release(state)
            allowed = self.book.mask(state)
        else:
            allowed = target.action_mask(state, self.env_config)
        mask = torch.as_tensor(allowed)
        logits = self.actor(torch.as_tensor(obs, dtype=torch.float32, device=self.device)).cpu()
        masked = torch.where(mask, logits, -torch.inf)
        if self.gen is None:
            choice = masked.argmax(-1).numpy()
        else:
            probs = torch.softmax(masked, dim=-1).reshape(-1, masked.shape[-1])
            choice = torch.multinomial(probs, 1, generator=self.gen).reshape(
                masked.shape[:-1]).numpy()
        if self.jobs:
            choice = self.book.assign(choice)
        return target.commands(state, self.env_config, choice)


def actor_from_payload(payload: dict[str, Any], env_cfg: EnvConfig | None = None,
                       source: object = "checkpoint",
                       ) -> tuple[AnyActor, TrainConfig, dict[str, Any]]:
    """Rebuild the actor of a checkpoint payload (weights loaded), with its input features
    rebuilt from the stored train config and ``env_cfg``, by default the stored env config.
    Weights that do not fit raise :class:`~mcec.algos.checkpoint.CheckpointError` naming
    ``source``.

    Another ``env_cfg`` is for set networks (``features.kind: set``), whose weights fit any N
    and M: the actor is then built for that environment's layout.
    """

    cfg = TrainConfig.model_validate(payload["config"]["train"])
    if env_cfg is None:
        env_data = payload["config"].get("env")
        env_cfg = EnvConfig.model_validate(env_data) if env_data is not None else None
    sp = payload["spaces"]
    act_dim = (int(str(sp["action_bounds"]).split("-")[1]) if cfg.action_mode != "velocity"
               else sp["action_shape"][0])  # K choices (ppo.target_fingerprint)
    spec = AgentSpec(sp["num_agents"], sp["obs_shape"][0], act_dim, sp["state_dim"])
    if cfg.on_policy:
        from mcec.algos.ppo_config import require_torchrl

        require_torchrl(f"{source}: a policy of algo {cfg.algo}")
        from mcec.algos.ppo_networks import deterministic_actor

        low, high = payload.get("action_bounds", (-1.0, 1.0))
        actor: Any = deterministic_actor(cfg, spec, low, high, env_cfg=env_cfg)
        load_weights(actor.net, payload["learner"]["actor"], source, "actor")
        actor.eval()
        return actor, cfg, sp
    actor = make_actor(cfg, spec, make_features(cfg, env_cfg), torch.Generator())
    load_weights(actor, payload["learner"]["actor"], source, "actor")
    actor.eval()
    return actor, cfg, sp


TRANSFERABLE = frozenset({"num_agents", "obs_shape", "obs_bounds", "state_dim"})
"""Fingerprint entries that may differ between training and evaluation env for set networks:
everything that follows from N and M."""


def load_policy(path: str | Path, env_cfg: EnvConfig | None = None) -> LearnedPolicy:
    """A run folder (its validation-selected ``checkpoints/best.pt`` when the run kept one, see
    ``TrainConfig.evaluation.keep_best``, else its newest checkpoint) or a checkpoint file -> a
    :class:`LearnedPolicy`.

    With ``env_cfg``, the checkpoint's spaces are checked against that environment and a mismatch
    raises :class:`~mcec.algos.checkpoint.CheckpointError`; without it the policy carries the
    training env config in ``policy.env_config`` (None for a non-BSSN env). A policy of set
    networks (``features.kind: set``) runs on any N and M (any N only, with
    ``network.set_actor: per_uav``): for it, only the action space and the observation options
    must match, and the actor is built for ``env_cfg``.
    """
    path = run_folder(Path(path))
    best = path / "checkpoints" / BEST
    ckpt = best if path.is_dir() and best.is_file() else resolve_checkpoint(path)
    payload = load_checkpoint(ckpt, complete=True)
    stored_env = payload["config"].get("env")
    trained_on = EnvConfig.model_validate(stored_env) if stored_env is not None else None
    if trained_on is not None:
        trained_on = legacy_depot(trained_on, int(payload["spaces"]["obs_shape"][0]))
    cfg = TrainConfig.model_validate(payload["config"]["train"])
    transfer = cfg.set_networks and env_cfg is not None and not cfg.on_policy
    if env_cfg is not None:
        from mcec.algos.vecenv import fingerprint_mismatch, space_fingerprint
        from mcec.envs.vector import BSSNVecEnv

        actual = space_fingerprint(BSSNVecEnv(env_cfg, 1))
        if cfg.action_mode != "velocity":
            from mcec.envs.target import num_choices

            actual = {**actual, "action_shape": [],
                      "action_bounds": f"discrete-{num_choices(env_cfg)}",
                      "actions": cfg.action_mode}
        diff = fingerprint_mismatch(payload["spaces"], actual)
        if transfer:
            free = (TRANSFERABLE if cfg.network.set_actor == "shared"
                    else TRANSFERABLE - {"num_agents"})  # one actor per UAV: any N, this M
            diff = [d for d in diff if d.partition(":")[0] not in free]
        if diff:
            hint = ""
            if trained_on is not None:
                flags = [f"--set {k}={v}" for k, v in env_differences(trained_on, env_cfg)]
                hint = f". It was trained with: {' '.join(flags)}" if flags else ""
            if transfer and cfg.network.set_actor == "per_uav" and any(
                    d.startswith("num_agents:") for d in diff):
                hint += (". Its set actor has one network per UAV (network.set_actor: "
                         "per_uav), so it runs on any N but only on its own M")
            raise CheckpointError(f"{ckpt}: the checkpoint's spaces do not match the "
                                  f"environment: {'; '.join(diff)}{hint}")
        if trained_on is not None and bool(trained_on.depot_positions) != bool(
                env_cfg.depot_positions):
            flags = [f"--set {k}={v}" for k, v in env_differences(trained_on, env_cfg)
                     if k.startswith("depots.")]
            raise CheckpointError(f"{ckpt}: the policy was trained "
                                  f"{'with' if trained_on.depot_positions else 'without'} depot "
                                  "entries in its observation, this environment has "
                                  f"{'none' if trained_on.depot_positions else 'them'}"
                                  + (f"; evaluate with {' '.join(flags)}" if flags else ""))
        if trained_on is not None and trained_on.observation != env_cfg.observation:
            # Same shapes, different meaning (global_nodes, node_frame, sensing radius, ...).
            flags = [f"--set {k}={v}" for k, v in env_differences(trained_on, env_cfg)
                     if k.startswith("observation.")]
            raise CheckpointError(f"{ckpt}: the policy was trained on other observations than "
                                  f"this environment gives; evaluate with {' '.join(flags)}")
    actor, cfg, sp = actor_from_payload(payload, env_cfg if transfer else None, ckpt)
    obs_dim, agents = sp["obs_shape"][0], sp["num_agents"]
    if transfer:
        assert env_cfg is not None
        obs_dim, agents = actual["obs_shape"][0], actual["num_agents"]
    name = f"{cfg.algo}:{ckpt.parent.parent.name or ckpt.name}"
    if cfg.action_mode != "velocity":
        net = actor.net  # the logits network of the DeterministicActor
        assert isinstance(net, torch.nn.Module)
        return TargetPolicy(net, name, obs_dim, agents, env_cfg or trained_on,
                            jobs=cfg.action_mode == "job",
                            sample_seed=cfg.seed if cfg.ppo.eval_choice == "sample" else None,
                            job_level=cfg.ppo.job_level)
    return LearnedPolicy(actor, name, obs_dim, agents, env_cfg or trained_on,
                         hover=cfg.hover_deadzone)


def legacy_depot(trained_on: EnvConfig, obs_dim: int) -> EnvConfig:
    """The env a checkpoint was trained in. Before 2026-12-22 ``depots.positions_m: null`` put
    one depot at the centre, whose three entries the observation carried; such a checkpoint's
    observation is 3 longer than its stored config now gives, and its env is the stored one with
    that depot made explicit."""
    from mcec.sim.observation import observation_dim

    if trained_on.depot_positions or obs_dim != observation_dim(trained_on) + 3:
        return trained_on
    c = trained_on.scenario.area_size_m / 2.0
    d = trained_on.model_dump(mode="json")
    d["depots"]["positions_m"] = [[c, c]]
    return EnvConfig.model_validate(d)


def env_differences(a: EnvConfig, b: EnvConfig) -> list[tuple[str, Any]]:
    """Dotted keys whose values differ between two env configs, with ``a``'s value."""
    da, db = a.model_dump(mode="json"), b.model_dump(mode="json")
    return [(f"{sec}.{k}", v) for sec, fields in da.items() for k, v in fields.items()
            if db.get(sec, {}).get(k) != v]
