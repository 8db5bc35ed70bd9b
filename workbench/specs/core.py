"""Pure cores of the handling-qualities specifications, on frequency-response data.

Every function here takes a SISO frequency response in one of these forms (see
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
(trailing axis = gains). The rules:

- a frequency defined by an equation ``h(H(w, g), w) = 0`` (gain crossover ``|L| = 1``, phase
  crossover ``arg L = -180 deg``, the -3 dB point of the sensitivity, the ADS-33E ``w135``,
  ``w180``, a rate-limit onset) is differentiated implicitly:
  ``dw/dg = -(dh/dH dH/dg) / (dh/dH dH/dw)``; ``dH/dw`` comes from the model's resolvent
  (``-j C (jwI - A)^-2 B``) or a 4-point central stencil on the exact response;
- a peak (DRP, the worst point of a Nichols curve) follows the Danskin / active-point rule: the
  derivative of a maximum is the partial derivative at the maximising frequency;
- integrals (RMS) and sums (model-following cost) on a fixed grid are differentiated term by term;
- a least-squares fit (LOES) is differentiated through its optimality condition
  (implicit function theorem with the full Hessian of the cost).

Angles are in degrees and gains in dB in the returned dicts (the planes the specs are plotted in);
frequencies in rad/s, times in s.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Callable

import numpy as np
from scipy import optimize

from workbench.errors import SpecError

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
#: Model-following weight of the phase error: 0.01745 = pi/180 (deg^2 weighted like dB^2 per rad).
PHASE_WEIGHT = 0.01745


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
    grid_memo: dict | None = None
    #: Number of gains of the gradient, when known without evaluating.
    n_gains: int | None = None

    @property
    def has_gradient(self) -> bool:
        """True when the source carries the derivative with respect to the gains."""
        return self.evaluate_gradient is not None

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

    def dvalue_dw(self, w) -> np.ndarray:
        """``d value / d w`` at ``w`` (complex, per rad/s)."""
        w = np.atleast_1d(np.asarray(w, dtype=float))
        if self.evaluate_dw is not None:
            return np.asarray(self.evaluate_dw(w), dtype=complex)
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
        if self.evaluate_dw is not None:
            return self.value(w), self.dvalue_dw(w)
        h = 1e-6 * np.maximum(w, 1e-12)
        v = self.value(np.concatenate([w, w - 2 * h, w - h, w + h, w + 2 * h])).reshape(5, -1)
        return v[0], (v[1] - 8 * v[2] + 8 * v[3] - v[4]) / (12 * h)

    def value_gradient_and_dw(self, w):
        """``(value, d value / d gains, d value / d w)`` at ``w`` with one evaluation of the
        source where it allows (see :meth:`value_and_dw`)."""
        w = np.atleast_1d(np.asarray(w, dtype=float))
        if self.evaluate_dw is not None:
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
            hit = self.grid_memo.get(key)
            if hit is None:
                hit = self._grid(lo, hi, points_per_decade, refine)
                for a in hit:
                    a.setflags(write=False)       # shared between specs: never modified
                self.grid_memo[key] = hit
            return hit
        return self._grid(lo, hi, points_per_decade, refine)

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
    return FrequencyFunction(evaluate=ev, evaluate_gradient=evg, evaluate_dw=dw, exact=f.exact,
                             grid_points=f.grid_points, data_w=f.data_w, name=f"integral of {f.name}")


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


# ---------------------------------------------------------------------------- helpers
def _local(f: FrequencyFunction, w: float, gradient: bool):
    """Value, gains derivative (or None) and frequency derivative at one frequency."""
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


def _solve_brackets(fn: Callable[[np.ndarray], np.ndarray], ta, tb, ha, hb, max_iterations: int = 200):
    """Roots of ``fn(t)`` in every bracket ``[ta, tb]`` (``ha``, ``hb`` of opposite signs) at once.

    Safeguarded Newton iteration on all brackets together: each iteration makes *one* call of
    ``fn`` with, per unconverged bracket, the iterate and its two central-difference neighbours
    (the slope); a Newton step that leaves the current bracket (or has no finite slope) is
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
        vals = np.asarray(fn(np.concatenate([tk, tk - d, tk + d])), dtype=float).reshape(3, -1)
        g0, gm, gp = vals
        zero = g0 == 0
        same = np.sign(g0) == np.sign(ha[active])
        a_new = np.where(same & ~zero, tk, ta[active])
        b_new = np.where(~same & ~zero, tk, tb[active])
        ta[active], tb[active] = a_new, b_new
        ha[active] = np.where(same & ~zero, g0, ha[active])
        hb[active] = np.where(~same & ~zero, g0, hb[active])
        with np.errstate(divide="ignore", invalid="ignore"):
            tn = tk - g0 * (2 * d) / (gp - gm)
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


def _roots(f: FrequencyFunction, w, v, h: Callable[[np.ndarray], np.ndarray],
           accept: Callable[[complex], bool] | None = None) -> list[float]:
    """Every sign change of ``h(values)`` on the grid, refined on the exact function in log w
    (all brackets at once, :func:`_solve_brackets`)."""
    hv = h(v)
    out = []
    idx = np.nonzero(np.sign(hv[:-1]) * np.sign(hv[1:]) < 0)[0]
    exact_zero = np.nonzero(hv == 0)[0]
    for i in exact_zero:
        if accept is None or accept(v[i]):
            out.append(float(w[i]))
    if idx.size:
        t = _solve_brackets(lambda t: h(f.value(np.exp(t))), np.log(w[idx]), np.log(w[idx + 1]),
                            hv[idx], hv[idx + 1])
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


def _local_many(f: FrequencyFunction, ws, gradient: bool):
    """:func:`_local` at several frequencies in one call each: values (k,), gains derivatives
    (k, n_gains) or None, frequency derivatives (k,)."""
    ws = np.asarray(ws, dtype=float).reshape(-1)
    if ws.size == 0:
        return np.zeros(0, complex), None, np.zeros(0, complex)
    if gradient:
        return f.value_gradient_and_dw(ws)
    v, d = f.value_and_dw(ws)
    return v, None, d


