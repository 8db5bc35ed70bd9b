"""Structural modes of a linear model and the derivatives Chapter 5 of the reference
dissertation compares them by.

A flexible linear model couples the rigid-body states ``x_R`` (``v, p, r, phi`` for the LCTR2
lateral/directional models) with one or more structural modes, each a pair of states
``(eta_dot, eta)`` with ``d(eta)/dt = eta_dot``::

    d/dt [x_R]   [A_R   A_RE] [x_R]   [B_R]
         [x_E] = [A_ER  A_E ] [x_E] + [B_E] u          (Eqns 5.1, 5.3, 5.32)

    A_E = [[-2 zeta omega, -omega^2],      x_E = [eta_dot, eta]
           [ 1,             0      ]]

The dissertation names four structures of the same aircraft (Table 5.2); the package converts
between them (:mod:`workbench.lti.mean_axis`, :mod:`workbench.lti.hybrid_flexible`):

* **multi-body** (Sec. 5.2): the rigid-body states place the fuselage; control and wing forces
  reach it only through wing bending, so ``B_R`` is small and the coupling ``A_RE`` (``L_eta``)
  is large. This is what a HeliUM-style comprehensive model produces (and what the workbench's
  own aircraft model, linearised, will produce).
* **mean-axis** (Sec. 5.3, :func:`~workbench.lti.mean_axis.to_mean_axis`): ``A_R, B_R`` are the
  *rigid-body* derivatives; the couplings carry only aerodynamic effects; the sensor sees
  ``y = x_R + Phi_ma eta_dot``.
* **hybrid-flexible** (Sec. 5.4, :func:`~workbench.lti.hybrid_flexible.to_hybrid_flexible`):
  ``A_R, B_R`` are the *static-elastic* derivatives, ``A_RE = 0``, ``A_ER`` kept;
  ``y = x_R + Phi eta_dot``.
* **decoupled** (Sec. 5.5, :func:`~workbench.lti.hybrid_flexible.to_decoupled`): as
  hybrid-flexible with ``A_ER = 0`` too.

This module finds a model's structural modes (:func:`structural_mode`, :func:`mode_eigen`) and
provides the quantities the chapter uses to compare the structures: stability and control derivatives
by name (:func:`stability_derivatives`), flex factors (:func:`flex_factors`, Eqns 5.30-5.31),
influence coefficients (:func:`influence_coefficient`, Eqns 5.14-5.22, 5.48-5.51) and the
high-frequency asymptote of an acceleration response (:func:`high_frequency_asymptote`,
Eqns 5.67-5.68).

Every function works on one mode at a time, named by its states (default ``("eta_dot", "eta")``);
the states of any other mode count with the rigid-body states.

The dissertation's text is an OCR of the printed equations and several are garbled; each
function's docstring states how the equation was read and what checks that reading (a
published number it reproduces).

Naming of derivatives
---------------------
Rows of rigid-body velocities take the force/moment letter (``u -> X``, ``v -> Y``, ``w -> Z``,
``p -> L``, ``q -> M``, ``r -> N``); a derivative is the letter followed by the column's state
name or the input name: ``Lp``, ``Yv``, ``Leta``, ``Leta_dot``, ``Ldlat``, ``Ndped``. The rate
row of a structural mode ``(X_dot, X)`` takes the prefix ``X_``: ``eta_v``, ``eta_p``,
``eta_dlat`` (the ``eta_v``, ``eta_p``, ``eta_delta`` of Eqn 5.32). Kinematic rows (``phi``,
``eta``) and the gravity columns (``phi``, ``theta``, ``psi``) are not derivatives and are left out
of these names. :func:`derivative_table` (what ``design model show`` prints) has every row and
column: the rows above under their letter (a mode's rate row under the mode's displacement name,
``eta``), every other row as ``d(<state>)/dt``, and every state and input as a column.
"""
from __future__ import annotations

