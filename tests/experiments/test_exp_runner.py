"""Sweeps through the CLI with a tiny budget: the local process pool and Ray agree (and Ray
retries a dead worker), an interrupted sweep resumes, a failed run is reported and the others
complete."""

from __future__ import annotations

import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import exp_helpers
import pandas as pd
import pytest

from mcec.cli import main
from mcec.experiments import RayBackend, load_results
from mcec.sim.core import EPISODE_METRICS

METRICS = list(EPISODE_METRICS)


def _metrics(df: pd.DataFrame) -> pd.DataFrame:
    cols = ["run_id", "method", "seed", "status", "n_episodes", *METRICS,
            *[f"{m}_std" for m in METRICS]]
    return df[cols].sort_values("run_id", ignore_index=True)


def test_sweep_local_and_ray_agree_and_ray_retries(
        tiny_sweep: Path, tmp_path: Path, ray_cluster: Any,
        capsys: pytest.CaptureFixture[str]) -> None:
    local, ray_out = tmp_path / "local", tmp_path / "ray"
    assert main(["sweep", str(tiny_sweep), "--out", str(local)]) == 0
    assert "6 done, 0 skipped" in capsys.readouterr().out
    assert main(["sweep", str(tiny_sweep), "--out", str(ray_out), "--backend", "ray"]) == 0
    assert "6 done, 0 skipped" in capsys.readouterr().out
    a, b = load_results(local), load_results(ray_out)
    assert len(a) == 6 and (a["status"] == "done").all()
    assert set(a["kind"]) == {"learned", "heuristic"}
    assert (a["n_episodes"] == 3).all()
    pd.testing.assert_frame_equal(_metrics(a), _metrics(b))  # exactly, not approximately
    index = pd.read_csv(local / "results.csv")
    assert sorted(index["run_id"]) == sorted(a["run_id"])
    run = Path(a.loc[a["method"] == "maddpg", "path"].iloc[0])
    for name in ("run.yaml", "done", "trajectory.npz", "train/metrics.csv", "eval/episodes.csv",
                 "eval/timeseries.csv", "eval/summary.csv", "eval/seeds.json"):
        assert (run / name).is_file(), name
    assert main(["sweep", str(tiny_sweep), "--out", str(local)]) == 0  # nothing left to do
    assert "0 done, 6 skipped" in capsys.readouterr().out
    both = load_results(tmp_path)  # a folder of sweep folders: each keeps its own runs
    assert both["sweep"].value_counts().to_dict() == {"local/tiny": 6, "ray/tiny": 6}

    # A task whose worker process dies is retried (Ray's max_retries). Ray's workers cannot
    # import the tests' helper module: ship it by value.
    ray_cluster.cloudpickle.register_pickle_by_value(exp_helpers)
    marker = tmp_path / "crashed"
    [ok] = list(RayBackend(max_retries=2).run(exp_helpers.crash_once,
                                              [(exp_helpers.RUN, str(marker))]))
    assert ok.status == "done" and marker.is_file()


def test_interrupted_sweep_skips_completed_runs(tiny_sweep: Path, tmp_path: Path,
                                                capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "sweep"
    cmd = [sys.executable, "-m", "mcec.cli", "sweep", str(tiny_sweep), "--out", str(out),
           "--workers", "1"]
    proc = subprocess.Popen(cmd, start_new_session=True, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    try:
        deadline = time.monotonic() + 120
        while not list(out.glob("runs/*/done")):
            assert proc.poll() is None, "the sweep ended before it could be interrupted"
            assert time.monotonic() < deadline, "no run finished within 120 s"
            time.sleep(0.02)
    finally:
        os.killpg(proc.pid, signal.SIGKILL)  # the driver and its worker, as a power cut would
        proc.wait()
    before = {p.parent.name: p.stat().st_mtime_ns for p in out.glob("runs/*/done")}
    assert 1 <= len(before) < 6
    # Started again (in this process: the skipping is the driver's, whatever the backend).
    assert main(["sweep", str(tiny_sweep), "--out", str(out), "--backend", "serial"]) == 0
    text = capsys.readouterr().out
    assert f"{6 - len(before)} done, {len(before)} skipped" in text
    after = {p.parent.name: p.stat().st_mtime_ns for p in out.glob("runs/*/done")}
    assert len(after) == 6
    assert all(after[k] == v for k, v in before.items())  # completed runs were not redone


def test_failed_run_is_reported_and_the_others_complete(
        write_sweep: Any, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    # A device the worker cannot have fails inside the trainer, at run time.
    path = write_sweep("fails", methods=["maddpg", "njnp"], seeds=[0],
                       grid={"train.device": ["cpu", "cuda:99"]})
    out = tmp_path / "out"
    assert main(["sweep", str(path), "--out", str(out), "--backend", "serial"]) == 1
    text = capsys.readouterr().out
    assert "2 done, 0 skipped (already done), 1 failed" in text
    assert re.search(r"FAILED maddpg-s0-[0-9a-f]{12}: \w+", text)
    df = load_results(out)
    bad = df[df["status"] == "failed"]
    assert len(bad) == 1 and bad["train.device"].iloc[0] == "cuda:99"
    assert "Traceback" in (Path(bad["path"].iloc[0]) / "error.txt").read_text()
    assert set(df.loc[df["status"] == "done", "method"]) == {"maddpg", "njnp"}
    assert len(df[df["method"] == "njnp"]) == 2  # one heuristic run stands for both devices
    assert main(["sweep", str(path), "--out", str(out), "--backend", "serial"]) == 1
    assert "0 done, 2 skipped (already done), 1 failed" in capsys.readouterr().out





def test_pretrained_runs_play_committed_archives(write_sweep: Any, tmp_path: Path) -> None:
    """pretrained: a method played from a training folder as `mcec archive` commits it
    (metrics.csv gzipped, one checkpoint) is evaluated and marked done, with its curve."""
    from mcec.experiments.archive import archive

    first = write_sweep("first", methods=["maddpg"], seeds=[0])
    out = tmp_path / "first-out"
    assert main(["sweep", str(first), "--out", str(out), "--backend", "serial"]) == 0
    archive(out, tmp_path / "results" / "first")
    folder = next((tmp_path / "results" / "first" / "runs").glob("maddpg-s0-*"))
    assert (folder / "train" / "metrics.csv.gz").is_file()
    assert not (folder / "train" / "metrics.csv").exists()
    again = write_sweep("again", methods=["kept", "njnp"], seeds=[0],
                        pretrained={"kept": [str(folder)]})
    out2 = tmp_path / "again-out"
    assert main(["sweep", str(again), "--out", str(out2), "--backend", "serial"]) == 0
    kept = next((out2 / "runs").glob("kept-s0-*"))
    assert (kept / "done").is_file() and (kept / "eval" / "episodes.csv").is_file()
    # the same archive in another checkout is the same run: the identity is not the path
    import shutil

    from mcec.experiments import expand, load_sweep

    moved = tmp_path / "elsewhere" / folder.name
    shutil.copytree(folder, moved)
    there = write_sweep("there", methods=["kept", "njnp"], seeds=[0],
                        pretrained={"kept": [str(moved)]})
    ids = {r.run.run_id for r in expand(*load_sweep(there)) if r.run.method == "kept"}
    assert ids == {kept.name}