def _implicit(dh_dv_g, dh_dv_w):
    """dw/dg = -(dh/dg)/(dh/dw) for one root."""
    if dh_dv_w == 0:
        return np.full_like(np.asarray(dh_dv_g, dtype=float), np.nan)
    return -np.asarray(dh_dv_g, dtype=float) / dh_dv_w


#: Points per round of the vectorised zoom of :func:`_maximize` (odd: the centre is kept) ...
MAXIMIZE_POINTS = 33
#: ... its rounds before the stationary-point solve (each divides the interval by 16) ...
MAXIMIZE_ZOOM_ROUNDS = 2
#: ... and the width in ``t = ln w`` at which the zoom alone stops where the objective has no
#: stationary point in the interval (a kink: the value is then exact to roundoff).
MAXIMIZE_TOL = 2e-9
#: Relative size ``|delta dH/dt / H|`` of the directional step that differentiates the objective.
OBJECTIVE_STEP = 1e-7


def _objective_slope(f: FrequencyFunction, objective, t):
    """``d objective(H(e^t)) / dt`` at ``t`` (array): the exact ``dH/dt = w dH/dw`` of the source
    along a central difference of the (algebraic, resonance-free) objective in the H plane."""
    w = np.exp(t)
    H, D = f.value_and_dw(w)
    D = w * D
    with np.errstate(all="ignore"):
        delta = OBJECTIVE_STEP / np.maximum(np.abs(D / H), 1e-300)
        delta = np.where(np.isfinite(delta), np.minimum(delta, 1e-3), 1e-3)
        hi = np.asarray(objective(H + delta * D), dtype=float)
        lo = np.asarray(objective(H - delta * D), dtype=float)
    return (hi - lo) / (2.0 * delta)


def _maximize(f: FrequencyFunction, w, v, objective: Callable[[np.ndarray], np.ndarray]):
    """Frequency (rad/s) and value of the maximum of ``objective(values)`` over the grid,
    refined on the exact function between the neighbours of the best grid point.

    The refinement is vectorised: a zoom in ``t = ln w`` (each round evaluates
    ``MAXIMIZE_POINTS`` equally spaced points in *one* call and keeps the two intervals around
    the best), then the stationary point ``d objective / dt = 0`` solved on the bracket the zoom
    left (:func:`_solve_brackets` on :func:`_objective_slope`). Locating the maximiser by its
    derivative places it to ~1e-10 in ``t`` where values alone cannot do better than
    ``sqrt(eps)`` (the maximum is flat), so the Danskin gradient taken there is the derivative of
    the maximum. Where the slope does not change sign in the bracket (a kink of the Nichols
    diamond gauge, a maximum at a bracket end), the zoom continues to ``MAXIMIZE_TOL``. Never
    returns less than the best grid point.
    """
    ov = objective(v)
    if not np.any(np.isfinite(ov)):
        raise NotEvaluable(f"the {f.name or 'frequency response'} is not finite at these gains")
    i = int(np.nanargmax(ov))
    best_w, best = float(w[i]), float(ov[i])
    if not (f.exact and 0 < i < len(w) - 1):
        return best_w, best
    lo, hi = math.log(w[i - 1]), math.log(w[i + 1])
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
                ts_ = _solve_brackets(fn, [lo], [hi], [slope[0]], [slope[1]])
                wt = float(np.exp(ts_[0]))
                ot = float(objective(f.value([wt]))[0])
                # the stationary point is the maximiser; its value equals the zoom's best to
                # roundoff (the maximum is flat), so it is kept unless clearly worse
                if ot >= best - 64 * np.finfo(float).eps * max(1.0, abs(best)):
                    best_w, best = wt, max(ot, best)
                break
    return best_w, best


