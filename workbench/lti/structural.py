"""Structural-coupling tools of Chapter 5 of the reference dissertation.

A flexible linear model couples the rigid-body states ``x_R`` (``v, p, r, phi`` for the LCTR2
lateral/directional models) with one or more structural modes, each a pair of states
``(eta_dot, eta)`` with ``d(eta)/dt = eta_dot``::

    d/dt [x_R]   [A_R   A_RE] [x_R]   [B_R]
         [x_E] = [A_ER  A_E ] [x_E] + [B_E] u          (Eqns 5.1, 5.3, 5.32)

    A_E = [[-2 zeta omega, -omega^2],      x_E = [eta_dot, eta]
           [ 1,             0      ]]

The dissertation names four structures of the same aircraft (Table 5.2) and this module converts
between them:

* **multi-body** (Sec. 5.2): the rigid-body states place the fuselage; control and wing forces
  reach it only through wing bending, so ``B_R`` is small and the coupling ``A_RE`` (``L_eta``)
  is large. This is what a HeliUM-style comprehensive model produces (and what the workbench's
  own aircraft model, linearised, will produce).
* **mean-axis** (Sec. 5.3, :func:`to_mean_axis`): ``A_R, B_R`` are the *rigid-body* derivatives;
  the couplings carry only aerodynamic effects; the sensor sees ``y = x_R + Phi_ma eta_dot``.
* **hybrid-flexible** (Sec. 5.4, :func:`to_hybrid_flexible`): ``A_R, B_R`` are the
  *static-elastic* derivatives, ``A_RE = 0``, ``A_ER`` kept; ``y = x_R + Phi eta_dot``.
* **decoupled** (Sec. 5.5, :func:`to_decoupled`): as hybrid-flexible with ``A_ER = 0`` too.

and provides the quantities the chapter uses to compare them: stability and control derivatives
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

import math
from typing import Mapping, Sequence

import numpy as np
import scipy.linalg as sla

from workbench.errors import ModelError, SignalError
from workbench.lti.linear_model import LinearModel

__all__ = [
    "stability_derivatives", "derivative_table", "derivative_row_labels", "with_derivatives", "flex_factors",
    "influence_coefficient", "to_mean_axis",
    "to_hybrid_flexible", "to_decoupled", "high_frequency_asymptote", "structural_mode",
]

#: Force/moment letter of the equation of each rigid-body velocity state.
FORCE_LETTER = {"u": "X", "v": "Y", "w": "Z", "p": "L", "q": "M", "r": "N"}
#: Attitude states: their columns hold gravity terms, not derivatives.
_ATTITUDE = ("phi", "theta", "psi")
#: Default structural mode of the LCTR2 models: the antisymmetric (or symmetric) wing beam mode.
DEFAULT_MODE = ("eta_dot", "eta")


# ---------------------------------------------------------------------------------- helpers
def _where(func: str, model: LinearModel) -> str:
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
    where = _where(func, model)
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


def _row_prefix(model: LinearModel, state: str) -> str | None:
    """Letter naming the derivatives of ``state``'s equation, or None for a kinematic row."""
    if state in FORCE_LETTER:
        return FORCE_LETTER[state]
    pairs = _mode_pairs(model)
    if state in pairs:
        return pairs[state] + "_"
    return None


def _output_row(model: LinearModel, output: str, func: str) -> tuple[np.ndarray, np.ndarray]:
    """``(C row, D row)`` of a named output, or of a state's own value if no output has the name."""
    if output in model.outputs:
        i = model.outputs.index(output)
        return model.C[i].copy(), model.D[i].copy()
    if output in model.states:
        c = np.zeros(model.n_states)
        c[model.states.index(output)] = 1.0
        return c, np.zeros(model.n_inputs)
    raise SignalError(f"no output or state named {output!r} (outputs: {', '.join(model.outputs)})",
                      _where(func, model))


def _participation(A: np.ndarray, idx: Sequence[int]):
    """Eigenvalues, right eigenvectors and each eigenvalue's participation in the states ``idx``."""
    lam, W, V = sla.eig(A, left=True, right=True)
    scale = np.einsum("ik,ik->k", W.conj(), V)
    scale[np.abs(scale) < 1e-300] = 1e-300
    P = np.abs(W.conj() * V / scale)
    share = P[idx].sum(axis=0) / np.maximum(P.sum(axis=0), 1e-300)
    return lam, V, share


