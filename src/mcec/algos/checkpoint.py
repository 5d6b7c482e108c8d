"""Atomic, verified checkpoints.

File layout: ``torch.save({"magic", "version", "sha256", "payload"})`` where ``payload`` holds
the ``torch.save`` bytes of the training state (as a uint8 tensor) and ``sha256`` their hash.
A flipped byte in tensor data would otherwise load silently; with the hash it is rejected.
Files are only ever read with ``torch.load(weights_only=True)``, so a checkpoint cannot run
code.

Writing: a temporary file in the same folder, flush, fsync, ``os.replace``, fsync of the
folder; a crash leaves the previous checkpoint intact (and at worst a ``.tmp`` file, swept on the
next save).
"""

from __future__ import annotations

import hashlib
import io
import os
import pickle
import re
from pathlib import Path
from typing import Any

import torch
from torch import nn

from mcec.algos.vecenv import fingerprint_mismatch
from mcec.config import ConfigError

MAGIC = "mcec.algos.checkpoint"
VERSION = 1
_NAME = re.compile(r"^ckpt-(\d+)\.pt$")


class CheckpointError(ConfigError):
    """A checkpoint that cannot be used; the message names the file and the reason.

    A :class:`~mcec.config.ConfigError` (so a ValueError), which the CLI prints without a
    traceback."""


def load_weights(module: nn.Module, state: dict[str, Any], source: object, what: str) -> None:
    """``module.load_state_dict(state)``, a mismatch raised as :class:`CheckpointError` naming
    ``source`` (the file) and ``what`` (the network), with torch's first complaint: e.g. a
    checkpoint of an mcec whose set view had other node features."""
    try:
        module.load_state_dict(state)
    except RuntimeError as exc:
        lines = [ln.strip() for ln in str(exc).splitlines()[1:] if ln.strip()]
        first = lines[0] if lines else str(exc)
        more = f" (and {len(lines) - 1} more)" if len(lines) > 1 else ""
        raise CheckpointError(f"{source}: the {what} weights do not fit the network this config "
                              f"builds, written by another mcec version? {first}{more}") from None


def checkpoint_name(episodes: int) -> str:
    return f"ckpt-{episodes:08d}.pt"


def list_checkpoints(folder: Path) -> list[Path]:
    """Checkpoints in ``folder``, oldest first (by the episode count in the name)."""
    if not folder.is_dir():
        return []
    found = [(int(m.group(1)), p) for p in folder.iterdir() if (m := _NAME.match(p.name))]
    return [p for _, p in sorted(found)]


BEST = "best.pt"
"""The validation-selected checkpoint of ``TrainConfig.evaluation.keep_best``; not a
``ckpt-*.pt``, so resume and the keep-k rotation ignore it."""


