"""Every built-in controller on the paper preset: runs cleanly, and the heuristics beat idle."""

from __future__ import annotations

import numpy as np
import pytest

import mcec
from mcec.config import load_env_config
from mcec.evaluation import evaluate
from mcec.policies import Policy, make_policy, registered
from mcec.policies.heuristics import BASELINES, FLOORS

SEEDS = [11, 12]  # training-range seeds: tests never touch the evaluation seeds


def test_every_baseline_is_registered_and_declares_its_information() -> None:
    assert set(BASELINES) <= set(registered())
    for name in BASELINES:
        pol = make_policy(name)
        assert isinstance(pol, Policy)
        assert pol.information == ("local" if name in FLOORS else "global")


@pytest.mark.parametrize("name", BASELINES)
def test_actions_are_valid_on_the_paper_preset(name: str) -> None:
    env = mcec.make_vec_env(3, "paper")
    obs, _ = env.reset(seed=[*SEEDS, 13])
    pol = make_policy(name)
    pol.reset(env, np.ones(3, dtype=bool))
    for _ in range(50):
        a = pol.act(obs, env)
        assert a.shape == (3, 3, 3) and np.isfinite(a).all()
        assert (np.abs(a) <= 1.0).all()
        if name not in FLOORS:  # steering never asks for more than V_max
            assert (np.linalg.norm(a, axis=2) <= 1.0 + 1e-12).all()
        obs, *_ = env.step(a)


@pytest.fixture(scope="module")
def survival() -> dict[str, float]:
    cfg = load_env_config("paper")
    return {n: float(evaluate(make_policy(n), cfg, SEEDS).episodes["survival_rate"].mean())
            for n in BASELINES}


@pytest.mark.parametrize("name", [n for n in BASELINES if n not in FLOORS])
def test_heuristic_beats_idle_on_survival(name: str, survival: dict[str, float]) -> None:
    assert survival[name] > survival["idle"] + 0.2


def test_random_floor_does_not_depend_on_the_batch() -> None:
    from mcec.evaluation import eval_seeds

    cfg = load_env_config("paper", {"scenario.episode_steps": 30})
    seeds = eval_seeds(2)
    alone = evaluate(make_policy("random"), cfg, seeds[:1], episodes=1).episodes
    both = evaluate(make_policy("random"), cfg, seeds[::-1], episodes=1).episodes
    row = both[both["seed"] == seeds[0]].iloc[0]
    assert row["uav_energy_spent_j"] == alone.iloc[0]["uav_energy_spent_j"]
