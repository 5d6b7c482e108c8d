"""Multi-objective reward terms and the network-lifetime metric (docs/model.md
'Multi-objective reward'), by hand: two nodes, one UAV parked away from both."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest

DT, CAP = 6.4, 800.0
W = {"reward.min_weight": 2.0, "reward.fairness_weight": 0.5, "reward.throughput_weight": 1.5,
     "reward.lifetime_weight": 0.25}


def test_each_weight_adds_its_term(scene: Any) -> None:
    sc = scene(num_nodes=2, overrides=W).nodes([[100.0, 100.0], [900.0, 900.0]], [200.0, 600.0],
                                               [0.5, 0.5]).uavs([[500.0, 500.0, 10.0]])
    _, rew, _, _, _ = sc.step()
    e = np.array([200.0, 600.0]) - 0.5 * DT
    jain = e.sum() ** 2 / (2 * (e * e).sum())
    expected = e.mean() / CAP + 2.0 * e.min() / CAP + 0.5 * jain + 1.5 * 1.0 + 0.25
    assert rew[0, 0] == pytest.approx(expected, rel=1e-12)


def test_lifetime_and_throughput_terms_stop_with_deaths(scene: Any) -> None:
    sc = scene(num_nodes=2, overrides=W).nodes([[100.0, 100.0], [900.0, 900.0]], [1.0, 600.0],
                                               [0.5, 0.5]).uavs([[500.0, 500.0, 10.0]])
    _, rew, _, _, _ = sc.step()  # node 0 dies: -lambda once, half alive, no lifetime bonus
    e = np.array([0.0, 600.0 - 0.5 * DT])
    jain = e.sum() ** 2 / (2 * (e * e).sum())
    expected = e.mean() / CAP - 5.0 + 0.0 + 0.5 * jain + 1.5 * 0.5
    assert rew[0, 0] == pytest.approx(expected, rel=1e-12)


def test_network_lifetime_is_the_time_to_the_first_death(make_vec: Any) -> None:
    env = make_vec(1, {"scenario.num_nodes": 2, "scenario.num_uavs": 1,
                       "scenario.episode_steps": 10, "nodes.consumption_process": "constant"})
    env.reset(seed=0)
    s = env.core.state
    s.energy[0] = [0.5 * DT * 3.5, 700.0]  # dies in slot 4
    s.rate[0] = s.rate_mean[0] = [0.5, 0.1]
    s.node_xy[0] = [[900.0, 900.0], [800.0, 900.0]]
    info: dict[str, Any] = {}
    for _ in range(10):
        _, _, _, _, info = env.step(np.zeros((1, 1, 3)))
    assert info["episode"]["network_lifetime_s"][0] == pytest.approx(4 * DT)


def test_without_deaths_the_lifetime_is_the_episode(make_vec: Any) -> None:
    env = make_vec(1, {"scenario.episode_steps": 5, "nodes.initial_energy_min_j": 700.0,
                       "nodes.initial_energy_max_j": 700.0})
    env.reset(seed=0)
    info: dict[str, Any] = {}
    for _ in range(5):
        _, _, _, _, info = env.step(np.zeros((1, 3, 3)))
    assert info["episode"]["network_lifetime_s"][0] == pytest.approx(5 * DT)


def test_needy_distance_and_charging_slots_are_hand_computed(scene: Any) -> None:
    # Needy: alive and below information.request_threshold x E_cap = 400 J. Node 0 (300 J) is
    # needy, 50 m from UAV 0 and 500 m from UAV 1; node 1 (700 J) lies under UAV 1, which charges
    # it; node 2 (300 J) is dead, so it is not needy.
    sc = scene(num_uavs=2, num_nodes=3)
    sc.nodes([[130.0, 140.0], [900.0, 100.0], [100.0, 101.0]], [300.0, 700.0, 300.0],
             [0.01, 0.01, 0.01]).uavs([[100.0, 100.0, 10.0], [900.0, 100.0, 10.0]])
    sc.state.alive[0, 2] = False
    sc.state.energy[0, 2] = 0.0
    _, _, _, _, info = sc.step()
    assert info["needy_distance_m"][0] == pytest.approx((50.0 + math.hypot(770.0, 40.0)) / 2)
    assert info["charging_uavs"][0] == 1
    sc.state.uav_pos[0, 1] = [500.0, 500.0, 10.0]  # away from every node: nobody charges
    sc.state.energy[0, 0] = 500.0  # nothing needy: each UAV counts 0
    for _ in range(3):
        _, _, _, _, info = sc.step()
    assert info["needy_distance_m"][0] == 0.0
    assert info["charging_uavs"][0] == 0
    env = sc.env
    summary = env.core.episode_summary(info)
    assert summary["charging_slot_fraction"][0] == pytest.approx(1 / 4)
    assert summary["needy_distance_m"][0] == pytest.approx((50.0 + math.hypot(770.0, 40.0)) / 8)
