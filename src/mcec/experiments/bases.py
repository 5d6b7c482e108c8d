"""Sweep files that extend another: ``base: OTHER.yaml``.

A sweep file may name a base sweep file, a path relative to itself. The base is read first (and
its own base before it), then the file's sections are laid over it:

- ``env``, ``train``, ``train_env``, ``eval``: merged field by field, in dotted form, so
  ``train: {episodes: 176}`` changes one field and ``train: {network: {pointer_prior: 2.0}}`` one
  field of the network. ``train.env_overrides`` merges key by key as well;
- ``controllers``, ``learned``: merged name by name, each entry field by field;
- ``grid``: merged key by key (the values of a key are replaced whole);
- ``name``, ``description``, ``preset``, ``methods``, ``seeds``: replaced.

A field can be changed, not removed. The file must give its own ``name``, since the name is the
sweep's manifest. A relative preset path of a base stays relative to the base file. A run's
identity is its resolved configuration, so a file written with ``base:`` expands to the same runs
(and folders) as the self-contained file it stands for.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

from mcec.config import ConfigError, flatten
from mcec.config.yamlio import load_strict_yaml
from mcec.experiments.spec import TRAIN_MAPPING_FIELDS

_FIELDWISE = ("env", "train_env", "eval")
_BY_NAME = ("controllers", "learned")


def load_sweep_data(path: Path) -> dict[str, Any]:
    """The mapping of a sweep file with its ``base:`` chain resolved (no ``base`` key left)."""
    return _load(path, ())


def _load(path: Path, chain: tuple[Path, ...]) -> dict[str, Any]:
    resolved = path.resolve()
    if resolved in chain:
        cycle = " -> ".join(str(p) for p in (*chain, resolved))
        raise ConfigError(f"base: the sweep files extend each other in a cycle: {cycle}")
    data = load_strict_yaml(path)
    if "base" not in data:
        return data
    ref = data.pop("base")
    if not isinstance(ref, str) or not ref:
        raise ConfigError(f"{path}: base: a path to a sweep file, relative to this one; "
                          f"got {ref!r}")
    base_path = path.parent / ref
    if not base_path.is_file():
        raise ConfigError(f"{path}: base: no sweep file {base_path}")
    try:
        base = _load(base_path, (*chain, resolved))
    except ConfigError as exc:
        msg = str(exc)
        raise ConfigError(msg if str(base_path) in msg else f"{base_path}: {msg}") from None
    if not data.get("name"):
        raise ConfigError(f"{path}: name: a sweep with a base needs its own name (the manifest "
                          f"sweeps/NAME.yaml); the base's is {base.get('name')!r}")
    if data["name"] == base.get("name"):
        raise ConfigError(f"{path}: name: {data['name']!r} is the base's name; a sweep with a "
                          "base needs its own")
    return merge(_relocate(base, base_path.parent), data)


def _relocate(base: dict[str, Any], base_dir: Path) -> dict[str, Any]:
    """The base with its relative preset paths (``preset``, ``grid.preset``) made absolute, so
    they name the same files from the child's folder."""

    def move(preset: Any) -> Any:
        p = Path(preset) if isinstance(preset, str) else None
        if p is None or p.suffix not in {".yaml", ".yml"} or p.is_absolute():
            return preset
        return str((base_dir / p).resolve()) if (base_dir / p).is_file() else preset

    out = dict(base)
    if "preset" in out:
        out["preset"] = move(out["preset"])
    grid = out.get("grid")
    if isinstance(grid, Mapping) and isinstance(grid.get("preset"), list):
        out["grid"] = {**grid, "preset": [move(x) for x in grid["preset"]]}
    return out


def merge(base: Mapping[str, Any], child: Mapping[str, Any]) -> dict[str, Any]:
    """``child``'s sections laid over ``base``'s, by the rules of the module doc."""
    out = dict(base)
    for key, value in child.items():
        old = base.get(key)
        if not (isinstance(old, Mapping) and isinstance(value, Mapping)):
            out[key] = value
        elif key == "train":
            out[key] = _merge_train(old, value)
        elif key in _FIELDWISE:
            out[key] = _merge_entry(old, value)
        elif key in _BY_NAME:
            out[key] = {name: _merge_entry(old.get(name), entry) for name, entry in
                        {**old, **value}.items()}
        else:  # grid
            out[key] = {**old, **value}
    return out


def _merge_entry(old: Any, new: Any) -> Any:
    """Two mappings merged field by field in dotted form; anything else: the new value."""
    if isinstance(old, Mapping) and isinstance(new, Mapping):
        return {**flatten(old), **flatten(new)}
    return new


def _merge_train(old: Mapping[str, Any], new: Mapping[str, Any]) -> dict[str, Any]:
    a, b = flatten(old, TRAIN_MAPPING_FIELDS), flatten(new, TRAIN_MAPPING_FIELDS)
    out = {**a, **b}
    for key in TRAIN_MAPPING_FIELDS & a.keys() & b.keys():
        if isinstance(a[key], Mapping) and isinstance(b[key], Mapping):
            out[key] = {**flatten(a[key]), **flatten(b[key])}
    return out
