"""Figure jobs: the report's figures as picklable recipes, drawn and encoded serially or in worker
processes, with the same bytes either way.

A :class:`FigureJob` names a module-level drawing function (``plots.bode``,
``spec_windows.draw_window``, ...), its arguments as plain data (curves, time traces, window
data, tables) and the salt of the figure's SVG ids. :func:`run_job` draws it and encodes it
(:func:`workbench.report.inline_figures.to_html`). :class:`FigureRenderer` runs a list of jobs: in this
process alone, or with worker processes started with ``spawn`` (safe beside threads and on every
platform) that take jobs from the front of the list while this process takes them from the back,
so the work starts at once and the workers join when they have imported matplotlib. Each job's
output depends only on the job and the matplotlib settings, which the workers receive from this
process: parallel and serial rendering give the same page byte for byte.

Drawing dominates the report's time (matplotlib's tick, text and path work per figure; encoding
as SVG or PNG costs about the same): the figures are independent, so they parallelise with no
change to any of them.
"""
from __future__ import annotations

import contextlib
import os
import sys
import types
from concurrent.futures import ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass, field
from multiprocessing import get_context
from typing import Any, Callable

#: Fewest jobs worth starting worker processes for (a worker needs about a second to import).
MIN_PARALLEL_JOBS = 12
#: Most worker processes started.
MAX_WORKERS = 8


@dataclass(frozen=True)
class JobFailure:
    """A job's drawing function rejected its data (a ``ValueError``), reported by the caller as
    ``f"{context}: {message}"`` at ``location``."""

    message: str
    context: str
    location: str


@dataclass(frozen=True)
class FigureJob:
    """One figure to draw and encode, as plain data that pickles.

    Attributes
    ----------
    draw : callable
        Module-level function returning a Figure, or a list of ``(title, Figure)`` (the DMO
        figures).
    args : tuple
        Positional arguments of ``draw`` (plain data: curves, traces, window data, tables).
    kwargs : dict
        Keyword arguments of ``draw``.
    salt : str
        Salt of the SVG element ids (unique per figure within a page; ``"<salt>_<k>"`` for the
        k-th figure of a list).
    alt : str
        Alt text of a figure inlined as PNG.
    max_svg_bytes : int
        Figures whose SVG exceeds this many bytes are inlined as PNG.
    error : (str, str), optional
        ``(context, location)``: a ``ValueError`` of ``draw`` becomes a :class:`JobFailure`
        (else it propagates).
    """

    draw: Callable
    args: tuple = ()
    kwargs: dict = field(default_factory=dict)
    salt: str = "fig"
    alt: str = "figure"
    max_svg_bytes: int = 700_000
    error: tuple | None = None


def run_job(job: FigureJob):
    """Draw and encode one job.

    Returns
    -------
    str or list of (str, str) or JobFailure
        The figure's inline HTML (:func:`workbench.report.inline_figures.to_html`), or ``(title, html)``
        per figure of a list, or the failure of a job with ``error`` set.
    """
    from matplotlib.figure import Figure

    from workbench.report.inline_figures import to_html

    try:
        drawn = job.draw(*job.args, **job.kwargs)
    except ValueError as exc:
        if job.error is None:
            raise
        return JobFailure(str(exc), *job.error)
    if isinstance(drawn, Figure):
        return to_html(drawn, max_svg_bytes=job.max_svg_bytes, salt=job.salt, alt=job.alt)
    return [(title, to_html(fig, max_svg_bytes=job.max_svg_bytes, salt=f"{job.salt}_{k}", alt=title))
            for k, (title, fig) in enumerate(drawn)]


def default_workers() -> int:
    """Worker processes to start beside this one: one per idle CPU this process may use (its CPUs
    less the one-minute load average, counted as at least this process's one), at most
    :data:`MAX_WORKERS`; none on one CPU or a busy machine, where a worker's start (about a
    second of imports) costs more than it saves. The page does not depend on the number."""
    try:
        cpus = len(os.sched_getaffinity(0))
    except AttributeError:          # not on Linux
        cpus = os.cpu_count() or 1
    try:
        load = os.getloadavg()[0]
    except (AttributeError, OSError):   # no load average (Windows)
        load = 1.0
    idle = int(cpus - max(load, 1.0) + 0.5)
    return max(0, min(cpus - 1, idle, MAX_WORKERS))