# ---------------------------------------------------------------------------- stability margins
def stability_margins(L, w_range=DEFAULT_W_RANGE, gradient: bool = False,
                      points_per_decade: int = POINTS_PER_DECADE) -> dict:
    """Every gain and phase margin of a negative-feedback loop transfer ``L`` in a frequency range.

    The loop is scanned on a dense log grid (plus points clustered at its lightly damped poles and
    zeros, plus adaptive refinement where phase or gain move fast), every crossing is bracketed
    and refined with Brent's method on the exact response, so 100+ state loops with several
    crossings are handled where python-control's ``stability_margins`` (one grid, no refinement)
    loses crossings.

    Parameters
    ----------
    L : LinearModel (SISO), callable, (w, values), Response or FrequencyFunction
        Loop transfer, closed loop ``1/(1+L)``.
    w_range : (float, float)
        Frequency range, rad/s.
    gradient : bool
        Add ``*_gradient`` keys (rows per crossing, columns per gain).
    points_per_decade : int
        Base scan density.

    Returns
    -------
    dict
        ``crossover_frequencies`` (rad/s, every ``|L| = 1``), ``phase_margins_deg`` (one per
        crossover, ``arg L + 180`` wrapped to (-180, 180]), ``phase_margin_frequencies`` (rad/s,
        the same as the crossovers), ``gain_margins_db`` (one per phase crossover ``arg L = -180``:
        ``-20 log10 |L|``, negative when the gain must fall to reach instability),
        ``gain_margin_frequencies`` (rad/s), ``gain_margin_db`` / ``phase_margin_deg`` (the
        smallest ``|margin|``, inf if none) and their frequencies, and the signed
        ``gain_margin_upper_db`` (smallest positive margin: the gain may rise by it; inf if none)
        and ``gain_margin_lower_db`` (negative margin closest to 0: the gain may fall by its
        magnitude; -inf if none) with their ``*_frequency``.
    """
    f = frequency_function(L)
    w, v = f.grid(w_range, points_per_decade)
    wc = _roots(f, w, v, lambda x: np.log(np.maximum(np.abs(x), 1e-300)))
    w180 = _roots(f, w, v, lambda x: x.imag / np.maximum(np.abs(x), 1e-300), accept=lambda x: x.real < 0)
    out = {"crossover_frequencies": np.array(wc), "phase_margin_frequencies": np.array(wc),
           "gain_margin_frequencies": np.array(w180)}
    pm, gm, dpm, dgm, dwc, dw180 = [], [], [], [], [], []
    # every crossing's value, gains derivative and slope in one call each
    V, Gr, Dw = _local_many(f, list(wc) + list(w180), gradient)
    nc = len(wc)
    for k, wk in enumerate(wc):
        vk, gk, dk = V[k], (Gr[k] if gradient else None), Dw[k]
        pm.append(float(wrap_pi(np.angle(vk) + np.pi) * DEG))
        if gradient:
            dw = _implicit((gk / vk).real, (dk / vk).real)
            dwc.append(dw)
            dpm.append(DEG * ((gk / vk).imag + (dk / vk).imag * dw))
    for k, wk in enumerate(w180):
        vk, gk, dk = V[nc + k], (Gr[nc + k] if gradient else None), Dw[nc + k]
        gm.append(float(-DB_PER_NEPER * math.log(abs(vk))))
        if gradient:
            dw = _implicit((gk / vk).imag, (dk / vk).imag)
            dw180.append(dw)
            dgm.append(-DB_PER_NEPER * ((gk / vk).real + (dk / vk).real * dw))
    out["phase_margins_deg"] = np.array(pm)
    out["gain_margins_db"] = np.array(gm)
    i_pm = int(np.argmin(np.abs(pm))) if pm else None
    i_gm = int(np.argmin(np.abs(gm))) if gm else None
    out["phase_margin_deg"] = pm[i_pm] if pm else math.inf
    out["phase_margin_frequency"] = wc[i_pm] if pm else math.nan
    out["gain_margin_db"] = gm[i_gm] if gm else math.inf
    out["gain_margin_frequency"] = w180[i_gm] if gm else math.nan
    # the one convention of every report: signed upper (gain may rise by) and lower (gain may fall
    # by, negative) margins, the smallest of each, with their frequencies
    ups = [k for k, g in enumerate(gm) if g > 0]
    downs = [k for k, g in enumerate(gm) if g <= 0]
    i_up = min(ups, key=lambda k: gm[k]) if ups else None
    i_down = max(downs, key=lambda k: gm[k]) if downs else None
    out["gain_margin_upper_db"] = gm[i_up] if ups else math.inf
    out["gain_margin_upper_frequency"] = w180[i_up] if ups else math.nan
    out["gain_margin_lower_db"] = gm[i_down] if downs else -math.inf
    out["gain_margin_lower_frequency"] = w180[i_down] if downs else math.nan
    out["plot"] = {"w": w, "value": v}
    if gradient:
        ng = _n_gains(f)
        out["crossover_frequencies_gradient"] = np.array(dwc).reshape(-1, ng)
        out["phase_margins_deg_gradient"] = np.array(dpm).reshape(-1, ng)
        out["gain_margin_frequencies_gradient"] = np.array(dw180).reshape(-1, ng)
        out["gain_margins_db_gradient"] = np.array(dgm).reshape(-1, ng)
        out["phase_margin_deg_gradient"] = dpm[i_pm] if pm else np.zeros(ng)
        out["gain_margin_db_gradient"] = dgm[i_gm] if gm else np.zeros(ng)
    return out


def _n_gains(f: FrequencyFunction) -> int:
    if f.n_gains is not None:
        return f.n_gains
    return f.value_and_gradient([1.0])[1].shape[1]


# ---------------------------------------------------------------------------- Nichols margin
def nichols_gauge(dphase_deg, gain_db, gm_db, pm_deg, shape: str = "ellipse"):
    """Gauge of a Nichols exclusion zone centred at (-180 deg, 0 dB): < 1 inside, 1 on, > 1 out.

    ``shape="ellipse"``: ``sqrt((dphase/pm)^2 + (gain/gm)^2)``; ``"diamond"``:
    ``|dphase|/pm + |gain|/gm`` (the straight lines through (-180 +- pm, 0) and (-180, +- gm)).
    ``dphase_deg`` is the phase measured from -180 deg (wrapped), ``gain_db`` the gain.
    """
    x = np.asarray(dphase_deg, dtype=float) / pm_deg
    y = np.asarray(gain_db, dtype=float) / gm_db
    if shape == "ellipse":
        return np.hypot(x, y)
    if shape == "diamond":
        return np.abs(x) + np.abs(y)
    raise SpecError(f"unknown Nichols exclusion-zone shape {shape!r} (use 'ellipse' or 'diamond')")


def _gauge_gradient(x, y, gm, pm, shape):
    """d gauge / d (dphase_deg, gain_db)."""
    if shape == "ellipse":
        r = math.hypot(x / pm, y / gm)
        if r == 0:
            return 0.0, 0.0
        return x / pm ** 2 / r, y / gm ** 2 / r
    return math.copysign(1.0, x) / pm, math.copysign(1.0, y) / gm


