"""Strict YAML for sweep files, and small helpers for dotted keys.

PyYAML's ``safe_load`` keeps the last of two duplicate keys and reads ``1e-3`` as a string (YAML
1.1 wants a dot: ``1.0e-3``). A sweep file is an experiment's record, so both are errors here,
reported as :class:`mcec.config.ConfigError` with the file and line.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

import yaml

from mcec.config import ConfigError

_FLOAT_WITHOUT_DOT = re.compile(r"^[-+]?\d+[eE][-+]?\d+$")


class _StrictLoader(yaml.SafeLoader):
    """SafeLoader that rejects duplicate keys and exponent floats without a dot."""


def _construct_mapping(loader: _StrictLoader, node: yaml.MappingNode) -> dict[Any, Any]:
    loader.flatten_mapping(node)
    out: dict[Any, Any] = {}
    for key_node, value_node in node.value:
        key = loader.construct_object(key_node, deep=True)
        if key in out:
            line = key_node.start_mark.line + 1
            raise ConfigError(f"{loader.name}:{line}: duplicate key {key!r}")
        out[key] = loader.construct_object(value_node, deep=True)
    return out


def _construct_str(loader: _StrictLoader, node: yaml.ScalarNode) -> str:
    value = str(loader.construct_scalar(node))
    if node.style is None and _FLOAT_WITHOUT_DOT.match(value):
        line = node.start_mark.line + 1
        raise ConfigError(f"{loader.name}:{line}: {value!r} would be read as a string; "
                          f"write it with a dot ({value.replace('e', '.0e').replace('E', '.0E')})")
    return value


_StrictLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping)
_StrictLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_SCALAR_TAG, _construct_str)


def load_strict_yaml(path: Path) -> dict[str, Any]:
    """The top-level mapping of a YAML file; duplicate keys and ``1e-3`` are ConfigErrors."""
    try:
        text = path.read_text()
    except OSError as exc:
        raise ConfigError(f"cannot read {path}: {exc.strerror}") from None
    loader = _StrictLoader(text)
    loader.name = str(path)
    try:
        data = loader.get_single_data()
    except yaml.YAMLError as exc:
        raise ConfigError(f"{path}: not valid YAML: {exc}") from None
    finally:
        loader.dispose()
    if data is None:
        return {}
    if not isinstance(data, dict):
        raise ConfigError(f"{path}: the top level must be a mapping")
    return data
