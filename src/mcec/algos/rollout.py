"""Deterministic evaluation on fixed held-out seeds.

:func:`run_episodes` is the trainer's own small evaluator: one episode per seed, played by a
policy through the batched interface and summarised by the env's ``infos["episode"]``. For the
BSSN environment :func:`evaluate_bssn` uses mcec's evaluation harness (:mod:`mcec.evaluation`),
so trained policies and heuristics share one code path and one table.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from mcec.algos.vecenv import VecEnv
from mcec.config import EnvConfig


def run_episodes(env: VecEnv, policy: Any, seeds: Sequence[int]) -> list[dict[str, float]]:
    """Play the first episode of every environment, env b seeded with ``seeds[b]``.

    ``env.num_envs`` must equal ``len(seeds)``. Returns one metrics dict per seed, in order.
    """
    if env.num_envs != len(seeds):
        raise ValueError(f"env has {env.num_envs} environments for {len(seeds)} seeds")
    obs, _ = env.reset(seed=list(seeds))
    policy.reset(env, np.ones(env.num_envs, dtype=bool))
    results: list[dict[str, float] | None] = [None] * env.num_envs
    while any(r is None for r in results):
        obs, _, _, _, infos = env.step(policy.act(obs, env))
        done = infos["episode_done"]
        for b in np.flatnonzero(done):
            if results[b] is None:
                results[b] = {k: float(v[b]) for k, v in infos["episode"].items()}
        if done.any():
            policy.reset(env, done)
    return [r for r in results if r is not None]


def summarize(rows: Sequence[dict[str, float]]) -> dict[str, float]:
    """Mean of every metric, plus ``<metric>_std`` for the headline ones."""
    keys = rows[0].keys()
    out = {k: float(np.mean([r[k] for r in rows])) for k in keys}
    for k in ("episode_reward", "survival_rate", "avg_residual_energy_j"):
        if k in rows[0]:
            # ddof=1 as in mcec.evaluation.stats, so eval.csv and summary.csv agree
            out[f"{k}_std"] = float(np.std([r[k] for r in rows], ddof=1)) if len(rows) > 1 else 0.0
    return out


def evaluate_bssn(policy: Any, env_cfg: EnvConfig, seeds: Sequence[int]) -> dict[str, float]:
    """Mean episode metrics of ``policy`` on the BSSN env, one episode per seed, through
    :func:`mcec.evaluation.evaluate` (the harness ``mcec evaluate`` uses)."""
    from mcec.evaluation import evaluate
    from mcec.sim.core import EPISODE_METRICS

    res = evaluate(policy, env_cfg, seeds, episodes=1, timeseries_episodes=0)
    return summarize(res.episodes[list(EPISODE_METRICS)].to_dict("records"))


def held_out_seeds(count: int) -> list[int]:
    """``count`` validation seeds: held-out evaluation seeds from
    :data:`mcec.evaluation.VALIDATION_START` on, disjoint from the ones final results use."""
    from mcec.evaluation import VALIDATION_START, eval_seeds

    return eval_seeds(count, start=VALIDATION_START)
