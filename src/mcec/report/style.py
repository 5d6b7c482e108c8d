"""How methods are named, ordered and coloured in every figure and table."""

from __future__ import annotations

import zlib
from collections.abc import Iterable

METHOD_ORDER = ("maddpg", "iddpg", "matd3", "partition-greedy", "kmeans", "two-layer", "njnp",
                "edf", "idle", "random")
METHOD_LABELS = {
    "maddpg": "MCEC-MADDPG", "iddpg": "IDDPG", "matd3": "MATD3",
    "partition-greedy": "Partition-Greedy", "kmeans": "K-Means", "two-layer": "Two-Layer",
    "njnp": "NJNP", "edf": "EDF", "idle": "Idle (floor)", "random": "Random (floor)",
}
_COLOURS = ("tab:red", "tab:blue", "tab:purple", "tab:green", "tab:orange", "tab:brown",
            "tab:cyan", "tab:olive", "tab:gray", "tab:pink")


def label(method: str) -> str:
    return METHOD_LABELS.get(method, method)


def colour(method: str) -> str:
    # crc32, not hash(): str hashes change from process to process (PYTHONHASHSEED)
    i = (METHOD_ORDER.index(method) if method in METHOD_ORDER
         else zlib.crc32(method.encode()) % len(_COLOURS))
    return _COLOURS[i % len(_COLOURS)]


def linestyle(learned: bool) -> str:
    """Solid for learned methods, dashed for heuristics."""
    return "-" if learned else "--"


def ordered(methods: Iterable[str]) -> list[str]:
    """Methods in table order: the paper's (learned first), then any others by name."""
    ms = set(methods)
    known = [m for m in METHOD_ORDER if m in ms]
    return known + sorted(ms - set(known))
