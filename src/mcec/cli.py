"""The mcec command: simulate, evaluate, tune, train, sweep and report (mcec COMMAND --help).

A thin layer over the Python API: each subcommand lives in ``mcec.commands.<name>`` and exposes
``add_parser(subparsers)``, which sets ``func``."""

from __future__ import annotations

import argparse
import importlib
import os
import sys

from mcec.config import ConfigError
from mcec.version import __version__

COMMANDS = ("demo", "bench", "evaluate", "tune", "train", "sweep", "reproduce", "report",
            "archive")


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="mcec", description=__doc__.splitlines()[0])
    parser.add_argument("--version", action="version", version=f"mcec {__version__}")
    sub = parser.add_subparsers(dest="command", required=True)
    for name in COMMANDS:
        importlib.import_module(f"mcec.commands.{name}").add_parser(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        code = int(args.func(args) or 0)
        sys.stdout.flush()
        return code
    except ConfigError as exc:
        print(f"mcec: {exc}", file=sys.stderr)
        return 2
    except BrokenPipeError:
        # The reader went away (``mcec sweep --list | head``): stop quietly, as Unix tools do,
        # and keep the interpreter's final flush of stdout from raising again.
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return 141


if __name__ == "__main__":
    raise SystemExit(main())
