"""Config files are read strictly: duplicate keys, non-UTF-8 text, an empty file and anchors that
expand without bound are one-line errors naming the file, not silent or a hang."""

from __future__ import annotations

from pathlib import Path

import pytest

from mcec.config import ConfigError, load_env_config


def _laughs(levels: int) -> str:
    lines = ['a: &a ["lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol"]']
    prev = "a"
    for name in "bcdefghijk"[:levels]:
        lines.append(f"{name}: &{name} [{', '.join(['*' + prev] * 9)}]")
        prev = name
    return "\n".join(lines) + "\nscenario: {num_nodes: 40}\n"


@pytest.mark.parametrize(("content", "message"), [
    (b"scenario:\n  num_nodes: 40\nscenario:\n  num_nodes: 50\n", r"c\.yaml:3: duplicate key"),
    (b"", r"c\.yaml: empty"),
    (b"scenario:\n  num_nodes: \xff\n", r"c\.yaml: not UTF-8 text"),
    (_laughs(9).encode(), r"c\.yaml: its anchors expand past 100,000 nodes"),
])
def test_bad_config_files(tmp_path: Path, content: bytes, message: str) -> None:
    path = tmp_path / "c.yaml"
    path.write_bytes(content)
    with pytest.raises(ConfigError, match=message):
        load_env_config(path)


@pytest.mark.parametrize("text", ["5e-2", "5.0e-2", "0.5e-1", "5E-2", "+5e-2"])
def test_exponent_numbers_are_floats_as_in_yaml_1_2(tmp_path: Path, text: str) -> None:
    """YAML 1.1 (PyYAML) reads these as strings; a config file means the number."""
    path = tmp_path / "c.yaml"
    path.write_text(f"nodes:\n  consumption_min_w: {text}\n  capacitor_j: 8e2\n")
    cfg = load_env_config(path)
    assert cfg.nodes.consumption_min_w == 0.05 and cfg.nodes.capacitor_j == 800.0


def test_exponent_numbers_in_set_lists() -> None:
    from mcec.config import parse_overrides

    assert parse_overrides(["xs=[1e3, 2.0e3, 3]", "s='1e3'"]) == {"xs": [1000.0, 2000.0, 3],
                                                                   "s": "1e3"}


def test_a_few_anchors_are_fine(tmp_path: Path) -> None:
    path = tmp_path / "c.yaml"
    path.write_text("x: &w 60\nscenario: {num_nodes: *w}\n")
    with pytest.raises(ConfigError, match="x: unknown key"):  # the anchor resolved; x is not a key
        load_env_config(path)
    path.write_text("scenario: &s {num_nodes: 60}\n")
    assert load_env_config(path).scenario.num_nodes == 60
