"""First-order LOES specs: FreHeH1 (ADS-33E heave response) and RisLoG1 (TRC rise time).

Both fit ``K e^(-tau s)/(T s + 1)`` to the command response (``command`` path) over 0.1–10 rad/s
(:func:`first_order_loes`, which minimises the model-following cost of
:mod:`workbench.specs.model_following`: this family's fit builds on that family's cost).

FreHeH1 can instead fit the *time response* as ADS-33E prescribes (parameter ``fit: time``): the
vertical-rate response to a unit step of collective "should have a qualitative first-order
appearance for at least 5 s" and the first-order model is "fitted to this 5 s response" ([V]
heli-air.net "HLSR heave axis response criteria", after Padfield; the frequency-domain fit is the
alternative the same source allows). :func:`first_order_step_fit` fits
``y(t) = K (1 - exp(-(t - tau)/T))`` for ``t > tau`` (0 before) by least squares to the step
response sampled every ``duration/(n_time_points - 1)`` s over ``[0, duration]``. The step
response is the exact zero-order-hold discretisation of the closed loop (``analysis.closed_loop()``,
input ``<axis>/stick``, output ``<axis>/response``). Gradient: the fit's optimality condition
``J' r = 0`` differentiated (implicit function theorem, full Hessian with the residual curvature)
applied to the step-response sensitivities ``dy/dg``, which are central differences of the
(linear, exact) simulation in each gain; so the fit itself is never re-solved for a derivative.

FreHeH1 ([V] ADS-33E heave criteria as summarised from Padfield, heli-air.net): Level 1
``T_hdot <= 5 s`` and ``tau_hdot <= 0.2 s``; Level 2 ``tau_hdot <= 0.3 s`` with any T. A box in
(T, tau) normalized by the worst-axis rule; as ADS-33E sets no Level 2/3 limit on T, the
``time_constant_level23`` default 10 s is assumed (it only keeps the value graded).

RisLoG1 (check only, TRC, [D] Table 6.1): value = the LOES rise time ``tau + T`` (s, 63 % of the
step). Boundaries not found: assumed 5 s (Level 1/2) and 10 s (Level 2/3).
"""
from __future__ import annotations

import math

import numpy as np
from scipy import optimize

from workbench.errors import SpecError
from workbench.specs.base import (NotEvaluable, OneDimensionalSpec, Parameter, Spec, component, register,
                                  worst_component)
from workbench.specs.frequency_function import DB_PER_NEPER, DEG, check_w_range, frequency_function, wrap_pi
from workbench.specs.model_following import PHASE_WEIGHT
from workbench.specs.window import BoxRegions


# ---------------------------------------------------------------------------- frequency-domain fit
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

    Minimises the model-following cost of
    :func:`~workbench.specs.model_following.model_following_cost` (gain error in dB, phase error in
    deg weighted by :data:`~workbench.specs.model_following.PHASE_WEIGHT`) at ``n`` log-spaced
    frequencies (phase unwrapped from the low end). The ADS-33E heave fit ``hdot/dcol`` gives
    ``T_hdot`` and ``tau_hdot`` this way. The gradient follows from the optimality condition
    ``grad_p J(p*, g) = 0`` by the implicit function theorem, with the full Hessian (Gauss-Newton
    term plus residual curvature in T).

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


# ---------------------------------------------------------------------------- the specs
_RANGE = Parameter((0.1, 10.0), "rad/s", "assumed: ADS-33E LOES fit range", "fit range", "range")


