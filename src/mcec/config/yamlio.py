"""Strict YAML for config, preset and sweep files.

PyYAML's ``safe_load`` keeps the last of two duplicate keys and reads ``1e-3``, ``1e3`` and
``1.0e3`` as strings (YAML 1.1 wants a dot and a signed exponent: ``1.0e+3``). A config or sweep
file is an experiment's record: here duplicate keys are errors, reported as
:class:`mcec.config.ConfigError` with the file and line, and exponent numbers are read as YAML 1.2
reads them, as floats (:class:`NumberLoader`, which ``--set`` values use too; like YAML 1.1 it
also takes ``_`` between digits and needs a digit before the dot). A file that is not
UTF-8 text and anchors whose expansion passes :data:`MAX_EXPANDED_NODES` (a "billion laughs" file
would otherwise hang the loader's users) are errors as well.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

import yaml

from mcec.config.errors import ConfigError

MAX_EXPANDED_NODES = 100_000
"""Nodes a document may hold once its aliases are expanded; the configs have a few hundred."""

_EXPONENT_FLOAT = re.compile(r"^[-+]?[0-9][0-9_]*(?:\.[0-9_]*)?[eE][-+]?[0-9]+$")
"""YAML 1.2 exponent floats that YAML 1.1 reads as strings (``1e3``, ``1.0e3``, ``2E-5``)."""


class NumberLoader(yaml.SafeLoader):
    """SafeLoader that reads exponent numbers as floats, as YAML 1.2 does."""


NumberLoader.add_implicit_resolver("tag:yaml.org,2002:float", _EXPONENT_FLOAT,
                                   list("-+0123456789"))


class _StrictLoader(NumberLoader):
    """NumberLoader that rejects duplicate keys."""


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


_StrictLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping)


def _expanded(node: yaml.Node, budget: int) -> int:
    """Nodes under ``node`` with every alias expanded, counted up to just past ``budget``."""
    count, stack = 0, [node]
    while stack and count <= budget:
        n = stack.pop()
        count += 1
        if isinstance(n, yaml.SequenceNode):
            stack.extend(n.value)
        elif isinstance(n, yaml.MappingNode):
            for k, v in n.value:
                stack.extend((k, v))
    return count


def load_strict_yaml(path: Path) -> dict[str, Any]:
    """The top-level mapping of a YAML file (``1e-3`` a float); duplicate keys are ConfigErrors."""
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise ConfigError(f"cannot read {path}: {exc.strerror}") from None
    except UnicodeDecodeError as exc:
        raise ConfigError(f"{path}: not UTF-8 text (byte {exc.start})") from None
    loader = _StrictLoader(text)
    loader.name = str(path)
    try:
        node = loader.get_single_node()
        if node is not None and _expanded(node, MAX_EXPANDED_NODES) > MAX_EXPANDED_NODES:
            raise ConfigError(f"{path}: its anchors expand past {MAX_EXPANDED_NODES:,} nodes; "
                              "write the values out")
        data = loader.construct_document(node) if node is not None else None
    except yaml.YAMLError as exc:
        raise ConfigError(f"{path}: not valid YAML: {exc}") from None
    finally:
        loader.dispose()
    if data is None:
        return {}
    if not isinstance(data, dict):
        raise ConfigError(f"{path}: the top level must be a mapping")
    return data
