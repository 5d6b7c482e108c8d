"""Folders that ``mcec evaluate`` and ``mcec train`` write, read as runs of the results index.

A sweep's run folder has a ``run.yaml``; the other folders mcec writes do not, and are adopted
here so that ``mcec report`` reads every one of them:

- an **evaluation folder** (``mcec evaluate``: ``config.yaml`` with ``env`` and ``evaluation``,
  ``episodes.csv``) gives one run per controller it played, its episodes filtered by the
  ``controller`` column;
- a **training folder** (``mcec train``: ``config.yaml`` with ``train`` and ``env``,
  ``metrics.csv``) gives one learned run with its training curves and no held-out evaluation.

Each row carries ``eval_dir`` (where ``episodes.csv`` lies, or None), ``train_dir`` (the
trainer's folder, or None) and ``controller`` (the rows of ``episodes.csv`` that are this run's),
and :func:`spec_of` gives the run's ``run.yaml``-like dict.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pandas as pd
import yaml

CONFIG = "config.yaml"


def _config(folder: Path) -> dict[str, Any]:
    path = folder / CONFIG
    if not path.is_file():
        return {}
    data = yaml.safe_load(path.read_text())
    return data if isinstance(data, dict) else {}


def is_eval_folder(folder: Path) -> bool:
    return (folder / "episodes.csv").is_file() and "evaluation" in _config(folder)


def is_train_folder(folder: Path) -> bool:
    cfg = _config(folder)
    return (folder / "metrics.csv").is_file() and "train" in cfg and "env" in cfg


def spec_of(row: dict[str, Any] | pd.Series) -> dict[str, Any]:
    """The ``run.yaml``-like dict of an adopted run: method, seed, env, train / controller,
    eval."""
    folder = Path(str(row["path"]))
    cfg = _config(folder)
    if row.get("kind") == "learned" and row.get("train_dir") is not None \
            and not isinstance(row.get("train_dir"), float):
        train = cfg["train"]
        return {"method": train.get("algo"), "seed": train.get("seed"), "env": cfg["env"],
                "train": train, "train_env": cfg["env"], "eval": {}}
    ev = cfg.get("evaluation", {})
    name = str(row["controller"])
    learned = row.get("kind") == "learned"  # a policy evaluated from a checkpoint, untrained here
    return {"method": name, "seed": 0 if learned else None, "env": cfg["env"],
            "controller": None if learned else ev.get("controllers", {}).get(name),
            "eval": {"seeds": ev.get("num_seeds"), "episodes": ev.get("episodes_per_seed"),
                     "layouts": len(ev.get("heldout_layouts") or [])}}


def adopt(folder: Path) -> list[dict[str, Any]]:
    """Index rows (without the metric columns) of an evaluation or training folder; [] for
    any other folder."""
    from mcec.experiments.names import heuristic_base, heuristic_name, method_name
    from mcec.policies import registered

    if is_eval_folder(folder):
        ev = _config(folder)["evaluation"]
        rows = []
        for name in ev.get("controllers", {}):
            heuristic = heuristic_base(name) in registered()
            rows.append({"run_id": f"{folder.name}/{name}", "path": str(folder),
                         "status": "done", "method": name,
                         "label": heuristic_name(name, ev["controllers"][name]) if heuristic
                         else name, "kind": "heuristic" if heuristic else "learned",
                         "seed": None if heuristic else 0, "eval_dir": str(folder),
                         "train_dir": None, "controller": name, "error": None})
        return rows
    if is_train_folder(folder):
        cfg = _config(folder)
        train = cfg["train"]
        return [{"run_id": folder.name, "path": str(folder),
                 "status": "done" if (folder / "summary.json").is_file() else "incomplete",
                 "method": train.get("algo"), "label": method_name(train, cfg["env"], cfg["env"]),
                 "kind": "learned", "seed": train.get("seed"), "eval_dir": None,
                 "train_dir": str(folder), "controller": None, "error": None}]
    return []