@register
class FreHeH1(Spec):
    """ADS-33E heave response (first-order LOES of hdot/dcol)."""

    name = "FreHeH1"
    description = "Heave response (1st-order LOES fit)"
    default_type = "soft"
    parameters = {
        "time_constant_level12": Parameter(5.0, "s", "V: ADS-33E heave, T_hdot <= 5 s (Level 1)", "Level 1/2 T"),
        "time_constant_level23": Parameter(10.0, "s", "assumed: ADS-33E allows any T in Level 2", "Level 2/3 T"),
        "delay_level12": Parameter(0.2, "s", "V: ADS-33E heave, tau_hdot <= 0.2 s (Level 1)", "Level 1/2 tau"),
        "delay_level23": Parameter(0.3, "s", "V: ADS-33E heave, tau_hdot <= 0.3 s (Level 2)", "Level 2/3 tau"),
        "w_range": _RANGE,
        "n_points": Parameter(40.0, "", "assumed", "fit frequencies", "count"),
        "fit": Parameter("frequency", "", "assumed: frequency-domain LOES over w_range; ADS-33E fits the "
                         "5 s step response (fit: time)", "fit domain", "choice:frequency|time"),
        "duration": Parameter(5.0, "s", "V: ADS-33E heave, first-order appearance for at least 5 s",
                              "time-domain fit length"),
        "n_time_points": Parameter(501.0, "", "assumed: 0.01 s sampling over 5 s", "time-domain fit samples", "count"),
    }

    def validate(self):
        p = self.params
        for a in ("time_constant", "delay"):
            if not p[f"{a}_level23"] > p[f"{a}_level12"]:
                raise SpecError(f"{self.name}: Level 1 outside Level 2: {a}_level23 must exceed {a}_level12",
                                self.location)
        if not (p["duration"] > 0 and p["n_time_points"] >= 10):
            raise SpecError(f"{self.name}: duration must be positive and n_time_points >= 10", self.location)

    def _evaluate(self, analysis, gradient):
        p = self.params
        if p["fit"] == "time":
            t = np.linspace(0.0, p["duration"], int(p["n_time_points"]))
            y, dy = closed_loop_step(analysis, self.axis, t, gradient)
            fit = first_order_step_fit(t, y, dy)
        else:
            H = self.path(analysis, "command", gradient=gradient)
            fit = first_order_loes(H, p["w_range"], int(p["n_points"]), gradient=gradient)
        n, dn = worst_component([
            component(fit["time_constant"], fit.get("time_constant_gradient"),
                      p["time_constant_level12"], p["time_constant_level23"]),
            component(fit["delay"], fit.get("delay_gradient"), p["delay_level12"], p["delay_level23"])])
        raw = {"time_constant": fit["time_constant"], "delay": fit["delay"], "gain": fit["gain"],
               "fit_cost": fit["cost"]}
        return raw, n, {"raw": raw}, dn

    def window(self, result):
        """T_hdot x tau_hdot with the Level boxes (:class:`~workbench.specs.window.BoxRegions`)."""
        p = self.params
        return BoxRegions((0, p["time_constant_level12"], 0, p["delay_level12"]),
                          (0, p["time_constant_level23"], 0, p["delay_level23"]),
                          (result.raw["time_constant"], result.raw["delay"]), "T_hdot [s]", "tau_hdot [s]",
                          xlim=(0, max(1.5 * p["time_constant_level23"], 1.2 * result.raw["time_constant"])),
                          ylim=(0, max(1.5 * p["delay_level23"], 1.2 * result.raw["delay"])))


@register
class RisLoG1(OneDimensionalSpec):
    """Rise time of a first-order LOES fit (TRC), smaller is better."""

    name = "RisLoG1"
    description = "Rise time (1st-order LOES fit)"
    default_type = "check"
    bigger_is_better = False
    raw_label, raw_unit = "rise time tau + T", "s"
    parameters = {
        "level12": Parameter(5.0, "s", "assumed: RisLoG1 boundaries not found", "Level 1/2 rise time"),
        "level23": Parameter(10.0, "s", "assumed: RisLoG1 boundaries not found", "Level 2/3 rise time"),
        "w_range": Parameter((0.01, 10.0), "rad/s", "assumed: TRC fit range (slow response)", "fit range", "range"),
        "n_points": Parameter(40.0, "", "assumed", "fit frequencies", "count"),
    }

    def value(self, analysis, gradient):
        p = self.params
        H = self.path(analysis, "command", gradient=gradient)
        fit = first_order_loes(H, p["w_range"], int(p["n_points"]), gradient=gradient)
        return fit["rise_time"], fit.get("rise_time_gradient"), {"fit": {k: fit[k] for k in ("gain", "time_constant", "delay")}}


