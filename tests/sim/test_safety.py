"""The safety filter (docs/model.md 'Safety filter'): hand-computed projections and the
guarantee that separated UAVs stay separated whatever they are commanded."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

from mcec.sim import physics
from mcec.sim.safety import safety_filter

DT, VMAX, D = 6.4, 15.0, 10.0
SHIELD = {"safety.filter": True}


def test_head_on_pair_is_pushed_apart_symmetrically() -> None:
    pos = np.array([[[100.0, 500.0, 10.0], [300.0, 500.0, 10.0]]])
    vel = np.array([[[VMAX, 0.0, 0.0], [-VMAX, 0.0, 0.0]]])  # would end at 196 and 204: 8 m
    new, changed, infeasible = safety_filter(
        pos, vel, np.ones((1, 2), dtype=bool), D, 0.5, DT, 1000.0, 10.0, 10.0, VMAX)
    end = pos + new * DT
    # Each is pushed back by (10.5 - 8) / 2 = 1.25 m along the line between them.
    np.testing.assert_allclose(end[0, :, 0], [194.75, 205.25], rtol=1e-12)
    assert changed.all() and infeasible[0] == 0


def test_far_apart_commands_pass_unchanged() -> None:
    pos = np.array([[[100.0, 500.0, 10.0], [600.0, 500.0, 10.0]]])
    vel = np.array([[[VMAX, 0.0, 0.0], [0.0, VMAX, 0.0]]])
    new, changed, _ = safety_filter(pos, vel, np.ones((1, 2), dtype=bool), D, 0.5, DT,
                                            1000.0, 10.0, 10.0, VMAX)
    np.testing.assert_array_equal(new, vel)
    assert not changed.any()


def test_cornered_pair_falls_back_to_hovering() -> None:
    # Both pinned against the same corner: pushing apart is cut back by the walls, so the
    # fallback holds them where they are (12 m apart, safe).
    pos = np.array([[[0.0, 0.0, 10.0], [12.0, 0.0, 10.0]]])
    vel = np.array([[[-VMAX, -VMAX, 0.0], [-VMAX, 0.0, 0.0]]]) / np.sqrt([2.0, 1.0])[None, :, None]
    new, _, infeasible = safety_filter(pos, vel, np.ones((1, 2), dtype=bool), D, 0.5,
                                               DT, 1000.0, 10.0, 10.0, VMAX, iterations=0)
    end = physics.move(pos, new, DT, 1000.0, 10.0, 10.0)
    assert np.linalg.norm(end[0, 0, :2] - end[0, 1, :2]) > D
    assert infeasible[0] == 0


@pytest.mark.parametrize("policy", ["random", "toward-centre"])
def test_separated_uavs_never_collide_with_the_filter(make_vec: Any, policy: str) -> None:
    ov = {**SHIELD, "scenario.num_uavs": 5, "scenario.area_size_m": 150.0,
          "scenario.episode_steps": 150, "uav.start_spacing_m": 12.0, "charging.radius_m": 5.0}
    rng = np.random.default_rng(0)
    env = make_vec(4, ov)
    env.reset(seed=[0, 1, 2, 3])
    interventions = 0
    for _ in range(150):
        if policy == "random":
            a = rng.uniform(-1.0, 1.0, size=(4, 5, 3))
        else:  # everyone aims at the centre: maximal conflict
            a = (75.0 - env.core.state.uav_pos) / (VMAX * DT)
            a[..., 2] = 0.0
        _, _, _, _, info = env.step(a)
        assert info["collisions"].sum() == 0
        assert info["safety_infeasible"].sum() == 0
        interventions += int(info["safety_interventions"].sum())
    assert interventions > 0


def test_without_the_filter_the_same_commands_collide(make_vec: Any) -> None:
    ov = {"scenario.num_uavs": 5, "scenario.area_size_m": 150.0, "scenario.episode_steps": 20,
          "uav.start_spacing_m": 12.0}
    env = make_vec(1, ov)
    env.reset(seed=0)
    hits = 0
    for _ in range(20):
        a = (75.0 - env.core.state.uav_pos) / (VMAX * DT)
        a[..., 2] = 0.0
        _, _, _, _, info = env.step(a)
        hits += int(info["collisions"].sum())
        assert info["safety_interventions"].sum() == 0
    assert hits > 0


def test_a_pair_too_close_to_separate_in_one_slot_is_reported(scene: Any) -> None:
    # 3 m apart with 0.1 s slots (1.5 m of reach): 10 m cannot be restored in one slot.
    sc = scene(num_uavs=2, overrides={**SHIELD, "scenario.slot_s": 0.1})
    sc.nodes([[900.0, 900.0]], [400.0], [0.1]).uavs([[500.0, 500.0, 10.0], [503.0, 500.0, 10.0]])
    _, _, _, _, info = sc.step()
    assert info["safety_infeasible"][0] == 1
    assert info["collisions"][0] == 1


def test_uavs_landing_on_a_depot_are_exempt(scene: Any) -> None:
    sc = scene(num_uavs=2, overrides={**SHIELD, "depots.positions_m": [[500.0, 500.0]]})
    # 6 m apart, both within the depot's 10 m: docked on separate pads, left where they are.
    sc.nodes([[900.0, 900.0]], [400.0], [0.1]).uavs([[503.0, 500.0, 10.0], [497.0, 500.0, 10.0]])
    _, _, _, _, info = sc.step()
    np.testing.assert_allclose(sc.state.uav_pos[0, :, 0], [503.0, 497.0])
    assert info["safety_interventions"][0] == 0 and info["safety_infeasible"][0] == 0
    assert info["collisions"][0] == 0


def test_a_jam_toward_one_point_keeps_moving_and_stays_safe() -> None:
    # 8 UAVs on a 15 m ring (neighbours 11.5 m apart), all commanded to the centre at V_max.
    # Hovering both UAVs of every pair too close froze the whole swarm for the whole episode;
    # with priority by index the lowest-index UAV of a jam keeps its step, so the swarm moves.
    m, centre = 8, np.array([500.0, 500.0])
    ang = 2 * np.pi * np.arange(m) / m
    pos = np.zeros((1, m, 3))
    pos[0, :, :2] = centre + 15.0 * np.column_stack([np.cos(ang), np.sin(ang)])
    pos[0, :, 2] = 10.0
    start = np.linalg.norm(pos[0, :, :2] - centre, axis=1)
    moved = np.zeros(m, dtype=bool)
    for _ in range(50):
        to = centre - pos[0, :, :2]
        dist = np.linalg.norm(to, axis=1, keepdims=True)
        vel = np.zeros((1, m, 3))
        vel[0, :, :2] = VMAX * to / np.maximum(dist, 1e-9) * np.minimum(1.0, dist / (VMAX * DT))
        new, _, infeasible = safety_filter(pos, vel, np.ones((1, m), dtype=bool), D, 0.5, DT,
                                           1000.0, 10.0, 10.0, VMAX)
        end = physics.move(pos, new, DT, 1000.0, 10.0, 10.0)
        moved |= np.linalg.norm(end[0, :, :2] - pos[0, :, :2], axis=1) > 1e-9
        gaps = [np.linalg.norm(end[0, j, :2] - end[0, k, :2])
                for j in range(m) for k in range(j + 1, m)]
        assert min(gaps) > D and infeasible[0] == 0
        pos = end
    assert moved.any()
    now = np.linalg.norm(pos[0, :, :2] - centre, axis=1)
    assert now.min() < 3.0 < 15.0 <= start.min() + 1e-9  # one UAV got close to the point
