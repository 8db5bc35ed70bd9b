"""``design dmo``: the design margin optimisation (DMO) of Sec. 6.2.3 of the dissertation.

Reading of Sec. 6.2.3 ([D]): the Level 1/2 boundary of the structural strain RMS specs is moved
step by step, each step a percentage of the Level 2 width; it is first moved *into* Level 2
(loosened, a negative margin) "to allow the structural gains to be active across the full design
space", then tightened into Level 1 for all DMO specs at once. Every step is a full three-stage
optimisation in which all hard and soft specs must be Level 1 (the DMO specs against their moved
boundary). "Once the boundary in one axis is no longer able to be reduced, the boundary value is
fixed at this optimal value and the optimization continues on the other structural
specifications". The last feasible step is the Pareto-optimal design (Figs 6.7-6.10).

In the workbench's terms (:mod:`workbench.optimize.stages`) a boundary moved by ``m`` percent of
the Level 2 width is the design margin ``m / 100``: the requirement ``normalized <= -m/100``,
i.e. for a 1-D spec the raw requirement ``level12 - (m/100) (level23 - level12)`` (the
``required:`` column; limiting case ``m = 0``: the file's Level 1/2 boundary, ``m = 100``: the
Level 1/2 boundary moved by one whole Level 2 width).

The procedure:

1. **Baseline.** One optimisation from the design's initial gains with the DMO specs at the start
   margin (``start_percent``; 0 for ``auto``) and every other spec at its own boundary.
2. **Start margins.** If the baseline misses a soft spec, that spec's boundary is moved into
   Level 2 by the smallest whole number of DMO steps that contains the baseline value (for a DMO
   spec: its start margin lowered by that many steps; for any other soft spec: a fixed negative
   margin for the whole DMO). So the first step is feasible whenever the hard specs are, and
   "feasible" keeps the meaning of [D] — every hard and soft spec Level 1 against the boundaries
   of the step — for a design that cannot meet every file boundary. The moved boundaries are the
   ``margin:<spec key>`` columns. Hard specs are never moved.

   ``start_percent: auto`` starts each DMO spec where its boundary first binds instead: the
   baseline (normalized value ``n``) meets every margin up to ``-100 n`` % (the requirement
   ``normalized <= -m/100``), so steps below that only repeat the baseline. Each DMO spec then
   starts at the smallest whole number of steps from 0 % (``k * step_percent``) whose
   requirement the baseline does *not* meet, i.e. ``k = floor(-100 n / step_percent) + 1``
   (for a baseline that misses the file's boundary, ``n > 0``, that is a margin inside Level 2
   just above the baseline's value), capped at its ``freeze_after`` margin. No step is spent on
   a margin the baseline already meets; the first step may therefore be infeasible, and then
   the baseline (``baseline/result.json``) is the best design found. The default stays
   ``start_percent: 0`` (the file's boundary; [D] chooses where a DMO starts, e.g. loosened into
   Level 2 "to allow the structural gains to be active across the full design space").
   :attr:`DmoOutcome.baseline_meets` gives ``-100 n`` of every DMO spec, whatever the start.
   ``auto`` is written in the design file (or passed to :func:`run_dmo`); ``--start`` takes a
   number, which overrides it.
3. **Steps** ``0, 1, ...``: each warm-started from the gains of the last feasible step (the
   baseline for step 0). After a feasible step each DMO spec still being tightened moves one
   step on (``step_percent``); a spec reaching its ``freeze_after`` margin (percent; optional,
   a number or ``{spec key: percent}``) is frozen there. After an infeasible step the DMO specs
   that missed their requirement are frozen at the last margin they met and the step is retried
   with the others at the same margins; when every spec still being tightened missed it, or the
   step failed on other specs only, the DMO ends: that infeasible step is the last row, and the
   last feasible one is the Pareto-optimal design. ``steps`` (``--steps``) limits the number of
   steps: a DMO stopped there, before its own end, has a *best design so far*, not a
   Pareto-optimal one (:attr:`DmoOutcome.complete`, :func:`best_step_label`).

Table (``dmo.csv``, one row per step, the columns ``workbench.report.dmo_figures.DMO_COLUMNS`` reads):
``step``, ``margin_percent`` (of the specs being tightened), ``feasible``, ``pareto`` (True on
the Pareto-optimal step of a DMO that reached its own end; all False while it runs and when
``--steps`` stopped it, whose best step so far is the last feasible one); per DMO
spec ``required:<key>`` (raw units), ``margin:<key>`` (%) and ``tightened:<key>`` (False once
frozen); ``margin:<key>`` of the other soft specs the start moved; then ``raw:``,
``normalized:``, ``gain:``, ``actuator_rms:`` and ``damping:`` columns
(:func:`workbench.optimize.sweep.design_row`).

Checkpoints (``DIR``): ``manifest.json`` (design name, SHA-256 of the design file, the DMO
settings; it guards ``--resume``), ``baseline/result.json``, ``step_NNN/result.json`` (as
``design run`` writes, plus a ``dmo`` record: margins, feasibility, table row), ``dmo.csv`` (the
table, rebuilt from the step records) and ``result.json`` (the Pareto-optimal step, or the best
step so far, for the report; its ``dmo.outcome`` record says which: ``complete``, ``best_step``,
``label``, ``end_reason``), each written atomically after every step. A step is complete when
its ``result.json``
exists; ``--resume`` replays the completed steps from their records (never recomputing one) and
continues, so an interrupted and resumed DMO writes the same ``dmo.csv`` as an uninterrupted one.
"""
from __future__ import annotations