from typing import Mapping, Sequence

import numpy as np
import scipy.linalg as sla

from workbench.errors import ModelError, SignalError
from workbench.lti.linear_model import LinearModel

__all__ = [
    "stability_derivatives", "derivative_table", "derivative_row_labels", "with_derivatives", "flex_factors",
    "influence_coefficient", "high_frequency_asymptote", "structural_mode", "mode_eigen", "output_row",
    "row_prefix", "located",
]

#: Force/moment letter of the equation of each rigid-body velocity state.
FORCE_LETTER = {"u": "X", "v": "Y", "w": "Z", "p": "L", "q": "M", "r": "N"}
#: Attitude states: their columns hold gravity terms, not derivatives.
_ATTITUDE = ("phi", "theta", "psi")
#: Default structural mode of the LCTR2 models: the antisymmetric (or symmetric) wing beam mode.
DEFAULT_MODE = ("eta_dot", "eta")


# ---------------------------------------------------------------------------------- helpers
def located(func: str, model: LinearModel) -> str:
    """Location of an error raised by ``func`` about ``model``: ``"<func>: model '<name>'"``."""
    return f"{func}: model {model.name!r}"


def _is_displacement_of(model: LinearModel, disp: int, rate: int) -> bool:
    """True when state ``disp``'s equation reads ``d(disp)/dt = rate`` exactly."""
    row = model.A[disp]
    return bool(disp != rate and row[rate] == 1.0 and np.count_nonzero(row) == 1
                and not np.any(model.B[disp]))


def _mode_pairs(model: LinearModel) -> dict[str, str]:
    """``{rate_state: displacement_state}`` of the structural modes a model's names reveal: state
    pairs ``(X_dot, X)`` with ``d(X)/dt = X_dot``."""
    pairs = {}
    for k, s in enumerate(model.states):
        rate = s + "_dot"
        if rate in model.states and _is_displacement_of(model, k, model.states.index(rate)):
            pairs[rate] = s
    return pairs


def structural_mode(model: LinearModel, mode=DEFAULT_MODE, func: str = "structural_mode"
                    ) -> tuple[str, str]:
    """Check and normalise a structural mode given by its states.

    Parameters
    ----------
    model : LinearModel
    mode : (str, str) or str
        The mode's rate and displacement states, ``("eta_dot", "eta")`` (either order), or the
        displacement state alone (``"eta"``, the rate then being ``"eta_dot"``).

    Returns
    -------
    (rate, displacement) : tuple of str

    Raises
    ------
    SignalError
        A named state does not exist.
    ModelError
        The two states are not a mode: the displacement's row of ``A`` must read
        ``d(eta)/dt = eta_dot`` and the mode must have a restoring stiffness (``omega^2 > 0``).
    """
    where = located(func, model)
    if isinstance(mode, str):
        mode = (mode + "_dot", mode)
    try:
        names = tuple(str(m) for m in mode)
    except TypeError:
        raise ModelError(f"mode must be a pair of state names like ('eta_dot', 'eta'), got {mode!r}",
                         where) from None
    if len(names) != 2 or names[0] == names[1]:
        raise ModelError(f"mode must be two different state names (rate, displacement), got {mode!r}",
                         where)
    missing = [s for s in names if s not in model.states]
    if missing:
        pairs = _mode_pairs(model)
        hint = (f"; structural modes of this model: "
                f"{', '.join(f'({r!r}, {d!r})' for r, d in pairs.items())}") if pairs else \
            "; this model has no structural-mode states (a rigid-body model?)"
        raise SignalError(f"mode state(s) {missing} not in the model (states: "
                          f"{', '.join(model.states)}){hint}", where)
    a, b = names
    ia, ib = model.state_index(names)
    if _is_displacement_of(model, ib, ia):
        rate, disp = a, b
    elif _is_displacement_of(model, ia, ib):
        rate, disp = b, a
    else:
        raise ModelError(f"states {names} are not a structural mode: the row of A of one of them "
                         "must read d(eta)/dt = eta_dot (and its row of B be zero)", where)
    k2 = -model.A[model.states.index(rate), model.states.index(disp)]
    if not k2 > 0:
        raise ModelError(f"mode ({rate!r}, {disp!r}) has no restoring stiffness: "
                         f"A[{rate}, {disp}] = -omega^2 must be negative, got {-k2:g}", where)
    return rate, disp


