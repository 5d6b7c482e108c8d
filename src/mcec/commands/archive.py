"""``mcec archive SWEEP_DIR RESULTS_DIR``: copy a sweep folder's small files (manifests, run
specs, every evaluation file, training curves and summaries, final weights under about 1 MB) into
a folder to commit, e.g. results/NAME, from which ``mcec report`` rebuilds every figure and table.
Replay buffers, TensorBoard files and older checkpoints stay behind (mcec.experiments.archive)."""

from __future__ import annotations

import argparse
from pathlib import Path

from mcec.commands.common import plain, writable


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("archive", help="copy a sweep folder's small files for results/",
                       description=plain(__doc__))
    p.add_argument("folder", type=Path, help="sweep folder (runs/sweeps/NAME)")
    p.add_argument("out", type=Path, help="destination, e.g. results/NAME")
    p.add_argument("--max-weights-kb", type=int, default=1000,
                   help="keep a run's final checkpoint only below this size (default 1000 kB)")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from mcec.experiments.archive import archive

    files = archive(args.folder, writable(args.out), args.max_weights_kb * 1000)
    size = sum(f.stat().st_size for f in files)
    print(f"{len(files)} files, {size / 1e6:.2f} MB, in {args.out}")
    return 0