def nichols_margin(L, gm_db: float, pm_deg: float, w_range, shape: str = "ellipse",
                   level23: tuple[float, float] | None = None, gradient: bool = False,
                   points_per_decade: int = POINTS_PER_DECADE) -> dict:
    """Penetration of a Nichols exclusion zone by the loop ``L`` over a frequency range.

    The zone is centred at the critical point (-180 deg, 0 dB) (nearest multiple of 360 deg)
    with half-width ``pm_deg`` in phase and half-height ``gm_db`` in gain (Fig. 6.12 of the
    dissertation: sized by the GM/PM requirement).

    Parameters
    ----------
    L : any accepted SISO source
        Loop transfer.
    gm_db, pm_deg : float
        Level 1/2 zone size, dB and deg.
    w_range : (float, float)
        Frequency range of the curve, rad/s.
    shape : {"ellipse", "diamond"}
        Zone shape.
    level23 : (gm_db, pm_deg), optional
        Level 2/3 (inner) zone; enables ``normalized``.
    gradient : bool
        Add ``*_gradient`` keys.

    Returns
    -------
    dict
        ``gauge`` (smallest zone gauge along the curve: < 1 means the zone is penetrated),
        ``penetration`` (``1 - gauge``), ``frequency`` (rad/s), ``phase_deg`` (of the worst point,
        relative to -180 deg), ``gain_db``, ``penetrated`` (bool); with ``level23``:
        ``normalized`` = worst over the curve of ``(1 - rho12)/(1 - rho12/rho23)``, the distance
        to the Level 1/2 zone boundary along the ray from the centre divided by the separation of
        the two boundaries along that ray (0 on the Level 1/2 boundary, 1 on the Level 2/3 one).
    """
    f = frequency_function(L)
    w, v = f.grid(w_range, points_per_decade)

    def coords(x):
        return wrap_pi(np.angle(x) + np.pi) * DEG, DB_PER_NEPER * np.log(np.maximum(np.abs(x), 1e-300))

    def score(x):
        ph, g = coords(x)
        r12 = nichols_gauge(ph, g, gm_db, pm_deg, shape)
        if level23 is None:
            return -r12
        r23 = nichols_gauge(ph, g, level23[0], level23[1], shape)
        ratio = np.where(r23 > 0, r12 / np.where(r23 > 0, r23, 1.0), level23[0] / gm_db)
        return (1.0 - r12) / (1.0 - ratio)

    w_star, best = _maximize(f, w, v, score)
    kink = None
    if shape == "diamond":
        # the diamond gauge has kinks on the axes dphase = 0 and gain = 0, where a maximum along
        # the curve sits at a corner rather than a stationary point: check those points exactly
        for kind, h, acc in (("phase", lambda x: x.imag / np.maximum(np.abs(x), 1e-300), lambda x: x.real < 0),
                             ("gain", lambda x: np.log(np.maximum(np.abs(x), 1e-300)), None)):
            for wr in _roots(f, w, v, h, accept=acc):
                sc = float(score(f.value([wr]))[0])
                if sc > best:
                    w_star, best, kink = wr, sc, kind
    vk, gk, dk = _local(f, w_star, gradient)
    ph, g = (float(c[0]) for c in coords(np.array([vk])))
    rho = float(nichols_gauge(ph, g, gm_db, pm_deg, shape))
    out = {"gauge": rho, "penetration": 1.0 - rho, "frequency": w_star, "phase_deg": ph,
           "gain_db": g, "penetrated": rho < 1.0, "plot": {"w": w, "value": v}}
    if level23 is not None:
        out["normalized"] = float(best)
    if gradient:
        # Danskin: derivative of the max is the partial at the active frequency; at a corner of
        # the diamond the active frequency moves with the gains along dphase = 0 (or gain = 0)
        dph = DEG * (gk / vk).imag
        dg = DB_PER_NEPER * (gk / vk).real
        if kink == "phase":
            dw = _implicit((gk / vk).imag, (dk / vk).imag)
            dg = dg + DB_PER_NEPER * (dk / vk).real * dw
            dph = np.zeros_like(dph)
        elif kink == "gain":
            dw = _implicit((gk / vk).real, (dk / vk).real)
            dph = dph + DEG * (dk / vk).imag * dw
            dg = np.zeros_like(dg)
        a, b = _gauge_gradient(ph, g, gm_db, pm_deg, shape)
        drho = a * dph + b * dg
        out["gauge_gradient"] = drho
        out["penetration_gradient"] = -drho
        if level23 is not None:
            r23 = float(nichols_gauge(ph, g, level23[0], level23[1], shape))
            a23, b23 = _gauge_gradient(ph, g, level23[0], level23[1], shape)
            drho23 = a23 * dph + b23 * dg
            ratio = rho / r23
            dratio = (drho * r23 - rho * drho23) / r23 ** 2
            out["normalized_gradient"] = (-drho * (1 - ratio) + (1 - rho) * dratio) / (1 - ratio) ** 2
    return out


# ---------------------------------------------------------------------------- ADS-33E bandwidth
def _phase_crossing(f, w, unwrapped, target_rad, first_only=True):
    """Frequencies where the unwrapped phase crosses ``target_rad`` (refined on the exact phase,
    locally wrapped about the target)."""
    d = unwrapped - target_rad
    idx = np.nonzero(np.sign(d[:-1]) * np.sign(d[1:]) <= 0)[0]
    out = []
    if f.exact and idx.size:
        fn = lambda t: wrap_pi(np.angle(f.value(np.exp(t))) - target_rad)
        # the locally wrapped phase at the bracket ends (a bracket where it does not change sign
        # is a wrap artefact of the unwrapped scan: skipped)
        hw = wrap_pi(unwrapped - target_rad)
    for i in idx:
        if d[i] == 0:
            out.append(float(w[i]))
        elif f.exact:
            ha, hb = hw[i], hw[i + 1]
            if ha * hb > 0:
                continue
            if ha == 0 or hb == 0:
                out.append(float(w[i] if ha == 0 else w[i + 1]))
            else:
                t = _solve_brackets(fn, [math.log(w[i])], [math.log(w[i + 1])], [ha], [hb])[0]
                out.append(math.exp(t))
        else:
            t = math.log(w[i]) + (math.log(w[i + 1]) - math.log(w[i])) * d[i] / (d[i] - d[i + 1])
            out.append(math.exp(t))
        if first_only:
            break
    return out


