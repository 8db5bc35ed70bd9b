"""The mean-axis model identified from a multi-body model and a rigid-body model (Sec. 5.3, 5.6).

In the mean-axis structure the rigid-body states' derivatives ``A_R, B_R`` are the rigid-body
ones and the couplings to the structural mode carry only aerodynamic effects (Table 5.2).
:func:`to_mean_axis` takes ``A_R, B_R`` from a rigid-body model, fits the couplings so that the
quasi-static reduction reproduces the multi-body model's static-elastic derivatives (Eqns
5.40-5.41, the least-squares problem of ``_MeanAxisFit``), and places the structural mode's
eigenvalues on the multi-body model's by a Newton iteration with exact eigenvalue sensitivities
(``_match_mode_eigenvalues``).
"""
from __future__ import annotations

import math
from typing import Mapping, Sequence

import numpy as np
import scipy.linalg as sla

from workbench.errors import ModelError, SignalError
from workbench.lti.linear_model import LinearModel
from workbench.lti.structural import (DEFAULT_MODE, influence_coefficient, located, mode_eigen,
                                      output_row, row_prefix, structural_mode)
from workbench.lti.structure_conversion import (base_name, measured_outputs, rebuild_outputs,
                                                require_signals, static_elastic_row,
                                                structural_block)

__all__ = ["to_mean_axis", "EIGENVALUE_MATCH_MAX_ITER", "MEAN_AXIS_MAX_OUTER",
           "EIGENVALUE_MATCH_FLOOR_FACTOR", "EIGENVALUE_MATCH_RTOL"]

#: Newton iterations allowed to place the mode's eigenvalues (quadratic convergence from the
#: multi-body (c, k) takes 3-5 on the published models; the limit only catches a lost track).
EIGENVALUE_MATCH_MAX_ITER = 50
#: Refits of the couplings allowed in :func:`to_mean_axis` when fixed aeroelastic couplings make
#: the fit depend on omega^2 (the fixed point settles in 3-6 on the published models).
MEAN_AXIS_MAX_OUTER = 50
#: Converged when every matched eigenvalue is within this many of its rounding-error floors
#: (``eps ||A||_F kappa``, ``kappa = ||w|| ||v|| / |w^H v|`` its condition number) of the
#: target, or within ``EIGENVALUE_MATCH_RTOL |lambda|`` if that is larger: the eigenvalue of
#: the converged matrix is not computable more closely than the floor, so a tighter bound
#: could only stall.
EIGENVALUE_MATCH_FLOOR_FACTOR = 100.0
EIGENVALUE_MATCH_RTOL = 1e-13


