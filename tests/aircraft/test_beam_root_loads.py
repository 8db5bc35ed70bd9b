"""Beam.root_load_function and ModalBeam.root_loads against closed-form beam integrals
(Eqns. 2.134-2.135)."""
import numpy as np
import pytest

from workbench.aircraft.beam import uniform_beam
from workbench.aircraft.beam_data import LumpedMass
from workbench.aircraft.beam_element import hermite
from workbench.aircraft.modal_beam import ModalBeam

M_L, L, E = 10.0, 5.0, 0.5             # kg/m, m, elastic offset m
CG, POLAR, FLAP = 0.1, 0.3, 0.1        # m, kg m, kg m
LUMP = LumpedMass(3.0, 4.0, (0.0, 0.2, 0.0), (0.25, 0.3, 0.2))


@pytest.fixture(scope="module")
def modal():
    beam = uniform_beam(L, M_L, 1e6, 5e6, 1e5, POLAR, n_elements=3, elastic_offset=E,
                        cg_offset=CG, flap_inertia_per_length=FLAP, lumped_masses=[LUMP],
                        load_stations=[4.0])
    return ModalBeam(beam, beam.modes(n_modes=3))


def _loads(modal, root, points=None, line=None, omega=0.0):
    beam = modal.beam
    k = modal.n_modes
    points = np.zeros((6, 1)) if points is None else points
    line = np.zeros((4, beam.gauss_stations.size)) if line is None else line
    F, M = modal.root_loads(np.zeros(k), np.zeros(k), np.zeros(k), root, points, line, omega,
                            0.0)
    return np.array(F).ravel(), np.array(M).ravel()


def test_weight_and_its_moment(modal):
    g = 9.81
    root = np.zeros(12)
    root[11] = -g                       # gravity along -3
    F, M = _loads(modal, root)
    mass = M_L * L + LUMP.mass
    first_x = M_L * (E * L + L**2 / 2) + LUMP.mass * (E + LUMP.station)
    first_y = M_L * L * CG + LUMP.mass * LUMP.offset[1]
    np.testing.assert_allclose(F, [0.0, 0.0, -mass * g], atol=1e-9)
    # M = sum R x (dm g_vec): M_1 = -g sum y dm, M_2 = g sum x dm
    np.testing.assert_allclose(M, [-g * first_y, g * first_x, 0.0], atol=1e-9)


def test_centrifugal_force_and_spin_up_moment(modal):
    omega, alpha = 20.0, 3.0
    root = np.zeros(12)
    root[8] = alpha                     # angular acceleration about the shaft (axis 3)
    F, M = _loads(modal, root, omega=omega)
    first_x = M_L * (E * L + L**2 / 2) + LUMP.mass * (E + LUMP.station)
    first_y = M_L * L * CG + LUMP.mass * LUMP.offset[1]
    # polar moment about the shaft: points' r^2 plus the in-plane second moments
    J = LUMP.second_moments()
    in_plane = (M_L * ((E + L) ** 3 - E**3) / 3 + (POLAR - FLAP) * L
                + LUMP.mass * ((E + LUMP.station) ** 2 + LUMP.offset[1] ** 2 + J[0] + J[1]))
    # f = -dm (W x (W x R) + alpha x R): outward centrifugal, and the spin-up reaction
    expected_F = [omega**2 * first_x + alpha * first_y, omega**2 * first_y - alpha * first_x, 0.0]
    np.testing.assert_allclose(F, expected_F, rtol=1e-12)
    np.testing.assert_allclose(M, [0.0, 0.0, -alpha * in_plane], rtol=1e-12, atol=1e-9)


def test_line_and_point_loads(modal):
    beam = modal.beam
    p, P, T = 50.0, 300.0, 70.0
    line = np.zeros((4, beam.gauss_stations.size))
    line[2] = p                         # uniform normal load N/m
    line[3] = 2.0                       # torque about the axis N m/m
    points = np.array([[0.0], [P], [0.0], [T], [0.0], [0.0]])   # chordwise force at x = 4
    F, M = _loads(modal, np.zeros(12), points=points, line=line)
    np.testing.assert_allclose(F, [0.0, P, p * L], rtol=1e-12)
    r = E + 4.0
    np.testing.assert_allclose(M, [2.0 * L + T, -p * (E * L + L**2 / 2), r * P], rtol=1e-12)


