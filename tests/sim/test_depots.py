"""Depots: UAV battery service, stranding, and the depot observation (docs/model.md 'Depots').

Hand-computed with the paper's propulsion model: hovering costs P(0) = 168.48 W, the transmitter
P_t = 100 W while charging; a slot is 6.4 s.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest
from sim_helpers import zeng_power

from mcec.sim import physics

DT, H = 6.4, 10.0
DEPOT = [[500.0, 500.0]]


def test_nearest_depot_offsets_and_ties() -> None:
    uav = np.array([[[0.0, 0.0, H], [600.0, 600.0, H]]])
    depots = np.array([[300.0, 400.0], [600.0, 700.0], [600.0, 500.0]])
    dx, dy, d = physics.nearest_depot(uav, depots)
    np.testing.assert_allclose(dx, [[300.0, 0.0]])
    np.testing.assert_allclose(dy, [[400.0, 100.0]])  # a tie at 100 m: the lower index wins
    np.testing.assert_allclose(d, [[500.0, 100.0]])


def test_depot_service_recharge_is_capped() -> None:
    battery = np.array([[1000.0, 1000.0, 1990.0]])
    docked = np.array([[True, False, True]])
    slots = np.zeros((1, 3), dtype=np.int64)
    new, slots, added = physics.depot_service(battery, docked, slots, 2000.0, False, 100.0, DT, 3)
    np.testing.assert_allclose(new, [[1640.0, 1000.0, 2000.0]])
    np.testing.assert_allclose(added, [[640.0, 0.0, 10.0]])
    np.testing.assert_array_equal(slots, [[1, 0, 1]])


def test_depot_service_swap_after_the_docked_slots() -> None:
    battery = np.array([[10.0]])
    slots = np.zeros((1, 1), dtype=np.int64)
    seen = []
    for _ in range(3):
        battery, slots, added = physics.depot_service(battery, np.array([[True]]), slots,
                                                      500.0, True, 0.0, DT, 3)
        seen.append((battery[0, 0], slots[0, 0], added[0, 0]))
    assert seen == [(10.0, 1, 0.0), (10.0, 2, 0.0), (500.0, 0, 490.0)]
    # Leaving the depot restarts the count.
    _, slots, _ = physics.depot_service(battery, np.array([[False]]), np.array([[2]]),
                                        500.0, True, 0.0, DT, 3)
    assert slots[0, 0] == 0


def test_hovering_at_a_depot_recharges(scene: Any) -> None:
    sc = scene(overrides={"depots.positions_m": DEPOT, "depots.recharge_power_w": 200.0})
    sc.nodes([[900.0, 900.0]], [400.0], [0.1]).uavs([[505.0, 500.0, H]], battery=[50_000.0])
    _, _, _, _, info = sc.step()
    expected = 50_000.0 + 200.0 * DT  # landed on the depot: no propulsion power
    assert sc.state.battery[0, 0] == pytest.approx(expected, rel=1e-12)
    assert info["depot_energy_j"][0] == pytest.approx(200.0 * DT, rel=1e-12)
    assert info["stranded_uavs"][0] == 0


def test_a_full_battery_takes_no_more(scene: Any) -> None:
    sc = scene(overrides={"depots.positions_m": DEPOT, "depots.recharge_power_w": 500.0})
    sc.nodes([[900.0, 900.0]], [400.0], [0.1]).uavs([[500.0, 500.0, H]])
    _, _, _, _, info = sc.step()
    assert sc.state.battery[0, 0] == 1.08e6
    assert info["depot_energy_j"][0] == 0.0
    assert info["uav_energy_spent_j"][0] == 0.0


def test_docked_uavs_do_not_collide(scene: Any) -> None:
    sc = scene(num_uavs=2, overrides={"depots.positions_m": DEPOT, "uav.start_spacing_m": 20.0})
    sc.nodes([[900.0, 900.0]], [400.0], [0.1]).uavs([[500.0, 500.0, H], [503.0, 500.0, H]])
    _, _, _, _, info = sc.step()
    assert info["collisions"][0] == 0
    sc.uavs([[300.0, 300.0, H], [303.0, 300.0, H]])  # the same pair away from the depot
    _, _, _, _, info = sc.step()
    assert info["collisions"][0] == 1


def test_flying_through_a_depot_does_not_dock(scene: Any) -> None:
    sc = scene(overrides={"depots.positions_m": DEPOT, "depots.radius_m": 100.0})
    sc.nodes([[900.0, 900.0]], [400.0], [0.1]).uavs([[452.0, 500.0, H]], battery=[50_000.0])
    _, _, _, _, info = sc.step([1.0, 0.0, 0.0])  # 96 m: ends 48 m past the depot
    assert info["depot_energy_j"][0] == 0.0
    assert sc.state.battery[0, 0] == pytest.approx(50_000.0 - zeng_power(15.0) * DT, rel=1e-12)


def test_swap_gives_a_full_battery_after_swap_time(scene: Any) -> None:
    sc = scene(overrides={"depots.positions_m": DEPOT, "depots.mode": "swap",
                          "depots.swap_time_s": 3 * DT - 1.0})  # rounds up to 3 slots
    sc.nodes([[900.0, 900.0]], [400.0], [0.1]).uavs([[500.0, 500.0, H]], battery=[20_000.0])
    batteries = []
    for _ in range(3):
        sc.step()
        batteries.append(sc.state.battery[0, 0])
    assert batteries == [20_000.0, 20_000.0, 1.08e6]  # landed: nothing spent while waiting


def test_a_uav_that_runs_dry_away_from_a_depot_is_stranded(scene: Any) -> None:
    sc = scene(overrides={"depots.positions_m": DEPOT})
    sc.nodes([[900.0, 900.0]], [400.0], [0.1]).uavs([[100.0, 100.0, H]], battery=[500.0])
    _, _, _, _, info = sc.step([1.0, 0.0, 0.0])  # 138.5 W x 6.4 s > 500 J: runs dry
    assert sc.state.battery[0, 0] == 0.0
    assert info["depleted_uavs"][0] == 1 and info["stranded_uavs"][0] == 1
    pos = sc.state.uav_pos[0, 0].copy()
    _, _, _, _, info = sc.step([1.0, 1.0, 0.0])  # it has landed: commands do nothing
    np.testing.assert_array_equal(sc.state.uav_pos[0, 0], pos)
    assert info["stranded_uavs"][0] == 1
    assert info["uav_energy_spent_j"][0] == 0.0


def test_a_uav_that_lands_empty_on_a_depot_recovers(scene: Any) -> None:
    sc = scene(overrides={"depots.positions_m": DEPOT, "depots.recharge_power_w": 100.0})
    sc.nodes([[900.0, 900.0]], [400.0], [0.1]).uavs([[500.0, 500.0, H]], battery=[0.0])
    _, _, _, _, info = sc.step()
    assert sc.state.battery[0, 0] == pytest.approx(640.0, rel=1e-12)
    assert info["stranded_uavs"][0] == 0 and info["depleted_uavs"][0] == 0


def test_episode_counts_stranded_uavs(make_vec: Any) -> None:
    env = make_vec(1, {"scenario.episode_steps": 3, "depots.positions_m": [[0.0, 0.0]],
                       "uav.battery_j": 100.0})
    env.reset(seed=0)
    info: dict[str, Any] = {}
    for _ in range(3):
        _, _, _, _, info = env.step(np.zeros((1, 3, 3)))
    assert info["episode"]["stranded_uavs"][0] == 3
    assert info["episode"]["depleted_uavs"][0] == 3


def test_depot_observation_follows_the_uav(scene: Any) -> None:
    sc = scene(overrides={"depots.positions_m": [[100.0, 100.0], [900.0, 900.0]]})
    sc.nodes([[500.0, 500.0]], [400.0], [0.1]).uavs([[700.0, 800.0, H]])
    obs, _, _, _, _ = sc.step()
    diag = math.hypot(0.2, 0.1) / math.sqrt(2.0)  # distance / the area's diagonal
    np.testing.assert_allclose(obs[0, 0, 4:7], [0.2, 0.1, diag], rtol=1e-6)


def test_the_paper_preset_has_no_depot() -> None:
    from mcec.config import load_env_config
    from mcec.sim.observation import observation_dim, observation_layout

    cfg = load_env_config("paper")
    assert cfg.depot_positions == []
    lay = observation_layout(cfg)
    assert lay["depot"].start == lay["depot"].stop == 4  # eq. (11): no depot entries
    assert observation_dim(cfg) == 4 + 4 * 40


def test_without_a_depot_the_centre_is_ordinary_airspace(scene: Any) -> None:
    # Three UAVs stacked at the centre, hovering: every slot is a collision and costs each of
    # them the hover power (a hidden depot there once made this free and collision-less).
    sc = scene(num_uavs=3)
    sc.nodes([[900.0, 900.0]], [400.0], [0.1]).uavs([[500.0, 500.0, H]] * 3)
    for _ in range(5):
        _, _, _, _, info = sc.step()
        assert info["collisions"][0] == 3  # three pairs
        assert info["uav_energy_spent_j"][0] == pytest.approx(3 * zeng_power(0.0) * DT,
                                                               rel=1e-12)
        assert info["depot_energy_j"][0] == 0.0
