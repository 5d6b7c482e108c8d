"""The seed policy: evaluation seeds are fixed and disjoint from training seeds.

- Evaluation seed k (k = 0, 1, 2, ...) is ``EVAL_SEED_BASE + k``: ``mcec evaluate --seeds S`` uses
  1_000_000 ... 1_000_000 + S - 1, always the same ones, so the same command gives the same numbers.
- Validation during training uses indices from VALIDATION_START = 100,000 on, never the first
  ones above.
- Training (and tuning) seeds lie in [0, TRAIN_SEED_LIMIT). A vector env seeded with an int s
  seeds its environment b with s + b, so a trainer with B environments must keep s + B - 1 below
  the limit; :func:`check_train_seeds` says so.

Node layouts (maps) follow the same policy, on their own range of ``scenario.layout_seed``:

- Test layout k is ``LAYOUT_TEST_BASE + k``: ``mcec evaluate --layouts L`` (``eval.layouts`` in a
  sweep) plays every held-out seed on each of the maps 1_000_000 ... 1_000_000 + L - 1.
- Validation layouts are test-range indices from ``LAYOUT_VALIDATION_START`` on.
- Training and tuning layouts lie in [0, TRAIN_LAYOUT_LIMIT). Layout 0, the default, is the paper's
  fixed deployment: every episode of a ``layout: fixed`` config plays on it. A ``layout: random``
  config draws each episode's map from its environment's generator, seeded by a training seed,
  which is another stream than ``default_rng(layout_seed)``: it never replays a test map.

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


LAYOUT_TEST_BASE = 1_000_000
"""Test layout k is ``scenario.layout_seed = LAYOUT_TEST_BASE + k``."""

TRAIN_LAYOUT_LIMIT = LAYOUT_TEST_BASE
"""Training (and tuning) layout seeds are the integers in [0, TRAIN_LAYOUT_LIMIT)."""

LAYOUT_VALIDATION_START = 100_000
"""Validation layouts are test-range indices from here on, never the first ones."""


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


def heldout_layouts(count: int, start: int = 0) -> list[int]:
    """Held-out layout seeds ``LAYOUT_TEST_BASE + start`` .. ``+ start + count - 1``."""
    if count < 0:
        raise ValueError(f"the number of test layouts must be >= 0, got {count}")
    if start < 0:
        raise ValueError(f"the first layout index must be >= 0, got {start}")
    return [LAYOUT_TEST_BASE + start + k for k in range(count)]


def validation_layouts(count: int) -> list[int]:
    """Validation layout seeds: test-range indices from :data:`LAYOUT_VALIDATION_START`."""
    return heldout_layouts(count, start=LAYOUT_VALIDATION_START)


def train_layouts(count: int, start: int = 0) -> list[int]:
    """Training (tuning) layout seeds ``start`` .. ``start + count - 1``, below the limit."""
    if count < 1:
        raise ValueError(f"need at least one training layout, got {count}")
    if start < 0 or start + count > TRAIN_LAYOUT_LIMIT:
        raise ValueError(f"training layouts {start}..{start + count - 1} must lie in "
                         f"[0, {TRAIN_LAYOUT_LIMIT})")
    return list(range(start, start + count))


def is_test_layout(layout_seed: int) -> bool:
    """Whether ``layout_seed`` is a held-out (test or validation) node map."""
    return layout_seed >= LAYOUT_TEST_BASE


def check_train_layout(layout: str, layout_seed: int) -> None:
    """Raise ValueError if a training (or tuning) config would play on a held-out node map."""
    if layout == "fixed" and is_test_layout(layout_seed):
        raise ValueError(
            f"scenario.layout_seed {layout_seed} is a held-out layout (seeds from "
            f"{LAYOUT_TEST_BASE} on are reserved for evaluation); train on one below it"
        )
