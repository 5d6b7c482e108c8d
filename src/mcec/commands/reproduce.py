"""``mcec reproduce``: the paper's whole evaluation (section 5.2) in one command. Trains MADDPG
and IDDPG on several seeds, evaluates them and every heuristic on the same held-out seeds, and
builds the report (Figs. 2-6, Table 2 beside the paper's values, an animation, report.html).

Presets (configs/reproduce/): demo (about a minute, no training: the committed policies of
results/charge-kl-long-heldout beside every heuristic; make demo), smoke (about a minute on 2
cores: a check of the machinery, its learned methods untrained), quick (under half an hour),
paper (the Table 1 budget: 5000 episodes of 500 slots per run, hours). quick and paper play every
method on 5 held-out node maps too, with the tuned heuristics beside the defaults. Running the
same command again skips the runs that are done. See docs/reproduce.md.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

from mcec.commands.common import plain, writable
from mcec.commands.sweep import add_backend_args, printer, summarize


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("reproduce", help="train, evaluate and report the paper's comparison",
                       description=plain(__doc__))
    p.add_argument("--preset", default="smoke",
                   help="smoke | quick | paper, or a sweep file (default smoke)")
    p.add_argument("--seeds", type=int, default=None,
                   help="training seeds per learned method: 0 .. S-1 (default: the preset's)")
    p.add_argument("--eval-seeds", type=int, default=None,
                   help="held-out evaluation seeds (default: the preset's)")
    p.add_argument("--env", default=None, metavar="PRESET",
                   help="env preset instead of the preset's (e.g. stressed)")
    p.add_argument("--out", type=Path, default=None,
                   help="output folder (default runs/reproduce/PRESET[-ENV])")
    p.add_argument("--frames", type=int, default=60, help="frames of the animation (default 60)")
    add_backend_args(p)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from mcec.config import ConfigError
    from mcec.experiments import load_sweep, make_backend, reproduce_preset, run_sweep
    from mcec.report import build_report

    spec, base = load_sweep(reproduce_preset(args.preset))
    changes: dict[str, object] = {}
    if args.seeds is not None:
        if args.seeds < 1:
            raise ConfigError("--seeds must be >= 1")
        changes["seeds"] = tuple(range(args.seeds))
    if args.eval_seeds is not None:
        if args.eval_seeds < 1:
            raise ConfigError("--eval-seeds must be >= 1")
        changes["eval"] = spec.eval.model_copy(update={"seeds": args.eval_seeds})
    if args.env is not None:
        changes["preset"] = args.env
    if changes:  # re-validate through the model, not model_copy (which does not validate)
        spec = type(spec).model_validate({**spec.model_dump(), **changes})
    label = Path(args.preset).stem + (f"-{Path(args.env).stem}" if args.env else "")
    out = writable(args.out or Path("runs/reproduce") / label)
    backend = make_backend(args.backend, args.address, args.workers)
    t0 = time.perf_counter()
    result = run_sweep(spec, out, backend, on_outcome=printer(), base_dir=base)
    status = summarize(result)
    t1 = time.perf_counter()
    html = build_report(out, animation_frames=args.frames)
    t2 = time.perf_counter()
    print(f"report: {html}")
    print(f"wall time: runs {t1 - t0:.0f} s, report {t2 - t1:.0f} s, total {t2 - t0:.0f} s")
    return status
