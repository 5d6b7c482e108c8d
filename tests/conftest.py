"""Shared helpers: a hand-built scene on top of a reset vec env.

Hand-computed tests start from a real reset and then overwrite the state arrays (node positions,
energies, rates, UAV positions, batteries) with known values. Consumption is ``constant`` so that a
node's rate in every slot is exactly the ``rate`` it was given.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import pytest

import mcec
from mcec.envs.vector import BSSNVecEnv

try:  # the core may step with a NumPy reference and a compiled kernel: test both
    from mcec.sim import kernel

    BACKENDS: list[str | None] = ["numpy", "numba"] if kernel.AVAILABLE else ["numpy"]
except ImportError:  # a core with a single implementation
    BACKENDS = [None]


class Scene:
    """One vec environment (B = 1) whose state the test sets by hand."""

    def __init__(self, env: BSSNVecEnv) -> None:
        self.env = env

    @property
    def state(self) -> Any:
        return self.env.core.state

    def nodes(
        self,
        xy: Sequence[Sequence[float]],
        energy: Sequence[float],
        rate: Sequence[float],
    ) -> Scene:
        s = self.state
        s.node_xy[0] = np.asarray(xy, dtype=np.float64)
        s.energy[0] = np.asarray(energy, dtype=np.float64)
        s.alive[0] = s.energy[0] > 0.0
        s.rate_mean[0] = np.asarray(rate, dtype=np.float64)
        s.rate[0] = s.rate_mean[0]
        return self

    def uavs(self, xyz: Sequence[Sequence[float]], battery: Sequence[float] | None = None) -> Scene:
        s = self.state
        s.uav_pos[0] = np.asarray(xyz, dtype=np.float64)
        if battery is not None:
            s.battery[0] = np.asarray(battery, dtype=np.float64)
        return self

    def step(self, *actions: Sequence[float]) -> tuple[Any, Any, Any, Any, dict[str, Any]]:
        """One slot; one (v_x, v_y, v_z) per UAV, zeros (hover) when none are given."""
        m = self.env.num_agents
        a = np.zeros((1, m, 3)) if not actions else np.asarray([actions], dtype=np.float64)
        return self.env.step(a)


def use_backend(env: BSSNVecEnv, backend: str | None) -> BSSNVecEnv:
    """Make ``env`` step with ``backend`` (None: the core's default)."""
    if backend is not None:
        env.core.backend = backend
    return env


@pytest.fixture(params=BACKENDS)
def backend(request: pytest.FixtureRequest) -> str | None:
    return request.param  # type: ignore[no-any-return]


@pytest.fixture
def make_vec(backend: str | None) -> Any:
    """``make_vec(num_envs, overrides)``: ``mcec.make_vec_env`` on each backend in turn."""

    def make(num_envs: int = 1, overrides: Mapping[str, Any] | None = None) -> BSSNVecEnv:
        return use_backend(mcec.make_vec_env(num_envs, overrides=overrides), backend)

    return make


@pytest.fixture
def scene(backend: str | None) -> Any:
    """``scene(num_uavs, num_nodes, overrides)``: a reset :class:`Scene` with constant rates,
    stepping with each backend of the core in turn."""

    def make(
        num_uavs: int = 1, num_nodes: int = 1, overrides: Mapping[str, Any] | None = None
    ) -> Scene:
        ov = {
            "scenario.num_uavs": num_uavs,
            "scenario.num_nodes": num_nodes,
            "nodes.consumption_process": "constant",
            **(overrides or {}),
        }
        env = use_backend(mcec.make_vec_env(1, overrides=ov), backend)
        env.reset(seed=0)
        return Scene(env)

    return make


def pytest_sessionfinish(session: pytest.Session, exitstatus: int) -> None:
    """A skipped test fails the run: every test here checks something the suite must check
    (a renamed optional env once skipped the PettingZoo smoke test silently). Deselection by
    marker (``-m "not expensive"``) is not a skip."""
    reporter = session.config.pluginmanager.get_plugin("terminalreporter")
    skipped = reporter.stats.get("skipped", []) if reporter is not None else []
    if skipped and exitstatus == 0:
        reporter.write("\n")
        reporter.write_line(f"FAILED: {len(skipped)} test(s) skipped; a skip is a failure here "
                            "(tests/conftest.py)", red=True)
        session.exitstatus = pytest.ExitCode.TESTS_FAILED
