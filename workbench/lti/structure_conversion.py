"""What the conversions between the model structures of Chapter 5 share.

:func:`~workbench.lti.mean_axis.to_mean_axis`, :func:`~workbench.lti.hybrid_flexible.to_hybrid_flexible`
and :func:`~workbench.lti.hybrid_flexible.to_decoupled` each build a new ``A, B`` around one
structural mode and then the outputs of the new model: its measured outputs as
``y = y' + Phi eta_dot`` (``y'`` the static-elastic row, :func:`static_elastic_row`), the source's
state and state-derivative outputs rebuilt (:func:`rebuild_outputs`), the rest dropped. This
module holds those steps, the mode's ``A_E`` block (:func:`structural_block`), the check that a
second model has the right states and inputs (:func:`require_signals`) and the naming of results
(:func:`base_name`).
"""
from __future__ import annotations

from typing import Mapping, Sequence

import numpy as np

from workbench.errors import SignalError
from workbench.lti.linear_model import LinearModel

__all__ = ["require_signals", "base_name", "measured_outputs", "rebuild_outputs", "structural_block",
           "static_elastic_row"]


def require_signals(model: LinearModel, role: str, states: Sequence[str], inputs: Sequence[str],
                    where: str, states_are: str = "the states") -> None:
    """Check that a model given with another one has exactly its states and at least its inputs.

    Parameters
    ----------
    model : LinearModel
        The model given (a rigid-body model, a static-elastic model).
    role : str
        Its role in the messages (``"rigid"``, ``"static_elastic"``).
    states : sequence of str
        The states it must have (in any order, no others).
    inputs : sequence of str
        The inputs it must have (others are allowed).
    where : str
        Location for the messages (:func:`~workbench.lti.structural.located`).
    states_are : str
        What ``states`` are, in the message (``"the multi-body model's rigid-body states"``).

    Raises
    ------
    SignalError
        A state is missing or unexpected, or an input is missing.
    """
    missing = [s for s in states if s not in model.states]
    extra = [s for s in model.states if s not in states]
    if missing or extra:
        raise SignalError(f"{role} model {model.name!r} must have {states_are} {list(states)}"
                          + (f"; missing {missing}" if missing else "")
                          + (f"; unexpected {extra}" if extra else ""), where)
    missing_u = [u for u in inputs if u not in model.inputs]
    if missing_u:
        raise SignalError(f"{role} model {model.name!r} lacks the inputs {missing_u}", where)


def base_name(name: str) -> str:
    """A source model's name without its structure suffix (``hover_latdir_multibody`` ->
    ``hover_latdir``), to name a converted model ``<base>_<structure>``."""
    for suffix in ("_multibody", "_mean_axis", "_multi_body"):
        if name.endswith(suffix):
            return name[: -len(suffix)]
    return name


def measured_outputs(model: LinearModel, measured) -> dict[str, float | None]:
    """The measured outputs a conversion carries over, with any given influence coefficient.

    Parameters
    ----------
    model : LinearModel
        The source model.
    measured : None, str, sequence of str or mapping of str to float
        As the conversions take it: None for ``["p_meas"]`` when the source has it (else
        none), one name, several names, or ``{name: Phi}`` (Phi in output units per unit of
        modal rate).

    Returns
    -------
    dict
        ``{output: Phi or None}`` (None: compute the influence coefficient).
    """
    if measured is None:
        return {"p_meas": None} if "p_meas" in model.outputs else {}
    if isinstance(measured, str):
        return {measured: None}
    if isinstance(measured, Mapping):
        return {str(k): (None if v is None else float(v)) for k, v in measured.items()}
    return {str(k): None for k in measured}


def rebuild_outputs(source: LinearModel, target: LinearModel, measured_rows: dict[str, tuple]
                    ) -> tuple[LinearModel, list[str]]:
    """Outputs of a converted model.

    The source's state outputs (identity), its state-derivative outputs (``p_dot``: rebuilt
    from the new ``A``, ``B``) and the measured outputs given as ``{name: (C row, D row)}``;
    every other source output is dropped (and listed).

    Parameters
    ----------
    source : LinearModel
        The model converted from.
    target : LinearModel
        The converted model (its ``A, B``; its outputs are replaced).
    measured_rows : dict of str to (ndarray, ndarray)
        Rows of ``C`` and ``D`` of the measured outputs over ``target``'s states and inputs.

    Returns
    -------
    (LinearModel, list of str)
        ``target`` with the outputs, and the names of the dropped source outputs.
    """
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


def structural_block(c: float, k: float) -> np.ndarray:
    """The mode's own block ``A_E = [[-c, -k], [1, 0]]`` over ``(eta_dot, eta)`` (Eqn 5.3),
    ``c = 2 zeta omega`` (1/s), ``k = omega^2`` (1/s^2)."""
    return np.array([[-c, -k], [1.0, 0.0]])


def static_elastic_row(model: LinearModel, se: LinearModel, y: str, rest: Sequence[int]
                       ) -> tuple[np.ndarray, np.ndarray]:
    """The static-elastic part ``y'`` of a measured output: its row from the quasi-static model.

    Parameters
    ----------
    model : LinearModel
        The flexible model (its states and inputs index the result).
    se : LinearModel
        Its quasi-static reduction over the states ``rest``.
    y : str
        Output of ``se``, or else a state of ``model`` (its own value).
    rest : sequence of int
        Indices in ``model`` of ``se``'s states (all but the mode's).

    Returns
    -------
    (ndarray, ndarray)
        Rows of ``C`` over ``model``'s states (zero on the mode) and of ``D``.
    """
    cy = np.zeros(model.n_states)
    if y in se.outputs:
        iy = se.output_index(y)[0]
        cy[list(rest)] = se.C[iy]
        return cy, se.D[iy].copy()
    cy[model.states.index(y)] = 1.0
    return cy, np.zeros(model.n_inputs)
