"""The Spec contract, the normalization rule and the registry of specifications by CONDUIT name.

Normalization (one scalar per spec, what the optimiser sees)
------------------------------------------------------------
1-D spec with value ``x``, Level 1/2 boundary ``b12`` and Level 2/3 boundary ``b23``::

    normalized = (x - b12) / (b23 - b12)

``<= 0`` is Level 1, ``(0, 1]`` Level 2, ``> 1`` Level 3. The same formula serves
bigger-is-better (``b23 < b12``) and smaller-is-better (``b23 > b12``) specs.

2-D spec (bandwidth vs phase delay, heave LOES, Nichols zone, OLOP, gain vs phase margin): the
signed distance from the design point to the Level 1/2 boundary divided by the separation of
the Level 1/2 and Level 2/3 boundaries *along the same direction*, measured on the axes as
plotted (log frequency where the plot is logarithmic):

- box-shaped regions (margins GM x PM, bandwidth x phase delay, T x tau): the direction is each
  axis in turn; the spec value is the worst (largest) of the per-axis values, each a 1-D
  normalization of that coordinate (the log of a frequency for log axes);
- the Nichols exclusion zone: the ray from the zone centre (-180 deg, 0 dB) through the point,
  see :func:`workbench.specs.nichols.nichols_margin`;
- OLOP: the normal to the (parallel) Level 1/2 and Level 2/3 boundary lines.

Design margin: a design margin ``m`` (a fraction of the Level 2 width; CONDUIT's 0 % = just
Level 1) moves the requirement from ``normalized <= 0`` to ``normalized <= -m``
(:func:`meets`).

Derivatives
-----------
``SpecResult.gradient`` is ``d normalized / d gains`` (free gains, order of
``Analysis.gain_names``). A spec whose core differentiates exactly reports
``gradient_method = "exact"``; a spec that cannot (``exact_gradient = False``) or an analysis
whose paths carry no derivative falls back explicitly to central finite differences through
``Analysis.with_gains`` and reports ``"finite-difference"``.

Not evaluable
-------------
At some gains inside the bounds a spec's measurement has no meaning (a step response that
diverges has no first-order fit; a fit whose normal matrix is singular has no derivative). Its
core then raises :class:`NotEvaluable` (a singular linear solve, ``numpy.linalg.LinAlgError``,
counts as one) and :meth:`Spec.evaluate` returns a defined result instead of an exception: raw
``{"not_evaluable": reason}``, normalized :data:`NOT_EVALUABLE` (Level 3), gradient zero. The
optimiser treats it as a very bad value: a step into such gains is rejected, and a start there
shows the spec, and why, in the result.

Provenance
----------
Every boundary parameter carries a provenance string: ``"D: ..."`` stated in the dissertation,
``"V: ..."`` read in a cited public source, ``"assumed: ..."`` otherwise (see
``reference/hq_boundaries.md``). A YAML override replaces it by ``"set: <location>"``.
"""
from __future__ import annotations

import math
import weakref
from dataclasses import dataclass, field
from typing import Any, ClassVar

import numpy as np

from workbench.errors import SpecError
from workbench.specs.frequency_function import FrequencyFunction, NotEvaluable, check_w_range
from workbench.specs.shared_store import MISSING, SharedStore
from workbench.specs.window import LevelBands

SPEC_TYPES = ("hard", "soft", "summed", "check")
#: Largest point count a spec parameter of kind ``count`` accepts (fit frequencies, step samples):
#: far beyond any fit's need (defaults 30-501) and small enough that a typo cannot exhaust memory.
MAX_SPEC_COUNT = 100_000
#: Relative step of the explicit finite-difference fallback.
FD_STEP = 1e-6
#: Normalized value of a spec that is not evaluable at the gains (module docstring): Level 3,
#: nine Level 2 widths beyond the Level 2/3 boundary, so that any evaluable design beats it.
NOT_EVALUABLE = 10.0
#: Normalized value given to a margin component with nothing to measure in its range (no
#: crossing): a full Level 2 width inside Level 1.
ABSENT_COMPONENT = -1.0


