"""Uniform non-rotating cantilever: frequencies, labels, DOF count, statics, convergence."""
import numpy as np
import pytest
import scipy.linalg
import scipy.optimize

from workbench.aircraft.beam import uniform_beam


def exact_cantilever_roots(n):
    """Roots of 1 + cos(b) cosh(b) = 0 (clamped-free Euler-Bernoulli beam)."""
    f = lambda b: np.cos(b) * np.cosh(b) + 1.0
    return np.array([scipy.optimize.brentq(f, (k + 0.1) * np.pi, (k + 0.9) * np.pi)
                     for k in range(n)])


def hermite_cantilever(n_elements, n_modes=3):
    """Textbook consistent-mass cubic beam element (Przemieniecki), assembled in numpy.

    Unit EI, m and length; clamped at the root. Independent of workbench code.
    """
    l = 1.0 / n_elements
    k = np.array([[12, 6 * l, -12, 6 * l], [6 * l, 4 * l**2, -6 * l, 2 * l**2],
                  [-12, -6 * l, 12, -6 * l], [6 * l, 2 * l**2, -6 * l, 4 * l**2]]) / l**3
    m = l / 420 * np.array([[156, 22 * l, 54, -13 * l], [22 * l, 4 * l**2, 13 * l, -3 * l**2],
                            [54, 13 * l, 156, -22 * l], [-13 * l, -3 * l**2, -22 * l, 4 * l**2]])
    n = 2 * (n_elements + 1)
    K, M = np.zeros((n, n)), np.zeros((n, n))
    for e in range(n_elements):
        idx = np.arange(2 * e, 2 * e + 4)
        K[np.ix_(idx, idx)] += k
        M[np.ix_(idx, idx)] += m
    return np.sqrt(scipy.linalg.eigh(K[2:, 2:], M[2:, 2:], eigvals_only=True))[:n_modes]


# Flap and lag stiffness far apart so the families do not interleave in the first modes.
L, m, EI, GJ, IP = 2.0, 3.0, 50.0, 40.0, 0.02
SCALE = np.sqrt(EI / (m * L**4))


@pytest.fixture(scope="module")
def beam4():
    return uniform_beam(L, m, EI, 1e4 * EI, 1e4 * GJ, IP, n_elements=4)


def test_dof_count_is_6n_plus_5():
    for n in (1, 2, 3, 5):
        beam = uniform_beam(1.0, 1.0, 1.0, 1.0, 1.0, 0.1, n_elements=n)
        assert beam.n_dof == 6 * n + 5
        assert len(beam.dof_names()) == 6 * n + 5


def test_four_element_flap_equals_cubic_hermite_discretization(beam4):
    modes = beam4.modes(n_modes=3)
    assert modes.labels == ("flap", "flap", "flap")
    nondim = modes.frequencies / SCALE
    np.testing.assert_allclose(nondim, [3.5161, 22.0602, 62.1749], rtol=1e-4)
    np.testing.assert_allclose(nondim, hermite_cantilever(4), rtol=1e-7)


def test_eight_elements_within_0p1_percent_of_exact_flap_and_lag():
    exact = exact_cantilever_roots(3) ** 2
    np.testing.assert_allclose(exact, [1.8751**2, 4.6941**2, 7.8548**2], rtol=1e-4)
    flap = uniform_beam(L, m, EI, 1e4 * EI, 1e4 * GJ, IP, n_elements=8).modes(n_modes=3)
    np.testing.assert_allclose(flap.frequencies / SCALE, exact, rtol=1e-3)
    assert flap.labels == ("flap",) * 3
    ei_lag = 7.0
    lag = uniform_beam(L, m, 1e4 * ei_lag, ei_lag, 1e4 * GJ, IP, n_elements=8).modes(n_modes=3)
    assert lag.labels == ("lag",) * 3
    np.testing.assert_allclose(lag.frequencies / np.sqrt(ei_lag / (m * L**4)), exact, rtol=1e-3)


