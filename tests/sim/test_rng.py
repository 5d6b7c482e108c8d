"""Counter-based random numbers (mcec.sim.rng) and per-environment generators."""

from __future__ import annotations

import random

import numpy as np

import mcec
from mcec.sim.rng import GOLDEN, counter_bits, counter_innovation, counter_uniform, mix64

MASK = (1 << 64) - 1


def splitmix64_reference(seed: int, k: int) -> int:
    """The k-th output (k >= 1) of Steele, Lea and Flood's SplitMix64 seeded with ``seed``, in
    plain Python integers."""
    z = (seed + k * GOLDEN) & MASK
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & MASK
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & MASK
    return z ^ (z >> 31)


def test_mix64_matches_a_python_reference() -> None:
    words = [0, 1, 2, 12345, 2**63, MASK, 0xDEADBEEF, GOLDEN]
    got = mix64(np.array(words, dtype=np.uint64))
    assert got.dtype == np.uint64
    assert got.tolist() == [splitmix64_reference(w, 0) for w in words]
    # SplitMix64 seeded with 1234567: its published first output.
    assert splitmix64_reference(1234567, 1) == 6457827717110365317


def test_counter_bits_are_the_documented_splitmix64_stream() -> None:
    # word t * N + i of the SplitMix64 stream seeded with the key
    keys = np.array([7, 2**64 - 3], dtype=np.uint64)
    t = np.array([0, 41], dtype=np.int64)
    n = 5
    got = counter_bits(keys, t, n)
    for b in range(2):
        for i in range(n):
            assert int(got[b, i]) == splitmix64_reference(int(keys[b]), int(t[b]) * n + i + 1)


def test_counter_bits_are_a_pure_function_of_key_slot_index() -> None:
    keys = np.array([3, 99, 2**63 + 7, 3], dtype=np.uint64)
    t = np.array([0, 5, 17, 1], dtype=np.int64)
    batch = counter_bits(keys, t, 6)
    assert batch.shape == (4, 6)
    for b in range(4):
        alone = counter_bits(keys[b : b + 1], t[b : b + 1], 6)
        np.testing.assert_array_equal(batch[b], alone[0])
    # repeated calls agree (no hidden state)
    np.testing.assert_array_equal(counter_bits(keys, t, 6), batch)


def test_counter_streams_differ_by_key_and_slot() -> None:
    k = np.array([3], dtype=np.uint64)
    a = counter_bits(k, np.array([0]), 50)
    assert not np.array_equal(a, counter_bits(k, np.array([1]), 50))
    assert not np.array_equal(a, counter_bits(np.array([4], dtype=np.uint64), np.array([0]), 50))
    assert len(set(a[0].tolist())) == 50


def test_uniform_and_innovation_moments() -> None:
    keys = np.arange(200, dtype=np.uint64) * np.uint64(7919)
    t = np.full(200, 7, dtype=np.int64)
    u = counter_uniform(keys, t, 1000)
    assert u.min() > 0.0 and u.max() < 1.0
    assert abs(u.mean() - 0.5) < 0.005
    assert abs(u.var() - 1.0 / 12.0) < 0.002
    xi = counter_innovation(keys, t, 1000)
    assert np.abs(xi).max() < np.sqrt(3.0)
    assert abs(xi.mean()) < 0.01
    assert abs(xi.var() - 1.0) < 0.02
    # successive slots are uncorrelated
    xi2 = counter_innovation(keys, t + 1, 1000)
    assert abs(np.corrcoef(xi.ravel(), xi2.ravel())[0, 1]) < 0.01


def test_environments_never_touch_the_global_generators() -> None:
    # The legacy global generator is exactly what library code must leave alone.
    np_before = np.random.get_state()  # noqa: NPY002
    py_before = random.getstate()
    env = mcec.make_vec_env(2, overrides={"scenario.layout": "random",
                                          "scenario.episode_steps": 5})
    env.reset(seed=3)
    for _ in range(12):
        env.step(np.ones((2, 3, 3)))
    penv = mcec.make_env(overrides={"scenario.episode_steps": 5})
    penv.reset(seed=1)
    penv.step({a: np.zeros(3) for a in penv.agents})
    penv.reset()
    np_after = np.random.get_state()  # noqa: NPY002
    assert np_before[0] == np_after[0]
    np.testing.assert_array_equal(np_before[1], np_after[1])
    assert np_before[2:] == np_after[2:]
    assert random.getstate() == py_before


def test_episode_keys_come_from_each_environments_own_generator() -> None:
    env = mcec.make_vec_env(3)
    env.reset(seed=[11, 12, 11])
    keys = env.core.state.key
    assert keys[0] == keys[2] != keys[1]
    again = mcec.make_vec_env(1)
    again.reset(seed=[12])
    assert again.core.state.key[0] == keys[1]