def row_prefix(model: LinearModel, state: str) -> str | None:
    """Letter naming the derivatives of ``state``'s equation (see the module docstring).

    Parameters
    ----------
    model : LinearModel
    state : str

    Returns
    -------
    str or None
        The force/moment letter of a rigid-body velocity (``"L"`` for ``p``), ``"<X>_"`` for the
        rate row of a structural mode ``(X_dot, X)``, or None for a kinematic row.
    """
    if state in FORCE_LETTER:
        return FORCE_LETTER[state]
    pairs = _mode_pairs(model)
    if state in pairs:
        return pairs[state] + "_"
    return None


def output_row(model: LinearModel, output: str, func: str) -> tuple[np.ndarray, np.ndarray]:
    """``(C row, D row)`` of a named output, or of a state's own value if no output has the name.

    Parameters
    ----------
    model : LinearModel
    output : str
        Output (or state) name.
    func : str
        Name of the calling function, for the error location.

    Returns
    -------
    (ndarray, ndarray)
        Copies of the rows of ``C`` (n_states) and ``D`` (n_inputs), in the output's units per
        state or input unit.

    Raises
    ------
    SignalError
        No output or state has the name.
    """
    if output in model.outputs:
        i = model.outputs.index(output)
        return model.C[i].copy(), model.D[i].copy()
    if output in model.states:
        c = np.zeros(model.n_states)
        c[model.states.index(output)] = 1.0
        return c, np.zeros(model.n_inputs)
    raise SignalError(f"no output or state named {output!r} (outputs: {', '.join(model.outputs)})",
                      located(func, model))


def _participation(A: np.ndarray, idx: Sequence[int]):
    """Eigenvalues, right eigenvectors and each eigenvalue's participation in the states ``idx``."""
    lam, W, V = sla.eig(A, left=True, right=True)
    scale = np.einsum("ik,ik->k", W.conj(), V)
    scale[np.abs(scale) < 1e-300] = 1e-300
    P = np.abs(W.conj() * V / scale)
    share = P[idx].sum(axis=0) / np.maximum(P.sum(axis=0), 1e-300)
    return lam, V, share


def mode_eigen(model: LinearModel, rate: str, disp: str):
    """The eigenvalue of a structural mode: the one that participates most in its states.

    Parameters
    ----------
    model : LinearModel
    rate, disp : str
        The mode's rate and displacement states (as :func:`structural_mode` returns them).

    Returns
    -------
    (complex, ndarray, (complex, complex))
        The eigenvalue with non-negative imaginary part (rad/s), its right eigenvector over all
        states, and the eigen-pair ``(lam1, lam2)`` that belongs to the mode (a complex pair,
        or two real roots), rad/s.

    Raises
    ------
    ModelError
        The mode has one real eigenvalue and no real partner.
    """
    idx = model.state_index([rate, disp])
    lam, V, share = _participation(model.A, idx)
    order = np.argsort(-share)
    k = next(int(j) for j in order if lam[j].imag >= -1e-12 * max(1.0, abs(lam[j])))
    if abs(lam[k].imag) > 1e-9 * max(1.0, abs(lam[k])):
        pair = (lam[k], np.conj(lam[k]))
    else:
        other = next((int(j) for j in order if j != k and abs(lam[j].imag) <= 1e-9 * max(1.0, abs(lam[j]))),
                     None)
        if other is None:
            raise ModelError(f"mode ({rate!r}, {disp!r}) has one real eigenvalue and no real partner",
                             f"model {model.name!r}")
        pair = (lam[k].real + 0j, lam[other].real + 0j)
    return lam[k], V[:, k], pair


