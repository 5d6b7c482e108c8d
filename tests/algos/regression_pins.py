"""The behaviour the trainer's redesign (issue 23) must keep: three short runs with fixed seeds
(the paper-faithful MADDPG, MATD3, and the set-network pointer configuration of charge-kl-long),
their metrics.csv and final actor weights.

``scripts/pin_trainer.py`` writes them to ``tests/algos/data/trainer-pins.npz`` from the code as it
is; ``test_algo_regression.py`` checks the code against that file.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
from algos_helpers import TINY_ENV, tiny_cfg

from mcec.algos import NetworkConfig, Trainer, bssn_factory
from mcec.algos.config import FeatureConfig, NoiseConfig, TrainConfig
from mcec.config import EnvConfig, load_env_config

PIN_FILE = Path(__file__).parent / "data" / "trainer-pins.npz"
UNTIMED = ("wall_s",)
"""metrics.csv columns that measure the machine, not the algorithm."""


def _paper() -> tuple[TrainConfig, EnvConfig]:
    return tiny_cfg(seed=3), load_env_config("paper", TINY_ENV)


def _matd3() -> tuple[TrainConfig, EnvConfig]:
    return tiny_cfg(seed=4, algo="matd3"), load_env_config("paper", TINY_ENV)


def _set_pointer() -> tuple[TrainConfig, EnvConfig]:
    """configs/sweeps/charge-kl-long.yaml's training at the tiny scale."""
    cfg = tiny_cfg(
        seed=5, gamma=0.99, actor_lr=1e-5, prior_kl=1.0, hover_deadzone=0.1,
        warmup_controller="njnp", guided_envs=1, target_noise=0.05, target_noise_clip=0.1,
        noise=NoiseConfig(sigma_start=0.1, sigma_end=0.05), features=FeatureConfig(kind="set"),
        pointer_gradient="expected",
        network=NetworkConfig(actor_hidden=(16, 16), critic_hidden=(16, 16),
                              actor_head="pointer", pointer_mode="straight_through",
                              pointer_prior=1.0, critic_readout="target",
                              pointer_prior_weights={"dist": -0.5, "energy": -4.0,
                                                     "team_closer": -3.0, "charging": 4.0}))
    env = load_env_config("paper", {**TINY_ENV, "reward.avg_mode": "delta",
                                    "reward.avg_weight": 100.0,
                                    "observation.global_nodes": True,
                                    "observation.see_teammates": True})
    return cfg, env


PINS = {"paper": _paper, "matd3": _matd3, "set_pointer": _set_pointer}
"""Name -> (training config, env config) of each pinned run."""


def run_pin(name: str, run_dir: Path) -> dict[str, np.ndarray]:
    """Train pin ``name`` in ``run_dir``; its metrics.csv columns (``metrics/COL``) and final
    actor weights (``actor/KEY``) as float64 arrays."""
    import pandas as pd

    cfg, env = PINS[name]()
    trainer = Trainer(cfg, bssn_factory(env), run_dir, env_cfg=env)
    trainer.train()
    metrics = pd.read_csv(run_dir / "metrics.csv")
    out: dict[str, Any] = {f"metrics/{c}": metrics[c].to_numpy(dtype=np.float64)
                           for c in metrics.columns if c not in UNTIMED}
    for key, value in trainer.learner.actor.state_dict().items():
        out[f"actor/{key}"] = value.detach().cpu().double().numpy()
    return out
