"""Counter-based random numbers: a pure function of (environment key, slot, index).

Each environment owns a 64-bit key, drawn from its own ``numpy.random.Generator`` at reset. The
per-slot noise of the consumption process is word ``t * N + i`` of the SplitMix64 stream seeded
with that key (Steele, Lea, Flood 2014: ``mix64(key + (counter + 1) * golden)``), so stepping B
environments in one batch gives exactly the numbers each would get alone, with no Python loop over
environments and no generator state to carry between slots (the idea of JAX's keys). Two keys give
overlapping streams only if they differ by a multiple of the golden gamma smaller than the
episode's N * T draws: with 64-bit keys, a chance of about N * T / 2**64 per pair.
"""

from __future__ import annotations

from typing import cast

import numpy as np
from numpy.typing import NDArray

GOLDEN = 0x9E3779B97F4A7C15
_GOLDEN = np.uint64(GOLDEN)
_M1 = np.uint64(0xBF58476D1CE4E5B9)
_M2 = np.uint64(0x94D049BB133111EB)
_S30, _S27, _S31, _S11 = np.uint64(30), np.uint64(27), np.uint64(31), np.uint64(11)
_INV_2_53 = 1.0 / 9007199254740992.0
_SQRT12 = float(np.sqrt(12.0))


def mix64(x: NDArray[np.uint64]) -> NDArray[np.uint64]:
    """SplitMix64's output function, elementwise; wraps modulo 2**64."""
    x = x ^ (x >> _S30)
    x = x * _M1
    x = x ^ (x >> _S27)
    x = x * _M2
    return x ^ (x >> _S31)


def counter_bits(keys: NDArray[np.uint64], t: NDArray[np.int64], n: int) -> NDArray[np.uint64]:
    """64 random bits for each (environment b, index i) at slot ``t[b]``.

    Args:
        keys: (B,) per-environment keys.
        t: (B,) slot counters.
        n: indices per environment.
    Returns:
        (B, n) uint64: SplitMix64 word ``t[b] * n + i`` of the stream seeded with ``keys[b]``.
    """
    counter = (t.astype(np.uint64) * np.uint64(n))[:, None] + np.arange(1, n + 1, dtype=np.uint64)
    state = cast(NDArray[np.uint64], keys[:, None] + counter * _GOLDEN)  # uint64 throughout
    return mix64(state)


def counter_uniform(keys: NDArray[np.uint64], t: NDArray[np.int64], n: int) -> NDArray[np.float64]:
    """Uniform draws on (0, 1), (B, n), from the top 53 bits of each word."""
    return ((counter_bits(keys, t, n) >> _S11).astype(np.float64) + 0.5) * _INV_2_53


def counter_innovation(
    keys: NDArray[np.uint64], t: NDArray[np.int64], n: int
) -> NDArray[np.float64]:
    """Zero-mean, unit-variance draws, (B, n): uniform on (-sqrt(3), sqrt(3)).

    Uniform rather than Gaussian innovations: a sum of many of them (the OU process) is close to
    normal anyway, and they cost a tenth of a Box-Muller transform.
    """
    return (counter_uniform(keys, t, n) - 0.5) * _SQRT12
