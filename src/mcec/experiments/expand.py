"""From a sweep file to its runs: load, validate, take the grid product, resolve every config.

Every run's configuration is validated here, on the driver, before anything starts: a typo in a
sweep file is a :class:`~mcec.config.ConfigError` naming the file, the run and the dotted key,
not a failed run an hour later.
"""

from __future__ import annotations

import itertools
from collections.abc import Collection, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from mcec.config import ConfigError, EnvConfig, apply_overrides, build, flatten, load_env_config
from mcec.experiments.bases import load_sweep_data
from mcec.experiments.names import check_name
from mcec.experiments.spec import (
    TRAIN_MAPPING_FIELDS,
    EvalSpec,
    RunSpec,
    SweepSpec,
    learned_methods,
)

if TYPE_CHECKING:
    from mcec.evaluation.tuning import Tuning

TRAIN_PREFIX = "train."
CONTROLLER_PREFIX = "controller."


@dataclass(frozen=True)
class SweepRun:
    """A run and the grid points of the sweep it stands for (several when a grid key does not
    concern its method, e.g. a ``train.*`` key and a heuristic)."""

    run: RunSpec
    points: tuple[dict[str, Any], ...] = field(default_factory=tuple)


def load_sweep(path: str | Path) -> tuple[SweepSpec, Path]:
    """A sweep file -> (validated spec, the folder relative presets are resolved from). A
    ``base:`` key lays the file over another sweep file (:mod:`mcec.experiments.bases`)."""
    p = Path(path)
    try:
        spec = build(SweepSpec, load_sweep_data(p))
    except ConfigError as exc:
        where = "" if str(exc).startswith(str(p)) else f"{p}: "  # the YAML reader names it
        raise ConfigError(f"{where}{exc}") from None
    return spec, p.resolve().parent


def resolve_preset_path(preset: str, base_dir: Path | None) -> str | Path:
    """A preset name stays a name; a relative YAML path is taken relative to the sweep file."""
    p = Path(preset)
    if p.suffix in {".yaml", ".yml"} and not p.is_absolute() and base_dir is not None:
        cand = base_dir / p
        if cand.is_file():
            return cand
    return preset


def _heuristic_names() -> set[str]:
    from mcec.policies import registered

    return set(registered())


def load_tunings(spec: SweepSpec, base_dir: Path | None) -> list[Tuning]:
    """The sweep's ``tuned:`` files, in order (paths relative to the sweep file's folder)."""
    from mcec.evaluation.tuning import load_tuning

    out = []
    for name in spec.tuned:
        p = Path(name)
        if not p.is_absolute() and base_dir is not None and (base_dir / p).is_file():
            p = base_dir / p
        try:
            out.append(load_tuning(p))
        except ConfigError as exc:
            raise ConfigError(f"tuned: {exc}") from None
    return out


def tuned_methods(tunings: list[Tuning]) -> set[str]:
    from mcec.experiments.names import TUNED_SUFFIX

    return {f"{name}{TUNED_SUFFIX}" for t in tunings for name in t.controllers}


def tuned_params(tunings: list[Tuning], method: str, env_cfg: EnvConfig) -> dict[str, Any]:
    """The parameters of ``NAME-tuned`` from the first file that tuned NAME on this env."""
    from mcec.evaluation.tuning import env_differences
    from mcec.experiments.names import heuristic_base

    name = heuristic_base(method)
    differ = []
    for t in tunings:
        if name not in t.controllers:
            continue
        diff = env_differences(t, env_cfg)
        if not diff:
            return dict(t.controllers[name])
        differ.append(", ".join(diff[:3]))
    raise ConfigError(f"{method}: no file of tuned: was tuned on this environment (they "
                      f"differ in {'; '.join(differ)}); run mcec tune on it")


