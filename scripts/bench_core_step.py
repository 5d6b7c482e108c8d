"""Milliseconds per BatchedCore.step of the fused kernel at B = 1024 (paper preset, random
actions): 5 repeats of 50 steps after 20 warm-up steps. Compare two commits in one session by
running it from two worktrees, alternating (docs/performance.md, 'The needy-distance metric'):

    PYTHONPATH=WORKTREE/src .venv/bin/python scripts/bench_core_step.py LABEL
"""

import time, numpy as np, sys
import mcec
from mcec.sim.core import BatchedCore
cfg = mcec.load_env_config("paper")
b = 1024
core = BatchedCore(cfg, b, backend="numba")
core.seed(list(range(b))); core.reset()
rng = np.random.default_rng(0)
a = rng.uniform(-1, 1, size=(b, 3, 3))
for _ in range(20): core.step(a)
best = []
for rep in range(5):
    t = time.perf_counter()
    for _ in range(50): core.step(a)
    best.append((time.perf_counter() - t) / 50)
print(sys.argv[1], "ms/step", [round(x*1e3, 3) for x in best], "min", round(min(best)*1e3, 3))
