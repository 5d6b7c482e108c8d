"""The run folder ``mcec evaluate`` writes; every table is a CSV that ``pandas.read_csv`` reads.

    config.yaml      resolved environment config (``env:``, loadable as a preset) and the run's
                     settings (``evaluation:``: controllers and their parameters, episodes, ...)
    seeds.json       the seed list, the seed base, the episodes per seed, the held-out layouts
    episodes.csv     one row per episode (controller, seed, episode, layout, layout_set, every
                     episode metric)
    timeseries.csv   one row per slot of the first episodes of each seed (Figs. 4-6)
    summary.csv      per controller and metric: n, mean, std, ci95_low, ci95_high, over the
                     held-out layouts' episodes where there are any, else over all episodes
    summary-fixed.csv  the same over the configuration's own layout, when held-out layouts were
                     played as well (the fixed-layout result beside the held-out one)
    timings.json     wall-clock seconds per controller (total, decisions, simulator, breakdown)
"""

from __future__ import annotations

import json
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import pandas as pd
import yaml

from mcec.config import EnvConfig
from mcec.evaluation.harness import EvalResult
from mcec.evaluation.metrics import REPORT_METRICS
from mcec.evaluation.seeds import EVAL_SEED_BASE, LAYOUT_TEST_BASE
from mcec.evaluation.stats import summary_table
from mcec.sim.core import EPISODE_METRICS
from mcec.version import __version__


def _held(episodes: pd.DataFrame) -> tuple[pd.Series, pd.Series]:
    """(row is on a held-out layout, row's run has held-out rows); runs by ``run_id`` where the
    frame has one (a report's frame of several runs), else the frame is one run."""
    held = episodes["layout_set"] == "heldout"
    if "run_id" in episodes:
        return held, held.groupby(episodes["run_id"]).transform("any").astype(bool)
    return held, pd.Series(bool(held.any()), index=episodes.index)


def primary_episodes(episodes: pd.DataFrame) -> pd.DataFrame:
    """The episodes a result is reported on: per run, those of held-out layouts where it played
    any (``layout_set == 'heldout'``), else all of its episodes (a fixed-layout evaluation)."""
    if "layout_set" not in episodes or episodes.empty:
        return episodes
    held, has = _held(episodes)
    return episodes[held | ~has]


def fixed_episodes(episodes: pd.DataFrame) -> pd.DataFrame | None:
    """The episodes on the configuration's own layout of the runs that played held-out ones
    too, else None."""
    if "layout_set" not in episodes or episodes.empty:
        return None
    held, has = _held(episodes)
    out = episodes[~held & has]
    return out if len(out) else None


def _keys() -> list[str]:
    keys = [m.key for m in REPORT_METRICS]
    return keys + [k for k in EPISODE_METRICS if k not in keys]


def summarize_results(results: Sequence[EvalResult]) -> pd.DataFrame:
    """The summary table (every episode metric) of several controllers' results, over their
    :func:`primary_episodes`."""
    episodes = pd.concat([r.episodes for r in results], ignore_index=True)
    return summary_table(primary_episodes(episodes), _keys())


def write_run(out: Path, results: Sequence[EvalResult], cfg: EnvConfig, seeds: Sequence[int],
              episodes: int, settings: Mapping[str, Any] | None = None,
              layouts: Sequence[int] = ()) -> pd.DataFrame:
    """Write the run folder ``out`` (created if missing; files overwritten); return the summary."""
    out.mkdir(parents=True, exist_ok=True)
    evaluation = {
        "controllers": {r.controller: r.params for r in results},
        "episodes_per_seed": episodes,
        "num_seeds": len(seeds),
        "heldout_layouts": [int(x) for x in layouts],
        "simulator_backend": sorted({r.backend for r in results}),
        **dict(settings or {}),
    }
    config = {"mcec_version": __version__, "env": cfg.model_dump(mode="json"),
              "evaluation": evaluation}
    (out / "config.yaml").write_text(yaml.safe_dump(config, sort_keys=False))
    (out / "seeds.json").write_text(json.dumps(
        {"eval_seed_base": EVAL_SEED_BASE, "seeds": [int(s) for s in seeds],
         "episodes_per_seed": episodes, "layout_test_base": LAYOUT_TEST_BASE,
         "heldout_layouts": [int(x) for x in layouts]}, indent=2) + "\n")
    all_episodes = pd.concat([r.episodes for r in results], ignore_index=True)
    all_episodes.to_csv(out / "episodes.csv", index=False)
    fixed = fixed_episodes(all_episodes)
    if fixed is not None:
        summary_table(fixed, _keys()).to_csv(out / "summary-fixed.csv", index=False)
    pd.concat([r.timeseries for r in results], ignore_index=True).to_csv(
        out / "timeseries.csv", index=False)
    summary = summarize_results(results)
    summary.to_csv(out / "summary.csv", index=False)
    timings = {r.controller: {"wall_s": r.wall_s, "decide_s": r.decide_s, "step_s": r.step_s,
                              **r.policy_timings} for r in results}
    (out / "timings.json").write_text(json.dumps(timings, indent=2) + "\n")
    return summary