def test_flap_deflection_gives_the_centrifugal_flap_moment():
    # Uniform beam without offsets, first (pure flap) mode at amplitude xi, spinning at Omega:
    # f = dm Omega^2 (R_1, R_2, 0) at the points R = (e + x, 0, w) +- sqrt(J3) (-w_x, 0, 1),
    # so M_2 = sum (R_3 f_1 - R_1 f_3) = Omega^2 [int m (e + x) w dx - int I_flap w_x dx].
    beam = uniform_beam(L, M_L, 1e6, 5e6, 1e5, POLAR, n_elements=4, elastic_offset=E,
                        flap_inertia_per_length=FLAP)
    modes = beam.modes(n_modes=1)
    assert modes.labels[0].startswith("flap")
    modal = ModalBeam(beam, modes)
    omega, xi = 10.0, np.array([0.3])
    F, M = modal.root_loads(xi, [0.0], [0.0], np.zeros(12), np.zeros((6, 0)),
                            np.zeros((4, beam.gauss_stations.size)), omega, 0.0)
    q = modal.nodal(xi)
    nodes_w, nodes_wx = q[2::6][: beam.n_elements + 1], q[3::6][: beam.n_elements + 1]
    x_g, w_g = np.polynomial.legendre.leggauss(10)
    l = beam.element_length
    moment = 0.0
    for k in range(beam.n_elements):
        for eta, weight in zip(0.5 * (x_g + 1), 0.5 * w_g * l):
            h, h1, _ = hermite(eta, l)
            dofs = np.array([nodes_w[k], nodes_wx[k], nodes_w[k + 1], nodes_wx[k + 1]])
            w, w_x = h @ dofs, h1 @ dofs
            moment += weight * (M_L * (E + (k + eta) * l) * w - FLAP * w_x)
    assert abs(moment) > 1.0
    assert float(np.array(M)[1, 0]) == pytest.approx(omega**2 * moment, rel=1e-10)
    assert float(np.array(F)[0, 0]) == pytest.approx(omega**2 * M_L * (E * L + L**2 / 2),
                                                     rel=1e-12)


def test_nodal_root_load_function_of_a_quadratic_flap_deflection():
    """Beam.root_load_function on nodal DOFs (no modes): a spinning uniform beam bent to
    ``w = a x^2`` (exact in the Hermite cubics: node values ``a x_i^2``, slopes ``2 a x_i``).
    As in the modal test, ``M_2 = Omega^2 [int m (e + x) w dx - int I_flap w_x dx]``, here in
    closed form ``Omega^2 a [m (e L^3 / 3 + L^4 / 4) - I_flap L^2]``, and
    ``F_1 = Omega^2 m (e L + L^2 / 2)``, ``F_3 = 0``."""
    beam = uniform_beam(L, M_L, 1e6, 5e6, 1e5, POLAR, n_elements=3, elastic_offset=E,
                        flap_inertia_per_length=FLAP)
    function = beam.root_load_function()
    assert beam.root_load_function() is function          # built once
    a, omega = 0.02, 12.0
    q = np.zeros(beam.n_dof)
    q[2::6] = a * beam.nodes**2
    q[3::6] = 2 * a * beam.nodes
    zero = np.zeros(beam.n_dof)
    F, M = function(q, zero, zero, np.zeros(12), np.zeros((6, 0)),
                    np.zeros((4, beam.gauss_stations.size)), omega, 0.0)
    F, M = np.array(F).ravel(), np.array(M).ravel()
    expected_M2 = omega**2 * a * (M_L * (E * L**3 / 3 + L**4 / 4) - FLAP * L**2)
    assert M[1] == pytest.approx(expected_M2, rel=1e-12)
    assert F[0] == pytest.approx(omega**2 * M_L * (E * L + L**2 / 2), rel=1e-12)
    assert F[2] == pytest.approx(0.0, abs=1e-9)


def test_undeformed_nodal_loads_are_the_weight_of_the_rigid_beam():
    """What a rigid wing (``n_modes: 0``) sums: the undeformed beam's weight and its moment."""
    beam = uniform_beam(L, M_L, 1e6, 5e6, 1e5, POLAR, n_elements=2, cg_offset=CG,
                        lumped_masses=[LUMP], load_stations=[4.0])
    g = 9.81
    root = np.zeros(12)
    root[11] = -g
    zero = np.zeros(beam.n_dof)
    F, M = beam.root_load_function()(zero, zero, zero, root, np.zeros((6, 1)),
                                     np.zeros((4, beam.gauss_stations.size)), 0.0, 0.0)
    mass = M_L * L + LUMP.mass
    first_x = M_L * L**2 / 2 + LUMP.mass * LUMP.station
    first_y = M_L * L * CG + LUMP.mass * LUMP.offset[1]
    np.testing.assert_allclose(np.array(F).ravel(), [0.0, 0.0, -mass * g], atol=1e-9)
    np.testing.assert_allclose(np.array(M).ravel(), [-g * first_y, g * first_x, 0.0], atol=1e-9)