def attitude_bandwidth(H, w_range=(0.01, 100.0), response_type: str = "rate",
                       gradient: bool = False, points_per_decade: int = POINTS_PER_DECADE) -> dict:
    """ADS-33E attitude bandwidth and phase delay of a stick -> attitude response.

    Reading of the ADS-33E definitions (as used in Sec. 6.3.3 of the dissertation): ``w180`` is
    the lowest frequency where the phase (unwrapped from low frequency) reaches -180 deg;
    ``bandwidth_phase`` = w135, where the phase is -135 deg (45 deg phase margin);
    ``bandwidth_gain`` is the frequency below w180 where the gain is 6 dB above the gain at w180
    (6 dB gain margin); the phase delay is ``tau_p = dphi_2w180 / (2 w180)`` with
    ``dphi_2w180 = -180 deg - phase(2 w180)`` in rad. Check: for ``e^(-tau s)/s``, w135 =
    pi/(4 tau), w180 = pi/(2 tau) and tau_p = tau/2 exactly.

    Parameters
    ----------
    H : any accepted SISO source
        Attitude response to stick (e.g. phi/dlat, rad/in).
    w_range : (float, float)
        Scan range, rad/s.
    response_type : {"rate", "attitude"}
        ``"rate"``: bandwidth = min(gain, phase bandwidths); ``"attitude"`` (ACAH): bandwidth =
        phase bandwidth.
    gradient : bool
        Add ``*_gradient`` keys.

    Returns
    -------
    dict
        ``bandwidth_phase``, ``bandwidth_gain``, ``bandwidth``, ``w180`` (rad/s; nan if the phase
        never reaches the level in the range), ``phase_delay`` (s; 0 if w180 is not reached or
        2 w180 is above the range), ``gain_limited`` (bool).
    """
    if response_type not in ("rate", "attitude"):
        raise SpecError(f"response_type must be 'rate' or 'attitude', got {response_type!r}")
    f = frequency_function(H)
    w, v = f.grid(w_range, points_per_decade)
    ph = np.unwrap(np.angle(v))
    w135 = (_phase_crossing(f, w, ph, -0.75 * np.pi) or [math.nan])[0]
    w180 = (_phase_crossing(f, w, ph, -np.pi) or [math.nan])[0]
    ng = _n_gains(f) if gradient else 0
    out = {"bandwidth_phase": w135, "w180": w180, "bandwidth_gain": math.nan, "phase_delay": 0.0,
           "plot": {"w": w, "value": v}}
    grads = {k: np.zeros(ng) for k in ("bandwidth_phase", "w180", "bandwidth_gain", "phase_delay")}
    if gradient and math.isfinite(w135):
        vk, gk, dk = _local(f, w135, True)
        grads["bandwidth_phase"] = _implicit((gk / vk).imag, (dk / vk).imag)
    if math.isfinite(w180):
        v180, g180, d180 = _local(f, w180, gradient)
        if gradient:
            dw180 = _implicit((g180 / v180).imag, (d180 / v180).imag)
            grads["w180"] = dw180
        target = math.log(2.0 * abs(v180))
        below = w <= w180
        wg = _roots(f, w[below], v[below], lambda x: np.log(np.maximum(np.abs(x), 1e-300)) - target)
        if wg:
            wbg = max(wg)
            out["bandwidth_gain"] = wbg
            if gradient:
                vk, gk, dk = _local(f, wbg, True)
                # h = ln|H(wbg)| - ln 2 - ln|H(w180)|, with w180 itself moving
                dh_g = (gk / vk).real - ((g180 / v180).real + (d180 / v180).real * dw180)
                grads["bandwidth_gain"] = _implicit(dh_g, (dk / vk).real)
        w2 = 2.0 * w180
        if w2 <= check_w_range(w_range)[1] or f.exact:
            local = np.geomspace(w180, w2, 129)
            phl = np.unwrap(np.concatenate([[np.angle(v180)], np.angle(f.value(local[1:]))]))
            phl += -np.pi - phl[0]
            dphi = -np.pi - phl[-1]
            out["phase_delay"] = dphi / (2.0 * w180)
            if gradient:
                v2, g2, d2 = _local(f, w2, True)
                dphase2 = (g2 / v2).imag + (d2 / v2).imag * 2.0 * dw180
                grads["phase_delay"] = -dphase2 / (2.0 * w180) - dphi / (2.0 * w180 ** 2) * dw180
    bg, bp = out["bandwidth_gain"], out["bandwidth_phase"]
    if response_type == "rate" and math.isfinite(bg) and (not math.isfinite(bp) or bg < bp):
        out["bandwidth"], out["gain_limited"] = bg, True
        grads["bandwidth"] = grads["bandwidth_gain"]
    else:
        out["bandwidth"], out["gain_limited"] = bp, False
        grads["bandwidth"] = grads["bandwidth_phase"]
    if gradient:
        for k, g in grads.items():
            out[f"{k}_gradient"] = np.asarray(g, dtype=float)
    return out


# ---------------------------------------------------------------------------- disturbance rejection
def disturbance_rejection(S, w_range=(0.01, 100.0), gradient: bool = False,
                          points_per_decade: int = POINTS_PER_DECADE) -> dict:
    """Disturbance rejection bandwidth and peak of a sensitivity ``S`` (Sec. 6.3.4).

    DRB is the lowest frequency where ``|S|`` rises through -3 dB (``1/sqrt(2)``); DRP the largest
    ``|S|`` in the range, dB. First-order check: ``L = K/s`` gives ``S = s/(s+K)`` and DRB = K.

    Parameters
    ----------
    S : any accepted SISO source
        Output disturbance -> response (1 at high frequency).
    w_range : (float, float)
        Range, rad/s. If ``|S|`` is above -3 dB already at its low end, DRB is that low end; if it
        never reaches -3 dB, DRB is the high end (both flagged by ``drb_bounded``).
    gradient : bool
        Add ``drb_gradient`` and ``drp_db_gradient``.

    Returns
    -------
    dict
        ``drb`` (rad/s), ``drp_db`` (dB), ``drp_frequency`` (rad/s), ``drb_bounded`` (bool).
    """
    f = frequency_function(S)
    w, v = f.grid(w_range, points_per_decade)
    level = -0.5 * math.log(2.0)
    h = lambda x: np.log(np.maximum(np.abs(x), 1e-300)) - level
    hv = h(v)
    up = np.nonzero((hv[:-1] < 0) & (hv[1:] >= 0))[0]
    ng = _n_gains(f) if gradient else 0
    out = {"plot": {"w": w, "value": v}}
    if hv[0] >= 0:
        out["drb"], out["drb_bounded"], ddrb = float(w[0]), True, np.zeros(ng)
    elif up.size == 0:
        out["drb"], out["drb_bounded"], ddrb = float(w[-1]), True, np.zeros(ng)
    else:
        i = up[0]
        roots = _roots(f, w[i:i + 2], v[i:i + 2], h) if f.exact else []
        if roots:
            wd = roots[0]
        else:
            t = math.log(w[i]) + (math.log(w[i + 1]) - math.log(w[i])) * hv[i] / (hv[i] - hv[i + 1])
            wd = math.exp(t)
        out["drb"], out["drb_bounded"] = wd, False
        if gradient:
            vk, gk, dk = _local(f, wd, True)
            ddrb = _implicit((gk / vk).real, (dk / vk).real)
    wp, peak = _maximize(f, w, v, lambda x: np.log(np.maximum(np.abs(x), 1e-300)))
    out["drp_db"], out["drp_frequency"] = DB_PER_NEPER * peak, wp
    if gradient:
        vk, gk, _ = _local(f, wp, True)
        out["drb_gradient"] = np.asarray(ddrb, dtype=float)
        out["drp_db_gradient"] = DB_PER_NEPER * (gk / vk).real
    return out


