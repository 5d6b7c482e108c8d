"""The package's import structure: no import circle between modules (function-local imports
included, type-only ones not), and no package importing one above it in LAYERS."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[1] / "src"
LAYERS = (("version",), ("config",), ("sim",), ("envs",), ("policies",), ("evaluation",),
          ("algos",), ("experiments",), ("report", "bench"), ("commands",),
          ("api", "cli", "__init__"))
"""Subpackages (or top-level modules) from the bottom up; one may import those of its own
layer's package and below. ``__init__`` is the package facade ``import mcec``."""
LEVEL = {name: k for k, names in enumerate(LAYERS) for name in names}


def _modules() -> dict[str, Path]:
    out = {}
    for path in (SRC / "mcec").rglob("*.py"):
        parts = path.relative_to(SRC).with_suffix("").parts
        out[".".join(parts[:-1] if parts[-1] == "__init__" else parts)] = path
    return out


def _type_only(tree: ast.Module) -> set[int]:
    """ids of the import nodes under ``if TYPE_CHECKING:``."""
    ids: set[int] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.If) and ast.unparse(node.test) in ("TYPE_CHECKING",
                                                                    "typing.TYPE_CHECKING"):
            ids |= {id(n) for b in node.body for n in ast.walk(b)}
    return ids


def _imports(name: str, path: Path, mods: dict[str, Path]) -> list[tuple[str, bool]]:
    """(imported mcec module, type-only) for every import statement of a module."""
    tree = ast.parse(path.read_text())
    typed = _type_only(tree)
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    out = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            targets = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                up = package.split(".")[:len(package.split(".")) - node.level + 1]
                base = ".".join([*up, base] if base else up)
            targets = [f"{base}.{a.name}" if f"{base}.{a.name}" in mods else base
                       for a in node.names]
        else:
            continue
        for t in targets:
            while t not in mods and "." in t:
                t = t.rpartition(".")[0]
            if t in mods and t != name:
                out.append((t, id(node) in typed))
    return out


def _layer(module: str) -> str:
    parts = module.split(".")
    return "__init__" if len(parts) == 1 else parts[1]


@pytest.fixture(scope="module")
def graph() -> dict[str, list[tuple[str, bool]]]:
    mods = _modules()
    return {name: _imports(name, path, mods) for name, path in mods.items()}


def test_every_subpackage_has_a_layer(graph: dict[str, list[tuple[str, bool]]]) -> None:
    assert {_layer(m) for m in graph} <= set(LEVEL)


def test_no_package_imports_one_above_it(graph: dict[str, list[tuple[str, bool]]]) -> None:
    upward = sorted(f"{a} -> {b}" for a, deps in graph.items() for b, _ in deps
                    if LEVEL[_layer(b)] > LEVEL[_layer(a)])
    assert not upward, upward


def find_circle(graph: dict[str, list[str]]) -> list[str] | None:
    """One import circle of a module graph (depth-first search), or None."""
    state: dict[str, int] = {}  # 1: on the path, 2: finished
    path: list[str] = []

    def visit(m: str) -> list[str] | None:
        state[m] = 1
        path.append(m)
        for n in graph.get(m, []):
            if state.get(n) == 1:
                return [*path[path.index(n):], n]
            if n not in state and (cycle := visit(n)):
                return cycle
        path.pop()
        state[m] = 2
        return None

    for m in sorted(graph):
        if m not in state and (cycle := visit(m)):
            return cycle
    return None


def test_no_import_circle(graph: dict[str, list[tuple[str, bool]]]) -> None:
    runtime = {a: sorted({b for b, typed in deps if not typed}) for a, deps in graph.items()}
    circle = find_circle(runtime)
    assert circle is None, "import circle: " + " -> ".join(circle or [])


def test_the_checks_see_a_circle_and_an_upward_import(tmp_path: Path) -> None:
    """The parser resolves relative and function-local imports (a check that could not fail
    would pass on any tree)."""
    pkg = tmp_path / "mcec" / "sim"
    pkg.mkdir(parents=True)
    (tmp_path / "mcec" / "__init__.py").write_text("")
    (pkg / "__init__.py").write_text("")
    (pkg / "a.py").write_text("def f():\n    from mcec.algos import trainer\n")
    (pkg / "b.py").write_text("from . import a\n")
    mods = {"mcec": tmp_path / "mcec" / "__init__.py", "mcec.sim": pkg / "__init__.py",
            "mcec.sim.a": pkg / "a.py", "mcec.sim.b": pkg / "b.py",
            "mcec.algos.trainer": pkg / "a.py"}
    assert _imports("mcec.sim.a", pkg / "a.py", mods) == [("mcec.algos.trainer", False)]
    assert _imports("mcec.sim.b", pkg / "b.py", mods) == [("mcec.sim.a", False)]
    assert find_circle({"a": ["b"], "b": ["c"], "c": ["a"], "d": ["a"]}) == ["a", "b", "c", "a"]
    assert find_circle({"a": ["b"], "b": [], "c": ["a", "b"]}) is None
