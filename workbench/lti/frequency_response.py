"""Fast, robust frequency response of state-space models.

``G(jw) = C (jw I - A)^-1 B + D`` is evaluated on a whole frequency grid at once, by one of two
methods chosen per model and verified:

``"modal"``
    Eigendecomposition ``A = V diag(lambda) V^-1`` once, then
    ``G(jw) = sum_j R_j / (jw - lambda_j) + D`` with the residues ``R_j = (C V)[:, j] (V^-1 B)[j, :]``
    tabulated once for the output/input pairs some mode reaches: one ``(nw, n) x (n, pairs)``
    matrix product per call, O(n pairs) per frequency. Its error grows with the condition number
    of ``V``, so it is used only when ``cond(V)`` is small and a direct solve at check
    frequencies agrees.
``"schur"``
    Complex Schur form ``A = Z T Z^H`` (backward stable for any ``A``, defective or not), then a
    back-substitution of the upper-triangular ``(jw I - T) X = Z^H B`` vectorised across all
    frequencies: O(n^2 m) per frequency, with a Python loop of only ``n`` steps (restricted to
    the outputs and inputs the block reaches).

Under ``"auto"`` the state matrix is first split into its decoupled blocks (connected components
of its sparsity pattern: a controller made of independent filters, separate axes) and each block
takes the modal method when its eigenvectors are well conditioned, else the Schur method; the
whole is then verified against a direct solve at three frequencies (falling back to one Schur
factorisation of the full matrix if that check fails). ``method`` reports ``"modal"``,
``"schur"`` or ``"modal+schur"``.

``"direct"`` (a dense LU solve per frequency, what python-control does without Slycot) is kept
as the reference the other two are verified against.
"""
from __future__ import annotations

import numpy as np
import scipy.linalg as sla

#: Eigenvector condition number up to which the modal method is trusted (its relative error is
#: about ``cond(V) * eps``, so 1e5 keeps it near 1e-11).
MODAL_CONDITION_LIMIT = 1e5
#: Largest Schur block solved by one batched dense solve instead of back-substitution.
SMALL_BLOCK = 24
#: Relative disagreement with a direct solve at the check frequencies that rejects a method.
VERIFY_TOLERANCE = 1e-10
#: Largest residue table (modes x nonzero output/input pairs, complex entries) the modal method
#: keeps; beyond it the response is formed as ``(C V) diag(.) (V^-1 B)`` per frequency.
MAX_RESIDUE_ENTRIES = 1_000_000


def _direct(A, B, C, D, s, derivative: bool = False):
    n = A.shape[0]
    eye = np.eye(n)
    out = np.empty((len(s), C.shape[0], B.shape[1]), dtype=complex)
    d_out = np.empty_like(out) if derivative else None
    for k, sk in enumerate(s):
        X = np.linalg.solve(sk * eye - A, B)
        out[k] = C @ X + D
        if derivative:
            d_out[k] = -1j * (C @ np.linalg.solve(sk * eye - A, X))
    return (out, d_out) if derivative else out


