"""Mobile nodes (docs/model.md 'Mobile nodes'): the random-waypoint step by hand, and nodes that
stay in the area and carry the UAVs' observations along."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

from mcec.sim import physics

DT = 6.4


def test_a_node_walks_toward_its_goal_then_draws_the_next() -> None:
    xy = np.array([[[0.0, 0.0], [100.0, 100.0]]])
    goal = np.array([[[30.0, 40.0], [101.0, 100.0]]])  # 50 m away; 1 m away
    speed = np.array([[5.0, 5.0]])  # 32 m per slot
    u = np.array([[[0.1, 0.2, 0.3], [0.5, 0.25, 1.0]]])
    new, g, v = physics.random_waypoint(xy, goal, speed, u, DT, 1000.0, 1.0, 3.0)
    np.testing.assert_allclose(new[0, 0], [30.0 * 32 / 50, 40.0 * 32 / 50])  # 32 m along
    np.testing.assert_allclose(g[0, 0], [30.0, 40.0])
    assert v[0, 0] == 5.0
    np.testing.assert_allclose(new[0, 1], [101.0, 100.0])  # arrived: stops on the goal
    np.testing.assert_allclose(g[0, 1], [500.0, 250.0])  # next goal: uniforms x L
    assert v[0, 1] == pytest.approx(3.0)  # 1 + (3 - 1) x 1.0


def test_mobile_nodes_stay_in_the_area_and_move_at_their_speed(make_vec: Any) -> None:
    ov = {"nodes.mobility": "random_waypoint", "nodes.speed_min_mps": 0.5,
          "nodes.speed_max_mps": 2.0, "scenario.episode_steps": 250}
    env = make_vec(2, ov)
    env.reset(seed=[3, 4])
    prev = env.core.state.node_xy.copy()
    moved = 0.0
    for _ in range(200):
        obs, _, _, _, _ = env.step(np.zeros((2, 3, 3)))
        xy = env.core.state.node_xy
        step = np.linalg.norm(xy - prev, axis=2)
        assert (step <= 2.0 * DT + 1e-9).all()
        assert (xy >= 0.0).all() and (xy <= 1000.0).all()
        moved += float(step.sum())
        prev = xy.copy()
        # The observation's node offsets follow the moving nodes.
        dx = obs[..., 4 + 2 * 40: 4 + 3 * 40].astype(np.float64) * 1000.0
        want = xy[:, None, :, 0] - env.core.state.uav_pos[:, :, None, 0]
        np.testing.assert_allclose(dx, want, atol=1e-3)
    assert moved > 0.5 * DT * 200 * 80  # every node keeps walking (>= 0.5 m/s, no pause)


def test_static_nodes_are_the_papers(make_vec: Any) -> None:
    a, b = make_vec(1), make_vec(1, {"nodes.speed_max_mps": 3.0})
    a.reset(seed=0)
    b.reset(seed=0)
    for _ in range(5):
        a.step(np.zeros((1, 3, 3)))
        b.step(np.zeros((1, 3, 3)))
    np.testing.assert_array_equal(a.core.state.node_xy, b.core.state.node_xy)
    np.testing.assert_array_equal(a.core.state.energy, b.core.state.energy)
