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


def _core(xyz: list[list[float]], battery: list[float] | None = None,
          overrides: dict[str, Any] | None = None) -> Any:
    """A one-env core with the shield on and the UAVs placed by hand (V_max 15 m/s, 6.4 s
    slots: 96 m per slot; hover at <= 1.5 m/s; D_safe 10 m, margin 0.5 m)."""
    import mcec

    env = mcec.make_vec_env(1, overrides={**SHIELD, "scenario.num_uavs": len(xyz),
                                          "nodes.consumption_process": "constant",
                                          **(overrides or {})})
    env.reset(seed=0)
    s = env.core.state
    s.uav_pos[0] = np.asarray(xyz, dtype=np.float64)
    if battery is not None:
        s.battery[0] = np.asarray(battery, dtype=np.float64)
    return env.core


def test_shield_clips_actions_to_the_unit_box_where_it_leaves_them() -> None:
    core = _core([[100.0, 100.0, 10.0], [800.0, 800.0, 10.0]])
    out, changed, _ = core.shield(np.array([[[3.0, -2.0, 0.4], [0.5, 1.5, -7.0]]]))
    np.testing.assert_array_equal(out[0], [[1.0, -1.0, 0.4], [0.5, 1.0, -1.0]])
    assert not changed.any()


def test_only_a_uav_slow_enough_to_dock_is_exempt_at_a_depot() -> None:
    depot = {"depots.positions_m": [[500.0, 500.0]]}
    # Creeping at 1.2 m/s (7.68 m per slot, below the 1.5 m/s hover speed) in -x onto the
    # depot, ending 5 m apart: both dock, on separate pads, and keep their commands.
    creep = -1.2 / 15.0
    core = _core([[506.0, 500.0, 10.0], [511.0, 500.0, 10.0]], overrides=depot)
    out, changed, _ = core.shield(np.array([[[creep, 0.0, 0.0], [creep, 0.0, 0.0]]]))
    assert not changed.any()
    np.testing.assert_array_equal(out[0, :, 0], [creep, creep])
    # Crossing the depot at 12 m per slot (1.875 m/s, faster than hovering) is flying: ending
    # 8 m from the depot and 8 m from a UAV hovering outside its radius, the shield steps in.
    fast = 12.0 / 6.4 / 15.0
    core = _core([[496.0, 500.0, 10.0], [516.0, 500.0, 10.0]], overrides=depot)
    _, changed, _ = core.shield(np.array([[[fast, 0.0, 0.0], [0.0, 0.0, 0.0]]]))
    assert changed[0].any()


def test_the_shield_guards_uavs_with_any_charge_and_ignores_depleted_ones() -> None:
    toward = np.array([[[0.0, 0.0, 0.0], [-4.0 / 6.4 / 15.0, 0.0, 0.0]]])  # ends 6 m from UAV 0
    # UAV 0 has landed for good (battery 0): it is not in the way, UAV 1 keeps its command.
    core = _core([[300.0, 300.0, 10.0], [310.0, 300.0, 10.0]], battery=[0.0, 1e5])
    _, changed, _ = core.shield(toward)
    assert not changed.any()
    # With half a joule left UAV 0 still flies, and UAV 1 must keep clear of it.
    core = _core([[300.0, 300.0, 10.0], [310.0, 300.0, 10.0]], battery=[0.5, 1e5])
    _, changed, _ = core.shield(toward)
    assert changed[0, 1]


def test_predictions_that_coincide_are_split_along_the_current_offset() -> None:
    # Both commanded onto (200, 500) from 10 m either side: the predicted offset is 0, so the
    # push follows the current offset (UAV 0 stays on the left), along x only.
    pos = np.array([[[190.0, 500.0, 10.0], [210.0, 500.0, 10.0]]])
    vel = np.array([[[10.0 / DT, 0.0, 0.0], [-10.0 / DT, 0.0, 0.0]]])
    new, _, _ = safety_filter(pos, vel, np.ones((1, 2), dtype=bool), D, 0.5, DT, 1000.0,
                              10.0, 10.0, VMAX, iterations=1)
    end = pos + new * DT
    np.testing.assert_allclose(end[0, :, 0], [194.75, 205.25], rtol=1e-12)
    np.testing.assert_allclose(end[0, :, 1], [500.0, 500.0], rtol=1e-12)


def test_stacked_uavs_are_split_along_x() -> None:
    # Same position, both hovering: no offset to follow, so the push is along +x for UAV 0.
    pos = np.array([[[300.0, 300.0, 10.0], [300.0, 300.0, 10.0]]])
    new, _, _ = safety_filter(pos, np.zeros((1, 2, 3)), np.ones((1, 2), dtype=bool), D, 0.5,
                              DT, 1000.0, 10.0, 10.0, VMAX, iterations=1)
    end = pos + new * DT
    np.testing.assert_allclose(end[0, :, :2], [[305.25, 300.0], [294.75, 300.0]], rtol=1e-12)


def test_an_environment_without_conflict_is_untouched_beside_one_with_it() -> None:
    pos = np.array([[[100.0, 500.0, 10.0], [300.0, 500.0, 10.0]],
                    [[100.0, 500.0, 10.0], [600.0, 500.0, 10.0]]])
    vel = np.array([[[VMAX, 0.0, 0.0], [-VMAX, 0.0, 0.0]],
                    [[VMAX, 0.0, 0.0], [0.0, VMAX, 0.0]]])
    new, changed, _ = safety_filter(pos, vel, np.ones((2, 2), dtype=bool), D, 0.5, DT,
                                    1000.0, 10.0, 10.0, VMAX)
    assert changed[0].all() and not changed[1].any()
    np.testing.assert_array_equal(new[1], vel[1])


