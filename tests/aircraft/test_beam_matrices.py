"""AD mass/stiffness against the central differences of Sec. 3.2.1; modal reduction."""
import numpy as np
import pytest

from workbench.aircraft.beam import Beam, uniform_beam
from workbench.aircraft.beam_data import BeamData, LumpedMass
from workbench.aircraft.modal_beam import ModalBeam


def central_difference_matrices(beam, rotation_speed, pitch, step=1e-5):
    """Mass and stiffness as in Sec. 3.2.1: central differences of the residual in qddot, q."""
    n = beam.n_dof
    zeros = np.zeros(n)
    extra = (np.zeros(12), np.zeros((6, beam.load_stations.size)),
             np.zeros((4, beam.gauss_stations.size)), rotation_speed, pitch)
    f = lambda q, qdd: np.array(beam.residual(q, zeros, qdd, *extra)).ravel()
    M, K = np.zeros((n, n)), np.zeros((n, n))
    for i in range(n):
        d = np.zeros(n)
        d[i] = step
        M[:, i] = (f(zeros, d) - f(zeros, -d)) / (2 * step)
        K[:, i] = (f(d, zeros) - f(-d, zeros)) / (2 * step)
    return M, K


@pytest.fixture(scope="module")
def tapered_blade():
    """Tapered, twisted blade with CG offset, precone, hub offset and a tip weight."""
    data = BeamData(x=[0.0, 1.5, 3.0], mass_per_length=[6.0, 4.0, 3.0],
                    EI_flap=[900.0, 500.0, 300.0], EI_lag=[9000.0, 6000.0, 4000.0],
                    GJ=[400.0, 300.0, 200.0], polar_inertia_per_length=[0.4, 0.3, 0.2],
                    flap_inertia_per_length=[0.02, 0.01, 0.01], cg_offset=[0.05, 0.02, -0.03],
                    twist=[0.1, 0.0, -0.15],
                    lumped_masses=[LumpedMass(3.0, 2.0, (0.05, 0.1, 0.02), (0.15, 0.2, 0.15))])
    return Beam(data, n_elements=4, elastic_offset=0.3, precone=0.04)


def test_ad_matrices_equal_central_differences(tapered_blade):
    beam = tapered_blade
    M, _, K = beam.linear_matrices(rotation_speed=20.0, pitch=0.2)
    M_fd, K_fd = central_difference_matrices(beam, 20.0, 0.2)
    assert np.abs(M - M_fd).max() <= 1e-6 * np.abs(M).max()
    assert np.abs(K - K_fd).max() <= 1e-6 * np.abs(K).max()
    np.testing.assert_allclose(M, M.T, atol=1e-12 * np.abs(M).max())
    assert np.linalg.eigvalsh(M[5:, 5:]).min() > 0


def test_mass_matrix_totals_rigid_body_mass(tapered_blade):
    """Translating every node by one unit in w (a rigid heave) gives the total mass (exact
    when stations fall on nodes: properties are linear within each element)."""
    beam = tapered_blade
    M = beam.mass_matrix()
    heave = np.zeros(beam.n_dof)
    heave[2::6] = 1.0
    x = np.linspace(0, 3, 30001)
    total = np.trapezoid(np.interp(x, [0, 1.5, 3], [6, 4, 3]), x) + 2.0
    assert heave @ M @ heave == pytest.approx(total, rel=1e-6)


def test_modal_beam_damping_and_matrices():
    beam = uniform_beam(1.0, 1.0, 1.0, 4.0, 1.0, 0.01, n_elements=4)
    modes = beam.modes(n_modes=3)
    modal = ModalBeam(beam, modes, damping_ratio=0.06)
    Mm, Cm, Km = modal.linear_matrices()
    np.testing.assert_allclose(Mm, np.eye(3), atol=1e-10)
    np.testing.assert_allclose(np.diag(Km), modes.frequencies**2, rtol=1e-9)
    # state-space eigenvalues have the artificial 6% damping (Sec. 3.2.2)
    a = np.block([[np.zeros((3, 3)), np.eye(3)], [-Km, -Cm]])
    poles = np.linalg.eigvals(a)
    zeta = -poles.real / np.abs(poles)
    np.testing.assert_allclose(np.sort(zeta), 0.06, rtol=1e-8)
    np.testing.assert_allclose(np.sort(np.abs(poles))[::2], modes.frequencies, rtol=1e-9)


def test_modal_forcing_is_projection_of_nodal_loads():
    """Modal forcing (Sec. 3.2.2) of a tip force is V^T F: phi_i(tip) F."""
    beam = uniform_beam(1.0, 1.0, 1.0, 4.0, 1.0, 0.01, n_elements=4, load_stations=[1.0])
    modes = beam.modes(n_modes=4)
    modal = ModalBeam(beam, modes)
    loads = np.array([[0.0], [0.0], [2.5], [0.0], [0.0], [0.0]])
    zero = np.zeros(4)
    r = np.array(modal.residual(zero, zero, zero, np.zeros(12), loads,
                                np.zeros((4, beam.gauss_stations.size)), 0.0, 0.0)).ravel()
    np.testing.assert_allclose(r, -2.5 * modes.shapes[6 * 4 + 2], atol=1e-12)


def test_mode_shapes_from_file_round_trip(tmp_path):
    beam = uniform_beam(1.0, 1.0, 1.0, 4.0, 1.0, 0.01, n_elements=4)
    modes = beam.modes(n_modes=2)
    np.savez(tmp_path / "modes.npz", shapes=modes.shapes)
    np.savetxt(tmp_path / "modes.csv", modes.shapes, delimiter=",")
    for name in ("modes.npz", "modes.csv"):
        modal = ModalBeam.from_file(beam, tmp_path / name)
        np.testing.assert_allclose(modal.frequencies, modes.frequencies, rtol=1e-9)
