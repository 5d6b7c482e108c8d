"""The sweep files of ``mcec reproduce``: ``configs/reproduce/NAME.yaml`` (smoke, quick, paper),
and the sweep files of ``configs/sweeps/``."""

from __future__ import annotations

from pathlib import Path

from mcec.config import ConfigError
from mcec.config.loader import preset_dirs


def _lookup(kind: str, name: str) -> Path:
    p = Path(name)
    if p.suffix in {".yaml", ".yml"} or p.exists():
        if not p.is_file():
            raise ConfigError(f"sweep file not found: {p}")
        return p
    for d in preset_dirs():
        cand = d / kind / f"{name}.yaml"
        if cand.is_file():
            return cand
    names = sorted({c.stem for d in preset_dirs() for c in (d / kind).glob("*.yaml")})
    raise ConfigError(f"unknown {kind} preset {name!r}; available: {names}")


def reproduce_preset(name: str) -> Path:
    """``smoke`` / ``quick`` / ``paper`` (or a path to a sweep file)."""
    return _lookup("reproduce", name)


def sweep_file(name: str) -> Path:
    """A sweep of ``configs/sweeps/`` by name (``nodes``), or a path."""
    return _lookup("sweeps", name)
