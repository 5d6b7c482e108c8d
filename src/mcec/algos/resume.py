"""Where a resumed run continues from: its newest loadable checkpoint, a named one, or (a run
killed before its first checkpoint) its config.yaml; :meth:`mcec.algos.trainer.Trainer.resume`
builds the trainer from what these return."""

from __future__ import annotations

import shutil
import warnings
from collections.abc import Callable
from pathlib import Path
from typing import Any

import yaml

from mcec.algos.checkpoint import (
    CheckpointError,
    list_checkpoints,
    load_checkpoint,
    newest_valid,
    resolve_checkpoint,
)
from mcec.algos.config import TrainConfig
from mcec.algos.guards import check_same_run
from mcec.algos.vecenv import VecEnv
from mcec.config import EnvConfig

EnvFactory = Callable[[int], VecEnv]


def bssn_factory(env_cfg: EnvConfig) -> EnvFactory:
    from mcec.envs.vector import BSSNVecEnv

    return lambda n: BSSNVecEnv(env_cfg, n)


def locate(path: Path) -> tuple[Path, Path | None, dict[str, Any] | None]:
    """(run folder, checkpoint, its payload) to resume ``path`` (a run folder or a checkpoint
    file inside ``RUN/checkpoints``) from; checkpoint and payload are None for a run folder with
    a config.yaml and no checkpoint (start it again)."""
    folder = path / "checkpoints" if (path / "checkpoints").is_dir() else path
    if path.is_dir() and not list_checkpoints(folder) and (path / "config.yaml").is_file():
        return path, None, None
    if path.is_dir():
        ckpt, payload, skipped = newest_valid(folder)
        for line in skipped:
            warnings.warn(f"skipped a checkpoint that does not load, resuming from {ckpt.name}:"
                          f" {line}", RuntimeWarning, stacklevel=3)
    else:
        ckpt = resolve_checkpoint(path)
        payload = load_checkpoint(ckpt, complete=True)
    run_dir = path if path.is_dir() else ckpt.parent.parent
    if payload.get("policy_only"):
        raise CheckpointError(f"{ckpt}: an archived policy (the actor's weights only, "
                              "mcec archive): it evaluates with --policy, it does not resume")
    check_same_run(run_dir, ckpt, payload)
    return run_dir, ckpt, payload


def configs(data: dict[str, Any], where: object) -> tuple[TrainConfig, EnvConfig | None]:
    """The training and env configs of a checkpoint's ``config`` or a config.yaml."""
    if "train" not in data:
        raise CheckpointError(f"{where}: config.yaml has no train: section")
    env = data.get("env")
    return (TrainConfig.model_validate(data["train"]),
            EnvConfig.model_validate(env) if env else None)


def factory(make_env: EnvFactory | None, env_cfg: EnvConfig | None, where: object
            ) -> EnvFactory:
    if make_env is not None:
        return make_env
    if env_cfg is None:
        raise CheckpointError(f"{where}: trained on a non-BSSN env; pass make_env")
    return bssn_factory(env_cfg)


def read_config(run_dir: Path) -> dict[str, Any]:
    """A run folder's config.yaml (``train:`` and ``env:``)."""
    data = yaml.safe_load((run_dir / "config.yaml").read_text()) or {}
    return data if isinstance(data, dict) else {}


def restart(run_dir: Path) -> None:
    """Clear the outputs of a run that starts again from episode 0 with its config.yaml."""
    warnings.warn(f"{run_dir}: no checkpoint; the run starts again from episode 0 with its "
                  "config.yaml", RuntimeWarning, stacklevel=3)
    for name in ("metrics.csv", "eval.csv", "summary.json"):
        (run_dir / name).unlink(missing_ok=True)
    shutil.rmtree(run_dir / "tb", ignore_errors=True)


def abandon_newer(ckpt: Path) -> None:
    """Resuming from an older checkpoint abandons the newer ones' timeline (the CSVs were cut
    back to it): set them aside so that no later lookup picks them."""
    for newer in list_checkpoints(ckpt.parent):
        if newer.name > ckpt.name:
            newer.rename(newer.with_name(f"abandoned-{newer.name}"))
