"""``design run`` and ``design evaluate``: optimise a design's gains, or evaluate them, and write
the result.

``run_design`` loads the design, chooses the initial gains (the file's, a previous result's, or
the loop-shaping heuristic of :func:`heuristic_initial_gains` for gains given without an
initial value), runs the three stages of :mod:`workbench.optimize.stages` with a progress display,
and writes ``result.json`` atomically into the output folder (the report stage, above this one,
renders ``report.html`` from it). A failure before the end leaves no result files behind.
"""
from __future__ import annotations

import os
import sys
import tempfile
import time
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from workbench.config import check_writable
from workbench.errors import ConfigError, OutputError
from workbench.design.design import Design, load_design
from workbench.optimize.minimax import MinimaxOptions
from workbench.optimize.result import versions, write_result
from workbench.optimize.stages import MultiStageResult, optimize_stages


def default_output_dir(design: Design) -> Path:
    """``reports/<design name>/`` beside the ``designs/`` folder of the design file (the
    repository), else in the working directory."""
    root = design.path.parent.parent if design.path.parent.name == "designs" else Path.cwd()
    return root / "reports" / design.name


def heuristic_initial_gains(design: Design, x0: np.ndarray, missing: Sequence[str]) -> np.ndarray:
    """Loop-shaping start for gains the file gives no initial value.

    Each such gain is set, one at a time in file order, to the value in its bounds that puts the
    crossover of its axis' broken loop (``|L(j w_c)| = 1``) closest to the axis' design crossover
    ``w_c`` (the ``crossover:`` of the axis in the architecture, 2 rad/s by default), searched on
    a logarithmic grid of 41 values across the bounds (linear if a bound is not positive).
    Structural gains, which should not set the crossover, start at zero if zero is in bounds.

    Parameters
    ----------
    design : Design
    x0 : ndarray
        Free gains with the given initial values (the missing ones at the centre of their bounds).
    missing : sequence of str
        Names of the free gains without an initial value.

    Returns
    -------
    ndarray
        The starting free gains.
    """
    x = np.array(x0, dtype=float)
    crossover = design.architecture.axis_crossovers
    for name in missing:
        k = design.gain_names.index(name)
        lo, hi = design.lower[k], design.upper[k]
        if design.architecture.is_structural_gain(name) and lo <= 0.0 <= hi:
            x[k] = 0.0
            continue
        axis = design.architecture.axis_of_gain(name)
        wc = float(crossover.get(axis, 2.0)) if axis else 2.0
        if lo > 0 or hi < 0:
            a, b = sorted((abs(lo), abs(hi)))
            sign = 1.0 if hi > 0 else -1.0
            grid = sign * np.geomspace(max(a, 1e-6 * b), b, 41)
        else:
            grid = np.linspace(lo, hi, 41)
        best, best_err = x[k], np.inf
        for value in grid:
            trial = x.copy()
            trial[k] = value
            if axis is None:
                break
            L = design.analysis(trial).response("broken", axis, np.array([wc])).value[0]
            if not np.isfinite(L):
                continue
            err = abs(np.log(abs(L) + 1e-300))
            if err < best_err:
                best, best_err = value, err
        x[k] = best
    return x


def _progress(quiet: bool):
    """A rich progress display on a terminal, nothing otherwise."""
    if quiet or not sys.stderr.isatty():
        return None
    from rich.console import Console
    from rich.progress import Progress, SpinnerColumn, TextColumn, TimeElapsedColumn

    return Progress(SpinnerColumn(), TextColumn("{task.description}"), TimeElapsedColumn(),
                    console=Console(stderr=True), transient=False)


def minimax_options(design: Design, max_iterations: int | None = None) -> MinimaxOptions:
    """The optimiser's tuning: its defaults, the design file's ``optimizer:`` settings, then
    ``max_iterations`` (``--max-iter``) if given.

    Parameters
    ----------
    design : Design
    max_iterations : int, optional

    Returns
    -------
    MinimaxOptions
    """
    opts = MinimaxOptions()
    for key, value in design.file.optimizer.values.items():
        setattr(opts, key, type(getattr(opts, key))(value))
    if max_iterations is not None:
        opts.max_iterations = int(max_iterations)
    return opts


