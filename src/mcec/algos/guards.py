"""Checks the trainer makes before and while it trains, each failing with a message that says
what to change: the device, the replay buffer's memory, a checkpoint of another run, and
divergence (:class:`TrainingDiverged`)."""

from __future__ import annotations

import itertools
from pathlib import Path
from typing import Any

import torch
import yaml

from mcec.algos.checkpoint import CheckpointError
from mcec.algos.config import TrainConfig
from mcec.algos.vecenv import AgentSpec


def check_same_run(run_dir: Path, ckpt: Path, payload: dict[str, Any]) -> None:
    """A checkpoint dropped into another run's folder would resume silently and cut that run's
    logs: refuse it when its configuration is not the folder's config.yaml."""
    from mcec.config import flatten

    cfg_file = run_dir / "config.yaml"
    if not cfg_file.is_file():
        return
    stored = yaml.safe_load(cfg_file.read_text()) or {}
    theirs = payload.get("config") or {}
    diff = []
    for sec in ("train", "env"):
        a, b = flatten(stored.get(sec) or {}), flatten(theirs.get(sec) or {})
        diff += sorted(f"{sec}.{k}" for k in a.keys() | b.keys() if a.get(k) != b.get(k))
    if diff:
        shown = ", ".join(diff[:4]) + (" ..." if len(diff) > 4 else "")
        raise CheckpointError(f"{ckpt}: not this run's checkpoint: its configuration differs "
                              f"from {cfg_file} in {shown}")


class TrainingDiverged(RuntimeError):
    """The learner's losses or gradients stopped being finite; nothing after the last checkpoint
    is saved."""


def check_device(device: str) -> None:
    """A :class:`ConfigError` naming ``device`` when this machine cannot train on it."""
    from mcec.config import ConfigError

    kind = torch.device(device).type  # the syntax was checked by TrainConfig
    if kind == "cuda" and not torch.cuda.is_available():
        raise ConfigError(f"train.device: {device!r}, but this machine has no usable CUDA GPU "
                          "(or PyTorch is a CPU build); use device=cpu")
    if kind == "mps" and not torch.backends.mps.is_available():
        raise ConfigError(f"train.device: {device!r} is not available on this machine")


def _memory() -> float | None:
    import os

    try:
        return float(os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES"))
    except (ValueError, OSError, AttributeError):  # not a POSIX machine: no check
        return None


def check_buffer_memory(cfg: TrainConfig, spec: AgentSpec, limit: float = 0.8) -> None:
    """Refuse a replay buffer larger than ``limit`` of this machine's memory, with its size."""
    from mcec.config import ConfigError

    per = 4 * (spec.num_agents * (2 * spec.obs_dim + spec.act_dim + 1) + 2 * spec.state_dim + 3)
    need = float(cfg.buffer_size) * per
    total = _memory()
    if total is not None and need > limit * total:
        raise ConfigError(f"train.buffer_size: {cfg.buffer_size:,} transitions need about "
                          f"{need / 1e9:.3g} GB, more than {limit:.0%} of this machine's "
                          f"{total / 1e9:.3g} GB")


def mlp_parameters(widths: list[int]) -> int:
    """Weights and biases of a fully connected network with these layer widths."""
    return sum((a + 1) * b for a, b in itertools.pairwise(widths))


def check_network_memory(cfg: TrainConfig, spec: AgentSpec, limit: float = 0.5) -> None:
    """Refuse hidden layers whose networks (online and target, with Adam's two moments: 4 copies
    of every parameter, float32, one actor and one critic per agent) would take more than
    ``limit`` of this machine's memory. MLP widths over the raw observation: an upper bound for
    the feature and set networks, whose inputs are no wider."""
    from mcec.config import ConfigError

    net, m = cfg.network, spec.num_agents
    joint = m * (spec.obs_dim + spec.act_dim) + spec.state_dim
    need = 16.0 * m * (mlp_parameters([spec.obs_dim, *net.actor_hidden, spec.act_dim])
                       + mlp_parameters([joint, *net.critic_hidden, 1]))
    total = _memory()
    if total is not None and need > limit * total:
        raise ConfigError(f"train.network: actor_hidden {list(net.actor_hidden)} and "
                          f"critic_hidden {list(net.critic_hidden)} need about {need / 1e9:.3g} "
                          f"GB of parameters, more than {limit:.0%} of this machine's "
                          f"{total / 1e9:.3g} GB")
