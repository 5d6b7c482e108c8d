"""Which trainer trains a config: :class:`mcec.algos.trainer.Trainer` (maddpg, iddpg, matd3) or
:class:`mcec.algos.ppo.PPOTrainer` (mappo, ippo, on TorchRL, an optional extra)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from mcec.algos.config import TrainConfig
from mcec.algos.ppo_config import PPO_ALGOS, require_torchrl
from mcec.algos.resume import EnvFactory, read_config
from mcec.algos.trainer import Trainer
from mcec.config import EnvConfig


def trainer_class(algo: str) -> Any:
    """The trainer class of ``algo``; a clear error when mappo/ippo lack TorchRL."""
    if algo not in PPO_ALGOS:
        return Trainer
    require_torchrl(f"algo {algo}")
    # TorchRL is the optional extra mcec[torchrl]: imported only by the runs that use it.
    from mcec.algos.ppo import PPOTrainer

    return PPOTrainer


def make_trainer(cfg: TrainConfig, make_env: EnvFactory, run_dir: Path,
                 env_cfg: EnvConfig | None = None, progress: bool = False) -> Any:
    """A new run of ``cfg`` in ``run_dir`` (arguments as :class:`~mcec.algos.trainer.Trainer`)."""
    return trainer_class(cfg.algo)(cfg, make_env, run_dir, env_cfg, progress)


def resume_trainer(path: Path, make_env: EnvFactory | None = None,
                   progress: bool = False) -> Any:
    """Continue the run of ``path`` (a run folder, or a checkpoint in ``RUN/checkpoints``) with
    the trainer of its stored algorithm."""
    path = Path(path)
    run_dir = path if path.is_dir() else path.parent.parent
    algo = "maddpg"
    if (run_dir / "config.yaml").is_file():
        train = read_config(run_dir).get("train") or {}
        algo = train.get("algo", "maddpg") if isinstance(train, dict) else "maddpg"
    return trainer_class(str(algo)).resume(path, make_env, progress)
