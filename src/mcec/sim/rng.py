"""Counter-based random numbers: a pure function of (environment key, slot, index).

Each environment owns a 32-bit key, drawn from its own ``numpy.random.Generator`` at reset. The
per-slot noise of the consumption process is ``hash(key, t * N + i)``, so stepping B environments
in one batch gives exactly the numbers each would get alone, with no Python loop over
environments and no generator state to carry between slots (the idea of JAX's keys).

The mixer is Wellons' ``lowbias32`` integer hash (bias 0.17 on his avalanche test), applied to
the Weyl sequence ``key + counter * 0x9E3779B9``. 32-bit words keep the batched hash cheap; the
2**32 counters per key cover N * T = 20,000 draws per episode many times over.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

_WEYL = np.uint32(0x9E3779B9)
_M1 = np.uint32(0x7FEB352D)
_M2 = np.uint32(0x846CA68B)
_S16, _S15 = np.uint32(16), np.uint32(15)
_INV_2_32 = 1.0 / 4294967296.0
_SQRT12 = float(np.sqrt(12.0))


def lowbias32(x: NDArray[np.uint32]) -> NDArray[np.uint32]:
    """Wellons' lowbias32 integer hash, elementwise; wraps modulo 2**32."""
    x = x ^ (x >> _S16)
    x = x * _M1
    x = x ^ (x >> _S15)
    x = x * _M2
    return x ^ (x >> _S16)


def counter_bits(keys: NDArray[np.uint32], t: NDArray[np.int64], n: int) -> NDArray[np.uint32]:
    """32 random bits for each (environment b, index i) at slot ``t[b]``.

    Args:
        keys: (B,) per-environment keys.
        t: (B,) slot counters.
        n: indices per environment.
    Returns:
        (B, n) uint32.
    """
    base = (t * n).astype(np.uint32) * _WEYL + keys  # (B,)
    offs = np.arange(n, dtype=np.uint32) * _WEYL
    return lowbias32(base[:, None] + offs[None, :])


def counter_uniform(keys: NDArray[np.uint32], t: NDArray[np.int64], n: int) -> NDArray[np.float64]:
    """Uniform draws on (0, 1), (B, n)."""
    return (counter_bits(keys, t, n).astype(np.float64) + 0.5) * _INV_2_32


def counter_innovation(
    keys: NDArray[np.uint32], t: NDArray[np.int64], n: int
) -> NDArray[np.float64]:
    """Zero-mean, unit-variance draws, (B, n): uniform on (-sqrt(3), sqrt(3)).

    Uniform rather than Gaussian innovations: a sum of many of them (the OU process) is close to
    normal anyway, and they cost a tenth of a Box-Muller transform.
    """
    return (counter_uniform(keys, t, n) - 0.5) * _SQRT12
