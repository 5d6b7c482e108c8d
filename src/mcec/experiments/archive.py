"""Copy the small files of a sweep folder into ``results/``, so that ``mcec report`` rebuilds every
figure and table from the repository alone.

Kept: the manifests (``sweeps/``), the results index, and per run ``run.yaml``, ``done``,
``error.txt``, the whole ``eval/`` folder (episodes, summaries, seeds, timings, and the time
series gzipped, for the runs of a sweep without a grid: a grid's report draws none),
``trajectory.npz``, and of ``train/`` the configuration, the training and validation curves
(metrics.csv gzipped) and the summary, with the validation-selected (else the newest) checkpoint
when it is below ``max_weights_bytes`` once its replay buffer is dropped, or else once all but
the actor's weights are. Never replay buffers,
TensorBoard files or older checkpoints.
"""

from __future__ import annotations

import gzip
import shutil
from pathlib import Path

import yaml

from mcec.experiments import runfolder as rf

COMPRESSED = ("timeseries.csv",)
"""Evaluation files written gzipped (``NAME.gz``, which the results index reads as well): the
slot-by-slot series are the large ones."""
TRAIN_FILES = ("config.yaml", "eval.csv", "summary.json", "clone.json")
TRAIN_COMPRESSED = ("metrics.csv",)
"""Training files written gzipped: the per-episode log (about 300 bytes an episode)."""
RUN_FILES = (rf.RUN_YAML, "done", rf.ERROR, rf.TRAJECTORY)


def _weights(train: Path) -> Path | None:
    folder = train / "checkpoints"
    best = folder / "best.pt"
    if best.is_file():
        return best
    found = sorted(folder.glob("ckpt-*.pt"))
    return found[-1] if found else None


def archive(src: str | Path, dst: str | Path, max_weights_bytes: int = 1_000_000) -> list[Path]:
    """Copy the small files of sweep folder ``src`` to ``dst`` (created; files overwritten);
    returns the files written. A shared training (``trained/``) is copied where the run's
    ``train`` link points, so the archive has no links."""
    src, dst = Path(src), Path(dst)
    if not (src / rf.SWEEPS_DIR).is_dir():
        from mcec.config import ConfigError

        raise ConfigError(f"{src}: not a sweep folder (no {rf.SWEEPS_DIR}/)")
    written: list[Path] = []

    def put(path: Path, rel: Path) -> None:
        target = dst / rel
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(path, target)
        written.append(target)

    series: set[str] = set()  # runs of a sweep without a grid: the report draws their series
    for man in sorted((src / rf.SWEEPS_DIR).glob("*.yaml")):
        put(man, Path(rf.SWEEPS_DIR) / man.name)
        data = yaml.safe_load(man.read_text()) or {}
        if not data.get("grid"):
            series |= {str(r["run_id"]) for r in data.get("runs", [])}
    if (src / rf.RESULTS_CSV).is_file():
        put(src / rf.RESULTS_CSV, Path(rf.RESULTS_CSV))
    for run in sorted(p for p in (src / rf.RUNS_DIR).iterdir() if p.is_dir()):
        rel = Path(rf.RUNS_DIR) / run.name
        for name in RUN_FILES:
            if (run / name).is_file():
                put(run / name, rel / name)
        for f in sorted((run / rf.EVAL_DIR).glob("*")) if (run / rf.EVAL_DIR).is_dir() else []:
            if f.name in COMPRESSED and run.name not in series:
                continue  # a grid sweep's report tabulates episodes, it draws no time series
            if f.name in COMPRESSED:
                written.append(_gzip(f, dst / rel / rf.EVAL_DIR / f"{f.name}.gz"))
            elif f.is_file():
                put(f, rel / rf.EVAL_DIR / f.name)
        train = (run / rf.TRAIN_DIR).resolve()
        if train.is_dir():
            for name in TRAIN_FILES:
                if (train / name).is_file():
                    put(train / name, rel / rf.TRAIN_DIR / name)
            for name in TRAIN_COMPRESSED:
                if (train / name).is_file():
                    written.append(_gzip(train / name, dst / rel / rf.TRAIN_DIR / f"{name}.gz"))
            weights = _weights(train)
            if weights is not None:
                target = dst / rel / rf.TRAIN_DIR / "checkpoints" / weights.name
                if _without_buffer(weights, target, max_weights_bytes):
                    written.append(target)
    return written


def _gzip(src: Path, target: Path) -> Path:
    """``src`` gzipped to ``target`` (no timestamp in the header, so that a re-archive of the
    same file is byte-identical)."""
    target.parent.mkdir(parents=True, exist_ok=True)
    with open(src, "rb") as fin, gzip.GzipFile(target, "wb", mtime=0) as fout:
        shutil.copyfileobj(fin, fout)
    target.with_name(src.name).unlink(missing_ok=True)  # an older archive's plain copy
    return target


def _without_buffer(src: Path, target: Path, max_bytes: int) -> bool:
    """Write ``src`` to ``target`` without its replay buffer (the policy's networks, optimizer
    and counters stay, so ``mcec evaluate --policy`` loads it). When that is larger than
    ``max_bytes``, the policy alone: the learner's state cut to the actor's weights (critics and
    optimizer moments dropped; it still loads as a policy, it no longer resumes). False, writing
    nothing, when even that is larger."""
    from mcec.algos.checkpoint import load_checkpoint, save_checkpoint

    payload = load_checkpoint(src)
    payload["buffer"] = None
    save_checkpoint(target, payload)
    if target.stat().st_size > max_bytes:
        payload["learner"] = {"actor": payload["learner"]["actor"]}
        payload["policy_only"] = True
        save_checkpoint(target, payload)
    if target.stat().st_size > max_bytes:
        target.unlink()
        return False
    return True