def normalize_1d(x: float, level12: float, level23: float) -> float:
    """``(x - b12)/(b23 - b12)``: 0 on the Level 1/2 boundary, 1 on the Level 2/3 boundary."""
    return (x - level12) / (level23 - level12)


def level_of(normalized: float) -> int:
    """Handling-qualities level (1, 2, 3) of a normalized value (NaN counts as Level 3)."""
    if not normalized <= 1.0:
        return 3
    return 1 if normalized <= 0.0 else 2


def meets(normalized: float, design_margin: float = 0.0) -> bool:
    """True when a normalized value satisfies the requirement shifted by a design margin
    ``m`` (fraction of the Level 2 width): ``normalized <= -m``."""
    return normalized <= -design_margin


@dataclass(frozen=True)
class Parameter:
    """A spec parameter with its default, unit and provenance.

    Attributes
    ----------
    default : any
        Default value.
    unit : str
        Unit (``"rad/s"``, ``"dB"``, ``"deg"``, ``"s"``, ``""``).
    provenance : str
        ``"D: ..."``, ``"V: ..."`` or ``"assumed: ..."``.
    doc : str
        What it is.
    kind : str
        ``"number"``, ``"range"`` (two numbers, rad/s), ``"choice:a|b"``, ``"text"``,
        ``"number_or_null"``, ``"bool"``, ``"count"`` (a whole number, 2 to :data:`MAX_SPEC_COUNT`).
    """

    default: Any
    unit: str = ""
    provenance: str = ""
    doc: str = ""
    kind: str = "number"


@dataclass
class SpecResult:
    """Outcome of evaluating one spec at one gain vector.

    Attributes
    ----------
    name, axis, type : str
        The spec's identity and optimisation type.
    raw : float or dict
        The value in the spec's own plane (a dict of coordinates for 2-D specs).
    normalized : float
        The single scalar of the normalization rule (module docstring).
    level : int
        1, 2 or 3.
    plot_data : dict
        The measurement's curves and points (what :meth:`Spec.window` describes the window from).
    gradient : ndarray (n_gains,) or None
        ``d normalized / d gains``.
    gradient_method : str or None
        ``"exact"`` or ``"finite-difference"``.
    """

    name: str
    axis: str
    type: str
    raw: Any
    normalized: float
    level: int
    plot_data: dict = field(default_factory=dict)
    gradient: np.ndarray | None = None
    gradient_method: str | None = None
    variant: str | None = None

    @property
    def id(self) -> str:
        """``name.axis`` (``name.axis.variant`` for a variant)."""
        return f"{self.name}.{self.axis}" + (f".{self.variant}" if self.variant else "")


_REGISTRY: dict[str, type["Spec"]] = {}


def register(cls):
    """Class decorator: register a Spec subclass under its CONDUIT ``name``."""
    _REGISTRY[cls.name] = cls
    return cls


def get_spec_class(name: str) -> type["Spec"]:
    """The Spec class of a CONDUIT name (``"StbMgG1"``); SpecError listing the known names."""
    import workbench.specs  # noqa: F401  (registers every family)

    try:
        return _REGISTRY[name]
    except (KeyError, TypeError):  # TypeError: a list or mapping where a name should be
        raise SpecError(f"unknown spec {name!r} (known: {', '.join(sorted(_REGISTRY))})") from None


def list_specs() -> list[str]:
    """Names of every registered spec."""
    import workbench.specs  # noqa: F401

    return sorted(_REGISTRY)


