"""mcec: multi-UAV collaborative energy charging for battery-free SWIPT sensor networks."""

from typing import Any

from mcec.config import ConfigError, EnvConfig, load_env_config
from mcec.envs import BSSNParallelEnv, BSSNVecEnv, make_env, make_vec_env
from mcec.version import __version__


def __getattr__(name: str) -> Any:
    """``mcec.evaluate`` and ``mcec.train`` (:mod:`mcec.api`), imported on first use: ``train``
    loads PyTorch, which ``import mcec`` does not."""
    if name in ("evaluate", "train"):
        from mcec import api

        return getattr(api, name)
    raise AttributeError(f"module 'mcec' has no attribute {name!r}")


__all__ = [
    "BSSNParallelEnv",
    "BSSNVecEnv",
    "ConfigError",
    "EnvConfig",
    "__version__",
    "evaluate",
    "load_env_config",
    "make_env",
    "make_vec_env",
    "train",
]