# ---------------------------------------------------------------------------- time-domain fit
def _step_model(q, t):
    """``y = K (1 - exp(-(t - tau)/T))`` (0 for ``t <= tau``) with ``q = (K, T, tau)``: values,
    Jacobian (n x 3) and second derivatives (n x 3 x 3)."""
    K, T, tau = q
    s = t - tau
    on = s > 0
    e = np.where(on, np.exp(-np.where(on, s, 0.0) / T), 1.0)
    s = np.where(on, s, 0.0)
    y = np.where(on, K * (1 - e), 0.0)
    J = np.zeros((len(t), 3))
    J[:, 0] = np.where(on, 1 - e, 0.0)
    J[:, 1] = np.where(on, -K * e * s / T ** 2, 0.0)
    J[:, 2] = np.where(on, -K * e / T, 0.0)
    H = np.zeros((len(t), 3, 3))
    H[:, 0, 1] = H[:, 1, 0] = np.where(on, -e * s / T ** 2, 0.0)
    H[:, 0, 2] = H[:, 2, 0] = np.where(on, -e / T, 0.0)
    H[:, 1, 1] = np.where(on, -K * (e * s ** 2 / T ** 4 - 2 * e * s / T ** 3), 0.0)
    H[:, 1, 2] = H[:, 2, 1] = np.where(on, -K / T ** 2 * (e * s / T - e), 0.0)
    H[:, 2, 2] = np.where(on, -K * e / T ** 2, 0.0)
    return y, J, H


def first_order_step_fit(t, y, dy=None) -> dict:
    """Least-squares fit of the first-order step response ``K (1 - exp(-(t - tau)/T))``.

    Parameters
    ----------
    t : ndarray
        Sample times from 0, s.
    y : ndarray
        Step response at ``t`` (response units per unit step).
    dy : ndarray, shape (len(t), n_gains), optional
        ``dy/dgains``; gives the parameter gradients by the implicit function theorem.

    Returns
    -------
    dict
        ``gain`` (units of y), ``time_constant`` (s), ``delay`` (s, >= 0), ``rise_time``
        (``tau + T``), ``cost`` (RMS residual, units of y) and, with ``dy``, their ``*_gradient``.
    """
    t = np.asarray(t, dtype=float)
    y = np.asarray(y, dtype=float)
    if not np.all(np.isfinite(y)) or np.max(np.abs(y)) > STEP_FIT_MAX_RESPONSE:
        raise NotEvaluable("the step response diverges (no first-order fit)")
    yss = float(y[-1]) if abs(y[-1]) > 0 else float(np.max(np.abs(y)) or 1.0)
    best = None
    for T0 in (0.2, 1.0, 3.0):
        res = optimize.least_squares(lambda q: _step_model(q, t)[0] - y, x0=[yss, T0, 0.02],
                                     jac=lambda q: _step_model(q, t)[1],
                                     bounds=([-np.inf, 1e-6, 0.0], [np.inf, np.inf, t[-1]]),
                                     xtol=1e-14, ftol=1e-14, gtol=1e-14, max_nfev=400)
        if best is None or res.cost < best.cost:
            best = res
    q = best.x.copy()
    # polish with full Newton steps (residual curvature included) so the optimality condition
    # holds to machine precision: the implicit-function derivative is only as good as it
    for _ in range(10):
        m, J, Hm = _step_model(q, t)
        r = m - y
        idx = _free_fit_parameters(q, t)
        Hqq = J.T @ J + np.einsum("i,ijk->jk", r, Hm)
        try:
            dq = np.linalg.solve(Hqq[np.ix_(idx, idx)], (J.T @ r)[idx])
        except np.linalg.LinAlgError:
            break
        trial = q.copy()
        trial[idx] -= dq
        trial[1] = max(trial[1], 1e-6)
        trial[2] = min(max(trial[2], 0.0), t[-1])
        rt = _step_model(trial, t)[0] - y
        if rt @ rt > r @ r * (1 + 1e-13):
            break
        q = trial
        if np.max(np.abs(dq)) < 1e-15:
            break
    r = _step_model(q, t)[0] - y
    out = {"gain": float(q[0]), "time_constant": float(q[1]), "delay": float(q[2]),
           "rise_time": float(q[1] + q[2]), "cost": float(np.sqrt(np.mean(r ** 2))),
           "plot": {"t": t, "y": y}}
    if dy is not None:
        _, J, Hm = _step_model(q, t)
        Hqq = J.T @ J + np.einsum("i,ijk->jk", r, Hm)
        idx = _free_fit_parameters(q, t)                   # a parameter on its bound stays there
        dq = np.zeros((3, dy.shape[1]))
        H_free = Hqq[np.ix_(idx, idx)]
        # the fit's optimum must be isolated for its parameters to have a derivative
        if not np.all(np.isfinite(H_free)) or np.linalg.cond(H_free) > STEP_FIT_MAX_CONDITION:
            raise NotEvaluable("the first-order step fit is degenerate at these gains (its normal "
                               "matrix is singular: no derivative)")
        # d/dg (J' r) = Hqq dq - J' dy = 0
        dq[idx] = np.linalg.solve(H_free, (J.T @ dy)[idx])
        out["gain_gradient"], out["time_constant_gradient"], out["delay_gradient"] = dq
        out["rise_time_gradient"] = dq[1] + dq[2]
    return out


