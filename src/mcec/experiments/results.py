"""The results index: every run folder under a folder as one pandas DataFrame, read from the
files alone.

``load_results(folder)`` has one row per (sweep, run, grid point) membership (a run shared by
several grid points or sweeps appears once for each; a run folder outside any sweep manifest
appears once with ``sweep`` empty). Columns:

    sweep, run_id, path, status (done / failed / incomplete), method, label (the name that
    says what was run, :mod:`mcec.experiments.names`), kind (learned /
    heuristic), seed (training seed; empty for heuristics), one column per grid key of the
    sweep (its value at the point), wall_s, train_s, eval_s, n_episodes, error (first line),
    and for every episode metric M of mcec.sim.core.EPISODE_METRICS the mean over the run's
    held-out episodes as ``M`` and their sample std as ``M_std`` (held-out layouts where the
    run played them, ``layouts`` says which; ``M_fixed``: the mean on the configuration's own
    layout beside them).
"""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pandas as pd
import yaml

from mcec.experiments import runfolder as rf


def find_run_dirs(folder: str | Path) -> list[Path]:
    """``folder`` itself if it is a run folder, else every run folder below it (sorted)."""
    root = Path(folder)
    if (root / rf.RUN_YAML).is_file():
        return [root]
    return sorted(p.parent for p in root.rglob(rf.RUN_YAML))


def load_manifests(folder: str | Path) -> list[dict[str, Any]]:
    """The sweep manifests (``sweeps/NAME.yaml``) of a sweep folder; for a folder that holds
    several sweep folders (``runs/reproduce/{smoke,quick}``), those of each of them.

    Each manifest gets ``_folder`` (its sweep folder) and ``_key``: its name, prefixed by the
    sweep folder's path relative to ``folder`` when nested (names may repeat across folders).
    """
    root = Path(folder)
    files = sorted((root / rf.SWEEPS_DIR).glob("*.yaml"))
    if not files:
        files = sorted(p for p in root.rglob(f"{rf.SWEEPS_DIR}/*.yaml")
                       if (p.parent.parent / rf.RUNS_DIR).is_dir())
    out = []
    for p in files:
        man = yaml.safe_load(p.read_text()) or {}
        sweep_dir = p.parent.parent
        rel = sweep_dir.relative_to(root).as_posix()
        man["_folder"] = str(sweep_dir.resolve())
        man["_key"] = str(man.get("name")) if rel == "." else f"{rel}/{man.get('name')}"
        out.append(man)
    return out


def _label(spec: dict[str, Any]) -> str:
    from mcec.experiments.names import run_label

    try:
        return run_label(spec)
    except (KeyError, TypeError, ValueError):  # a run.yaml of another version: use its method
        return str(spec.get("method"))


def read_run(run_dir: Path) -> dict[str, Any]:
    """One run folder's row of the index (without sweep and grid columns)."""
    spec = yaml.safe_load((run_dir / rf.RUN_YAML).read_text()) or {}
    done = rf.read_done(run_dir)
    row: dict[str, Any] = {
        "run_id": run_dir.name, "path": str(run_dir), "status": rf.run_status(run_dir),
        "method": spec.get("method"), "label": _label(spec),
        "kind": "learned" if spec.get("train") is not None else "heuristic",
        "seed": spec.get("seed"), "wall_s": done.get("wall_s"), "train_s": done.get("train_s"),
        "eval_s": done.get("eval_s"), "error": None, "eval_dir": str(run_dir / rf.EVAL_DIR),
        "train_dir": str(run_dir / rf.TRAIN_DIR) if (run_dir / rf.TRAIN_DIR).is_dir() else None,
        "controller": None,
    }
    err = run_dir / rf.ERROR
    if row["status"] == "failed":
        lines = [ln for ln in err.read_text().strip().splitlines() if ln.strip()]
        row["error"] = lines[-1] if lines else "failed"
    return _with_metrics(row)


