"""Execute runs and sweeps.

:func:`execute_run` is what a worker runs: train (learned methods, through
:class:`mcec.algos.Trainer`), evaluate on the held-out seeds (:func:`mcec.evaluation.evaluate`),
record the first episode, and write the ``done`` marker last. It never raises for the run's own
failure: the traceback goes to ``error.txt`` and the outcome says ``failed``, so one bad run does
not stop a sweep. :func:`run_sweep` expands a sweep, skips the runs whose folder is done, hands
the rest to a backend (:mod:`mcec.experiments.backends`) and refreshes the results index.

An interrupted learned run that left a checkpoint continues from it (the trainer's resume is
exact); otherwise a run that did not finish starts again from the beginning.
"""

from __future__ import annotations

import platform
import shutil
import time
import traceback
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import yaml

from mcec.experiments import runfolder as rf
from mcec.experiments.expand import SweepRun, expand, load_sweep
from mcec.experiments.outcome import RunOutcome
from mcec.experiments.spec import RunSpec, SweepSpec

if TYPE_CHECKING:
    from mcec.experiments.backends import Backend

HEADLINE = ("episode_reward", "avg_residual_energy_j", "throughput_kbps", "survival_rate",
            "dead_nodes")


RUN_PACKAGES = ("mcec", "numpy", "torch", "numba", "pandas", "scipy", "scikit-learn")


def versions(packages: tuple[str, ...] = RUN_PACKAGES) -> dict[str, str]:
    """Versions of Python, the platform and ``packages`` ("not installed" where missing)."""
    from importlib import metadata

    out = {"python": platform.python_version(), "platform": platform.platform()}
    for pkg in packages:
        try:
            out[pkg] = metadata.version(pkg)
        except metadata.PackageNotFoundError:
            out[pkg] = "not installed"
    return out


def _prepare(run: RunSpec, run_dir: Path) -> None:
    """Start (or restart) a run folder: keep a learned run's checkpoints, drop the rest."""
    run_dir.mkdir(parents=True, exist_ok=True)
    shutil.rmtree(run_dir / rf.EVAL_DIR, ignore_errors=True)
    for name in (rf.ERROR, rf.TRAJECTORY):
        (run_dir / name).unlink(missing_ok=True)
    train_dir = run_dir / rf.TRAIN_DIR
    if train_dir.is_symlink():
        train_dir.unlink()
    elif train_dir.exists() and not any((train_dir / "checkpoints").glob("ckpt-*.pt")):
        shutil.rmtree(train_dir)
    text = yaml.safe_dump(run.model_dump(mode="json"), sort_keys=False)
    rf.atomic_write_text(run_dir / rf.RUN_YAML, text)


def _train(run: RunSpec, train_dir: Path) -> float:
    """Train (or continue training) a learned run; returns the training wall time in s."""
    from mcec.algos import CheckpointError, TrainConfig, bssn_factory, make_trainer, resume_trainer
    from mcec.config import EnvConfig

    assert run.train is not None and run.train_env is not None
    t0 = time.perf_counter()
    env_cfg = EnvConfig.model_validate(run.train_env)
    trainer = None
    if any((train_dir / "checkpoints").glob("ckpt-*.pt")):
        try:
            trainer = resume_trainer(train_dir)
        except CheckpointError:
            shutil.rmtree(train_dir)
    if trainer is None:
        trainer = make_trainer(TrainConfig.model_validate(run.train), bssn_factory(env_cfg),
                               train_dir, env_cfg)
    trainer.train()
    return time.perf_counter() - t0


