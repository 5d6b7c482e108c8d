"""Write tests/algos/data/trainer-pins.npz: the pinned runs of tests/algos/regression_pins.py as
the code now trains them. Run it only on code whose behaviour is the reference (issue 23):

    .venv/bin/python scripts/pin_trainer.py
"""

from __future__ import annotations

import sys
import tempfile
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests" / "algos"))

from regression_pins import PIN_FILE, PINS, run_pin


def main() -> None:
    arrays: dict[str, np.ndarray] = {}
    with tempfile.TemporaryDirectory() as tmp:
        for name in PINS:
            for key, value in run_pin(name, Path(tmp) / name).items():
                arrays[f"{name}/{key}"] = value
    PIN_FILE.parent.mkdir(parents=True, exist_ok=True)
    np.savez_compressed(PIN_FILE, **arrays)
    print(f"{PIN_FILE}: {len(arrays)} arrays, {PIN_FILE.stat().st_size} bytes")


if __name__ == "__main__":
    main()