# ---------------------------------------------------------------------------------- derivatives
def _derivative_index(model: LinearModel) -> dict[str, tuple[str, int, int]]:
    """``{name: ("A" or "B", row, column)}`` of every named derivative (see the module docstring)."""
    index: dict[str, tuple[str, int, int]] = {}
    for i, s in enumerate(model.states):
        prefix = row_prefix(model, s)
        if prefix is None:
            continue
        for j, x in enumerate(model.states):
            if x not in _ATTITUDE:
                index[prefix + x] = ("A", i, j)
        for j, u in enumerate(model.inputs):
            index.setdefault(prefix + u, ("B", i, j))
    return index


def stability_derivatives(model: LinearModel, controls: bool = True, grouped: bool = False):
    """Stability and control derivatives of a model, by name.

    Parameters
    ----------
    model : LinearModel
    controls : bool
        Include the control derivatives (``"Ldlat"``, ``"eta_dlat"``).
    grouped : bool
        Return ``{row: {column: value}}`` (``d["L"]["p"]``; a mode's rate row keyed by the mode's
        displacement name, ``d["eta"]["v"]``) instead of the flat ``{"Lp": value}``.

    Returns
    -------
    dict
        ``{"Yv": .., "Yp": .., ..., "Leta": .., "eta_v": .., "Ldlat": .., ...}`` in state order:
        for every row with a force letter or a structural-mode rate row (see the module
        docstring), every state column except attitude (gravity) columns, then every input.
        Values are floats; zeros are included (a zero ``Yeta_dot`` of a mean-axis model is
        information). A rigid-body model has no ``eta`` entries.
    """
    flat: dict[str, float] = {}
    nested: dict[str, dict[str, float]] = {}
    for name, (mat, i, j) in _derivative_index(model).items():
        if mat == "B" and not controls:
            continue
        value = float(model.A[i, j] if mat == "A" else model.B[i, j])
        flat[name] = value
        prefix = row_prefix(model, model.states[i])
        column = model.states[j] if mat == "A" else model.inputs[j]
        nested.setdefault(prefix.rstrip("_"), {})[column] = value
    return nested if grouped else flat


def derivative_row_labels(model: LinearModel) -> dict[str, str]:
    """The label of every state's equation in :func:`derivative_table`.

    A rigid-body velocity's row takes its force/moment letter (``u -> X`` ... ``r -> N``), a
    structural mode's rate row the mode's displacement name (``eta_dot -> eta``, as in
    ``stability_derivatives(grouped=True)``), and every other row ``d(<state>)/dt``
    (``phi -> d(phi)/dt``, ``x3 -> d(x3)/dt``); a conventional label already taken by an earlier
    row falls back to the ``d(<state>)/dt`` form, so the labels are unique.

    Parameters
    ----------
    model : LinearModel

    Returns
    -------
    dict
        ``{state: label}`` in state order.
    """
    labels: dict[str, str] = {}
    for s in model.states:
        prefix = row_prefix(model, s)
        label = prefix.rstrip("_") if prefix is not None else f"d({s})/dt"
        labels[s] = f"d({s})/dt" if label in labels.values() else label
    return labels


