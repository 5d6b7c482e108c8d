"""Job actions (mcec.envs.target.JobBook): a UAV keeps its choice until the job is done, decides
only when free, and the vec env, the TorchRL env and the evaluated policy agree on it."""

from __future__ import annotations

import dataclasses

import numpy as np
import torch
from torchrl.envs.utils import check_env_specs, step_mdp

from mcec.config import load_env_config
from mcec.envs.target import JOB_MAX_SLOTS, JobBook, TargetVecEnv, num_choices
from mcec.envs.torchrl import make_torchrl_env

PAPER = load_env_config("paper", {"scenario.episode_steps": 30})
DEPOT = load_env_config("endurance", {"scenario.episode_steps": 30})
N, K = PAPER.scenario.num_nodes, num_choices(PAPER)
STAY = K - 1


def fresh(cfg=PAPER, b: int = 1):  # type: ignore[no-untyped-def]
    env = TargetVecEnv(cfg, b, jobs=True)
    _, info = env.reset(seed=0)
    return env, info


def test_a_busy_uav_may_choose_only_its_job_and_keeps_it() -> None:
    env, info = fresh()
    assert info["action_mask"][..., :N].all()  # all free at the start
    _, _, _, _, info = env.step(np.array([[3, 8, STAY]]))
    mask = info["action_mask"][0]
    for j, job in ((0, 3), (1, 8)):
        assert mask[j].sum() == 1 and mask[j, job]  # busy: its job only
    assert mask[2].sum() > 1 and mask[2, STAY]  # stay lasts one slot: free again
    assert not mask[2, 3] and not mask[2, 8]  # nodes teammates hold are closed to it
    _, _, _, _, info = env.step(np.array([[0, 0, 0]]))  # the busy UAVs' choices are ignored
    np.testing.assert_array_equal(env.book.job[0, :2], [3, 8])


def test_a_node_job_ends_when_the_node_is_full_or_dead() -> None:
    book = JobBook(PAPER, 1)
    env, _ = fresh()
    s = env.core.controller_state()
    book.assign(np.array([[5, 6, 7]]))
    cap = PAPER.nodes.capacitor_j
    energy = s.energy.copy()
    energy[0, 5] = cap  # full at the release level (1.0 E_cap)
    energy[0, 6] = cap * 0.999  # not yet
    alive = s.alive.copy()
    alive[0, 7] = False
    book.release(dataclasses.replace(s, energy=energy, alive=alive))
    np.testing.assert_array_equal(book.job[0], [-1, 6, -1])


def test_a_lower_level_ends_a_node_job_earlier() -> None:
    env, _ = fresh()
    s = env.core.controller_state()
    energy = s.energy.copy()
    energy[0, [5, 6]] = [0.8, 0.79] * np.array(PAPER.nodes.capacitor_j)
    book = JobBook(PAPER, 1, level=0.8)
    book.assign(np.array([[5, 6, STAY]]))
    book.release(dataclasses.replace(s, energy=energy))
    np.testing.assert_array_equal(book.job[0], [-1, 6, -1])


def test_a_depot_job_ends_with_a_full_battery_and_any_job_after_max_slots() -> None:
    n = DEPOT.scenario.num_nodes
    book = JobBook(DEPOT, 1)
    env, _ = fresh(DEPOT)
    s = env.core.controller_state()
    book.assign(np.array([[n, n, 2][: DEPOT.scenario.num_uavs]]))
    battery = s.battery.copy()
    battery[0, 0] = DEPOT.uav.battery_j
    battery[0, 1] = DEPOT.uav.battery_j * 0.5
    book.release(dataclasses.replace(s, battery=battery))
    assert book.job[0, 0] == -1 and book.job[0, 1] == n
    book.age[0, 1] = JOB_MAX_SLOTS
    book.release(dataclasses.replace(s, battery=battery))
    assert book.job[0, 1] == -1


def test_one_node_picked_by_two_free_uavs_goes_to_the_lower_index() -> None:
    book = JobBook(PAPER, 2)
    held = book.assign(np.array([[4, 4, 4], [1, 2, 1]]))
    np.testing.assert_array_equal(held, [[4, STAY, STAY], [1, 2, STAY]])
    np.testing.assert_array_equal(book.age, np.ones((2, 3)))


def test_autoreset_frees_every_uav() -> None:
    env = TargetVecEnv(load_env_config("paper", {"scenario.episode_steps": 3}), 2, jobs=True)
    env.reset(seed=1)
    for _ in range(3):
        _, _, _, trunc, info = env.step(np.array([[10, 11, 12], [13, 14, 15]]))
    assert trunc.all() and (env.book.job == -1).all()
    assert info["action_mask"][..., :N].all()


