"""Batched GEMMs with a narrow result, in both orientations, on one thread.

MKL's batched GEMM can be much slower for a result a few columns wide (G, B, o) than for its
transpose (G, o, B); this prints both for the narrow layers of the 64-wide update (the critics'
value, o = 1; the actor's action, o = 2-3; the critics' action input, o = 9) and for o = 15 and
16, either side of the narrow path's threshold: the forward product, the weight gradient and the
input gradient. Then a whole layer forward and backward, plain ``bmm`` under autograd against
``StackedLinear``'s narrow path. docs/performance.md, 'On another host' and 'Thirteenth round'.

    .venv/bin/python scripts/bench_narrow_gemm.py
"""

from __future__ import annotations

import time
from collections.abc import Callable

import torch


def median_us(fn: Callable[[], object], calls: int = 300) -> float:
    for _ in range(20):
        fn()
    times = []
    for _ in range(calls):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return sorted(times)[len(times) // 2] * 1e6


def row(h: torch.Tensor, w: torch.Tensor, g: torch.Tensor) -> str:
    """One output width: forward, weight gradient, input gradient, as written | transposed."""
    fwd = (median_us(lambda: torch.bmm(h, w)),
           median_us(lambda: torch.bmm(w.transpose(1, 2), h.transpose(1, 2))))
    grad_w = (median_us(lambda: torch.bmm(h.transpose(1, 2), g)),
              median_us(lambda: torch.bmm(g.transpose(1, 2), h)))
    grad_x = (median_us(lambda: torch.bmm(g, w.transpose(1, 2))),
              median_us(lambda: torch.bmm(w, g.transpose(1, 2))))
    return (f"out {w.shape[2]}: forward {fwd[0]:6.1f} | {fwd[1]:6.1f}   weight grad "
            f"{grad_w[0]:6.1f} | {grad_w[1]:6.1f}   input grad {grad_x[0]:6.1f} | {grad_x[1]:6.1f}")


def layer_row(o: int, gen: torch.Generator) -> str:
    """A whole layer of ``o`` outputs, forward and backward (input, weight and bias gradients):
    ``bmm`` plus bias under autograd against ``StackedLinear`` (its narrow path below 16)."""
    from mcec.algos.networks import StackedLinear

    layer = StackedLinear(3, 64, o, gen)
    x = torch.randn(3, 256, 64, generator=gen, requires_grad=True)
    g = torch.randn(3, 256, o, generator=gen)
    w, b = layer.weight, layer.bias
    assert b is not None

    def plain() -> None:
        torch.bmm(x, w).add_(b).backward(g)

    def stacked() -> None:
        layer(x).backward(g)

    return f"layer, out {o}: bmm + autograd {median_us(plain):6.1f} | StackedLinear " \
           f"{median_us(stacked):6.1f}"


def main() -> int:
    torch.set_num_threads(1)
    gen = torch.Generator().manual_seed(0)
    h = torch.randn(3, 256, 64, generator=gen)
    print("median us, (G, B, in) = (3, 256, 64): as written | transposed")
    for o in (1, 2, 3, 9, 15, 16):
        print(row(h, torch.randn(3, 64, o, generator=gen), torch.randn(3, 256, o, generator=gen)))
    for o in (1, 3, 16):
        print(layer_row(o, gen))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
