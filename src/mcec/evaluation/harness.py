"""Run a controller on batched environments and collect per-episode and per-slot metrics.

``evaluate(policy, cfg, seeds, episodes)`` steps ``len(seeds)`` environments as one batch,
environment b seeded with ``seeds[b]``; each runs ``episodes`` consecutive episodes drawn from its
own generator (the vector env's same-step autoreset), so the result depends only on the seed list,
not on the batch it runs in. The policy is reset for an environment whenever its episode ends.

``evaluate_layouts(policy, cfg, seeds, layouts, ...)`` does the same on each of several node maps
(``scenario.layout_seed``, :mod:`mcec.evaluation.seeds`) and tags every episode with its
``layout`` and ``layout_set``: ``fixed`` for the configuration's own map (the one a fixed-layout
method trains on), ``heldout`` for a test map.
"""

from __future__ import annotations

import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pandas as pd

from mcec.config import EnvConfig
from mcec.envs.vector import BSSNVecEnv
from mcec.evaluation.seeds import LAYOUT_TEST_BASE, is_test_layout
from mcec.policies.base import Policy
from mcec.sim.core import EPISODE_METRICS, SLOT_METRICS

TIMESERIES_COLUMNS = ("reward", *SLOT_METRICS)
"""Per-slot columns of :attr:`EvalResult.timeseries` besides controller, seed, episode, slot;
``reward`` is the team's reward of the slot, averaged over UAVs (eq. 14)."""


LAYOUT_SETS = ("fixed", "heldout")
"""Values of the ``layout_set`` column: the configuration's own node map, or a held-out one."""


@dataclass
class EvalResult:
    """What one controller did on one seed list.

    ``episodes``: one row per episode: controller, seed, episode (0-based within its seed),
    layout (the node map's ``scenario.layout_seed``; -1 for maps drawn per episode), layout_set
    (:data:`LAYOUT_SETS`) and every key of :data:`mcec.sim.core.EPISODE_METRICS`.
    ``timeseries``: one row per slot of the first ``timeseries_episodes`` episodes of each seed:
    controller, seed, episode, slot (1..T), and :data:`TIMESERIES_COLUMNS`.
    Timings are wall-clock seconds: the whole run, the controller's decisions (``act`` and
    ``reset``), the simulator's steps, and the controller's own breakdown (e.g. the TSP).
    """

    controller: str
    params: dict[str, Any]
    episodes: pd.DataFrame
    timeseries: pd.DataFrame
    wall_s: float
    decide_s: float
    step_s: float
    policy_timings: dict[str, float] = field(default_factory=dict)
    backend: str = "numpy"  # the simulator implementation that ran (mcec.sim.core)


def policy_params(policy: Policy) -> dict[str, Any]:
    """The controller's parameters for the run record: its pydantic ``config`` if it has one."""
    cfg = getattr(policy, "config", None)
    if cfg is not None and hasattr(cfg, "model_dump"):
        return dict(cfg.model_dump(mode="json"))
    return {}


def evaluate(
    policy: Policy,
    cfg: EnvConfig,
    seeds: Sequence[int],
    episodes: int = 1,
    timeseries_episodes: int = 1,
    progress: bool = False,
    desc: str | None = None,
) -> EvalResult:
    """Run ``policy`` for ``episodes`` episodes on each of ``seeds``.

    Args:
        policy: any :class:`mcec.policies.Policy` (heuristic or learned).
        cfg: the environment config.
        seeds: one environment per seed (see :mod:`mcec.evaluation.seeds`).
        episodes: consecutive episodes per seed.
        timeseries_episodes: how many of each seed's first episodes to record slot by slot.
        progress: show a tqdm progress bar (on stderr) over the slots.
    """
    if episodes < 1:
        raise ValueError(f"episodes must be >= 1, got {episodes}")
    if timeseries_episodes < 0:
        raise ValueError(f"timeseries_episodes must be >= 0, got {timeseries_episodes}")
    from tqdm.auto import tqdm

    seeds = [int(s) for s in seeds]
    b = len(seeds)
    name = getattr(policy, "name", type(policy).__name__)
    env = BSSNVecEnv(cfg, b)
    timings0 = dict(getattr(policy, "timings", {}))
    start = time.perf_counter()
    obs, _ = env.reset(seed=seeds)
    t0 = time.perf_counter()
    policy.reset(env, np.ones(b, dtype=bool))
    decide_s = time.perf_counter() - t0
    step_s = 0.0
    count = np.zeros(b, dtype=np.int64)
    seed_arr = np.asarray(seeds, dtype=np.int64)
    ep_rows: list[dict[str, Any]] = []
    ts_parts: list[dict[str, np.ndarray]] = []
    layout = cfg.scenario.layout_seed if cfg.scenario.layout == "fixed" else -1
    layout_set = "heldout" if is_test_layout(layout) else "fixed"
    bar = tqdm(total=episodes * cfg.scenario.episode_steps, desc=desc or name, unit="slot",
               disable=not progress, leave=False)
    while (count < episodes).any():
        slot = env.core.state.t + 1
        t0 = time.perf_counter()
        actions = policy.act(obs, env)
        t1 = time.perf_counter()
        obs, rewards, _, _, info = env.step(actions)
        t2 = time.perf_counter()
        rec = count < timeseries_episodes
        if rec.any():
            part = {"seed": seed_arr[rec], "episode": count[rec], "slot": slot[rec],
                    "reward": rewards.mean(axis=1)[rec]}
            part.update({k: np.asarray(info[k])[rec] for k in SLOT_METRICS})
            ts_parts.append(part)
        done = info["episode_done"]
        if done.any():
            for i in np.flatnonzero(done & (count < episodes)):
                row: dict[str, Any] = {"controller": name, "seed": seeds[i],
                                       "episode": int(count[i]), "layout": layout,
                                       "layout_set": layout_set}
                row.update({k: float(info["episode"][k][i]) for k in EPISODE_METRICS})
                ep_rows.append(row)
            count += done
            policy.reset(env, done)
        decide_s += time.perf_counter() - t2 + t1 - t0
        step_s += t2 - t1
        bar.update(1)
    bar.close()
    wall = time.perf_counter() - start
    return EvalResult(
        controller=name,
        params=policy_params(policy),
        episodes=pd.DataFrame(ep_rows).sort_values(["seed", "episode"], ignore_index=True),
        timeseries=_timeseries_frame(name, ts_parts).assign(layout=layout),
        wall_s=wall,
        decide_s=decide_s,
        step_s=step_s,
        policy_timings=_delta(timings0, dict(getattr(policy, "timings", {}))),
        backend=str(getattr(env.core, "backend", "numpy")),
    )


