"""The run folder's metrics: CSV files (one row per episode, one per evaluation) and TensorBoard.

On resume, rows and events past the checkpoint's episode count are dropped, so a resumed run's
files equal those of the same run done in one go.
"""

from __future__ import annotations

import csv
from pathlib import Path
from typing import Any

METRICS_CSV = "metrics.csv"
EVAL_CSV = "eval.csv"


def metrics_file(run_dir: Path) -> Path | None:
    """A training folder's per-episode log: ``metrics.csv``, or ``metrics.csv.gz`` as ``mcec
    archive`` writes it; None when it has neither."""
    for name in (METRICS_CSV, f"{METRICS_CSV}.gz"):
        if (run_dir / name).is_file():
            return run_dir / name
    return None


def _truncate_csv(path: Path, max_episode: int) -> None:
    """Keep the header and the whole rows whose ``episode`` is at most ``max_episode``."""
    if not path.exists():
        return
    with path.open(newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        return
    col = rows[0].index("episode")

    def whole(r: list[str]) -> bool:  # a row cut short by a crash or a full disk is dropped
        if len(r) != len(rows[0]):
            return False
        try:
            return float(r[col]) <= max_episode
        except ValueError:
            return False

    kept = [rows[0]] + [r for r in rows[1:] if whole(r)]
    tmp = path.with_suffix(".csv.tmp")
    with tmp.open("w", newline="") as f:
        csv.writer(f).writerows(kept)
    tmp.replace(path)

DIAGNOSTICS = ("energy_delivered_j", "charging_slot_fraction", "needy_distance_m")
"""Episode metrics that say whether a policy charges at all (docs/training.md, 'Diagnostics'),
logged to TensorBoard beside the headline ones; metrics.csv and eval.csv hold every metric."""


class CsvLog:
    """Append-only CSV whose columns are fixed by the first row (or the existing header)."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self.columns: list[str] | None = None
        if path.exists() and path.stat().st_size > 0:
            with path.open(newline="") as f:
                self.columns = next(csv.reader(f), None)

    def write(self, rows: list[dict[str, Any]]) -> None:
        if not rows:
            return
        new = self.columns is None
        if self.columns is None:
            self.columns = list(rows[0])
        with self.path.open("a", newline="") as f:
            w = csv.DictWriter(f, self.columns, extrasaction="ignore", restval="")
            if new:
                w.writeheader()
            w.writerows(rows)


class RunLogger:
    """Writes ``metrics.csv``, ``eval.csv`` and ``tb/`` event files in a run folder."""

    def __init__(self, run_dir: Path, tensorboard: bool, resume_episode: int | None = None) -> None:
        run_dir.mkdir(parents=True, exist_ok=True)
        if resume_episode is not None:
            for name in (METRICS_CSV, EVAL_CSV):
                _truncate_csv(run_dir / name, resume_episode)
        self.metrics = CsvLog(run_dir / METRICS_CSV)
        self.evals = CsvLog(run_dir / EVAL_CSV)
        self.tb: Any = None
        if tensorboard:
            from torch.utils.tensorboard import SummaryWriter

            purge = None if resume_episode is None else resume_episode + 1
            self.tb = SummaryWriter(str(run_dir / "tb"), purge_step=purge)

    def episodes(self, rows: list[dict[str, Any]], round_stats: dict[str, float]) -> None:
        """Per-episode rows (each with an ``episode`` number) and the round's learner stats."""
        self.metrics.write(rows)
        if self.tb is None or not rows:
            return
        for row in rows:
            for key in ("episode_reward", "survival_rate", "avg_residual_energy_j",
                        "dead_nodes", "collisions", *DIAGNOSTICS):
                if key in row:
                    self.tb.add_scalar(f"train/{key}", row[key], int(row["episode"]))
        last = int(rows[-1]["episode"])
        for key, value in round_stats.items():
            self.tb.add_scalar(f"learner/{key}", value, last)

    def evaluation(self, row: dict[str, Any]) -> None:
        self.evals.write([row])
        if self.tb is not None:
            for key in ("episode_reward", "survival_rate", "avg_residual_energy_j", "dead_nodes",
                        *DIAGNOSTICS, "q_eval", "return_eval", "q_gap"):
                if key in row:
                    self.tb.add_scalar(f"eval/{key}", row[key], int(row["episode"]))

    def flush(self) -> None:
        if self.tb is not None:
            self.tb.flush()

    def close(self) -> None:
        if self.tb is not None:
            self.tb.close()
