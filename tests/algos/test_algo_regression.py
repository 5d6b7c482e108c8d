"""The trainer's behaviour pinned for its redesign (issue 23): three short fixed-seed runs (the
paper-faithful MADDPG, MATD3, the set-network pointer configuration) give the metrics.csv and
final actor weights that the reference code gave (tests/algos/data/trainer-pins.npz, written by
scripts/pin_trainer.py). Stated rounding: rtol 1e-5 (float32 training; summation order may
differ across CPUs and across the hand-written and autograd backward)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from regression_pins import PIN_FILE, PINS, run_pin

RTOL, ATOL = 1e-5, 1e-7


@pytest.fixture(scope="module")
def pins() -> dict[str, np.ndarray]:
    with np.load(PIN_FILE) as data:
        return {k: data[k] for k in data.files}


@pytest.mark.parametrize("name", sorted(PINS))
def test_training_matches_the_pinned_run(name: str, pins: dict[str, np.ndarray],
                                         tmp_path: Path) -> None:
    want = {k.split("/", 1)[1]: v for k, v in pins.items() if k.startswith(f"{name}/")}
    got = run_pin(name, tmp_path / name)
    assert sorted(got) == sorted(want), "metrics columns or actor parameters changed"
    assert len(got["metrics/episode"]) == len(want["metrics/episode"])
    assert np.any(want["metrics/updates"] > 0)  # the pin covers updates, not only warm-up
    for key in sorted(want):
        np.testing.assert_allclose(got[key], want[key], rtol=RTOL, atol=ATOL, equal_nan=True,
                                   err_msg=f"{name}: {key}")
