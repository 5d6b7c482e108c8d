"""The lower layer's TSP: shortest open path from a fixed start, with fast_tsp."""

from __future__ import annotations

import numpy as np
import pytest

from mcec.policies.heuristics.tsp import brute_force_path, open_path, path_length


@pytest.mark.parametrize("k", [0, 1, 2, 3, 5, 8])
def test_open_path_is_optimal_on_small_instances(k: int) -> None:
    rng = np.random.default_rng(k)
    for _ in range(5):
        pts = rng.uniform(0.0, 1000.0, size=(k, 2))
        start = rng.uniform(0.0, 1000.0, size=2)
        order = open_path(pts, start)
        assert sorted(order.tolist()) == list(range(k))
        if k:
            _, best = brute_force_path(pts, start)
            assert path_length(pts, start, order) <= best + 0.5  # integer metres-to-units rounding


def test_known_optimum_on_a_line() -> None:
    # From x = 0 the shortest visit of points on a ray is left to right, whatever their order.
    pts = np.array([[40.0, 0.0], [10.0, 0.0], [30.0, 0.0], [20.0, 0.0]])
    np.testing.assert_array_equal(open_path(pts, np.zeros(2)), [1, 3, 2, 0])
    # From the middle of a segment, go to the nearer end first: 5 + 20, not 15 + 20.
    pts = np.array([[0.0, 0.0], [20.0, 0.0]])
    np.testing.assert_array_equal(open_path(pts, np.array([5.0, 0.0])), [0, 1])


def test_large_instance_gives_a_good_permutation() -> None:
    rng = np.random.default_rng(0)
    pts = rng.uniform(0.0, 1000.0, size=(40, 2))
    start = np.array([500.0, 500.0])
    order = open_path(pts, start, budget_s=0.05)
    assert sorted(order.tolist()) == list(range(40))
    # No worse than nearest neighbour.
    left, cur, nn = set(range(40)), start, []
    while left:
        k = min(left, key=lambda i: float(np.linalg.norm(pts[i] - cur)))
        nn.append(k)
        left.remove(k)
        cur = pts[k]
    assert path_length(pts, start, order) <= path_length(pts, start, np.array(nn))
