"""Independent references for the beam tests: dense Rayleigh-Ritz with Legendre bases.

Written from the continuous equations, not from workbench code: the clamped-free rotating
Euler-Bernoulli beam ``(EI w'')'' - (T w')' + m w_tt = 0`` and the coupled flap-torsion beam
``EI w'''' + m w_tt + m e phi_tt = 0``, ``-GJ phi'' + I_p phi_tt + m e w_tt = 0``. Trial
functions are ``xi^2 P_k(2 xi - 1)`` for bending (``w = w' = 0`` at the root) and
``xi P_k(2 xi - 1)`` for torsion, which converge spectrally.
"""
import numpy as np
import scipy.linalg
from numpy.polynomial import Legendre


def _basis(n, power):
    xi = Legendre.identity(domain=[0, 1])
    return [xi**power * Legendre.basis(k, domain=[0, 1]) for k in range(n)]


def _gram(fa, fb, weight, points, weights):
    a = np.array([f(points) for f in fa])
    b = np.array([f(points) for f in fb])
    return (a * weight * weights) @ b.T


def _quadrature(n=80):
    x, w = np.polynomial.legendre.leggauss(n)
    return 0.5 * (x + 1), 0.5 * w


def rotating_flap_frequencies(rotation, offset=0.0, n_basis=16):
    """Non-dimensional flap frequencies ``omega sqrt(m L^4 / EI)`` of a uniform rotating
    cantilever at non-dimensional speed ``rotation = Omega sqrt(m L^4 / EI)`` with hub offset
    ``offset`` (fraction of L); tension ``T = lambda^2 [e (1 - x) + (1 - x^2) / 2]``."""
    x, w = _quadrature()
    phi = _basis(n_basis, 2)
    d1 = [f.deriv() for f in phi]
    d2 = [f.deriv(2) for f in phi]
    tension = rotation**2 * (offset * (1 - x) + 0.5 * (1 - x**2))
    k = _gram(d2, d2, 1.0, x, w) + _gram(d1, d1, tension, x, w)
    m = _gram(phi, phi, 1.0, x, w)
    return np.sqrt(scipy.linalg.eigh(k, m, eigvals_only=True))


def flap_torsion_frequencies(mass, EI, GJ, polar_inertia, cg_offset, length, n_basis=14):
    """Frequencies (rad/s) of a uniform cantilever with the CG ``cg_offset`` ahead of the
    elastic axis (positive twist raises the CG: ``z_cg = w + e phi``)."""
    x, w = _quadrature()
    bend = _basis(n_basis, 2)
    twist = _basis(n_basis, 1)
    b2 = [f.deriv(2) for f in bend]
    t1 = [f.deriv() for f in twist]
    L = length
    k_ww = EI / L**3 * _gram(b2, b2, 1.0, x, w)
    k_tt = GJ / L * _gram(t1, t1, 1.0, x, w)
    m_ww = mass * L * _gram(bend, bend, 1.0, x, w)
    m_tt = polar_inertia * L * _gram(twist, twist, 1.0, x, w)
    m_wt = mass * cg_offset * L * _gram(bend, twist, 1.0, x, w)
    n = n_basis
    k = np.block([[k_ww, np.zeros((n, n))], [np.zeros((n, n)), k_tt]])
    m = np.block([[m_ww, m_wt], [m_wt.T, m_tt]])
    return np.sqrt(scipy.linalg.eigh(k, m, eigvals_only=True))