import json
import math
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from workbench.config import atomic_write, check_writable
from workbench.errors import ConfigError, SpecError

MANIFEST_FORMAT = "workbench-dmo"
MANIFEST_VERSION = 1
DEFAULT_STEPS = 30
#: Columns that lead the DMO table, in order (then ``required:``/``margin:`` per spec, then
#: the columns of :func:`workbench.optimize.sweep.design_row`).
LEAD_COLUMNS = ("step", "margin_percent", "feasible", "pareto")
#: ``start_percent`` value that starts each DMO spec where its boundary first binds.
AUTO = "auto"


@dataclass(frozen=True)
class DmoSettings:
    """What defines a DMO (and must match to resume one).

    Attributes
    ----------
    specs : tuple of str
        Spec keys whose boundaries are moved (``RmsAcG1.strain_beam``).
    step_percent : float
        Boundary move per step, % of each spec's Level 2 width.
    start_percent : float
        Margin of the first step, % (negative: loosened, into Level 2); with ``auto_start`` the
        baseline's margin and the origin of the step grid (0).
    steps : int
        Most steps to run (may change on ``--resume``).
    freeze_after : dict
        Spec key -> margin (%) at which that spec stops being tightened.
    auto_start : bool
        ``start_percent: auto``: each DMO spec starts at the first whole step its baseline value
        does not meet (module docstring, item 2).
    """

    specs: tuple[str, ...]
    step_percent: float
    start_percent: float
    steps: int = DEFAULT_STEPS
    freeze_after: dict = field(default_factory=dict)
    auto_start: bool = False

    def guarded(self) -> dict[str, Any]:
        """The settings a resumed DMO must share with the one it continues."""
        return {"specs": list(self.specs), "step_percent": self.step_percent,
                "start_percent": AUTO if self.auto_start else self.start_percent,
                "freeze_after": {k: self.freeze_after[k] for k in sorted(self.freeze_after)}}


def _number(value, loc: str, what: str, positive: bool = False) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise ConfigError(f"{what} must be a number, got {value!r}", loc)
    if positive and value <= 0:
        raise ConfigError(f"{what} must be positive, got {value!r}", loc)
    return float(value)


