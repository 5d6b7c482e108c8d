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


def rates(fns: dict[str, Callable[[], object]], seconds: float,
          turn: float = 0.1) -> dict[str, float]:
    """Calls per second of each of ``fns``, measured in turns: each runs for about ``turn``
    seconds (at least one call), then the next, until each has run for about ``seconds``.

    On a machine shared with other jobs the load changes over seconds; taking turns exposes
    every function to the same load, so their ratios stay meaningful where back-to-back
    ``rate`` calls drift apart. Each is warmed up with 5 calls first.
    """
    for fn in fns.values():
        for _ in range(5):
            fn()
    calls = dict.fromkeys(fns, 0)
    spent = dict.fromkeys(fns, 0.0)
    while min(spent.values()) < seconds:
        for name, fn in fns.items():
            start = time.perf_counter()
            n, el = 0, 0.0
            while n == 0 or el < turn:
                fn()
                n += 1
                el = time.perf_counter() - start
            calls[name] += n
            spent[name] += el
    return {name: calls[name] / spent[name] for name in fns}