class Spec:
    """A handling-qualities specification (base class).

    Parameters
    ----------
    axis : str
        Axis the spec applies to (``"roll"``, ``"yaw"``, ``"pitch"``, ``"heave"``; a label for
        axis-free specs such as ``"all"`` or an eigenvalue band).
    type : {"hard", "soft", "summed", "check"}, optional
        Optimisation stage (default: the class's Table 6.1 category).
    location : str, optional
        Where the spec was defined (file:line), for error messages.
    variant : str, optional
        Distinguishes two instances of one spec on one axis (``StbMgG1.roll.nostruct``).
    **parameters
        Overrides of the class parameters (see ``Spec.parameters``).

    Raises
    ------
    SpecError
        Unknown parameter, bad value, or inconsistent boundaries (Level 1 outside Level 2,
        frequency range with min >= max).
    """

    name: ClassVar[str] = ""
    description: ClassVar[str] = ""
    default_type: ClassVar[str] = "soft"
    parameters: ClassVar[dict[str, Parameter]] = {}
    #: Per-axis defaults that replace ``parameters`` defaults (with their provenance).
    axis_defaults: ClassVar[dict[str, dict[str, tuple[Any, str]]]] = {}
    exact_gradient: ClassVar[bool] = True
    #: A gate must be Level 1 before other hard specs mean anything (closed-loop stability):
    #: the optimiser minimises gates alone first when they fail (``optimize.stages``).
    gate: ClassVar[bool] = False

    def __init__(self, axis: str = "all", type: str | None = None, location: str | None = None,
                 variant: str | None = None, **parameters):
        self.axis = str(axis)
        self.variant = variant
        self.location = location or f"spec {self.name}.{self.axis}"
        self.type = type or self.default_type
        if self.type not in SPEC_TYPES:
            raise SpecError(f"spec type must be one of {', '.join(SPEC_TYPES)}, got {self.type!r}",
                            self.location)
        self.params: dict[str, Any] = {k: p.default for k, p in self.parameters.items()}
        self.parameter_provenance: dict[str, str] = {k: p.provenance for k, p in self.parameters.items()}
        for key, (value, prov) in self.axis_defaults.get(self.axis, {}).items():
            self.params[key], self.parameter_provenance[key] = value, prov
        for key, value in parameters.items():
            self.set(key, value, f"set: {self.location}")
        self.validate()

    # ------------------------------------------------------------------ parameters
    def set(self, key: str, value: Any, provenance: str | None = None) -> None:
        """Set one parameter (validated for its kind); records its provenance."""
        if key not in self.parameters:
            raise SpecError(f"unknown parameter {key!r} of {self.name} "
                            f"(parameters: {', '.join(self.parameters)})", self.location)
        self.params[key] = self._coerce(key, value)
        self.parameter_provenance[key] = provenance or f"set: {self.location}"

    def _coerce(self, key, value):
        kind = self.parameters[key].kind
        bad = lambda what: SpecError(f"parameter {key!r} of {self.name} must be {what}, got {value!r}",
                                     self.location)
        if kind == "range":
            try:
                return check_w_range(value)
            except SpecError as exc:
                raise SpecError(f"parameter {key!r}: {exc.message}", self.location) from None
        if kind == "count":
            if (isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value)
                    or value != int(value) or not 2 <= value <= MAX_SPEC_COUNT):
                raise bad(f"a whole number from 2 to {MAX_SPEC_COUNT}")
            return float(value)
        if kind in ("number", "number_or_null"):
            if value is None and kind == "number_or_null":
                return None
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
                raise bad("a finite number")
            return float(value)
        if kind.startswith("choice:"):
            choices = kind.split(":", 1)[1].split("|")
            if value not in choices:
                raise bad(f"one of {', '.join(choices)}")
            return value
        if kind == "bool":
            if not isinstance(value, bool):
                raise bad("true or false")
            return value
        if kind == "lines":
            try:
                arr = np.asarray(value, dtype=float)
            except (TypeError, ValueError):
                raise bad("a list of [x, y] points") from None
            if arr.ndim != 2 or arr.shape[1] != 2 or arr.shape[0] < 2 or not np.all(np.isfinite(arr)):
                raise bad("a list of at least two [x, y] points")
            return arr.tolist()
        return value

    def validate(self) -> None:
        """Check boundary consistency; subclasses extend (the base checks 1-D level pairs)."""
        p = self.params
        if "level12" in p and "level23" in p and p["level12"] is not None and p["level23"] is not None:
            if p["level12"] == p["level23"]:
                raise SpecError(f"{self.name}: level12 and level23 are equal ({p['level12']:g}); the "
                                "Level 2 band must have a width", self.location)
            if hasattr(self, "bigger_is_better"):
                ok = p["level23"] < p["level12"] if self.bigger_is_better else p["level23"] > p["level12"]
                if not ok:
                    rel = "below" if self.bigger_is_better else "above"
                    raise SpecError(f"{self.name}: Level 1 outside Level 2: level23 ({p['level23']:g}) must "
                                    f"lie {rel} level12 ({p['level12']:g})", self.location)

    @property
    def id(self) -> str:
        """``name.axis[.variant]`` (how spec sets, overrides and DMO refer to one spec instance)."""
        return f"{self.name}.{self.axis}" + (f".{self.variant}" if self.variant else "")

    @property
    def provenance(self) -> str:
        """Provenance of every boundary-like parameter, one string."""
        return "; ".join(f"{k}: {v}" for k, v in self.parameter_provenance.items() if v)

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self.id!r}, type={self.type!r})"

    # ------------------------------------------------------------------ evaluation
    def evaluate(self, analysis, gradient: bool = False) -> SpecResult:
        """Evaluate at the analysis' gains.

        Parameters
        ----------
        analysis : workbench.control.analysis.Analysis
            The design at one gain vector.
        gradient : bool
            Also compute ``d normalized / d gains`` (exact where the spec can, else explicit
            central finite differences).

        Returns
        -------
        SpecResult
        """
        want_exact = gradient and self.exact_gradient
        try:
            try:
                raw, normalized, plot_data, grad = self._evaluate(analysis, want_exact)
            except _NoGradient:
                raw, normalized, plot_data, grad = self._evaluate(analysis, False)
            method = None
            if gradient:
                if grad is None:
                    grad = self.finite_difference_gradient(analysis)
                    method = "finite-difference"
                else:
                    method = "exact"
                grad = np.asarray(grad, dtype=float).reshape(-1)
        except (NotEvaluable, np.linalg.LinAlgError) as exc:
            return self.not_evaluable(analysis, str(exc) or type(exc).__name__, gradient)
        normalized = float(normalized)
        if math.isnan(normalized):
            return self.not_evaluable(analysis, "the measurement is NaN at these gains", gradient)
        plot_data.setdefault("normalized", normalized)
        level = self.level_from_raw(raw)
        return SpecResult(self.name, self.axis, self.type, raw, normalized,
                          level_of(normalized) if level is None else level, plot_data, grad, method, self.variant)

    def not_evaluable(self, analysis, reason: str, gradient: bool = False) -> SpecResult:
        """The defined result of a spec that cannot be measured at these gains (module
        docstring, "Not evaluable").

        Parameters
        ----------
        analysis : Analysis
            The design at one gain vector (for the gradient's size).
        reason : str
            Why, in a few words (shown in the result and the report).
        gradient : bool
            Attach a zero gradient.

        Returns
        -------
        SpecResult
            Level 3, normalized :data:`NOT_EVALUABLE`, raw ``{"not_evaluable": reason}``.
        """
        grad = np.zeros(len(analysis.gain_names)) if gradient else None
        plot_data = {"not_evaluable": reason, "normalized": NOT_EVALUABLE}
        return SpecResult(self.name, self.axis, self.type, {"not_evaluable": reason}, NOT_EVALUABLE, 3,
                          plot_data, grad, "exact" if gradient else None, self.variant)

    def level_from_raw(self, raw) -> int | None:
        """The level decided on the raw value directly (exact at the boundaries, where the
        normalized value may round), or None to use the normalized value."""
        return None

    def finite_difference_gradient(self, analysis, step: float = FD_STEP) -> np.ndarray:
        """Central finite differences of ``normalized`` through ``analysis.with_gains``."""
        g0 = np.asarray(analysis.gains, dtype=float)
        out = np.zeros(g0.size)
        for k in range(g0.size):
            h = step * max(1.0, abs(g0[k]))
            gp, gm = g0.copy(), g0.copy()
            gp[k] += h
            gm[k] -= h
            fp = self._evaluate(analysis.with_gains(gp), False)[1]
            fm = self._evaluate(analysis.with_gains(gm), False)[1]
            out[k] = (fp - fm) / (2 * h)
        return out

    def _evaluate(self, analysis, gradient: bool):
        """Return ``(raw, normalized, plot_data, gradient or None)``; subclasses implement."""
        raise NotImplementedError

    # ------------------------------------------------------------------ helpers
    def path(self, analysis, kind: str, axis: str | None = None, gradient: bool = False
             ) -> FrequencyFunction:
        """A path of the analysis as a
        :class:`~workbench.specs.frequency_function.FrequencyFunction`."""
        axis = self.axis if axis is None else axis
        return analysis_path(analysis, kind, axis, gradient)

    def window(self, result: SpecResult):
        """The spec's CONDUIT-like window for an evaluated result (its plane, the Level 1/2 and
        2/3 boundaries, the design), as plain data for the report to draw.

        Parameters
        ----------
        result : SpecResult
            This spec's evaluable result (the report shows a not-evaluable one as its reason).

        Returns
        -------
        one of :data:`workbench.specs.window.WINDOW_KINDS`, or None
            None: the spec has no window of its own (the report shows its normalized value).
        """
        return None


