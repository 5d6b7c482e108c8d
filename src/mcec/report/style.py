"""How methods are named, ordered and coloured in every figure and table."""

from __future__ import annotations

import zlib
from collections.abc import Iterable, Mapping

from mcec.experiments.names import ALGO_NAMES, HEURISTIC_NAMES

LEARNED_ORDER = ("maddpg", "iddpg", "matd3", "mappo", "ippo")
METHOD_ORDER = (*LEARNED_ORDER, "partition-greedy", "kmeans", "two-layer", "njnp", "edf", "idle",
                "random")
METHOD_LABELS = {**ALGO_NAMES, **HEURISTIC_NAMES}
"""Fallback names by method key. A run's own name comes from its configuration
(:func:`mcec.experiments.names.run_label`, the index's ``label`` column): "MCEC-MADDPG" only
for the paper's method."""
_COLOURS = ("tab:red", "tab:blue", "tab:purple", "tab:green", "tab:orange", "tab:brown",
            "tab:cyan", "tab:olive", "tab:gray", "tab:pink", "black", "gold")
# The colours of the methods known before mappo and ippo stay as the committed figures have them.
_COLOUR_ORDER = ("maddpg", "iddpg", "matd3", "partition-greedy", "kmeans", "two-layer", "njnp",
                 "edf", "idle", "random", "mappo", "ippo")


def label(method: str, labels: Mapping[str, str] | None = None) -> str:
    """``labels`` (method -> name, from the runs' configurations) first, then the fallback."""
    if labels and method in labels:
        return labels[method]
    return METHOD_LABELS.get(method, method)


def colour(method: str) -> str:
    # crc32, not hash(): str hashes change from process to process (PYTHONHASHSEED)
    i = (_COLOUR_ORDER.index(method) if method in _COLOUR_ORDER
         else zlib.crc32(method.encode()) % len(_COLOURS))
    return _COLOURS[i % len(_COLOURS)]


def linestyle(learned: bool) -> str:
    """Solid for learned methods, dashed for heuristics."""
    return "-" if learned else "--"


def ordered(methods: Iterable[str]) -> list[str]:
    """Methods in table order: the paper's learned methods, then other learned variants by name
    (any name that is neither known nor ``NAME-tuned``), then the heuristics in the paper's
    order, each tuned one right after its default, then any other tuned ones."""
    ms = set(methods)
    tuned = {m for m in ms if m.endswith("-tuned")}
    learned = [m for m in LEARNED_ORDER if m in ms]
    variants = sorted(ms - set(METHOD_ORDER) - tuned)
    heur: list[str] = []
    for m in METHOD_ORDER[len(LEARNED_ORDER):]:
        heur += [x for x in (m, f"{m}-tuned") if x in ms]
    return learned + variants + heur + sorted(tuned - set(heur))
