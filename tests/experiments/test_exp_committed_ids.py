"""Every committed results/NAME folder still names the runs its sweep file expands to: a change
to a config's fields (moved into a section, retired, added) must leave earlier run identities
alone (mcec.config.legacy, mcec.experiments.spec.IDENTITY_NEUTRAL)."""

from __future__ import annotations

from pathlib import Path

import pytest

from mcec.experiments import expand, load_sweep

ROOT = Path(__file__).resolve().parents[2]
KNOWN = {
    # Trained with hand_backward: true, the trainer's default until it became opt-in; the sweep
    # file does not set it (delta-noise.yaml does, for the same reason), so it now expands to
    # hand_backward: false. The only field that differs (checked 2026-12-22).
    "charge-kl-long-heldout": {"maddpg-s0-d507ae942187", "maddpg-s1-8a4dfa16baa3",
                               "maddpg-s2-be4f0867a153", "prior-s0-257bd5c15426",
                               "prior-s1-7025f75d14dd", "prior-s2-d8eeb40df87e"},
}
FOLDERS = sorted(d.name for d in (ROOT / "results").iterdir()
                 if (d / "runs").is_dir() and (ROOT / "configs" / "sweeps" / f"{d.name}.yaml")
                 .is_file())


def test_there_are_committed_sweeps() -> None:
    assert len(FOLDERS) >= 8


@pytest.mark.parametrize("name", FOLDERS)
def test_committed_runs_keep_their_ids(name: str) -> None:
    spec, base = load_sweep(ROOT / "configs" / "sweeps" / f"{name}.yaml")
    ids = {r.run.run_id for r in expand(spec, base)}
    have = {p.name for p in (ROOT / "results" / name / "runs").iterdir() if p.is_dir()}
    assert have - ids == KNOWN.get(name, set())
