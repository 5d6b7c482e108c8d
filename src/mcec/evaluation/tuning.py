"""Tune a heuristic's parameters on training seeds and training layouts only.

``tune(names, grid, cfg, metric)`` plays every candidate of the grid (the Cartesian product of the
values of the keys each controller has) on training seeds ``0 .. S-1`` of the training node maps
``0 .. L-1`` (:mod:`mcec.evaluation.seeds`), and keeps per controller the candidate with the best
mean of ``metric`` over those episodes. Nothing it plays is a held-out seed or a held-out map: it
refuses them, so that comparing against the tuned values on the test episodes is fair.

The tuning file (:func:`write_tuning`, :func:`load_tuning`) records the chosen parameters, the
environment they were tuned on, what was played and the whole table. ``mcec evaluate --tuned FILE``
and a sweep's ``tuned:`` name it; both refuse a file tuned on another environment.
"""

from __future__ import annotations

import itertools
import json
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any, Literal

import pandas as pd
import yaml
from pydantic import BaseModel, ConfigDict, Field

from mcec.config import ConfigError, EnvConfig, load_env_config
from mcec.evaluation.harness import EvalResult, evaluate, policy_params
from mcec.evaluation.seeds import check_train_layout, check_train_seeds, train_layouts

MINIMIZED = frozenset({"dead_nodes", "collisions", "uav_energy_spent_j", "depleted_uavs",
                       "stranded_uavs", "safety_interventions", "safety_infeasible"})
"""Episode metrics where lower is better; every other metric is maximised."""

TUNED_SUFFIX = "-tuned"
"""A tuned heuristic is the method ``NAME-tuned`` (in sweeps, tables and the report)."""

LAYOUT_KEYS = ("scenario.layout", "scenario.layout_seed")
"""Env keys that may differ between a tuning file's env and the env it is used on: tuning plays
training maps, evaluation held-out ones."""

Evaluator = Callable[..., EvalResult]


class Tuning(BaseModel):
    """A tuning file: the chosen parameters per controller and what they were chosen on."""

    model_config = ConfigDict(frozen=True, extra="forbid")

    kind: Literal["mcec-tuning"] = "mcec-tuning"
    metric: str
    direction: Literal["max", "min"]
    preset: str
    overrides: dict[str, Any] = Field(default_factory=dict)
    env: dict[str, Any]
    seeds: list[int]
    layouts: list[int]
    episodes: int
    grid: dict[str, list[Any]]
    controllers: dict[str, dict[str, Any]]
    table: list[dict[str, Any]] = Field(default_factory=list)

    def method(self, name: str) -> str:
        return f"{name}{TUNED_SUFFIX}"


def direction(metric: str) -> Literal["max", "min"]:
    return "min" if metric in MINIMIZED else "max"


def candidates(accepted: set[str], grid: Mapping[str, Sequence[Any]]) -> list[dict[str, Any]]:
    """The grid's product over the keys in ``accepted`` ([{}] when it has none of them)."""
    keys = [k for k in grid if k in accepted]
    return [dict(zip(keys, vals, strict=True))
            for vals in itertools.product(*(grid[k] for k in keys))]


def tuning_envs(cfg: EnvConfig, layouts: Sequence[int]) -> list[EnvConfig]:
    """One env per training layout (a ``layout: random`` config keeps drawing its own maps from
    the training seeds, and is played once)."""
    if cfg.scenario.layout == "random":
        return [cfg]
    out = []
    for lay in layouts:
        check_train_layout("fixed", lay)
        out.append(load_env_config(cfg, {"scenario.layout": "fixed",
                                         "scenario.layout_seed": int(lay)}))
    return out


