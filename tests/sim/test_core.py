"""BatchedCore.step and reset on hand-built scenes, against hand-computed values.

Numbers used throughout (paper preset): slot dt = 6.4 s, H = 10 m, E_cap = 800 J, V_max = 15 m/s,
P_t = 100 W, received power 15 W directly above a node (so 96 J per slot), lambda = 5, C = 10.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest
from sim_helpers import zeng_power

import mcec
from mcec.sim.core import SLOT_METRICS, BatchedCore

DT, H, CAP, VMAX, PT = 6.4, 10.0, 800.0, 15.0, 100.0
C_MID = 500.0


def received(horizontal_m: float) -> float:
    """Eq. (1) with eta_0 P_t = 15 (H + 1)^2 = 1815 at the 3-D distance from altitude H."""
    return 15.0 * (H + 1.0) ** 2 / (math.hypot(horizontal_m, H) + 1.0) ** 2


# ----------------------------------------------------------------------------- charging
def test_hovering_over_a_node_adds_15_w_per_slot(scene: Any) -> None:
    sc = scene().nodes([[C_MID, C_MID]], [100.0], [0.1]).uavs([[C_MID, C_MID, H]])
    energies = []
    for _ in range(5):
        _, rew, _, _, info = sc.step()
        energies.append(sc.state.energy[0, 0])
        assert info["charging_target"][0, 0] == 0
        assert info["charging_uavs"][0] == 1
        assert info["energy_delivered_j"][0] == pytest.approx(15.0 * DT, rel=1e-12)
        assert info["energy_transmitted_j"][0] == pytest.approx(PT * DT, rel=1e-12)
        assert rew[0, 0] == pytest.approx(energies[-1] / CAP, rel=1e-12)
    expected = [100.0 + k * (15.0 * DT - 0.1 * DT) for k in range(1, 6)]
    np.testing.assert_allclose(energies, expected, rtol=1e-12)


def test_charging_is_capped_at_the_capacitor(scene: Any) -> None:
    sc = scene().nodes([[C_MID, C_MID]], [790.0], [0.1]).uavs([[C_MID, C_MID, H]])
    _, _, _, _, info = sc.step()
    assert sc.state.energy[0, 0] == CAP
    # Delivered counts only what entered the capacitor.
    assert info["energy_delivered_j"][0] == pytest.approx(CAP - 790.0 + 0.1 * DT, rel=1e-12)
    # A full node takes no charge: the next slot it only consumes ...
    _, _, _, _, info = sc.step()
    assert sc.state.energy[0, 0] == pytest.approx(CAP - 0.1 * DT, rel=1e-12)
    assert info["charging_uavs"][0] == 0
    assert info["energy_delivered_j"][0] == 0.0
    # ... and the slot after it is topped up to E_cap again.
    for _ in range(10):
        sc.step()
        assert sc.state.energy[0, 0] <= CAP


def test_charging_within_the_radius_uses_the_3d_distance(scene: Any) -> None:
    sc = scene().nodes([[C_MID + 6.0, C_MID + 8.0]], [100.0], [0.1]).uavs([[C_MID, C_MID, H]])
    sc.step()
    assert sc.state.energy[0, 0] == pytest.approx(100.0 + received(10.0) * DT - 0.1 * DT,
                                                  rel=1e-12)


def test_no_charge_outside_the_radius(scene: Any) -> None:
    sc = scene().nodes([[C_MID + 10.01, C_MID]], [100.0], [0.1]).uavs([[C_MID, C_MID, H]])
    _, _, _, _, info = sc.step()
    assert info["charging_uavs"][0] == 0
    assert sc.state.energy[0, 0] == pytest.approx(100.0 - 0.1 * DT, rel=1e-12)


def test_two_uavs_over_one_node_charge_it_once(scene: Any) -> None:
    sc = scene(num_uavs=2).nodes([[C_MID, C_MID]], [100.0], [0.1])
    sc.uavs([[C_MID, C_MID, H], [C_MID, C_MID, H]], battery=[1e6, 1e6])
    _, _, _, _, info = sc.step()
    assert sc.state.energy[0, 0] == pytest.approx(100.0 + 15.0 * DT - 0.1 * DT, rel=1e-12)
    np.testing.assert_array_equal(info["charging_target"][0], [0, -1])  # tie: lower index
    assert info["charging_uavs"][0] == 1
    # Only the winner pays the transmitter.
    np.testing.assert_allclose(
        sc.state.battery[0],
        [1e6 - (zeng_power(0.0) + PT) * DT, 1e6 - zeng_power(0.0) * DT], rtol=1e-12,
    )


def test_the_nearer_uav_wins(scene: Any) -> None:
    sc = scene(num_uavs=2).nodes([[C_MID, C_MID]], [100.0], [0.1])
    sc.uavs([[C_MID + 6.0, C_MID, H], [C_MID - 3.0, C_MID, H]])
    _, _, _, _, info = sc.step()
    np.testing.assert_array_equal(info["charging_target"][0], [-1, 0])
    assert sc.state.energy[0, 0] == pytest.approx(100.0 + received(3.0) * DT - 0.1 * DT,
                                                  rel=1e-12)


def test_two_uavs_over_two_nodes_charge_both(scene: Any) -> None:
    sc = scene(num_uavs=2, num_nodes=2).nodes([[400.0, 400.0], [600.0, 600.0]], [100.0, 200.0],
                                              [0.1, 0.1])
    sc.uavs([[400.0, 400.0, H], [600.0, 600.0, H]])
    _, _, _, _, info = sc.step()
    np.testing.assert_array_equal(info["charging_target"][0], [0, 1])
    np.testing.assert_allclose(sc.state.energy[0], np.array([100.0, 200.0]) + 15.0 * DT - 0.1 * DT,
                               rtol=1e-12)


def test_a_uav_faster_than_the_hover_threshold_does_not_charge(scene: Any) -> None:
    # Arrives exactly above the node at full speed: 96 m in the slot.
    sc = scene().nodes([[C_MID, C_MID]], [100.0], [0.1]).uavs([[C_MID - VMAX * DT, C_MID, H]])
    _, _, _, _, info = sc.step([1.0, 0.0, 0.0])
    np.testing.assert_allclose(sc.state.uav_pos[0, 0], [C_MID, C_MID, H], rtol=1e-12)
    assert info["charging_uavs"][0] == 0
    assert sc.state.energy[0, 0] == pytest.approx(100.0 - 0.1 * DT, rel=1e-12)
    # Just above the threshold (0.1 V_max = 1.5 m/s): still no charge.
    sc.uavs([[C_MID - 0.11 * VMAX * DT, C_MID, H]])
    _, _, _, _, info = sc.step([0.11, 0.0, 0.0])
    assert info["charging_uavs"][0] == 0


def test_a_slow_uav_charges(scene: Any) -> None:
    # 0.09 V_max = 1.35 m/s, below the 1.5 m/s hover threshold: "velocity approaches zero".
    sc = scene().nodes([[C_MID, C_MID]], [100.0], [0.1])
    sc.uavs([[C_MID - 0.09 * VMAX * DT, C_MID, H]])
    _, _, _, _, info = sc.step([0.09, 0.0, 0.0])
    assert info["charging_uavs"][0] == 1
    assert sc.state.energy[0, 0] == pytest.approx(100.0 + 15.0 * DT - 0.1 * DT, rel=1e-9)


def test_revival_lets_a_dead_node_be_charged(scene: Any) -> None:
    sc = scene(overrides={"nodes.revive_on_charge": True})
    sc.nodes([[C_MID, C_MID]], [0.0], [0.1]).uavs([[C_MID, C_MID, H]])
    assert not sc.state.alive[0, 0]
    _, _, term, _, info = sc.step()
    assert sc.state.alive[0, 0]
    assert sc.state.energy[0, 0] == pytest.approx(15.0 * DT - 0.1 * DT, rel=1e-12)
    assert info["dead_nodes"][0] == 0
    assert not term[0]


def test_a_dead_node_takes_no_charge_without_revival(scene: Any) -> None:
    sc = scene(num_nodes=2).nodes([[C_MID, C_MID], [0.0, 0.0]], [0.0, 500.0], [0.1, 0.1])
    sc.uavs([[C_MID, C_MID, H]])
    _, _, term, _, info = sc.step()
    assert sc.state.energy[0, 0] == 0.0
    assert info["charging_uavs"][0] == 0
    assert info["dead_nodes"][0] == 1
    assert not term[0]


# ----------------------------------------------------------------------------- death
def test_a_node_dies_at_the_expected_slot(scene: Any) -> None:
    e0, c = 100.0, 0.15
    death_slot = math.ceil(e0 / (c * DT))
    assert death_slot == 105  # 100 J / 0.96 J per slot
    # Node 0 is far from the hovering UAV; node 1 survives the whole test.
    sc = scene(num_nodes=2).nodes([[0.0, 0.0], [1000.0, 1000.0]], [e0, 600.0], [c, 0.05])
    for k in range(1, death_slot + 3):
        _, rew, term, trunc, info = sc.step()
        energy = sc.state.energy[0]
        mean_frac = energy.mean() / CAP
        if k < death_slot:
            assert sc.state.alive[0, 0]
            assert energy[0] == pytest.approx(e0 - k * c * DT, rel=1e-9)
            assert info["dead_nodes"][0] == 0
            assert rew[0, 0] == pytest.approx(mean_frac, rel=1e-12)
        elif k == death_slot:
            assert not sc.state.alive[0, 0]
            assert energy[0] == 0.0
            assert info["dead_nodes"][0] == 1
            assert info["survival_rate"][0] == 0.5
            assert rew[0, 0] == pytest.approx(mean_frac - 5.0, rel=1e-12)  # -lambda once
        else:
            assert energy[0] == 0.0
            assert info["dead_nodes"][0] == 1
            assert rew[0, 0] == pytest.approx(mean_frac, rel=1e-12)  # event mode: no repeat
        assert not term[0] and not trunc[0]


def test_per_slot_death_mode_penalises_every_slot(scene: Any) -> None:
    sc = scene(num_nodes=2, overrides={"reward.death_mode": "per_slot"})
    sc.nodes([[0.0, 0.0], [1000.0, 1000.0]], [0.5, 600.0], [0.1, 0.05])
    for _ in range(3):
        _, rew, _, _, _ = sc.step()
        assert rew[0, 0] == pytest.approx(sc.state.energy[0].mean() / CAP - 5.0, rel=1e-12)


def test_all_nodes_dead_terminates(scene: Any) -> None:
    sc = scene(num_nodes=2).nodes([[0.0, 0.0], [1000.0, 0.0]], [1.0, 1.5], [0.1, 0.1])
    _, rew, term, trunc, info = sc.step()  # 0.64 J per slot
    assert not term[0]
    _, rew, term, trunc, info = sc.step()  # node 0 dies
    assert not term[0]
    assert rew[0, 0] == pytest.approx((1.5 - 1.28) / 2.0 / CAP - 5.0, rel=1e-9)
    _, rew, term, trunc, info = sc.step()  # node 1 dies: nothing left
    assert term[0] and not trunc[0]
    assert rew[0, 0] == pytest.approx(-5.0, rel=1e-12)
    assert info["episode_done"][0]
    assert info["episode"]["dead_nodes"][0] == 2
    assert info["episode"]["length"][0] == 3


# ----------------------------------------------------------------------------- UAV energy
def test_battery_drains_by_propulsion_power(scene: Any) -> None:
    sc = scene().nodes([[0.0, 0.0]], [100.0], [0.1]).uavs([[C_MID, C_MID, H]], battery=[1e6])
    _, _, _, _, info = sc.step()  # hover, nothing to charge
    assert sc.state.battery[0, 0] == pytest.approx(1e6 - zeng_power(0.0) * DT, rel=1e-12)
    assert info["uav_energy_spent_j"][0] == pytest.approx(zeng_power(0.0) * DT, rel=1e-12)
    before = sc.state.battery[0, 0]
    sc.step([1.0, 0.0, 0.0])  # 15 m/s
    assert before - sc.state.battery[0, 0] == pytest.approx(zeng_power(15.0) * DT, rel=1e-9)
    before = sc.state.battery[0, 0]
    sc.step([0.0, -0.4, 0.0])  # 6 m/s
    assert before - sc.state.battery[0, 0] == pytest.approx(zeng_power(6.0) * DT, rel=1e-9)


def test_battery_pays_the_transmitter_while_charging(scene: Any) -> None:
    sc = scene().nodes([[C_MID, C_MID]], [100.0], [0.1]).uavs([[C_MID, C_MID, H]], battery=[1e6])
    _, _, _, _, info = sc.step()
    assert info["charging_uavs"][0] == 1
    assert sc.state.battery[0, 0] == pytest.approx(1e6 - (zeng_power(0.0) + PT) * DT, rel=1e-12)


def test_propulsion_power_uses_the_clamped_displacement(scene: Any) -> None:
    # 10 m from the edge, commanded 15 m/s: it flies 10 m in the slot, so 10 / 6.4 m/s.
    sc = scene().nodes([[0.0, 0.0]], [100.0], [0.1]).uavs([[990.0, C_MID, H]], battery=[1e6])
    sc.step([1.0, 0.0, 0.0])
    np.testing.assert_allclose(sc.state.uav_pos[0, 0], [1000.0, C_MID, H], rtol=1e-12)
    assert sc.state.battery[0, 0] == pytest.approx(1e6 - zeng_power(10.0 / DT) * DT, rel=1e-9)


def test_an_empty_uav_stops_moving_and_charging(scene: Any) -> None:
    sc = scene().nodes([[C_MID, C_MID]], [100.0], [0.1]).uavs([[C_MID, C_MID, H]], battery=[1.0])
    _, _, _, _, info = sc.step()
    # Its last slot is capped at what was left.
    assert sc.state.battery[0, 0] == 0.0
    assert info["uav_energy_spent_j"][0] == 1.0
    assert info["depleted_uavs"][0] == 1
    e = sc.state.energy[0, 0]
    for _ in range(3):
        _, _, _, _, info = sc.step([1.0, 0.5, 0.0])
        np.testing.assert_array_equal(sc.state.uav_pos[0, 0], [C_MID, C_MID, H])
        assert info["charging_uavs"][0] == 0
        assert info["uav_energy_spent_j"][0] == 0.0
        assert info["depleted_uavs"][0] == 1
        assert sc.state.battery[0, 0] == 0.0
        e -= 0.1 * DT
        assert sc.state.energy[0, 0] == pytest.approx(e, rel=1e-12)


def test_a_battery_that_runs_dry_powers_only_that_part_of_the_slot(scene: Any) -> None:
    # 1/4 of the slot's cost left: the node receives 1/4 of a slot's charge.
    cost = (zeng_power(0.0) + PT) * DT
    sc = scene().nodes([[C_MID, C_MID]], [100.0], [0.1])
    sc.uavs([[C_MID, C_MID, H]], battery=[cost / 4.0])
    _, _, _, _, info = sc.step()
    assert info["energy_delivered_j"][0] == pytest.approx(15.0 * DT / 4.0, rel=1e-9)
    assert info["energy_transmitted_j"][0] == pytest.approx(PT * DT / 4.0, rel=1e-9)
    assert sc.state.energy[0, 0] == pytest.approx(100.0 + 15.0 * DT / 4.0 - 0.1 * DT, rel=1e-9)
    assert info["uav_energy_spent_j"][0] == pytest.approx(cost / 4.0, rel=1e-12)
    assert info["depleted_uavs"][0] == 1


def test_a_landed_uav_does_not_collide(scene: Any) -> None:
    sc = scene(num_uavs=2).nodes([[0.0, 0.0]], [500.0], [0.1])
    sc.uavs([[C_MID, C_MID, H], [C_MID + 5.0, C_MID, H]], battery=[0.0, 1e6])
    _, rew, _, _, info = sc.step()
    assert info["collisions"][0] == 0
    assert info["depleted_uavs"][0] == 1
    np.testing.assert_allclose(rew[0], sc.state.energy[0].mean() / CAP, rtol=1e-12)


# ----------------------------------------------------------------------------- collisions, eq. (14)
def test_two_uavs_within_d_safe_collide(scene: Any) -> None:
    sc = scene(num_uavs=3).nodes([[0.0, 0.0]], [500.0], [0.1])
    sc.uavs([[C_MID, C_MID, H], [C_MID + 5.0, C_MID, H], [C_MID + 100.0, C_MID, H]])
    _, rew, _, _, info = sc.step()
    assert info["collisions"][0] == 1
    r_avg = (500.0 - 0.1 * DT) / CAP
    np.testing.assert_allclose(rew[0], [r_avg - 10.0, r_avg - 10.0, r_avg], rtol=1e-12)


def test_collision_at_exactly_d_safe_counts(scene: Any) -> None:
    sc = scene(num_uavs=2).nodes([[0.0, 0.0]], [500.0], [0.1])
    sc.uavs([[C_MID, C_MID, H], [C_MID + 10.0, C_MID, H]])
    _, _, _, _, info = sc.step()
    assert info["collisions"][0] == 1
    sc.uavs([[C_MID, C_MID, H], [C_MID + 10.001, C_MID, H]])
    _, _, _, _, info = sc.step()
    assert info["collisions"][0] == 0


def test_reward_is_eq_14(scene: Any) -> None:
    # Node 0 dies this slot (0.5 J < 0.64 J), UAVs 0 and 1 collide, UAV 2 is alone.
    sc = scene(num_uavs=3, num_nodes=3)
    sc.nodes([[900.0, 900.0], [900.0, 800.0], [800.0, 900.0]], [0.5, 300.0, 700.0],
             [0.1, 0.1, 0.1])
    sc.uavs([[100.0, 100.0, H], [104.0, 100.0, H], [300.0, 300.0, H]])
    _, rew, _, _, info = sc.step()
    r_avg = (0.0 + (300.0 - 0.64) + (700.0 - 0.64)) / 3.0 / CAP
    np.testing.assert_allclose(rew[0], [r_avg - 5.0 - 10.0, r_avg - 5.0 - 10.0, r_avg - 5.0],
                               rtol=1e-12)
    assert info["dead_nodes"][0] == 1
    assert info["collisions"][0] == 1
    assert info["avg_residual_energy_j"][0] == pytest.approx(r_avg * CAP, rel=1e-12)
    assert info["min_residual_energy_j"][0] == 0.0
    assert info["throughput_kbps"][0] == 2 * 2.0


# ----------------------------------------------------------------------------- kinematics
def test_speed_never_exceeds_vmax_for_action_ones(scene: Any) -> None:
    sc = scene().nodes([[0.0, 0.0]], [500.0], [0.1])
    start = sc.state.uav_pos[0, 0].copy()
    sc.step([1.0, 1.0, 1.0])
    step = sc.state.uav_pos[0, 0] - start
    side = VMAX * DT / math.sqrt(2.0)
    np.testing.assert_allclose(step, [side, side, 0.0], rtol=1e-12)  # v_z ignored at fixed H


def test_speed_limit_in_3d_with_free_altitude(scene: Any) -> None:
    sc = scene(overrides={"uav.altitude_mode": "free", "uav.max_altitude_m": 100.0})
    sc.nodes([[0.0, 0.0]], [500.0], [0.1])
    start = sc.state.uav_pos[0, 0].copy()
    sc.step([1.0, 1.0, 1.0])
    step = sc.state.uav_pos[0, 0] - start
    np.testing.assert_allclose(step, np.full(3, VMAX * DT / math.sqrt(3.0)), rtol=1e-12)
    # and the altitude is clamped to [min, max]
    sc.step([0.0, 0.0, 1.0])
    sc.step([0.0, 0.0, 1.0])
    assert sc.state.uav_pos[0, 0, 2] == 100.0
    for _ in range(8):
        sc.step([0.0, 0.0, -1.0])
    assert sc.state.uav_pos[0, 0, 2] == 5.0


def test_actions_outside_the_box_are_clipped(scene: Any) -> None:
    a = scene().nodes([[0.0, 0.0]], [500.0], [0.1])
    b = scene().nodes([[0.0, 0.0]], [500.0], [0.1])
    for raw, clipped in [([5.0, -0.5, 0.0], [1.0, -0.5, 0.0]), ([-1e9, 0.0, 3.0], [-1.0, 0.0, 1.0]),
                         ([0.2, 7.0, -2.0], [0.2, 1.0, -1.0])]:
        ra = a.step(raw)
        rb = b.step(clipped)
        np.testing.assert_array_equal(a.state.uav_pos, b.state.uav_pos)
        np.testing.assert_array_equal(a.state.battery, b.state.battery)
        np.testing.assert_array_equal(ra[0], rb[0])


def test_step_does_not_modify_the_callers_actions(scene: Any) -> None:
    sc = scene()
    actions = np.array([[[3.0, -2.0, 1.0]]])
    sc.env.step(actions)
    np.testing.assert_array_equal(actions, [[[3.0, -2.0, 1.0]]])


def test_the_area_edge_clamps_positions(scene: Any) -> None:
    sc = scene(num_uavs=2).nodes([[C_MID, C_MID]], [500.0], [0.1])
    sc.uavs([[995.0, 3.0, H], [2.0, 990.0, H]])
    sc.step([1.0, -1.0, 0.0], [-1.0, 1.0, 0.0])
    np.testing.assert_array_equal(sc.state.uav_pos[0], [[1000.0, 0.0, H], [0.0, 1000.0, H]])
    sc.step([1.0, -1.0, 0.0], [-1.0, 1.0, 0.0])  # pushing against the corner: stays
    np.testing.assert_array_equal(sc.state.uav_pos[0], [[1000.0, 0.0, H], [0.0, 1000.0, H]])


# ----------------------------------------------------------------------------- observation
@pytest.mark.parametrize("depot", [False, True], ids=["paper: no depot", "depot in the corner"])
def test_observation_layout_eq_11(make_vec: Any, depot: bool) -> None:
    # Node 0 under the UAV, node 1 out of sensing range (never seen).
    ov = {"scenario.num_uavs": 1, "scenario.num_nodes": 2, "nodes.consumption_process": "constant"}
    env = make_vec(1, {**ov, "depots.positions_m": [[0.0, 0.0]]} if depot else ov)
    env.reset(seed=0)
    s = env.core.state
    s.node_xy[0] = [[C_MID, C_MID], [C_MID + 200.0, C_MID - 100.0]]
    s.energy[0] = [400.0, 200.0]
    s.rate[0] = s.rate_mean[0] = [0.1, 0.1]
    s.seen_step[0] = -env.cfg.scenario.episode_steps
    s.seen_energy[0] = 0.0
    obs, _, _, _, _ = env.step(np.zeros((1, 1, 3)))
    o = obs[0, 0]
    n, h = 2, 7 if depot else 4
    assert o.shape == (h + 4 * n,)
    assert o.dtype == np.float32
    np.testing.assert_allclose(o[0:3], [0.5, 0.5, 1.0], rtol=1e-6)  # x/L, y/L, z/H
    battery = 1.08e6 - (zeng_power(0.0) + PT) * DT
    assert o[3] == pytest.approx(battery / 1.08e6, rel=1e-6)
    if depot:
        # The depot in the corner (0, 0): offset (-0.5, -0.5) L, distance L / sqrt 2, which is
        # half the diagonal.
        np.testing.assert_allclose(o[4:7], [-0.5, -0.5, 0.5], rtol=1e-6)
    e0 = 400.0 + 15.0 * DT - 0.1 * DT
    np.testing.assert_allclose(o[h:h + 2], [e0 / CAP, 0.0], rtol=1e-6)  # seen energy, unseen 0
    np.testing.assert_allclose(o[h + 2:h + 4], [0.0, 1.0], rtol=1e-6)  # age: now, never
    np.testing.assert_allclose(o[h + 4:h + 6], [0.0, 0.2], atol=1e-7)  # dx / L
    np.testing.assert_allclose(o[h + 6:h + 8], [0.0, -0.1], atol=1e-7)  # dy / L
    # Fly away: the last reading is kept and ages by 1/T per slot.
    for k in range(1, 4):
        obs, _, _, _, _ = env.step(np.array([[[1.0, 0.0, 0.0]]]))
        assert obs[0, 0, h] == pytest.approx(e0 / CAP, rel=1e-6)
        assert obs[0, 0, h + 2] == pytest.approx(k / 500.0, rel=1e-6)


def test_slot_metrics_are_reported() -> None:
    core = BatchedCore(mcec.load_env_config("paper"), 2)
    core.seed([0, 1])
    core.reset()
    res = core.step(np.zeros((2, 3, 3)))
    assert set(res.metrics) == set(SLOT_METRICS)
    for key in SLOT_METRICS:
        assert np.shape(res.metrics[key]) == (2,), key


def test_reset_draws_table_1_ranges() -> None:
    core = BatchedCore(mcec.load_env_config("paper", {"scenario.layout": "random"}), 64)
    core.seed(list(range(64)))
    core.reset()
    s = core.state
    assert s.energy.min() >= 100.0 and s.energy.max() <= 600.0
    assert s.rate_mean.min() >= 0.05 and s.rate_mean.max() <= 0.15
    np.testing.assert_array_equal(s.rate, s.rate_mean)
    assert s.node_xy.min() >= 0.0 and s.node_xy.max() <= 1000.0
    assert s.alive.all()
    np.testing.assert_array_equal(s.battery, 1.08e6)
    np.testing.assert_array_equal(s.t, 0)
    # a random layout differs between environments; a fixed one does not
    assert not np.array_equal(s.node_xy[0], s.node_xy[1])
    fixed = BatchedCore(mcec.load_env_config("paper"), 2)
    fixed.seed([0, 1])
    fixed.reset()
    np.testing.assert_array_equal(fixed.state.node_xy[0], fixed.state.node_xy[1])
    assert not np.array_equal(fixed.state.energy[0], fixed.state.energy[1])


def test_delta_mode_rewards_the_change_of_mean_energy(scene: Any) -> None:
    # Potential-based shaping: a hovering UAV adds 96 J to one of two nodes, both consume 0.64 J.
    sc = scene(num_nodes=2, overrides={"reward.avg_mode": "delta", "reward.avg_weight": 100.0})
    sc.nodes([[C_MID, C_MID], [0.0, 0.0]], [100.0, 300.0], [0.1, 0.1]).uavs([[C_MID, C_MID, H]])
    _, rew, _, _, _ = sc.step()
    change = (15.0 * DT - 2 * 0.1 * DT) / 2.0
    assert rew[0, 0] == pytest.approx(100.0 * change / CAP, rel=1e-9)


def test_the_hover_threshold_is_inclusive_exactly(scene: Any) -> None:
    # Exact binary numbers: V_max 16 m/s, threshold 0.125 V_max = 2 m/s, 8 s slots, so a UAV
    # flying 0.125 V_max moves exactly 16 m and its speed equals the threshold: it hovers
    # ("speed <= threshold"); a speed above it by 2^-30 V_max (a displacement the 500 m
    # positions still resolve) does not.
    ov = {"uav.max_speed_mps": 16.0, "charging.hover_speed_fraction": 0.125,
          "scenario.slot_s": 8.0}
    sc = scene(overrides=ov).nodes([[C_MID, C_MID]], [100.0], [0.1])
    sc.uavs([[C_MID - 16.0, C_MID, H]])
    _, _, _, _, info = sc.step([0.125, 0.0, 0.0])
    assert sc.state.uav_pos[0, 0, 0] == C_MID
    assert info["charging_uavs"][0] == 1
    sc.uavs([[C_MID - 16.0, C_MID, H]])
    _, _, _, _, info = sc.step([0.125 + 2.0**-30, 0.0, 0.0])
    assert info["charging_uavs"][0] == 0


@pytest.mark.parametrize("harvester", ["linear", "logistic"])
def test_rayleigh_fading_never_delivers_more_than_is_transmitted(scene: Any,
                                                                 harvester: str) -> None:
    # -ln(u) is unbounded: directly over a node (15 W mean) a draw above ~6.7 would deliver more
    # than the 100 W transmitted. 2,000 draws over 4 nodes: every slot stays within P_t dt.
    ov = {"charging.fading": "rayleigh", "charging.harvester": harvester}
    sc = scene(num_uavs=4, num_nodes=4, overrides=ov)
    xy = [[100.0 + 200.0 * j, 500.0] for j in range(4)]
    sc.nodes(xy, [100.0] * 4, [0.0] * 4).uavs([[x, y, H] for x, y in xy])
    peak = 0.0
    for _ in range(500):
        _, _, _, _, info = sc.step()
        per_uav = sc.state.energy[0] - 100.0
        assert (per_uav >= -1e-9).all() and (per_uav <= PT * DT * (1 + 1e-12)).all()
        peak = max(peak, float(per_uav.max()))
        assert info["energy_delivered_j"][0] <= info["energy_transmitted_j"][0] * (1 + 1e-12)
        sc.nodes(xy, [100.0] * 4, [0.0] * 4)
    if harvester == "linear":
        assert peak == pytest.approx(PT * DT)  # the cap was reached: the draws do go that high
