"""Root strain (Eqns. 3.9-3.14) and point accelerations (Sec. 3.3) from the modal state."""
import numpy as np
import pytest

from workbench.aircraft.beam import uniform_beam
from workbench.aircraft.modal_beam import ModalBeam

L, m, EI, EI_LAG, GJ = 2.0, 3.0, 50.0, 120.0, 40.0


@pytest.fixture(scope="module")
def full_modal():
    """Two elements with every free mode kept, so the modal statics are exact."""
    beam = uniform_beam(L, m, EI, EI_LAG, GJ, 0.3, n_elements=2, load_stations=[L])
    return ModalBeam(beam, beam.modes(n_modes=12))


def static_modal_state(modal, loads):
    zero = np.zeros(modal.n_modes)
    beam = modal.beam
    r = np.array(modal.residual(zero, zero, zero, np.zeros(12), loads,
                                np.zeros((4, beam.gauss_stations.size)), 0.0, 0.0)).ravel()
    _, _, K = modal.linear_matrices()
    return -np.linalg.solve(K, r)


def test_root_strain_from_tip_force_equals_beam_theory(full_modal):
    P, F = 3.0, 1.5
    xi = static_modal_state(full_modal, np.array([[0.0], [F], [P], [0.0], [0.0], [0.0]]))
    z0, y0 = 0.1, -0.25
    # root bending moment P L: curvature w'' = P L / EI, strain -z0 w'' (top in compression)
    flap_gauge = full_modal.root_strain(gauge_offset=(0.0, z0))
    assert float(flap_gauge(xi, 0.0)) == pytest.approx(-z0 * P * L / EI, rel=1e-9)
    lag_gauge = full_modal.root_strain(gauge_offset=(y0, 0.0))
    assert float(lag_gauge(xi, 0.0)) == pytest.approx(-y0 * F * L / EI_LAG, rel=1e-9)
    # mid-span gauge: half the moment, plus the Hodges-Dowell torsion-like term
    # z0^2 tau^2 / 2 with tau = v'' w' (both bendings present, Eqn. 3.9 eps_6)
    x = L / 2
    tau = F * (L - x) / EI_LAG * P * (L * x - x**2 / 2) / EI
    mid = full_modal.root_strain(gauge_offset=(0.0, z0), station=x)
    assert float(mid(xi, 0.0)) == pytest.approx(-z0 * P * (L - x) / EI + 0.5 * z0**2 * tau**2,
                                                rel=1e-12)


def test_strain_torsion_term_and_pitch_rotation(full_modal):
    T = 2.0
    xi = static_modal_state(full_modal, np.array([[0.0], [0.0], [0.0], [T], [0.0], [0.0]]))
    y0, z0 = 0.3, 0.1
    gauge = full_modal.root_strain(gauge_offset=(y0, z0))
    assert float(gauge(xi, 0.0)) == pytest.approx(0.5 * (y0**2 + z0**2) * (T / GJ) ** 2,
                                                  rel=1e-9)
    # at 90 deg pitch the section's normal axis lies along the lag direction
    beam = full_modal.beam
    q = np.zeros(beam.n_dof)
    q[6 * 1 + 0] = 0.01              # some lag bending, nothing else
    strain = beam.strain(0.0, (0.0, 1.0))
    straight = beam.strain(0.0, (-1.0, 0.0))
    assert float(strain(q, np.pi / 2)) == pytest.approx(float(straight(q, 0.0)), rel=1e-9)


def test_rotating_tip_acceleration_is_centripetal():
    e, omega = 0.4, 7.0
    beam = uniform_beam(L, m, EI, EI_LAG, GJ, 0.3, n_elements=2, elastic_offset=e)
    modal = ModalBeam(beam, beam.modes(n_modes=3))
    a = modal.point_acceleration(L)
    zero = np.zeros(3)
    np.testing.assert_allclose(np.array(a(zero, zero, zero, np.zeros(12), omega, 0.0)).ravel(),
                               [-omega**2 * (e + L), 0.0, 0.0], atol=1e-12)


def test_point_acceleration_matches_rigid_body_kinematics():
    """a = a0 + alpha x R + W x (W x R) + 2 W x v_rel + a_rel (Eqn. 2.54), numpy reference."""
    rng = np.random.default_rng(5)
    e, omega_rotor = 0.3, 4.0
    beam = uniform_beam(L, m, EI, EI_LAG, GJ, 0.3, n_elements=2, elastic_offset=e)
    modes = beam.modes(n_modes=4)
    modal = ModalBeam(beam, modes)
    xi, xi_d, xi_dd = (1e-2 * rng.standard_normal(4) for _ in range(3))
    root = rng.standard_normal(12)
    root[9:] = 0.0
    got = np.array(modal.point_acceleration(L)(xi, xi_d, xi_dd, root, omega_rotor, 0.0)).ravel()
    tip = 6 * 2
    q, qd, qdd = (modes.shapes @ z for z in (xi, xi_d, xi_dd))
    R = np.array([e + L, q[tip], q[tip + 2]])
    v = np.array([0.0, qd[tip], qd[tip + 2]])
    a_rel = np.array([0.0, qdd[tip], qdd[tip + 2]])
    W = root[3:6] + np.array([0.0, 0.0, omega_rotor])
    expected = (root[0:3] + np.cross(root[6:9], R) + np.cross(W, np.cross(W, R))
                + 2 * np.cross(W, v) + a_rel)
    np.testing.assert_allclose(got, expected, rtol=1e-10, atol=1e-12)


def test_sensor_offset_sees_torsion_acceleration():
    beam = uniform_beam(L, m, EI, EI_LAG, GJ, 0.3, n_elements=2)
    qdd = np.zeros(beam.n_dof)
    qdd[6 * 2 + 4] = 1.0             # tip twist acceleration, rad/s^2
    a = beam.point_acceleration(L, offset=(0.0, 0.2, 0.0))
    zero = np.zeros(beam.n_dof)
    np.testing.assert_allclose(np.array(a(zero, zero, qdd, np.zeros(12), 0.0, 0.0)).ravel(),
                               [0.0, 0.0, 0.2], atol=1e-12)
