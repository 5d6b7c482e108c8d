"""Retired training options: removed from :class:`mcec.algos.config.TrainConfig` because no
result rested on them (issue 23), still read where older run folders name them."""

from __future__ import annotations

from typing import Any

RETIRED: dict[str, Any] = {
    "reward_scale": 1.0,
    "network.pointer_temperature": 1.0,
    "network.critic_readout_scale": 0.05,
    "noise.ou_theta": 0.15,
}
"""Retired options (dotted path -> the value every run had): no result rested on them. A config
may still name one at that value, as the run folders written before carry it; any other value
is refused. Run identities put them back at that value (:func:`mcec.experiments.spec._identity`),
so those folders keep their names."""


def drop_retired(data: dict[str, Any]) -> dict[str, Any]:
    """``data`` (a TrainConfig's input) without the :data:`RETIRED` options at their value; one
    at any other value is a ValueError naming it."""
    data = dict(data)
    for dotted, value in RETIRED.items():
        section, _, leaf = dotted.rpartition(".")
        node = data
        if section:
            if not isinstance(data.get(section), dict):
                continue
            node = data[section] = dict(data[section])  # a copy: the caller's dict stays whole
        if leaf not in node:
            continue
        if node[leaf] != value:
            raise ValueError(f"{dotted}: a retired option (no result rested on it), fixed at "
                             f"{value}; got {node[leaf]!r}")
        del node[leaf]
    return data