# ---------------------------------------------------------------------------- RMS
def rms_grid(w_range, points_per_decade: int = 400, extra=None) -> np.ndarray:
    """Fixed integration grid (rad/s): log-spaced, plus optional extra points (model poles)."""
    lo, hi = check_w_range(w_range)
    n = max(16, int(math.ceil(points_per_decade * math.log10(hi / lo))) + 1)
    w = np.geomspace(lo, hi, n)
    if extra is not None and len(extra):
        extra = np.asarray(extra, dtype=float)
        w = np.unique(np.concatenate([w, extra[(extra > lo) & (extra < hi)]]))
    return w


def rms(H, w_range=(1.0, 100.0), input_psd=None, gradient: bool = False,
        points_per_decade: int = 400) -> dict:
    """RMS of the response of ``H`` to a stationary random input, by frequency integration.

    Eqn 6.8 of the dissertation (garbled in the text: ``RMS = sqrt(1/pi int F(w) dw)``), read as
    ``RMS = sqrt( (1/pi) int_{w1}^{w2} |H(jw)|^2 Phi(w) dw )`` with ``Phi`` the two-sided input
    power spectral density (``Phi = 1``: unit-intensity white noise, ``E[n(t)n(t+s)] =
    delta(s)``). Limiting case: over (0, inf) this equals ``sqrt(C P C^T)`` with ``P`` the
    solution of ``A P + P A^T + B B^T = 0``. Integrated by the trapezoidal rule on a fixed
    log-spaced grid plus points at the model's lightly damped poles (for a LinearModel), so the
    gradient is the exact derivative of the computed value.

    Parameters
    ----------
    H : any accepted SISO source
        Input -> output (e.g. CETI turbulence -> wing-root strain).
    w_range : (float, float)
        Integration range, rad/s (Eqn 6.8: 1 to 100 rad/s).
    input_psd : None, float, or callable ``Phi(w)``
        Two-sided input PSD (units of input^2 per rad/s); None means 1.
    gradient : bool
        Add ``rms_gradient``.
    points_per_decade : int
        Integration density.

    Returns
    -------
    dict
        ``rms`` (output units), ``variance``.
    """
    f = frequency_function(H)
    extra = f.grid_points if f.grid_points.size else None
    if f.data_w is not None:
        lo, hi = check_w_range(w_range)
        w = f.data_w[(f.data_w >= lo) & (f.data_w <= hi)]
        if w.size < 2:
            raise SpecError(f"no sampled frequencies inside [{lo:g}, {hi:g}] rad/s", f.name)
    else:
        w = rms_grid(w_range, points_per_decade, extra)
    psd = np.ones_like(w) if input_psd is None else (
        np.asarray(input_psd(w), dtype=float) if callable(input_psd) else np.full_like(w, float(input_psd)))
    if np.any(psd < 0):
        raise SpecError("input PSD must be non-negative")
    weights = np.zeros_like(w)
    dw = np.diff(w)
    weights[:-1] += dw / 2
    weights[1:] += dw / 2
    weights *= psd / math.pi
    if gradient:
        v, g = f.value_and_gradient(w)
    else:
        v = f.value(w)
    var = float(weights @ np.abs(v) ** 2)
    out = {"rms": math.sqrt(var), "variance": var, "plot": {"w": w, "value": v, "psd": psd}}
    if gradient:
        dvar = weights @ (2.0 * (np.conj(v)[:, None] * g).real)
        out["variance_gradient"] = dvar
        out["rms_gradient"] = dvar / (2.0 * math.sqrt(var)) if var > 0 else np.zeros_like(dvar)
    return out