#: Per-analysis store of results several specs share (scan grids of a path, margins of a loop,
#: the sensitivity's DRB/DRP): an analysis is one gain vector, so nothing in it ever goes stale,
#: and it is dropped with the analysis.
_SHARED: "weakref.WeakKeyDictionary" = weakref.WeakKeyDictionary()


def analysis_memo(analysis) -> SharedStore | None:
    """The shared-result store of ``analysis`` (None for an analysis that cannot be weakly
    referenced or hashed: then nothing is shared). An analysis run by the lockstep runner
    (:mod:`workbench.specs.lockstep`) gives its ``wait_for`` as the store's wait hook."""
    try:
        memo = _SHARED.get(analysis)
        if memo is None:
            memo = _SHARED[analysis] = SharedStore(getattr(analysis, "wait_for", None))
        return memo
    except TypeError:
        return None


def shared_result(analysis, key, gradient: bool, compute):
    """``compute()`` once per analysis and ``key``: several specs reading one core result
    (StbMgG1, CrsMnG2 and CrsLnG1 the margins of one loop; DstBwG1 and DstPkG1 one sensitivity)
    compute it once. A result with the gradient also serves a request without it (its values are
    computed the same way)."""
    memo = analysis_memo(analysis)
    if memo is None:
        return compute()
    hit = memo.lookup(("result", key, True))
    if hit is MISSING and not gradient:
        hit = memo.lookup(("result", key, False))
    if hit is MISSING:
        hit = memo.compute(("result", key, bool(gradient)), compute)
    return hit


