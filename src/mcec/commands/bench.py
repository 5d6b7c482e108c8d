"""``mcec bench env``: agent-steps per second of the batched core and the PettingZoo adapter.
``mcec bench train``: training updates per second, batched against a per-agent loop, and GFLOP/s.
Each figure is printed as a ratio against a reference measured in the same run, since absolute
times drift from machine to machine (docs/performance.md)."""

from __future__ import annotations

import argparse

from mcec.commands.common import plain


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("bench", help="benchmarks (see docs/performance.md)",
                       description=plain(__doc__))
    p.add_argument("target", choices=["env", "train"], help="what to measure")
    p.add_argument("--seconds", type=float, default=2.0, help="time per measurement")
    p.add_argument("--threads", type=int, default=1, help="torch threads (bench train)")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from mcec.config import ConfigError

    if not args.seconds > 0:
        raise ConfigError(f"--seconds must be > 0, got {args.seconds}")
    if args.threads < 1:
        raise ConfigError(f"--threads must be >= 1, got {args.threads}")
    if args.target == "train":
        from mcec.bench.train import main as train_main

        return train_main(seconds=args.seconds, threads=args.threads)
    from mcec.bench.env import main

    return main(seconds=args.seconds)