def _mode_eigen(model: LinearModel, rate: str, disp: str):
    """The eigenvalue (non-negative imaginary part) and right eigenvector of the mode, and the
    eigen-pair ``(lam1, lam2)`` that belongs to it (a complex pair, or two real roots)."""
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
        prefix = _row_prefix(model, s)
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
        prefix = _row_prefix(model, model.states[i])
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
        prefix = _row_prefix(model, s)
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
                              _where("with_derivatives", model))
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
    c, _ = _output_row(model, output, func)
    ir, idp = model.state_index([rate, disp])
    if method == "eigenvector":
        _, v, _ = _mode_eigen(model, rate, disp)
        ratio = complex(c @ v / v[ir])
        return ratio if complex_value else ratio.real
    if method == "partial_fraction":
        if complex_value:
            raise ModelError("complex_value applies to the eigenvector method only", _where(func, model))
        rest = [i for i in range(model.n_states) if i not in (ir, idp)]
        omega2 = -model.A[ir, idp]
        return float(c[ir] - c[rest] @ model.A[rest, idp] / omega2)
    raise ModelError(f"unknown method {method!r} (eigenvector or partial_fraction)", _where(func, model))


# ---------------------------------------------------------------------------------- conversions
def _base_name(name: str) -> str:
    for suffix in ("_multibody", "_mean_axis", "_multi_body"):
        if name.endswith(suffix):
            return name[: -len(suffix)]
    return name


def _measured_default(model: LinearModel, measured):
    if measured is None:
        return {"p_meas": None} if "p_meas" in model.outputs else {}
    if isinstance(measured, str):
        return {measured: None}
    if isinstance(measured, Mapping):
        return {str(k): (None if v is None else float(v)) for k, v in measured.items()}
    return {str(k): None for k in measured}


def _rebuild_outputs(source: LinearModel, target: LinearModel, measured_rows: dict[str, tuple]
                     ) -> tuple[LinearModel, list[str]]:
    """Outputs of a converted model: the source's state outputs (identity), its state-derivative
    outputs (``p_dot``: rebuilt from the new ``A``, ``B``) and the measured outputs given as
    ``{name: (C row, D row)}``; every other source output is dropped (and listed)."""
    names, C_rows, D_rows, dropped = [], [], [], []
    for i, y in enumerate(source.outputs):
        if y in measured_rows:
            c, d = measured_rows[y]
        elif (y in target.states and not np.any(source.D[i])
              and np.array_equal(source.C[i], np.eye(source.n_states)[source.states.index(y)])):
            c = np.eye(target.n_states)[target.states.index(y)]
            d = np.zeros(target.n_inputs)
        elif y.endswith("_dot") and y[:-4] in target.states and y[:-4] in source.states:
            k_src = source.states.index(y[:-4])
            if not (np.allclose(source.C[i], source.A[k_src])
                    and np.allclose(source.D[i], source.B[k_src])):
                dropped.append(y)
                continue
            k = target.states.index(y[:-4])
            c, d = target.A[k], target.B[k]
        else:
            dropped.append(y)
            continue
        names.append(y)
        C_rows.append(np.asarray(c, dtype=float))
        D_rows.append(np.asarray(d, dtype=float))
    missing = [y for y in measured_rows if y not in source.outputs]
    for y in missing:
        c, d = measured_rows[y]
        names.append(y)
        C_rows.append(np.asarray(c, dtype=float))
        D_rows.append(np.asarray(d, dtype=float))
    C = np.array(C_rows) if C_rows else np.zeros((0, target.n_states))
    D = np.array(D_rows) if D_rows else np.zeros((0, target.n_inputs))
    units = {k: v for k, v in source.units.items()}
    return target.replace(C=C, D=D, outputs=names, units=units), dropped


def _pair_polynomial(pair) -> tuple[float, float]:
    """``(c, k)`` of ``s^2 + c s + k`` with the roots ``pair``."""
    l1, l2 = pair
    return float(-(l1 + l2).real), float((l1 * l2).real)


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


def _structural_block(c: float, k: float):
    return np.array([[-c, -k], [1.0, 0.0]])


