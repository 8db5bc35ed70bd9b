"""Multi-blade coordinate transform: the matrices of Eqns. 3.73-3.80 and the hover rotor's
linear model, which must be time-invariant and decouple into collective, cyclic and
differential groups in axisymmetric flow."""
import math

import numpy as np
import pytest

from workbench.aircraft.mbc import blade_basis, mbc_inverse, mbc_labels, mbc_matrices

from tests.support.rotors import articulated


@pytest.mark.parametrize("n_blades", [2, 3, 4, 5])
def test_closed_form_inverse_and_derivatives(n_blades):
    psi, h = 0.37, 1e-6
    t, t1, t2 = mbc_matrices(psi, n_blades, 2)
    np.testing.assert_allclose(mbc_inverse(psi, n_blades, 2) @ t, np.eye(2 * n_blades),
                               atol=1e-13)
    tp, tm = mbc_matrices(psi + h, n_blades, 2)[0], mbc_matrices(psi - h, n_blades, 2)[0]
    np.testing.assert_allclose(t1, (tp - tm) / (2 * h), atol=1e-8)
    np.testing.assert_allclose(t2, (tp - 2 * t + tm) / h**2, atol=1e-3)


def test_four_blade_matrix_is_eqn_3_73():
    psi = 0.3
    c, s = math.cos(psi), math.sin(psi)
    expected = np.array([[1, c, s, -1], [1, -s, c, 1], [1, -c, -s, -1], [1, s, -c, 1]])
    assert mbc_labels(4) == ["0", "1c", "1s", "d"]
    np.testing.assert_allclose(blade_basis(psi, 4)[0], expected, atol=1e-15)


@pytest.fixture(scope="module")
def hover_four_blades():
    rotor = articulated(n_blades=4, hinge_offset=0.4, hinge_spring=2.0e4)
    trim = rotor.trim(collective=math.radians(10.0))
    return rotor, trim, rotor.linearize(trim, n_azimuth=16)


def test_hover_mbc_model_is_time_invariant(hover_four_blades):
    _, _, lin = hover_four_blades
    assert lin.periodic_content < 1e-8
    # The rotating-frame matrices themselves are periodic (so the check is not trivial).
    spread = np.max(np.abs(lin.A_rotating - lin.A_rotating.mean(axis=0)))
    assert spread > 1e-3 * np.max(np.abs(lin.A_rotating))


def test_hover_collective_cyclic_differential_decouple(hover_four_blades):
    rotor, _, lin = hover_four_blades
    model = lin.model
    groups = {
        "collective": ["beta_0", "beta_0_dot", "lambda_0"],
        "cyclic": ["beta_1c", "beta_1s", "beta_1c_dot", "beta_1s_dot", "lambda_s", "lambda_c"],
        "differential": ["beta_d", "beta_d_dot"],
    }
    a = model.A
    scale = np.max(np.abs(a))
    for name, members in groups.items():
        rows = model.state_index(members)
        others = [i for i in range(model.n_states) if i not in rows]
        assert np.max(np.abs(a[np.ix_(rows, others)])) < 1e-8 * scale, name
    b = model.B
    controls = model.input_index(["theta_0", "theta_1c", "theta_1s"])
    b_scale = np.max(np.abs(b[:, controls]))
    collective = model.state_index(groups["collective"])
    cyclic = model.state_index(groups["cyclic"])
    differential = model.state_index(groups["differential"])
    theta0, theta1c, theta1s = controls
    assert np.max(np.abs(b[cyclic + differential, theta0])) < 1e-8 * b_scale
    assert np.max(np.abs(b[collective + differential][:, [theta1c, theta1s]])) < 1e-8 * b_scale
    # The differential (reactionless) mode moves no inflow: its eigenvalues are those of one
    # blade in the rotating frame with the inflow frozen.
    diff = np.sort_complex(np.linalg.eigvals(a[np.ix_(differential, differential)]))
    blade = rotor.states.index("beta_1"), rotor.states.index("beta_dot_1")
    single = np.sort_complex(np.linalg.eigvals(lin.A_rotating[0][np.ix_(blade, blade)]))
    np.testing.assert_allclose(diff, single, rtol=1e-8)


def test_three_blade_hover_is_time_invariant():
    rotor = articulated(n_blades=3, hinge_offset=0.4)
    trim = rotor.trim(collective=math.radians(9.0))
    lin = rotor.linearize(trim, n_azimuth=12)
    assert lin.periodic_content < 1e-8
    assert lin.model.states[:3] == ("beta_0", "beta_1c", "beta_1s")
