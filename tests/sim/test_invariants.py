"""Invariants of the batched core under random and adversarial actions (property-based).

Hypothesis draws a small configuration and an action policy; the policy runs for a short episode
in a batch of environments and every slot is checked. Rows whose episode just ended (and were
auto-reset) are excluded from the checks that compare a slot with the previous one.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

STEPS = 25
B = 3

POLICIES = ("random", "wild", "ones", "zeros", "seek", "swarm", "corner")


@st.composite
def configs(draw: Any) -> dict[str, Any]:
    area = draw(st.sampled_from([60.0, 200.0, 1000.0]))
    cap = 800.0
    e_lo = draw(st.sampled_from([0.5, 100.0, 780.0]))
    ov: dict[str, Any] = {
        "scenario.area_size_m": area,
        "scenario.num_nodes": draw(st.integers(1, 8)),
        "scenario.num_uavs": draw(st.integers(1, 4)),
        "scenario.episode_steps": draw(st.sampled_from([10, STEPS + 5])),
        "scenario.layout": draw(st.sampled_from(["fixed", "random"])),
        "scenario.slot_s": draw(st.sampled_from([1.0, 6.4, 30.0])),
        "nodes.initial_energy_min_j": e_lo,
        "nodes.initial_energy_max_j": draw(st.sampled_from([e_lo, cap])),
        "nodes.consumption_process": draw(st.sampled_from(["ou", "constant", "iid"])),
        "nodes.consumption_std_w": draw(st.sampled_from([0.0, 0.02, 1.0])),
        "nodes.revive_on_charge": draw(st.booleans()),
        "uav.altitude_mode": draw(st.sampled_from(["fixed", "free"])),
        "uav.battery_j": draw(st.sampled_from([1.08e6, 5e3])),
        "depots.mode": draw(st.sampled_from(["recharge", "swap"])),
        "uav.start_spacing_m": (spacing := draw(st.sampled_from([0.0, 20.0]))),
        # stacked starts (spacing 0) only without a safety distance: the config rejects a start
        # in collision
        "uav.safe_distance_m": 0.0 if spacing == 0.0 else 10.0,
        "reward.avg_mode": draw(st.sampled_from(["level", "delta"])),
        "charging.radius_m": draw(st.sampled_from([10.0, 50.0])),
        "reward.death_mode": draw(st.sampled_from(["event", "per_slot"])),
        "observation.sensing_radius_m": draw(st.sampled_from([0.0, 10.0, 80.0])),
        "observation.global_nodes": draw(st.booleans()),
        "observation.share_memory": draw(st.booleans()),
        "observation.see_teammates": draw(st.booleans()),
        "observation.node_frame": draw(st.sampled_from(["relative", "absolute"])),
    }
    return ov


def policy_actions(name: str, env: Any, rng: np.random.Generator) -> np.ndarray:
    """(B, M, 3) actions of a named policy, some deliberately outside [-1, 1]."""
    s, cfg = env.core.state, env.cfg
    b, m = env.num_envs, env.num_agents
    if name == "random":
        return rng.uniform(-1.0, 1.0, (b, m, 3))
    if name == "wild":
        return rng.choice([-1e12, -3.0, -1.0, 0.0, 1.0, 3.0, 1e12], size=(b, m, 3))
    if name == "ones":
        return np.ones((b, m, 3))
    if name == "zeros":
        return np.zeros((b, m, 3))
    reach = cfg.uav.max_speed_mps * cfg.scenario.slot_s
    if name == "seek":  # fly to the nearest node and hover over it: exercises charging and the cap
        d = s.node_xy[:, None, :, :] - s.uav_pos[:, :, None, :2]  # (B, M, N, 2)
        j = np.argmin((d * d).sum(axis=3), axis=2)
        off = np.take_along_axis(d, j[:, :, None, None], axis=2)[:, :, 0, :]
        out = np.zeros((b, m, 3))
        out[..., :2] = off / reach
        return out
    if name == "swarm":  # everyone to the same point: collisions and contested nodes
        target = s.node_xy[:, :1, :]  # node 0
        out = np.zeros((b, m, 3))
        out[..., :2] = (target - s.uav_pos[..., :2]) / reach
        out[..., 2] = rng.uniform(-1.0, 1.0, (b, m))
        return out
    # corner: push into the area's edge
    return np.tile([[-1.0, -1.0, -1.0]], (b, m, 1)) * 5.0


@pytest.mark.filterwarnings("ignore:charging.radius_m")  # small areas on purpose
@settings(
    max_examples=30, deadline=None,
    # make_vec is a factory with no per-example state
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture],
)
@given(ov=configs(), policy=st.sampled_from(POLICIES), seed=st.integers(0, 2**31 - 1))
def test_invariants(make_vec: Any, ov: dict[str, Any], policy: str, seed: int) -> None:
    env = make_vec(B, ov)
    cfg = env.cfg
    rng = np.random.default_rng(seed)
    obs, info = env.reset(seed=seed)
    cap = cfg.nodes.capacitor_j
    vmax = cfg.uav.max_speed_mps
    dt = cfg.scenario.slot_s
    revive = cfg.nodes.revive_on_charge

    def check_obs(o: np.ndarray, state: np.ndarray) -> None:
        assert o.shape == (B, env.num_agents, env.obs_dim)
        assert o.dtype == np.float32
        assert np.isfinite(o).all()
        for bb in range(B):
            for j in range(env.num_agents):
                assert env.single_observation_space.contains(o[bb, j])
            assert env.state_space.contains(state[bb])

    check_obs(obs, info["state"])
    s = env.core.state
    for _ in range(STEPS):
        pos, battery = s.uav_pos.copy(), s.battery.copy()
        dead = (~s.alive).sum(axis=1)
        acts = policy_actions(policy, env, rng)
        obs, rew, term, trunc, info = env.step(acts)
        s = env.core.state
        cont = ~info["episode_done"]

        assert np.isfinite(rew).all()
        assert not (term & trunc).any()
        assert (s.energy >= 0.0).all() and (s.energy <= cap).all()
        np.testing.assert_array_equal(s.alive, s.energy > 0.0)
        assert (s.rate >= cfg.nodes.consumption_min_w).all()
        assert (s.rate <= cfg.nodes.consumption_max_w).all()
        assert (s.uav_pos[..., :2] >= 0.0).all()
        assert (s.uav_pos[..., :2] <= cfg.scenario.area_size_m).all()
        speed = np.linalg.norm(s.uav_pos - pos, axis=2) / dt
        assert (speed[cont] <= vmax * (1.0 + 1e-12)).all()
        gained = (s.battery - battery)[cont]  # only depots add energy, no more than they give
        assert (gained <= info["depot_energy_j"][cont, None] + 1e-6).all()
        assert (s.battery <= cfg.uav.battery_j).all()
        assert (s.battery >= 0.0).all()
        if not revive:
            assert ((~s.alive).sum(axis=1)[cont] >= dead[cont]).all()
        # a node is charged by at most one UAV
        tgt = info["charging_target"]
        for bb in range(B):
            hit = tgt[bb][tgt[bb] >= 0]
            assert len(hit) == len(set(hit.tolist()))
        assert (info["energy_delivered_j"] >= -1e-9).all()
        assert (info["energy_delivered_j"] <= info["energy_transmitted_j"] + 1e-9).all()
        check_obs(obs, info["state"])
        check_obs(info["final_observation"], info["final_state"])