class FrequencyResponder:
    """Precomputed factorisation of one model for repeated frequency-response evaluation.

    Parameters
    ----------
    A, B, C, D : ndarray
        State-space matrices (n x n, n x m, p x n, p x m).
    method : {"auto", "modal", "schur", "direct"}
        ``"auto"`` picks ``"modal"`` when the eigenvector matrix is well conditioned and a direct
        solve at three check frequencies agrees, otherwise ``"schur"``.

    Attributes
    ----------
    method : str
        The method in use after the automatic choice.
    """

    def __init__(self, A, B, C, D, method: str = "auto"):
        self.A, self.B, self.C, self.D = (np.asarray(M, dtype=float) for M in (A, B, C, D))
        n = self.A.shape[0]
        if method not in ("auto", "modal", "schur", "direct"):
            raise ValueError(f"unknown frequency-response method {method!r}")
        self.method = method
        self._schur_parts: list = []
        self._lam = np.zeros(0, dtype=complex)
        self._CV = np.zeros((self.C.shape[0], 0), dtype=complex)
        self._ViB = np.zeros((0, self.B.shape[1]), dtype=complex)
        self._residues = None
        self._block_plans: dict = {}
        if n == 0:
            self.method = "static"
            return
        if method == "direct":
            return
        if method == "schur":
            self._schur_parts = [_schur_part(self.A, self.B, self.C)]
            return
        # Decoupled blocks (a controller made of independent filters, left and right wings) are
        # factorised one by one: a defective block (a critically damped command model, a Pade
        # delay) then costs a small Schur solve while the rest stays modal.
        groups = _components(self.A) if method == "auto" else [np.arange(n)]
        modal_idx, lams, CVs, ViBs = [], [], [], []
        for idx in groups:
            Ak = self.A[np.ix_(idx, idx)]
            part = _modal_part(Ak, self.B[idx], self.C[:, idx], force=(method == "modal"))
            if part is None:
                self._schur_parts.append(_schur_part(Ak, self.B[idx], self.C[:, idx]))
            else:
                modal_idx.append(idx)
                lams.append(part[0])
                CVs.append(part[1])
                ViBs.append(part[2])
        if lams:
            self._lam = np.concatenate(lams)
            self._CV = np.hstack(CVs)
            self._ViB = np.vstack(ViBs)
        self.method = ("modal" if not self._schur_parts else
                       "schur" if not lams else "modal+schur")
        self._residues = self._residue_table()
        if method == "auto" and lams and not self._verified():
            self._lam = self._lam[:0]
            self._CV, self._ViB = self._CV[:, :0], self._ViB[:0]
            self._residues = None
            self._schur_parts = [_schur_part(self.A, self.B, self.C)]
            self.method = "schur"

    def _residue_table(self):
        """``(flat indices, R)`` with ``R[j, k] = (C V)[p, j] (V^-1 B)[j, q]`` for the output/input
        pairs ``(p, q)`` (flat index ``k``) any mode reaches, or None when too large.

        A controller of independent filters reaches few of its output/input pairs (the 50-state
        controller of the full-order LCTR2 design: 78 of 3127), so the modal sum
        ``sum_j R[j] / (jw - lambda_j)`` is one small matrix product per call, with no per-frequency
        ``(p, n) x (n, m)`` product.
        """
        n = len(self._lam)
        p, m = self._CV.shape[0], self._ViB.shape[1]
        if n == 0 or n * p * m > MAX_RESIDUE_ENTRIES:
            return None
        full = (self._CV[:, :, None] * self._ViB[None, :, :]).transpose(1, 0, 2).reshape(n, p * m)
        reached = np.flatnonzero(np.any(full != 0, axis=0))
        return reached, np.ascontiguousarray(full[:, reached])

    def _verified(self) -> bool:
        scale = max(1.0, float(np.max(np.abs(np.linalg.eigvals(self.A)))) if len(self._lam) < self.A.shape[0]
                    else float(np.max(np.abs(self._lam))))
        w = np.array([0.1, 1.0, 10.0]) * scale
        ref = _direct(self.A, self.B, self.C, self.D, 1j * w)
        got = self.evaluate(w)
        err = np.max(np.abs(got - ref)) / max(np.max(np.abs(ref)), 1e-300)
        return bool(err < VERIFY_TOLERANCE)

    def evaluate(self, w, rows=None, cols=None, derivative: bool = False):
        """Frequency response at ``w``, optionally of a sub-block only, optionally with its
        derivative with respect to frequency.

        Parameters
        ----------
        w : array_like
            Frequencies, rad/s.
        rows, cols : array_like of int, optional
            Output and input indices of the sub-block wanted (default all). Only the entries
            in the block are evaluated: the residue-table pairs and Schur channels outside it
            are skipped, so a few rows of a large controller cost a few rows.
        derivative : bool
            Also ``dG/dw = -j C (jw I - A)^-2 B`` (per rad/s), exact: the modal sum with squared
            denominators, a second Schur solve.

        Returns
        -------
        ndarray, complex, shape (len(w), len(rows), len(cols))
            The response; with ``derivative`` the pair ``(response, d response / d w)``.
        """
        w = np.atleast_1d(np.asarray(w, dtype=float))
        s = 1j * w
        full = rows is None and cols is None
        rows = np.arange(self.C.shape[0]) if rows is None else np.asarray(rows, dtype=int)
        cols = np.arange(self.B.shape[1]) if cols is None else np.asarray(cols, dtype=int)
        D = self.D if full else self.D[np.ix_(rows, cols)]
        if self.method == "static":
            out = np.broadcast_to(D.astype(complex), (len(w),) + D.shape).copy()
            return (out, np.zeros_like(out)) if derivative else out
        if self.method == "direct":
            B, C = (self.B, self.C) if full else (self.B[:, cols], self.C[rows])
            return _direct(self.A, B, C, D, s, derivative)
        if full:
            reached_R, parts = self._residues, [(p, p[3], p[4]) for p in self._schur_parts]
        else:
            reached_R, parts = self._block_plan(rows, cols)
        # zero-filled (calloc: untouched pages cost nothing), then the modal entries and the few
        # non-zero feedthroughs written once each: a controller's blocks are mostly zeros
        shape = (len(w),) + D.shape
        d_flat = D.reshape(-1)
        written = None
        if len(self._lam) and reached_R is not None:
            # built entry-major, (entries, nw): writing the reached entries is then a copy of
            # whole contiguous rows, where the frequency-major scatter costs ~100 ns an element
            reached, R = reached_R
            inv_t = 1.0 / (s[None, :] - self._lam[:, None])                  # (n, nw)
            flat_t = np.zeros((d_flat.size, len(w)), dtype=complex)
            flat_t[reached] = R.T @ inv_t + d_flat[reached, None]
            out = flat_t.T.reshape(shape)
            d_out = None
            if derivative:
                # d/dw 1/(jw - lambda) = -j / (jw - lambda)^2
                d_flat_t = np.zeros((d_flat.size, len(w)), dtype=complex)
                d_flat_t[reached] = R.T @ (-1j * inv_t * inv_t)
                d_out = d_flat_t.T.reshape(shape)
            written = reached
        else:
            out = np.zeros(shape, dtype=complex)
            d_out = np.zeros(shape, dtype=complex) if derivative else None
        if len(self._lam) and reached_R is None:
            # (nw, p, n) @ (n, m): one batched matrix product over all frequencies
            inv = 1.0 / (s[:, None] - self._lam[None, :])
            CV, ViB = self._CV[rows], self._ViB[:, cols]
            out += (CV[None, :, :] * inv[:, None, :]) @ ViB
            if derivative:
                d_out += (CV[None, :, :] * (-1j * inv * inv)[:, None, :]) @ ViB
        feedthrough = self._feedthrough_outside(d_flat, written, rows, cols)
        if feedthrough.size:
            out.reshape(len(w), -1)[:, feedthrough] += d_flat[feedthrough]
        for (T, ZhB, CZ, _, _), at_rows, at_cols in parts:
            if at_rows.size and at_cols.size:
                part = _schur_evaluate(T, ZhB, CZ, s, derivative)
                if derivative:
                    out[:, at_rows[:, None], at_cols] += part[0]
                    d_out[:, at_rows[:, None], at_cols] += part[1]
                else:
                    out[:, at_rows[:, None], at_cols] += part
        return (out, d_out) if derivative else out

    def _feedthrough_outside(self, d_flat, written, rows, cols):
        """Flat indices of the non-zero feedthroughs the modal table did not write (cached per
        block)."""
        key = ("feedthrough", rows.tobytes(), cols.tobytes())
        hit = self._block_plans.get(key)
        if hit is None:
            hit = np.flatnonzero(d_flat)
            if written is not None and hit.size:
                hit = hit[~np.isin(hit, written)]
            self._block_plans[key] = hit
        return hit

    def _block_plan(self, rows, cols):
        """What the block ``rows x cols`` needs, cached per block: the residue table restricted
        to it (flat indices of the block) and each Schur part restricted to its channels inside
        the block, with their positions there."""
        key = (rows.tobytes(), cols.tobytes())
        hit = self._block_plans.get(key)
        if hit is None:
            m = self.B.shape[1]
            row_at = np.full(self.C.shape[0], -1)
            row_at[rows] = np.arange(len(rows))
            col_at = np.full(m, -1)
            col_at[cols] = np.arange(len(cols))
            table = None
            if self._residues is not None:
                reached, R = self._residues
                p, q = np.divmod(reached, m)
                keep = (row_at[p] >= 0) & (col_at[q] >= 0)
                table = (row_at[p[keep]] * len(cols) + col_at[q[keep]], np.ascontiguousarray(R[:, keep]))
            parts = []
            for T, ZhB, CZ, part_rows, part_cols in self._schur_parts:
                r_in = np.flatnonzero(row_at[part_rows] >= 0)
                c_in = np.flatnonzero(col_at[part_cols] >= 0)
                restricted = (T, np.ascontiguousarray(ZhB[:, c_in]), np.ascontiguousarray(CZ[r_in]), None, None)
                parts.append((restricted, row_at[part_rows[r_in]], col_at[part_cols[c_in]]))
            hit = (table, parts)
            if len(self._block_plans) > 256:
                self._block_plans.clear()
            self._block_plans[key] = hit
        return hit


