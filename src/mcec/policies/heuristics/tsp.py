"""Shortest open visiting path from a fixed start, with the ``fast_tsp`` solver (MIT licence).

``fast_tsp`` solves closed tours on symmetric integer distance matrices (entries 0..65535): exactly
(Held-Karp) up to 20 cities, by a time-limited local search above. An open path from a fixed start
s with a free end is a tour through one extra dummy city d with dist(d, s) = 0 and dist(d, x) = BIG
for every other city x: an optimal tour enters d from s and leaves it once at cost BIG, so cutting d
out leaves the shortest s-path. BIG = 65535 and the metres-to-units scale is chosen so that
K * (longest edge) < BIG, which makes that exact. Resolution: 0.1 m while K * (longest edge) is
below 6.5 km, else 6.5 km / K (about 1.2 m for 40 stops in the 1 km square).
"""

from __future__ import annotations

import itertools

import numpy as np
from numpy.typing import NDArray

_BIG = 65535
_MAX_UNITS_PER_M = 10.0


def _int_distances(points: NDArray[np.float64], start: NDArray[np.float64]) -> list[list[int]]:
    """Integer matrix over [start, points..., dummy]."""
    xy = np.vstack([start[None, :], points])
    d = np.linalg.norm(xy[:, None, :] - xy[None, :, :], axis=2)
    k = points.shape[0]
    longest = float(d.max())
    # Rounded, K edges sum to at most BIG - k - 1 + k/2 < BIG: the dummy trick stays exact.
    scale = _MAX_UNITS_PER_M if longest <= 0 else min(_MAX_UNITS_PER_M,
                                                      (_BIG - k - 1) / (k * longest))
    units = np.rint(d * scale).astype(np.int64)
    full = np.full((k + 2, k + 2), _BIG, dtype=np.int64)
    full[: k + 1, : k + 1] = units
    full[k + 1, 0] = full[0, k + 1] = 0
    full[k + 1, k + 1] = 0
    return [[int(v) for v in row] for row in full]


def open_path(points: NDArray[np.float64], start: NDArray[np.float64],
              budget_s: float = 0.02) -> NDArray[np.int64]:
    """Visiting order of ``points`` (K, 2) from ``start`` (2,) minimising the path length.

    Returns:
        (K,) a permutation of ``range(K)``. Exact for K <= 18 (20 cities with start and dummy);
        above, the best path ``fast_tsp.find_tour`` finds in ``budget_s`` seconds.
    """
    k = points.shape[0]
    if k <= 1:
        return np.arange(k, dtype=np.int64)
    import fast_tsp

    tour = fast_tsp.find_tour(_int_distances(points, start), duration_seconds=budget_s)
    dummy = k + 1
    i = tour.index(dummy)
    tour = tour[i:] + tour[:i]  # dummy first
    if tour[1] != 0:  # walk the cycle the other way so the start follows the dummy
        tour = [tour[0], *reversed(tour[1:])]
    return np.asarray([c - 1 for c in tour[2:]], dtype=np.int64)


def path_length(points: NDArray[np.float64], start: NDArray[np.float64],
                order: NDArray[np.int64]) -> float:
    """Length in m of the open path start -> points[order[0]] -> ... -> points[order[-1]]."""
    xy = np.vstack([start[None, :], points[order]])
    return float(np.linalg.norm(np.diff(xy, axis=0), axis=1).sum())


def brute_force_path(points: NDArray[np.float64], start: NDArray[np.float64]
                     ) -> tuple[NDArray[np.int64], float]:
    """The optimal open path by enumeration of all K! orders (for tests, K <= 9)."""
    k = points.shape[0]
    if k == 0:
        return np.arange(0, dtype=np.int64), 0.0
    perms = np.asarray(list(itertools.permutations(range(k))), dtype=np.int64)  # (K!, K)
    xy = np.vstack([start[None, :], points])
    d = np.linalg.norm(xy[:, None, :] - xy[None, :, :], axis=2)
    stops = np.concatenate([np.zeros((perms.shape[0], 1), dtype=np.int64), perms + 1], axis=1)
    lengths = d[stops[:, :-1], stops[:, 1:]].sum(axis=1)
    i = int(lengths.argmin())
    return perms[i], float(lengths[i])
