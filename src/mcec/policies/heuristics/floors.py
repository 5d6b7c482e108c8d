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
    """Uniform random velocity commands in [-1, 1]^3.

    Each environment gets its own generator at every episode start, seeded from ``seed`` and
    that episode's key, so an episode's commands depend only on its seed, not on the batch it
    runs in.
    """

    name = "random"
    information: Information = "local"

    def __init__(self, seed: int = 0) -> None:
        self.seed = seed
        self._rngs: list[np.random.Generator] = []

    def reset(self, env: BSSNVecEnv, mask: NDArray[np.bool_]) -> None:
        """A fresh generator for each masked environment's new episode."""
        keys = env.core.state.key
        if len(self._rngs) != len(keys):
            self._rngs = [np.random.default_rng([self.seed, int(k)]) for k in keys]
        for b in np.flatnonzero(mask):
            self._rngs[b] = np.random.default_rng([self.seed, int(keys[b])])

    def act(self, obs: NDArray[np.float32], env: BSSNVecEnv) -> NDArray[np.float64]:
        if len(self._rngs) != obs.shape[0]:
            self.reset(env, np.ones(obs.shape[0], dtype=bool))
        return np.stack([g.uniform(-1.0, 1.0, size=(obs.shape[1], 3)) for g in self._rngs])
