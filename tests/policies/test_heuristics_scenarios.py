"""Each heuristic on tiny hand-made scenarios where the right move is known."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

from mcec.config import ConfigError, load_env_config
from mcec.policies import make_policy
from mcec.policies.steering import slots_to_reach

TARGET_BASED = ["partition-greedy", "kmeans", "two-layer", "njnp", "edf"]
HALF = 0.5  # request threshold of these scenarios: nodes request below 400 J


def first_charged(infos: list[dict[str, Any]], uav: int = 0) -> int:
    for info in infos:
        if info["charging_target"][0, uav] >= 0:
            return int(info["charging_target"][0, uav])
    return -1


@pytest.mark.parametrize("name", TARGET_BASED)
def test_the_node_about_to_die_is_served(name: str, hand: Any, drive: Any) -> None:
    # Node 1 has 20 J at 0.1 J/s: dead in 31 slots unless charged; the others are above the
    # request threshold (400 J) and node 0 is much nearer.
    env = hand([[530.0, 500.0], [800.0, 500.0], [200.0, 800.0]], [700.0, 20.0, 650.0],
               [0.1, 0.1, 0.1], [[500.0, 500.0]])
    infos = drive(env, make_policy(name, request_threshold=HALF), 40)
    assert first_charged(infos) == 1
    assert infos[-1]["dead_nodes"][0] == 0
    assert env.core.state.energy[0, 1] > 400.0


def test_edf_serves_the_earliest_deadline_njnp_the_nearest(hand: Any, drive: Any) -> None:
    # Node 0: 50 m away, 300 J at 0.05 J/s (deadline 6000 s); node 1: 300 m away, 20 J at
    # 0.15 J/s (deadline 133 s).
    xy, e, r = [[550.0, 500.0], [800.0, 500.0]], [300.0, 20.0], [0.05, 0.15]
    for name, first in (("edf", 1), ("njnp", 0)):
        pol = make_policy(name, request_threshold=HALF)
        assert first_charged(drive(hand(xy, e, r, [[500.0, 500.0]]), pol, 10)) == first


def test_edf_skips_a_request_it_cannot_reach_in_time(hand: Any, drive: Any) -> None:
    # Node 0 dies within a slot, 600 m away: infeasible. Node 1 is feasible.
    xy, e, r = [[950.0, 950.0], [700.0, 500.0]], [1.0, 100.0], [0.15, 0.1]
    pol = make_policy("edf", request_threshold=HALF)
    drive(hand(xy, e, r, [[500.0, 500.0]]), pol, 1)
    assert pol.target[0, 0] == 1
    pol = make_policy("edf", request_threshold=HALF, feasibility=False)
    drive(hand(xy, e, r, [[500.0, 500.0]]), pol, 1)
    assert pol.target[0, 0] == 0


@pytest.mark.parametrize("name", ["njnp", "edf"])
def test_two_uavs_never_chase_one_node(name: str, hand: Any, drive: Any) -> None:
    env = hand([[700.0, 500.0], [100.0, 100.0]], [100.0, 790.0], [0.1, 0.1],
               [[490.0, 500.0], [510.0, 500.0]])
    infos = drive(env, make_policy(name, request_threshold=HALF), 6)
    for info in infos:
        t = info["policy_target"][0]
        assert sorted(t.tolist()) == [-1, 0]
    assert infos[0]["policy_target"][0, 1] == 0  # the nearer UAV takes it


def test_njnp_preempts_a_flight_for_a_nearer_new_request(hand: Any, drive: Any) -> None:
    # Node 0 (far) requests from the start. Node 1 drops below 400 J after its second slot, when
    # the UAV, flying toward node 0, is already nearer to node 1.
    env = hand([[900.0, 500.0], [600.0, 520.0]], [300.0, 401.5], [0.1, 0.15], [[500.0, 500.0]])
    infos = drive(env, make_policy("njnp", request_threshold=HALF), 6)
    targets = [int(i["policy_target"][0, 0]) for i in infos]
    assert targets[:2] == [0, 0]
    assert targets[2:] == [1, 1, 1, 1]
    env = hand([[900.0, 500.0], [600.0, 520.0]], [300.0, 401.5], [0.1, 0.15], [[500.0, 500.0]])
    infos = drive(env, make_policy("njnp", request_threshold=HALF, preempt=False), 6)
    assert {int(i["policy_target"][0, 0]) for i in infos} == {0}


def test_a_charge_is_never_preempted(hand: Any, drive: Any) -> None:
    # The UAV hovers over node 0 (100 J): about 8 slots to fill. Node 1, 30 m away, starts
    # requesting after two slots.
    env = hand([[500.0, 500.0], [530.0, 500.0]], [100.0, 401.5], [0.1, 0.15], [[500.0, 500.0]])
    infos = drive(env, make_policy("njnp", request_threshold=HALF), 7)
    assert all(i["charging_target"][0, 0] == 0 for i in infos)


def test_charging_stops_at_the_target_level(hand: Any, drive: Any) -> None:
    env = hand([[500.0, 500.0], [900.0, 500.0]], [100.0, 300.0], [0.1, 0.1], [[500.0, 500.0]])
    infos = drive(env, make_policy("njnp", request_threshold=HALF, target_level=0.6), 12)
    charged_0 = [i["charging_target"][0, 0] == 0 for i in infos]
    assert charged_0[:4] == [True] * 4  # 100 J + 4 * (96 - 0.64) J >= 0.6 * 800 J: released
    assert not any(charged_0[4:])
    assert env.core.state.energy[0, 0] == pytest.approx(100.0 + 4 * 96.0 - 12 * 0.64)


def test_heuristic_parameters_are_validated() -> None:
    with pytest.raises(ConfigError, match=r"controller\.request_threshold"):
        make_policy("njnp", request_threshold=1.5)
    with pytest.raises(ConfigError, match=r"controller\.period"):
        make_policy("two-layer", period=3)
    with pytest.raises(ConfigError, match="target_level must exceed request_threshold"):
        make_policy("edf", request_threshold=0.8, target_level=0.8)
    assert make_policy("two-layer", period_slots=7).config.period_slots == 7


@pytest.mark.parametrize(("extra_j", "first"), [(0.0, 1), (1e-6, 0)])
def test_edf_feasibility_at_its_boundary(hand: Any, drive: Any, extra_j: float,
                                         first: int) -> None:
    # Node 0 (most urgent) is feasible only if energy left on arrival is positive: E - rate x
    # slot x slots_to_reach > 0. Exactly 0 left: skipped for node 1; a micro-joule more: taken.
    cfg = load_env_config("paper", {"scenario.num_nodes": 2, "scenario.num_uavs": 1})
    k = int(slots_to_reach(np.array(300.0), cfg))
    rate = 0.125  # binary-exact, so 0.125 x 6.4 x k is exact
    xy, e, r = [[800.0, 500.0], [500.0, 700.0]], [rate * 6.4 * k + extra_j, 300.0], [rate, 0.05]
    pol = make_policy("edf", request_threshold=HALF)
    drive(hand(xy, e, r, [[500.0, 500.0]]), pol, 1)
    assert pol.target[0, 0] == first
