"""The MADDPG update of this checkout against the same update of another revision, in one run.

Both learners (and the benchmark's per-agent loop) are timed in turns of 0.1 s
(:func:`mcec.bench.timing.rates`) on the benchmark's settings (`mcec bench train`: M = 3, batch
256, 64x64 networks, one torch thread, a 20,000-transition buffer of random transitions), so a
change to the update is measured as a ratio that the host's load does not move.

    git worktree add /tmp/mcec-old <revision>
    .venv/bin/python scripts/ab_update.py --old /tmp/mcec-old/src [--seconds 4] [--repeat 2]
"""

from __future__ import annotations

import argparse
import importlib
import sys
from pathlib import Path
from types import ModuleType

import torch


def _learner_module(src: Path) -> ModuleType:
    """``mcec.algos.learner`` imported from ``src``, with its own copy of the package."""
    saved = {k: sys.modules.pop(k) for k in list(sys.modules) if k.split(".")[0] == "mcec"}
    sys.path.insert(0, str(src))
    try:
        return importlib.import_module("mcec.algos.learner")
    finally:
        sys.path.remove(str(src))
        for k in [k for k in sys.modules if k.split(".")[0] == "mcec"]:
            sys.modules[f"_old_{k}"] = sys.modules.pop(k)
        sys.modules.update(saved)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--old", type=Path, required=True, help="the other revision's src folder")
    ap.add_argument("--seconds", type=float, default=4.0)
    ap.add_argument("--repeat", type=int, default=1)
    args = ap.parse_args()
    if not (args.old / "mcec" / "algos" / "learner.py").is_file():
        ap.error(f"--old {args.old}: no mcec/algos/learner.py under it")
    old = _learner_module(args.old.resolve())
    from mcec.algos.config import TrainConfig
    from mcec.algos.learner import Learner
    from mcec.algos.threads import configure_threads
    from mcec.bench.timing import rates
    from mcec.bench.train import PAPER_SPEC, LoopMADDPG, random_buffer

    configure_threads(1)
    cfg = TrainConfig()
    gen = torch.Generator().manual_seed(0)
    buf = random_buffer(PAPER_SPEC, 20_000, gen)
    w = cfg.batch_size
    before = old.Learner(old.TrainConfig(), PAPER_SPEC, torch.Generator().manual_seed(1))
    after = Learner(cfg, PAPER_SPEC, torch.Generator().manual_seed(1))
    loop = LoopMADDPG(cfg, PAPER_SPEC, shared_targets=False)
    print(f"updates/s in turns, {args.seconds} s each; old: {args.old}")
    for _ in range(args.repeat):
        r = rates({"old": lambda: before.update(buf.sample(w, gen)),
                   "new": lambda: after.update(buf.sample(w, gen)),
                   "loop": lambda: loop.update(buf.sample(w, gen))}, args.seconds)
        print(f"  old {r['old']:6.1f}  new {r['new']:6.1f}  loop {r['loop']:5.1f}  "
              f"new/old {r['new'] / r['old']:.3f}  old/loop {r['old'] / r['loop']:.2f}  "
              f"new/loop {r['new'] / r['loop']:.2f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
