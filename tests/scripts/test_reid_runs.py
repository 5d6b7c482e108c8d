"""scripts/reid_runs.py: run folders named by an old identity rule get their current id."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import yaml

from mcec.experiments import expand, load_sweep

ROOT = Path(__file__).resolve().parents[2]
_PATH = ROOT / "scripts" / "reid_runs.py"
_spec = importlib.util.spec_from_file_location("reid_runs", _PATH)
assert _spec is not None and _spec.loader is not None
reid_runs = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(reid_runs)


def test_renames_only_folders_whose_name_is_not_their_spec_s_id(tmp_path: Path) -> None:
    runs = [r.run for r in expand(*load_sweep(ROOT / "configs" / "sweeps" / "tiny.yaml"))]
    learned = next(r for r in runs if r.kind == "learned")
    heuristic = next(r for r in runs if r.kind == "heuristic")
    sweep = tmp_path / "sweep"
    stale = sweep / "runs" / f"{learned.method}-s{learned.seed}-000000000000"
    current = sweep / "runs" / heuristic.run_id
    for folder, spec in ((stale, learned), (current, heuristic)):
        folder.mkdir(parents=True)
        (folder / "run.yaml").write_text(yaml.safe_dump(spec.model_dump(mode="json")))
    (sweep / "runs" / "not-a-run").mkdir()  # no run.yaml: ignored
    moves, shared = reid_runs.renames(sweep)
    assert moves == [(stale, stale.with_name(learned.run_id))] and shared == []
    shared_spec = learned.model_copy(update={"shared_training": "maddpg-s0-abc"})
    (stale / "run.yaml").write_text(yaml.safe_dump(shared_spec.model_dump(mode="json")))
    assert reid_runs.renames(sweep) == ([], [stale])  # linked to trained/ by name: left alone
