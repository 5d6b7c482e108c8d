"""Load presets, apply dotted overrides, and turn validation failures into :class:`ConfigError`."""

from __future__ import annotations

import difflib
import math
from collections.abc import Mapping
from pathlib import Path
from typing import Any, TypeVar

import yaml
from pydantic import BaseModel, ValidationError

from mcec.config.errors import ConfigError
from mcec.config.schema import EnvConfig

M = TypeVar("M", bound=BaseModel)


def preset_dirs() -> list[Path]:
    """Where named presets are looked up: the installed package, then the source checkout."""
    here = Path(__file__).resolve().parent.parent
    return [here / "configs", here.parent.parent / "configs"]


def available_presets(kind: str = "") -> list[str]:
    """Names of the presets in ``configs/`` (or in its subfolder ``kind``)."""
    names: set[str] = set()
    for d in preset_dirs():
        if (d / kind).is_dir():
            names.update(p.stem for p in (d / kind).glob("*.yaml"))
    return sorted(names)


def resolve_preset(preset: str | Path, kind: str = "") -> Path:
    """A preset name (``"paper"``) or a path to a YAML file; ``kind`` names a subfolder of
    ``configs/`` (``"reproduce"``, ``"sweeps"``) to look the name up in."""
    p = Path(preset)
    what = f"{kind} preset" if kind else "preset"
    if p.suffix in {".yaml", ".yml"} or p.exists():
        if not p.is_file():
            raise ConfigError(f"{what} file not found: {p}")
        return p
    for d in preset_dirs():
        cand = d / kind / f"{preset}.yaml"
        if cand.is_file():
            return cand
    names = available_presets(kind)
    hint = _suggest(str(preset), names)
    raise ConfigError(f"unknown {what} {preset!r}{hint}; available: {names}")


def load_yaml(path: Path) -> dict[str, Any]:
    """A config or preset file: strict YAML (:mod:`mcec.config.yamlio`: duplicate keys, ``1e-3``,
    non-UTF-8 text and runaway anchors are errors), a mapping of sections, not empty."""
    from mcec.config.yamlio import load_strict_yaml

    data = load_strict_yaml(Path(path))
    if not data:
        raise ConfigError(f"{path}: empty; a config file holds at least one section "
                          "(scenario:, nodes:, ...)")
    return data


def parse_value(text: str) -> Any:
    """Parse a CLI override value: numbers (``1e-3`` included, unlike YAML 1.1, in lists too),
    booleans, lists."""
    from mcec.config.yamlio import NumberLoader

    for conv in (int, float):
        try:
            return conv(text)
        except ValueError:
            pass
    return yaml.load(text, Loader=NumberLoader)


def parse_overrides(items: list[str] | None) -> dict[str, Any]:
    """``["scenario.num_nodes=80", ...]`` -> ``{"scenario.num_nodes": 80}``."""
    out: dict[str, Any] = {}
    for item in items or []:
        key, sep, value = item.partition("=")
        if not sep or not key.strip():
            raise ConfigError(f"override {item!r} is not of the form key=value")
        out[key.strip()] = parse_value(value.strip())
    return out


def apply_overrides(data: dict[str, Any], overrides: Mapping[str, Any] | None) -> dict[str, Any]:
    """Return a copy of nested ``data`` with dotted ``overrides`` set (unknown keys kept for
    validation to reject with a suggestion)."""
    out = _deep_copy(data)
    for dotted, value in (overrides or {}).items():
        parts = dotted.split(".")
        if any(not p for p in parts):
            raise ConfigError(f"override key {dotted!r} is not a dotted path")
        node = out
        for p in parts[:-1]:
            child = node.get(p)
            if child is None:
                child = node[p] = {}
            elif not isinstance(child, dict):
                raise ConfigError(f"{dotted}: {p!r} is a value, not a section")
            node = child
        node[parts[-1]] = value
    return out


def build(model: type[M], data: Mapping[str, Any], prefix: str = "") -> M:
    """Validate ``data`` into ``model``; every error names its dotted field."""
    try:
        return model.model_validate(dict(data))
    except ValidationError as exc:
        raise ConfigError(_format(model, exc, prefix)) from None


def load_env_config(
    preset: str | Path | EnvConfig = "paper", overrides: Mapping[str, Any] | None = None
) -> EnvConfig:
    """The resolved :class:`EnvConfig` of a preset (name, YAML path or config) and overrides."""
    if isinstance(preset, EnvConfig):
        data = preset.model_dump()
    else:
        data = load_yaml(resolve_preset(preset))
        data = data.get("env", data) if isinstance(data.get("env"), dict) else data
    return build(EnvConfig, apply_overrides(data, overrides))


def _deep_copy(d: Mapping[str, Any]) -> dict[str, Any]:
    return {k: _deep_copy(v) if isinstance(v, Mapping) else v for k, v in d.items()}


def _suggest(word: str, options: list[str]) -> str:
    close = difflib.get_close_matches(word, options, n=1, cutoff=0.6)
    return f" (did you mean {close[0]!r}?)" if close else ""


def _fields_at(model: type[BaseModel], loc: tuple[Any, ...]) -> list[str]:
    """Field names of the sub-model at ``loc`` (for 'did you mean' on unknown keys)."""
    current: Any = model
    for part in loc:
        info = getattr(current, "model_fields", {}).get(part)
        if info is None or not isinstance(info.annotation, type):
            return []
        current = info.annotation
    return list(getattr(current, "model_fields", {}).keys())


def _format(model: type[BaseModel], exc: ValidationError, prefix: str) -> str:
    lines = []
    for err in exc.errors(include_url=False):
        loc = tuple(err["loc"])
        dotted = ".".join(str(p) for p in (prefix, *loc) if p != "")
        if err["type"] == "extra_forbidden":
            parent = ".".join(str(p) for p in (prefix, *loc[:-1]) if p != "")
            options = [f"{parent}.{f}" if parent else f for f in _fields_at(model, loc[:-1])]
            hint = _suggest(dotted, options)
            lines.append(f"{dotted}: unknown key{hint}")
            continue
        value = err.get("input")
        shown = "" if isinstance(value, dict) else f" (got {value!r})"
        if isinstance(value, float) and not math.isfinite(value):
            shown = f" (got {value})"
        msg = err["msg"].removeprefix("Value error, ")
        head, sep, rest = msg.partition(": ")
        if sep and err["type"] == "value_error":
            # A cross-field rule: its message starts with the field it is about, relative to the
            # model that checks it (or already dotted, for rules of the whole EnvConfig).
            field = head if "." in head or not dotted else f"{dotted}.{head}"
            lines.append(f"{field}: {rest}")
            continue
        lines.append(f"{dotted}: {msg}{shown}")
    return "invalid configuration:\n  " + "\n  ".join(lines)


def flatten(data: Mapping[str, Any], keep: frozenset[str] = frozenset(),
            prefix: str = "") -> dict[str, Any]:
    """Nested mapping -> dotted keys (``{"a": {"b": 1}}`` -> ``{"a.b": 1}``); keys already dotted
    stay as they are. Mappings under a dotted key listed in ``keep`` are kept whole (values that
    are dicts, such as ``TrainConfig.env_overrides``)."""
    out: dict[str, Any] = {}
    for key, value in data.items():
        dotted = f"{prefix}{key}"
        if isinstance(value, Mapping) and dotted not in keep:
            out.update(flatten(value, keep, f"{dotted}."))
        else:
            out[dotted] = value
    return out