def to_mean_axis(multibody: LinearModel, rigid: LinearModel, *, mode=DEFAULT_MODE,
                 measured=None, fixed: Mapping[str, float] | None = None,
                 free_controls: Sequence[str] = (), structural: str = "eigenvalue",
                 name: str | None = None) -> LinearModel:
    """Mean-axis model identified from a multi-body model and a rigid-body model (Sec. 5.6).

    The conversion steps of Sec. 5.6 ("Multi-body to mean-axis conversion") and Sec. 5.10.3:

    1. ``A_R, B_R`` <- the rigid-body model's stability and control derivatives.
    2. The coupling terms are identified so that a quasi-static reduction of the mean-axis model
       gives the multi-body model's static-elastic model (Eqns 5.5-5.6 for the roll-only model;
       Eqns 5.40-5.41 in general). With ``A_RE[:, eta_dot]`` dropped (it "does not appear in the
       final expression") and ``A_E`` the mode, the reduction is rank one::

           A_se = A_R + a b^T / omega^2        B_se = B_R + a B_E^T / omega^2      (5.40, 5.41)

       ``a = A_RE[:, eta]`` (``Y_eta, L_eta, N_eta``), ``b = A_ER`` (``eta_v, eta_p, eta_r``),
       ``B_E`` (``eta_dlat, eta_dped``) kept from the multi-body model ("the structural control
       derivative is also left in"). Only entries the multi-body model couples are estimated.
       ``a`` and ``b`` are found by least squares on the differences of static-elastic
       derivatives *relative to their size*: the residual of each derivative is
       ``(X_se,ma - X_se,mb) / max(|X_se,mb|, |X_rb|)``, a flex-factor error, so small
       derivatives such as ``Nv`` weigh as much as ``Yr``. There are more equations (9 + 6 for the
       LCTR2) than unknowns (6), so the fit is not exact (Sec. 5.10.3: "correlated").
    3. The structural mode: with ``structural="eigenvalue"`` (default) ``2 zeta omega`` and
       ``omega^2`` are set so that the coupled structural eigenvalue of the mean-axis model
       equals the multi-body model's (the same aircraft has one structural mode); with
       ``"multibody"`` the multi-body ``zeta, omega`` are kept (text after Eqn 5.6); or give both
       ``"zeta"`` and ``"omega"`` in ``fixed``. Since ``a`` enters the reduction as
       ``a / omega^2`` the two steps are iterated to a consistent pair.
    4. Measured outputs (``p_meas``) get the mean-axis influence coefficient of Eqn 5.7, read as
       ``Phi_pma = Phi + L_eta,ma / omega_ma^2`` (Eqn 5.9 solved for ``Phi_pma``; Eqn 5.7 prints
       ``-(L_eta,mb - L_eta,ma)/omega^2``, the same when the two models' ``omega`` agree), with
       ``Phi`` the multi-body partial-fraction influence coefficient. Checked: with the
       published couplings this gives 0.5891 in hover (Eqn 5.45) and 0.4442 in cruise
       (Eqn 5.63, ``0.5932 - 41.32/16.65^2``).

    How close to the published model (Eqn 5.43): the dissertation identified the couplings with
    CIFER on eleven frequency responses (Table B.1), not on the static-elastic derivatives, and
    its result does not reproduce the multi-body static-elastic model exactly (e.g. its
    reduction keeps ``Yr = -1.279`` where the multi-body reduction gives ``+0.653``); the static
    problem alone leaves the split of each product ``a_i b_j`` and the sign of ``a`` weakly
    determined. Expect agreement in the static-elastic derivatives (what is fitted), not in the
    individual couplings; ``fixed`` (e.g. ``{"eta_p": 0, "eta_r": 0}``, the parameters Table B.2
    eliminated) and ``free_controls`` (``["Ydlat"]``, freed in Table B.2) reproduce the
    published set-up.

    Parameters
    ----------
    multibody : LinearModel
        Flexible model with the mode's states.
    rigid : LinearModel
        Rigid-body model with the multi-body model's other states (same names) and inputs.
    mode : (str, str) or str
        The structural mode's states.
    measured : str, sequence or mapping, optional
        Measured outputs of the multi-body model (default ``["p_meas"]`` if present); a mapping
        gives ``Phi`` (the multi-body value) per output instead of the partial-fraction one.
    fixed : mapping, optional
        Couplings held at given values instead of identified, by derivative name (``"Yeta"``,
        ``"Leta"``, ``"eta_v"``, ...), and optionally ``"zeta"`` and ``"omega"`` together.
    free_controls : sequence of str
        Rigid-body control derivatives identified too (``"Ydlat"``).
    structural : {"eigenvalue", "multibody"}
    name : str, optional
        Default ``<base>_mean_axis_identified``.

    Returns
    -------
    LinearModel
        ``metadata`` holds the identified parameters (``"identified"``), the fit's flex-factor
        residuals (``"static_elastic_residual"``), ``"Phi_p"``/``"influence_coefficients"``.

    Raises
    ------
    SignalError
        The rigid model lacks a state or input, an unknown mode state, fixed or free name.
    ModelError
        The mode is not a mode, or the structural matching fails.
    """
    func = "to_mean_axis"
    where = located(func, multibody)
    rate, disp = structural_mode(multibody, mode, func)
    ir, idp = multibody.state_index([rate, disp])
    rest = [i for i in range(multibody.n_states) if i not in (ir, idp)]
    rest_names = [multibody.states[i] for i in rest]
    require_signals(rigid, "rigid", rest_names, multibody.inputs, where,
                    states_are="the multi-body model's rigid-body states")
    if structural not in ("eigenvalue", "multibody"):
        raise ModelError(f"unknown structural option {structural!r} (eigenvalue or multibody)", where)
    irig = rigid.state_index(rest_names)
    AR = rigid.A[np.ix_(irig, irig)].copy()
    BR = rigid.B[np.ix_(irig, rigid.input_index(multibody.inputs))].copy()
    se = multibody.quasi_static([rate, disp])
    problem = _MeanAxisFit(multibody, rate, disp, rest, AR, BR, se, fixed, free_controls, where)

    # structural mode and couplings, iterated to a consistent pair (a enters as a / omega^2)
    _, _, target_pair = mode_eigen(multibody, rate, disp)
    if "omega" in problem.fixed:
        c, k = 2.0 * problem.fixed["zeta"] * problem.fixed["omega"], problem.fixed["omega"] ** 2
    else:
        c, k = -multibody.A[ir, ir], -multibody.A[ir, idp]
    theta = problem.identify(k)
    matching = None
    if "omega" not in problem.fixed and structural == "eigenvalue":
        newton_total = 0
        # a fixed-point iteration between the couplings and the mode: the couplings are fitted
        # with a / omega^2 free, so only fixed aeroelastic couplings (which do not scale with
        # omega^2) make the pair (c, k) depend on the fit; converged when (c, k) repeat to 1e-12
        for outer in range(1, MEAN_AXIS_MAX_OUTER + 1):
            (c_new, k_new), matching = _match_mode_eigenvalues(
                lambda ck, theta=theta: problem.assemble(theta, ck[0], ck[1])[0],
                problem.structural_sensitivities(theta), target_pair, (c, k), where)
            if problem.has_fixed_aeroelastic:
                theta = problem.identify(k_new, start=theta)
            done = abs(k_new - k) <= 1e-12 * k and abs(c_new - c) <= 1e-12 * max(abs(c), 1.0)
            c, k = c_new, k_new
            newton_total += matching["iterations"]
            matching.update(iterations=newton_total, outer_iterations=outer)
            if done or not problem.has_fixed_aeroelastic:
                break
        else:
            raise ModelError(f"the couplings and the structural mode did not settle in "
                             f"{MEAN_AXIS_MAX_OUTER} refits; use structural='multibody'", where)
    A, B = problem.assemble(theta, c, k)
    m = multibody.n_inputs
    mean_axis = multibody.replace(A=A, B=B, C=np.zeros((0, A.shape[0])), D=np.zeros((0, m)), outputs=[])

    # measured outputs: y = y'(rigid part) + Phi_ma eta_dot, with Phi_ma = Phi + C_R a / omega^2
    meas = measured_outputs(multibody, measured)
    a_vec = A[rest, idp]
    phis, out_rows = {}, {}
    for y, phi in meas.items():
        output_row(multibody, y, func)
        if phi is None:
            phi = influence_coefficient(multibody, (rate, disp), y, method="partial_fraction")
        cy, dy = static_elastic_row(multibody, se, y, rest)
        phi_ma = float(phi + cy[rest] @ a_vec / k)
        cy[ir] += phi_ma
        phis[y] = phi_ma
        out_rows[y] = (cy, dy)
    result, dropped = rebuild_outputs(multibody, mean_axis, out_rows)

    meta = {
        "model_structure": "mean_axis",
        "derived_from": multibody.name,
        "rigid_model": rigid.name,
        "source": f"to_mean_axis of {multibody.name!r} with {rigid.name!r} (dissertation Sec. 5.6, "
                  "Eqns 5.5-5.8, 5.40-5.41)",
        "elastic_states": [rate, disp],
        "identified": problem.named(theta, k, free_only=True),
        "couplings": problem.named(theta, k),
        "fixed": dict(problem.fixed),
        "structural_mode": {"zeta": c / (2.0 * math.sqrt(k)), "omega": math.sqrt(k),
                            "matched": "fixed" if "omega" in problem.fixed else structural,
                            **({"matching": matching} if matching else {})},
        "static_elastic_residual": problem.named_residual(theta, k),
        "influence_coefficients": phis,
        "dropped_outputs": dropped,
    }
    res = list(meta["static_elastic_residual"].values())
    meta["static_elastic_rms"] = float(np.sqrt(np.mean(np.square(res)))) if res else 0.0
    if "p_meas" in phis:
        meta["Phi_p"] = phis["p_meas"]
    if "theta0" in multibody.metadata:
        meta["theta0"] = multibody.metadata["theta0"]
    return result.replace(name=name or f"{base_name(multibody.name)}_mean_axis_identified", metadata=meta)


