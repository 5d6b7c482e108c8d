"""Where runs execute. A backend maps ``fn(run, run_dir) -> RunOutcome`` over tasks and yields
the outcomes as the runs finish (in completion order).

- :class:`LocalBackend` (the default): a process pool on this machine, one worker per core,
  ``spawn`` start method (no forked torch or Numba state). Nothing to start or install.
- :class:`RayBackend`: Ray tasks, on a local Ray started for the sweep or on a cluster
  (``address``). Ray is an optional extra: ``pip install 'mcec[ray]'``. A task whose worker dies
  is retried (``max_retries``); Python exceptions are not retried, since a run reports its own
  failure as an outcome.
- :class:`SerialBackend`: in this process, one run after the other (debugging, notebooks).

Every worker writes its run folder itself, so with Ray on several machines the sweep folder must
be on a file system all of them share, and every node needs mcec installed.
"""

from __future__ import annotations

import multiprocessing
import os
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from typing import Protocol

from mcec.experiments.outcome import RunOutcome, failed_outcome
from mcec.experiments.spec import RunSpec

Task = tuple[RunSpec, str]
RunFn = Callable[[RunSpec, str], RunOutcome]


class Backend(Protocol):
    name: str

    def run(self, fn: RunFn, tasks: Sequence[Task]) -> Iterator[RunOutcome]:
        """Yield ``fn(*task)`` for every task, as each finishes."""
        ...


class SerialBackend:
    """Runs in this process, in order."""

    name = "serial"

    def run(self, fn: RunFn, tasks: Sequence[Task]) -> Iterator[RunOutcome]:
        for task in tasks:
            yield fn(*task)


def die_with_parent(parent: int, poll_s: float = 1.0) -> None:
    """Pool worker initializer: end this worker when the sweep driver ``parent`` dies (a
    ``kill -9`` of ``mcec sweep``), instead of finishing its run and starting queued ones next to
    a rerun. Linux: the kernel's parent-death signal; everywhere: a thread that polls the parent
    pid."""
    import signal
    import sys
    import threading
    import time

    if sys.platform.startswith("linux"):
        import ctypes

        try:
            libc = ctypes.CDLL(None, use_errno=True)
            libc.prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG
        except (OSError, AttributeError):
            pass

    def watch() -> None:
        while os.getppid() == parent:
            time.sleep(poll_s)
        os._exit(1)

    threading.Thread(target=watch, name="mcec-parent-watchdog", daemon=True).start()


def die_with_driver(driver: int, poll_s: float = 1.0) -> None:
    """End this process soon after process ``driver`` (on the same machine) is gone: a Ray
    worker's parent is Ray's raylet, not the sweep driver, so it watches the driver's pid."""
    import threading
    import time

    def alive() -> bool:
        try:
            os.kill(driver, 0)
        except ProcessLookupError:
            return False
        except PermissionError:  # exists, owned by someone else
            return True
        return True

    def watch() -> None:
        while alive():
            time.sleep(poll_s)
        os._exit(1)

    threading.Thread(target=watch, name="mcec-driver-watchdog", daemon=True).start()


def guarded_run(fn: RunFn, driver: int | None, spec: RunSpec, root: str) -> RunOutcome:
    """``fn(spec, root)``, under :func:`die_with_driver` when ``driver`` is a local pid (a Ray
    task)."""
    if driver is not None:
        die_with_driver(driver)
    return fn(spec, root)


class LocalBackend:
    """A ``ProcessPoolExecutor`` with the ``spawn`` context.

    Args:
        max_workers: worker processes (default ``os.cpu_count()``).
        max_retries: how many times a task is resubmitted after its worker process died (the
            whole pool breaks then, so every task in flight is resubmitted to a fresh pool).
    """

    name = "local"

    def __init__(self, max_workers: int | None = None, max_retries: int = 1) -> None:
        self.max_workers = max_workers or os.cpu_count() or 1
        self.max_retries = max_retries

    def run(self, fn: RunFn, tasks: Sequence[Task]) -> Iterator[RunOutcome]:
        todo = list(range(len(tasks)))
        attempts = [0] * len(tasks)
        ctx = multiprocessing.get_context("spawn")
        while todo:
            workers = min(self.max_workers, len(todo))
            with ProcessPoolExecutor(max_workers=workers, mp_context=ctx,
                                     initializer=die_with_parent,
                                     initargs=(os.getpid(),)) as pool:
                futures: dict[Future[RunOutcome], int] = {
                    pool.submit(fn, *tasks[i]): i for i in todo}
                todo = []
                pending = set(futures)
                while pending:
                    finished, pending = wait(pending, return_when=FIRST_COMPLETED)
                    for fut in finished:
                        i = futures[fut]
                        try:
                            yield fut.result()
                        except BrokenProcessPool as exc:
                            attempts[i] += 1
                            if attempts[i] > self.max_retries:
                                yield failed_outcome(tasks[i][0], f"worker process died: {exc}")
                            else:
                                todo.append(i)
                        except Exception as exc:  # e.g. the task could not be pickled
                            yield failed_outcome(tasks[i][0], f"{type(exc).__name__}: {exc}")


class RayBackend:
    """Ray tasks (one CPU each by default).

    Args:
        address: a running cluster (``auto``, ``HOST:PORT``, ``ray://HOST:10001``); None starts a
            local Ray for the sweep, or uses the one this process already started.
        max_retries: Ray retries of a task whose worker died (Ray's ``max_retries``).
        num_cpus: CPUs reserved per run.
    """

    name = "ray"

    def __init__(self, address: str | None = None, max_retries: int = 3,
                 num_cpus: float = 1.0) -> None:
        self.address, self.max_retries, self.num_cpus = address, max_retries, num_cpus

    def run(self, fn: RunFn, tasks: Sequence[Task]) -> Iterator[RunOutcome]:
        try:
            import ray
        except ModuleNotFoundError:
            from mcec.config import ConfigError

            raise ConfigError("--backend ray needs Ray: pip install 'mcec[ray]'") from None
        started = not ray.is_initialized()
        if started:
            if self.address is None:
                ray.init(include_dashboard=False)
            else:
                ray.init(address=self.address)
        try:
            # A local Ray's workers outlive a killed driver for tens of seconds: they watch it.
            driver = os.getpid() if self.address is None else None
            remote = ray.remote(num_cpus=self.num_cpus, max_retries=self.max_retries)(guarded_run)
            refs = {remote.remote(fn, driver, *task): i for i, task in enumerate(tasks)}
            pending = list(refs)
            while pending:
                ready, pending = ray.wait(pending, num_returns=1)
                for ref in ready:
                    try:
                        yield ray.get(ref)
                    except ray.exceptions.RayError as exc:  # worker died past its retries
                        yield failed_outcome(tasks[refs[ref]][0], f"{type(exc).__name__}: {exc}")
        finally:
            if started:
                ray.shutdown()


def make_backend(name: str, address: str | None = None,
                 workers: int | None = None) -> Backend:
    """``local`` (default), ``ray`` or ``serial``, as ``mcec sweep --backend`` names them."""
    from mcec.config import ConfigError

    if address is not None and name != "ray":
        raise ConfigError("--address is for --backend ray")
    if name == "local":
        return LocalBackend(workers)
    if name == "ray":
        return RayBackend(address)
    if name == "serial":
        return SerialBackend()
    raise ConfigError(f"unknown backend {name!r}: local, ray or serial")
