"""The frequency-function machinery every spec family measures with: SISO frequency-response
sources, scan grids, root bracketing and refinement, maximisation along frequency, and the
implicit / Danskin derivative rules.

A spec core takes a SISO frequency response in one of these forms (see
:func:`frequency_function`):

- a SISO :class:`~workbench.lti.LinearModel` (evaluated exactly at any frequency; its poles and
  zeros place extra grid points around lightly damped modes);
- a callable ``H(w) -> complex array`` (exact, e.g. a closed form with a pure delay);
- a pair ``(w, values)`` or a :class:`~workbench.control.analysis.Response` (interpolated in
  log-frequency on log-magnitude and unwrapped phase between the given points);
- a :class:`FrequencyFunction` (what the spec library builds from an ``Analysis`` path, with the
  exact derivative with respect to the gains).

and returns a dict of documented keys. With ``gradient=True`` (only for a source that carries
``d value / d gains``) each scalar or per-crossing result ``key`` gets a ``key_gradient`` array
(trailing axis = gains). The rules, and the helpers here that implement them:

- a frequency defined by an equation ``h(H(w, g), w) = 0`` (gain crossover ``|L| = 1``, phase
  crossover ``arg L = -180 deg``, the -3 dB point of the sensitivity, the ADS-33E ``w135``,
  ``w180``, a rate-limit onset) is found by :func:`crossings` / :func:`solve_brackets` and
  differentiated implicitly (:func:`implicit_derivative`):
  ``dw/dg = -(dh/dH dH/dg) / (dh/dH dH/dw)``; ``dH/dw`` comes from the model's resolvent
  (``-j C (jwI - A)^-2 B``), from the analysis (its exact derivative through the closed loop,
  one evaluation with the value) or a 4-point central stencil on the exact response; with an
  exact ``dH/dw`` each Newton step of a root costs one frequency point;
- a peak (DRP, the worst point of a Nichols curve) is found by :func:`maximize` and follows the
  Danskin / active-point rule: the derivative of a maximum is the partial derivative at the
  maximising frequency (:func:`local_response`);
- integrals (RMS) and sums (model-following cost) on a fixed grid are differentiated term by term;
- a least-squares fit (LOES) is differentiated through its optimality condition
  (implicit function theorem with the full Hessian of the cost).

The families' own maths lives in their modules (``stability``, ``nichols``, ``bandwidth``,
``disturbance``, ``rms``, ``model_following``, ``loes``, ``eigenvalues``, ``olop``). Angles are
in degrees and gains in dB in the returned dicts (the planes the specs are drawn in);
frequencies in rad/s, times in s.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from workbench.errors import SpecError
from workbench.specs.shared_store import MISSING, SharedStore

LN10 = math.log(10.0)
DB_PER_NEPER = 20.0 / LN10
DEG = 180.0 / math.pi
#: Default frequency range of a scan when the source does not set one, rad/s.
DEFAULT_W_RANGE = (0.01, 100.0)
#: Grid points per decade of a scan (before adaptive refinement).
POINTS_PER_DECADE = 100
#: Adaptive refinement: split an interval whose phase changes by more than this (deg) ...
MAX_PHASE_STEP_DEG = 10.0
#: ... or whose magnitude changes by more than this (dB).
MAX_GAIN_STEP_DB = 1.5


def wrap_pi(angle):
    """Angle(s) wrapped to (-pi, pi], rad."""
    return np.pi - np.mod(np.pi - np.asarray(angle, dtype=float), 2.0 * np.pi)


# ---------------------------------------------------------------------------- sources
class NotEvaluable(Exception):
    """A spec's measurement has no meaning at these gains (a response that is not finite, a
    diverging step, a degenerate fit); :meth:`workbench.specs.base.Spec.evaluate` turns it into
    a defined Level 3 result ("Not evaluable" in :mod:`workbench.specs.base`)."""


@dataclass
class FrequencyFunction:
    """A SISO frequency response that can be evaluated (and differentiated) at any frequency.

    Parameters
    ----------
    evaluate : callable
        ``evaluate(w) -> complex ndarray (nw,)``, w in rad/s.
    evaluate_gradient : callable, optional
        ``evaluate_gradient(w) -> (value (nw,), d value / d gains (nw, n_gains))``.
    evaluate_dw : callable, optional
        ``d value / d w`` (complex, per rad/s); default a 4-point central stencil on ``evaluate``.
    exact : bool
        True when ``evaluate`` is the exact response (roots are refined on it); False for
        interpolated data.
    grid_points : ndarray, optional
        Frequencies that must be in every scan grid (e.g. around lightly damped poles), rad/s.
    data_w : ndarray, optional
        For sampled data: the sample frequencies (the scan grid is limited to their span).
    name : str
        For messages.
    """

    evaluate: Callable[[np.ndarray], np.ndarray]
    evaluate_gradient: Callable | None = None
    evaluate_dw: Callable | None = None
    exact: bool = True
    grid_points: np.ndarray = field(default_factory=lambda: np.zeros(0))
    data_w: np.ndarray | None = None
    name: str = "response"
    #: Optional store of scan grids (``grid`` results) shared by every FrequencyFunction of one
    #: analysis path, so specs scanning the same path over the same range scan it once.
    grid_memo: SharedStore | None = None
    #: Number of gains of the gradient, when known without evaluating.
    n_gains: int | None = None
    #: Optional ``w -> (value, d value / d w)`` in one evaluation of the source (exact).
    evaluate_with_dw: Callable | None = None
    #: Optional ``w -> (value, d value / d gains, d value / d w)`` in one evaluation (exact).
    evaluate_gradient_with_dw: Callable | None = None

    @property
    def has_gradient(self) -> bool:
        """True when the source carries the derivative with respect to the gains."""
        return self.evaluate_gradient is not None

    def gain_count(self) -> int:
        """Number of gains of the gradient (:attr:`n_gains`, else from one evaluation)."""
        if self.n_gains is not None:
            return self.n_gains
        return self.value_and_gradient([1.0])[1].shape[1]

    def value(self, w) -> np.ndarray:
        """Response at ``w`` (rad/s), complex (nw,)."""
        return np.asarray(self.evaluate(np.atleast_1d(np.asarray(w, dtype=float))), dtype=complex)

    def value_and_gradient(self, w):
        """``(value (nw,), gradient (nw, n_gains))`` at ``w`` (rad/s)."""
        if self.evaluate_gradient is None:
            raise SpecError("this response carries no derivative with respect to the gains",
                            self.name)
        v, g = self.evaluate_gradient(np.atleast_1d(np.asarray(w, dtype=float)))
        return np.asarray(v, dtype=complex), np.asarray(g, dtype=complex)

    @property
    def exact_dw(self) -> bool:
        """True when ``d value / d w`` is exact (not the stencil of :meth:`dvalue_dw`)."""
        return self.evaluate_dw is not None or self.evaluate_with_dw is not None

    def dvalue_dw(self, w) -> np.ndarray:
        """``d value / d w`` at ``w`` (complex, per rad/s)."""
        w = np.atleast_1d(np.asarray(w, dtype=float))
        if self.evaluate_dw is not None:
            return np.asarray(self.evaluate_dw(w), dtype=complex)
        if self.evaluate_with_dw is not None:
            return np.asarray(self.evaluate_with_dw(w)[1], dtype=complex)
        # A relative step far below any modal half-width (zeta*wn >= 1e-4 wn) keeps the stencil's
        # truncation error (h/width)^4 negligible while roundoff stays near eps/h ~ 1e-11.
        h = 1e-6 * np.maximum(w, 1e-12)
        pts = np.concatenate([w - 2 * h, w - h, w + h, w + 2 * h])
        v = self.value(pts).reshape(4, -1)
        return (v[0] - 8 * v[1] + 8 * v[2] - v[3]) / (12 * h)

    def value_and_dw(self, w):
        """``(value, d value / d w)`` at ``w`` (rad/s) with *one* evaluation of the source (the
        stencil points of :meth:`dvalue_dw` appended to ``w``), the same numbers as
        :meth:`value` and :meth:`dvalue_dw`."""
        w = np.atleast_1d(np.asarray(w, dtype=float))
        if self.evaluate_with_dw is not None:
            v, d = self.evaluate_with_dw(w)
            return np.asarray(v, dtype=complex), np.asarray(d, dtype=complex)
        if self.evaluate_dw is not None:
            return self.value(w), self.dvalue_dw(w)
        h = 1e-6 * np.maximum(w, 1e-12)
        v = self.value(np.concatenate([w, w - 2 * h, w - h, w + h, w + 2 * h])).reshape(5, -1)
        return v[0], (v[1] - 8 * v[2] + 8 * v[3] - v[4]) / (12 * h)

    def value_gradient_and_dw(self, w):
        """``(value, d value / d gains, d value / d w)`` at ``w`` with one evaluation of the
        source where it allows (see :meth:`value_and_dw`)."""
        w = np.atleast_1d(np.asarray(w, dtype=float))
        if self.evaluate_gradient_with_dw is not None:
            v, g, d = self.evaluate_gradient_with_dw(w)
            return np.asarray(v, dtype=complex), np.asarray(g, dtype=complex), np.asarray(d, dtype=complex)
        if self.evaluate_dw is not None or self.evaluate_with_dw is not None:
            v, g = self.value_and_gradient(w)
            return v, g, self.dvalue_dw(w)
        h = 1e-6 * np.maximum(w, 1e-12)
        n = len(w)
        v, g = self.value_and_gradient(np.concatenate([w, w - 2 * h, w - h, w + h, w + 2 * h]))
        s = v.reshape(5, -1)
        return s[0], g[:n], (s[1] - 8 * s[2] + 8 * s[3] - s[4]) / (12 * h)

    def grid(self, w_range, points_per_decade: int = POINTS_PER_DECADE, refine: bool = True):
        """Scan grid over ``w_range`` (rad/s): log-spaced, plus the source's own points, plus
        adaptive refinement where phase or gain change fast (exact sources only)."""
        lo, hi = check_w_range(w_range)
        key = (lo, hi, int(points_per_decade), bool(refine))
        if self.grid_memo is not None:
            hit = self.grid_memo.lookup(key)
            if hit is MISSING:
                hit = self.grid_memo.compute(key, lambda: self._shared_grid(lo, hi, points_per_decade, refine))
            return hit
        return self._grid(lo, hi, points_per_decade, refine)

    def _shared_grid(self, lo, hi, points_per_decade, refine):
        w, v = self._grid(lo, hi, points_per_decade, refine)
        for a in (w, v):
            a.setflags(write=False)       # shared between specs: never modified
        return w, v

    def _grid(self, lo, hi, points_per_decade, refine):
        if self.data_w is not None:
            lo, hi = max(lo, self.data_w.min()), min(hi, self.data_w.max())
            inner = self.data_w[(self.data_w >= lo) & (self.data_w <= hi)]
            w = np.unique(np.concatenate([[lo, hi], inner]))
            return w, self.value(w)
        n = max(8, int(math.ceil(points_per_decade * math.log10(hi / lo))) + 1)
        w = np.geomspace(lo, hi, n)
        extra = self.grid_points[(self.grid_points > lo) & (self.grid_points < hi)]
        w = np.unique(np.concatenate([w, extra]))
        v = self.value(w)
        if refine and self.exact:
            w, v = _refine(self, w, v)
        return w, v


def check_w_range(w_range) -> tuple[float, float]:
    """Validate a frequency range ``(min, max)`` in rad/s; raise :class:`SpecError` if bad."""
    try:
        lo, hi = (float(x) for x in w_range)
    except (TypeError, ValueError):
        raise SpecError(f"frequency range must be two numbers [min, max] in rad/s, got {w_range!r}") from None
    if not (math.isfinite(lo) and math.isfinite(hi)) or lo <= 0 or hi <= lo:
        raise SpecError(f"frequency range must satisfy 0 < min < max (rad/s), got [{lo:g}, {hi:g}]")
    return lo, hi


def _refine(f: FrequencyFunction, w, v, rounds: int = 8):
    for _ in range(rounds):
        ph = np.abs(np.diff(np.unwrap(np.angle(v)))) * DEG
        mag = np.abs(np.diff(np.log(np.maximum(np.abs(v), 1e-300)))) * DB_PER_NEPER
        bad = np.nonzero((ph > MAX_PHASE_STEP_DEG) | (mag > MAX_GAIN_STEP_DB))[0]
        if bad.size == 0:
            break
        mid = np.sqrt(w[bad] * w[bad + 1])
        w_all = np.concatenate([w, mid])
        v_all = np.concatenate([v, f.value(mid)])
        order = np.argsort(w_all)
        w, v = w_all[order], v_all[order]
    return w, v


def model_grid_points(model, w_range=None) -> np.ndarray:
    """Frequencies clustered around the lightly damped poles and zeros of ``model`` (rad/s).

    Around each pole/zero of natural frequency ``wn`` and damping ``zeta``, points at
    ``wd + k zeta wn`` for k in +-{0, 0.25, 0.5, 1, 2, 4} resolve the resonance however light.
    """
    lam = list(np.linalg.eigvals(model.A)) if model.n_states else []
    lam += list(siso_zeros(model))
    pts = []
    offsets = np.array([0.0, 0.25, 0.5, 1.0, 2.0, 4.0])
    for z in lam:
        wn = abs(z)
        if wn == 0 or not np.isfinite(wn):
            continue
        wd = abs(z.imag) if abs(z.imag) > 0 else wn
        width = max(abs(z.real), 1e-6 * wn)
        pts.extend(wd + width * offsets)
        pts.extend(wd - width * offsets[1:])
    pts = np.array([p for p in pts if p > 0])
    if w_range is not None:
        lo, hi = w_range
        pts = pts[(pts >= lo) & (pts <= hi)]
    return np.unique(pts)


def siso_zeros(model) -> np.ndarray:
    """Finite transmission zeros of a SISO model (generalised eigenvalues of the Rosenbrock
    pencil), rad/s."""
    import scipy.linalg as sla

    n = model.n_states
    if n == 0:
        return np.zeros(0, dtype=complex)
    M = np.block([[model.A, model.B], [model.C, model.D]])
    N = np.zeros_like(M)
    N[:n, :n] = np.eye(n)
    z = sla.eigvals(M, N)
    return z[np.isfinite(z) & (np.abs(z) < 1e12)]


def frequency_function(H, name: str | None = None) -> FrequencyFunction:
    """Wrap any accepted SISO source (see module docstring) as a :class:`FrequencyFunction`.

    Raises
    ------
    SpecError
        The source is not SISO, or its data are inconsistent (sizes, non-positive frequencies).
    """
    from workbench.lti.linear_model import LinearModel
    from workbench.lti.frequency_response import FrequencyResponder

    if isinstance(H, FrequencyFunction):
        return H
    if isinstance(H, LinearModel):
        if H.n_inputs != 1 or H.n_outputs != 1:
            raise SpecError(f"needs a SISO model, got {H.n_outputs} outputs x {H.n_inputs} inputs "
                            "(select one input and one output)", f"model {H.name!r}")
        resp = FrequencyResponder(H.A, H.B, H.C, H.D)
        n = H.n_states
        # d/ds C (sI-A)^-1 B = -C (sI-A)^-2 B: the response of the cascade of the model with itself
        Aa = np.block([[H.A, np.eye(n)], [np.zeros((n, n)), H.A]])
        Ba = np.vstack([np.zeros((n, 1)), H.B])
        Ca = np.hstack([H.C, np.zeros((1, n))])
        dresp = FrequencyResponder(Aa, Ba, Ca, np.zeros((1, 1))) if n else None
        return FrequencyFunction(
            evaluate=lambda w: resp.evaluate(w)[:, 0, 0],
            evaluate_dw=(lambda w: -1j * dresp.evaluate(w)[:, 0, 0]) if n else (lambda w: np.zeros(len(w), complex)),
            exact=True, grid_points=model_grid_points(H), name=name or f"model {H.name!r}")
    if callable(H):
        return FrequencyFunction(evaluate=lambda w: np.asarray(H(w), dtype=complex) * np.ones(len(w)),
                                 exact=True, name=name or "callable response")
    if hasattr(H, "w") and hasattr(H, "value"):
        w, values, grad = H.w, H.value, getattr(H, "gradient", None)
    else:
        try:
            w, values = H
            grad = None
        except (TypeError, ValueError):
            raise SpecError("a response must be a SISO LinearModel, a callable H(w), a pair "
                            f"(w, values) or a Response; got {type(H).__name__}") from None
    return sampled_function(w, values, grad, name=name or getattr(H, "name", "") or "sampled response")


def integrated(f: FrequencyFunction) -> FrequencyFunction:
    """``f(jw) / (jw)``: a rate response turned into the attitude response (e.g. r -> psi)."""
    ev = lambda w: f.value(w) / (1j * w)
    evg = None
    if f.has_gradient:
        def evg(w):
            v, g = f.value_and_gradient(w)
            return v / (1j * w), g / (1j * w)[:, None]
    dw = lambda w: f.dvalue_dw(w) / (1j * w) - f.value(w) / (1j * w ** 2)
    with_dw = with_gradient_dw = None
    if f.evaluate_with_dw is not None:
        def with_dw(w):
            v, d = f.value_and_dw(w)
            return v / (1j * w), d / (1j * w) - v / (1j * w ** 2)

        if f.evaluate_gradient_with_dw is not None:
            def with_gradient_dw(w):
                v, g, d = f.value_gradient_and_dw(w)
                return v / (1j * w), g / (1j * w)[:, None], d / (1j * w) - v / (1j * w ** 2)
    return FrequencyFunction(evaluate=ev, evaluate_gradient=evg, evaluate_dw=None if with_dw else dw, exact=f.exact,
                             grid_points=f.grid_points, data_w=f.data_w, name=f"integral of {f.name}",
                             n_gains=f.n_gains, evaluate_with_dw=with_dw, evaluate_gradient_with_dw=with_gradient_dw)


def sampled_function(w, values, gradient=None, name: str = "sampled response") -> FrequencyFunction:
    """A :class:`FrequencyFunction` interpolating sampled data (log-frequency; log-magnitude and
    unwrapped phase), optionally with a sampled gain derivative (interpolated linearly)."""
    w = np.asarray(w, dtype=float).ravel()
    values = np.asarray(values, dtype=complex).ravel()
    if w.size != values.size or w.size < 2:
        raise SpecError(f"frequency and response sizes differ or are too small ({w.size} vs {values.size})", name)
    if np.any(w <= 0) or np.any(np.diff(w) <= 0) or not np.all(np.isfinite(values)):
        raise SpecError("frequencies must be positive and increasing and the response finite", name)
    logw = np.log(w)
    logmag = np.log(np.maximum(np.abs(values), 1e-300))
    phase = np.unwrap(np.angle(values))

    def evaluate(x):
        lx = np.log(np.clip(x, w[0], w[-1]))
        return np.exp(np.interp(lx, logw, logmag) + 1j * np.interp(lx, logw, phase))

    evaluate_gradient = None
    if gradient is not None:
        gradient = np.asarray(gradient, dtype=complex).reshape(w.size, -1)

        def evaluate_gradient(x):
            lx = np.log(np.clip(x, w[0], w[-1]))
            g = np.stack([np.interp(lx, logw, gradient[:, k].real) + 1j * np.interp(lx, logw, gradient[:, k].imag)
                          for k in range(gradient.shape[1])], axis=1)
            return evaluate(x), g

    return FrequencyFunction(evaluate=evaluate, evaluate_gradient=evaluate_gradient, exact=False,
                             data_w=w, name=name)


# ---------------------------------------------------------------------------- local values
def local_response(f: FrequencyFunction, w: float, gradient: bool):
    """The response and its derivatives at one frequency (what the implicit and Danskin rules
    need at a root or a maximiser).

    Parameters
    ----------
    f : FrequencyFunction
    w : float
        Frequency, rad/s.
    gradient : bool
        Also the derivative with respect to the gains.

    Returns
    -------
    value : complex
        ``f(jw)`` (units of the response).
    d_gains : complex ndarray (n_gains,) or None
        ``d value / d gains`` (None without ``gradient``).
    d_w : complex
        ``d value / d w``, per rad/s.
    """
    if gradient:
        v, g, d = f.value_gradient_and_dw([w])
        return v[0], g[0], d[0]
    v, d = f.value_and_dw([w])
    return v[0], None, d[0]


#: Absolute tolerance of a refined root in ``t = ln w`` (the xtol of the scalar Brent solver
#: this replaces), and the relative one.
ROOT_XTOL = 1e-14
ROOT_RTOL = 4.0 * np.finfo(float).eps
#: Step in ``t = ln w`` of the central difference giving the Newton slope: its truncation error
#: ``(delta/width)^2`` stays below 1e-6 even for a resonance of damping 0.001, which only slows
#: the (then superlinear) convergence, never moves the root.
NEWTON_SLOPE_STEP = 1e-6
#: A Newton step smaller than this (in ``t``) is the last one needed (quadratic convergence).
NEWTON_ACCEPT = 1e-9


def solve_brackets(fn: Callable[[np.ndarray], np.ndarray], ta, tb, ha, hb, max_iterations: int = 200,
                   fn_and_slope: Callable | None = None):
    """Roots of ``fn(t)`` in every bracket ``[ta, tb]`` (``ha``, ``hb`` of opposite signs) at once.

    Safeguarded Newton iteration on all brackets together: each iteration makes *one* call of
    ``fn`` with, per unconverged bracket, the iterate and its two central-difference neighbours
    (the slope), or one call of ``fn_and_slope`` at the iterates when the caller has the exact
    slope (a third of the points); a Newton step that leaves the current bracket (or has no finite slope) is
    replaced by bisection, and the bracket shrinks around the sign change after every iteration,
    so a root is always found (a pole on the axis is converged to as well; the caller rejects
    it by its residual). Converged when the step is below ``ROOT_XTOL + ROOT_RTOL |t|``, the
    tolerance of the scalar Brent refinement it replaces.

    Parameters
    ----------
    fn : callable
        ``fn(t) -> real ndarray``, vectorised over ``t`` (here ``t = ln w``).
    ta, tb, ha, hb : ndarray
        Bracket ends and the function's values there.
    fn_and_slope : callable, optional
        ``t -> (fn(t), d fn / dt)``, exact; used instead of the central difference.

    Returns
    -------
    ndarray
        One root per bracket (``t``).
    """
    ta, tb = np.array(ta, dtype=float), np.array(tb, dtype=float)
    ha, hb = np.array(ha, dtype=float), np.array(hb, dtype=float)
    n = ta.size
    if n == 0:
        return np.zeros(0)
    # start at the regula-falsi point of the grid bracket (the secant through the ends)
    t = ta - ha * (tb - ta) / (hb - ha)
    t = np.where(np.isfinite(t) & (t > ta) & (t < tb), t, 0.5 * (ta + tb))
    out = t.copy()
    active = np.arange(n)
    d = NEWTON_SLOPE_STEP
    for _ in range(max_iterations):
        tk = t[active]
        if fn_and_slope is not None:
            g0, slope = (np.asarray(x, dtype=float) for x in fn_and_slope(tk))
        else:
            g0, gm, gp = np.asarray(fn(np.concatenate([tk, tk - d, tk + d])), dtype=float).reshape(3, -1)
            slope = (gp - gm) / (2 * d)
        zero = g0 == 0
        same = np.sign(g0) == np.sign(ha[active])
        a_new = np.where(same & ~zero, tk, ta[active])
        b_new = np.where(~same & ~zero, tk, tb[active])
        ta[active], tb[active] = a_new, b_new
        ha[active] = np.where(same & ~zero, g0, ha[active])
        hb[active] = np.where(~same & ~zero, g0, hb[active])
        with np.errstate(divide="ignore", invalid="ignore"):
            tn = tk - g0 / slope
        bad = ~np.isfinite(tn) | (tn <= a_new) | (tn >= b_new)
        tn = np.where(bad, 0.5 * (a_new + b_new), tn)
        tn = np.where(zero, tk, tn)
        tol = ROOT_XTOL + ROOT_RTOL * np.abs(tk)
        # a Newton step below NEWTON_ACCEPT leaves an error ~ step^2 |h''/h'| ~ 1e-18 (well below
        # the tolerance) in its result: accepted without another evaluation
        newton_small = ~bad & (np.abs(tn - tk) < NEWTON_ACCEPT)
        done = zero | newton_small | (np.abs(tn - tk) < tol) | (b_new - a_new < tol)
        t[active] = tn
        out[active] = tn
        active = active[~done]
        if active.size == 0:
            break
    return out


def crossings(f: FrequencyFunction, w, v, h: Callable[[np.ndarray], np.ndarray],
              accept: Callable[[complex], bool] | None = None) -> list[float]:
    """Every sign change of ``h(values)`` on a scan grid, refined on the exact function in log w
    (all brackets at once, :func:`solve_brackets`).

    Parameters
    ----------
    f : FrequencyFunction
        The source the grid was scanned on (refinement evaluates it).
    w, v : ndarray
        Scan grid (rad/s) and the response there (:meth:`FrequencyFunction.grid`).
    h : callable
        ``h(values) -> real ndarray``: the crossing condition (``ln|L|`` for a gain crossover).
    accept : callable, optional
        ``accept(value) -> bool`` keeps only some crossings (``Re L < 0`` for a phase crossover).

    Returns
    -------
    list of float
        Crossing frequencies, rad/s, increasing (a sign change through a pole is not one).
    """
    hv = h(v)
    out = []
    idx = np.nonzero(np.sign(hv[:-1]) * np.sign(hv[1:]) < 0)[0]
    exact_zero = np.nonzero(hv == 0)[0]
    for i in exact_zero:
        if accept is None or accept(v[i]):
            out.append(float(w[i]))
    if idx.size:
        fn_and_slope = None
        if f.exact_dw:
            def fn_and_slope(t):
                w_t = np.exp(t)
                H, D = f.value_and_dw(w_t)
                return h(H), directional_slope(h, H, w_t * D)
        t = solve_brackets(lambda t: h(f.value(np.exp(t))), np.log(w[idx]), np.log(w[idx + 1]),
                           hv[idx], hv[idx + 1], fn_and_slope=fn_and_slope)
        wr = np.exp(t)
        vr = f.value(wr)
        with np.errstate(all="ignore"):
            resid = np.abs(h(vr))
        for wk, vk, rk in zip(wr, vr, resid):
            # a sign change through a pole on the axis is not a root
            if not np.isfinite(vk) or not rk <= 1e-6:
                continue
            if accept is None or accept(vk):
                out.append(float(wk))
    return sorted(out)


def local_responses(f: FrequencyFunction, ws, gradient: bool):
    """:func:`local_response` at several frequencies ``ws`` (rad/s) in one call of the source each:
    values (k,), gains derivatives (k, n_gains) or None, frequency derivatives (k,) per rad/s."""
    ws = np.asarray(ws, dtype=float).reshape(-1)
    if ws.size == 0:
        return np.zeros(0, complex), None, np.zeros(0, complex)
    if gradient:
        return f.value_gradient_and_dw(ws)
    v, d = f.value_and_dw(ws)
    return v, None, d


def implicit_derivative(dh_dv_g, dh_dv_w):
    """``dw/dg = -(dh/dg)/(dh/dw)`` of one root of ``h(H(w, g), w) = 0`` (implicit function
    theorem), rad/s per unit gain; NaN where ``dh/dw = 0`` (a tangency: no derivative).

    Parameters
    ----------
    dh_dv_g : ndarray (n_gains,)
        ``dh/dg`` at the root (through the response).
    dh_dv_w : float
        ``dh/dw`` at the root, per rad/s.
    """
    if dh_dv_w == 0:
        return np.full_like(np.asarray(dh_dv_g, dtype=float), np.nan)
    return -np.asarray(dh_dv_g, dtype=float) / dh_dv_w


#: Points per round of the vectorised zoom of :func:`maximize` (odd: the centre is kept) ...
MAXIMIZE_POINTS = 33
#: ... its rounds before the stationary-point solve (each divides the interval by 16) ...
MAXIMIZE_ZOOM_ROUNDS = 2
#: ... and the width in ``t = ln w`` at which the zoom alone stops where the objective has no
#: stationary point in the interval (a kink: the value is then exact to roundoff).
MAXIMIZE_TOL = 2e-9
#: Relative size ``|delta dH/dt / H|`` of the directional step that differentiates the objective.
OBJECTIVE_STEP = 1e-7


def directional_slope(func, H, D):
    """``d func(H(t)) / dt`` given ``H`` and ``dH/dt = D`` (complex arrays): a central difference
    of ``func`` (algebraic in the H plane, free of the response's resonances) along ``D``, with a
    step of relative size ``OBJECTIVE_STEP`` in H."""
    with np.errstate(all="ignore"):
        delta = OBJECTIVE_STEP / np.maximum(np.abs(D / H), 1e-300)
        delta = np.where(np.isfinite(delta), np.minimum(delta, 1e-3), 1e-3)
        hi = np.asarray(func(H + delta * D), dtype=float)
        lo = np.asarray(func(H - delta * D), dtype=float)
    return (hi - lo) / (2.0 * delta)


def _objective_slope(f: FrequencyFunction, objective, t):
    """``d objective(H(e^t)) / dt`` at ``t`` (array): the exact ``dH/dt = w dH/dw`` of the source
    along a central difference of the (algebraic, resonance-free) objective in the H plane."""
    w = np.exp(t)
    H, D = f.value_and_dw(w)
    return directional_slope(objective, H, w * D)


def _stationary_maximum(f: FrequencyFunction, objective, lo: float, hi: float, best: float):
    """``(w, objective)`` at the stationary point of the objective in ``[lo, hi]`` (``t = ln w``)
    when the exact slope changes sign there from + to - and the point is not below ``best``;
    else None."""
    slope = _objective_slope(f, objective, np.array([lo, hi]))
    if not (np.all(np.isfinite(slope)) and slope[0] > 0 > slope[1]):
        return None
    fn = lambda t: _objective_slope(f, objective, t)
    wt = float(np.exp(solve_brackets(fn, [lo], [hi], [slope[0]], [slope[1]])[0]))
    with np.errstate(all="ignore"):
        ot = float(objective(f.value([wt]))[0])
    if not ot >= best - 64 * np.finfo(float).eps * max(1.0, abs(best)):
        return None
    return wt, max(ot, best)


def maximize(f: FrequencyFunction, w, v, objective: Callable[[np.ndarray], np.ndarray]):
    """Frequency (rad/s) and value of the maximum of ``objective(values)`` over the scan grid
    ``w`` (rad/s), ``v``, refined on the exact function between the neighbours of the best grid
    point (``(w_max, objective_max)``; :class:`NotEvaluable` if the objective is nowhere finite).

    The refinement is vectorised: a zoom in ``t = ln w`` (each round evaluates
    ``MAXIMIZE_POINTS`` equally spaced points in *one* call and keeps the two intervals around
    the best), then the stationary point ``d objective / dt = 0`` solved on the bracket the zoom
    left (:func:`solve_brackets` on :func:`_objective_slope`). Locating the maximiser by its
    derivative places it to ~1e-10 in ``t`` where values alone cannot do better than
    ``sqrt(eps)`` (the maximum is flat), so the Danskin gradient taken there is the derivative of
    the maximum. Where the slope does not change sign in the bracket (a kink of the Nichols
    diamond gauge, a maximum at a bracket end), the zoom continues to ``MAXIMIZE_TOL``. Never
    returns less than the best grid point. A source with the exact frequency derivative
    (:attr:`FrequencyFunction.exact_dw`) first tries the stationary-point solve on the grid
    bracket itself (no zoom: a handful of points instead of ~70).
    """
    ov = objective(v)
    if not np.any(np.isfinite(ov)):
        raise NotEvaluable(f"the {f.name or 'frequency response'} is not finite at these gains")
    i = int(np.nanargmax(ov))
    best_w, best = float(w[i]), float(ov[i])
    if not (f.exact and 0 < i < len(w) - 1):
        return best_w, best
    lo, hi = math.log(w[i - 1]), math.log(w[i + 1])
    if f.exact_dw:
        # with the exact slope the stationary point is solved for on the grid bracket directly;
        # the zoom below remains for kinks, slopes that do not change sign, and a stationary
        # point that is not above the best grid point (a minimum, a lesser maximum)
        found = _stationary_maximum(f, objective, lo, hi, best)
        if found is not None:
            return found
    k = MAXIMIZE_POINTS
    for round_ in range(24):
        ts = np.linspace(lo, hi, k)
        with np.errstate(all="ignore"):
            o = np.asarray(objective(f.value(np.exp(ts))), dtype=float)
        if not np.any(np.isfinite(o)):
            break
        j = int(np.nanargmax(o))
        if o[j] >= best:
            best_w, best = float(math.exp(ts[j])), float(o[j])
        lo, hi = ts[max(j - 1, 0)], ts[min(j + 1, k - 1)]
        if hi - lo < MAXIMIZE_TOL:
            break
        if round_ + 1 >= MAXIMIZE_ZOOM_ROUNDS and 0 < j < k - 1:
            slope = _objective_slope(f, objective, np.array([lo, hi]))
            if np.all(np.isfinite(slope)) and slope[0] > 0 > slope[1]:
                fn = lambda t: _objective_slope(f, objective, t)
                ts_ = solve_brackets(fn, [lo], [hi], [slope[0]], [slope[1]])
                wt = float(np.exp(ts_[0]))
                ot = float(objective(f.value([wt]))[0])
                # the stationary point is the maximiser; its value equals the zoom's best to
                # roundoff (the maximum is flat), so it is kept unless clearly worse
                if ot >= best - 64 * np.finfo(float).eps * max(1.0, abs(best)):
                    best_w, best = wt, max(ot, best)
                break
    return best_w, best