def dmo_settings(design, steps: int | None = None, step_percent: float | None = None,
                 start_percent: float | str | None = None) -> DmoSettings:
    """The DMO settings of a design's ``dmo:`` section, command-line values winning.

    Parameters
    ----------
    design : Design
    steps, step_percent, start_percent : optional
        ``--steps``, ``--step`` (%), ``--start`` (% or ``"auto"``).

    Returns
    -------
    DmoSettings

    Raises
    ------
    ConfigError, SpecError
        No ``dmo:`` section, a spec the design does not have, a check/summed spec (a margin
        does nothing to it), or a bad number: one located line.
    """
    src = str(design.path)
    section = design.file.dmo
    if section is None:
        raise ConfigError("the design has no dmo: section (e.g. dmo: {specs: [RmsAcG1.strain_beam], "
                          "step_percent: 10})", src)
    names = list(section.specs)
    for i, name in enumerate(names):
        if name not in design.spec_ids:
            raise SpecError(f"dmo.specs names {name!r}, which the design does not have (specs: "
                            f"{', '.join(design.spec_ids)})", section.at(f"specs.{i}"))
        kind = design.spec_types[design.spec_index(name)]
        if kind not in ("hard", "soft"):
            raise SpecError(f"dmo.specs names {name!r}, a {kind} spec: a design margin only acts on "
                            "hard and soft specs", section.at(f"specs.{i}"))
    step = step_percent if step_percent is not None else (
        section.step_percent if section.step_percent is not None else 10.0)
    step = _number(step, "--step" if step_percent is not None else section.at("step_percent"),
                   "dmo.step_percent", positive=True)
    start = start_percent if start_percent is not None else (
        section.start_percent if section.start_percent is not None else 0.0)
    start_loc = "--start" if start_percent is not None else section.at("start_percent")
    auto_start = start == AUTO
    if isinstance(start, str) and not auto_start:
        raise ConfigError(f"dmo.start_percent must be a number or {AUTO}, got {start!r}", start_loc)
    start = 0.0 if auto_start else _number(start, start_loc, "dmo.start_percent")
    n = steps if steps is not None else (section.steps if section.steps is not None else DEFAULT_STEPS)
    if isinstance(n, bool) or not isinstance(n, int) or n < 1:
        raise ConfigError(f"dmo.steps must be a whole number >= 1, got {n!r}",
                          "--steps" if steps is not None else section.at("steps"))
    caps_raw = section.freeze_after
    caps: dict[str, float] = {}
    if caps_raw is not None:
        loc = section.at("freeze_after")
        if isinstance(caps_raw, dict):
            for key, value in caps_raw.items():
                if key not in names:
                    raise ConfigError(f"dmo.freeze_after names {key!r}, not one of dmo.specs", loc)
                caps[str(key)] = _number(value, loc, f"dmo.freeze_after.{key}")
        else:
            caps = {name: _number(caps_raw, loc, "dmo.freeze_after") for name in names}
    return DmoSettings(tuple(names), step, start, int(n), caps, auto_start)


# ---------------------------------------------------------------------------- worker
def run_dmo_step(task: dict[str, Any]) -> dict[str, Any]:
    """One DMO optimisation (the task function the executors run).

    Parameters
    ----------
    task : dict
        ``design_file``, ``design_sha256`` (the file must still have this content),
        ``margins`` {spec key: fraction of the Level 2 width}, ``x0`` (free gains or None for
        the design's initial point), ``x0_source``, ``label``.

    Returns
    -------
    dict
        ``result`` (the ``result.json`` document), ``row`` (table row), ``success``,
        ``failing`` {spec key: margin-shifted normalized value}.
    """
    from workbench.optimize.run import initial_point, optimize_design, result_document
    from workbench.optimize.sweep import cached_design, design_row, file_sha256

    t0 = time.perf_counter()
    if file_sha256(task["design_file"]) != task["design_sha256"]:
        raise ConfigError("the design file changed while the DMO ran; start a new DMO (another --out)",
                          task["design_file"])
    design = cached_design(task["design_file"])
    margins = np.zeros(len(design.specs))
    for key, value in task["margins"].items():
        margins[design.spec_index(key)] = float(value)
    if task.get("x0") is None:
        x0, source = initial_point(design)
    else:
        x0, source = np.array(task["x0"], dtype=float), task.get("x0_source", "dmo")
    t1 = time.perf_counter()
    result = optimize_design(design, x0, margins=margins)
    t2 = time.perf_counter()
    doc = result_document(design, result.x, result, x0, source,
                          {"setup_s": t1 - t0, "optimize_s": t2 - t1}, margins)
    return {"result": doc, "row": design_row(design, result.x), "success": bool(result.success),
            "failing": {design.spec_ids[i]: float(v) for i, v in result.failing.items()}}