def derivative_table(model: LinearModel) -> dict[str, dict[str, float]]:
    """Every entry of ``A`` and ``B`` as a table of derivatives: one row per state equation.

    Parameters
    ----------
    model : LinearModel

    Returns
    -------
    dict
        ``{row label: {column: value}}``: rows in state order, labelled by
        :func:`derivative_row_labels` (``"L"``, ``"eta"``, ``"d(phi)/dt"``); columns every state
        then every input, in model order (an input named like a state as ``"<name> (input)"``),
        with the entry of ``A`` or ``B`` (units of the row's state per second per unit of the
        column's signal). ``table["L"]["p"]`` is ``Lp`` of
        :func:`stability_derivatives`; unlike that, the gravity columns and the kinematic rows
        are here too.
    """
    table: dict[str, dict[str, float]] = {}
    for i, label in enumerate(derivative_row_labels(model).values()):
        row = {x: float(model.A[i, j]) for j, x in enumerate(model.states)}
        row.update({u if u not in row else f"{u} (input)": float(model.B[i, j])
                    for j, u in enumerate(model.inputs)})
        table[label] = row
    return table


def with_derivatives(model: LinearModel, values: Mapping[str, float], name: str | None = None
                     ) -> LinearModel:
    """A copy of ``model`` with some stability and control derivatives set, by name.

    Handy for building a model from a table, e.g. the unrounded rigid-body derivatives of
    Table B.2 on the rounded ``hover_latdir_rigid`` (Eqn 5.37). Output rows derived from state
    derivatives (``p_dot``) are *not* rebuilt.

    Parameters
    ----------
    model : LinearModel
    values : mapping of str to float
        ``{"Lp": -1.0242, "Nv": 0.001022, "Ldlat": -0.2288, "eta_eta": -278.5}``.
    name : str, optional

    Raises
    ------
    SignalError
        A name is not a derivative of the model (the message lists the names it has).
    """
    index = _derivative_index(model)
    A, B = model.A.copy(), model.B.copy()
    for key, val in values.items():
        if key not in index:
            raise SignalError(f"no derivative named {key!r} (has: {', '.join(index)})",
                              located("with_derivatives", model))
        mat, i, j = index[key]
        (A if mat == "A" else B)[i, j] = float(val)
    return model.replace(A=A, B=B, name=name or model.name)


def flex_factors(rigid: LinearModel, static_elastic: LinearModel,
                 derivatives: Sequence[str] | None = None) -> dict[str, float]:
    """Flex factors: static-elastic over rigid-body derivatives (Eqns 5.30-5.31).

    Reading of the equations: Eqn 5.31 prints ``ff_Lp = Lp_se / Lp_rb = (Lp - Phi_p eta_p) /
    Lp_rb`` and Eqn 5.30 ``ff_Ldelta = Ldelta_se / Ldelta_rb = (Ldelta - Phi_p eta_delta) /
    Ldelta_rb``; the middle expressions are the simplified roll-only model of Eqns 5.27-5.29.
    For a full model the static-elastic derivative is simply the entry of the quasi-static
    reduction (Eqns 5.23-5.24, :meth:`LinearModel.quasi_static`), so a flex factor is the ratio
    of like-named entries of the two models. Checked against Eqns 5.39 and 5.47 (hover) and
    5.61 and 5.65 (cruise) in ``tests/lti/test_structural.py``.

    Parameters
    ----------
    rigid : LinearModel
        Rigid-body model (no elastic states), e.g. Eqn 5.37 with the unrounded Table B.2 values.
    static_elastic : LinearModel
        The quasi-static reduction of a flexible model, ``flexible.quasi_static(["eta_dot", "eta"])``
        (or a published static-elastic model). Its states must be the rigid model's.
    derivatives : sequence of str, optional
        Names to compute (``["Lp", "Lv", "Yv", "Nr", "Nv", "Ldlat", "Ndped"]``, the set of Eqn
        5.39). Default: every derivative the two models share whose rigid value is non-zero.

    Returns
    -------
    dict of str to float, in the order asked (or the rigid model's order).

    Raises
    ------
    ModelError
        The static-elastic model still has elastic states, or an asked-for rigid derivative is 0.
    SignalError
        An asked-for derivative does not exist in one of the models.
    """
    where = f"flex_factors: models {rigid.name!r}, {static_elastic.name!r}"
    extra = [s for s in static_elastic.states if s not in rigid.states]
    if extra:
        raise ModelError(f"static-elastic model has states {extra} that the rigid model lacks; "
                         f"reduce it first with .quasi_static({extra!r})", where)
    rb, se = stability_derivatives(rigid), stability_derivatives(static_elastic)
    if derivatives is None:
        names = [k for k in rb if k in se and rb[k] != 0.0]
    else:
        names = [str(d) for d in derivatives]
        for d in names:
            for label, table in (("rigid", rb), ("static-elastic", se)):
                if d not in table:
                    raise SignalError(f"no derivative {d!r} in the {label} model (has: "
                                      f"{', '.join(table)})", where)
            if rb[d] == 0.0:
                raise ModelError(f"rigid-body derivative {d} is zero: its flex factor is undefined",
                                 where)
    return {d: se[d] / rb[d] for d in names}