def _timeseries_frame(name: str, parts: list[dict[str, np.ndarray]]) -> pd.DataFrame:
    cols = ["seed", "episode", "slot", *TIMESERIES_COLUMNS]
    if not parts:
        return pd.DataFrame(columns=["controller", *cols])
    df = pd.DataFrame({c: np.concatenate([p[c] for p in parts]) for c in cols})
    df.insert(0, "controller", name)
    return df.sort_values(["seed", "episode", "slot"], ignore_index=True)


def _delta(before: Mapping[str, float], after: Mapping[str, float]) -> dict[str, float]:
    return {k: float(v) - float(before.get(k, 0.0)) for k, v in after.items()}


def evaluate_layouts(
    policy: Policy,
    cfg: EnvConfig,
    seeds: Sequence[int],
    layouts: Sequence[int],
    episodes: int = 1,
    timeseries_episodes: int = 1,
    include_fixed: bool = True,
    progress: bool = False,
    desc: str | None = None,
) -> EvalResult:
    """:func:`evaluate` on the configuration's own map (when ``include_fixed``) and on each
    held-out map of ``layouts`` (layout seeds), every map with the same ``seeds``.

    The episodes of all maps are concatenated, tagged by ``layout`` and ``layout_set``. Slot by
    slot records (``timeseries``, with their ``layout``) come from one map only, so that Figs.
    4-6 keep their size: the first held-out map, or the configuration's own map when none is
    played. Timings add up.
    """
    from mcec.config import load_env_config

    layouts = [int(x) for x in layouts]
    if not include_fixed and not layouts:
        raise ValueError("nothing to evaluate: no held-out layouts and include_fixed=False")
    bad = [x for x in layouts if not is_test_layout(x)]
    if bad:
        raise ValueError(f"layouts {bad} are training layouts; held-out ones start at "
                         f"{LAYOUT_TEST_BASE} (mcec.evaluation.seeds.heldout_layouts)")
    plays = [cfg] if include_fixed else []
    for lay in layouts:
        plays.append(load_env_config(cfg, {"scenario.layout": "fixed",
                                           "scenario.layout_seed": lay}))
    series = 1 if include_fixed and layouts else 0  # the first held-out map, where there is one
    parts: list[EvalResult] = []
    for k, c in enumerate(plays):
        label = f"{desc or getattr(policy, 'name', 'policy')} layout {k + 1}/{len(plays)}"
        r = evaluate(policy, c, seeds, episodes, timeseries_episodes if k == series else 0,
                     progress=progress, desc=label)
        parts.append(r)
    first = parts[0]
    timings: dict[str, float] = {}
    for r in parts:
        for key, v in r.policy_timings.items():
            timings[key] = timings.get(key, 0.0) + v
    return EvalResult(
        controller=first.controller, params=first.params,
        episodes=pd.concat([r.episodes for r in parts], ignore_index=True),
        timeseries=parts[series].timeseries,
        wall_s=sum(r.wall_s for r in parts), decide_s=sum(r.decide_s for r in parts),
        step_s=sum(r.step_s for r in parts), policy_timings=timings, backend=first.backend,
    )