def to_hybrid_flexible(multibody: LinearModel, rigid: LinearModel | None = None, *,
                       mode=DEFAULT_MODE, measured=None, method: str = "partial_fraction",
                       static_elastic: LinearModel | None = None, name: str | None = None,
                       **mean_axis_options) -> LinearModel:
    """Hybrid-flexible model (Sec. 5.4, Sec. 5.6 steps 1-5, Eqns 5.9-5.11, 5.48-5.50).

    Built from a multi-body (or mean-axis) model as the dissertation's steps say:

    1. ``A_R, B_R`` <- the static-elastic derivatives: the quasi-static reduction of ``multibody``
       (Eqns 5.23-5.24), not the rigid-body ones (Table 5.2).
    2. The aeroelastic coupling ``A_RE`` is dropped (zero), so a quasi-static reduction of the
       result returns the same static-elastic model.
    3. The rigid-body coupling ``A_ER`` (``eta_v, eta_p, eta_r``) and the structural control
       derivatives ``B_E`` are kept from the source: from ``multibody`` itself, or, when ``rigid`` is
       given, from the mean-axis model identified first (:func:`to_mean_axis`; Sec. 5.10.4: "the
       rigid-body coupling terms from the mean-axis identification are retained").
    4. The mode's frequency and damping are preserved: with ``A_RE = 0`` the mode's eigenvalues
       are those of ``A_E`` alone, so ``A_E`` is set from the source model's coupled structural
       eigenvalue pair (``s^2 + 2 zeta omega s + omega^2`` with the source's roots).
    5. Each measured output becomes ``y = y' + Phi_y eta_dot`` (Eqns 5.11, 5.49): ``y'`` its
       static-elastic (quasi-statically reduced) row and ``Phi_y`` the influence coefficient of
       the source model (:func:`influence_coefficient`; ``partial_fraction`` by default, the
       Eqn 5.9/5.10/5.50 value, 0.5915 for the hover roll rate; or ``eigenvector``, 0.5918).

    Parameters
    ----------
    multibody : LinearModel
        Source model with the mode's states: a multi-body model, or a mean-axis model (with
        ``p_meas = p + Phi_pma eta_dot``) -- "starting with either" (Sec. 5.6).
    rigid : LinearModel, optional
        Rigid-body model; if given, ``multibody`` is first converted with :func:`to_mean_axis`
        (extra keyword arguments go to it) and the hybrid-flexible model takes that model's
        ``A_ER`` and ``Phi`` (Eqn 5.9; the same ``Phi`` as Eqn 5.10 from ``multibody``), with
        ``A_R, B_R`` still ``multibody``'s own static-elastic reduction (as Eqn 5.48 uses Eqn 5.38).
    mode : (str, str) or str
        The structural mode's states.
    measured : str, sequence of str or mapping, optional
        Sensor outputs of the source to carry over with their influence coefficient (default
        ``["p_meas"]`` when the source has it). A mapping ``{"p_meas": 0.5918}`` sets ``Phi``.
    method : {"partial_fraction", "eigenvector"}
        How ``Phi`` is computed when not given.
    static_elastic : LinearModel, optional
        The static-elastic model "of the same aircraft" whose ``A_R, B_R`` to use (step 1)
        instead of the source's own reduction; e.g. the multi-body reduction (Eqn 5.38) with a
        mean-axis source, which is how Eqn 5.48 is assembled. Output rows still come from the
        source's reduction.
    name : str, optional
        Name of the result (default ``<base>_hybrid_flexible``, e.g. ``hover_latdir_hybrid_flexible``).

    Returns
    -------
    LinearModel
        States as the source; outputs: the source's state outputs, its state-derivative outputs
        (``p_dot``, ``r_dot``, rebuilt) and the measured outputs; others (wing-tip acceleration,
        strain: their multi-body meaning does not carry over) are dropped and listed in
        ``metadata["dropped_outputs"]``. ``metadata["influence_coefficients"]`` holds ``Phi``.

    Raises
    ------
    SignalError, ModelError
        Unknown mode states or measured outputs; a mode that is not a mode.
    """
    return _output_form(multibody, rigid, mode, measured, method, static_elastic, name, False,
                        mean_axis_options)


