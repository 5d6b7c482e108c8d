"""The training wrappers and resume's restart: copyable wrappers, the BSSN aids refused without
the env config, a restart that keeps the folder's outputs when its config is bad."""

from __future__ import annotations

import copy
import pickle
from pathlib import Path

import numpy as np
import pytest
from algos_helpers import tiny_cfg

from mcec.algos import Trainer
from mcec.algos.checkpoint import CheckpointError
from mcec.algos.wrappers import HoverMap
from mcec.config import EnvConfig
from mcec.envs.vector import BSSNVecEnv


def test_wrappers_copy_and_pickle(env_cfg: EnvConfig) -> None:
    env = HoverMap(BSSNVecEnv(env_cfg, 2), 0.1)
    for twin in (copy.copy(env), pickle.loads(pickle.dumps(env))):
        assert twin.deadzone == 0.1 and twin.num_envs == 2
        obs, _ = twin.reset(seed=0)
        assert np.isfinite(twin.step(np.zeros((2, obs.shape[1], 3)))[1]).all()


def test_the_bssn_aids_need_the_env_config(tmp_path: Path, env_cfg: EnvConfig) -> None:
    with pytest.raises(ValueError, match="need the BSSN env config"):
        Trainer(tiny_cfg(node_shaping=1.0), lambda n: BSSNVecEnv(env_cfg, n), tmp_path / "r")


def test_a_restart_with_a_bad_config_keeps_the_outputs(tmp_path: Path) -> None:
    run = tmp_path / "run"
    run.mkdir()
    (run / "config.yaml").write_text("env: null\n")
    (run / "metrics.csv").write_text("episode\n1\n")
    with pytest.raises(CheckpointError, match="no train: section"):
        Trainer.resume(run)
    assert (run / "metrics.csv").read_text() == "episode\n1\n"
