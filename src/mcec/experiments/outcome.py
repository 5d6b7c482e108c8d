"""What became of one run: the type the runner returns and the backends pass on."""

from __future__ import annotations

from dataclasses import dataclass, field

from mcec.experiments.spec import RunSpec


@dataclass(frozen=True)
class RunOutcome:
    """What became of one run. ``status``: done, skipped (already done), failed."""

    run_id: str
    method: str
    seed: int | None
    status: str
    wall_s: float = 0.0
    error: str | None = None
    metrics: dict[str, float] = field(default_factory=dict)


def failed_outcome(run: RunSpec, error: str) -> RunOutcome:
    return RunOutcome(run.run_id, run.method, run.seed, "failed", error=error)
