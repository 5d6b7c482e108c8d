"""The fused Numba kernel against the NumPy reference, slot by slot (JaxMARL's parity pattern)."""

from __future__ import annotations

import numpy as np
import pytest

from mcec.config import load_env_config
from mcec.sim import kernel
from mcec.sim.core import BatchedCore, resolve_backend

VARIANTS = {
    "paper": {},
    "revive+iid+per_slot": {"nodes.revive_on_charge": True, "nodes.consumption_process": "iid",
                            "reward.death_mode": "per_slot", "reward.avg_mode": "delta"},
    "constant+free-altitude": {"nodes.consumption_process": "constant",
                               "uav.altitude_mode": "free"},
    "observation options": {"observation.see_teammates": True, "observation.share_memory": True,
                            "observation.node_frame": "absolute", "scenario.num_uavs": 4},
    "depots: swap, two stations": {"depots.mode": "swap", "depots.swap_time_s": 20.0,
                                   "depots.positions_m": [[500.0, 500.0], [100.0, 900.0]],
                                   "depots.radius_m": 400.0, "uav.battery_j": 30000.0},
    "depots: recharge, wide radius": {"depots.positions_m": [[500.0, 500.0]],
                                      "depots.radius_m": 600.0, "uav.battery_j": 20000.0,
                                      "depots.recharge_power_w": 150.0},
    "multi-objective reward": {"reward.min_weight": 2.0, "reward.fairness_weight": 0.5,
                               "reward.throughput_weight": 1.5, "reward.lifetime_weight": 0.25},
    "realistic power: random urban, rayleigh, jitter, logistic": {
        "charging.channel": "dense_urban", "charging.fading": "rayleigh",
        "charging.hover_jitter_m": 2.0, "charging.harvester": "logistic"},
    "realistic power: expected highrise": {"charging.channel": "highrise_urban",
                                           "charging.channel_draw": "expected"},
    "heterogeneous UAVs": {"uav.speeds_mps": [15.0, 6.0, 25.0],
                           "charging.radii_m": [10.0, 30.0, 5.0]},
    "mobile nodes": {"nodes.mobility": "random_waypoint", "nodes.speed_min_mps": 5.0,
                     "nodes.speed_max_mps": 40.0, "scenario.area_size_m": 300.0},
    "safety filter": {"safety.filter": True, "scenario.num_uavs": 4},
    "bursty consumption": {"nodes.consumption_process": "bursty", "nodes.burst_start_prob": 0.2,
                           "nodes.burst_mean_slots": 3.0},
    "global nodes, small": {"observation.global_nodes": True, "scenario.num_nodes": 7,
                            "scenario.num_uavs": 2, "uav.battery_j": 40000.0},
}


def _drive(core: BatchedCore, rng: np.random.Generator, t: int) -> np.ndarray:
    """Random commands, many of them zero (hover) so that charging happens."""
    a = rng.uniform(-1.3, 1.3, size=(core.num_envs, core.m, 3))
    a[rng.random((core.num_envs, core.m)) < 0.6] = 0.0
    return a


def _stage(cores: list[BatchedCore], rng: np.random.Generator) -> None:
    """Put UAVs over nodes (two over the same one), fill one node, empty a battery."""
    b, m = cores[0].num_envs, cores[0].m
    picks = rng.integers(0, cores[0].n, size=(b, m))
    picks[:, -1] = picks[:, 0]
    jitter = rng.uniform(-6, 6, size=(b, m, 2))
    for c in cores:
        s = c.state
        s.uav_pos[..., :2] = np.take_along_axis(s.node_xy, picks[..., None], axis=1) + jitter
        s.energy[:, 0] = c.cfg.nodes.capacitor_j - 1.0
        s.battery[0, 0] = 50.0


