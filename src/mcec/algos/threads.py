"""CPU threading for training: torch's intra-op threads, and Numba's kept out of their way.

The simulator's compiled kernel (``mcec.sim.kernel``) uses Numba. Numba's default OpenMP threading
layer and torch's OpenMP runtime fight over the cores: measured here, one MADDPG update went from
~15 ms to ~500 ms once the Numba kernel had stepped the env. Training batches are small (the
kernel runs serially below 256 environments anyway), so the trainer gives Numba its workqueue
layer and one thread.
"""

from __future__ import annotations

import sys

import torch


def configure_threads(torch_threads: int) -> None:
    """``torch.set_num_threads(torch_threads)``; Numba (if loaded) to one workqueue thread."""
    torch.set_num_threads(torch_threads)
    numba = sys.modules.get("numba")
    if numba is None:
        return
    try:
        from numba.np.ufunc import parallel

        if not getattr(parallel, "_is_initialized", True):
            numba.config.THREADING_LAYER = "workqueue"
        numba.set_num_threads(1)
    except (ImportError, AttributeError, ValueError):  # pragma: no cover - other numba versions
        pass
