"""Environment interfaces: the batched vector env and the PettingZoo adapter."""

from mcec.envs.parallel import BSSNParallelEnv, make_env
from mcec.envs.vector import BSSNVecEnv, make_vec_env

__all__ = ["BSSNParallelEnv", "BSSNVecEnv", "make_env", "make_vec_env"]
