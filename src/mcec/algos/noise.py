"""Exploration noise xi of eq. (16): Gaussian or Ornstein-Uhlenbeck, annealed linearly."""

from __future__ import annotations

from typing import Any

import numpy as np
import torch
from numpy.typing import NDArray

from mcec.algos.config import NoiseConfig

OU_THETA = 0.15
"""The OU process's mean reversion per step (DDPG's value)."""


class ExplorationNoise:
    """Noise for (B, M, A) actions from its own ``numpy.random.Generator``.

    The scale sigma falls linearly from ``sigma_start`` to ``sigma_end`` over
    ``anneal_fraction * total_steps`` env steps (per environment). OU keeps one process per
    environment, agent and action component; :meth:`reset` restarts it where an episode ends.
    """

    def __init__(self, cfg: NoiseConfig, shape: tuple[int, int, int], total_steps: int,
                 rng: np.random.Generator) -> None:
        self.cfg, self.shape, self.rng = cfg, shape, rng
        self.anneal_steps = max(1, round(cfg.anneal_fraction * total_steps))
        self.ou = np.zeros(shape)

    def sigma(self, step: int) -> float:
        """The noise scale after ``step`` env steps (per environment)."""
        frac = min(1.0, step / self.anneal_steps)
        return self.cfg.sigma_start + (self.cfg.sigma_end - self.cfg.sigma_start) * frac

    def sample(self, step: int) -> NDArray[np.float64]:
        """(B, M, A) noise to add to the deterministic actions."""
        sigma = self.sigma(step)
        eps = self.rng.standard_normal(self.shape)
        if self.cfg.kind == "gaussian":
            return sigma * eps
        # dx = -theta x + sigma dW: unit-variance innovations, scaled at use so annealing applies.
        self.ou += -OU_THETA * self.ou + eps
        return sigma * self.ou * np.sqrt(OU_THETA * (2.0 - OU_THETA))

    def reset(self, mask: NDArray[np.bool_]) -> None:
        """Restart the OU processes of the environments where ``mask`` is True."""
        self.ou[mask] = 0.0

    def state_dict(self) -> dict[str, Any]:
        return {"ou": torch.from_numpy(self.ou.copy()), "rng": self.rng.bit_generator.state}

    def load_state_dict(self, d: dict[str, Any]) -> None:
        self.ou = d["ou"].numpy().astype(np.float64).reshape(self.shape)
        self.rng.bit_generator.state = d["rng"]
