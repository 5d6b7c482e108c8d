"""mcec.make_vec_env: batch parity, determinism, autoreset, masks, action checks."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

import mcec
from mcec.sim.core import EPISODE_METRICS, SLOT_METRICS
from mcec.sim.observation import observation_layout

SHORT = {"scenario.episode_steps": 30, "scenario.layout": "random"}
# Two nodes with little energy: episodes terminate (all dead) at different slots, or truncate.
DYING = {
    "scenario.episode_steps": 25,
    "scenario.num_nodes": 2,
    "nodes.initial_energy_min_j": 1.0,
    "nodes.initial_energy_max_j": 60.0,
    "nodes.consumption_process": "iid",
}


def seek(obs: np.ndarray, env: Any) -> np.ndarray:
    """Fly to the nearest node and hover over it, read from the observation (relative frame)."""
    side = env.cfg.scenario.area_size_m
    reach = env.cfg.uav.max_speed_mps * env.cfg.scenario.slot_s
    lay = observation_layout(env.cfg)
    dx = obs[..., lay["node_x"]].astype(np.float64) * side
    dy = obs[..., lay["node_y"]].astype(np.float64) * side
    j = np.argmin(dx * dx + dy * dy, axis=-1)[..., None]
    out = np.zeros((*obs.shape[:-1], 3))
    out[..., 0] = np.take_along_axis(dx, j, axis=-1)[..., 0] / reach
    out[..., 1] = np.take_along_axis(dy, j, axis=-1)[..., 0] / reach
    return out


def assert_infos_row_equal(batch: dict[str, Any], b: int, single: dict[str, Any]) -> None:
    assert set(batch) - {"episode"} == set(single) - {"episode"}
    for key, value in single.items():
        if key == "episode":
            continue
        np.testing.assert_array_equal(batch[key][b], value[0], err_msg=key)
    if single["episode_done"][0]:
        for key in EPISODE_METRICS:
            np.testing.assert_array_equal(batch["episode"][key][b], single["episode"][key][0],
                                          err_msg=f"episode.{key}")


# ----------------------------------------------------------------------------- parity
@pytest.mark.parametrize("overrides", [SHORT, DYING], ids=["short", "dying"])
def test_batch_equals_each_environment_alone(make_vec: Any, overrides: dict[str, Any]) -> None:
    seeds = [3, 14, 15, 92]
    batch = make_vec(4, overrides)
    singles = [make_vec(1, overrides) for _ in seeds]
    obs, info = batch.reset(seed=seeds)
    for b, (env, s) in enumerate(zip(singles, seeds, strict=True)):
        o, i = env.reset(seed=s)
        np.testing.assert_array_equal(obs[b], o[0])
        np.testing.assert_array_equal(info["state"][b], i["state"][0])
    rng = np.random.default_rng(0)
    ended = np.zeros(4, dtype=int)
    terminated = 0
    for _ in range(80):
        noise = rng.uniform(-0.3, 0.3, (4, batch.num_agents, 3))
        actions = seek(obs, batch) + noise
        obs, rew, term, trunc, info = batch.step(actions)
        for b, env in enumerate(singles):
            o, r, te, tr, i = env.step(actions[b : b + 1])
            np.testing.assert_array_equal(obs[b], o[0])
            np.testing.assert_array_equal(rew[b], r[0])
            assert (term[b], trunc[b]) == (te[0], tr[0])
            assert_infos_row_equal(info, b, i)
        ended += info["episode_done"]
        terminated += int(term.sum())
    assert (ended >= 2).all()  # the episodes went through autoreset
    if overrides is DYING:
        assert terminated > 0
    assert info["charging_uavs"].dtype.kind in "iu"


def test_int_seed_gives_consecutive_seeds(make_vec: Any) -> None:
    a = make_vec(3)
    b = make_vec(3)
    oa, _ = a.reset(seed=5)
    ob, _ = b.reset(seed=[5, 6, 7])
    np.testing.assert_array_equal(oa, ob)
    c = make_vec(1)
    oc, _ = c.reset(seed=7)
    np.testing.assert_array_equal(oa[2], oc[0])


def test_bad_seeds_are_rejected(make_vec: Any) -> None:
    env = make_vec(2)
    with pytest.raises(ValueError, match="2 seeds"):
        env.reset(seed=[1, 2, 3])
    with pytest.raises(ValueError, match="non-negative"):
        env.reset(seed=-1)


# ----------------------------------------------------------------------------- determinism
def run_episode(env: Any, seed: Any, steps: int) -> list[Any]:
    obs, info = env.reset(seed=seed)
    out: list[Any] = [obs, info["state"]]
    rng = np.random.default_rng(1)
    for _ in range(steps):
        actions = seek(obs, env) + rng.uniform(-0.5, 0.5, (env.num_envs, env.num_agents, 3))
        obs, rew, term, trunc, info = env.step(actions)
        out += [obs, rew, term, trunc]
        out += [info[k] for k in sorted(info) if k != "episode"]
        if "episode" in info:
            out += [info["episode"][k] for k in EPISODE_METRICS]
    return out


def test_same_seed_same_episode(make_vec: Any) -> None:
    # A full 500-slot episode of the paper preset, three environments at once.
    a = run_episode(make_vec(3), [0, 1, 2], 500)
    b = run_episode(make_vec(3), [0, 1, 2], 500)
    assert len(a) == len(b)
    for x, y in zip(a, b, strict=True):
        np.testing.assert_array_equal(x, y)
    c = run_episode(make_vec(3), [7, 8, 9], 20)
    assert any(not np.array_equal(x, y) for x, y in zip(a[: len(c)], c, strict=True))


# With the fixed layout the first observation need not depend on the seed (no node may be within
# sensing range of the start); the global state holds the drawn energies.
def test_reset_without_seed_continues_the_generator(make_vec: Any) -> None:
    a, b = make_vec(2), make_vec(2)
    first = a.reset(seed=4)[1]["state"]
    second = a.reset()[1]["state"]
    assert not np.array_equal(first, second)
    b.reset(seed=4)
    again = b.reset()[1]["state"]
    np.testing.assert_array_equal(second, again)


def test_unseeded_reset_uses_fresh_entropy(make_vec: Any) -> None:
    a = make_vec(1).reset()[1]["state"]
    b = make_vec(1).reset()[1]["state"]
    assert not np.array_equal(a, b)


# ----------------------------------------------------------------------------- autoreset
def test_truncation_and_same_step_autoreset(make_vec: Any) -> None:
    env = make_vec(2, {"scenario.episode_steps": 5})
    env.reset(seed=10)
    rewards, avg_e = [], []
    for k in range(1, 6):
        obs, rew, term, trunc, info = env.step(np.zeros((2, 3, 3)))
        rewards.append(rew.mean(axis=1))
        avg_e.append(info["avg_residual_energy_j"])
        if k < 5:
            assert not trunc.any() and not term.any()
            assert not info["episode_done"].any()
            assert "episode" not in info
            np.testing.assert_array_equal(info["final_observation"], obs)
    # The 5-slot limit is a truncation, not a termination.
    np.testing.assert_array_equal(trunc, [True, True])
    np.testing.assert_array_equal(term, [False, False])
    np.testing.assert_array_equal(info["episode_done"], [True, True])
    ep = info["episode"]
    assert set(ep) == set(EPISODE_METRICS)
    np.testing.assert_array_equal(ep["length"], [5.0, 5.0])
    np.testing.assert_allclose(ep["episode_reward"], np.sum(rewards, axis=0), rtol=1e-12)
    np.testing.assert_allclose(ep["avg_residual_energy_j"], np.mean(avg_e, axis=0), rtol=1e-12)
    np.testing.assert_allclose(ep["final_avg_residual_energy_j"], avg_e[-1], rtol=1e-12)
    # final_* hold the last slot of the ended episode: t/T = 1 and a used battery ...
    np.testing.assert_array_equal(info["final_state"][:, -1], [1.0, 1.0])
    assert (info["final_observation"][:, :, 3] < 1.0).all()
    # ... while the returned ones are already the first of the next episode.
    np.testing.assert_array_equal(info["state"][:, -1], [0.0, 0.0])
    np.testing.assert_array_equal(obs[:, :, 3], 1.0)
    np.testing.assert_array_equal(env.core.state.t, [0, 0])
    np.testing.assert_array_equal(obs, env.core.observations())
    np.testing.assert_array_equal(info["state"], env.state())
    # and that next episode is the generator's next one, as a manual reset would draw it.
    ref = make_vec(2, {"scenario.episode_steps": 5})
    ref.reset(seed=10)
    nxt, _ = ref.reset()
    np.testing.assert_array_equal(obs, nxt)


def test_autoreset_only_touches_the_ended_environments(make_vec: Any) -> None:
    # Idle UAVs and nodes of 1-12 J: most episodes terminate, at different slots, some truncate.
    env = make_vec(8, {**DYING, "nodes.initial_energy_max_j": 12.0})
    obs, _ = env.reset(seed=0)
    seen_split = seen_term = False
    for _ in range(40):
        t_before = env.core.state.t.copy()
        obs, _, term, trunc, info = env.step(np.zeros((8, 3, 3)))
        done = info["episode_done"]
        np.testing.assert_array_equal(done, term | trunc)
        live = ~done
        np.testing.assert_array_equal(obs[live], info["final_observation"][live])
        np.testing.assert_array_equal(info["state"][live], info["final_state"][live])
        np.testing.assert_array_equal(env.core.state.t[live], t_before[live] + 1)
        np.testing.assert_array_equal(env.core.state.t[done], 0)
        if done.any() and live.any():
            seen_split = True
            assert not np.array_equal(obs[done], info["final_observation"][done])
            # terminated rows: every node dead at the end
            for b in np.flatnonzero(term):
                seen_term = True
                assert info["dead_nodes"][b] == 2
                assert info["episode"]["dead_nodes"][b] == 2
    assert seen_split and seen_term


def test_termination_is_not_truncation(make_vec: Any) -> None:
    env = make_vec(1, {"scenario.num_nodes": 1, "nodes.initial_energy_min_j": 1.0,
                       "nodes.initial_energy_max_j": 1.0})
    env.reset(seed=0)
    slots = 0
    while slots < 4:  # 1 J at 0.05-0.15 J/s over 6.4 s slots: dead in 2 to 4 slots
        _, rew, term, trunc, info = env.step(np.zeros((1, 3, 3)))
        slots += 1
        if term[0]:
            break
    assert term[0] and not trunc[0]
    assert 2 <= slots <= 4
    assert info["episode"]["length"][0] == slots
    assert rew[0, 0] == pytest.approx(-5.0)


# ----------------------------------------------------------------------------- masks
def snapshot(env: Any) -> dict[str, np.ndarray]:
    return {k: np.array(v) for k, v in env.core.state.__dict__.items()}


def test_masked_reset_leaves_the_others_untouched(make_vec: Any) -> None:
    env = make_vec(3)
    env.reset(seed=[0, 1, 2])
    for _ in range(4):
        env.step(np.full((3, 3, 3), 0.5))
    before = snapshot(env)
    obs_before = env.core.observations()
    obs, info = env.reset(mask=np.array([False, True, False]))
    after = snapshot(env)
    for key, value in before.items():
        np.testing.assert_array_equal(after[key][[0, 2]], value[[0, 2]], err_msg=key)
    np.testing.assert_array_equal(obs[[0, 2]], obs_before[[0, 2]])
    assert after["t"].tolist() == [4, 0, 4]
    np.testing.assert_array_equal(info["state"], env.state())
    # the next step continues the untouched episodes
    env.step(np.zeros((3, 3, 3)))
    assert env.core.state.t.tolist() == [5, 1, 5]


def test_masked_reset_with_seed_reseeds_only_the_masked(make_vec: Any) -> None:
    a = make_vec(3)
    a.reset(seed=[0, 1, 2])
    obs, _ = a.reset(seed=[10, 11, 12], mask=[False, True, False])
    fresh, _ = make_vec(1).reset(seed=11)
    np.testing.assert_array_equal(obs[1], fresh[0])
    # environment 0 kept its generator: its next episode is the same as without the masked reset
    b = make_vec(3)
    b.reset(seed=[0, 1, 2])
    oa, _ = a.reset(mask=[True, False, False])
    ob, _ = b.reset(mask=[True, False, False])
    np.testing.assert_array_equal(oa[0], ob[0])


def test_mask_of_the_wrong_shape_is_rejected(make_vec: Any) -> None:
    env = make_vec(3)
    env.reset(seed=0)
    with pytest.raises(ValueError, match=r"\(3,\)"):
        env.reset(mask=[True, False])


# ----------------------------------------------------------------------------- interface
def test_infos_carry_the_slot_metrics(make_vec: Any) -> None:
    env = make_vec(2)
    env.reset(seed=0)
    obs, rew, term, trunc, info = env.step(np.zeros((2, 3, 3)))
    for key in SLOT_METRICS:
        assert key in info, key
        assert np.shape(info[key]) == (2,), key
    assert info["charging_target"].shape == (2, 3)
    assert info["state"].shape == (2, env.state_dim)
    assert info["final_state"].shape == (2, env.state_dim)
    assert info["final_observation"].shape == obs.shape == (2, 3, env.obs_dim)
    assert info["episode_done"].dtype == np.bool_
    assert rew.shape == (2, 3) and term.shape == trunc.shape == (2,)
    assert env.single_observation_space.shape == (env.obs_dim,) == (4 + 4 * 40,)  # no depot
    assert env.single_action_space.shape == (3,)
    assert env.agents == ["uav_0", "uav_1", "uav_2"]


def test_step_before_reset_raises(make_vec: Any) -> None:
    with pytest.raises(RuntimeError, match="reset"):
        make_vec(1).step(np.zeros((1, 3, 3)))


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_non_finite_action_names_the_agent(make_vec: Any, bad: float) -> None:
    env = make_vec(2)
    env.reset(seed=0)
    a = np.zeros((2, 3, 3))
    a[1, 1, 2] = bad
    with pytest.raises(ValueError, match=r"uav_1\b.*env 1"):
        env.step(a)


@pytest.mark.parametrize("shape", [(2, 3, 2), (2, 2, 3), (3, 3), (1, 3, 3), (2, 3, 3, 1)])
def test_wrong_action_shape_is_rejected(make_vec: Any, shape: tuple[int, ...]) -> None:
    env = make_vec(2)
    env.reset(seed=0)
    with pytest.raises(ValueError, match=r"\(2, 3, 3\)"):
        env.step(np.zeros(shape))


def test_actions_may_be_nested_lists(make_vec: Any) -> None:
    a, b = make_vec(1), make_vec(1)
    a.reset(seed=0)
    b.reset(seed=0)
    oa = a.step([[[0.5, 0.0, 0.0], [0.0, 0.5, 0.0], [0.0, 0.0, 0.0]]])[0]
    ob = b.step(np.array([[[0.5, 0.0, 0.0], [0.0, 0.5, 0.0], [0.0, 0.0, 0.0]]]))[0]
    np.testing.assert_array_equal(oa, ob)


def test_make_vec_env_rejects_zero_envs() -> None:
    with pytest.raises(ValueError, match="num_envs"):
        mcec.make_vec_env(0)
