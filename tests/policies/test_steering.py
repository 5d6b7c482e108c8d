"""The shared steering helper: fly at V_max, land exactly on the goal, hover and charge."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

from mcec.config import load_env_config
from mcec.policies.steering import slots_to_reach, steer, steer_to_nodes

REACH = 15.0 * 6.4  # V_max * slot = 96 m


def test_far_goal_full_speed_near_goal_exact() -> None:
    cfg = load_env_config("paper")
    pos = np.array([[[100.0, 100.0, 10.0], [100.0, 100.0, 10.0], [5.0, 5.0, 10.0]]])
    goal = np.array([[[400.0, 500.0], [130.0, 60.0], [0.0, 0.0]]])
    a = steer(pos, goal, np.array([[True, True, False]]), cfg)
    assert np.linalg.norm(a[0, 0]) == pytest.approx(1.0)
    np.testing.assert_allclose(a[0, 0, :2] / np.linalg.norm(a[0, 0, :2]), [0.6, 0.8])
    np.testing.assert_allclose(a[0, 1], [30.0 / REACH, -40.0 / REACH, 0.0])
    np.testing.assert_array_equal(a[0, 2], 0.0)


def test_free_altitude_steers_back_to_the_flight_altitude() -> None:
    cfg = load_env_config("paper", {"uav.altitude_mode": "free", "uav.altitude_m": 20.0,
                                    "uav.min_altitude_m": 10.0})
    # A UAV at 32 m with a goal 36 m away on the ground: the command's vertical part brings it
    # down 12 m to 20 m, both parts in one slot (within reach), so a = (36, 0, -12) / 96.
    pos = np.array([[[100.0, 100.0, 32.0], [100.0, 100.0, 20.0],
                     [100.0, 100.0, 20.0 + 2 * REACH]]])
    goal = np.array([[[136.0, 100.0], [100.0, 100.0], [100.0, 100.0]]])
    a = steer(pos, goal, np.array([[True, True, True]]), cfg)
    np.testing.assert_allclose(a[0, 0], [36.0 / REACH, 0.0, -12.0 / REACH], rtol=1e-12)
    np.testing.assert_array_equal(a[0, 1], 0.0)  # on its goal at the flight altitude: hover
    # Far above: the vertical command is cut to ||a|| = 1, like a horizontal one.
    np.testing.assert_allclose(a[0, 2], [0.0, 0.0, -1.0], rtol=1e-12)


def test_uav_lands_on_its_node_then_hovers_and_charges(hand: Any) -> None:
    env = hand([[550.0, 500.0], [900.0, 900.0]], [100.0, 700.0], [0.1, 0.1], [[500.0, 500.0]])
    target = np.array([[0]])
    s = env.core.state
    _, _, _, _, info = env.step(steer_to_nodes(s, target, env.cfg))
    np.testing.assert_allclose(s.uav_pos[0, 0, :2], [550.0, 500.0], atol=1e-9)
    assert info["charging_uavs"][0] == 0  # 50 m in one slot is 7.8 m/s: too fast to charge
    _, _, _, _, info = env.step(steer_to_nodes(s, target, env.cfg))
    assert info["charging_target"][0, 0] == 0
    assert s.energy[0, 0] == pytest.approx(100.0 + 15.0 * 6.4 - 2 * 0.1 * 6.4, rel=1e-9)


def test_short_hop_charges_in_the_arrival_slot(hand: Any) -> None:
    env = hand([[505.0, 500.0]], [100.0], [0.1], [[500.0, 500.0]])
    _, _, _, _, info = env.step(steer_to_nodes(env.core.state, np.array([[0]]), env.cfg))
    assert info["charging_target"][0, 0] == 0  # 5 m in 6.4 s is below the 1.5 m/s hover speed


def test_slots_to_reach() -> None:
    cfg = load_env_config("paper")
    d = np.array([0.0, 5.0, 9.6, 50.0, 96.0, 100.0, 192.0, 200.0])
    np.testing.assert_array_equal(slots_to_reach(d, cfg), [1, 1, 1, 2, 2, 2, 3, 3])
