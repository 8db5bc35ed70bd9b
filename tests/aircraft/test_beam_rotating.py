"""Rotating uniform cantilever against an independent Rayleigh-Ritz reference.

No reliable copy of the published tables (Wright et al. 1982; Hodges & Rutkowski 1981) was
available, so the reference is a 16-term Legendre Rayleigh-Ritz solution of the rotating
Euler-Bernoulli equation written in ``tests/support/beam_ritz.py``; it is first checked against the
well-known values quoted from those tables (lambda = 0: 3.5160, 22.0345, 61.6972;
lambda = 12: 13.1702, 37.6031, 79.6145).
"""
import numpy as np
import pytest

from tests.support.beam_ritz import rotating_flap_frequencies
from workbench.aircraft.beam import uniform_beam

L, m, EI = 1.5, 2.0, 30.0
SCALE = np.sqrt(EI / (m * L**4))


def test_reference_reproduces_published_values():
    np.testing.assert_allclose(rotating_flap_frequencies(0.0)[:3], [3.5160, 22.0345, 61.6972],
                               atol=6e-5)
    np.testing.assert_allclose(rotating_flap_frequencies(12.0)[:3], [13.1702, 37.6031, 79.6145],
                               atol=6e-5)


@pytest.fixture(scope="module")
def beam8():
    return uniform_beam(L, m, EI, 1e4 * EI, 1e4 * EI, 0.01, n_elements=8)


@pytest.mark.parametrize("lam", [0.0, 2.0, 4.0, 6.0, 8.0, 10.0, 12.0])
def test_rotating_flap_frequencies_eight_elements(beam8, lam):
    modes = beam8.modes(rotation_speed=lam * SCALE, n_modes=3)
    assert modes.labels == ("flap",) * 3
    np.testing.assert_allclose(modes.frequencies / SCALE, rotating_flap_frequencies(lam)[:3],
                               rtol=1e-3)


def test_hub_offset_adds_tension():
    """Elastic offset e (Sec. 2.5.1): T = m Omega^2 [e (L - x) + (L^2 - x^2)/2]."""
    e = 0.2
    beam = uniform_beam(L, m, EI, 1e4 * EI, 1e4 * EI, 0.01, n_elements=8,
                        elastic_offset=e * L)
    lam = 8.0
    modes = beam.modes(rotation_speed=lam * SCALE, n_modes=3)
    np.testing.assert_allclose(modes.frequencies / SCALE,
                               rotating_flap_frequencies(lam, offset=e)[:3], rtol=1e-3)


def test_lag_frequencies_are_flap_minus_centrifugal_softening():
    """With EI_lag = EI_flap and no offsets, lag satisfies the flap equation plus -m Omega^2 v,
    so omega_lag^2 = omega_flap^2 - Omega^2 exactly (same discretization)."""
    beam = uniform_beam(L, m, EI, EI, 1e4 * EI, 0.01, n_elements=4)
    omega = 6.0 * SCALE
    modes = beam.modes(rotation_speed=omega, n_modes=6)
    flap = modes.frequencies[[i for i, s in enumerate(modes.labels) if s == "flap"]]
    lag = modes.frequencies[[i for i, s in enumerate(modes.labels) if s == "lag"]]
    np.testing.assert_allclose(lag**2, flap**2 - omega**2, rtol=1e-6)


def test_torsion_gets_propeller_moment():
    """A thin section (all polar inertia chordwise) gets omega_t^2 = omega_t0^2 + Omega^2."""
    beam = uniform_beam(L, m, 1e6, 1e6, 5.0, 0.01, n_elements=4)
    still = beam.modes(n_modes=1)
    assert still.labels == ("torsion",)
    spinning = beam.modes(rotation_speed=10.0, n_modes=1)
    assert spinning.frequencies[0] ** 2 == pytest.approx(still.frequencies[0] ** 2 + 100.0,
                                                         rel=1e-6)


def test_rotation_adds_gyroscopic_damping_matrix_only_with_offsets():
    """Coriolis terms go to dr/dqdot, which stays zero for an axisymmetric-free cantilever
    without offsets (no axial DOF) and is skew-symmetric otherwise."""
    plain = uniform_beam(L, m, EI, EI, EI, 0.01, n_elements=2)
    _, C, _ = plain.linear_matrices(rotation_speed=5.0)
    np.testing.assert_allclose(C, 0.0, atol=1e-12)
    offset = uniform_beam(L, m, EI, EI, EI, 0.05, n_elements=2, cg_offset=0.1, precone=0.05)
    _, C, _ = offset.linear_matrices(rotation_speed=5.0)
    assert np.abs(C).max() > 1e-3
    np.testing.assert_allclose(C, -C.T, atol=1e-12)
