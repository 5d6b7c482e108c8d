"""Mutation testing of mcec's core modules with cosmic-ray (``make mutate``; issue 27).

Each target is a group of source files and the tests meant to pin them. For each target the
script copies the working tree (src/, tests/, configs/, pyproject.toml) into
``runs/mutate/<target>/tree``, so the mutants never touch the checkout, and runs cosmic-ray
there: ``init`` (one work item per mutation), ``baseline`` (the tests pass unmutated) and
``exec`` (each mutant applied in turn, the target's tests run, the mutant restored). The copy
is imported through ``PYTHONPATH``, ahead of the editable install. Targets run in parallel, one
process each (``--jobs``).

    .venv/bin/python scripts/mutate.py                 # every target, 2 at a time
    .venv/bin/python scripts/mutate.py steering --jobs 1
    .venv/bin/python scripts/mutate.py steering --survivors   # after adding tests

Output: per target, the count of mutants killed and survived, and each survivor as a diff in
``runs/mutate/<target>/survivors.txt``. docs/testing.md records the last full run and, per
survivor, the test that now kills it or the reason it is left (an equivalent mutant, say).
"""

from __future__ import annotations

import argparse
import json
import os
import random
import shutil
import sqlite3
import subprocess
import sys
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CR = Path(sys.executable).with_name("cosmic-ray")

# target -> (files to mutate, tests that must kill the mutants). The tests are the ones written
# for these modules, not the whole suite: each mutant's run should take seconds.
TARGETS: dict[str, tuple[list[str], list[str]]] = {
    "steering": (
        ["src/mcec/sim/steering.py", "src/mcec/sim/safety.py"],
        ["tests/policies/test_steering.py", "tests/sim/test_safety.py"],
    ),
    "physics": (
        ["src/mcec/sim/physics.py", "src/mcec/sim/power.py"],
        ["tests/sim/test_physics.py", "tests/sim/test_power_models.py"],
    ),
    "heuristics": (
        ["src/mcec/policies/heuristics"],
        ["tests/policies"],
    ),
    "update": (
        ["src/mcec/algos/learner.py", "src/mcec/algos/backprop.py"],
        [
            "tests/algos/test_algo_learner.py",
            "tests/algos/test_algo_matd3_reference.py",
            "tests/algos/test_algo_backprop.py",
        ],
    ),
}
COPIED = ("src", "tests", "configs", "pyproject.toml")
SKIPPED_OPERATORS = ("core/ReplaceBinaryOperator_BitAnd_Mul",)
"""Operators not run: on the numpy boolean masks this code combines with ``&``, ``*`` is the same
logical and, so its mutants are equivalent (all 11 of the steering target's were;
docs/testing.md). ``&`` -> ``//`` is kept: 7 of its 11 there were killed."""


def _copy_tree(dest: Path) -> None:
    if dest.exists():
        shutil.rmtree(dest)
    dest.mkdir(parents=True)
    ignore = shutil.ignore_patterns("__pycache__", "*.pyc", ".pytest_cache")
    for name in COPIED:
        src = ROOT / name
        if src.is_dir():
            shutil.copytree(src, dest / name, ignore=ignore)
        else:
            shutil.copy2(src, dest / name)


def _config(files: list[str], tests: list[str], timeout_s: float) -> str:
    command = " ".join([sys.executable, "-m", "pytest", "-x", "-q", "-p", "no:cacheprovider",
                        *tests])
    paths = ", ".join(json.dumps(f) for f in files)
    return (
        "[cosmic-ray]\n"
        f"module-path = [{paths}]\n"
        f"timeout = {timeout_s}\n"
        "excluded-modules = []\n"
        f"test-command = {json.dumps(command)}\n\n"
        "[cosmic-ray.distributor]\n"
        'name = "local"\n\n'
        "[cosmic-ray.filters.operators-filter]\n"
        f"exclude-operators = {json.dumps(list(SKIPPED_OPERATORS))}\n"
    )


def _survivors(session: Path, env: dict[str, str], cwd: Path) -> tuple[int, int, list[str]]:
    """(mutants, killed, survivor descriptions) from the session's dump."""
    out = subprocess.run(
        [str(CR), "dump", str(session)], cwd=cwd, env=env, check=True, capture_output=True,
        text=True).stdout
    total = killed = 0
    survivors: list[str] = []
    for line in out.splitlines():
        item, result = json.loads(line)
        if result is None or result["worker_outcome"] == "skipped":
            continue
        total += 1
        if result["test_outcome"] == "killed":
            killed += 1
            continue
        for m in item["mutations"]:
            head = f"{m['module_path']}:{m['start_pos'][0]} {m['operator_name']} #{m['occurrence']}"
            survivors.append(head + "\n" + (result.get("diff") or ""))
    return total, killed, survivors


