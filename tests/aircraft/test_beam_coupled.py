"""Tip mass, flap-torsion coupling, pinned nacelle and tension from both ends."""
import math

import numpy as np
import pytest
import scipy.optimize

from tests.support.beam_ritz import flap_torsion_frequencies
from workbench.aircraft.beam import uniform_beam
from workbench.aircraft.beam_data import LumpedMass


def tip_mass_roots(mu, j, n):
    """Roots b = k L of the clamped-free beam with tip mass mu = M/(m L) and rotary inertia
    j = J/(m L^3): determinant of the four boundary conditions w(0) = w'(0) = 0,
    EI w''(L) = J omega^2 w'(L), EI w'''(L) = -M omega^2 w(L) with omega^2 = b^4 EI/(m L^4)."""
    def det(b):
        # w = A (cos - cosh) + B (sin - sinh) satisfies the root conditions.
        c, s, ch, sh = np.cos(b), np.sin(b), np.cosh(b), np.sinh(b)
        w = np.array([c - ch, s - sh])
        w1 = b * np.array([-s - sh, c - ch])
        w2 = b**2 * np.array([-c - ch, -s - sh])
        w3 = b**3 * np.array([s - sh, -c - ch])
        rows = np.array([w2 - j * b**4 * w1, w3 + mu * b**4 * w])
        return np.linalg.det(rows) / np.cosh(b) ** 2
    grid = np.linspace(0.3, 12.0, 4000)
    values = [det(b) for b in grid]
    roots = [scipy.optimize.brentq(det, grid[i], grid[i + 1]) for i in range(len(grid) - 1)
             if np.sign(values[i]) != np.sign(values[i + 1])]
    return np.array(roots[:n])


def test_tip_mass_with_rotary_inertia_matches_frequency_equation():
    L, m, EI = 2.0, 1.5, 20.0
    tip_mass, k = 0.6 * m * L, 0.25 * L     # mu = 0.6, j = mu (k/L)^2 = 0.0375
    lump = LumpedMass(station=L, mass=tip_mass, radii_of_gyration=(k, k, k))
    beam = uniform_beam(L, m, EI, 1e4 * EI, 1e4 * EI, 0.01, n_elements=8, lumped_masses=[lump])
    modes = beam.modes(n_modes=3)
    assert modes.labels == ("flap",) * 3
    roots = tip_mass_roots(0.6, 0.6 * 0.25**2, 3)
    # no rotary inertia would give a clearly different answer: the test can fail
    assert abs(tip_mass_roots(0.6, 0.0, 2)[1] / roots[1] - 1) > 0.02
    np.testing.assert_allclose(modes.frequencies / np.sqrt(EI / (m * L**4)), roots**2,
                               rtol=1e-3)


@pytest.mark.parametrize("cg_offset", [0.0, 0.05, -0.08])
def test_flap_torsion_coupling_matches_rayleigh_ritz(cg_offset):
    mass, EI, GJ, ip, L = 1.0, 1.0, 0.2, 0.01, 1.0
    beam = uniform_beam(L, mass, EI, 1e4, GJ, ip, n_elements=8, cg_offset=cg_offset)
    modes = beam.modes(n_modes=4)
    reference = flap_torsion_frequencies(mass, EI, GJ, ip, cg_offset, L)[:4]
    np.testing.assert_allclose(modes.frequencies, reference, rtol=1e-3)


def test_pinned_nacelle_has_rigid_rotation_modes():
    """A beam pinned at its centre node (Sec. 2.5.11.2, 3.2.1) rotates freely about axes 2, 3.

    The two rigid rotations have zero frequency to roundoff: a zero eigenvalue of the
    generalised problem is computed to ``n eps lambda_max`` (n degrees of freedom), so its
    (signed) frequency to ``sqrt(n eps) omega_max``."""
    beam = uniform_beam(2.0, 3.0, 50.0, 80.0, 40.0, 0.3, n_elements=4, connection_node=2)
    modes = beam.modes(boundary="pinned", n_modes=3)
    assert modes.labels[:2] == ("rigid (lag)", "rigid (flap)") or \
        modes.labels[:2] == ("rigid (flap)", "rigid (lag)")
    every = beam.modes(boundary="pinned", n_modes=modes.shapes.shape[0] - 4)   # all but the pin's
    zero = math.sqrt(len(every.frequencies) * np.finfo(float).eps) * every.frequencies.max()
    np.testing.assert_allclose(modes.frequencies[:2], 0.0, atol=zero)
    flap = modes.shapes[:, [i for i, s in enumerate(modes.labels) if s == "rigid (flap)"][0]]
    w = flap[[6 * i + 2 for i in range(5)]]
    # rigid rotation about the centre: w linear through zero at node 2, slopes all equal
    np.testing.assert_allclose(w, w[4] * np.array([-1, -0.5, 0, 0.5, 1]), atol=1e-9)
    np.testing.assert_allclose(flap[[6 * i + 3 for i in range(5)]], w[4], atol=1e-9)


def test_tension_integrated_from_both_ends_to_connection_node():
    """Axial root acceleration A on a beam hung at its middle (Sec. 2.5.10): the inboard half
    is pulled, T = m A x, the outboard half pushed, T = -m A (L - x). The geometric stiffness
    int T H_w' H_w'^T is checked against a direct quadrature of that T on an independent
    one-element Hermite basis."""
    L, m, A = 2.0, 3.0, 4.0
    beam = uniform_beam(L, m, 50.0, 80.0, 40.0, 0.3, n_elements=2, connection_node=1)
    root = np.zeros(12)
    root[0] = A
    k_accel = beam.stiffness_matrix(root_motion=root)
    k_rest = beam.stiffness_matrix()
    geometric = (k_accel - k_rest)[np.ix_([2, 3, 8, 9, 14, 15], [2, 3, 8, 9, 14, 15])]
    x, w = np.polynomial.legendre.leggauss(20)
    expected = np.zeros((6, 6))
    l = L / 2
    for e in range(2):
        xs = e * l + l * 0.5 * (x + 1)
        eta = (xs - e * l) / l
        d = np.array([(-6 * eta + 6 * eta**2) / l, 1 - 4 * eta + 3 * eta**2,
                      (6 * eta - 6 * eta**2) / l, 3 * eta**2 - 2 * eta])
        tension = np.where(xs < L / 2, m * A * xs, -m * A * (L - xs))
        idx = np.arange(2 * e, 2 * e + 4)
        expected[np.ix_(idx, idx)] += (d * tension * w * l / 2) @ d.T
    np.testing.assert_allclose(geometric, expected, atol=1e-10 * np.abs(expected).max())