def optimize_design(design: Design, x0: np.ndarray | None = None, margins: Sequence[float] | None = None,
                    max_iterations: int | None = None, quiet: bool = True,
                    finite_difference: bool = False) -> MultiStageResult:
    """Run the three stages on a design.

    Parameters
    ----------
    design : Design
    x0 : ndarray, optional
        Starting free gains (default: the file's initial gains).
    margins : sequence of float, optional
        Design margin of every spec (fraction of its Level 2 width; the DMO sets these).
    max_iterations : int, optional
        Iteration limit per stage (default: the file's ``optimizer.max_iterations`` or 100).
    quiet : bool
        No progress display.
    finite_difference : bool
        Use central finite differences instead of the exact gradients (benchmarks only).

    Returns
    -------
    MultiStageResult
    """
    if not design.specs:
        raise ConfigError("missing required field 'specs': optimising needs a spec set "
                          "(e.g. specs: {set: specs/acah_hover.yaml})", str(design.path))
    x0 = design.initial_gains if x0 is None else np.asarray(x0, float)
    options = minimax_options(design, max_iterations)
    progress = _progress(quiet)
    task = {}

    def callback(stage, iteration, merit, worst_constraint):
        if progress is None:
            return
        if stage not in task:
            task[stage] = progress.add_task(f"stage {stage}", total=None)
        progress.update(task[stage], description=f"stage {stage:6s} iter {iteration:3d}  worst {merit:+.4f}")

    evaluate = design.objective_function(finite_difference=finite_difference)
    gates = [k for k, spec in enumerate(design.specs) if getattr(spec, "gate", False)]
    if progress is not None:
        with progress:
            return optimize_stages(evaluate, x0, design.lower, design.upper, design.spec_types,
                                   margins, options, callback, gates=gates)
    return optimize_stages(evaluate, x0, design.lower, design.upper, design.spec_types, margins,
                           options, gates=gates)


def initial_point(design: Design, gains_file: str | Path | None = None) -> tuple[np.ndarray, str]:
    """Starting free gains and where they came from.

    Parameters
    ----------
    design : Design
    gains_file : path-like, optional
        A ``result.json`` (or its folder) whose gains to start from.

    Returns
    -------
    (ndarray, str)
        The free gains (in their units, in the order of ``design.gain_names``) and their source:
        ``"result"`` (``gains_file``), ``"heuristic"`` (some gain has no ``initial:`` value, so
        :func:`heuristic_initial_gains` sets those) or ``"yaml"`` (every initial value from the
        design file). These three are the only sources.
    """
    if gains_file is not None:
        return design.gains_from_file(gains_file), "result"
    missing = list(design.architecture.gain_table.missing_initial)
    if missing:
        return heuristic_initial_gains(design, design.initial_gains, missing), "heuristic"
    return design.initial_gains, "yaml"


def result_document(design: Design, x: np.ndarray, result: MultiStageResult | None,
                    x_initial: np.ndarray, initial_source: str, timings: dict[str, float],
                    margins: Sequence[float] | None = None) -> dict[str, Any]:
    """The ``result.json`` content (see :mod:`workbench.optimize.result`)."""
    evaluation = design.evaluate(x)
    gt = design.architecture.gain_table
    fixed = [n for n in gt.names if n not in gt.free and n not in gt.ties]
    doc = {
        "design": {"name": design.name, "file": str(design.path),
                   "plant": design.file.plant.label,
                   "axes": list(design.axes())},
        "gains": design.gains_dict(x),
        "all_gains": design.all_gains(x),
        "free_gains": list(design.gain_names),
        "fixed_gains": fixed,
        "tied_gains": {k: str(v) for k, v in gt.ties.items()},
        # the law to implement: every realised element per axis (fitted inverses, crossfeeds,
        # delays, notches, PID / structural PI gains); `design export-controller` writes it as models
        "controller": design.architecture.controller_elements(x),
        "initial_gains": design.gains_dict(x_initial),
        "initial_gains_source": initial_source,
        "specs": design.spec_table(evaluation, margins),
        "stages": [s.as_dict() for s in result.stages] if result is not None else [],
        "success": bool(result.success) if result is not None else bool(
            all(r.normalized <= 0 for r in evaluation.results if r.type in ("hard", "soft"))),
        "message": result.message if result is not None else "evaluated, not optimised",
        "failing": ({design.spec_ids[i]: v for i, v in result.failing.items()} if result is not None else
                    {s.id: float(r.normalized) for s, r in zip(design.specs, evaluation.results)
                     if s.type in ("hard", "soft") and r.normalized > 0}),
        "timings": timings,
        "versions": versions(),
    }
    return doc


def run_design(path, out_dir=None, quiet: bool = False, max_iterations: int | None = None,
               gains_file=None, also_writes: Sequence[str] = (), started: float | None = None,
               loaded: dict | None = None) -> tuple[Path, dict[str, Any]]:
    """``design run``: load a design file, optimise and write ``result.json`` (the CLI then
    renders the report).

    Parameters
    ----------
    path : path-like
        The design file.
    out_dir, quiet, max_iterations, gains_file, also_writes
        See :func:`run`.
    started : float, optional
        ``time.perf_counter()`` when the command began (default: now), the start of the
        ``load_s`` and ``total_s`` timings.
    loaded : dict, optional
        Receives the loaded design under ``"design"`` (the CLI's report reuses it).

    Returns
    -------
    (Path, dict)
        The output folder and the result document.
    """
    t0 = time.perf_counter() if started is None else started
    if out_dir is not None:  # checked before the design is even loaded: fail in well under a second
        check_output_folder(Path(out_dir), also_writes)
    design = load_design(path)
    if loaded is not None:
        loaded["design"] = design
    return run(design, out_dir, quiet, max_iterations, gains_file, started=t0,
               also_writes=also_writes, load_seconds=time.perf_counter() - t0)