def _match_mode_eigenvalues(A_of, sensitivities, target_pair, start, where):
    """Newton iteration placing a structural mode's eigenvalue pair at ``target_pair``.

    Solves ``lambda_i(A(c, k)) = target_i`` for the mode's ``c = 2 zeta omega`` and
    ``k = omega^2`` (two real equations: real and imaginary part of the upper root of a complex
    pair, or the two roots of a real pair). ``A`` is affine in ``(c, k)`` with the constant
    derivatives ``sensitivities = (dA/dc, dA/dk)``, so the Jacobian is exact: a simple
    eigenvalue moves by ``d lambda = w^H dA v / (w^H v)`` (left/right eigenvectors ``w, v``).
    Each target root is tracked as the nearest eigenvalue of the current matrix, so the
    iteration does not depend on a participation ranking or on a generic solver's progress
    heuristics. Steps are halved until the residual decreases (at most 30 times).

    Parameters
    ----------
    A_of : callable
        ``(c, k) -> A`` (state matrix, 1/s).
    sensitivities : (ndarray, ndarray)
        ``dA/dc`` (dimensionless) and ``dA/dk`` (s).
    target_pair : (complex, complex)
        The eigenvalues to place (rad/s): a conjugate pair or two real roots.
    start : (float, float)
        Initial ``(c, k)`` (1/s, 1/s^2), the multi-body mode's.
    where : str
        Location for error messages.

    Returns
    -------
    (ndarray, dict)
        ``(c, k)`` and ``{"iterations", "residual", "tolerance"}`` (residual and tolerance in
        rad/s, the largest eigenvalue error and the convergence bound).

    Raises
    ------
    ModelError
        The iteration does not converge, or the tracked eigenvalue is defective.
    """
    targets = np.asarray(target_pair, dtype=complex)
    complex_pair = abs(targets[0].imag) > 1e-9 * max(1.0, abs(targets[0]))
    if complex_pair and targets[0].imag < 0:
        targets = targets.conj()
    targets = targets[:1] if complex_pair else targets
    dA = np.stack(sensitivities)

    def solve(ck):
        A = A_of(ck)
        lam, W, V = sla.eig(A, left=True, right=True)
        picked = []
        for t in targets:                      # nearest, and distinct for a real pair
            order = np.argsort(np.abs(lam - t))
            picked.append(next(int(j) for j in order if int(j) not in picked))
        lam_p, W_p, V_p = lam[picked], W[:, picked], V[:, picked]
        wv = np.einsum("ik,ik->k", W_p.conj(), V_p)
        if np.any(np.abs(wv) < 1e-14 * np.linalg.norm(W_p, axis=0) * np.linalg.norm(V_p, axis=0)):
            raise ModelError("the structural eigenvalue is defective (a double root): it cannot be "
                             "matched; use structural='multibody'", where)
        err = lam_p - targets
        kappa = np.linalg.norm(W_p, axis=0) * np.linalg.norm(V_p, axis=0) / np.abs(wv)
        floor = EIGENVALUE_MATCH_FLOOR_FACTOR * np.finfo(float).eps * np.linalg.norm(A) * kappa
        tol = float(np.max(np.maximum(floor, EIGENVALUE_MATCH_RTOL * np.abs(targets))))
        dlam = np.einsum("ik,pij,jk->kp", W_p.conj(), dA, V_p) / wv[:, None]   # [root, parameter]
        if complex_pair:
            r, J = np.array([err[0].real, err[0].imag]), np.array([dlam[0].real, dlam[0].imag])
        else:
            r, J = err.real, dlam.real
        return r, J, float(np.max(np.abs(err))), tol

    ck = np.asarray(start, dtype=float)
    r, J, size, tol = solve(ck)
    for iteration in range(1, EIGENVALUE_MATCH_MAX_ITER + 1):
        if size <= tol:
            return ck, {"iterations": iteration - 1, "residual": size, "tolerance": tol}
        try:
            step = np.linalg.solve(J, -r)
        except np.linalg.LinAlgError:
            break
        for _ in range(30):
            trial = ck + step
            r_t, J_t, size_t, tol_t = solve(trial)
            if size_t < size:
                break
            step = step / 2.0
        else:
            break
        ck, r, J, size, tol = trial, r_t, J_t, size_t, tol_t
    if size <= tol:
        return ck, {"iterations": EIGENVALUE_MATCH_MAX_ITER, "residual": size, "tolerance": tol}
    raise ModelError(f"could not match the structural eigenvalue {targets[0]:.4g} of the multi-body "
                     f"model (Newton stopped {size:.2e} rad/s away, tolerance {tol:.1e}); use "
                     "structural='multibody'", where)


