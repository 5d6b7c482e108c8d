"""Tiny trainer configs: few envs, small nets, 20-slot episodes, so a run takes seconds."""

from __future__ import annotations

from typing import Any

from mcec.algos import NetworkConfig, TrainConfig

TINY_ENV = {"scenario.episode_steps": 20}


def tiny_cfg(**kw: Any) -> TrainConfig:
    base: dict[str, Any] = dict(
        episodes=8, num_envs=2, warmup_steps=40, batch_size=32, buffer_size=2000,
        utd_ratio=0.5, eval_interval=4, eval_episodes=2, checkpoint_interval=2,
        keep_checkpoints=3, tensorboard=False,
        network=NetworkConfig(actor_hidden=(16, 16), critic_hidden=(16, 16)),
    )
    base.update(kw)
    return TrainConfig(**base)