def _sample(session: Path, fraction: float, seed: int) -> None:
    """Mark all but a seeded ``fraction`` of the pending mutants as skipped (as cosmic-ray's
    filters do), for a run that must fit a time budget."""
    with sqlite3.connect(session) as db:
        pending = [row[0] for row in db.execute(
            "SELECT job_id FROM work_items WHERE job_id NOT IN (SELECT job_id FROM work_results)"
            " ORDER BY job_id")]
        rng = random.Random(seed)
        drop = [j for j in pending if rng.random() >= fraction]
        db.executemany("INSERT INTO work_results (worker_outcome, output, job_id) VALUES "
                       "('SKIPPED', 'not in the sample', ?)", [(j,) for j in drop])


def run_target(name: str, timeout_s: float, survivors_only: bool = False,
               sample: float = 1.0, seed: int = 0) -> str:
    """Mutate one target; with ``survivors_only``, run again only the mutants that survived the
    last run of it, against the tests as they are now (the session keeps the others' results);
    with ``sample`` < 1, only that seeded fraction of the mutants."""
    files, tests = TARGETS[name]
    work = ROOT / "runs" / "mutate" / name
    tree = work / "tree"
    session = work / "session.sqlite"
    if survivors_only and not session.exists():
        return f"{name}: no earlier run to take the survivors of ({session})"
    _copy_tree(tree)
    (work / "cosmic-ray.toml").write_text(_config(files, tests, timeout_s))
    env = dict(os.environ, PYTHONPATH=str(tree / "src"), OMP_NUM_THREADS="1")
    cfg = str(work / "cosmic-ray.toml")
    if survivors_only:
        with sqlite3.connect(session) as db:  # pending again: exec runs work without a result
            db.execute("DELETE FROM work_results WHERE test_outcome = 'SURVIVED'")
        steps = [[str(CR), "exec", cfg, str(session)]]
    else:
        session.unlink(missing_ok=True)
        steps = [[str(CR), "init", cfg, str(session)], [str(CR), "baseline", cfg],
                 [str(CR.with_name("cr-filter-operators")), str(session), cfg],
                 [str(CR), "exec", cfg, str(session)]]
    log = (work / "cosmic-ray.log").open("a" if survivors_only else "w")
    for step in steps:
        if step[1] == "exec" and sample < 1.0 and not survivors_only:
            _sample(session, sample, seed)
        done = subprocess.run(step, cwd=tree, env=env, stdout=log, stderr=log)
        if done.returncode != 0:
            what = " ".join(Path(a).name for a in step[:2])
            return f"{name}: {what} failed (exit {done.returncode}); see {work / 'cosmic-ray.log'}"
    total, killed, survivors = _survivors(session, env, tree)
    (work / "survivors.txt").write_text("\n".join(survivors))
    rate = 100.0 * killed / total if total else 0.0
    return (f"{name}: {total} mutants, {killed} killed ({rate:.1f} %), {len(survivors)} "
            f"survived -> {work / 'survivors.txt'}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("targets", nargs="*", choices=list(TARGETS), help="default: all")
    parser.add_argument("--jobs", type=int, default=2, help="targets run at once")
    parser.add_argument("--timeout", type=float, default=120.0, help="seconds per mutant's tests")
    parser.add_argument("--survivors", action="store_true",
                        help="rerun only the last run's surviving mutants, with today's tests")
    parser.add_argument("--sample", type=float, default=1.0,
                        help="run this seeded fraction of each target's mutants (default all)")
    parser.add_argument("--seed", type=int, default=0, help="the sample's seed")
    args = parser.parse_args()
    if not CR.exists():
        sys.exit(f"mutate: {CR} not found; install it: {sys.executable} -m pip install "
                 "'cosmic-ray>=8.4,<9' (make mutate does)")
    names = args.targets or list(TARGETS)
    with ProcessPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        n = len(names)
        for line in pool.map(run_target, names, [args.timeout] * n, [args.survivors] * n,
                             [args.sample] * n, [args.seed] * n):
            print(line, flush=True)


if __name__ == "__main__":
    main()
