"""``mcec train``: MADDPG / IDDPG / MATD3, or MAPPO / IPPO (mcec[torchrl]), on the batched
simulator; writes a run folder.

A config file holds the env sections (as ``configs/paper.yaml``) and optionally a ``train:``
section (:class:`mcec.algos.config.TrainConfig`). ``--set`` routes a key by its first part: a
TrainConfig field (``--set batch_size=64``, or ``train.batch_size=64``) goes to the trainer,
anything else to the env (``--set scenario.episode_steps=20``).
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path
from typing import Any

from mcec.commands.common import add_env_args, overrides, plain, writable
from mcec.config import ConfigError


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("train", help="train MADDPG / IDDPG / MATD3 / MAPPO / IPPO (see "
                       "docs/training.md)", description=plain(__doc__))
    add_env_args(p)
    p.add_argument("--algo", choices=["maddpg", "iddpg", "matd3", "mappo", "ippo"],
                   default=None, help="algorithm (default: the config's, maddpg; mappo and ippo "
                   "need mcec[torchrl])")
    p.add_argument("--seed", type=int, default=None, help="training seed (default 0)")
    p.add_argument("--device", default=None, help="torch device, e.g. cuda (default cpu)")
    p.add_argument("--out", type=Path, default=None,
                   help="run folder (default runs/train/ALGO-sSEED-TIME)")
    p.add_argument("--resume", type=Path, default=None, metavar="RUN_FOLDER",
                   help="continue a run from its newest checkpoint (or from a checkpoint file)")
    p.add_argument("--no-progress", action="store_true", help="hide the progress bar")
    p.set_defaults(func=run)


def split_overrides(items: dict[str, Any]) -> tuple[dict[str, Any], dict[str, Any]]:
    """(train overrides, env overrides) by the key's first part."""
    from mcec.algos.config import TrainConfig
    from mcec.config.legacy import MOVED, RETIRED

    train, env = {}, {}
    for key, value in items.items():
        head, _, rest = key.partition(".")
        if head == "train" and rest:
            train[rest] = value
        elif head in TrainConfig.model_fields or key in RETIRED or key in MOVED:
            train[key] = value
        else:
            env[key] = value
    return train, env


def resolve_configs(preset: str, items: dict[str, Any], cli: dict[str, Any]) -> tuple[Any, Any]:
    """(TrainConfig, EnvConfig) from a preset or YAML file, ``--set`` items and CLI flags."""
    from mcec.algos.config import TrainConfig
    from mcec.config import EnvConfig, apply_overrides, build, load_yaml, resolve_preset

    data = load_yaml(resolve_preset(preset))
    train_data = data.pop("train", None) or {}
    if not isinstance(train_data, dict):
        raise ConfigError("train: must be a mapping of TrainConfig fields")
    env_data = data["env"] if isinstance(data.get("env"), dict) else data
    train_over, env_over = split_overrides(items)
    train_over.update({k: v for k, v in cli.items() if v is not None})
    train_cfg = build(TrainConfig, apply_overrides(train_data, train_over), prefix="train")
    env_data = apply_overrides(apply_overrides(env_data, train_cfg.env_overrides), env_over)
    return train_cfg, build(EnvConfig, env_data)


def run(args: argparse.Namespace) -> int:
    from mcec.algos import CheckpointError, bssn_factory, make_trainer, resume_trainer

    progress = not args.no_progress
    try:
        if args.resume is not None:
            if args.overrides or args.algo or args.seed is not None or args.out or args.device:
                raise ConfigError("--resume continues a run with its stored config: drop "
                                  "--set/--algo/--seed/--out/--device")
            trainer = resume_trainer(args.resume, progress=progress)
        else:
            cli = {"algo": args.algo, "seed": args.seed, "device": args.device}
            train_cfg, env_cfg = resolve_configs(args.preset, overrides(args), cli)
            out = args.out or Path("runs/train") / (
                f"{train_cfg.algo}-s{train_cfg.seed}-{time.strftime('%Y%m%d-%H%M%S')}")
            if (out / "config.yaml").exists():
                raise ConfigError(f"{out} already holds a run: use --resume {out} or "
                                  "another --out")
            writable(out)
            trainer = make_trainer(train_cfg, bssn_factory(env_cfg), out, env_cfg, progress)
    except CheckpointError as exc:
        print(f"mcec train: {exc}", file=sys.stderr)
        return 2
    print(f"run folder: {trainer.run_dir}")
    from mcec.algos.guards import TrainingDiverged

    try:
        result = trainer.train()
    except TrainingDiverged as exc:
        print(f"mcec train: {exc}", file=sys.stderr)
        return 1
    keys = ("survival_rate", "avg_residual_energy_j", "dead_nodes", "episode_reward")
    shown = ", ".join(f"{k} {result[k]:.4g}" for k in keys if k in result)
    print(f"final evaluation on {trainer.cfg.evaluation.episodes} held-out seeds: {shown}")
    return 0