def _train_shared(run: RunSpec, run_dir: Path) -> float:
    """Train ``run.shared_training`` once, under an exclusive lock so that parallel workers
    wait for it instead of training it twice, then link ``run_dir/train`` to it; returns this
    run's training wall time (0 when another run trained it)."""
    import fcntl

    assert run.shared_training is not None
    shared = run_dir.parent.parent / rf.TRAINED_DIR / run.shared_training
    shared.mkdir(parents=True, exist_ok=True)
    wall = 0.0
    with open(shared / ".lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)  # released when the file closes
        if not (shared / rf.TRAINED_MARKER).is_file():
            wall = _train(run, shared / rf.TRAIN_DIR)
            rf.atomic_write_text(shared / rf.TRAINED_MARKER, f"{run.run_id}\n")
    target = Path("..") / ".." / rf.TRAINED_DIR / run.shared_training / rf.TRAIN_DIR
    (run_dir / rf.TRAIN_DIR).symlink_to(target, target_is_directory=True)
    return wall


def _adopt_training(run: RunSpec, train_dir: Path) -> None:
    """A pretrained run: copy its finished training folder (curves, summary, checkpoints) into
    the run folder, so that the run folder holds what its report draws."""
    assert run.pretrained is not None
    src = Path(run.pretrained)
    if not any((src / "checkpoints").glob("*.pt")):
        raise FileNotFoundError(f"{src}: no checkpoint to evaluate")
    shutil.copytree(src, train_dir, dirs_exist_ok=True,
                    ignore=shutil.ignore_patterns("tb", "*.tmp-*"))


def _policy(run: RunSpec, run_dir: Path, env_cfg: Any) -> Any:
    if run.kind == "learned":
        from mcec.algos import load_policy

        return load_policy(run_dir / rf.TRAIN_DIR, env_cfg)
    from mcec.experiments.names import heuristic_base
    from mcec.policies import make_policy

    return make_policy(heuristic_base(run.method), **(run.controller or {}))


def _lock(path: Path) -> Any:
    """An exclusive, non-blocking lock on ``path/.lock`` (the open file; closing it releases the
    lock), or None when another process holds it: one writer per run folder."""
    import fcntl

    path.mkdir(parents=True, exist_ok=True)
    f = open(path / ".lock", "w")  # noqa: SIM115 - held for the run, closed by the caller
    try:
        fcntl.flock(f, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        f.close()
        return None
    return f


def check_training(train_dir: Path) -> None:
    """Before ``done``: the training log is whole, episodes 1..N once each and in order, N the
    summary's count (a second writer or a cut write would break it). ValueError otherwise."""
    import json

    import pandas as pd

    from mcec.algos.logger import metrics_file

    summary = train_dir / "summary.json"
    # metrics.csv.gz where the training folder comes from an archive (a pretrained run)
    metrics = metrics_file(train_dir) or train_dir / "metrics.csv"
    if not summary.is_file():
        raise ValueError(f"{train_dir}: no summary.json: the training did not finish")
    episodes = int(json.loads(summary.read_text())["episodes"])
    got = (pd.read_csv(metrics)["episode"].tolist()
           if metrics.is_file() and metrics.stat().st_size > 0 else [])
    if got != list(range(1, episodes + 1)):
        raise ValueError(f"{metrics}: episodes are not 1..{episodes} once each in order "
                         f"({len(got)} rows); the run is redone")


def execute_run(run: RunSpec, run_dir: str | Path) -> RunOutcome:
    """Run ``run`` in ``run_dir`` unless it is done already (see the module doc)."""
    path = Path(run_dir)
    if rf.is_done(path):
        return RunOutcome(run.run_id, run.method, run.seed, "skipped")
    t0 = time.perf_counter()
    lock = _lock(path)
    if lock is None:
        return RunOutcome(run.run_id, run.method, run.seed, "failed",
                          error=f"{path}: another process is writing this run folder")
    try:
        import mcec.sim.core  # noqa: F401  (loads Numba, if installed, before it is configured)
        from mcec.algos.threads import configure_threads
        from mcec.config import EnvConfig
        from mcec.evaluation import eval_seeds, evaluate_layouts, heldout_layouts, write_run
        from mcec.experiments.trajectory import record_trajectory, save_trajectory

        threads = int(run.train["torch_threads"]) if run.train else 1
        configure_threads(threads)
        _prepare(run, path)
        train_s = 0.0
        if run.pretrained is not None:
            _adopt_training(run, path / rf.TRAIN_DIR)
        elif run.shared_training is not None:
            train_s = _train_shared(run, path)
        elif run.kind == "learned":
            train_s = _train(run, path / rf.TRAIN_DIR)
        env_cfg = EnvConfig.model_validate(run.env)
        seeds = eval_seeds(run.eval.seeds)
        t1 = time.perf_counter()
        layouts = heldout_layouts(run.eval.layouts)
        res = evaluate_layouts(_policy(run, path, env_cfg), env_cfg, seeds, layouts,
                               run.eval.episodes, run.eval.timeseries_episodes)
        res.controller = run.method
        res.episodes["controller"] = run.method
        res.timeseries["controller"] = run.method
        summary = write_run(path / rf.EVAL_DIR, [res], env_cfg, seeds, run.eval.episodes,
                            settings={"run_id": run.run_id, "method": run.method,
                                      "seed": run.seed}, layouts=layouts)
        eval_s = time.perf_counter() - t1
        if run.eval.trajectory:
            traj = record_trajectory(_policy(run, path, env_cfg), env_cfg, seeds[0])
            save_trajectory(path / rf.TRAJECTORY, traj)
        if run.kind == "learned":
            check_training(path / rf.TRAIN_DIR)
        means = summary.set_index("metric")["mean"]
        metrics = {k: float(means[k]) for k in HEADLINE if k in means}
        wall = time.perf_counter() - t0
        rf.write_done(path, {"run_id": run.run_id, "method": run.method, "seed": run.seed,
                             "wall_s": round(wall, 3), "train_s": round(train_s, 3),
                             "eval_s": round(eval_s, 3), "metrics": metrics,
                             "finished": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
                             "versions": versions()})
        return RunOutcome(run.run_id, run.method, run.seed, "done", wall, metrics=metrics)
    except Exception as exc:  # a failed run is reported, never fatal to the sweep
        path.mkdir(parents=True, exist_ok=True)
        (path / rf.ERROR).write_text(traceback.format_exc())
        return RunOutcome(run.run_id, run.method, run.seed, "failed",
                          time.perf_counter() - t0, error=f"{type(exc).__name__}: {exc}")
    finally:
        lock.close()  # releases the lock


@dataclass
class SweepResult:
    """The outcome of :func:`run_sweep`: one entry per run of the sweep."""

    spec: SweepSpec
    out: Path
    outcomes: list[RunOutcome]

    def count(self, status: str) -> int:
        return sum(o.status == status for o in self.outcomes)

    @property
    def failed(self) -> list[RunOutcome]:
        return [o for o in self.outcomes if o.status == "failed"]


def schedule(runs: Sequence[RunSpec]) -> list[RunSpec]:
    """The order runs are handed to the workers: longest first, for better packing; among equal
    costs, the first run of every shared training before the second of any, so that workers
    train different things instead of waiting on one training's lock. Stable otherwise."""
    seen: dict[str, int] = {}
    keys = []
    for r in runs:
        k = 0
        if r.shared_training is not None:
            k = seen.get(r.shared_training, 0)
            seen[r.shared_training] = k + 1
        keys.append((-r.cost, k))
    return [r for _, r in sorted(zip(keys, runs, strict=True), key=lambda p: p[0])]


def extensions(spec: SweepSpec, out: Path) -> list[dict[str, Any]]:
    """The sweep's ``history``: every time its training seeds, evaluation seeds or held-out
    layouts changed while some of its runs were done already (seeds added after a look at
    results, which the report must say), kept from the manifest before this one."""
    path = out / rf.SWEEPS_DIR / f"{spec.name}.yaml"
    if not path.is_file():
        return []
    before = yaml.safe_load(path.read_text()) or {}
    history = list(before.get("history") or [])
    old = before.get("spec") or {}
    done = [r["run_id"] for r in before.get("runs", [])
            if rf.is_done(out / rf.RUNS_DIR / str(r["run_id"]))]
    if not done:
        return history
    entry: dict[str, Any] = {}
    old_seeds, new_seeds = list(old.get("seeds") or []), list(spec.seeds)
    if old_seeds != new_seeds:
        entry["training_seeds_added"] = [s for s in new_seeds if s not in old_seeds]
        entry["training_seeds_removed"] = [s for s in old_seeds if s not in new_seeds]
    old_eval = old.get("eval") or {}
    for key in ("seeds", "layouts", "episodes"):
        was, now = old_eval.get(key, 0 if key == "layouts" else None), getattr(spec.eval, key)
        if was is not None and was != now:
            entry[f"eval_{key}"] = [was, now]
    new = spec.model_dump(mode="json")
    old_methods, new_methods = list(old.get("methods") or []), list(spec.methods)
    if old_methods != new_methods:
        entry["methods_added"] = [m for m in new_methods if m not in old_methods]
        entry["methods_removed"] = [m for m in old_methods if m not in new_methods]
    for key in ("hypothesis", "tuned"):
        if old.get(key) != new.get(key):
            entry[f"{key}_changed"] = True
    if entry:
        history.append({"when": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
                        "runs_done_before": len(done), **entry})
    return history


def write_manifest(spec: SweepSpec, runs: Sequence[SweepRun], out: Path,
                   history: Sequence[dict[str, Any]] = ()) -> Path:
    """``out/sweeps/NAME.yaml``: the spec, per run the grid points it stands for, and the
    :func:`extensions` history."""
    manifest = {"name": spec.name, "grid": list(spec.grid), "history": list(history),
                "runs": [{"run_id": r.run.run_id, "method": r.run.method, "seed": r.run.seed,
                          "points": list(r.points)} for r in runs],
                "spec": spec.model_dump(mode="json")}
    path = out / rf.SWEEPS_DIR / f"{spec.name}.yaml"
    rf.atomic_write_text(path, yaml.safe_dump(manifest, sort_keys=False))
    return path


def run_sweep(spec: SweepSpec | str | Path, out: str | Path, backend: Backend | None = None,
              on_outcome: Callable[[RunOutcome, int, int], None] | None = None,
              base_dir: Path | None = None) -> SweepResult:
    """Run every run of a sweep (a spec or a sweep file) that is not done yet in ``out``.

    Args:
        spec: a :class:`SweepSpec`, or the path of a sweep file.
        out: the sweep folder (layout in :mod:`mcec.experiments.runfolder`).
        backend: where runs execute (default :class:`~mcec.experiments.backends.LocalBackend`).
        on_outcome: called as ``on_outcome(outcome, k, total)`` when each run ends.
        base_dir: where relative preset paths of ``spec`` are resolved (a file's own folder).
    """
    from mcec.experiments.backends import LocalBackend
    from mcec.experiments.results import load_results

    if not isinstance(spec, SweepSpec):
        spec, base_dir = load_sweep(spec)
    out = Path(out).resolve()
    runs = expand(spec, base_dir)
    write_manifest(spec, runs, out, extensions(spec, out))
    outcomes: list[RunOutcome] = []
    todo: list[RunSpec] = []
    for r in runs:
        if rf.is_done(out / rf.RUNS_DIR / r.run.run_id):
            outcomes.append(RunOutcome(r.run.run_id, r.run.method, r.run.seed, "skipped"))
        else:
            todo.append(r.run)
    total = len(runs)
    for k, o in enumerate(outcomes, 1):
        if on_outcome:
            on_outcome(o, k, total)
    todo = schedule(todo)
    tasks = [(r, str(out / rf.RUNS_DIR / r.run_id)) for r in todo]
    if tasks:
        for o in (backend or LocalBackend()).run(execute_run, tasks):
            outcomes.append(o)
            if on_outcome:
                on_outcome(o, len(outcomes), total)
    load_results(out).to_csv(out / rf.RESULTS_CSV, index=False)
    return SweepResult(spec, out, outcomes)
