"""The floors: doing nothing, and flying at random."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from mcec.policies.base import Information, register

if TYPE_CHECKING:
    from mcec.envs.vector import BSSNVecEnv


@register("idle")
class IdlePolicy:
    """Every UAV hovers where it starts (and so charges whatever node is under it)."""

    name = "idle"
    information: Information = "local"

    def reset(self, env: BSSNVecEnv, mask: NDArray[np.bool_]) -> None:
        """Stateless."""

    def act(self, obs: NDArray[np.float32], env: BSSNVecEnv) -> NDArray[np.float64]:
        return np.zeros((obs.shape[0], obs.shape[1], 3))


@register("random")
class RandomPolicy:
    """Uniform random velocity commands in [-1, 1]^3, from its own seeded generator."""

    name = "random"
    information: Information = "local"

    def __init__(self, seed: int = 0) -> None:
        self._rng = np.random.default_rng(seed)

    def reset(self, env: BSSNVecEnv, mask: NDArray[np.bool_]) -> None:
        """Stateless between episodes (the generator runs on)."""

    def act(self, obs: NDArray[np.float32], env: BSSNVecEnv) -> NDArray[np.float64]:
        return self._rng.uniform(-1.0, 1.0, size=(obs.shape[0], obs.shape[1], 3))