#: A step response larger than this (response units per unit step) has diverged: no fit.
STEP_FIT_MAX_RESPONSE = 1e8
#: Condition number of the fit's reduced normal matrix above which its optimum is not isolated
#: (the implicit-function derivative would be roundoff): ~1/sqrt(eps) of double precision, squared
#: by the normal equations.
STEP_FIT_MAX_CONDITION = 1e14


def _free_fit_parameters(q, t) -> np.ndarray:
    """Indices of the fit parameters (K, T, tau) not held on a bound: T at its floor 1e-6 s and tau
    at 0 or at the end of the window stay there (their derivative is zero)."""
    free = np.array([True, q[1] > 2e-6, 1e-10 < q[2] < t[-1] - 1e-10])
    return np.nonzero(free)[0]


def _step_samples(model, t) -> np.ndarray:
    """Unit-step response of a SISO state-space model at uniform times ``t`` (exact ZOH)."""
    import scipy.linalg as sla

    A, B, C, D = model.A, model.B[:, 0], model.C[0], float(model.D[0, 0])
    n = A.shape[0]
    dt = float(t[1] - t[0])
    M = np.zeros((n + 1, n + 1))
    M[:n, :n] = A * dt
    M[:n, n] = B * dt
    E = sla.expm(M)
    Ad, Bd = E[:n, :n], E[:n, n]
    x = np.zeros(n)
    y = np.empty(len(t))
    for k in range(len(t)):
        y[k] = C @ x + D
        x = Ad @ x + Bd
    return y


def closed_loop_step(analysis, axis: str, t, gradient: bool = False, step: float = 1e-6):
    """Step response stick -> response of ``axis`` at times ``t`` (s) and, with ``gradient``,
    its central-difference sensitivities to the free gains (the simulation is linear and exact,
    so the differences are accurate to ~1e-9 relative).

    Raises
    ------
    SpecError
        The analysis cannot give its closed loop as a state-space model.
    """
    if not hasattr(analysis, "closed_loop"):
        raise SpecError("a time-domain fit needs the closed loop as a state-space model "
                        "(analysis.closed_loop())", f"axis {axis}")

    def simulate(an):
        model = an.closed_loop().select(inputs=[f"{axis}/stick"], outputs=[f"{axis}/response"])
        return _step_samples(model, t)

    y = simulate(analysis)
    if not gradient:
        return y, None
    g0 = np.asarray(analysis.gains, dtype=float)
    dy = np.zeros((len(t), g0.size))
    for k in range(g0.size):
        h = step * max(1.0, abs(g0[k]))
        gp, gm = g0.copy(), g0.copy()
        gp[k] += h
        gm[k] -= h
        dy[:, k] = (simulate(analysis.with_gains(gp)) - simulate(analysis.with_gains(gm))) / (2 * h)
    return y, dy
