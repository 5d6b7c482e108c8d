"""Milliseconds per BatchedCore.step of the fused kernel at B = 1024 (paper preset, random
actions): 5 repeats of 50 steps after 20 warm-up steps. Compare two commits in one session by
running it from two worktrees, alternating (docs/performance.md, 'The needy-distance metric'):

    PYTHONPATH=WORKTREE/src .venv/bin/python scripts/bench_core_step.py LABEL
"""

from __future__ import annotations

import sys
import time

import numpy as np

import mcec
from mcec.sim.core import BatchedCore


def main(label: str, b: int = 1024) -> None:
    core = BatchedCore(mcec.load_env_config("paper"), b, backend="numba")
    core.seed(list(range(b)))
    core.reset()
    a = np.random.default_rng(0).uniform(-1, 1, size=(b, 3, 3))
    for _ in range(20):
        core.step(a)
    times = []
    for _ in range(5):
        t = time.perf_counter()
        for _ in range(50):
            core.step(a)
        times.append((time.perf_counter() - t) / 50)
    print(label, "ms/step", [round(x * 1e3, 3) for x in times], "min", round(min(times) * 1e3, 3))


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "this")
