"""mcec.evaluate and mcec.train: the command line's routes from Python."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

import mcec

SHORT = {"scenario.episode_steps": 20}


def test_evaluate_a_heuristic_on_held_out_maps() -> None:
    res = mcec.evaluate("njnp", seeds=3, layouts=2, overrides=SHORT, request_threshold=0.95)
    assert len(res.episodes) == 6 and set(res.episodes["layout_set"]) == {"heldout"}
    assert res.params["request_threshold"] == 0.95
    own = mcec.evaluate("njnp", seeds=3, overrides=SHORT)
    assert set(own.episodes["layout"]) == {0}


def test_train_then_evaluate_the_run(tmp_path: Path) -> None:
    run = mcec.train("iddpg", overrides=SHORT, out=tmp_path / "run", episodes=2, num_envs=2,
                     warmup_steps=20, batch_size=16, tensorboard=False)
    assert (run / "summary.json").is_file()
    res = mcec.evaluate(run, seeds=2, overrides=SHORT)
    assert len(res.episodes) == 2
    with pytest.raises(TypeError, match="heuristic"):
        mcec.evaluate(run, seeds=1, overrides=SHORT, request_threshold=0.9)


def test_import_mcec_does_not_load_torch() -> None:
    code = "import sys, mcec; assert 'torch' not in sys.modules; mcec.evaluate; print('ok')"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert out.returncode == 0 and out.stdout.strip() == "ok", out.stderr
