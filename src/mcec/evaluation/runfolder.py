"""The run folder ``mcec evaluate`` writes; every table is a CSV that ``pandas.read_csv`` reads.

    config.yaml      resolved environment config (``env:``, loadable as a preset) and the run's
                     settings (``evaluation:``: controllers and their parameters, episodes, ...)
    seeds.json       the seed list, the seed base and the episodes per seed
    episodes.csv     one row per episode (controller, seed, episode, every episode metric)
    timeseries.csv   one row per slot of the first episodes of each seed (Figs. 4-6)
    summary.csv      per controller and metric: n, mean, std, ci95_low, ci95_high
    timings.json     wall-clock seconds per controller (total, decisions, simulator, breakdown)
"""

from __future__ import annotations

import json
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import pandas as pd
import yaml

from mcec import __version__
from mcec.config import EnvConfig
from mcec.evaluation.harness import EvalResult
from mcec.evaluation.report import REPORT_METRICS
from mcec.evaluation.seeds import EVAL_SEED_BASE
from mcec.evaluation.stats import summary_table
from mcec.sim.core import EPISODE_METRICS


def summarize_results(results: Sequence[EvalResult]) -> pd.DataFrame:
    """The summary table (every episode metric) of several controllers' results."""
    episodes = pd.concat([r.episodes for r in results], ignore_index=True)
    keys = [m.key for m in REPORT_METRICS]
    keys += [k for k in EPISODE_METRICS if k not in keys]
    return summary_table(episodes, keys)


def write_run(out: Path, results: Sequence[EvalResult], cfg: EnvConfig, seeds: Sequence[int],
              episodes: int, settings: Mapping[str, Any] | None = None) -> pd.DataFrame:
    """Write the run folder ``out`` (created if missing; files overwritten); return the summary."""
    out.mkdir(parents=True, exist_ok=True)
    evaluation = {
        "controllers": {r.controller: r.params for r in results},
        "episodes_per_seed": episodes,
        "num_seeds": len(seeds),
        "simulator_backend": sorted({r.backend for r in results}),
        **dict(settings or {}),
    }
    config = {"mcec_version": __version__, "env": cfg.model_dump(mode="json"),
              "evaluation": evaluation}
    (out / "config.yaml").write_text(yaml.safe_dump(config, sort_keys=False))
    (out / "seeds.json").write_text(json.dumps(
        {"eval_seed_base": EVAL_SEED_BASE, "seeds": [int(s) for s in seeds],
         "episodes_per_seed": episodes}, indent=2) + "\n")
    pd.concat([r.episodes for r in results], ignore_index=True).to_csv(
        out / "episodes.csv", index=False)
    pd.concat([r.timeseries for r in results], ignore_index=True).to_csv(
        out / "timeseries.csv", index=False)
    summary = summarize_results(results)
    summary.to_csv(out / "summary.csv", index=False)
    timings = {r.controller: {"wall_s": r.wall_s, "decide_s": r.decide_s, "step_s": r.step_s,
                              **r.policy_timings} for r in results}
    (out / "timings.json").write_text(json.dumps(timings, indent=2) + "\n")
    return summary