# ---------------------------------------------------------------------------- state
@dataclass
class _State:
    """The DMO's progress; advanced identically by a fresh step and a replayed one."""

    settings: DmoSettings
    # attempted margin of each DMO spec as a whole number of steps from the start margin, so
    # margins are start + k * step exactly, not sums of rounded increments
    counts: dict[str, int]
    fixed: dict[str, float]             # moved boundaries of the other soft specs, fraction
    active: list[str]
    last_met: dict[str, int] = field(default_factory=dict)
    frozen: dict[str, str] = field(default_factory=dict)   # spec -> why
    x_warm: list[float] | None = None
    warm_source: str = "baseline"
    pareto: int | None = None
    done: bool = False
    end_reason: str = ""

    def percent(self, key: str, count: int | None = None) -> float:
        """Margin (% of the Level 2 width) of DMO spec ``key`` at ``count`` steps (default now)."""
        k = self.counts[key] if count is None else count
        return self.settings.start_percent + k * self.settings.step_percent

    def margin(self, key: str, count: int | None = None) -> float:
        """Margin (fraction of the Level 2 width) of DMO spec ``key``."""
        return self.percent(key, count) / 100.0

    @property
    def margins(self) -> dict[str, float]:
        return {key: self.margin(key) for key in self.settings.specs}

    def step_margins(self) -> dict[str, float]:
        out = dict(self.fixed)
        out.update(self.margins)
        return out

    def advance(self, step: int, success: bool, failing: dict[str, float], x: list[float]) -> None:
        settings = self.settings
        if success:
            self.pareto = step
            self.x_warm, self.warm_source = list(x), f"dmo step {step}"
            for key in list(self.active):
                self.last_met[key] = self.counts[key]
                cap = settings.freeze_after.get(key)
                if cap is not None and self.percent(key, self.counts[key] + 1) > cap + 1e-9:
                    self.active.remove(key)
                    self.frozen[key] = f"reached freeze_after {cap:g} % at step {step}"
                else:
                    self.counts[key] += 1
            if not self.active:
                self.done, self.end_reason = True, "every DMO spec reached its freeze_after margin"
            return
        missed = [k for k in self.active if k in failing]
        keep = [k for k in self.active if k not in failing]
        if not missed or not keep or any(k not in self.last_met for k in missed):
            self.done = True
            others = sorted(set(failing) - set(self.active))
            self.end_reason = (f"step {step} infeasible" + (f" (missed: {', '.join(sorted(failing))})"
                                                             if failing else "")
                               + ("" if self.pareto is not None else "; no feasible step")
                               + (f"; other specs failed: {', '.join(others)}" if others and not missed else ""))
            return
        for key in missed:
            self.active.remove(key)
            self.counts[key] = self.last_met[key]
            self.frozen[key] = f"could not be tightened beyond {self.percent(key):g} % (step {step})"


def _ceil_steps(value: float, step_fraction: float) -> int:
    return max(1, int(math.ceil(value / step_fraction - 1e-9)))


def _first_unmet_count(settings: DmoSettings, key: str, normalized: float, where: str) -> int:
    """Whole steps from the start margin to the first margin whose requirement
    ``normalized + margin <= 0`` a design of value ``normalized`` misses (``start_percent:
    auto``), capped at the last step within ``freeze_after``."""
    if not math.isfinite(normalized):
        raise SpecError(f"dmo.start_percent: {AUTO} needs a finite baseline value of {key}, got {normalized}; "
                        "give the start margin as a number", where)

    def met(count: int) -> bool:   # the margin as _State.margin computes it
        return normalized + (settings.start_percent + count * settings.step_percent) / 100.0 <= 0.0

    count = int(math.floor(-normalized * 100.0 / settings.step_percent)) + 1
    if not met(count - 1):         # float rounding of the division, one step either way
        count -= 1
    elif met(count):
        count += 1
    cap = settings.freeze_after.get(key)
    if cap is not None:
        count = min(count, int(math.floor((cap - settings.start_percent) / settings.step_percent + 1e-9)))
    return count


def _initial_state(settings: DmoSettings, design, baseline_failing: dict[str, float],
                   baseline_normalized: dict[str, float], x_baseline: list[float]) -> _State:
    """Start margins from the baseline (see module docstring, item 2)."""
    step_fraction = settings.step_percent / 100.0
    counts = {k: 0 for k in settings.specs}
    fixed: dict[str, float] = {}
    for key, value in baseline_failing.items():
        if design.spec_types[design.spec_index(key)] != "soft" or value <= 0:
            continue
        n = _ceil_steps(value, step_fraction)
        if key in counts:
            counts[key] = -n
        else:
            fixed[key] = -n * settings.step_percent / 100.0
    if settings.auto_start:
        where = design.file.dmo.at("start_percent")
        counts = {k: _first_unmet_count(settings, k, baseline_normalized[k], where) for k in settings.specs}
    return _State(settings, counts, fixed, list(settings.specs), x_warm=list(x_baseline))