def analysis_path(analysis, kind: str, axis: str, gradient: bool = False) -> FrequencyFunction:
    """Wrap ``analysis.response(kind, axis, ...)`` as an exact :class:`FrequencyFunction`; with
    ``gradient`` it carries ``d value / d gains`` (None from the analysis -> no gradient). The
    scan grids of one path are shared by every spec of the analysis (:func:`analysis_memo`)."""

    def evaluate(w):
        return analysis.response(kind, axis, np.asarray(w, dtype=float), gradient=False).value

    evaluate_gradient = None
    if gradient:
        def evaluate_gradient(w):
            r = analysis.response(kind, axis, np.asarray(w, dtype=float), gradient=True)
            if r.gradient is None:
                raise _NoGradient
            return r.value, np.asarray(r.gradient).reshape(len(r.value), -1)
    evaluate_with_dw = evaluate_gradient_with_dw = None
    if getattr(analysis, "frequency_derivatives", False):
        # the exact d/dw with the value in one request (a root's Newton step, a peak's slope)
        def evaluate_with_dw(w):
            r = analysis.response(kind, axis, np.asarray(w, dtype=float), gradient=False, frequency_derivative=True)
            return r.value, r.d_w

        if gradient:
            def evaluate_gradient_with_dw(w):
                r = analysis.response(kind, axis, np.asarray(w, dtype=float), gradient=True,
                                      frequency_derivative=True)
                if r.gradient is None:
                    raise _NoGradient
                return r.value, np.asarray(r.gradient).reshape(len(r.value), -1), r.d_w
    memo = analysis_memo(analysis)
    grids = None if memo is None else memo.child(("grids", kind, axis))
    return FrequencyFunction(evaluate=evaluate, evaluate_gradient=evaluate_gradient, exact=True,
                             name=f"{kind} {axis}", grid_memo=grids, n_gains=len(analysis.gain_names),
                             evaluate_with_dw=evaluate_with_dw, evaluate_gradient_with_dw=evaluate_gradient_with_dw)


