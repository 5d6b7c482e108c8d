"""Experiments: runs, sweeps, backends and the results index.

    from mcec.experiments import load_results, load_sweep, run_sweep
    result = run_sweep("configs/sweeps/tiny.yaml", "runs/sweeps/tiny")   # local process pool
    df = load_results("runs/sweeps/tiny")                                 # one row per run

See ``docs/reproduce.md``.
"""

from mcec.experiments.backends import LocalBackend, RayBackend, SerialBackend, make_backend
from mcec.experiments.expand import SweepRun, expand, load_sweep
from mcec.experiments.presets import reproduce_preset, sweep_file
from mcec.experiments.results import load_frames, load_manifests, load_results
from mcec.experiments.runner import RunOutcome, SweepResult, execute_run, run_sweep
from mcec.experiments.spec import EvalSpec, RunSpec, SweepSpec

__all__ = [
    "EvalSpec",
    "LocalBackend",
    "RayBackend",
    "RunOutcome",
    "RunSpec",
    "SerialBackend",
    "SweepResult",
    "SweepRun",
    "SweepSpec",
    "execute_run",
    "expand",
    "load_frames",
    "load_manifests",
    "load_results",
    "load_sweep",
    "make_backend",
    "reproduce_preset",
    "run_sweep",
    "sweep_file",
]