def best_step_label(complete: bool) -> str:
    """What the best step of a DMO is: ``"Pareto-optimal step"`` once the DMO reached its own
    end, ``"best step so far"`` while it runs or when ``--steps`` stopped it first."""
    return "Pareto-optimal step" if complete else "best step so far"


# ---------------------------------------------------------------------------- driver
@dataclass
class DmoOutcome:
    """What ``design dmo`` produced.

    Attributes
    ----------
    directory : Path
    table : pandas.DataFrame
        ``dmo.csv``.
    best_step : int or None
        The last feasible step (None: no step was feasible).
    complete : bool
        The DMO reached its own end (module docstring, item 3); False when ``steps`` stopped it
        first, and then ``best_step`` is the best design so far, not the Pareto-optimal one.
    end_reason : str
        Why the DMO stopped (or that it stopped at ``steps``).
    computed_steps : list of int
        Steps computed by this call (the rest were replayed from their records).
    moved_boundaries : dict
        Spec key -> start margin, % (DMO specs) or fixed margin, % (other soft specs moved into
        Level 2 because the baseline missed them).
    baseline_meets : dict
        DMO spec key -> the largest margin the baseline meets, % of the Level 2 width
        (``-100 x`` its normalized value): where that spec's boundary first binds.
    auto_start : bool
        The start margins are ``start_percent: auto``'s.
    """

    directory: Path
    table: Any
    best_step: int | None
    complete: bool
    end_reason: str
    computed_steps: list
    moved_boundaries: dict
    baseline_meets: dict = field(default_factory=dict)
    auto_start: bool = False

    @property
    def pareto_step(self) -> int | None:
        """The Pareto-optimal step: ``best_step`` of a complete DMO, else None."""
        return self.best_step if self.complete else None

    @property
    def best_step_label(self) -> str:
        """``"Pareto-optimal step"`` or ``"best step so far"`` (:func:`best_step_label`)."""
        return best_step_label(self.complete)


def _manifest(design, settings: DmoSettings, sha: str) -> dict[str, Any]:
    return {"format": MANIFEST_FORMAT, "format_version": MANIFEST_VERSION, "design": design.name,
            "design_file": str(design.path), "design_sha256": sha, "settings": settings.guarded(),
            "steps": settings.steps}


def _check_manifest(path: Path, expected: dict[str, Any]) -> None:
    try:
        found = json.loads(path.read_text())
    except (OSError, ValueError) as exc:
        raise ConfigError(f"unreadable DMO manifest ({exc}); not resuming", str(path)) from None
    if not isinstance(found, dict) or found.get("format") != MANIFEST_FORMAT:
        raise ConfigError("not a DMO manifest; not resuming", str(path))
    if found.get("design") != expected["design"]:
        raise ConfigError(f"holds the DMO of design {found.get('design')!r}, not {expected['design']!r}; "
                          "choose another --out", str(path))
    if found.get("design_sha256") != expected["design_sha256"]:
        raise ConfigError(f"holds a DMO of {expected['design']!r} made from another version of the design "
                          "file (content hash differs); choose another --out", str(path))
    if found.get("settings") != expected["settings"]:
        diff = [k for k in expected["settings"] if found.get("settings", {}).get(k) != expected["settings"][k]]
        raise ConfigError(f"holds a DMO with other settings ({', '.join(diff)} differ: "
                          f"{ {k: found.get('settings', {}).get(k) for k in diff} }); resume with the same "
                          "--step/--start or choose another --out", str(path))


def _required(spec, margin: float) -> float:
    p = getattr(spec, "params", {})
    if "level12" in p and "level23" in p and not isinstance(p["level12"], (list, tuple, dict)):
        return float(p["level12"] - margin * (p["level23"] - p["level12"]))
    return float("nan")


