"""Arguments shared by several subcommands."""

from __future__ import annotations

import argparse
from typing import Any

from mcec.config import parse_overrides


def add_env_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--preset", "--config", dest="preset", default="paper",
                   help="preset name (see configs/) or path to a YAML file (default: paper)")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE",
                   help="override a config value by its dotted key, e.g. scenario.num_nodes=80")


def overrides(args: argparse.Namespace) -> dict[str, Any]:
    return parse_overrides(args.overrides)
