"""Trained policies behind mcec's Policy protocol, through the evaluation harness."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from algos_helpers import tiny_cfg

from mcec.algos import CheckpointError, Trainer, bssn_factory, load_policy
from mcec.config import EnvConfig, load_env_config
from mcec.envs.vector import BSSNVecEnv
from mcec.policies.base import Policy


@pytest.fixture
def run(tmp_path: Path, env_cfg: EnvConfig) -> Path:
    cfg = tiny_cfg(episodes=2, eval_interval=0)
    Trainer(cfg, bssn_factory(env_cfg), tmp_path / "run", env_cfg).train()
    return tmp_path / "run"


def test_load_policy_gives_a_deterministic_local_policy(run: Path, env_cfg: EnvConfig) -> None:
    pol = load_policy(run)
    assert isinstance(pol, Policy) and pol.information == "local"
    assert pol.env_config == env_cfg
    env = BSSNVecEnv(env_cfg, 3)
    obs, _ = env.reset(seed=0)
    pol.reset(env, np.ones(3, dtype=bool))
    a, b = pol.act(obs, env), pol.act(obs, env)
    assert a.shape == (3, 3, 3) and np.array_equal(a, b) and np.abs(a).max() <= 1.0
    ckpt = sorted((run / "checkpoints").glob("ckpt-*.pt"))[-1]
    np.testing.assert_array_equal(load_policy(ckpt, env_cfg).act(obs, env), a)


def test_runs_through_the_evaluation_harness(run: Path, env_cfg: EnvConfig) -> None:
    from mcec.evaluation import eval_seeds, evaluate

    res = evaluate(load_policy(run, env_cfg), env_cfg, eval_seeds(2))
    assert len(res.episodes) == 2 and res.episodes["length"].eq(20).all()


def test_wrong_env_is_rejected_with_the_training_settings(run: Path) -> None:
    other = load_env_config("paper", {"scenario.episode_steps": 20,
                                      "observation.see_teammates": True})
    with pytest.raises(CheckpointError, match=r"observation\.see_teammates=False") as err:
        load_policy(run, other)
    assert "obs_shape" in str(err.value)
    env = BSSNVecEnv(other, 1)
    obs, _ = env.reset(seed=0)
    with pytest.raises(ValueError, match="expects observations"):
        load_policy(run).act(obs, env)


def test_same_shape_but_other_observations_are_rejected(run: Path, env_cfg: EnvConfig) -> None:
    # global_nodes keeps the observation's shape but changes what it means.
    other = load_env_config(env_cfg, {"observation.global_nodes": True})
    with pytest.raises(CheckpointError, match=r"--set observation\.global_nodes=False"):
        load_policy(run, other)


def test_a_checkpoint_from_before_the_depot_fix_gets_its_centre_depot_back() -> None:
    from mcec.algos.policy import legacy_depot
    from mcec.config import load_env_config
    from mcec.sim.observation import observation_dim

    cfg = load_env_config("paper")
    dim = observation_dim(cfg)
    old = legacy_depot(cfg, dim + 3)  # the observation had the centre depot's three entries
    assert old.depot_positions == [(500.0, 500.0)] and observation_dim(old) == dim + 3
    assert legacy_depot(cfg, dim) is cfg
    explicit = load_env_config("paper", {"depots.positions_m": [[0.0, 0.0]]})
    assert legacy_depot(explicit, dim + 3) is explicit