def _table_row(design, state: _State, step: int, success: bool, design_columns: dict[str, Any]) -> dict[str, Any]:
    margins = state.step_margins()
    tightened = [state.percent(k) for k in state.active] or [state.percent(k) for k in state.settings.specs]
    row: dict[str, Any] = {"step": step, "margin_percent": max(tightened), "feasible": bool(success)}
    for key in state.settings.specs:
        row[f"required:{key}"] = _required(design.specs[design.spec_index(key)], margins[key])
        row[f"margin:{key}"] = state.percent(key)
        row[f"tightened:{key}"] = key in state.active
    for key in sorted(state.fixed, key=design.spec_index):
        row[f"margin:{key}"] = 100.0 * state.fixed[key]
    row.update(design_columns)
    return row


def _write_table(out: Path, rows: list[dict[str, Any]], pareto: int | None) -> None:
    from workbench.optimize.sweep import write_table

    table = [{**r, "pareto": r["step"] == pareto} for r in rows]
    write_table(out / "dmo.csv", table, LEAD_COLUMNS)


def default_dmo_dir(design) -> Path:
    """``reports/<design name>_dmo/`` (beside ``design run``'s default folder)."""
    from workbench.optimize.run import default_output_dir

    return default_output_dir(design).parent / f"{design.name}_dmo"


