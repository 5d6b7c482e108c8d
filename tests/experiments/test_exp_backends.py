"""A worker that dies is retried by the local pool (on a fresh pool); Ray's retries are checked
with the Ray sweep in test_exp_runner.py, so that the session starts one Ray only."""

from __future__ import annotations

from pathlib import Path

from exp_helpers import RUN, crash_always, crash_once

from mcec.experiments import LocalBackend


def test_local_pool_resubmits_after_a_worker_died(tmp_path: Path) -> None:
    backend = LocalBackend(max_workers=1, max_retries=1)
    [ok] = list(backend.run(crash_once, [(RUN, str(tmp_path / "m1"))]))
    assert ok.status == "done" and (tmp_path / "m1").is_file()
    [bad] = list(backend.run(crash_always, [(RUN, str(tmp_path / "m2"))]))
    assert bad.status == "failed" and bad.error is not None and "worker process died" in bad.error
