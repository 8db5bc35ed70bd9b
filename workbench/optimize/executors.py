"""One interface to run independent tasks: in this process, in local worker processes, or on a
Dask distributed cluster.

A *task* is a picklable mapping and a *task function* a module-level function of one task
(``workbench.optimize.sweep.run_sweep_point``, ``workbench.optimize.dmo.run_dmo_step``); a
worker rebuilds whatever it needs (the :class:`~workbench.design.Design`) from the
YAML path the task names, so nothing live crosses a process boundary, only paths, numbers and
the JSON-ready documents that come back.

Executors
---------
:class:`SerialExecutor`
    In this process, in task order (the reference every other executor must reproduce).
:class:`ProcessExecutor`
    ``concurrent.futures.ProcessPoolExecutor`` with the ``spawn`` start method. The BLAS /
    OpenMP thread counts are pinned to one per worker through environment variables set before
    the worker starts (so before it imports numpy): K workers on K cores, not K x cores threads
    fighting over them.
:class:`DaskExecutor`
    ``distributed.Client(address)`` on a running scheduler (``tcp://host:8786``, or a
    ``LocalCluster``'s address). Dask's nanny starts its workers with ``OMP_NUM_THREADS``,
    ``MKL_NUM_THREADS`` and ``OPENBLAS_NUM_THREADS`` at 1 (its ``pre-spawn-environ`` default);
    the workers need the ``workbench`` package (the ``distributed`` extra installs Dask) and,
    because tasks carry file paths, a file system shared with the client.

Every executor's :meth:`~Executor.imap` yields ``(index, result)`` as tasks finish (so the
caller can checkpoint each one at once) and :meth:`~Executor.map` returns the results in task
order; results do not depend on the executor.
"""
from __future__ import annotations

import os
from typing import Any, Callable, Iterator, Sequence

from workbench.errors import ConfigError

#: Environment variables that fix the thread count of the BLAS / OpenMP libraries numpy, scipy
#: and CasADi may load; read once, when the library is loaded.
BLAS_THREAD_VARIABLES = ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS",
                         "BLIS_NUM_THREADS", "VECLIB_MAXIMUM_THREADS", "NUMEXPR_NUM_THREADS")


class Executor:
    """Runs a task function over independent tasks.

    Subclasses implement :meth:`imap`; use as a context manager (``with make_executor(...) as
    ex:``) so worker processes or the client connection are released.
    """

    #: Number of tasks that run at the same time.
    workers: int = 1

    def imap(self, function: Callable[[Any], Any], tasks: Sequence[Any]) -> Iterator[tuple[int, Any]]:
        """Yield ``(task index, result)`` as each task finishes (any order).

        Parameters
        ----------
        function : callable
            A module-level function of one task (picklable by reference).
        tasks : sequence
            Picklable task descriptions.
        """
        raise NotImplementedError

    def map(self, function: Callable[[Any], Any], tasks: Sequence[Any]) -> list[Any]:
        """Results of ``function`` over ``tasks`` in task order."""
        tasks = list(tasks)
        out: list[Any] = [None] * len(tasks)
        for index, result in self.imap(function, tasks):
            out[index] = result
        return out

    def run(self, function: Callable[[Any], Any], task: Any) -> Any:
        """One task (a DMO step) on the executor."""
        return self.map(function, [task])[0]

    def close(self) -> None:
        """Release workers or connections."""

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False

    def describe(self) -> str:
        """One line for progress output and result timings."""
        return f"{type(self).__name__}({self.workers})"


class SerialExecutor(Executor):
    """Every task in this process, in order."""

    workers = 1

    def imap(self, function, tasks):
        for index, task in enumerate(tasks):
            yield index, function(task)

    def describe(self) -> str:
        return "serial"


def _pinned_environment(threads: int = 1) -> dict[str, str]:
    return {name: str(int(threads)) for name in BLAS_THREAD_VARIABLES}


def _worker_initializer(environment: dict[str, str]) -> None:
    # The spawned worker inherits the pinned variables from the parent's environment at start;
    # setting them again here covers start methods or launchers that pass a clean environment,
    # and runs before the task function's module (and so numpy) is imported by unpickling.
    os.environ.update(environment)