@pytest.mark.parametrize("variant", list(VARIANTS))
def test_kernel_matches_reference(variant: str) -> None:
    cfg = load_env_config("paper", {**VARIANTS[variant], "scenario.episode_steps": 120})
    cores = [BatchedCore(cfg, 6, backend="numpy"), BatchedCore(cfg, 6, backend="numba")]
    rng = np.random.default_rng(7)
    for c in cores:
        c.seed(list(range(100, 106)))
        c.reset()
    _stage(cores, rng)
    charged, serviced = 0, 0.0
    for t in range(120):
        if t == 60:
            _stage(cores, rng)
        a = _drive(cores[0], rng, t)
        ref, fast = cores[0].step(a), cores[1].step(a)
        np.testing.assert_array_equal(ref.targets, fast.targets)
        np.testing.assert_allclose(fast.obs, ref.obs, rtol=0, atol=2e-7)
        np.testing.assert_allclose(fast.rewards, ref.rewards, rtol=1e-12, atol=1e-12)
        np.testing.assert_array_equal(ref.terminated, fast.terminated)
        np.testing.assert_array_equal(ref.truncated, fast.truncated)
        for k in ref.metrics:
            np.testing.assert_allclose(fast.metrics[k], ref.metrics[k], rtol=1e-9, atol=1e-9,
                                       err_msg=k)
            assert fast.metrics[k].dtype.kind == ref.metrics[k].dtype.kind, k
        for name in ("energy", "alive", "rate", "uav_pos", "battery", "dock_slots",
                     "seen_energy", "seen_step", "node_xy", "node_goal", "node_speed"):
            np.testing.assert_allclose(getattr(cores[1].state, name),
                                       getattr(cores[0].state, name), rtol=1e-12, atol=1e-8,
                                       err_msg=name)
        charged += int(ref.metrics["charging_uavs"].sum())
        serviced += float(ref.metrics["depot_energy_j"].sum())
    assert charged >= 5, "the scenario must exercise charging"
    if variant.startswith("depots"):
        assert serviced > 0, "the scenario must exercise the depots"
    assert cores[0].state.battery[0, 0] == 0.0, "a battery must run dry"


def test_parallel_chunks_equal_serial() -> None:
    cfg = load_env_config("paper", {"scenario.episode_steps": 30})
    b = kernel.PARALLEL_MIN_ENVS
    cores = [BatchedCore(cfg, b, backend="numba") for _ in range(2)]
    for c in cores:
        c.seed(list(range(b)))
        c.reset()
    rng = np.random.default_rng(0)
    for _ in range(30):
        a = rng.uniform(-1, 1, size=(b, 3, 3))
        s = cores[0].state
        r_par = cores[0].step(a)  # >= PARALLEL_MIN_ENVS: chunked on every thread
        st = cores[1].state
        obs = np.empty_like(r_par.obs)
        rew = np.empty((b, 3))
        mt = np.zeros((b, kernel.NUM_METRICS))
        tg = np.empty((b, 3), dtype=np.int64)
        kernel.step_serial(st.node_xy, st.energy, st.alive, st.rate, st.rate_mean, st.uav_pos,
                           st.battery, st.dock_slots, st.seen_energy, st.seen_step, st.t,
                           st.key, st.node_goal, st.node_speed, a, cores[1]._depots,
                           cores[1]._uav_params, cores[1]._params, cores[1]._flags, obs, rew, mt,
                           tg, 1)
        np.testing.assert_array_equal(obs, r_par.obs)
        np.testing.assert_array_equal(rew, r_par.rewards)
        np.testing.assert_array_equal(s.energy, st.energy)


def test_backend_resolution() -> None:
    assert resolve_backend("numpy") == "numpy"
    assert resolve_backend("auto") == ("numba" if kernel.AVAILABLE else "numpy")
    with pytest.raises(ValueError, match="backend"):
        resolve_backend("cuda")


def test_kernel_head_matches_the_observation_layout() -> None:
    from mcec.sim.observation import head_dim

    paper = load_env_config("paper")
    depot = load_env_config("paper", {"depots.positions_m": [[500.0, 500.0]]})
    assert (head_dim(paper), head_dim(depot)) == (kernel.HEAD_BASE, kernel.HEAD_DEPOT)


def test_kernel_metric_columns_follow_slot_metrics() -> None:
    from mcec.sim.core import SLOT_METRICS

    assert SLOT_METRICS.index("needy_distance_m") == kernel.M_NEEDY
    assert SLOT_METRICS.index("safety_interventions") == kernel.M_SAFETY
    assert len(SLOT_METRICS) == kernel.NUM_METRICS
