"""``mcec report FOLDER``: rebuild every figure and table of a run or sweep folder from its files
alone (no training, no simulation): report.md, a self-contained report.html, PNG and PDF figures,
CSV tables. See docs/reproduce.md."""

from __future__ import annotations

import argparse
from pathlib import Path

from mcec.commands.common import plain, writable


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("report", help="build the report of a run or sweep folder from its files",
                       description=plain(__doc__))
    p.add_argument("folder", type=Path, help="a sweep folder (mcec sweep/reproduce --out) or a "
                   "run folder")
    p.add_argument("--out", type=Path, default=None, help="report folder (default FOLDER/report)")
    p.add_argument("--frames", type=int, default=60,
                   help="frames of the animation GIF (0: none; default 60)")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from mcec.config import ConfigError
    from mcec.report import build_report

    if not args.folder.is_dir():
        raise ConfigError(f"{args.folder}: not a folder")
    if args.frames < 0:
        raise ConfigError("--frames must be >= 0")
    if args.out is not None:
        writable(args.out)
    path = build_report(args.folder, args.out, animation_frames=args.frames)
    print(f"report: {path} (and report.md, figures, tables in {path.parent})")
    return 0