class _MeanAxisFit:
    """The least-squares problem of :func:`to_mean_axis` (Eqns 5.40-5.41).

    Unknowns: the aeroelastic couplings ``a_i = A[x_i, eta]`` of the rows the multi-body mode acts
    on, stored scaled as ``a_i / omega^2`` (the static reduction depends only on that), the
    rigid-body couplings ``b_j = A[eta_dot, x_j]`` of the columns that force the multi-body mode,
    and any freed control derivatives. Residuals: the static-elastic derivatives of the mean-axis
    model minus the multi-body ones, over ``max(|se|, |rigid|)``.
    """

    def __init__(self, mb, rate, disp, rest, AR, BR, se, fixed, free_controls, where):
        self.mb, self.rate, self.disp, self.rest = mb, rate, disp, list(rest)
        self.ir, self.idp = mb.state_index([rate, disp])
        self.AR, self.BR, self.TA, self.TB = AR, BR, se.A, se.B
        self.BE = mb.B[self.ir].copy()
        names = [mb.states[i] for i in rest]
        self.rest_names = names
        nr, m = len(rest), mb.n_inputs
        self.rows = [a for a, i in enumerate(rest) if mb.A[i, self.ir] != 0 or mb.A[i, self.idp] != 0]
        self.cols = [b for b, j in enumerate(rest) if mb.A[self.ir, j] != 0]
        pre = {a: row_prefix(mb, names[a]) or f"d({names[a]})/dt:" for a in range(nr)}
        self.a_names = [f"{pre[a]}{disp}" for a in self.rows]
        self.b_names = [f"{disp}_{names[b]}" for b in self.cols]
        self.control_index = {f"{pre[a]}{u}": (a, j) for a in range(nr) if row_prefix(mb, names[a])
                              for j, u in enumerate(mb.inputs)}
        self.fixed = {str(k): float(v) for k, v in (fixed or {}).items()}
        known = set(self.a_names) | set(self.b_names) | {"zeta", "omega"}
        unknown = [k for k in self.fixed if k not in known]
        if unknown:
            raise SignalError(f"fixed {unknown}: not couplings of this model (can fix: "
                              f"{', '.join(sorted(known))})", where)
        if ("zeta" in self.fixed) != ("omega" in self.fixed):
            raise ModelError("fix both 'zeta' and 'omega' of the structural mode, or neither", where)
        self.free_controls = [str(f) for f in free_controls]
        bad = [f for f in self.free_controls if f not in self.control_index]
        if bad:
            raise SignalError(f"free_controls {bad}: not control derivatives of this model "
                              f"(has: {', '.join(self.control_index)})", where)
        self.names = self.a_names + self.b_names + self.free_controls
        self.free = [nm for nm in self.names if nm not in self.fixed]
        self.has_fixed_aeroelastic = any(nm in self.fixed for nm in self.a_names)
        self.SA = np.maximum(np.abs(self.TA), np.abs(AR))
        self.SB = np.maximum(np.abs(self.TB), np.abs(BR))
        self.mask_A = np.zeros((nr, nr), bool)
        self.mask_A[np.ix_(self.rows, self.cols)] = True
        self.mask_B = np.zeros((nr, m), bool)
        self.mask_B[self.rows] = True
        for f in self.free_controls:
            self.mask_B[self.control_index[f]] = True
        self.mask_A &= self.SA > 0
        self.mask_B &= self.SB > 0

    # parameters <-> matrices
    def values(self, theta, k) -> dict[str, float]:
        vals = dict(self.fixed)
        for nm, x in zip(self.free, theta):
            vals[nm] = float(x * k) if nm in self.a_names else float(x)
        return vals

    def parts(self, theta, k):
        vals = self.values(theta, k)
        nr = len(self.rest)
        a, b = np.zeros(nr), np.zeros(nr)
        for ai, nm in zip(self.rows, self.a_names):
            a[ai] = vals[nm]
        for bj, nm in zip(self.cols, self.b_names):
            b[bj] = vals[nm]
        BR = self.BR.copy()
        for nm in self.free_controls:
            BR[self.control_index[nm]] = vals[nm]
        return a, b, BR

    def reduced(self, theta, k):
        a, b, BR = self.parts(theta, k)
        return self.AR + np.outer(a, b) / k, BR + np.outer(a, self.BE) / k

    def residual(self, theta, k):
        As, Bs = self.reduced(theta, k)
        return np.concatenate([((As - self.TA) / np.where(self.SA > 0, self.SA, 1.0))[self.mask_A],
                               ((Bs - self.TB) / np.where(self.SB > 0, self.SB, 1.0))[self.mask_B]])

    def jacobian(self, theta, k):
        """Exact Jacobian of :meth:`residual` (the problem is bilinear in ``a`` and ``b``)."""
        a, b, _ = self.parts(theta, k)
        nr, m = len(self.rest), self.mb.n_inputs
        SA = np.where(self.SA > 0, self.SA, 1.0)
        SB = np.where(self.SB > 0, self.SB, 1.0)
        J = np.zeros((int(self.mask_A.sum() + self.mask_B.sum()), len(self.free)))
        for col, nm in enumerate(self.free):
            dA, dB = np.zeros((nr, nr)), np.zeros((nr, m))
            if nm in self.a_names:            # theta = a_i / k
                i = self.rows[self.a_names.index(nm)]
                dA[i] = b / SA[i]
                dB[i] = self.BE / SB[i]
            elif nm in self.b_names:
                j = self.cols[self.b_names.index(nm)]
                dA[:, j] = a / k / SA[:, j]
            else:
                i, u = self.control_index[nm]
                dB[i, u] = 1.0 / SB[i, u]
            J[:, col] = np.concatenate([dA[self.mask_A], dB[self.mask_B]])
        return J

    def assemble(self, theta, c, k):
        a, b, BR = self.parts(theta, k)
        n, m = self.mb.n_states, self.mb.n_inputs
        A, B = np.zeros((n, n)), np.zeros((n, m))
        A[np.ix_(self.rest, self.rest)] = self.AR
        B[self.rest] = BR
        A[self.rest, self.idp] = a
        A[self.ir, self.rest] = b
        A[np.ix_([self.ir, self.idp], [self.ir, self.idp])] = structural_block(c, k)
        B[self.ir] = self.BE
        return A, B

    def structural_sensitivities(self, theta):
        """``(dA/dc, dA/dk)`` of :meth:`assemble` at fixed ``theta``: ``A`` is affine in the
        mode's ``c = 2 zeta omega`` and ``k = omega^2`` (free couplings are stored as ``a / k``)."""
        n = self.mb.n_states
        dA_dc, dA_dk = np.zeros((n, n)), np.zeros((n, n))
        dA_dc[self.ir, self.ir] = -1.0
        dA_dk[self.ir, self.idp] = -1.0
        for nm, x in zip(self.free, theta):
            if nm in self.a_names:
                dA_dk[self.rest[self.rows[self.a_names.index(nm)]], self.idp] = x
        return dA_dc, dA_dk

    def named(self, theta, k, free_only=False) -> dict[str, float]:
        vals = self.values(theta, k)
        return {nm: vals[nm] for nm in self.names if not (free_only and nm in self.fixed)}

    def named_residual(self, theta, k) -> dict[str, float]:
        As, Bs = self.reduced(theta, k)
        out = {}
        for ai in range(len(self.rest)):
            pre = row_prefix(self.mb, self.rest_names[ai])
            for bj in range(len(self.rest)):
                if self.mask_A[ai, bj]:
                    err = (As[ai, bj] - self.TA[ai, bj]) / self.SA[ai, bj]
                    out[f"{pre}{self.rest_names[bj]}"] = float(err)
            for u, uname in enumerate(self.mb.inputs):
                if self.mask_B[ai, u]:
                    out[f"{pre}{uname}"] = float((Bs[ai, u] - self.TB[ai, u]) / self.SB[ai, u])
        return out

    # solution
    def _alternating_start(self, k):
        """Alternating linear least squares: a / omega^2 from the control columns (B_E known),
        then b from the state columns, repeated."""
        theta = np.array([self.BR[self.control_index[nm]] if nm in self.free_controls else 0.0
                          for nm in self.free])
        idx = {nm: i for i, nm in enumerate(self.free)}
        for _ in range(100):
            # rows: a_i / k given b (and the controls)
            a, b, BR = self.parts(theta, k)
            for ai, nm in zip(self.rows, self.a_names):
                if nm not in idx:
                    continue
                gA = b[self.mask_A[ai]] / self.SA[ai][self.mask_A[ai]]
                gB = self.BE[self.mask_B[ai]] / self.SB[ai][self.mask_B[ai]]
                rA = (self.AR[ai] - self.TA[ai])[self.mask_A[ai]] / self.SA[ai][self.mask_A[ai]]
                rB = (BR[ai] - self.TB[ai])[self.mask_B[ai]] / self.SB[ai][self.mask_B[ai]]
                g, r = np.concatenate([gA, gB]), np.concatenate([rA, rB])
                theta[idx[nm]] = -(g @ r) / (g @ g) if g @ g > 0 else 0.0
            a, b, BR = self.parts(theta, k)
            for bj, nm in zip(self.cols, self.b_names):
                if nm not in idx:
                    continue
                sel = self.mask_A[:, bj]
                g = a[sel] / k / self.SA[sel, bj]
                r = (self.AR[sel, bj] - self.TA[sel, bj]) / self.SA[sel, bj]
                theta[idx[nm]] = -(g @ r) / (g @ g) if g @ g > 0 else 0.0
        return theta

    def identify(self, k, start=None) -> np.ndarray:
        import scipy.optimize as so

        if not self.free:
            return np.zeros(0)
        first = self._alternating_start(k)
        starts = ([start] if start is not None else []) + [first]
        rng = np.random.default_rng(0)          # deterministic multi-start
        for _ in range(6):
            signs = rng.choice([-1.0, 1.0], len(first))
            starts.append(first * signs * (1 + 0.5 * rng.standard_normal(len(first))))
        n_res = int(self.mask_A.sum() + self.mask_B.sum())
        best = None
        for x0 in starts:
            sol = so.least_squares(lambda th: self.residual(th, k), x0,
                                   jac=lambda th: self.jacobian(th, k),
                                   method="lm" if n_res >= len(x0) else "trf",
                                   xtol=1e-14, ftol=1e-14, gtol=1e-14, max_nfev=2000)
            if best is None or sol.cost < best.cost * (1 - 1e-12):
                best = sol
        return best.x