def _components(A: np.ndarray) -> list[np.ndarray]:
    """State indices of the decoupled blocks of ``A`` (connected components of its pattern)."""
    from scipy.sparse import csr_matrix
    from scipy.sparse.csgraph import connected_components

    pattern = csr_matrix((A != 0) | (A.T != 0))
    count, labels = connected_components(pattern, directed=False)
    return [np.flatnonzero(labels == k) for k in range(count)]


def _modal_part(A, B, C, force=False):
    """``(lambda, C V, V^-1 B)`` when the eigenvectors are well conditioned, else None."""
    lam, V = np.linalg.eig(A)
    # 1-norm condition number from the explicit inverse: an O(n^3) LU, several times cheaper
    # than the SVD of np.linalg.cond, and the inverse is needed anyway
    try:
        V_inv = np.linalg.inv(V)
    except np.linalg.LinAlgError:
        return None
    cond = np.linalg.norm(V, 1) * np.linalg.norm(V_inv, 1)
    if not force and not cond < MODAL_CONDITION_LIMIT:
        return None
    return lam, C @ V, V_inv @ B


def _schur_part(A, B, C):
    """``(T, Z^H B, C Z, rows, cols)`` of the complex Schur form, restricted to the outputs
    ``rows`` and inputs ``cols`` the block reaches (a filter of a controller drives few of its
    outputs: the rest of the product would add exact zeros)."""
    T, Z = sla.schur(A.astype(complex), output="complex")
    ZhB, CZ = Z.conj().T @ B, C @ Z
    rows = np.flatnonzero(np.any(CZ != 0, axis=1))
    cols = np.flatnonzero(np.any(ZhB != 0, axis=0))
    return T, np.ascontiguousarray(ZhB[:, cols]), np.ascontiguousarray(CZ[rows]), rows, cols