def save_checkpoint(path: Path, payload: dict[str, Any], keep: int | None = None) -> Path:
    """Write ``payload`` atomically to ``path``; then keep only the newest ``keep`` checkpoints of
    the folder and sweep stale temporary files."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    buf = io.BytesIO()
    torch.save(payload, buf)
    raw = buf.getvalue()
    # The payload travels as a uint8 tensor: stored raw in the zip (bytes would be pickled as a
    # latin-1 string, 1.5x larger).
    outer = {"magic": MAGIC, "version": VERSION, "sha256": hashlib.sha256(raw).hexdigest(),
             "payload": torch.frombuffer(bytearray(raw), dtype=torch.uint8)}
    tmp = path.with_name(f".{path.name}.tmp-{os.getpid()}")
    try:
        with open(tmp, "wb") as f:
            torch.save(outer, f)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise
    _fsync_dir(path.parent)
    for stale in path.parent.glob(".ckpt-*.pt.tmp-*"):
        if not stale.name.endswith(f"-{os.getpid()}"):
            stale.unlink(missing_ok=True)
    if keep is not None:
        for old in list_checkpoints(path.parent)[:-keep]:
            old.unlink(missing_ok=True)
    return path


def _fsync_dir(folder: Path) -> None:
    try:
        fd = os.open(folder, os.O_RDONLY)
    except OSError:  # pragma: no cover - platforms without directory fds
        return
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


PAYLOAD_KEYS = ("config", "spaces", "learner", "counters")
"""What every checkpoint payload holds (the trainer's state_dict adds more)."""


def newest_valid(folder: Path) -> tuple[Path, dict[str, Any], list[str]]:
    """The newest checkpoint of ``folder`` that loads, its payload, and one line per newer one
    that did not (corrupt, truncated, empty); :class:`CheckpointError` when none loads."""
    skipped: list[str] = []
    for ckpt in reversed(list_checkpoints(folder)):
        try:
            return ckpt, load_checkpoint(ckpt, complete=True), skipped
        except CheckpointError as exc:
            skipped.append(str(exc))
    raise CheckpointError(f"{folder}: no checkpoint loads: " + "; ".join(skipped) if skipped
                          else f"{folder}: no checkpoint (ckpt-*.pt)")


def load_checkpoint(path: Path, spaces: dict[str, Any] | None = None,
                    complete: bool = False) -> dict[str, Any]:
    """Read and verify a checkpoint; with ``spaces`` (a :func:`space_fingerprint`), also check
    that it fits that environment; with ``complete``, that it is a trainer's (it holds
    :data:`PAYLOAD_KEYS`). Raises :class:`CheckpointError` naming the file."""
    path = Path(path)
    if not path.is_file():
        raise CheckpointError(f"{path}: no such checkpoint file")
    try:
        outer = torch.load(path, map_location="cpu", weights_only=True)
    except pickle.UnpicklingError:  # a file of something else; torch's own message is long
        raise CheckpointError(f"not an mcec checkpoint: {path}") from None
    except Exception as exc:
        first = (str(exc).splitlines() or [""])[0][:200]  # a zero-byte file has an empty message
        raise CheckpointError(f"{path}: unreadable, truncated or not a torch file "
                              f"({type(exc).__name__}{': ' + first if first else ''})") from None
    if not isinstance(outer, dict) or outer.get("magic") != MAGIC:
        raise CheckpointError(f"{path}: not an mcec checkpoint (foreign file: no {MAGIC!r} header)")
    if outer.get("version") != VERSION:
        raise CheckpointError(f"{path}: checkpoint format version {outer.get('version')!r}, "
                              f"this mcec reads version {VERSION}")
    data = outer.get("payload")
    raw = data.numpy().tobytes() if isinstance(data, torch.Tensor) else b""
    if hashlib.sha256(raw).hexdigest() != outer.get("sha256"):
        raise CheckpointError(f"{path}: payload does not match its sha256 (corrupt file)")
    try:
        payload = torch.load(io.BytesIO(raw), map_location="cpu", weights_only=True)
    except Exception as exc:  # pragma: no cover - the hash makes this unlikely
        raise CheckpointError(f"{path}: payload unreadable ({exc})") from None
    missing = [k for k in PAYLOAD_KEYS if not isinstance(payload, dict) or k not in payload]
    if complete and missing:
        raise CheckpointError(f"{path}: not a complete mcec checkpoint (no {', '.join(missing)})")
    if spaces is not None:
        diff = fingerprint_mismatch(payload.get("spaces", {}), spaces)
        if diff:
            raise CheckpointError(f"{path}: the checkpoint's spaces do not match the "
                                  f"environment: " + "; ".join(diff))
    return dict(payload)


def run_folder(path: Path) -> Path:
    """The trainer's folder of ``path``: ``path/train`` for a sweep's run folder (run.yaml,
    train/), ``path`` itself otherwise."""
    if path.is_dir() and not (path / "checkpoints").is_dir() and (path / "train").is_dir():
        return path / "train"
    return path


def resolve_checkpoint(path: Path) -> Path:
    """A checkpoint file, or a run folder's newest checkpoint (``RUN/checkpoints/ckpt-*.pt``)."""
    path = run_folder(Path(path))
    if path.is_dir():
        folder = path / "checkpoints" if (path / "checkpoints").is_dir() else path
        found = list_checkpoints(folder)
        if not found:
            raise CheckpointError(f"{path}: no checkpoint (ckpt-*.pt) in {folder}")
        return found[-1]
    if not path.exists():
        raise CheckpointError(f"{path}: no such run folder or checkpoint")
    return path
