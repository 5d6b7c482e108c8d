"""n-step transitions (mcec.algos.nstep), by hand and against a run's one-step buffer."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from algos_helpers import tiny_cfg

from mcec.algos import Trainer, bssn_factory
from mcec.algos.nstep import NStepAccumulator, Step
from mcec.config import EnvConfig


def _step(t: int, rewards: list[float], term: list[bool], done: list[bool]) -> Step:
    b = len(rewards)
    obs = np.full((b, 1, 1), t, dtype=np.float32)
    return Step(obs, obs.astype(np.float64), np.array(rewards)[:, None], obs + 1,
                np.array(term), done=np.array(done))


def test_three_step_returns_by_hand() -> None:
    """gamma 0.5, two envs. Env 0 runs 4 steps and is truncated; env 1 terminates after step 1,
    then restarts at step 2 and is truncated with env 0."""
    acc = NStepAccumulator(3, 0.5, 2)
    steps = [_step(0, [1, 10], [False, False], [False, False]),
             _step(1, [2, 20], [False, True], [False, True]),
             _step(2, [4, 40], [False, False], [False, False]),
             _step(3, [8, 80], [False, False], [True, True])]
    got = []
    for s in steps:
        for tr in acc.push(s):
            for k in range(len(tr.discount)):
                got.append((int(tr.obs[k, 0, 0]), float(tr.rewards[k, 0]),
                            int(tr.next_obs[k, 0, 0]), bool(tr.terminated[k]),
                            float(tr.discount[k])))
    assert acc.pending == 0
    # (obs at the start, R, next obs at the end, terminated, gamma^h); obs_t = t here
    want = [
        (0, 10 + 0.5 * 20, 2, True, 0.25),             # env 1: terminated at step 1
        (1, 20.0, 2, True, 0.5),
        (0, 1 + 0.5 * 2 + 0.25 * 4, 3, False, 0.125),  # env 0: full horizons
        (1, 2 + 0.5 * 4 + 0.25 * 8, 4, False, 0.125),
        (2, 4 + 0.5 * 8, 4, False, 0.25),              # env 0: truncated at step 3
        (3, 8.0, 4, False, 0.5),
        (2, 40 + 0.5 * 80, 4, False, 0.25),            # env 1's second episode, steps 2-3
        (3, 80.0, 4, False, 0.5),
    ]
    assert sorted(got) == sorted(want)


def test_flush_cuts_what_is_pending() -> None:
    acc = NStepAccumulator(4, 0.5, 1)
    assert acc.push(_step(0, [1.0], [False], [False])) == []
    assert acc.push(_step(1, [2.0], [False], [False])) == []
    assert acc.pending == 2
    out = acc.flush()
    assert [(float(t.rewards[0, 0]), float(t.discount[0])) for t in out] == [(2.0, 0.25),
                                                                             (2.0, 0.5)]
    assert acc.pending == 0 and acc.flush() == []


def test_one_step_is_the_plain_transition() -> None:
    acc = NStepAccumulator(1, 0.9, 1)
    (tr,) = acc.push(_step(5, [3.0], [False], [False]))
    assert (tr.obs[0, 0, 0], tr.rewards[0, 0], tr.next_obs[0, 0, 0], tr.discount[0]) == (
        5, 3.0, 6, pytest.approx(0.9))


def _warm_buffer(tmp_path: Path, env_cfg: EnvConfig, n: int) -> dict[str, np.ndarray]:
    """A run that only explores (uniform actions, no update), so n changes nothing but the
    buffer."""
    cfg = tiny_cfg(episodes=4, warmup_steps=10_000, batch_size=256, buffer_size=10_000,
                   n_step=n, gamma=0.9,
                   eval_interval=0, checkpoint_interval=0)
    tr = Trainer(cfg, bssn_factory(env_cfg), tmp_path / f"n{n}", env_cfg)
    tr.train()
    b, size = tr.buffer, len(tr.buffer)
    out = {k: getattr(b, k)[:size].numpy() for k in ("obs", "actions", "rewards", "next_obs",
                                                      "terminated")}
    if b.discount is not None:
        out["discount"] = b.discount[:size].numpy()
    return out


@pytest.mark.filterwarnings("ignore:no update ran")  # warm-up only: the buffer is the point
def test_a_run_stores_the_n_step_sums_of_its_one_step_transitions(
        tmp_path: Path, env_cfg: EnvConfig) -> None:
    one, three = _warm_buffer(tmp_path, env_cfg, 1), _warm_buffer(tmp_path, env_cfg, 3)
    b, t_ep = 2, env_cfg.scenario.episode_steps  # tiny_cfg's envs, 20-slot episodes
    assert len(three["rewards"]) == len(one["rewards"]) == 4 * t_ep  # a transition per start
    # one-step rows in step order, b envs per step; episodes end together at t_ep (truncation).
    # A transition is found by its action (uniform random here, unique; observations are not)
    r = one["rewards"].reshape(-1, t_ep, b, *one["rewards"].shape[1:])  # (round, t, env, M)
    want = {}
    for k in range(r.shape[0]):
        for t in range(t_ep):
            h = min(3, t_ep - t)
            ret = sum(0.9**i * r[k, t + i].astype(np.float64) for i in range(h))
            for e in range(b):
                row = (k * t_ep + t) * b + e
                last = (k * t_ep + t + h - 1) * b + e
                want[one["actions"][row].tobytes()] = (ret[e], one["next_obs"][last], 0.9**h)
    assert not three["terminated"].any()
    for i in range(len(three["rewards"])):
        ret, nxt, disc = want[three["actions"][i].tobytes()]
        np.testing.assert_allclose(three["rewards"][i], ret, rtol=1e-5, atol=1e-5)
        np.testing.assert_array_equal(three["next_obs"][i], nxt)
        assert three["discount"][i] == pytest.approx(disc, rel=1e-6)
    assert np.isclose(three["discount"], 0.9**3).mean() == pytest.approx((t_ep - 2) / t_ep)