# ---------------------------------------------------------------------------------- influence
def influence_coefficient(model: LinearModel, mode=DEFAULT_MODE, output: str = "p",
                          method: str = "eigenvector", complex_value: bool = False):
    """Influence coefficient ``Phi`` of a structural mode on an output (Eqns 5.14-5.22, 5.48-5.51).

    ``Phi`` is the equivalent sensor displacement that, multiplying the modal rate, restores the
    mode's contribution to a rigid-body-like output: ``y = y' + Phi eta_dot`` (Eqns 5.11, 5.22,
    5.49). Two ways of computing it, as Sec. 5.8 describes:

    ``method="eigenvector"`` (Eqns 5.14-5.16, 5.51)
        The mode shape slope: the output's component of the structural mode's right eigenvector
        divided by its modal-rate component, ``Phi = Re(c_y v / v_eta_dot)``, where ``v`` is the
        eigenvector of the eigenvalue that participates most in the mode's states and ``c_y`` the
        output's row of ``C`` (for ``y = p``, the roll-rate component). Eqn 5.14 prints the
        eigenvector of the 3-state roll model ``[p, eta_dot, eta]`` with its signs lost; the
        consistent reading is ``v = [L_eta, lambda (lambda - L_p), lambda - L_p]`` up to scale, so
        ``p/eta_dot = L_eta / (lambda (lambda - L_p)) -> -L_eta/omega^2`` (Eqn 5.16). For the full
        model the ratio is complex (damping and rate couplings give it a small phase, 0.7 deg in
        hover); its real part, the part in phase with the modal rate, is ``Phi``.
        Hover multi-body, ``y = p``: 0.5914 (Eqn 5.51 prints 0.5918, from the unrounded model;
        the printed ``L_eta = -163`` alone is uncertain by +-0.5, i.e. +-0.002 in ``Phi``).

    ``method="partial_fraction"`` (Eqns 5.17-5.22, 5.9-5.10, 5.50)
        The residue form of Eqns 5.17-5.21 with the dissertation's two simplifications made
        general: at the structural frequency, far above the rigid-body modes, the rigid states
        respond to the mode as integrators (``L_p`` "ignored in the denominator"), ``x_R ~ A_RE
        x_E / s``; with ``s^2 = -omega^2`` the part in phase with ``eta_dot`` is
        ``-A_R,eta / omega^2`` and the quadrature parts (the ``B_0`` terms, ``A_R,eta_dot / s``,
        a direct ``eta`` term in ``C``) are dropped. So::

            Phi = C[y, eta_dot] - C[y, x_R] . A[x_R, eta] / omega^2,   omega^2 = -A[eta_dot, eta]

        For the multi-body ``p`` this is ``-L_eta,mb / omega^2`` (Eqn 5.10); for a mean-axis model
        whose measured output is ``p + Phi_pma eta_dot`` it is ``-L_eta,ma / omega^2 + Phi_pma``
        (Eqn 5.9, 5.50). Hover: ``163 / 16.6^2 = 0.5915`` from the multi-body model and
        ``0.668 / 16.7^2 + 0.5891 = 0.5915`` from the mean-axis model (Eqn 5.50); cruise
        ``161.5 / 16.5^2 = 0.5932`` (Eqn 5.63).

    Parameters
    ----------
    model : LinearModel
        A flexible model (multi-body, mean-axis, ...).
    mode : (str, str) or str
        The structural mode's states, ``("eta_dot", "eta")`` (see :func:`structural_mode`).
    output : str
        Output name (``"p"``, ``"p_meas"``); a state name is accepted when no output has it.
    method : {"eigenvector", "partial_fraction"}
    complex_value : bool
        Eigenvector method only: return the complex ratio instead of its real part.

    Returns
    -------
    float (complex with ``complex_value=True``)

    Raises
    ------
    SignalError
        Unknown output or mode state.
    ModelError
        The mode states are not a mode, or ``method`` is unknown.
    """
    func = "influence_coefficient"
    rate, disp = structural_mode(model, mode, func)
    c, _ = output_row(model, output, func)
    ir, idp = model.state_index([rate, disp])
    if method == "eigenvector":
        _, v, _ = mode_eigen(model, rate, disp)
        ratio = complex(c @ v / v[ir])
        return ratio if complex_value else ratio.real
    if method == "partial_fraction":
        if complex_value:
            raise ModelError("complex_value applies to the eigenvector method only", located(func, model))
        rest = [i for i in range(model.n_states) if i not in (ir, idp)]
        omega2 = -model.A[ir, idp]
        return float(c[ir] - c[rest] @ model.A[rest, idp] / omega2)
    raise ModelError(f"unknown method {method!r} (eigenvector or partial_fraction)", located(func, model))


