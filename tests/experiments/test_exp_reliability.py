"""A sweep's runs have one writer each, a training log that is not whole is not marked done, and
pool workers die with their driver."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path
from typing import Any

import pytest

from mcec.experiments import execute_run, expand, load_sweep
from mcec.experiments import runfolder as rf
from mcec.experiments.runner import _lock


def _runs(tiny_sweep: Path) -> dict[str, Any]:
    spec, base = load_sweep(tiny_sweep)
    return {r.run.method: r.run for r in expand(spec, base)}


def test_a_second_writer_is_refused(tiny_sweep: Path, tmp_path: Path) -> None:
    run = _runs(tiny_sweep)["njnp"]
    held = _lock(tmp_path / "run")
    assert held is not None
    out = execute_run(run, tmp_path / "run")
    assert out.status == "failed" and "another process is writing" in str(out.error)
    assert not rf.is_done(tmp_path / "run")
    # the sweep's summary points at a traceback only where one was written
    import io
    from types import SimpleNamespace

    from mcec.commands.sweep import summarize

    result = SimpleNamespace(spec=SimpleNamespace(name="s"), out=tmp_path, failed=[out],
                             count=lambda status: int(status == "failed"))
    (tmp_path / "runs").mkdir()
    text = io.StringIO()
    assert summarize(result, text) == 1
    assert "another process is writing" in text.getvalue() and "traceback" not in text.getvalue()
    held.close()
    assert execute_run(run, tmp_path / "run").status == "done"


def test_a_broken_training_log_is_not_marked_done(tiny_sweep: Path, tmp_path: Path,
                                                  monkeypatch: pytest.MonkeyPatch) -> None:
    import mcec.experiments.runner as runner

    run = _runs(tiny_sweep)["maddpg"]
    train = runner._train

    def train_then_duplicate_a_row(r: Any, train_dir: Path) -> float:
        wall = train(r, train_dir)
        lines = (train_dir / "metrics.csv").read_text().splitlines(keepends=True)
        (train_dir / "metrics.csv").write_text("".join([*lines, lines[-1]]))  # a second writer
        return wall

    monkeypatch.setattr(runner, "_train", train_then_duplicate_a_row)
    out = execute_run(run, tmp_path / "run")
    assert out.status == "failed" and "episodes are not 1.." in str(out.error)
    assert not rf.is_done(tmp_path / "run")


def test_pool_workers_die_with_their_driver(tmp_path: Path) -> None:
    driver = textwrap.dedent("""
        import multiprocessing, os, sys, time
        from concurrent.futures import ProcessPoolExecutor
        from mcec.experiments.backends import die_with_parent
        if __name__ == "__main__":
            pool = ProcessPoolExecutor(1, mp_context=multiprocessing.get_context("spawn"),
                                       initializer=die_with_parent, initargs=(os.getpid(),))
            print(pool.submit(os.getpid).result(), flush=True)
            pool.submit(time.sleep, 120)
            time.sleep(120)
    """)
    script = tmp_path / "driver.py"
    script.write_text(driver)
    proc = subprocess.Popen([sys.executable, str(script)], stdout=subprocess.PIPE, text=True)
    assert proc.stdout is not None
    worker = int(proc.stdout.readline())
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    deadline = time.monotonic() + 10
    while time.monotonic() < deadline:
        try:
            os.kill(worker, 0)
        except ProcessLookupError:
            return
        time.sleep(0.1)
    os.kill(worker, signal.SIGKILL)
    pytest.fail("the pool worker outlived its driver by 10 s")


def test_a_ray_task_dies_with_the_driver_it_watches(tmp_path: Path) -> None:
    # A Ray worker's parent is the raylet, so it watches the driver's pid instead: here a
    # stand-in driver (a sleeping process) is killed, and the guarded task's process follows.
    driver = subprocess.Popen([sys.executable, "-c", "import time; time.sleep(120)"])
    task = textwrap.dedent(f"""
        import os, sys, time
        from mcec.experiments.backends import guarded_run
        def fn(spec, root):
            print(os.getpid(), flush=True)
            time.sleep(120)
        guarded_run(fn, {driver.pid}, None, "")
    """)
    proc = subprocess.Popen([sys.executable, "-c", task], stdout=subprocess.PIPE, text=True)
    assert proc.stdout is not None
    int(proc.stdout.readline())
    driver.kill()
    driver.wait()
    try:
        assert proc.wait(timeout=10) == 1
    except subprocess.TimeoutExpired:
        proc.kill()
        pytest.fail("the task outlived its driver by 10 s")
