"""Rename a sweep folder's run folders to the run ids of the current code.

A run's id is a digest of its resolved spec (``run.yaml``). When the identity rule changes
(a field joins ``mcec.experiments.spec.IDENTITY_NEUTRAL``), a folder written between the field's
arrival and that change carries the field in its ``run.yaml`` and its old id in its name, and the
next ``mcec sweep`` would redo it. This renames each such run folder to the id its own
``run.yaml`` has now; the spec, and so the run, is unchanged. Runs that share a training
(``trained/``, transfer sweeps) are listed and left alone: their folders link to it by name.

    .venv/bin/python scripts/reid_runs.py runs/sweeps/NAME            # show what would change
    .venv/bin/python scripts/reid_runs.py runs/sweeps/NAME --apply    # rename

Afterwards run ``mcec sweep FILE`` once: it finds every run done and rewrites the manifest and
``results.csv`` with the new ids.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import yaml

from mcec.experiments import runfolder as rf
from mcec.experiments.spec import RunSpec


def renames(sweep_dir: Path) -> tuple[list[tuple[Path, Path]], list[Path]]:
    """(old, new) run folders to rename, and run folders that share a training (skipped)."""
    moves, shared = [], []
    for run_dir in sorted((sweep_dir / rf.RUNS_DIR).iterdir()):
        spec_file = run_dir / rf.RUN_YAML
        if not spec_file.is_file():
            continue
        spec = RunSpec.model_validate(yaml.safe_load(spec_file.read_text()))
        if spec.run_id == run_dir.name:
            continue
        if spec.shared_training is not None:
            shared.append(run_dir)
            continue
        moves.append((run_dir, run_dir.with_name(spec.run_id)))
    return moves, shared


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("sweep_dir", type=Path)
    ap.add_argument("--apply", action="store_true", help="rename (default: only list)")
    args = ap.parse_args()
    if not (args.sweep_dir / rf.RUNS_DIR).is_dir():
        print(f"{args.sweep_dir}: not a sweep folder (no {rf.RUNS_DIR}/)")
        return 2
    moves, shared = renames(args.sweep_dir)
    for old, new in moves:
        if new.exists():
            print(f"{old.name}: {new.name} exists already, left alone")
            continue
        print(f"{old.name} -> {new.name}")
        if args.apply:
            old.rename(new)
    for run_dir in shared:
        print(f"{run_dir.name}: shares a training, left alone (run the sweep again to redo it)")
    if not moves:
        print("every run folder has its current id")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