# ---------------------------------------------------------------------------------- asymptote
def high_frequency_asymptote(model: LinearModel, input: str, output: str = "p_meas") -> float:
    """High-frequency asymptote of the derivative of a response: ``lim s->inf s y/u`` (Eqns 5.67-5.68).

    For a strictly proper response ``y/u = C (sI - A)^-1 B`` (``D = 0``) the roll-acceleration
    response ``s p/delta`` tends to the first Markov parameter ``C B``. Sec. 5.12 shows that for
    the decoupled and hybrid-flexible models this is the *multi-body* control derivative, not
    the static-elastic one: Eqn 5.67 (read with its garbled fractions restored) is
    ``p/delta = (L_delta + L_eta eta_delta/omega^2)/(s - L_p,se) + Phi eta_delta s/(s^2 + omega^2)``
    with ``Phi = -L_eta/omega^2``, so (Eqn 5.68)
    ``s p/delta -> L_delta + L_eta eta_delta/omega^2 - L_eta eta_delta/omega^2 = L_delta``.
    Hover: ``L_dlat,mb = 0.0175``, about -35 dB (the text after Fig. 5.18 reads it off the plot
    as -34 dB), whereas the static-elastic ``L_dlat = -0.228``.

    Parameters
    ----------
    model : LinearModel
    input : str
        Input name (``"dlat"``).
    output : str
        Output name (``"p_meas"``, ``"p"``); a state name is accepted when no output has it.

    Returns
    -------
    float
        ``C[y] B[:, u]``, in output units per input unit per second (rad/s^2 per inch for
        ``p/dlat``).

    Raises
    ------
    SignalError
        Unknown input or output.
    ModelError
        ``D[y, u] != 0``: the response itself does not roll off, so ``s y/u`` grows without bound.
    """
    func = "high_frequency_asymptote"
    c, d = output_row(model, output, func)
    j = model.input_index(input)[0]
    if d[j] != 0.0:
        raise ModelError(f"output {output!r} responds directly to {input!r} (D = {d[j]:g}): s*y/u has "
                         "no finite high-frequency asymptote", located(func, model))
    return float(c @ model.B[:, j])