def test_ending_exactly_d_safe_apart_is_too_close() -> None:
    # Eq. 4 counts a pair at D_safe as colliding, so the fallback must too: UAV 1 would end
    # exactly 10 m from UAV 0 (1 s slot, exact binary values) and yields; the projection is off.
    pos = np.array([[[100.0, 500.0, 10.0], [120.0, 500.0, 10.0]]])
    vel = np.array([[[0.0, 0.0, 0.0], [-10.0, 0.0, 0.0]]])
    new, changed, infeasible = safety_filter(pos, vel, np.ones((1, 2), dtype=bool), D, 0.5,
                                             1.0, 1000.0, 10.0, 10.0, VMAX, iterations=0)
    np.testing.assert_array_equal(new[0, 1], [0.0, 0.0, 0.0])
    assert changed[0, 1] and infeasible[0] == 0


def test_the_fallback_ignores_a_pair_with_an_unprotected_uav() -> None:
    # UAV 0 is docked (inactive): UAV 1 may end 5 m from it, and only UAV 1's own pairs count.
    pos = np.array([[[100.0, 500.0, 10.0], [120.0, 500.0, 10.0]]])
    vel = np.array([[[0.0, 0.0, 0.0], [-15.0, 0.0, 0.0]]])
    active = np.array([[False, True]])
    new, changed, infeasible = safety_filter(pos, vel, active, D, 0.5, 1.0, 1000.0, 10.0, 10.0,
                                             VMAX, iterations=0)
    np.testing.assert_array_equal(new, vel)
    assert not changed.any() and infeasible[0] == 0


def test_docking_includes_the_radius_and_the_hover_speed_themselves() -> None:
    # Exact binary values: 1 s slots, V_max 16 m/s, hover at 0.125 V_max = 2 m/s. UAV 0 moves
    # 2 m (at the hover speed) to end exactly 10 m (the radius) from the depot: it docks, as in
    # the env's docking rule (<= both), so UAV 1, hovering 6 m away outside the radius, does not
    # make the shield step in.
    core = _core([[508.0, 500.0, 10.0], [516.0, 500.0, 10.0]], overrides={
        "depots.positions_m": [[500.0, 500.0]], "scenario.slot_s": 1.0,
        "uav.max_speed_mps": 16.0, "charging.hover_speed_fraction": 0.125})
    _, changed, _ = core.shield(np.array([[[0.125, 0.0, 0.0], [0.0, 0.0, 0.0]]]))
    assert not changed.any()


def test_crossing_paths_are_pushed_apart_along_the_predicted_offset() -> None:
    # UAV 0 flies +x, UAV 1 +y; they would end 8.5 m apart with UAV 0 to the lower right of
    # UAV 1, the other way round from where they start. Each keeps its full 96 m step (pushed
    # sideways, then cut back to its reach), and they end more than D_safe apart on the sides
    # of the predicted offset.
    pos = np.array([[[100.0, 500.0, 10.0], [190.0, 410.0, 10.0]]])
    vel = np.array([[[VMAX, 0.0, 0.0], [0.0, VMAX, 0.0]]])
    new, _, infeasible = safety_filter(pos, vel, np.ones((1, 2), dtype=bool), D, 0.5, DT,
                                       1000.0, 10.0, 10.0, VMAX)
    end = pos + new * DT
    np.testing.assert_allclose(np.linalg.norm(end[0] - pos[0], axis=1), [96.0, 96.0],
                               rtol=1e-12)
    off = end[0, 0, :2] - end[0, 1, :2]
    assert off[0] > 0 > off[1] and np.linalg.norm(off) > D and infeasible[0] == 0
    # The reflection (x, y) -> (y - 310, x + 310) swaps the two UAVs and their commands, so the
    # symmetric push leaves them on a diagonal: the offset is (d, -d).
    np.testing.assert_allclose(end[0, 1, :2], [end[0, 0, 1] - 310.0, end[0, 0, 0] + 310.0],
                               rtol=1e-12)


def test_a_slow_mover_yields_as_any_mover_does() -> None:
    # UAV 1 creeps 0.5 m to end exactly D_safe from UAV 0 (1 s slot, projection off): it moves,
    # so it yields and stays 10.5 m away.
    pos = np.array([[[100.0, 500.0, 10.0], [110.5, 500.0, 10.0]]])
    vel = np.array([[[0.0, 0.0, 0.0], [-0.5, 0.0, 0.0]]])
    new, _, infeasible = safety_filter(pos, vel, np.ones((1, 2), dtype=bool), D, 0.5, 1.0,
                                       1000.0, 10.0, 10.0, VMAX, iterations=0)
    np.testing.assert_array_equal(new[0, 1], [0.0, 0.0, 0.0])
    assert infeasible[0] == 0


def test_a_pair_starting_exactly_d_safe_apart_is_reported() -> None:
    # Hovering 10 m apart with the projection off: still colliding by eq. 4 (<= D_safe).
    pos = np.array([[[100.0, 500.0, 10.0], [110.0, 500.0, 10.0]]])
    _, _, infeasible = safety_filter(pos, np.zeros((1, 2, 3)), np.ones((1, 2), dtype=bool), D,
                                     0.5, 1.0, 1000.0, 10.0, 10.0, VMAX, iterations=0)
    assert infeasible[0] == 1
