"""Record one episode of a controller: UAV positions and node energies, slot by slot (Fig. 3
and the animation). Stepping a B = 1 vec env from an evaluation seed replays exactly the
harness's episode on that seed (a seed gives the same episode whatever batch it runs in)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from mcec.config import EnvConfig

KEYS = ("node_xy", "uav_pos", "energy", "alive", "charging_target", "seed", "slot_s")


def record_trajectory(policy: Any, cfg: EnvConfig, seed: int) -> dict[str, NDArray[Any]]:
    """Play the first episode of ``seed``; arrays at the start of each slot t = 0 .. T-1.

    Returns:
        node_xy (N, 2) m; uav_pos (T, M, 3) m; energy (T, N) J; alive (T, N) bool;
        charging_target (T, M) int, the node each UAV charged during slot t (-1: none);
        seed () int; slot_s () s.
    """
    from mcec.envs.vector import BSSNVecEnv

    env = BSSNVecEnv(cfg, 1)
    obs, _ = env.reset(seed=[int(seed)])
    policy.reset(env, np.ones(1, dtype=bool))
    pos, energy, alive, targets = [], [], [], []
    node_xy = env.core.state.node_xy[0].copy()
    for _ in range(cfg.scenario.episode_steps):
        s = env.core.state  # read before the step: autoreset replaces it when the episode ends
        pos.append(s.uav_pos[0].astype(np.float32))
        energy.append(s.energy[0].astype(np.float32))
        alive.append(s.alive[0].copy())
        obs, _, _, _, info = env.step(policy.act(obs, env))
        targets.append(np.asarray(info["charging_target"][0], dtype=np.int32))
        if info["episode_done"][0]:
            break
    return {"node_xy": node_xy.astype(np.float32), "uav_pos": np.stack(pos),
            "energy": np.stack(energy), "alive": np.stack(alive),
            "charging_target": np.stack(targets), "seed": np.asarray(int(seed)),
            "slot_s": np.asarray(cfg.scenario.slot_s)}


def save_trajectory(path: Path, traj: dict[str, NDArray[Any]]) -> None:
    tmp = path.with_name(f".{path.stem}.tmp.npz")
    arrays: dict[str, Any] = dict(traj)
    np.savez_compressed(tmp, **arrays)
    tmp.replace(path)


def load_trajectory(path: Path) -> dict[str, NDArray[Any]]:
    with np.load(path, allow_pickle=False) as f:
        return {k: f[k] for k in f.files}