def tune(names: Sequence[str], grid: Mapping[str, Sequence[Any]], cfg: EnvConfig,
         metric: str = "avg_residual_energy_j", num_seeds: int = 10, num_layouts: int = 5,
         episodes: int = 1, progress: bool = False,
         evaluator: Evaluator = evaluate) -> tuple[dict[str, dict[str, Any]], pd.DataFrame]:
    """Search ``grid`` for every controller of ``names``; returns (chosen resolved parameters
    per controller, the table: one row per candidate with its mean, std and n, and whether it
    was chosen). ``evaluator`` is :func:`mcec.evaluation.evaluate` (replaceable in tests)."""
    from mcec.policies import accepted_keys, make_policy
    from mcec.sim.core import EPISODE_METRICS

    if metric not in EPISODE_METRICS:
        raise ConfigError(f"--metric: unknown episode metric {metric!r}; one of "
                          f"{sorted(EPISODE_METRICS)}")
    unknown = [k for k in grid if not any(k in accepted_keys(n) for n in names)]
    if unknown:
        raise ConfigError(f"--param {unknown[0]}: no controller of {list(names)} has it")
    seeds = list(range(num_seeds))
    check_train_seeds(0, num_seeds)
    envs = tuning_envs(cfg, train_layouts(num_layouts))
    sign = -1.0 if direction(metric) == "min" else 1.0
    rows: list[dict[str, Any]] = []
    chosen: dict[str, dict[str, Any]] = {}
    for name in names:
        best: tuple[float, int] | None = None
        for k, params in enumerate(candidates(accepted_keys(name), grid)):
            try:
                policy = make_policy(name, **params)
            except (ConfigError, ValueError) as exc:  # e.g. target_level <= request_threshold
                rows.append({"controller": name, "candidate": k, "params": json.dumps(params),
                             "n": 0, "mean": float("nan"), "std": float("nan"),
                             "chosen": False, "note": str(exc).splitlines()[0]})
                continue
            eps = pd.concat([evaluator(policy, env, seeds, episodes, 0, progress=progress,
                                       desc=f"{name} {params}").episodes for env in envs],
                            ignore_index=True)
            values = eps[metric].to_numpy(dtype=float)
            mean = float(values.mean())
            rows.append({"controller": name, "candidate": k, "params": json.dumps(params),
                         "n": len(values), "mean": mean,
                         "std": float(values.std(ddof=1)) if len(values) > 1 else 0.0,
                         "chosen": False, "note": ""})
            if best is None or sign * mean > best[0]:  # ties keep the earlier candidate
                best = (sign * mean, len(rows) - 1)
                chosen[name] = {**policy_params(policy), **params}
        if best is None:
            raise ConfigError(f"{name}: no valid candidate in the grid")
        rows[best[1]]["chosen"] = True
    return chosen, pd.DataFrame(rows)


def write_tuning(path: Path, tuning: Tuning) -> None:
    """The tuning file (YAML) and its table beside it (same name, ``.csv``)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("# written by mcec tune: parameters chosen on training seeds and layouts\n"
                    + yaml.safe_dump(tuning.model_dump(mode="json"), sort_keys=False))
    pd.DataFrame(tuning.table).to_csv(path.with_suffix(".csv"), index=False)


def load_tuning(path: str | Path) -> Tuning:
    """A tuning file, validated; :class:`ConfigError` naming the file otherwise."""
    p = Path(path)
    if not p.is_file():
        raise ConfigError(f"tuning file not found: {p}")
    try:
        data = yaml.safe_load(p.read_text())
        return Tuning.model_validate(data)
    except (yaml.YAMLError, ValueError) as exc:
        first = str(exc).splitlines()[0]
        raise ConfigError(f"{p}: not an mcec tuning file ({first})") from None


def env_differences(tuning: Tuning, cfg: EnvConfig) -> list[str]:
    """Dotted env keys where ``cfg`` differs from the env the file was tuned on (layout keys
    aside)."""
    from mcec.config import flatten

    a = flatten(tuning.env)
    b = flatten(cfg.model_dump(mode="json"))
    return sorted(k for k in set(a) | set(b) if k not in LAYOUT_KEYS and a.get(k) != b.get(k))


def check_env(tuning: Tuning, cfg: EnvConfig, where: str) -> None:
    diff = env_differences(tuning, cfg)
    if diff:
        shown = ", ".join(diff[:4]) + (" ..." if len(diff) > 4 else "")
        raise ConfigError(f"{where}: tuned on another environment (differs in {shown}); "
                          "run mcec tune on this one")
