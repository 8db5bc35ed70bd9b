"""Closed-loop eigenvalue specs: EigLcG1 (all eigenvalues in the left half plane) and EigDpG1
(damping of the modes in a frequency band).

EigLcG1 ([D] Table 6.1, hard): value = the largest real part of the closed-loop eigenvalues
(1/s). Level 1/2 boundary ``level12 = -0.001`` 1/s (assumed: a thin Level 2 band just left of
the axis), Level 2/3 boundary 0: an eigenvalue in the right half plane is Level 3 exactly, with
a graded value (how far right), never an exception.

EigDpG1 ([D] Table 6.1: bands up to 5 rad/s and 5–10 rad/s soft, 10–18 rad/s check only): value =
the smallest damping ratio ``-Re/|lambda|`` of the eigenvalues whose natural frequency is in the
band (1 if none). Boundaries not stated in the dissertation: Level 1/2 0.35 and Level 2/3 0.15
(assumed; cf. ADS-33E mid-term damping, Level 1 0.19 for yaw above 0.5 rad/s [V], and the fixed-wing
short-period 0.35/0.25/0.15 of MIL-STD-1797A [V]).

Derivatives: eigenvalue sensitivities from left/right eigenvectors,
``dlambda = w^H dA v / (w^H v)``, applied at the active eigenvalue (Danskin rule). The maths:
:func:`eigenvalue_derivatives`, :func:`damping_ratio`, :func:`damping_ratio_gradient`.
"""
from __future__ import annotations

import weakref

import numpy as np

from workbench.errors import SpecError
from workbench.specs.base import OneDimensionalSpec, Parameter, register
from workbench.specs.window import SPlaneRegions


# ---------------------------------------------------------------------------- the maths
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


# ---------------------------------------------------------------------------- the specs


#: Eigen-decompositions per analysis object (several eigenvalue specs read the same closed loop).
_CACHE: "weakref.WeakKeyDictionary" = weakref.WeakKeyDictionary()


def _closed_loop(analysis, gradient):
    key = (np.asarray(analysis.gains, dtype=float).tobytes(), bool(gradient))
    try:
        hit = _CACHE.get(analysis)
    except TypeError:          # an analysis that cannot be weakly referenced: no cache
        hit = None
    if hit is not None and (hit[0] == key or (not gradient and hit[0] == (key[0], True))):
        return hit[1] if gradient or hit[0] == key else (hit[1][0], None)
    A, dA = analysis.closed_loop_matrix(gradient=gradient)
    out = eigenvalue_derivatives(A, dA if gradient else None)
    try:
        _CACHE[analysis] = (key, out)
    except TypeError:
        pass
    return out


@register
class EigLcG1(OneDimensionalSpec):
    """Closed-loop eigenvalues in the left half plane."""

    gate = True

    name = "EigLcG1"
    description = "Eigenvalues in the LHP"
    default_type = "hard"
    bigger_is_better = False
    raw_label, raw_unit = "max real part", "1/s"
    parameters = {
        "level12": Parameter(-0.001, "1/s", "assumed: thin Level 2 band left of the imaginary axis",
                             "Level 1/2 largest real part"),
        "level23": Parameter(0.0, "1/s", "D: Table 6.1 (eigenvalues in the LHP)", "Level 2/3 largest real part"),
    }

    def value(self, analysis, gradient):
        lam, dlam = _closed_loop(analysis, gradient)
        if lam.size == 0:
            return -np.inf, None, {"eigenvalues": lam}
        i = int(np.argmax(lam.real))
        return float(lam[i].real), (None if dlam is None else dlam[i].real), {"eigenvalues": lam, "active": lam[i]}

    def _evaluate(self, analysis, gradient):
        raw, n, plot, grad = super()._evaluate(analysis, gradient)
        if not np.isfinite(n):
            n = -1e3
        return raw, n, plot, grad

    def window(self, result):
        """The s-plane with the Level bands of the largest real part
        (:class:`~workbench.specs.window.SPlaneRegions`)."""
        p = self.params
        lam = result.plot_data["eigenvalues"]
        r = max(1.0, float(np.max(np.abs(lam))) if len(lam) else 1.0)
        return SPlaneRegions(lam, result.plot_data.get("active"),
                             xlim=(-1.1 * r, max(0.2 * r, 1.1 * float(np.max(lam.real)) if len(lam) else 0.2 * r)),
                             ylim=(-1.1 * r, 1.1 * r), real_part_levels=(p["level12"], p["level23"]))


@register
class EigDpG1(OneDimensionalSpec):
    """Smallest damping ratio of the closed-loop modes in a frequency band."""

    name = "EigDpG1"
    description = "Eigenvalue damping in a band"
    default_type = "soft"
    bigger_is_better = True
    raw_label, raw_unit = "damping ratio", ""
    parameters = {
        "level12": Parameter(0.35, "", "assumed: not in the dissertation (cf. ADS-33E / MIL-STD-1797A)",
                             "Level 1/2 damping"),
        "level23": Parameter(0.15, "", "assumed: not in the dissertation", "Level 2/3 damping"),
        "band": Parameter((0.0, 5.0), "rad/s", "D: Table 6.1 (up to 5, 5-10, 10-18 rad/s)",
                          "natural-frequency band [min, max]", "band"),
    }

    def _coerce(self, key, value):
        if self.parameters[key].kind == "band":
            try:
                lo, hi = (float(v) for v in value)
            except (TypeError, ValueError):
                raise SpecError(f"parameter 'band' must be [min, max] in rad/s, got {value!r}", self.location) from None
            if not (0 <= lo < hi):
                raise SpecError(f"parameter 'band' must satisfy 0 <= min < max (rad/s), got [{lo:g}, {hi:g}]",
                                self.location)
            return (lo, hi)
        return super()._coerce(key, value)

    def value(self, analysis, gradient):
        lam, dlam = _closed_loop(analysis, gradient)
        lo, hi = self.params["band"]
        wn = np.abs(lam)
        inband = np.nonzero((wn >= lo) & (wn <= hi) & (lam.imag >= 0))[0]
        plot = {"eigenvalues": lam}
        if inband.size == 0:
            return 1.0, (np.zeros(len(analysis.gains)) if gradient else None), plot
        zeta = damping_ratio(lam[inband])
        k = int(np.argmin(zeta))
        i = inband[k]
        plot["active"] = lam[i]
        dz = None
        if gradient:
            dz = damping_ratio_gradient(lam[[i]], dlam[[i]])[0]
        return float(zeta[k]), dz, plot

    def window(self, result):
        """The s-plane with the damping wedges of the Level boundaries and the band's circles
        (:class:`~workbench.specs.window.SPlaneRegions`)."""
        p = self.params
        lo, hi = p["band"]
        r = max(hi, 1.0) * 1.2
        return SPlaneRegions(result.plot_data["eigenvalues"], result.plot_data.get("active"),
                             xlim=(-r, 0.3 * r), ylim=(-r, r), damping_levels=(p["level12"], p["level23"]),
                             band=(lo, hi), radius=r)
