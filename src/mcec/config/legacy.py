"""Training options removed from or moved within :class:`mcec.algos.config.TrainConfig` since
run folders were first written: older configs and folders are still read, and keep their run
identities (:func:`mcec.experiments.spec._identity`)."""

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


MOVED: dict[str, str] = {
    **{name: f"experimental.{name}" for name in (
        "n_step", "bc_alpha", "cql_alpha", "critic_warmup_updates", "node_shaping",
        "node_shaping_full")},
    **{name: f"matd3.{name}" for name in ("policy_delay", "target_noise", "target_noise_clip")},
    "eval_interval": "evaluation.interval", "eval_episodes": "evaluation.episodes",
    "keep_best": "evaluation.keep_best",
    "checkpoint_interval": "checkpoints.interval", "keep_checkpoints": "checkpoints.keep",
    "save_buffer": "checkpoints.save_buffer",
}
"""Options moved into a section (old flat key -> its dotted place): the ``experimental``
options (2026-12-22), MATD3's, the evaluation's and the checkpoints' (2026-12-22). The flat
spelling is still read there; run identities hash them flat, as the folders before the move."""
SECTIONS = tuple(sorted({new.partition(".")[0] for new in MOVED.values()}))
"""The sections :data:`MOVED` fills, each made only of moved options."""


def read_legacy(data: dict[str, Any]) -> dict[str, Any]:
    """``data`` (a TrainConfig's input) with the :data:`MOVED` options in their section and the
    :data:`RETIRED` ones dropped at their value; a retired one at any other value, or an option
    given in both spellings, is a ValueError naming it."""
    data = dict(data)
    for old, new in MOVED.items():
        if old not in data:
            continue
        section, _, leaf = new.partition(".")
        sub = data.get(section)
        sub = dict(sub) if isinstance(sub, dict) else {}
        if leaf in sub:
            raise ValueError(f"{old}: given twice, as {old} and as {new}")
        sub[leaf] = data.pop(old)
        data[section] = sub
    return drop_retired(data)


def flat_identity(train: dict[str, Any]) -> None:
    """Put a train dump's options back where run identities have always hashed them, in place:
    the :data:`MOVED` ones flat, the :data:`RETIRED` ones at their value."""
    for old, new in MOVED.items():
        section, _, leaf = new.partition(".")
        sub = train.get(section)
        if isinstance(sub, dict) and leaf in sub:
            train[old] = sub.pop(leaf)
    for section in SECTIONS:
        if isinstance(train.get(section), dict) and not train[section]:
            del train[section]
    for dotted, value in RETIRED.items():
        section, _, leaf = dotted.rpartition(".")
        holder = train.setdefault(section, {}) if section else train
        holder.setdefault(leaf, value)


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
