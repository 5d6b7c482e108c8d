"""Slow checks that the trainer learns (``make test-expensive``)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from algos_helpers import tiny_cfg

# mpe2 is a dev dependency: a missing or renamed env fails here, it is not skipped
from mpe2 import simple_spread_v4

from mcec.algos import NetworkConfig, Trainer
from mcec.algos.rollout import held_out_seeds, run_episodes, summarize
from mcec.envs.pettingzoo_vec import PettingZooVecEnv


def spread(n: int) -> PettingZooVecEnv:
    return PettingZooVecEnv([simple_spread_v4.parallel_env(continuous_actions=True, max_cycles=25)
                             for _ in range(n)])


@pytest.mark.expensive
@pytest.mark.parametrize("algo", ["maddpg", "matd3"])
def test_learns_simple_spread(tmp_path: Path, algo: str) -> None:
    """On mpe2's cooperative navigation the trained team beats the untrained one clearly."""
    cfg = tiny_cfg(algo=algo, episodes=3000, num_envs=8, warmup_steps=2000, batch_size=256,
                   buffer_size=100_000, utd_ratio=0.125, actor_lr=1e-3, critic_lr=1e-3,
                   eval_interval=0, eval_episodes=16, checkpoint_interval=0,
                   network=NetworkConfig(actor_hidden=(64, 64), critic_hidden=(64, 64)),
                   noise={"sigma_start": 0.3, "sigma_end": 0.05, "anneal_fraction": 0.6})
    tr = Trainer(cfg, spread, tmp_path / algo)
    seeds = held_out_seeds(16)
    before = summarize(run_episodes(spread(16), tr.policy(), seeds))["episode_reward"]
    after = tr.train()["episode_reward"]
    print(f"{algo} simple_spread episode reward: untrained {before:.1f}, trained {after:.1f}")
    assert np.isfinite(after)
    assert after > before + 0.25 * abs(before), (before, after)


@pytest.mark.expensive
def test_mappo_learns_simple_spread(tmp_path: Path) -> None:
    """MAPPO from TorchRL's parts, on the same task: clearly above the untrained policy
    (measured 2026-12-22: -25.8 untrained, -14.1 after 16,000 episodes, 400k frames, 9 min on a
    loaded 2-core machine)."""
    from mcec.algos.config import TrainConfig
    from mcec.algos.ppo import PPOTrainer
    from mcec.algos.ppo_config import PPOConfig

    cfg = TrainConfig(algo="mappo", episodes=16_000, num_envs=32, gamma=0.99, eval_interval=0,
                      eval_episodes=16, checkpoint_interval=0, tensorboard=False,
                      ppo=PPOConfig(epochs=10, minibatches=2, init_log_std=-0.5))
    tr = PPOTrainer(cfg, spread, tmp_path / "mappo")
    seeds = held_out_seeds(16)
    before = summarize(run_episodes(spread(16), tr.policy(), seeds))["episode_reward"]
    after = tr.train()["episode_reward"]
    print(f"mappo simple_spread episode reward: untrained {before:.1f}, trained {after:.1f}")
    assert np.isfinite(after)
    assert after > before + 0.25 * abs(before), (before, after)
