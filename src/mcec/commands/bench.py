"""``mcec bench env``: agent-steps per second of the batched core and the PettingZoo adapter."""

from __future__ import annotations

import argparse


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("bench", help="benchmarks (see docs/performance.md)")
    p.add_argument("target", choices=["env"], help="what to measure")
    p.add_argument("--seconds", type=float, default=2.0, help="time per measurement")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from mcec.bench.env import main

    return main(seconds=args.seconds)