def _with_metrics(row: dict[str, Any]) -> dict[str, Any]:
    """Add the episode-metric means of a done run (its rows of ``eval_dir/episodes.csv``)."""
    episodes = Path(str(row["eval_dir"])) / "episodes.csv" if row.get("eval_dir") else None
    if row["status"] != "done" or episodes is None or not episodes.is_file():
        return row
    from mcec.evaluation.runfolder import fixed_episodes, primary_episodes
    from mcec.sim.core import EPISODE_METRICS

    all_df = pd.read_csv(episodes)
    if row.get("controller") is not None:
        all_df = all_df[all_df["controller"] == row["controller"]]
    df = primary_episodes(all_df)
    fixed = fixed_episodes(all_df)
    row["n_episodes"] = len(df)
    row["layouts"] = ("heldout" if "layout_set" in df and (df["layout_set"] == "heldout").any()
                      else "fixed")
    for m in EPISODE_METRICS:
        if m in df:
            row[m] = float(df[m].mean())
            row[f"{m}_std"] = float(df[m].std(ddof=1)) if len(df) > 1 else float("nan")
            if fixed is not None:
                row[f"{m}_fixed"] = float(fixed[m].mean())
    return row


def _memberships(folder: Path, rows: dict[str, dict[str, Any]]) -> Iterator[dict[str, Any]]:
    """Index rows per manifest membership; ``rows`` is keyed by the resolved run folder."""
    manifests = load_manifests(folder)
    for man in manifests:
        runs_dir = Path(man["_folder"]) / rf.RUNS_DIR
        for entry in man.get("runs", []):
            key = str(runs_dir / entry["run_id"])
            if key not in rows:
                continue  # listed but never started
            for point in entry.get("points") or [{}]:
                yield {"sweep": man["_key"], **rows[key], **point}
    if not manifests:
        for row in rows.values():
            yield {"sweep": None, **row}


def load_results(folder: str | Path) -> pd.DataFrame:
    """The results index of a sweep folder or a run folder (see the module doc).

    Where there are manifests, only the runs they list are included, so the folders of an
    earlier version of a sweep file do not mix in; ``sweep`` is the manifest's ``_key``.
    """
    root = Path(folder)
    rows = {str(d.resolve()): read_run(d) for d in find_run_dirs(root)}
    if not rows:  # an evaluate or train folder, or a folder of them (mcec.experiments.adopted)
        from mcec.experiments.adopted import adopt

        found = adopt(root) or [r for d in (sorted(root.iterdir()) if root.is_dir() else [])
                                if d.is_dir() for r in adopt(d)]
        rows = {f"{Path(r['path']).resolve()}#{r['run_id']}": _with_metrics(r) for r in found}
    df = pd.DataFrame(list(_memberships(root, rows)))
    if df.empty:
        return pd.DataFrame(columns=["sweep", "run_id", "path", "status", "method", "kind",
                                     "seed"])
    return df


def load_frames(index: pd.DataFrame, name: str) -> pd.DataFrame:
    """Concatenate ``eval/NAME`` (episodes.csv or timeseries.csv, or NAME.gz) of the done runs of
    an index,
    each row tagged with run_id, method, kind and seed (the training seed; the evaluation seed is
    the CSV's own ``seed`` column, renamed ``eval_seed``)."""
    frames = []
    for row in index.drop_duplicates("run_id").itertuples():
        if row.status != "done":
            continue
        eval_dir = getattr(row, "eval_dir", None)
        base = Path(str(eval_dir)) if isinstance(eval_dir, str) else Path(str(row.path)) / \
            rf.EVAL_DIR
        path = base / name
        if not path.is_file():
            path = base / f"{name}.gz"  # as mcec archive writes the large ones
            if not path.is_file():
                continue
        df = pd.read_csv(path)
        controller = getattr(row, "controller", None)
        if isinstance(controller, str):
            df = df[df["controller"] == controller]
        df = df.rename(columns={"seed": "eval_seed"})
        df.insert(0, "run_id", row.run_id)
        df.insert(1, "method", row.method)
        df.insert(2, "kind", row.kind)
        df.insert(3, "train_seed", row.seed)
        frames.append(df)
    return pd.concat(frames, ignore_index=True) if frames else pd.DataFrame()