class _NoGradient(Exception):
    """The analysis path has no gain derivative (the spec then falls back to finite differences)."""


class OneDimensionalSpec(Spec):
    """A spec with one value ``x`` and boundaries ``level12``, ``level23`` (1-D normalization)."""

    bigger_is_better: ClassVar[bool] = False
    raw_label: ClassVar[str] = ""
    raw_unit: ClassVar[str] = ""
    log_axis: ClassVar[bool] = False

    def _evaluate(self, analysis, gradient):
        x, dx, plot = self.value(analysis, gradient)
        p = self.params
        n = normalize_1d(x, p["level12"], p["level23"])
        plot.update({"raw": x, "level12": p["level12"], "level23": p["level23"]})
        grad = None if dx is None else np.asarray(dx, dtype=float) / (p["level23"] - p["level12"])
        return x, n, plot, grad

    def level_from_raw(self, raw):
        p = self.params
        if not isinstance(raw, (int, float)) or math.isnan(raw):
            return 3
        if self.bigger_is_better:
            return 1 if raw >= p["level12"] else (2 if raw >= p["level23"] else 3)
        return 1 if raw <= p["level12"] else (2 if raw <= p["level23"] else 3)

    def value(self, analysis, gradient: bool):
        """Return ``(x, dx/dgains or None, plot_data)``."""
        raise NotImplementedError

    def window(self, result):
        """The value axis with its Level bands and the design's value (:class:`LevelBands`)."""
        pd = result.plot_data
        return LevelBands(pd["raw"], pd["level12"], pd["level23"], self.bigger_is_better, self.raw_label,
                          self.raw_unit, self.log_axis)


def worst_component(components):
    """Worst (largest) of per-axis normalized components ``[(n, dn or None), ...]``, with the
    derivative of the active one (Danskin rule for a max). Absent components (``-inf``: nothing
    to measure) are ignored; if all are absent the value is ``ABSENT_COMPONENT``."""
    n, dn = max(components, key=lambda c: c[0])
    if n == -math.inf:
        n = ABSENT_COMPONENT
    return n, dn


def component(x, dx, level12, level23):
    """1-D normalized component of a box spec and its derivative; an absent (infinite or NaN)
    value gives ``-inf`` (ignored by :func:`worst_component`) with zero derivative."""
    if x is None or not math.isfinite(x):
        return -math.inf, (None if dx is None else np.zeros_like(np.asarray(dx, dtype=float)))
    n = normalize_1d(x, level12, level23)
    return n, (None if dx is None else np.asarray(dx, dtype=float) / (level23 - level12))
