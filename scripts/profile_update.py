"""Where the MADDPG update's time goes, at the benchmark's settings (`mcec bench train`).

Prints:
- the update's time with a fresh sample each call (what the benchmark times), with batches
  sampled beforehand and cycled (no sampling, but inputs not in cache), and with one batch
  reused (inputs in cache), measured in turns;
- every matrix product of one update: its shapes and strides, calls per update and median time,
  timed one by one under a dispatch mode.

    .venv/bin/python scripts/profile_update.py [--seconds 3] [--hidden 64]
"""

from __future__ import annotations

import argparse
import collections
import time
from typing import Any

import torch
from torch.utils._python_dispatch import TorchDispatchMode

from mcec.algos.config import NetworkConfig, TrainConfig
from mcec.algos.learner import Learner
from mcec.algos.threads import configure_threads
from mcec.bench.timing import rates
from mcec.bench.train import PAPER_SPEC, random_buffer

GEMMS = (torch.ops.aten.bmm.default, torch.ops.aten.baddbmm_.default,
         torch.ops.aten.baddbmm.default, torch.ops.aten.mm.default, torch.ops.aten.addmm.default)


class TimeGemms(TorchDispatchMode):
    """Times each matrix product; everything else runs untouched."""

    def __init__(self) -> None:
        super().__init__()
        self.times: dict[tuple[Any, ...], list[float]] = collections.defaultdict(list)

    def __torch_dispatch__(self, func: Any, types: Any, args: Any = (), kwargs: Any = None) -> Any:
        if func not in GEMMS:
            return func(*args, **(kwargs or {}))
        t0 = time.perf_counter()
        out = func(*args, **(kwargs or {}))
        dt = time.perf_counter() - t0
        key = (func.__name__, tuple((tuple(a.shape), tuple(a.stride())) for a in args
                                    if isinstance(a, torch.Tensor)))
        self.times[key].append(dt)
        return out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seconds", type=float, default=3.0)
    ap.add_argument("--hidden", type=int, default=64)
    args = ap.parse_args()
    configure_threads(1)
    h = (args.hidden, args.hidden)
    cfg = TrainConfig(network=NetworkConfig(actor_hidden=h, critic_hidden=h))
    gen = torch.Generator().manual_seed(0)
    buf = random_buffer(PAPER_SPEC, 20_000, gen)
    learner = Learner(cfg, PAPER_SPEC, torch.Generator().manual_seed(1))
    w = cfg.batch_size
    hot = buf.sample(w, gen)
    cycled = [buf.sample(w, gen) for _ in range(200)]
    k = [0]

    def presampled() -> None:
        k[0] = (k[0] + 1) % len(cycled)
        learner.update(cycled[k[0]])

    r = rates({"sample + update (the benchmark)": lambda: learner.update(buf.sample(w, gen)),
               "update, presampled batches": presampled,
               "update, one batch in cache": lambda: learner.update(hot),
               "sample alone": lambda: buf.sample(w, gen)}, args.seconds)
    print(f"MADDPG update, M={PAPER_SPEC.num_agents}, batch {w}, hidden {h}, one thread")
    for name, rate in r.items():
        print(f"  {name:<34} {1e3 / rate:7.3f} ms")
    n = 40
    mode = TimeGemms()
    with mode:
        for _ in range(n):
            learner.update(buf.sample(w, gen))
    total = 0.0
    print("matrix products of one update (median of each, timed one by one):")
    for key, times in sorted(mode.times.items(), key=lambda kv: -sum(kv[1])):
        med = sorted(times)[len(times) // 2]
        total += sum(times) / n
        print(f"  {len(times) // n:2d} x {1e6 * med:7.1f} us  {key[0]}  {key[1]}")
    print(f"  all: {1e3 * total:.3f} ms per update")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