# ---------------------------------------------------------------------------- model following
def model_following_cost(H, H_cmd, w_range=(0.1, 10.0), n_points: int = 30,
                         gradient: bool = False) -> dict:
    """Model-following mismatch cost ``J = 20/n sum[(dG_dB)^2 + 0.01745 (dphase_deg)^2]``.

    ``dG_dB = 20 log10|H/H_cmd|`` and ``dphase_deg = arg(H/H_cmd)`` (deg, wrapped to
    (-180, 180]) at ``n`` log-spaced frequencies of ``w_range`` (CONDUIT / LOES cost as in
    OpenFlightAnalysis ``LoesCost.m``; a perfect match gives 0).

    Parameters
    ----------
    H : any accepted SISO source
        Achieved response (e.g. closed-loop phi/dlat).
    H_cmd : any accepted SISO source
        Command model with its equivalent delay (same units).
    w_range : (float, float)
        Range, rad/s (Table 6.1: up to 10 rad/s; 4 rad/s for the flexible-wing cases).
    n_points : int
        Number of frequencies.
    gradient : bool
        Add ``cost_gradient`` (derivative through ``H`` and, if it has one, ``H_cmd``).

    Returns
    -------
    dict
        ``cost``, ``w`` (rad/s), ``gain_error_db``, ``phase_error_deg``.
    """
    lo, hi = check_w_range(w_range)
    if n_points < 2:
        raise SpecError(f"model following needs at least 2 frequencies, got {n_points}")
    f, fc = frequency_function(H), frequency_function(H_cmd)
    w = np.geomspace(lo, hi, int(n_points))
    if gradient:
        v, g = f.value_and_gradient(w)
        if fc.has_gradient:
            vc, gc = fc.value_and_gradient(w)
        else:
            vc, gc = fc.value(w), np.zeros_like(g)
    else:
        v, vc = f.value(w), fc.value(w)
    ratio = v / vc
    dg = DB_PER_NEPER * np.log(np.abs(ratio))
    dp = wrap_pi(np.angle(ratio)) * DEG
    n = len(w)
    cost = float(20.0 / n * np.sum(dg ** 2 + PHASE_WEIGHT * dp ** 2))
    out = {"cost": cost, "w": w, "gain_error_db": dg, "phase_error_deg": dp,
           "plot": {"w": w, "value": v, "command": vc}}
    if gradient:
        dlog = g / v[:, None] - gc / vc[:, None]
        ddg = DB_PER_NEPER * dlog.real
        ddp = DEG * dlog.imag
        out["cost_gradient"] = 20.0 / n * np.sum(2 * dg[:, None] * ddg + PHASE_WEIGHT * 2 * dp[:, None] * ddp, axis=0)
    return out


# ---------------------------------------------------------------------------- first-order LOES
def _loes_residuals(p, w, logmag, phase):
    """Residuals (dB, sqrt(weight) deg) of ``K e^(-tau s)/(T s + 1)`` with p = (ln K, T, tau),
    their Jacobian (2n x 3) and second derivatives wrt T (the only nonlinear parameter)."""
    lnk, T, tau = p
    wT = w * T
    rg = DB_PER_NEPER * (logmag - lnk + 0.5 * np.log1p(wT ** 2))
    sw = math.sqrt(PHASE_WEIGHT)
    rp = sw * DEG * (phase + w * tau + np.arctan(wT))
    r = np.concatenate([rg, rp])
    J = np.zeros((2 * len(w), 3))
    J[:len(w), 0] = -DB_PER_NEPER
    J[:len(w), 1] = DB_PER_NEPER * w * wT / (1 + wT ** 2)
    J[len(w):, 1] = sw * DEG * w / (1 + wT ** 2)
    J[len(w):, 2] = sw * DEG * w
    d2 = np.concatenate([DB_PER_NEPER * w ** 2 * (1 - wT ** 2) / (1 + wT ** 2) ** 2,
                         sw * DEG * (-2 * w ** 3 * T) / (1 + wT ** 2) ** 2])
    return r, J, d2


def first_order_loes(H, w_range=(0.1, 10.0), n_points: int = 40, gradient: bool = False) -> dict:
    """Fit the low-order equivalent system ``K e^(-tau s)/(T s + 1)`` to ``H`` over a range.

    Minimises the model-following cost of :func:`model_following_cost` (gain error in dB, phase
    error in deg weighted by 0.01745) at ``n`` log-spaced frequencies (phase unwrapped from the
    low end). The ADS-33E heave fit ``hdot/dcol`` gives ``T_hdot`` and ``tau_hdot`` this way.
    The gradient follows from the optimality condition ``grad_p J(p*, g) = 0`` by the implicit
    function theorem, with the full Hessian (Gauss-Newton term plus residual curvature in T).

    Parameters
    ----------
    H : any accepted SISO source
        Response to fit (e.g. hdot/dcol, ft/s per in).
    w_range : (float, float)
        Fit range, rad/s.
    n_points : int
        Fit frequencies.
    gradient : bool
        Add ``gain_gradient``, ``time_constant_gradient``, ``delay_gradient``, ``cost_gradient``.

    Returns
    -------
    dict
        ``gain`` (units of H), ``time_constant`` (s), ``delay`` (s), ``cost`` (the mismatch J of the
        fit), ``rise_time`` (``delay + time_constant``, s: the 63 % rise of the step response).
    """
    lo, hi = check_w_range(w_range)
    f = frequency_function(H)
    w = np.geomspace(lo, hi, int(n_points))
    if gradient:
        v, g = f.value_and_gradient(w)
    else:
        v = f.value(w)
    if np.any(v == 0):
        raise SpecError("response is zero at a fit frequency; cannot fit a LOES", f.name)
    logmag = np.log(np.abs(v))
    phase = np.unwrap(np.angle(v))
    # shift the unwrapped phase so the low end lies in (-pi, pi]
    phase = phase - 2 * np.pi * np.round((phase[0] - wrap_pi(phase[0])) / (2 * np.pi))
    k0 = float(np.exp(logmag[0]))
    best = None
    for T0 in (0.1, 1.0, 5.0):
        res = optimize.least_squares(lambda p: _loes_residuals(p, w, logmag, phase)[0],
                                     x0=[math.log(k0), T0, 0.0],
                                     jac=lambda p: _loes_residuals(p, w, logmag, phase)[1],
                                     bounds=([-np.inf, 0.0, 0.0], [np.inf, np.inf, np.inf]),
                                     xtol=1e-10, ftol=1e-12, gtol=1e-10, max_nfev=300)
        if best is None or res.cost < best.cost:
            best = res
    p = best.x.copy()
    # polish with full Newton steps (exact Hessian) so the optimum is at machine precision: the
    # derivative by the implicit function theorem is only as good as the optimality condition
    for _ in range(8):
        r, J, d2 = _loes_residuals(p, w, logmag, phase)
        free = np.concatenate([[True], p[1:] > 1e-10])
        idx = np.nonzero(free)[0]
        Hpp = J.T @ J
        Hpp[1, 1] += r @ d2
        try:
            step = np.linalg.solve(Hpp[np.ix_(idx, idx)], (J.T @ r)[idx])
        except np.linalg.LinAlgError:
            break
        trial = p.copy()
        trial[idx] -= step
        trial[1:] = np.maximum(trial[1:], 0.0)
        if _loes_residuals(trial, w, logmag, phase)[0] @ _loes_residuals(trial, w, logmag, phase)[0] > r @ r * (1 + 1e-14):
            break
        p = trial
        if np.max(np.abs(step)) < 1e-15:
            break
    r, J, d2 = _loes_residuals(p, w, logmag, phase)
    n = len(w)
    cost = float(20.0 / n * r @ r)
    out = {"gain": float(math.exp(p[0])), "time_constant": float(p[1]), "delay": float(p[2]),
           "rise_time": float(p[1] + p[2]), "cost": cost, "w": w,
           "plot": {"w": w, "value": v}}
    if gradient:
        # residual derivatives wrt gains: the data enter additively (ln|H| and arg H)
        dlog = g / v[:, None]
        Rg = np.vstack([DB_PER_NEPER * dlog.real, math.sqrt(PHASE_WEIGHT) * DEG * dlog.imag])
        active = (p[1:] > 1e-10)  # T and tau at the bound 0 stay there (active constraint)
        free = np.concatenate([[True], active])
        Hpp = J.T @ J
        Hpp[1, 1] += r @ d2
        Hpg = J.T @ Rg
        dp = np.zeros((3, Rg.shape[1]))
        idx = np.nonzero(free)[0]
        dp[idx] = -np.linalg.solve(Hpp[np.ix_(idx, idx)], Hpg[idx])
        out["gain_gradient"] = math.exp(p[0]) * dp[0]
        out["time_constant_gradient"] = dp[1]
        out["delay_gradient"] = dp[2]
        out["rise_time_gradient"] = dp[1] + dp[2]
        out["cost_gradient"] = 20.0 / n * 2 * (r @ (Rg + J @ dp))
    return out


