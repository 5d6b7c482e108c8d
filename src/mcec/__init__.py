"""mcec: multi-UAV collaborative energy charging for battery-free SWIPT sensor networks."""

from mcec.config import ConfigError, EnvConfig, load_env_config
from mcec.envs import BSSNParallelEnv, BSSNVecEnv, make_env, make_vec_env

__version__ = "0.1.0"

__all__ = [
    "BSSNParallelEnv",
    "BSSNVecEnv",
    "ConfigError",
    "EnvConfig",
    "__version__",
    "load_env_config",
    "make_env",
    "make_vec_env",
]
