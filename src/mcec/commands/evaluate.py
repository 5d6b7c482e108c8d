"""``mcec evaluate``: run controllers on the fixed evaluation seeds, print the Table 2 comparison,
write a run folder (see :mod:`mcec.evaluation.runfolder`).

``--set`` takes environment keys (``scenario.num_nodes=80``) and controller parameters:
``controller.KEY=VALUE`` sets KEY of the controller (with ``--controller all``: of every controller
that has KEY), ``controller.NAME.KEY=VALUE`` of controller NAME only.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from mcec.commands.common import (
    PREFIX,
    add_env_args,
    controller_kwargs,
    overrides,
    plain,
    split_overrides,
    writable,
)
from mcec.config import ConfigError


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("evaluate", help="evaluate controllers on the evaluation seeds",
                       description=plain(__doc__))
    who = p.add_mutually_exclusive_group(required=True)
    who.add_argument("--controller", help="registered controller, or 'all' for every heuristic")
    who.add_argument("--policy", type=Path, metavar="RUN_OR_CHECKPOINT",
                     help="a trained policy: run folder or checkpoint (mcec.algos.policy)")
    add_env_args(p)
    p.add_argument("--seeds", type=int, default=10,
                   help="number of evaluation seeds 1_000_000, 1_000_001, ... (default 10)")
    p.add_argument("--layouts", type=int, default=0,
                   help="play every seed on this many held-out node maps (layout seeds "
                        "1_000_000, ...) instead of the config's own map (default 0: the "
                        "config's map)")
    p.add_argument("--tuned", type=Path, default=None, metavar="FILE",
                   help="a tuning file of mcec tune: also play NAME-tuned, with the parameters "
                        "it chose, for each of its controllers in this run (with --policy: "
                        "all of them, on the same episodes)")
    p.add_argument("--episodes", type=int, default=1,
                   help="consecutive episodes per seed (default 1)")
    p.add_argument("--timeseries-episodes", type=int, default=1,
                   help="first episodes of each seed recorded slot by slot (default 1)")
    p.add_argument("--out", type=Path, default=None,
                   help="run folder (default runs/evaluate/<controller>)")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.set_defaults(func=run)


def _load_trained(path: Path, cfg: Any) -> Any:
    try:
        from mcec.algos.policy import load_policy
    except ModuleNotFoundError as exc:
        if exc.name not in ("mcec.algos", "mcec.algos.policy"):
            raise
        raise ConfigError(
            "--policy needs mcec.algos.policy.load_policy (the trainers' package), which this "
            "installation lacks; evaluate a heuristic with --controller instead"
        ) from None
    return load_policy(path, cfg)


def tuned_policies(path: Path, cfg: Any, names: list[str] | None) -> list[tuple[str, Any]]:
    """(NAME-tuned, policy) for each controller of the tuning file (of ``names`` only, when
    given); refuses a file tuned on another environment."""
    from mcec.evaluation.tuning import check_env, load_tuning
    from mcec.policies import make_policy

    tuning = load_tuning(path)
    check_env(tuning, cfg, f"--tuned {path}")
    chosen = [n for n in tuning.controllers if names is None or n in names]
    if not chosen:
        raise ConfigError(f"--tuned {path}: tunes {sorted(tuning.controllers)}, none of "
                          f"{names}")
    return [(tuning.method(n), make_policy(n, **tuning.controllers[n])) for n in chosen]


def run(args: argparse.Namespace) -> int:
    from rich.console import Console

    from mcec.config import load_env_config
    from mcec.evaluation import eval_seeds, evaluate_layouts, heldout_layouts, write_run
    from mcec.evaluation.metrics import tables
    from mcec.policies import make_policy
    from mcec.policies.heuristics import BASELINES

    if args.seeds < 1 or args.episodes < 1 or args.timeseries_episodes < 0 or args.layouts < 0:
        raise ConfigError("--seeds and --episodes must be >= 1, --timeseries-episodes and "
                          "--layouts >= 0")
    if args.seeds > 100_000 or args.episodes > 10_000 or args.layouts > 1_000:
        raise ConfigError("--seeds is at most 100000, --episodes 10000 and --layouts 1000 (the "
                          "held-out ranges; split a larger evaluation)")
    env_over, ctl = split_overrides(overrides(args))
    cfg = load_env_config(args.preset, env_over)
    seeds = eval_seeds(args.seeds)
    layouts = heldout_layouts(args.layouts)
    if args.policy is not None:
        if ctl:
            raise ConfigError(f"{PREFIX}* overrides apply to --controller, not --policy")
        policies = [_load_trained(args.policy, cfg)]
        label = args.policy.stem or "policy"
    else:
        names = list(BASELINES) if args.controller == "all" else [args.controller]
        kwargs = controller_kwargs(names, ctl)
        try:
            policies = [make_policy(n, **kwargs[n]) for n in names]
        except ConfigError:
            raise
        except ValueError as exc:  # an unknown name, with the registry's suggestion
            raise ConfigError(str(exc)) from None
        except TypeError as exc:  # a controller without a config model got an unknown argument
            raise ConfigError(f"{PREFIX}*: {exc}") from None
        label = args.controller
    out = writable(args.out or Path("runs") / "evaluate" / label)
    named = [(str(pol.name), pol) for pol in policies]
    if args.tuned is not None:
        wanted = None if args.policy is not None or args.controller == "all" else names
        named += tuned_policies(args.tuned, cfg, wanted)
    results = []
    for i, (name, pol) in enumerate(named):
        desc = f"[{i + 1}/{len(named)}] {name}"
        res = evaluate_layouts(pol, cfg, seeds, layouts, args.episodes,
                               args.timeseries_episodes, include_fixed=not layouts,
                               progress=not args.no_progress, desc=desc)
        res.controller = name
        res.episodes["controller"] = name
        res.timeseries["controller"] = name
        results.append(res)
    summary = write_run(out, results, cfg, seeds, args.episodes, settings={
        "preset": str(args.preset), "overrides": env_over, "controller_overrides": ctl,
        "timeseries_episodes": args.timeseries_episodes}, layouts=layouts)
    console = Console()
    if not console.is_terminal:  # a file or pipe: do not wrap the table at 80 columns
        console = Console(width=200)
    where = f"{args.layouts} held-out layouts x " if layouts else ""
    title = f"{label} on {args.preset}, {where}{args.seeds} seeds x {args.episodes} episodes"
    for t in tables(summary, title):
        console.print(t)
    for r in results:
        extra = "".join(f", {k} {v:.2f}" if k.endswith("_s") else f", {k} {v:.0f}"
                        for k, v in r.policy_timings.items())
        print(f"{r.controller}: {r.wall_s:.1f} s (decisions {r.decide_s:.1f} s, "
              f"simulator {r.step_s:.1f} s{extra})", file=sys.stderr)
    print(f"run folder: {out}")
    return 0