def to_decoupled(multibody: LinearModel, rigid: LinearModel | None = None, *, mode=DEFAULT_MODE,
                 measured=None, method: str = "partial_fraction",
                 static_elastic: LinearModel | None = None, name: str | None = None,
                 **mean_axis_options) -> LinearModel:
    """Decoupled model (Sec. 5.5, Sec. 5.6 "Decoupled Model" steps 1-4).

    The hybrid-flexible model (:func:`to_hybrid_flexible`, same arguments) with the rigid-body
    coupling ``A_ER`` dropped as well: static-elastic ``A_R, B_R``, ``A_RE = A_ER = 0``, the
    structural mode's eigenvalues those of the source's coupled mode (step 3), ``B_E`` kept,
    and the same output equation ``y = y' + Phi eta_dot`` (Eqn 5.11, step 4). The structural
    response then reaches the outputs only through ``Phi``.
    """
    return _output_form(multibody, rigid, mode, measured, method, static_elastic, name, True,
                        mean_axis_options)


def _output_form(model, rigid, mode, measured, method, static_elastic, name, decoupled,
                 mean_axis_options):
    """The hybrid-flexible (``decoupled=False``) or decoupled model; see those functions."""
    func = "todecoupled" if decoupled else "to_hybrid_flexible"
    structure = "decoupled" if decoupled else "hybrid_flexible"
    source = model
    if rigid is not None:
        # Sec. 5.6 / Eqn 5.48: the static-elastic derivatives "of the same aircraft" are the
        # multi-body model's own reduction (exact), the couplings those of the mean-axis model
        if static_elastic is None:
            static_elastic = model.quasi_static(list(structural_mode(model, mode, func)))
        names = list(_measured_default(model, measured))
        source = to_mean_axis(model, rigid, mode=mode, measured=names, **mean_axis_options)
    elif mean_axis_options:
        raise ModelError(f"options {sorted(mean_axis_options)} apply only with a rigid model "
                         "(the mean-axis route)", _where(func, model))
    rate, disp = structural_mode(source, mode, func)
    meas = _measured_default(source, measured)
    for y in meas:
        _output_row(source, y, func)
    ir, idp = source.state_index([rate, disp])
    rest = [i for i in range(source.n_states) if i not in (ir, idp)]
    se = source.quasi_static([rate, disp])
    if static_elastic is not None:
        se = _checked_static_elastic(static_elastic, se, func, model)
    _, _, pair = _mode_eigen(source, rate, disp)
    c, k = _pair_polynomial(pair)

    n = source.n_states
    A = np.zeros((n, n))
    B = np.zeros((n, source.n_inputs))
    A[np.ix_(rest, rest)] = se.A
    B[rest] = se.B
    if not decoupled:
        A[ir, rest] = source.A[ir, rest]
    A[np.ix_([ir, idp], [ir, idp])] = _structural_block(c, k)
    B[ir] = source.B[ir]
    target = source.replace(A=A, B=B, C=np.zeros((0, n)), D=np.zeros((0, source.n_inputs)), outputs=[])

    phis, rows = {}, {}
    for y, phi in meas.items():
        if phi is None:
            phi = influence_coefficient(source, (rate, disp), y, method=method)
        cy, dy = _static_elastic_row(source, se, y, rest)
        cy[ir] += phi
        phis[y] = float(phi)
        rows[y] = (cy, dy)
    result, dropped = _rebuild_outputs(source, target, rows)
    zeta = c / (2.0 * math.sqrt(k)) if k > 0 else float("nan")
    meta = {
        "model_structure": structure,
        "derived_from": model.name,
        "source": f"{func} of {model.name!r} (dissertation Sec. {'5.5' if decoupled else '5.4'}, "
                  f"Sec. 5.6; Eqns 5.9-5.11)",
        "elastic_states": [rate, disp],
        "influence_coefficients": phis,
        "influence_method": method,
        "structural_mode": {"zeta": zeta, "omega": math.sqrt(k) if k > 0 else float("nan")},
        "dropped_outputs": dropped,
    }
    if source is not model:
        meta["via_mean_axis"] = dict(source.metadata)
    if "theta0" in model.metadata:
        meta["theta0"] = model.metadata["theta0"]
    return result.replace(name=name or f"{_base_name(model.name)}_{structure}", metadata=meta)