def test_torchrl_job_env_matches_the_vec_env() -> None:
    env = make_torchrl_env(2, PAPER, actions="job")
    check_env_specs(env, seed=2)
    vec = TargetVecEnv(PAPER, 2, jobs=True)
    env.set_seed(4)
    td = env.reset()
    _, info = vec.reset(seed=4)
    rng = np.random.default_rng(0)
    decided = 0
    for _ in range(25):
        mask = td["agents", "action_mask"].numpy()
        np.testing.assert_array_equal(mask, info["action_mask"])
        choice = np.array([[rng.choice(np.flatnonzero(mask[b, j])) for j in range(3)]
                           for b in range(2)])
        decided += int((mask.sum(-1) > 1).sum())
        td.set(("agents", "action"), torch.as_tensor(choice))
        td = env.step(td)
        _, r, _, _, info = vec.step(choice)
        np.testing.assert_allclose(td["next", "agents", "reward"].numpy()[..., 0], r, rtol=1e-6)
        td = step_mdp(td)
    assert 0 < decided < 25 * 6  # UAVs decide only when free


def test_the_policy_keeps_the_jobs_the_env_keeps() -> None:
    """TargetPolicy(jobs=True) in a plain vec env flies what TargetVecEnv(jobs=True) flies for
    the same argmax choices."""
    from mcec.algos.policy import TargetPolicy
    from mcec.envs.vector import BSSNVecEnv

    torch.manual_seed(0)
    logits = torch.nn.Linear(PAPER_OBS, K)
    pol = TargetPolicy(logits, "t", PAPER_OBS, 3, PAPER, jobs=True)
    plain, jobs = BSSNVecEnv(PAPER, 2), TargetVecEnv(PAPER, 2, jobs=True)
    obs, _ = plain.reset(seed=5)
    obs2, info = jobs.reset(seed=5)
    pol.reset(plain, np.ones(2, dtype=bool))
    for _ in range(20):
        a = pol.act(obs, plain)
        with torch.no_grad():
            lg = logits(torch.as_tensor(obs2))
        choice = torch.where(torch.as_tensor(info["action_mask"]), lg, -torch.inf).argmax(-1)
        obs, *_ = plain.step(a)
        obs2, _, _, _, info = jobs.step(choice.numpy())
        np.testing.assert_allclose(obs, obs2, rtol=1e-6)


PAPER_OBS = TargetVecEnv(PAPER, 1).single_observation_space.shape[0]


def test_delivery_credit_pays_the_charging_uav_by_the_nodes_need() -> None:
    from mcec.envs.torchrl import delivery_credit

    cap = PAPER.nodes.capacitor_j
    before = np.full((2, N), cap)
    before[0, 3], before[0, 7] = 0.25 * cap, 0.5 * cap
    targets = np.array([[3, 7, -1], [-1, -1, -1]])
    credit = delivery_credit(before, targets, np.array([160.0, 0.0]), PAPER)
    share = 160.0 / cap / 2  # two UAVs charged in env 0
    np.testing.assert_allclose(credit, [[share * 1.5, share * 1.0, 0.0], [0.0, 0.0, 0.0]],
                               rtol=1e-12)


def test_the_delivery_reward_adds_to_eq14_and_leaves_the_reported_reward() -> None:
    plain = make_torchrl_env(1, PAPER, actions="job")
    paid = make_torchrl_env(1, PAPER, actions="job")
    paid.delivery_weight = 10.0
    for env in (plain, paid):
        env.set_seed(3)
    tds = [plain.reset(), paid.reset()]
    extra = 0.0
    for _ in range(PAPER.scenario.episode_steps):
        for i, env in enumerate((plain, paid)):
            tds[i].set(("agents", "action"), torch.tensor([[3, 8, 20]]))
            tds[i] = env.step(tds[i])
        r0, r1 = (td["next", "agents", "reward"] for td in tds)
        extra += float((r1 - r0).sum())
        assert (r1 >= r0 - 1e-6).all()
        last = tds
        tds = [step_mdp(td) for td in tds]
    assert extra > 0  # the UAVs charged and were paid for it
    assert bool(last[0]["next", "done"].all())
    torch.testing.assert_close(last[0]["next", "episode"], last[1]["next", "episode"])
    with_tag = {"algo": "mappo", "action_mode": "job", "ppo": {"delivery_reward": 10.0}}
    from mcec.experiments.names import departures

    assert departures(with_tag) == ["job actions", "delivery reward"]


def test_a_sampling_policy_spreads_its_choices_and_repeats_after_a_reset() -> None:
    from mcec.algos.policy import TargetPolicy

    class Uniform(torch.nn.Module):
        def forward(self, x: torch.Tensor) -> torch.Tensor:
            return torch.zeros(*x.shape[:-1], K)

    env = TargetVecEnv(PAPER, 4)
    obs, _ = env.reset(seed=2)
    draws = []
    for _ in range(2):
        pol = TargetPolicy(Uniform(), "s", PAPER_OBS, 3, PAPER, jobs=True, sample_seed=7)
        pol.reset(env, np.ones(4, dtype=bool))
        pol.act(obs, env)
        draws.append(pol.book.job.copy())
    np.testing.assert_array_equal(draws[0], draws[1])  # seeded: the same draws
    assert len(np.unique(draws[0])) > 6  # spread over the nodes, unlike the mode
    argmax = TargetPolicy(Uniform(), "m", PAPER_OBS, 3, PAPER, jobs=True)
    argmax.reset(env, np.ones(4, dtype=bool))
    argmax.act(obs, env)
    assert len(np.unique(argmax.book.job)) <= 3  # ties: every env picks the same first nodes