def check_methods(spec: SweepSpec, tuned: Collection[str] = ()) -> None:
    algos, heuristics = set(learned_methods()), _heuristic_names() | set(tuned)
    for name, variant in spec.learned.items():
        if name in heuristics:
            raise ConfigError(f"learned.{name}: the name of a heuristic; choose another")
        algo = variant.get("algo", name if name in algos else None)
        if algo not in algos:
            raise ConfigError(f"learned.{name}: needs algo: one of {sorted(algos)}"
                              + (f", got {algo!r}" if algo is not None else ""))
        if name not in spec.methods:
            raise ConfigError(f"learned.{name}: not among this sweep's methods")
        if "seed" in variant:
            raise ConfigError(f"learned.{name}.seed: set by the sweep's seeds, not here")
    for name in spec.pretrained:
        if name in algos or name in heuristics or name in spec.learned:
            raise ConfigError(f"pretrained.{name}: the name of an algorithm, a heuristic or a "
                              "learned variant; choose another")
        if name not in spec.methods:
            raise ConfigError(f"pretrained.{name}: not among this sweep's methods")
        if not spec.pretrained[name]:
            raise ConfigError(f"pretrained.{name}: needs at least one training folder")
    learned = algos | set(spec.learned) | set(spec.pretrained)
    known = sorted(learned | heuristics)
    for m in spec.methods:
        if m not in known:
            import difflib

            close = difflib.get_close_matches(m, known, n=1)
            hint = f" (did you mean {close[0]!r}?)" if close else ""
            raise ConfigError(f"methods: unknown method {m!r}{hint}; known: {known}")
    for name in spec.controllers:
        if name in tuned:
            raise ConfigError(f"controllers.{name}: a tuned heuristic takes its parameters from "
                              "its tuning file (tuned:); set them on the untuned name instead")
        if name not in spec.methods or name in learned:
            raise ConfigError(f"controllers.{name}: not a heuristic of this sweep's methods")
    for key in spec.grid:
        if key.startswith(CONTROLLER_PREFIX):
            name = key[len(CONTROLLER_PREFIX):].partition(".")[0]
            if name not in spec.methods or name in learned:
                raise ConfigError(f"grid.{key}: {name!r} is not a heuristic of this sweep")
    for key in ("algo", "seed"):
        if key in spec.train:
            raise ConfigError(f"train.{key}: set by the sweep's "
                              f"{'methods' if key == 'algo' else 'seeds'}, not here")


def grid_points(grid: Mapping[str, tuple[Any, ...]]) -> list[dict[str, Any]]:
    """The Cartesian product of the grid, in file order ([{}] for no grid)."""
    keys = list(grid)
    return [dict(zip(keys, values, strict=True))
            for values in itertools.product(*(grid[k] for k in keys))]


def _split(point: Mapping[str, Any]) -> tuple[dict[str, Any], dict[str, Any], dict[str, Any]]:
    """A grid point -> (env keys, train keys, controller.NAME.KEY keys) with prefixes removed."""
    env, train, ctl = {}, {}, {}
    for key, value in point.items():
        if key.startswith(TRAIN_PREFIX):
            train[key[len(TRAIN_PREFIX):]] = value
        elif key.startswith(CONTROLLER_PREFIX):
            ctl[key[len(CONTROLLER_PREFIX):]] = value
        else:
            env[key] = value
    return env, train, ctl


def _learned_runs(spec: SweepSpec, method: str, env_cfg: EnvConfig,
                  train_point: Mapping[str, Any]) -> list[RunSpec]:
    from mcec.algos.config import TrainConfig

    # Not kept whole: a variant's env_overrides add keys to the sweep's instead of replacing them.
    variant = flatten(spec.learned.get(method, {}))
    algo = variant.pop("algo", method)
    base = apply_overrides(apply_overrides({}, flatten(spec.train, TRAIN_MAPPING_FIELDS)), variant)
    runs = []
    for seed in spec.seeds:
        data = apply_overrides(base, {**train_point, "algo": algo, "seed": seed})
        train_cfg = build(TrainConfig, data, prefix="train")
        outside = [k for k in train_cfg.env_overrides if not k.startswith("observation.")]
        if outside:
            raise ConfigError(f"train.env_overrides: {outside} change the environment, not only "
                              "what the agents observe; every method must be evaluated on the "
                              "same environment: put them in env: (or train_env: for training)")
        eval_env = load_env_config(env_cfg, train_cfg.env_overrides)
        train_env = load_env_config(eval_env, flatten(spec.train_env))
        check_name(method, train_cfg.model_dump(mode="json"), train_env.model_dump(mode="json"),
                   eval_env.model_dump(mode="json"), f"learned.{method}")
        runs.append(RunSpec(
            method=method, seed=seed, env=eval_env.model_dump(mode="json"),
            train=train_cfg.model_dump(mode="json"),
            train_env=train_env.model_dump(mode="json"), eval=spec.eval))
    return runs