def _schur_evaluate(T, ZhB, CZ, s, derivative: bool = False):
    """Back-substitution of ``(s I - T) X = Z^H B`` for all ``s`` at once, then ``C Z X``; with
    ``derivative`` also ``d/dw = -j C Z (s I - T)^-1 X`` (a second solve)."""
    n, m = T.shape[0], ZhB.shape[1]
    if n <= SMALL_BLOCK:
        # small blocks (a command model, a Pade delay): one batched LAPACK solve beats a Python
        # loop over the states, most of all for the one- or two-frequency refinement calls
        M = s[:, None, None] * np.eye(n)[None] - T[None]
        X = np.linalg.solve(M, np.broadcast_to(ZhB, (len(s), n, m)))
        if not derivative:
            return CZ @ X
        return CZ @ X, -1j * (CZ @ np.linalg.solve(M, X))
    X = _back_substitute(T, ZhB[None], s)
    if not derivative:
        return CZ @ X
    return CZ @ X, -1j * (CZ @ _back_substitute(T, X, s))


def _back_substitute(T, rhs, s):
    """``(s I - T)^-1 rhs`` for upper-triangular ``T``, all ``s`` at once (``rhs`` of shape
    (len(s) or 1, n, m))."""
    n, m = T.shape[0], rhs.shape[2]
    X = np.empty((len(s), n, m), dtype=complex)
    diag = np.diag(T)
    for i in range(n - 1, -1, -1):
        r = np.broadcast_to(rhs[:, i], (len(s), m))
        if i < n - 1:
            r = r + T[i, i + 1:] @ X[:, i + 1:, :]
        X[:, i, :] = r / (s - diag[i])[:, None]
    return X


def frequency_response(A, B, C, D, w, method: str = "auto") -> np.ndarray:
    """Frequency response ``C (jw I - A)^-1 B + D`` on a grid.

    Parameters
    ----------
    A, B, C, D : array_like
        State-space matrices.
    w : array_like
        Frequencies, rad/s.
    method : {"auto", "modal", "schur", "direct"}
        See the module docstring.

    Returns
    -------
    ndarray, complex, shape (len(w), p, m)
    """
    return FrequencyResponder(A, B, C, D, method).evaluate(w)
