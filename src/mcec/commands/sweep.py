"""``mcec sweep FILE``: run every run of a sweep file that is not done yet, on a local process
pool (default) or Ray; a failed run is reported and the others go on. See docs/reproduce.md.

Exit status: 0 when every run is done, 1 when some failed (their errors are listed), 2 for an
invalid sweep file.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path
from typing import Any

from mcec.commands.common import plain, writable


def add_backend_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--backend", choices=["local", "ray", "serial"], default="local",
                   help="local: a process pool on this machine (default); ray: Ray tasks "
                   "(pip install 'mcec[ray]'); serial: in this process")
    p.add_argument("--address", default=None,
                   help="Ray cluster address (auto, HOST:PORT, ray://HOST:10001); default: "
                   "start a local Ray")
    p.add_argument("--workers", type=int, default=None,
                   help="local backend: worker processes (default: all cores)")


def add_parser(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("sweep", help="run a sweep file (grid x methods x seeds)",
                       description=plain(__doc__))
    p.add_argument("file", help="sweep file, or the name of one in configs/sweeps/")
    p.add_argument("--out", type=Path, default=None,
                   help="sweep folder (default runs/sweeps/NAME)")
    add_backend_args(p)
    p.add_argument("--list", action="store_true", help="list the runs and their status, run none")
    p.set_defaults(func=run)


def printer(stream: Any = None) -> Any:
    """``on_outcome`` callback: one line per finished run."""
    stream = stream or sys.stdout
    t0 = time.perf_counter()

    def show(o: Any, k: int, total: int) -> None:
        width = len(str(total))
        head = f"[{k:>{width}}/{total}] {o.status:<7} {o.run_id}"
        if o.status == "done":
            m = o.metrics
            head += (f"  {o.wall_s:6.1f} s  reward {m.get('episode_reward', float('nan')):.4g}"
                     f"  survival {100 * m.get('survival_rate', float('nan')):.1f}%")
        elif o.status == "failed":
            head += f"  {o.error}"
        print(f"{head}  (+{time.perf_counter() - t0:.0f} s)", file=stream, flush=True)

    return show


def summarize(result: Any, stream: Any = None) -> int:
    """Print the sweep's totals and failures; the exit status."""
    stream = stream or sys.stdout
    print(f"{result.spec.name}: {result.count('done')} done, {result.count('skipped')} skipped "
          f"(already done), {result.count('failed')} failed; folder {result.out}", file=stream)
    for o in result.failed:
        trace = Path(result.out) / "runs" / o.run_id / "error.txt"
        where = f" (traceback in {trace})" if trace.is_file() else ""  # none for a locked folder
        print(f"  FAILED {o.run_id}: {o.error}{where}", file=stream)
    return 1 if result.failed else 0


def run(args: argparse.Namespace) -> int:
    from mcec.experiments import expand, load_sweep, make_backend, run_sweep, sweep_file
    from mcec.experiments.runfolder import RUNS_DIR, run_status

    spec, base = load_sweep(sweep_file(args.file))
    out = args.out or Path("runs/sweeps") / spec.name
    if not args.list:
        writable(out)
    if args.list:
        for r in expand(spec, base):
            d = out / RUNS_DIR / r.run.run_id
            status = run_status(d) if d.exists() else "pending"
            print(f"{status:<10} {r.run.run_id}  {r.points if r.points != ({},) else ''}")
        return 0
    backend = make_backend(args.backend, args.address, args.workers)
    result = run_sweep(spec, out, backend, on_outcome=printer(), base_dir=base)
    return summarize(result)
