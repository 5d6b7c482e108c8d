"""Fixtures of the experiment tests: the tiny sweep file, a writer for sweep files, and one local
Ray cluster per test session (starting one takes about 6 s)."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[2]
TINY = ROOT / "configs" / "sweeps" / "tiny.yaml"


@pytest.fixture
def tiny_sweep() -> Path:
    return TINY


@pytest.fixture
def write_sweep(tmp_path: Path) -> Any:
    """``write_sweep(name, **changes)``: the tiny sweep with top-level changes, as a file."""

    def write(name: str = "t", text: str | None = None, **changes: Any) -> Path:
        path = tmp_path / f"{name}.yaml"
        if text is not None:
            path.write_text(text)
            return path
        data = yaml.safe_load(TINY.read_text())
        data.update({"name": name, **changes})
        path.write_text(yaml.safe_dump(data, sort_keys=False))
        return path

    return write


@pytest.fixture(scope="session")
def ray_cluster() -> Iterator[Any]:
    """A local Ray with 2 CPUs for the whole session (not one per test)."""
    try:
        import ray
    except ModuleNotFoundError:
        pytest.fail("the Ray backend test needs ray: pip install -e '.[dev]' (or 'mcec[ray]')")
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    yield ray
    ray.shutdown()