# ---------------------------------------------------------------------------- eigenvalues
def eigenvalue_derivatives(A, dA=None):
    """Eigenvalues of ``A`` and their derivatives with respect to parameters.

    ``d lambda_i / d g_k = (w_i^H dA_k v_i) / (w_i^H v_i)`` with right/left eigenvectors
    ``v_i``, ``w_i`` (simple eigenvalues).

    Parameters
    ----------
    A : ndarray (n, n)
    dA : ndarray (n_gains, n, n), optional

    Returns
    -------
    lam : ndarray complex (n,)
    dlam : ndarray complex (n, n_gains) or None
    """
    from workbench.control.analysis import eigenvalue_gradients

    A = np.asarray(A, dtype=float)
    if dA is None:
        return np.linalg.eigvals(A), None
    lam, dlam = eigenvalue_gradients(A, np.asarray(dA, dtype=float))
    return lam, dlam.T


def damping_ratio(lam):
    """Damping ratio ``-Re(lambda)/|lambda|`` (1 for lambda = 0 by convention)."""
    lam = np.asarray(lam, dtype=complex)
    mag = np.abs(lam)
    return np.where(mag > 0, -lam.real / np.where(mag > 0, mag, 1.0), 1.0)


def damping_ratio_gradient(lam, dlam):
    """Derivative of the damping ratio of each eigenvalue, from ``dlam`` (n, n_gains)."""
    lam = np.asarray(lam, dtype=complex)[:, None]
    mag = np.abs(lam)
    safe = np.where(mag > 0, mag, 1.0)          # lambda = 0: damping fixed at 1 by convention
    dmag = (np.conj(lam) * dlam).real / safe
    return np.where(mag > 0, -(dlam.real * mag - lam.real * dmag) / safe ** 2, 0.0)


# ---------------------------------------------------------------------------- rate-limit onset
def rate_limit_onset(F, rate_limit: float, amplitude: float, w_range=(0.1, 100.0),
                     gradient: bool = False, points_per_decade: int = POINTS_PER_DECADE) -> dict:
    """Lowest frequency at which a sinusoidal input of ``amplitude`` drives the actuator through
    ``F`` (input -> actuator position) at its rate limit: ``w A |F(jw)| = R`` (Duda's onset
    frequency for OLOP).

    Returns
    -------
    dict
        ``onset_frequency`` (rad/s, nan if the rate limit is never reached in the range).
    """
    if rate_limit <= 0 or amplitude <= 0:
        raise SpecError(f"rate limit and amplitude must be positive, got {rate_limit!r}, {amplitude!r}")
    f = frequency_function(F)
    w, v = f.grid(w_range, points_per_decade)
    c = math.log(rate_limit / amplitude)
    # the root function depends on w explicitly (the ln w term): evaluate through the frequency
    h_grid = np.log(np.maximum(np.abs(v), 1e-300)) + np.log(w) - c
    idx = np.nonzero((h_grid[:-1] < 0) & (h_grid[1:] >= 0))[0]
    out = {"onset_frequency": math.nan, "plot": {"w": w, "value": v}}
    if h_grid[0] >= 0:
        idx = np.array([-1])
    if idx.size:
        i = idx[0]
        if i < 0:
            wo = float(w[0])
        else:
            fn = lambda t: np.log(np.maximum(np.abs(f.value(np.exp(t))), 1e-300)) + t - c
            wo = math.exp(_solve_brackets(fn, [math.log(w[i])], [math.log(w[i + 1])], [h_grid[i]],
                                          [h_grid[i + 1]])[0]) if f.exact \
                else float(math.exp(math.log(w[i]) + (math.log(w[i + 1]) - math.log(w[i])) * h_grid[i] / (h_grid[i] - h_grid[i + 1])))
        out["onset_frequency"] = wo
        if gradient:
            vk, gk, dk = _local(f, wo, True)
            out["onset_frequency_gradient"] = (np.zeros(gk.shape) if i < 0 else
                                               _implicit((gk / vk).real, (dk / vk).real + 1.0 / wo))
    elif gradient:
        out["onset_frequency_gradient"] = np.zeros(_n_gains(f))
    return out