def _pretrained_runs(spec: SweepSpec, method: str, env_cfg: EnvConfig,
                     base_dir: Path | None) -> list[RunSpec]:
    """One run per training folder of ``pretrained.METHOD``: its own TrainConfig and training
    env, evaluated on the sweep's env (with the observation options it was trained with)."""
    import yaml

    from mcec.algos.config import TrainConfig

    runs = []
    for entry in spec.pretrained[method]:
        path = Path(entry)
        if not path.is_absolute() and base_dir is not None:
            path = base_dir / path
        folder = path / "train" if (path / "train" / "config.yaml").is_file() else path
        cfg_file = folder / "config.yaml"
        if not cfg_file.is_file():
            raise ConfigError(f"pretrained.{method}: {entry}: no training folder (config.yaml "
                              "with train: and env:)")
        data = yaml.safe_load(cfg_file.read_text()) or {}
        if "train" not in data or "env" not in data:
            raise ConfigError(f"pretrained.{method}: {cfg_file} is not a training config")
        train_cfg = TrainConfig.model_validate(data["train"])
        eval_env = load_env_config(env_cfg, train_cfg.env_overrides)
        train = train_cfg.model_dump(mode="json")
        check_name(method, train, data["env"], eval_env.model_dump(mode="json"),
                   f"pretrained.{method}")
        runs.append(RunSpec(method=method, seed=train_cfg.seed,
                            env=eval_env.model_dump(mode="json"), train=train,
                            train_env=data["env"], eval=spec.eval,
                            pretrained=str(folder.resolve())))
    return runs


def _heuristic_run(spec: SweepSpec, method: str, env_cfg: EnvConfig,
                   ctl_point: Mapping[str, Any], eval_spec: EvalSpec,
                   tunings: list[Tuning]) -> RunSpec:
    """A heuristic's run; ``NAME-tuned`` plays NAME with the parameters of its tuning file."""
    from mcec.evaluation.harness import policy_params
    from mcec.experiments.names import heuristic_base
    from mcec.policies import make_policy

    base = heuristic_base(method)
    params = (tuned_params(tunings, method, env_cfg) if base != method
              else dict(spec.controllers.get(method, {})))
    prefix = f"{method}."
    params.update({k[len(prefix):]: v for k, v in ctl_point.items() if k.startswith(prefix)})
    try:
        policy = make_policy(base, **params)
    except ConfigError:
        raise
    except (TypeError, ValueError) as exc:
        raise ConfigError(f"controllers.{method}: {exc}") from None
    resolved = {**policy_params(policy), **params}
    return RunSpec(method=method, seed=None, env=env_cfg.model_dump(mode="json"),
                   controller=resolved, eval=eval_spec)


def expand(spec: SweepSpec, base_dir: Path | None = None) -> list[SweepRun]:
    """Every run of the sweep, each once (in the order grid point, method, seed), with the grid
    points it stands for."""
    tunings = load_tunings(spec, base_dir)
    check_methods(spec, tuned_methods(tunings))
    learned = set(learned_methods()) | set(spec.learned)
    preset = resolve_preset_path(spec.preset, base_dir)
    common_env = flatten(spec.env)
    by_id: dict[str, tuple[RunSpec, list[dict[str, Any]]]] = {}
    for point in grid_points(spec.grid):
        env_point, train_point, ctl_point = _split(point)
        where = f"grid point {point}" if point else "the sweep"
        base = (resolve_preset_path(env_point.pop("preset"), base_dir) if "preset" in env_point
                else preset)
        try:
            env_cfg = load_env_config(base, {**common_env, **env_point})
        except ConfigError as exc:
            raise ConfigError(f"{where}: {exc}") from None
        for method in spec.methods:
            try:
                if method in spec.pretrained:
                    runs = _pretrained_runs(spec, method, env_cfg, base_dir)
                elif method in learned:
                    runs = _learned_runs(spec, method, env_cfg, train_point)
                else:
                    runs = [_heuristic_run(spec, method, env_cfg, ctl_point, spec.eval, tunings)]
            except ConfigError as exc:
                raise ConfigError(f"{where}, method {method}: {exc}") from None
            for run in runs:
                entry = by_id.setdefault(run.run_id, (run, []))
                entry[1].append(point)
    return share_trainings([SweepRun(run, tuple(points)) for run, points in by_id.values()])


def share_trainings(runs: list[SweepRun]) -> list[SweepRun]:
    """Learned runs that differ only in their evaluation env (a grid over env keys with the
    training env fixed by ``train_env``) get one :attr:`RunSpec.shared_training`: trained once,
    evaluated on each env."""
    count: dict[str | None, int] = {}
    for r in runs:
        count[r.run.training_id] = count.get(r.run.training_id, 0) + 1
    out = []
    for r in runs:
        tid = r.run.training_id
        if tid is not None and count[tid] > 1 and r.run.pretrained is None:
            r = SweepRun(r.run.model_copy(update={"shared_training": tid}), r.points)
        out.append(r)
    return out
