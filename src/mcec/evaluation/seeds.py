"""The seed policy: evaluation seeds are fixed and disjoint from training seeds.

- Evaluation seed k (k = 0, 1, 2, ...) is ``EVAL_SEED_BASE + k``: ``mcec evaluate --seeds S`` uses
  1_000_000 ... 1_000_000 + S - 1, always the same ones, so the same command gives the same numbers.
- Validation during training uses indices from VALIDATION_START = 100,000 on, never the first
  ones above.
- Training (and tuning) seeds lie in [0, TRAIN_SEED_LIMIT). A vector env seeded with an int s
  seeds its environment b with s + b, so a trainer with B environments must keep s + B - 1 below
  the limit; :func:`check_train_seeds` says so.

Each environment seed drives that environment's own generator (``numpy.random.default_rng``), from
which its consecutive episodes are drawn; see :class:`mcec.sim.core.BatchedCore`.
"""

from __future__ import annotations

EVAL_SEED_BASE = 1_000_000
"""Evaluation seed k is EVAL_SEED_BASE + k."""

TRAIN_SEED_LIMIT = EVAL_SEED_BASE
"""Training seeds are the integers in [0, TRAIN_SEED_LIMIT)."""

VALIDATION_START = 100_000
"""Periodic evaluation during training uses evaluation seed indices from here on
(``eval_seeds(n, start=VALIDATION_START)``), so that choosing a checkpoint or a hyperparameter
from a training curve never selects on the seeds that final results are reported on."""


def eval_seeds(count: int, start: int = 0) -> list[int]:
    """Evaluation seeds ``start`` .. ``start + count - 1`` (indices k, offset by the base)."""
    if count < 1:
        raise ValueError(f"need at least one evaluation seed, got {count}")
    if start < 0:
        raise ValueError(f"the first seed index must be >= 0, got {start}")
    return [EVAL_SEED_BASE + start + k for k in range(count)]


def is_eval_seed(seed: int) -> bool:
    """Whether ``seed`` is reserved for evaluation."""
    return seed >= EVAL_SEED_BASE


def check_train_seeds(seed: int, num_envs: int = 1) -> None:
    """Raise ValueError if a trainer seeded with ``seed`` over ``num_envs`` environments would
    touch an evaluation seed (or use a negative one)."""
    if seed < 0 or seed + num_envs > TRAIN_SEED_LIMIT:
        raise ValueError(
            f"training seeds {seed}..{seed + num_envs - 1} must lie in [0, {TRAIN_SEED_LIMIT}); "
            f"seeds from {EVAL_SEED_BASE} on are reserved for evaluation"
        )