def _checked_static_elastic(given: LinearModel, reduced: LinearModel, func: str,
                            model: LinearModel) -> LinearModel:
    """``given``'s ``A_R, B_R`` in ``reduced``'s state and input order (outputs from ``reduced``)."""
    where = _where(func, model)
    missing = [s for s in reduced.states if s not in given.states]
    extra = [s for s in given.states if s not in reduced.states]
    if missing or extra:
        raise SignalError(f"static_elastic model {given.name!r} must have the states "
                          f"{list(reduced.states)}" + (f"; missing {missing}" if missing else "")
                          + (f"; unexpected {extra}" if extra else ""), where)
    missing_u = [u for u in reduced.inputs if u not in given.inputs]
    if missing_u:
        raise SignalError(f"static_elastic model {given.name!r} lacks the inputs {missing_u}", where)
    ix, iu = given.state_index(reduced.states), given.input_index(reduced.inputs)
    return reduced.replace(A=given.A[np.ix_(ix, ix)], B=given.B[np.ix_(ix, iu)])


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
    where = _where(func, multibody)
    rate, disp = structural_mode(multibody, mode, func)
    ir, idp = multibody.state_index([rate, disp])
    rest = [i for i in range(multibody.n_states) if i not in (ir, idp)]
    rest_names = [multibody.states[i] for i in rest]
    missing = [s for s in rest_names if s not in rigid.states]
    extra = [s for s in rigid.states if s not in rest_names]
    if missing or extra:
        raise SignalError(f"rigid model {rigid.name!r} must have the multi-body model's rigid-body "
                          f"states {rest_names}" + (f"; missing {missing}" if missing else "")
                          + (f"; unexpected {extra}" if extra else ""), where)
    missing_u = [u for u in multibody.inputs if u not in rigid.inputs]
    if missing_u:
        raise SignalError(f"rigid model {rigid.name!r} lacks the inputs {missing_u}", where)
    if structural not in ("eigenvalue", "multibody"):
        raise ModelError(f"unknown structural option {structural!r} (eigenvalue or multibody)", where)
    irig = rigid.state_index(rest_names)
    AR = rigid.A[np.ix_(irig, irig)].copy()
    BR = rigid.B[np.ix_(irig, rigid.input_index(multibody.inputs))].copy()
    se = multibody.quasi_static([rate, disp])
    problem = _MeanAxisFit(multibody, rate, disp, rest, AR, BR, se, fixed, free_controls, where)

    # structural mode and couplings, iterated to a consistent pair (a enters as a / omega^2)
    _, _, target_pair = _mode_eigen(multibody, rate, disp)
    target = np.array(_pair_polynomial(target_pair))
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
    meas = _measured_default(multibody, measured)
    a_vec = A[rest, idp]
    phis, out_rows = {}, {}
    for y, phi in meas.items():
        _output_row(multibody, y, func)
        if phi is None:
            phi = influence_coefficient(multibody, (rate, disp), y, method="partial_fraction")
        cy, dy = _static_elastic_row(multibody, se, y, rest)
        phi_ma = float(phi + cy[rest] @ a_vec / k)
        cy[ir] += phi_ma
        phis[y] = phi_ma
        out_rows[y] = (cy, dy)
    result, dropped = _rebuild_outputs(multibody, mean_axis, out_rows)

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
    return result.replace(name=name or f"{_base_name(multibody.name)}_mean_axis_identified", metadata=meta)


def _static_elastic_row(model: LinearModel, se: LinearModel, y: str, rest: Sequence[int]):
    """Output ``y``'s row over the full state (zero on the mode) from the quasi-static model."""
    cy = np.zeros(model.n_states)
    if y in se.outputs:
        iy = se.output_index(y)[0]
        cy[list(rest)] = se.C[iy]
        return cy, se.D[iy].copy()
    cy[model.states.index(y)] = 1.0
    return cy, np.zeros(model.n_inputs)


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
        pre = {a: _row_prefix(mb, names[a]) or f"d({names[a]})/dt:" for a in range(nr)}
        self.a_names = [f"{pre[a]}{disp}" for a in self.rows]
        self.b_names = [f"{disp}_{names[b]}" for b in self.cols]
        self.control_index = {f"{pre[a]}{u}": (a, j) for a in range(nr) if _row_prefix(mb, names[a])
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
        A[np.ix_([self.ir, self.idp], [self.ir, self.idp])] = _structural_block(c, k)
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
            pre = _row_prefix(self.mb, self.rest_names[ai])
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
    c, d = _output_row(model, output, func)
    j = model.input_index(input)[0]
    if d[j] != 0.0:
        raise ModelError(f"output {output!r} responds directly to {input!r} (D = {d[j]:g}): s*y/u has "
                         "no finite high-frequency asymptote", _where(func, model))
    return float(c @ model.B[:, j])