def _matplotlib_settings() -> dict:
    """This process's matplotlib settings a worker takes over (all but the backend)."""
    import matplotlib

    return {k: v for k, v in matplotlib.rcParams.items() if k not in ("backend", "backend_fallback")}


def _start_worker(settings: dict) -> None:
    """Worker initializer: this process's matplotlib settings, and the drawing modules imported
    before the first job arrives."""
    import importlib

    import matplotlib

    matplotlib.rcParams.update(settings)
    importlib.import_module("workbench.report.inline_figures")


def _ready() -> bool:
    return True


@contextlib.contextmanager
def _main_module_hidden():
    """Hide the caller's ``__main__`` while workers are spawned: they need none of it (every
    job's function lives in ``workbench.report``), and a spawned process would otherwise run a
    script without an ``if __name__ == "__main__":`` guard again, report and all."""
    main = sys.modules.get("__main__")
    sys.modules["__main__"] = types.ModuleType("__main__")
    try:
        yield
    finally:
        if main is not None:
            sys.modules["__main__"] = main


class FigureRenderer:
    """Renders figure jobs, with worker processes when there are CPUs to spare.

    Use as a context manager: entering starts the workers (they import matplotlib while the
    caller collects the data), :meth:`render` runs jobs, leaving stops the workers.

    Parameters
    ----------
    workers : int, optional
        Worker processes beside this one; 0 renders in this process only. Default
        :func:`default_workers`.
    """

    def __init__(self, workers: int | None = None):
        self.workers = default_workers() if workers is None else max(0, int(workers))
        self._pool: ProcessPoolExecutor | None = None

    def __enter__(self) -> "FigureRenderer":
        if self.workers > 0:
            try:
                self._pool = ProcessPoolExecutor(self.workers, mp_context=get_context("spawn"),
                                                 initializer=_start_worker, initargs=(_matplotlib_settings(),))
                with _main_module_hidden():
                    for _ in range(self.workers):   # one submission per worker spawns it now
                        self._pool.submit(_ready)
            except (OSError, RuntimeError, BrokenProcessPool):
                self._pool = None       # no processes here (sandbox, no semaphores): draw alone
        return self

    def __exit__(self, *exc) -> None:
        if self._pool is not None:
            self._pool.shutdown(wait=False, cancel_futures=True)
            self._pool = None

    def render(self, jobs: list[FigureJob]) -> list[Any]:
        """The :func:`run_job` output of every job, in the order of ``jobs``.

        With workers (and at least :data:`MIN_PARALLEL_JOBS` jobs) every job is submitted; the
        workers take them from the front, this process from the back (a job not yet handed to
        a worker is cancelled there and run here) until the two meet.
        """
        jobs = list(jobs)
        if self._pool is None or len(jobs) < MIN_PARALLEL_JOBS:
            return [run_job(job) for job in jobs]
        try:
            futures = [self._pool.submit(run_job, job) for job in jobs]
        except (RuntimeError, BrokenProcessPool):
            return [run_job(job) for job in jobs]
        out: list[Any] = [None] * len(jobs)
        local = [False] * len(jobs)
        # workers receive jobs in submission order: once one near the back is taken, every job
        # before it is taken too
        for i in reversed(range(len(jobs))):
            if not futures[i].cancel():
                break
            out[i], local[i] = run_job(jobs[i]), True
        for i, fut in enumerate(futures):
            if local[i]:
                continue
            try:
                out[i] = fut.result()
            except BrokenProcessPool:   # a worker died (killed, out of memory): draw it here
                out[i] = run_job(jobs[i])
        return out


__all__ = ["FigureJob", "FigureRenderer", "JobFailure", "run_job", "default_workers",
           "MIN_PARALLEL_JOBS", "MAX_WORKERS"]
