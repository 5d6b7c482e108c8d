"""Arguments shared by several subcommands."""

from __future__ import annotations

import argparse
import os
import re
from pathlib import Path
from typing import Any

from mcec.config import ConfigError, parse_overrides

PREFIX = "controller."


def plain(doc: str | None) -> str:
    """A module docstring as help text: reStructuredText roles and literals as plain text
    (``:mod:`mcec.x``` -> ``mcec.x``, double backticks -> none)."""
    text = re.sub(r":[a-z]+:`~?([^`]+)`", r"\1", doc or "")
    return text.replace("``", "")


def writable(folder: Path, flag: str = "--out") -> Path:
    """``folder``, created if missing, after checking that a file can be written in it; a
    :class:`ConfigError` 'cannot write to DIR: reason' otherwise. Called before the work, so that
    a bad output folder fails in a second, not after every episode has run."""
    probe = folder / f".mcec-write-test-{os.getpid()}"
    try:
        folder.mkdir(parents=True, exist_ok=True)
        probe.write_bytes(b"")
        probe.unlink()
    except OSError as exc:
        reason = exc.strerror or type(exc).__name__
        raise ConfigError(f"{flag}: cannot write to {folder}: {reason}") from None
    return folder


def add_env_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--preset", "--config", dest="preset", default="paper",
                   help="preset name (see configs/) or path to a YAML file (default: paper)")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE",
                   help="override a config value by its dotted key, e.g. scenario.num_nodes=80")


def overrides(args: argparse.Namespace) -> dict[str, Any]:
    return parse_overrides(args.overrides)


def split_overrides(items: dict[str, Any]) -> tuple[dict[str, Any], dict[str, Any]]:
    """(environment overrides, ``controller.`` overrides with the prefix removed)."""
    env = {k: v for k, v in items.items() if not k.startswith(PREFIX)}
    ctl = {k[len(PREFIX):]: v for k, v in items.items() if k.startswith(PREFIX)}
    return env, ctl


def controller_kwargs(names: list[str], ctl: dict[str, Any]) -> dict[str, dict[str, Any]]:
    """Distribute ``controller.`` overrides over the controllers of the run (see module doc)."""
    from mcec.policies import accepted_keys, registered

    out: dict[str, dict[str, Any]] = {n: {} for n in names}
    known = set(registered())
    for key, value in ctl.items():
        head, sep, rest = key.partition(".")
        if sep and head in known:
            if head not in out:
                raise ConfigError(f"{PREFIX}{key}: controller {head!r} is not in this run")
            out[head][rest] = value
        elif len(names) == 1:
            out[names[0]][key] = value  # the controller's config rejects unknown keys
        else:
            takers = [n for n in names if key in accepted_keys(n)]
            if not takers:
                raise ConfigError(f"{PREFIX}{key}: no controller of this run has this parameter")
            for n in takers:
                out[n][key] = value
    return out