def test_first_torsion_frequency_four_elements():
    beam = uniform_beam(L, m, 1e6, 1e6, GJ, IP, n_elements=4)
    modes = beam.modes(n_modes=2)
    assert modes.labels[0] == "torsion"
    exact = 0.5 * np.pi * np.sqrt(GJ / (IP * L**2))
    assert modes.frequencies[0] == pytest.approx(exact, rel=5e-3)
    assert modes.frequencies[1] == pytest.approx(3 * exact, rel=5e-3)


def test_labels_and_fractions_mixed_spectrum():
    beam = uniform_beam(1.0, 1.0, 1.0, 4.0, 1.0, 0.01, n_elements=4)
    modes = beam.modes(n_modes=4)
    # flap 3.516, lag 2 * 3.516, torsion pi/2 * 10, flap 22.06 (all in rad/s for unit data)
    assert modes.labels == ("flap", "lag", "torsion", "flap")
    np.testing.assert_allclose(modes.frequencies[:2], [3.51613, 7.03226], rtol=1e-5)
    np.testing.assert_allclose(modes.fractions.sum(axis=1), 1.0)
    mass = beam.mass_matrix()
    np.testing.assert_allclose(modes.shapes.T @ mass @ modes.shapes, np.eye(4), atol=1e-10)


@pytest.mark.parametrize("n_elements", [2, 4, 8])
def test_tip_loads_give_exact_cantilever_statics(n_elements):
    """Tip force P: w = P L^3/(3 EI); tip moment about axis 2: w = -M L^2/(2 EI);
    tip torque: phi = T L / GJ; lag force: v = F L^3 / (3 EI_lag). Cubic/quadratic elements
    are exact for these loads (Eqns. 2.116-2.118)."""
    ei_lag = 11.0
    beam = uniform_beam(L, m, EI, ei_lag, GJ, IP, n_elements=n_elements, load_stations=[L])
    K = beam.stiffness_matrix()
    free = np.arange(5, beam.n_dof)
    loads = np.array([[0.0], [0.3], [2.0], [0.7], [1.5], [0.0]])  # F1, F2, F3, M1, M2, M3
    zeros = np.zeros(beam.n_dof)
    r = np.array(beam.residual(zeros, zeros, zeros, np.zeros(12), loads,
                               np.zeros((4, beam.gauss_stations.size)), 0.0, 0.0)).ravel()
    q = np.zeros(beam.n_dof)
    q[free] = -np.linalg.solve(K[np.ix_(free, free)], r[free])
    tip = 6 * n_elements
    v, w, phi = q[tip], q[tip + 2], q[tip + 4]
    assert w == pytest.approx(2.0 * L**3 / (3 * EI) - 1.5 * L**2 / (2 * EI), rel=1e-10)
    assert v == pytest.approx(0.3 * L**3 / (3 * ei_lag), rel=1e-10)
    assert phi == pytest.approx(0.7 * L / GJ, rel=1e-10)


def test_convergence_with_elements_like_fig_4_22():
    """2, 4 and 8 elements (Sec. 4.4): frequencies converge from above, errors shrink by about
    at least 5 per halving (2^4 asymptotically, cubic Hermite), and two elements already give the first mode to 0.1%."""
    exact = exact_cantilever_roots(3) ** 2
    errors = []
    for n in (2, 4, 8):
        f = uniform_beam(L, m, EI, 1e4 * EI, 1e4 * GJ, IP, n_elements=n).modes(n_modes=3)
        errors.append(f.frequencies / SCALE / exact - 1.0)
    errors = np.array(errors)
    assert np.all(errors > 0)
    assert errors[0, 0] < 1e-3
    assert np.all(errors[1] < errors[0] / 5) and np.all(errors[2] < errors[1] / 5)
    assert errors[1, 0] / errors[2, 0] > 12  # close to the asymptotic h^4 rate (16)
