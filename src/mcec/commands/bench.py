"""``mcec bench env``: agent-steps per second of the batched core and the PettingZoo adapter.
``mcec bench train``: training updates per second, batched against a per-agent loop, and GFLOP/s;
with ``--against torchrl``, mcec beside TorchRL (MADDPG updates, the env wrapper, MAPPO's loop).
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
    p.add_argument("--against", choices=["torchrl"], default=None,
                   help="bench train: measure beside TorchRL (needs mcec[torchrl])")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from mcec.config import ConfigError

    if not args.seconds > 0:
        raise ConfigError(f"--seconds must be > 0, got {args.seconds}")
    if args.threads < 1:
        raise ConfigError(f"--threads must be >= 1, got {args.threads}")
    if args.against is not None and args.target != "train":
        raise ConfigError("--against: only with bench train")
    if args.target == "train" and args.against == "torchrl":
        from mcec.algos.ppo_config import require_torchrl

        require_torchrl("bench train --against torchrl")
        from mcec.bench.torchrl import main as torchrl_main

        return torchrl_main(seconds=args.seconds, threads=args.threads)
    if args.target == "train":
        from mcec.bench.train import main as train_main

        return train_main(seconds=args.seconds, threads=args.threads)
    from mcec.bench.env import main

    return main(seconds=args.seconds)