def check_output_folder(out: Path, also_writes: Sequence[str] = ()) -> None:
    """Check that ``result.json`` and each of ``also_writes`` can be written in ``out``.

    Raises
    ------
    OutputError
        Before any computation, if one of them cannot be.
    """
    check_writable(out, folder=True)
    for name in ("result.json", *also_writes):
        check_writable(out / name)


def run(design: Design, out_dir=None, quiet: bool = True, max_iterations: int | None = None,
        gains_file=None, started: float | None = None, also_writes: Sequence[str] = (),
        load_seconds: float | None = None) -> tuple[Path, dict[str, Any]]:
    """Optimise a loaded design (hard -> soft -> summed) and write its ``result.json``.

    The result's ``timings`` (wall-clock seconds): ``load_s`` (loading the design: plant,
    architecture, spec set; only when ``load_seconds`` is given), ``initial_s`` (choosing the
    initial gains), ``setup_s`` (everything before optimising, from ``started``), ``optimize_s``
    (the stages), ``result_s`` (the spec table at the final gains) and ``total_s`` (from
    ``started`` to the result document, before it is written). The report is rendered after
    ``result.json`` is written, so its time is not in the file: ``design run`` prints it.

    Parameters
    ----------
    design : Design
        From :func:`workbench.design.load_design`.
    out_dir : path-like, optional
        Result folder (default ``reports/<design name>/`` beside the design's repository).
    quiet : bool
        No progress display.
    max_iterations : int, optional
        Iteration limit per stage (default: the file's ``optimizer.max_iterations`` or 100).
    gains_file : path-like, optional
        Start from the gains of a ``result.json`` instead of the file's initial gains.
    started : float, optional
        ``time.perf_counter()`` when loading began (default: now; the start of ``setup_s`` and
        ``total_s``).
    also_writes : sequence of str
        Other files the caller will write into the output folder (``"report.html"``): checked
        for writability with ``result.json`` before optimising.
    load_seconds : float, optional
        Time the caller spent loading ``design``, s (recorded as ``load_s``).

    Returns
    -------
    (Path, dict)
        The output folder and the result document (written as ``result.json``; render it with
        :func:`workbench.report.write_report`).

    Raises
    ------
    OutputError
        Before optimising, if the output folder or one of its files cannot be written; after
        optimising, if ``result.json`` could not be written after all (the result is then saved
        in the working or temporary folder and the message says where).
    """
    t0 = time.perf_counter() if started is None else started
    out = Path(out_dir) if out_dir is not None else default_output_dir(design)
    check_output_folder(out, also_writes)
    t_initial = time.perf_counter()
    x_init, source = initial_point(design, gains_file)
    t1 = time.perf_counter()
    result = optimize_design(design, x_init, max_iterations=max_iterations, quiet=quiet)
    t2 = time.perf_counter()
    timings = {} if load_seconds is None else {"load_s": float(load_seconds)}
    timings.update({"initial_s": t1 - t_initial, "setup_s": t1 - t0, "optimize_s": t2 - t1})
    doc = result_document(design, result.x, result, x_init, source, timings)
    t3 = time.perf_counter()
    doc["timings"].update({"result_s": t3 - t2, "total_s": t3 - t0})
    _write_outputs(out, doc)
    return out, doc


def evaluate_design(path, gains_file=None) -> dict[str, Any]:
    """``design evaluate``: the result document at given gains, without optimising."""
    t0 = time.perf_counter()
    design = load_design(path)
    x, source = initial_point(design, gains_file)
    doc = result_document(design, x, None, x, source, {})
    doc["timings"] = {"total_s": time.perf_counter() - t0}
    return doc


def _write_outputs(out: Path, doc: dict[str, Any]) -> None:
    """Write ``result.json``; if that fails after all (the folder was removed or filled during
    the run), the computed result is not lost: it is saved in the working folder, else the
    temporary folder, and the error says where."""
    try:
        write_result(out / "result.json", doc)
    except OutputError as exc:
        name = f"{doc['design']['name']}.result.{os.getpid()}.json"
        for folder in (Path.cwd(), Path(tempfile.gettempdir())):
            try:
                saved = write_result(folder / name, doc)
            except OutputError:
                continue
            raise OutputError(f"{exc.message}; the result was saved to {saved} instead (rename it "
                              f"result.json in a folder of its own for design report)", exc.location) from None
        raise


