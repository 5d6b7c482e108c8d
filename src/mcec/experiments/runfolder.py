"""The layout of a run folder and of a sweep folder, and atomic writes.

Sweep folder (``mcec sweep --out DIR``)::

    DIR/sweeps/NAME.yaml     manifest: the sweep file as loaded, and its runs with their points
    DIR/runs/RUN_ID/         one folder per run (below)
    DIR/trained/TRAINING_ID/ a training that several runs share (RunSpec.shared_training): its
                             train/ folder, and ``trained``, written once it is complete; each
                             such run's train/ is a symbolic link to it
    DIR/results.csv          the results index (:func:`mcec.experiments.load_results`), refreshed
                             after every sweep

Run folder ``RUN_ID`` = ``METHOD[-sSEED]-DIGEST`` (:attr:`RunSpec.run_id`)::

    run.yaml         the resolved RunSpec (method, seed, env, train, controller, eval)
    train/           the trainer's run folder (learned methods): config.yaml, metrics.csv,
                     eval.csv, checkpoints/, tb/, summary.json
    eval/            the harness's run folder: config.yaml, seeds.json, episodes.csv,
                     timeseries.csv, summary.csv, timings.json
    trajectory.npz   the first held-out episode: UAV positions and node energies per slot
    error.txt        the traceback of the last failed attempt
    done             JSON (wall times, versions); written atomically, last: a run is complete
                     if and only if this file exists
"""

from __future__ import annotations

import contextlib
import json
import os
from pathlib import Path
from typing import Any

RUNS_DIR = "runs"
SWEEPS_DIR = "sweeps"
RESULTS_CSV = "results.csv"
RUN_YAML = "run.yaml"
TRAIN_DIR = "train"
TRAINED_DIR = "trained"
TRAINED_MARKER = "trained"
EVAL_DIR = "eval"
TRAJECTORY = "trajectory.npz"
ERROR = "error.txt"
DONE = "done"


def atomic_write_text(path: Path, text: str) -> None:
    """Write a temporary file in the same folder, fsync it, ``os.replace`` it over ``path``,
    fsync the folder: a reader sees the old file or the whole new one, never a part."""
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    with tmp.open("w") as f:
        f.write(text)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)
    fd = os.open(path.parent, os.O_RDONLY)
    try:
        with contextlib.suppress(OSError):  # some file systems cannot fsync a folder
            os.fsync(fd)
    finally:
        os.close(fd)


def is_done(run_dir: Path) -> bool:
    return (run_dir / DONE).is_file()


def write_done(run_dir: Path, info: dict[str, Any]) -> None:
    atomic_write_text(run_dir / DONE, json.dumps(info, indent=2, sort_keys=True) + "\n")


def read_done(run_dir: Path) -> dict[str, Any]:
    try:
        data = json.loads((run_dir / DONE).read_text())
    except (OSError, ValueError):
        return {}
    return data if isinstance(data, dict) else {}


def run_status(run_dir: Path) -> str:
    """``done``, ``failed`` (an error.txt and no done marker) or ``incomplete``."""
    if is_done(run_dir):
        return "done"
    if (run_dir / ERROR).is_file():
        return "failed"
    return "incomplete"
