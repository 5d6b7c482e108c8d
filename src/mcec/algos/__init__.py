"""Multi-agent actor-critic trainers: MCEC-MADDPG (section 4.2, Algorithm 1), IDDPG and MATD3 as
settings of one implementation, with batched per-agent networks, checkpoints and exact resume;
MAPPO and IPPO from TorchRL's parts (:mod:`mcec.algos.ppo`, the extra mcec[torchrl])."""

from mcec.algos.checkpoint import CheckpointError, load_checkpoint, save_checkpoint
from mcec.algos.config import FeatureConfig, NetworkConfig, NoiseConfig, TrainConfig
from mcec.algos.dispatch import make_trainer, resume_trainer
from mcec.algos.policy import LearnedPolicy, load_policy
from mcec.algos.trainer import Trainer, bssn_factory

__all__ = [
    "CheckpointError",
    "FeatureConfig",
    "LearnedPolicy",
    "NetworkConfig",
    "NoiseConfig",
    "TrainConfig",
    "Trainer",
    "bssn_factory",
    "load_checkpoint",
    "load_policy",
    "make_trainer",
    "resume_trainer",
    "save_checkpoint",
]