class ProcessExecutor(Executor):
    """Local worker processes (``concurrent.futures``), one BLAS thread each.

    Parameters
    ----------
    workers : int
        Number of worker processes (>= 1).
    blas_threads : int
        BLAS / OpenMP threads per worker (default 1).
    """

    def __init__(self, workers: int, blas_threads: int = 1):
        import multiprocessing
        from concurrent.futures import ProcessPoolExecutor

        if int(workers) < 1:
            raise ConfigError(f"--workers must be at least 1, got {workers}", "--workers")
        self.workers = int(workers)
        self._environment = _pinned_environment(blas_threads)
        # Spawned children read os.environ when they start: set the pinned values for the pool's
        # lifetime (the parent's own numpy is already loaded, so its thread count is unchanged)
        # and restore the caller's environment on close.
        self._saved = {k: os.environ.get(k) for k in self._environment}
        os.environ.update(self._environment)
        self._pool = ProcessPoolExecutor(max_workers=self.workers,
                                         mp_context=multiprocessing.get_context("spawn"),
                                         initializer=_worker_initializer, initargs=(self._environment,))

    def imap(self, function, tasks):
        from concurrent.futures import as_completed

        futures = {self._pool.submit(function, task): index for index, task in enumerate(tasks)}
        try:
            for future in as_completed(futures):
                yield futures[future], future.result()
        finally:
            for future in futures:
                future.cancel()

    def close(self) -> None:
        self._pool.shutdown(wait=True, cancel_futures=True)
        for key, value in self._saved.items():
            if value is None:
                os.environ.pop(key, None)
            else:
                os.environ[key] = value

    def describe(self) -> str:
        return f"{self.workers} local processes"


class DaskExecutor(Executor):
    """Tasks on a Dask distributed scheduler.

    Parameters
    ----------
    address : str
        Scheduler address (``tcp://host:8786``).
    timeout : float
        Seconds to wait for the connection.

    Raises
    ------
    ConfigError
        Dask's ``distributed`` is not installed (``pip install 'workbench[distributed]'``) or
        the scheduler does not answer.
    """

    def __init__(self, address: str, timeout: float = 20.0):
        try:
            import distributed
        except ImportError:
            raise ConfigError("--scheduler needs Dask distributed: pip install 'workbench[distributed]'",
                              "--scheduler") from None
        self.address = str(address)
        try:
            self._client = distributed.Client(self.address, timeout=timeout, set_as_default=False)
        except (OSError, TimeoutError, ValueError) as exc:
            raise ConfigError(f"cannot connect to the Dask scheduler {self.address!r} ({exc})",
                              "--scheduler") from None
        self._distributed = distributed
        threads = self._client.nthreads()
        self.workers = max(1, sum(threads.values()))

    def imap(self, function, tasks):
        # pure=False: two identical tasks are two runs, and nothing is taken from Dask's cache of
        # an earlier call
        futures = [self._client.submit(function, task, pure=False) for task in tasks]
        index = {f.key: i for i, f in enumerate(futures)}
        try:
            for future in self._distributed.as_completed(futures, loop=self._client.loop):
                yield index[future.key], future.result()
        finally:
            self._client.cancel([f for f in futures if not f.done()])

    def close(self) -> None:
        self._client.close()

    def describe(self) -> str:
        return f"Dask at {self.address} ({self.workers} threads)"


def make_executor(workers: int | None = None, scheduler: str | None = None,
                  default_workers: int | None = None) -> Executor:
    """The executor a command's ``--workers`` / ``--scheduler`` ask for.

    Parameters
    ----------
    workers : int, optional
        Local worker processes; 1 runs in this process.
    scheduler : str, optional
        Dask scheduler address; wins over ``workers``.
    default_workers : int, optional
        Workers when ``workers`` is not given (default: the number of CPUs).

    Returns
    -------
    Executor
    """
    if scheduler:
        return DaskExecutor(scheduler)
    if workers is None:
        workers = default_workers if default_workers is not None else (os.cpu_count() or 1)
    if int(workers) < 1:
        raise ConfigError(f"--workers must be at least 1, got {workers}", "--workers")
    if int(workers) == 1:
        return SerialExecutor()
    return ProcessExecutor(int(workers))

