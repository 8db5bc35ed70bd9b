"""The hybrid-flexible and decoupled models (Sec. 5.4, 5.5, 5.6) of a flexible model.

Both keep the static-elastic derivatives for the rigid-body states (the quasi-static reduction
of the source, Eqns 5.23-5.24), drop the aeroelastic coupling ``A_RE``, give the structural mode
the source's coupled eigenvalues and measure ``y = y' + Phi eta_dot`` (Eqns 5.9-5.11); the
hybrid-flexible model keeps the rigid-body coupling ``A_ER``, the decoupled one drops it too.
The source is a multi-body or mean-axis model, or a multi-body model converted first with
:func:`~workbench.lti.mean_axis.to_mean_axis` when a rigid-body model is given.
"""
from __future__ import annotations

import math

import numpy as np

from workbench.errors import ModelError
from workbench.lti.linear_model import LinearModel
from workbench.lti.mean_axis import to_mean_axis
from workbench.lti.structural import (DEFAULT_MODE, influence_coefficient, located, mode_eigen,
                                      output_row, structural_mode)
from workbench.lti.structure_conversion import (base_name, measured_outputs, rebuild_outputs,
                                                require_signals, static_elastic_row,
                                                structural_block)

__all__ = ["to_hybrid_flexible", "to_decoupled"]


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
    func = "to_decoupled" if decoupled else "to_hybrid_flexible"
    structure = "decoupled" if decoupled else "hybrid_flexible"
    source = model
    if rigid is not None:
        # Sec. 5.6 / Eqn 5.48: the static-elastic derivatives "of the same aircraft" are the
        # multi-body model's own reduction (exact), the couplings those of the mean-axis model
        if static_elastic is None:
            static_elastic = model.quasi_static(list(structural_mode(model, mode, func)))
        names = list(measured_outputs(model, measured))
        source = to_mean_axis(model, rigid, mode=mode, measured=names, **mean_axis_options)
    elif mean_axis_options:
        raise ModelError(f"options {sorted(mean_axis_options)} apply only with a rigid model "
                         "(the mean-axis route)", located(func, model))
    rate, disp = structural_mode(source, mode, func)
    meas = measured_outputs(source, measured)
    for y in meas:
        output_row(source, y, func)
    ir, idp = source.state_index([rate, disp])
    rest = [i for i in range(source.n_states) if i not in (ir, idp)]
    se = source.quasi_static([rate, disp])
    if static_elastic is not None:
        se = _checked_static_elastic(static_elastic, se, func, model)
    _, _, pair = mode_eigen(source, rate, disp)
    c, k = _pair_polynomial(pair)

    n = source.n_states
    A = np.zeros((n, n))
    B = np.zeros((n, source.n_inputs))
    A[np.ix_(rest, rest)] = se.A
    B[rest] = se.B
    if not decoupled:
        A[ir, rest] = source.A[ir, rest]
    A[np.ix_([ir, idp], [ir, idp])] = structural_block(c, k)
    B[ir] = source.B[ir]
    target = source.replace(A=A, B=B, C=np.zeros((0, n)), D=np.zeros((0, source.n_inputs)), outputs=[])

    phis, rows = {}, {}
    for y, phi in meas.items():
        if phi is None:
            phi = influence_coefficient(source, (rate, disp), y, method=method)
        cy, dy = static_elastic_row(source, se, y, rest)
        cy[ir] += phi
        phis[y] = float(phi)
        rows[y] = (cy, dy)
    result, dropped = rebuild_outputs(source, target, rows)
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
    return result.replace(name=name or f"{base_name(model.name)}_{structure}", metadata=meta)


def _checked_static_elastic(given: LinearModel, reduced: LinearModel, func: str,
                            model: LinearModel) -> LinearModel:
    """``given``'s ``A_R, B_R`` in ``reduced``'s state and input order (outputs from ``reduced``)."""
    require_signals(given, "static_elastic", reduced.states, reduced.inputs, located(func, model))
    ix, iu = given.state_index(reduced.states), given.input_index(reduced.inputs)
    return reduced.replace(A=given.A[np.ix_(ix, ix)], B=given.B[np.ix_(ix, iu)])


def _pair_polynomial(pair) -> tuple[float, float]:
    """``(c, k)`` of ``s^2 + c s + k`` with the roots ``pair`` (rad/s): ``c = 2 zeta omega``
    (1/s) and ``k = omega^2`` (1/s^2) of a mode with those eigenvalues."""
    l1, l2 = pair
    return float(-(l1 + l2).real), float((l1 * l2).real)
