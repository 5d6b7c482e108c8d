"""The sweep files of ``mcec reproduce``: ``configs/reproduce/NAME.yaml`` (smoke, quick, paper),
and the sweep files of ``configs/sweeps/``."""

from __future__ import annotations

from pathlib import Path

from mcec.config.loader import resolve_preset


def reproduce_preset(name: str) -> Path:
    """``smoke`` / ``quick`` / ``paper`` (or a path to a sweep file)."""
    return resolve_preset(name, "reproduce")


def sweep_file(name: str) -> Path:
    """A sweep of ``configs/sweeps/`` by name (``nodes``), or a path."""
    return resolve_preset(name, "sweeps")
