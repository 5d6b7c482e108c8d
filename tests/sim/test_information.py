"""Information models (docs/model.md 'Information models'): what each one reveals, and when.

Scenes: constant consumption, one UAV parked far from the nodes (sensing radius 10 m), a request
threshold of 0.5 E_cap = 400 J. Observation columns (no depot): energy at 4 + i, age at 4 + N + i.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

DT, CAP = 6.4, 800.0
FAR = [[50.0, 50.0, 10.0]]


def forget(sc: Any) -> None:
    """Clear the memory the real reset left (readings of the nodes the scene replaced) and re-arm
    the information model on the hand-set energies."""
    sc.state.seen_step[...] = -sc.env.cfg.scenario.episode_steps
    sc.state.seen_energy[...] = 0.0
    sc.env.core.knowledge.reset(sc.state, np.ones(1, dtype=bool))


def requests_scene(scene: Any, energy: list[float], rate: list[float], **info: Any) -> Any:
    ov = {"information.model": "requests", "information.request_threshold": 0.5,
          **{f"information.{k}": v for k, v in info.items()}}
    n = len(energy)
    xy = [[300.0 + 50.0 * i, 700.0] for i in range(n)]
    sc = scene(num_nodes=n, overrides=ov).nodes(xy, energy, rate).uavs(FAR)
    forget(sc)
    return sc


def test_a_crossing_is_reported_in_the_same_slot(scene: Any) -> None:
    sc = requests_scene(scene, [404.0, 700.0], [0.5, 0.5])  # 3.2 J per slot
    obs, _, _, _, _ = sc.step()
    assert sc.state.seen_step[0, 0, 0] < 0, "404 J -> 400.8 J: still above 400 J"
    obs, _, _, _, _ = sc.step()  # 397.6 J: crosses now
    assert sc.state.seen_step[0, 0, 0] == 2
    assert obs[0, 0, 4] == pytest.approx(397.6 / CAP, rel=1e-6)
    assert obs[0, 0, 4 + 2] == 0.0, "reported this slot: age 0"
    assert sc.state.seen_step[0, 0, 1] < 0, "node 1 never reports"


def test_a_delayed_report_arrives_later_with_its_age(scene: Any) -> None:
    sc = requests_scene(scene, [402.0], [0.5], report_delay_slots=3)
    sc.step()  # 398.8 J at slot 1: sent now, due at slot 4
    for _ in range(2):
        sc.step()
        assert sc.state.seen_step[0, 0, 0] < 0
    obs, _, _, _, _ = sc.step()
    assert sc.state.seen_step[0, 0, 0] == 1
    assert sc.state.seen_energy[0, 0, 0] == pytest.approx(398.8)
    assert obs[0, 0, 5] == pytest.approx(3 / 500, rel=1e-6)


def test_lost_reports_are_about_the_loss_rate(scene: Any) -> None:
    n = 400
    sc = requests_scene(scene, [390.0] * n, [0.1] * n, report_loss=0.3)
    # Every node starts below the threshold and reports at reset; about 30 % are lost.
    heard = (sc.state.seen_step[0, 0] == 0).mean()
    assert 0.6 < heard < 0.8


def test_a_recharged_node_reports_again(scene: Any) -> None:
    sc = requests_scene(scene, [398.0], [0.5])
    assert sc.state.seen_step[0, 0, 0] == 0, "below the threshold at the start: reported"
    sc.state.energy[0, 0] = 410.0  # as if charged back above the threshold
    for _ in range(3):  # 406.8, 403.6, 400.4 J: re-armed, silent
        sc.step()
        assert sc.state.seen_step[0, 0, 0] == 0
    sc.step()  # 397.2 J: crosses again at slot 4
    assert sc.state.seen_step[0, 0, 0] == 4


def test_views_hide_what_the_model_hides(scene: Any) -> None:
    for model in ("global", "requests", "local"):
        ov = {"information.model": model, "information.request_threshold": 0.5}
        sc = scene(num_nodes=3, overrides=ov).nodes(
            [[60.0, 50.0], [500.0, 500.0], [900.0, 900.0]], [600.0, 390.0, 700.0],
            [0.1, 0.1, 0.1]).uavs(FAR)
        core = sc.env.core
        forget(sc)
        sc.step()  # node 0 is sensed (10 m away); node 1 reported (requests); node 2 unknown
        view = core.controller_state()
        true_e = sc.state.energy[0].copy()
        if model == "global":
            assert view is core.state
            continue
        c_nom = 0.1  # the middle of the paper's 0.05-0.15 J/s
        assert view.energy[0, 0] == pytest.approx(true_e[0]), "sensed this slot: exact"
        np.testing.assert_allclose(view.rate, c_nom)
        if model == "requests":
            # reported at reset (390 J) and aged one slot at the nominal rate; node 2: no news
            assert view.energy[0, 1] == pytest.approx(390.0 - c_nom * DT)
            assert view.energy[0, 2] == CAP
        else:
            prior = 350.0 - c_nom * DT  # middle of the initial range, aged
            np.testing.assert_allclose(view.energy[0, 1:], [prior, prior])
        # Changing the truth of unsensed nodes changes nothing in the view.
        sc.state.energy[0, 1:] = [5.0, 6.0]
        np.testing.assert_array_equal(core.controller_state().energy[0, 1:], view.energy[0, 1:])


def test_a_node_sensed_dead_is_believed_dead(scene: Any) -> None:
    sc = scene(num_nodes=2, overrides={"information.model": "local", "charging.radius_m": 5.0}
               ).nodes([[57.0, 50.0], [900.0, 900.0]], [0.5, 500.0], [0.1, 0.1]).uavs(FAR)
    forget(sc)
    sc.step()  # 0.5 J - 0.64 J: dies 7 m from the UAV, sensed but out of charging range
    view = sc.env.core.controller_state()
    np.testing.assert_array_equal(view.alive[0], [False, True])
    assert view.energy[0, 0] == 0.0
