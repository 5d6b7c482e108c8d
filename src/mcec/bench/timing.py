"""The one timing loop the benchmarks share."""

from __future__ import annotations

import time
from collections.abc import Callable


def rate(fn: Callable[[], object], seconds: float, work_per_call: int = 1) -> float:
    """Work units per second of ``fn`` (``work_per_call`` per call), after a 5-call warm-up,
    over about ``seconds`` and at least 5 calls."""
    for _ in range(5):
        fn()
    n, start = 0, time.perf_counter()
    while True:
        fn()
        n += 1
        el = time.perf_counter() - start
        if el >= seconds and n >= 5:
            return n * work_per_call / el
