"""The trainer on a PettingZoo env nobody here wrote: mpe2's continuous simple_spread."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from algos_helpers import tiny_cfg

# mpe2 is a dev dependency: a missing or renamed env fails here, it is not skipped
from mpe2 import simple_spread_v4

from mcec.algos import Trainer
from mcec.envs.pettingzoo_vec import PettingZooVecEnv


def spread(n: int, max_cycles: int = 10) -> PettingZooVecEnv:
    return PettingZooVecEnv([simple_spread_v4.parallel_env(continuous_actions=True,
                                                           max_cycles=max_cycles)
                             for _ in range(n)])


def test_adapter_shapes_scaling_and_autoreset() -> None:
    env = spread(2, max_cycles=3)
    assert (env.num_agents, env.obs_dim, env.action_dim, env.state_dim) == (3, 18, 5, 54)
    assert env.episode_steps == 3
    obs, info = env.reset(seed=0)
    assert obs.shape == (2, 3, 18) and info["state"].shape == (2, 54)
    for _ in range(3):
        obs, rew, term, trunc, info = env.step(-np.ones((2, 3, 5)))  # -> Box low 0.0
        assert rew.shape == (2, 3)
    assert trunc.all() and not term.any() and info["episode_done"].all()
    assert info["episode"]["length"].tolist() == [3, 3]
    assert not np.array_equal(info["final_observation"], obs)  # obs is the next episode's


def test_trainer_smoke_on_mpe2(tmp_path: Path) -> None:
    cfg = tiny_cfg(episodes=6, num_envs=2, warmup_steps=20, eval_episodes=2, eval_interval=2,
                   checkpoint_interval=0, algo="matd3", critic_input="state")
    tr = Trainer(cfg, spread, tmp_path / "run")
    result = tr.train()
    assert tr.episodes == 6 and tr.updates > 0
    assert np.isfinite(result["episode_reward"])
    resumed = Trainer.resume(tmp_path / "run", make_env=spread)
    assert resumed.episodes == 6
