"""Minimal realisation of a linear model: the same transfer function, only the states both
controllable and observable (a Kalman decomposition by orthogonal staircases on the balanced
model).

python-control's own ``minreal`` needs slycot (SLICOT's TB01PD), which is not a dependency of
the workbench; this is the same kind of decomposition with a rank tolerance of its own
(:data:`MINIMAL_RANK_TOLERANCE`). ``design loops --minimal`` uses it.
"""
from __future__ import annotations

import numpy as np
import scipy.linalg as sla

from workbench.lti.linear_model import LinearModel

#: Rank tolerance of the controllability and observability staircases of
#: :func:`minimal_realisation`, as a multiple of ``n * eps * max(||A||_F, ||B||_F)`` (``n``
#: states, ``eps`` the double-precision machine epsilon, the matrices balanced and the inputs /
#: outputs scaled to unit norm first): a singular value below it is the rounding of an exact
#: zero. That rounding is a few ``n * eps`` (at most 3.7 on 200 random rotations of a 4-state
#: system with one unreachable and one unseen mode), so 100 leaves a factor of about 30; SLICOT's
#: default (``n**2 * eps``, TB01PD, which python-control's ``minreal`` calls with slycot) equals
#: it at n = 100 and is too tight for small models (4 states: 16, within the rounding). On the
#: committed designs' broken and disturbance loops (the states of other paths, which the
#: architecture's LFT leaves exactly unreachable or unseen) every singular value kept is above
#: 1e3 times the tolerance and every one dropped below 1e-4 times it, so their state counts do
#: not hinge on the choice; the command paths' gap is narrower, and their minimal responses
#: equal the full ones to 1e-12 of the peak.
MINIMAL_RANK_TOLERANCE = 100.0


def _reachable_basis(A: np.ndarray, B: np.ndarray) -> np.ndarray:
    """Orthonormal basis (n x r) of the subspace reachable from ``B`` through ``A`` (the
    controllability staircase: one block Krylov step at a time, each new direction
    orthogonalised twice against the basis so far and its rank decided by SVD)."""
    n = A.shape[0]
    tol = MINIMAL_RANK_TOLERANCE * n * np.finfo(float).eps * max(np.linalg.norm(A), np.linalg.norm(B))
    basis = np.zeros((n, 0))
    block = B
    while basis.shape[1] < n:
        for _ in range(2):
            block = block - basis @ (basis.T @ block)
        U, sv, _ = np.linalg.svd(block, full_matrices=False)
        rank = int(np.sum(sv > tol))
        if rank == 0:
            break
        rank = min(rank, n - basis.shape[1])
        basis = np.hstack([basis, U[:, :rank]])
        block = A @ U[:, :rank]
    return basis


def minimal_realisation(model: LinearModel) -> LinearModel:
    """A minimal realisation of a model: the same transfer function, only the states both
    controllable and observable.

    The states are first balanced (``scipy.linalg.matrix_balance``, exact powers of two) and the
    rank decisions made on unit-norm inputs and outputs, so they do not depend on the units of
    states, inputs or outputs; then the controllable part is kept (an orthonormal basis of the
    reachable subspace, :func:`_reachable_basis`), and of it the observable part (the same on the
    dual). Both subspaces are invariant, so the orthogonal projections keep the transfer function
    to rounding. Tolerance: :data:`MINIMAL_RANK_TOLERANCE`.

    Parameters
    ----------
    model : LinearModel

    Returns
    -------
    LinearModel
        The model itself when it is minimal already (its states keep their names); otherwise
        states ``minimal_1 ..`` (no units), the same inputs, outputs, ``D`` and name, and
        metadata with ``realisation: "minimal"`` and ``full_states`` added.
    """
    n = model.n_states
    if n == 0:
        return model
    _, (scale, _) = sla.matrix_balance(model.A, permute=False, separate=True)
    A = model.A * scale[None, :] / scale[:, None]
    B, C = model.B / scale[:, None], model.C * scale[None, :]
    column_norms, row_norms = np.linalg.norm(B, axis=0), np.linalg.norm(C, axis=1)
    B_unit = B / np.where(column_norms > 0, column_norms, 1.0)
    C_unit = C / np.where(row_norms > 0, row_norms, 1.0)[:, None]
    reach = _reachable_basis(A, B_unit)
    A1, B1, C1 = reach.T @ A @ reach, reach.T @ B, C @ reach
    seen = _reachable_basis(A1.T, (C_unit @ reach).T)
    if seen.shape[1] == n:
        return model
    A2, B2, C2 = seen.T @ A1 @ seen, seen.T @ B1, C1 @ seen
    signals = set(model.inputs) | set(model.outputs)
    return LinearModel(A2, B2, C2, model.D, states=[f"minimal_{k + 1}" for k in range(A2.shape[0])],
                       inputs=model.inputs, outputs=model.outputs,
                       units={k: v for k, v in model.units.items() if k in signals}, name=model.name,
                       metadata={**model.metadata, "realisation": "minimal", "full_states": n})


__all__ = ["MINIMAL_RANK_TOLERANCE", "minimal_realisation"]
