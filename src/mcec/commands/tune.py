"""``mcec tune``: search a heuristic's parameters on training seeds and training layouts only.

Every candidate of the grid (``--param KEY=V1,V2,...``, the product over the keys each controller
has) plays training seeds 0 .. S-1 on training node maps 0 .. L-1; per controller the candidate
with the best mean ``--metric`` is kept. The tuning file (default runs/tune/PRESET-METRIC.yaml,
its table beside it as .csv) is what ``mcec evaluate --tuned FILE`` and a sweep's ``tuned:`` read:
they then play ``NAME-tuned`` beside the defaults, on held-out seeds and maps.
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from mcec.commands.common import add_env_args, overrides, plain, writable
from mcec.config import ConfigError
from mcec.config.loader import parse_value


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("tune", help="tune heuristics on training seeds and layouts",
                       description=plain(__doc__))
    p.add_argument("--controller", required=True,
                   help="a heuristic, or 'all' for every heuristic but the floors")
    p.add_argument("--param", action="append", default=[], metavar="KEY=V1,V2,...",
                   help="values to try for a controller parameter (repeatable)")
    p.add_argument("--metric", default="avg_residual_energy_j",
                   help="episode metric to optimise (default avg_residual_energy_j; dead_nodes, "
                        "collisions and uav_energy_spent_j are minimised, the rest maximised)")
    add_env_args(p)
    p.add_argument("--seeds", type=int, default=10, help="training seeds 0..S-1 (default 10)")
    p.add_argument("--layouts", type=int, default=5,
                   help="training node maps 0..L-1 (default 5; map 0 is the paper's)")
    p.add_argument("--episodes", type=int, default=1, help="episodes per seed (default 1)")
    p.add_argument("--out", type=Path, default=None, help="tuning file (YAML)")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.set_defaults(func=run)


def parse_grid(items: list[str]) -> dict[str, list[Any]]:
    """``["request_threshold=0.9,0.95"]`` -> ``{"request_threshold": [0.9, 0.95]}``."""
    grid: dict[str, list[Any]] = {}
    for item in items:
        key, sep, values = item.partition("=")
        key = key.strip()
        if not sep or not key or not values.strip():
            raise ConfigError(f"--param {item!r}: write KEY=V1,V2,...")
        if key in grid:
            raise ConfigError(f"--param {key}: given twice")
        vals = [parse_value(v.strip()) for v in values.split(",") if v.strip()]
        if len({repr(v) for v in vals}) != len(vals):
            raise ConfigError(f"--param {key}: repeated values")
        grid[key] = vals
    return grid


def run(args: argparse.Namespace) -> int:
    from rich.console import Console
    from rich.table import Table

    from mcec.config import load_env_config
    from mcec.evaluation.tuning import Tuning, direction, tune, write_tuning
    from mcec.policies.heuristics import BASELINES, FLOORS

    for flag in ("seeds", "layouts", "episodes"):
        if getattr(args, flag) < 1:
            raise ConfigError(f"--{flag} must be >= 1")
    if args.seeds > 10_000 or args.layouts > 1_000:
        raise ConfigError("--seeds is at most 10000 and --layouts at most 1000")
    env_over = overrides(args)
    cfg = load_env_config(args.preset, env_over)
    if args.controller == "all":
        names = [n for n in BASELINES if n not in FLOORS]
    else:
        from mcec.policies import registered

        if args.controller not in registered():
            raise ConfigError(f"--controller: unknown controller {args.controller!r}; known: "
                              f"{registered()}")
        names = [args.controller]
    out = args.out or Path("runs") / "tune" / f"{Path(str(args.preset)).stem}-{args.metric}.yaml"
    if out.is_dir():
        raise ConfigError(f"--out: {out} is a folder; name the tuning file (e.g. {out}/t.yaml)")
    writable(out.parent)
    grid = parse_grid(args.param)
    chosen, table = tune(names, grid, cfg, args.metric, args.seeds, args.layouts,
                         args.episodes, progress=not args.no_progress)
    tuning = Tuning(
        metric=args.metric, direction=direction(args.metric), preset=str(args.preset),
        overrides=env_over, env=cfg.model_dump(mode="json"), seeds=list(range(args.seeds)),
        layouts=list(range(args.layouts)) if cfg.scenario.layout == "fixed" else [],
        episodes=args.episodes, grid=grid, controllers=chosen,
        table=table.to_dict(orient="records"))
    write_tuning(out, tuning)
    console = Console(width=None if Console().is_terminal else 160)
    t = Table(title=f"tuning {args.metric} ({tuning.direction}) on {args.preset}: "
                    f"{args.seeds} training seeds x {max(1, len(tuning.layouts))} training maps")
    for col in ("controller", "params", "mean", "std", "n", "chosen"):
        t.add_column(col, justify="right" if col in ("mean", "std", "n") else "left")
    for r in table.itertuples():
        t.add_row(str(r.controller), str(r.params) + (f" ({r.note})" if r.note else ""),
                  f"{r.mean:.4g}", f"{r.std:.3g}", str(r.n), "*" if r.chosen else "")
    console.print(t)
    print(f"tuning file: {out}")
    return 0
