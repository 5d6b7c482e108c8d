"""Task functions that kill their worker process, for the backends' retry tests."""

from __future__ import annotations

import os
from pathlib import Path

from mcec.experiments import RunOutcome, RunSpec

RUN = RunSpec(method="njnp", seed=None, env={}, controller={})


def crash_once(run: RunSpec, marker: str) -> RunOutcome:
    """Kill the worker process the first time (as the OOM killer would), succeed after."""
    path = Path(marker)
    if not path.exists():
        path.write_text("crashed once")
        os._exit(3)
    return RunOutcome(run.run_id, run.method, run.seed, "done")


def crash_always(run: RunSpec, marker: str) -> RunOutcome:
    os._exit(3)