def run_dmo(design_path, out_dir=None, steps: int | None = None, step_percent: float | None = None,
            start_percent: float | str | None = None, resume: bool = False, executor=None,
            quiet: bool = True, also_writes: Sequence[str] = ()) -> DmoOutcome:
    """``design dmo``: run (or resume) a DMO and write its folder.

    Parameters
    ----------
    design_path : path-like
        Design YAML with a ``dmo:`` section.
    out_dir : path-like, optional
        Output folder (default :func:`default_dmo_dir`).
    steps : int, optional
        Most steps (``--steps``; default the file's ``dmo.steps`` or 30).
    step_percent, start_percent : float, optional
        ``--step``, ``--start`` in % of the Level 2 width (default: the file's);
        ``start_percent`` may also be ``"auto"`` (module docstring, item 2).
    resume : bool
        Continue the DMO in ``out_dir`` (its manifest must match this design and settings).
    executor : Executor, optional
        Where each step runs (default: this process). Steps are sequential — each starts from
        the previous one's gains — so more workers do not make a DMO faster; a scheduler runs
        it on a cluster.
    quiet : bool
        No progress display.
    also_writes : sequence of str
        Other files the caller will write into the output folder (``"report.html"``), checked
        for writability before the first step.

    Returns
    -------
    DmoOutcome

    Raises
    ------
    ConfigError, SpecError
        Bad settings; an output folder holding a DMO without ``--resume``; ``--resume`` on a
        folder without a DMO or with another design's or settings' DMO. Nothing is written then.
    OutputError
        The output folder or one of its files cannot be written (checked before the first step).
    """
    from workbench.optimize.executors import SerialExecutor
    from workbench.optimize.result import read_result, write_result
    from workbench.optimize.sweep import cached_design, file_sha256

    design = cached_design(design_path)
    settings = dmo_settings(design, steps, step_percent, start_percent)
    sha = file_sha256(design.path)
    out = Path(out_dir) if out_dir is not None else default_dmo_dir(design)
    manifest = _manifest(design, settings, sha)
    manifest_path = out / "manifest.json"
    check_writable(out, folder=True)
    for name in ("manifest.json", "dmo.csv", *also_writes):
        check_writable(out / name)
    if resume:
        if not manifest_path.exists():
            raise ConfigError("no DMO to resume here (no manifest.json); run without --resume", str(out))
        _check_manifest(manifest_path, manifest)
    elif manifest_path.exists() or (out / "dmo.csv").exists():
        raise ConfigError("holds a DMO already; --resume continues it, or choose another --out", str(out))
    atomic_write(manifest_path, json.dumps(manifest, indent=2) + "\n")

    executor = executor if executor is not None else SerialExecutor()
    base_task = {"design_file": str(design.path), "design_sha256": sha}
    computed: list[int] = []
    progress = _progress(quiet)

    def note(text: str) -> None:
        if progress is not None:
            progress.console.print(text)

    # ---- baseline
    baseline_file = out / "baseline" / "result.json"
    start_margins = {k: settings.start_percent / 100.0 for k in settings.specs}
    if baseline_file.exists():
        doc = read_result(baseline_file)
        base_failing = {k: float(v) for k, v in doc["failing"].items()}
    else:
        answer = executor.run(run_dmo_step, {**base_task, "margins": start_margins, "x0": None,
                                             "label": "baseline"})
        doc = answer["result"]
        doc["dmo"] = {"baseline": True, "margins": start_margins}
        write_result(baseline_file, doc)
        base_failing = answer["failing"]
        computed.append(-1)
        note(f"baseline: {doc['message']}")
    x_base = [float(doc["gains"][n]) for n in design.gain_names]
    base_normalized = {row["key"]: float(row["normalized"]) for row in doc["specs"]
                       if row["key"] in settings.specs}
    state = _initial_state(settings, design, base_failing, base_normalized, x_base)
    moved = {**{k: state.percent(k) for k in settings.specs}, **{k: 100.0 * v for k, v in state.fixed.items()}}

    def outcome_record() -> dict[str, Any]:
        return {"complete": state.done, "best_step": state.pareto, "label": best_step_label(state.done),
                "end_reason": state.end_reason or "running", "auto_start": settings.auto_start,
                "start_margins": moved}

    def write_top_result(doc: dict[str, Any]) -> None:
        # a copy: the step's own record (step_NNN/result.json) keeps no outcome
        write_result(out / "result.json", {**doc, "dmo": {**doc.get("dmo", {}), "outcome": outcome_record()}})

    rows: list[dict[str, Any]] = []
    step = 0
    pareto_doc = None
    last_doc = None
    try:
        while not state.done and step < settings.steps:
            step_file = out / f"step_{step:03d}" / "result.json"
            margins = state.step_margins()
            if step_file.exists():
                doc = read_result(step_file)
                record = doc.get("dmo", {})
                if record.get("margins") != margins:
                    raise ConfigError(f"step {step} was computed with other margins than this DMO "
                                      "gives; choose another --out", str(step_file))
                success, failing, row = bool(record["feasible"]), dict(record["failing"]), record["row"]
            else:
                answer = executor.run(run_dmo_step, {**base_task, "margins": margins, "x0": state.x_warm,
                                                     "x0_source": state.warm_source, "label": f"step {step}"})
                doc, success, failing = answer["result"], answer["success"], answer["failing"]
                row = _table_row(design, state, step, success, answer["row"])
                doc["dmo"] = {"step": step, "margins": margins, "feasible": success, "failing": failing,
                              "active": list(state.active), "row": row}
                write_result(step_file, doc)
                computed.append(step)
                note(f"step {step}: margin {row['margin_percent']:+.1f} % "
                     f"{'feasible' if success else 'infeasible'}")
            rows.append(row)
            x = [float(doc["gains"][n]) for n in design.gain_names]
            state.advance(step, success, failing, x)
            last_doc = doc
            if success:
                pareto_doc = doc
            _write_table(out, rows, state.pareto if state.done else None)
            write_top_result(pareto_doc if pareto_doc is not None else last_doc)
            step += 1
    finally:
        if progress is not None:
            progress.stop()
    if not state.done:
        state.end_reason = (f"stopped after {settings.steps} steps (--steps) before the DMO's own end; "
                            "--resume with more continues")
    elif state.pareto is None and settings.auto_start:
        state.end_reason += ("; the baseline (baseline/result.json), which meets "
                             + ", ".join(f"{k} up to {-100.0 * v:+.3g} %" for k, v in base_normalized.items())
                             + ", is the best design found")
    if rows:   # the final outcome (why it stopped) into the report's result
        write_top_result(pareto_doc if pareto_doc is not None else last_doc)
    import pandas as pd

    table = pd.read_csv(out / "dmo.csv") if rows else pd.DataFrame(columns=list(LEAD_COLUMNS))
    return DmoOutcome(out, table, state.pareto, state.done, state.end_reason, computed, moved,
                      {k: -100.0 * v for k, v in base_normalized.items()}, settings.auto_start)


def _progress(quiet: bool):
    if quiet or not sys.stderr.isatty():
        return None
    from rich.console import Console
    from rich.progress import Progress, SpinnerColumn, TextColumn, TimeElapsedColumn

    progress = Progress(SpinnerColumn(), TextColumn("DMO"), TimeElapsedColumn(), console=Console(stderr=True))
    progress.add_task("dmo", total=None)
    progress.start()
    return progress
