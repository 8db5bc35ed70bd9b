"""Frequency response: agreement with python-control and with a dense solve, including defective
and badly conditioned state matrices where an eigendecomposition cannot be trusted."""
import control
import numpy as np
import pytest

from workbench.lti import FrequencyResponder, LinearModel, frequency_response

W = np.logspace(-2, 3, 500)


def _flexible_plant(n_modes=49, seed=0):
    """A 100-state, 4x4 plant: 2 rigid lags plus lightly damped structural modes in pairs."""
    rng = np.random.default_rng(seed)
    blocks = [np.array([[-0.5]]), np.array([[-2.0]])]
    for k in range(n_modes):
        wn, zeta = 2.0 + 1.5 * k, 0.005 + 0.05 * rng.random()
        blocks.append(np.array([[0.0, 1.0], [-wn ** 2, -2 * zeta * wn]]))
    from scipy.linalg import block_diag

    A = block_diag(*blocks)
    T = np.eye(A.shape[0]) + 0.05 * rng.standard_normal(A.shape)   # mild coupling of the modes
    A = T @ A @ np.linalg.inv(T)
    n = A.shape[0]
    return LinearModel(A, rng.standard_normal((n, 4)), rng.standard_normal((4, n)), np.zeros((4, 4)))


def _reference(model, w):
    resp = control.frequency_response(model.to_control(), w)
    return np.moveaxis(np.asarray(resp.complex).reshape(model.n_outputs, model.n_inputs, -1), -1, 0)


def test_100_state_flexible_plant_agrees_with_python_control():
    model = _flexible_plant()
    assert model.n_states == 100
    got = model.freqresp(W)
    ref = _reference(model, W)
    rel = np.max(np.abs(got - ref) / np.maximum(np.abs(ref), 1e-12 * np.max(np.abs(ref))))
    assert rel < 1e-9


@pytest.mark.parametrize("method", ["modal", "schur", "direct"])
def test_every_method_agrees_on_a_well_conditioned_model(method):
    model = _flexible_plant(10, seed=3)
    ref = _reference(model, W)
    got = frequency_response(model.A, model.B, model.C, model.D, W, method=method)
    assert np.max(np.abs(got - ref)) / np.max(np.abs(ref)) < 1e-10


def test_jordan_block_falls_back_to_schur_and_matches_closed_form():
    # A = [[-1, 1], [0, -1]] (defective): C (sI-A)^-1 B with B = e2, C = e1 is 1/(s+1)^2
    A = np.array([[-1.0, 1.0, 0.0], [0.0, -1.0, 1.0], [0.0, 0.0, -1.0]])
    B = np.array([[0.0], [0.0], [1.0]])
    C = np.array([[1.0, 0.0, 0.0]])
    resp = FrequencyResponder(A, B, C, np.zeros((1, 1)))
    assert resp.method == "schur"
    s = 1j * W
    np.testing.assert_allclose(resp.evaluate(W)[:, 0, 0], 1.0 / (s + 1.0) ** 3, rtol=1e-12)


def test_symmetric_left_right_wing_modes_repeated_eigenvalues():
    # two identical wing modes (left and right) coupled only through the inputs: a repeated,
    # non-defective eigenvalue pair; the response is the sum of two identical oscillators
    wn, zeta = 16.6, 0.02
    osc = np.array([[0.0, 1.0], [-wn ** 2, -2 * zeta * wn]])
    A = np.kron(np.eye(2), osc)
    B = np.array([[0.0], [1.0], [0.0], [1.0]])
    C = np.array([[1.0, 0.0, 1.0, 0.0]])
    got = LinearModel(A, B, C).freqresp(W)[:, 0, 0]
    s = 1j * W
    np.testing.assert_allclose(got, 2.0 / (s ** 2 + 2 * zeta * wn * s + wn ** 2), rtol=1e-11)


def test_badly_conditioned_eigenvectors_use_schur():
    # nearly defective: two eigenvalues 1e-9 apart with almost parallel eigenvectors
    A = np.array([[-1.0, 1.0], [0.0, -1.0 - 1e-9]])
    resp = FrequencyResponder(A, np.array([[0.0], [1.0]]), np.array([[1.0, 0.0]]), np.zeros((1, 1)))
    assert resp.method == "schur"
    s = 1j * W
    np.testing.assert_allclose(resp.evaluate(W)[:, 0, 0], 1.0 / ((s + 1.0) * (s + 1.0 + 1e-9)), rtol=1e-9)


def test_static_model():
    m = LinearModel(np.zeros((0, 0)), np.zeros((0, 2)), np.zeros((1, 0)), np.array([[1.0, 2.0]]))
    np.testing.assert_array_equal(m.freqresp([1.0, 2.0])[:, 0, :], [[1.0, 2.0], [1.0, 2.0]])


def test_decoupled_blocks_mix_modal_and_schur():
    # a critically damped (defective) command model (s+1)^-2 beside a lightly damped mode:
    # the defective block takes the Schur path, the mode the modal one; the sum is exact
    from scipy.linalg import block_diag

    jordan = np.array([[-1.0, 1.0], [0.0, -1.0]])
    mode = np.array([[0.0, 1.0], [-16.6 ** 2, -2 * 0.02 * 16.6]])
    A = block_diag(jordan, mode)
    B = np.array([[0.0], [1.0], [0.0], [1.0]])
    C = np.array([[1.0, 0.0, 1.0, 0.0]])
    resp = FrequencyResponder(A, B, C, np.zeros((1, 1)))
    assert resp.method == "modal+schur"
    s = 1j * W
    want = 1.0 / (s + 1.0) ** 2 + 1.0 / (s ** 2 + 2 * 0.02 * 16.6 * s + 16.6 ** 2)
    np.testing.assert_allclose(resp.evaluate(W)[:, 0, 0], want, rtol=1e-11)


def test_controller_of_independent_filters_reaches_only_its_own_channels():
    """A controller-like model of independent filters (first-order lags, a lightly damped
    notch-like mode, a defective critically damped block), each seeing one input and driving one
    output, with feedthrough elsewhere: the modal residue table and the Schur blocks restricted
    to the channels they reach must give python-control's response, with the unreached entries
    exactly the feedthrough (zero or D), at single frequencies as on a grid."""
    from scipy.linalg import block_diag

    lag1, lag2 = np.array([[-3.0]]), np.array([[-0.7]])
    mode = np.array([[0.0, 1.0], [-12.0 ** 2, -2 * 0.03 * 12.0]])
    jordan = np.array([[-2.0, 1.0], [0.0, -2.0]])
    A = block_diag(lag1, mode, jordan, lag2)
    n, p, m = A.shape[0], 5, 4
    B = np.zeros((n, m))
    C = np.zeros((p, n))
    B[0, 2], C[4, 0] = 3.0, 1.0            # lag1: input 2 -> output 4
    B[2, 0], C[1, 1] = 1.0, 50.0           # mode: input 0 -> output 1
    B[4, 3], C[0, 3] = 1.0, 4.0            # jordan: input 3 -> output 0
    B[5, 2], C[2, 5] = 2.0, -1.0           # lag2: input 2 -> output 2
    D = np.zeros((p, m))
    D[3, 1], D[1, 0] = 1.5, -0.25
    model = LinearModel(A, B, C, D)
    resp = FrequencyResponder(A, B, C, D)
    assert resp.method == "modal+schur"
    reached = np.zeros((p, m), dtype=bool)
    reached[4, 2] = reached[1, 0] = reached[0, 3] = reached[2, 2] = True
    for w in (W, np.array([12.0]), np.array([0.3, 7.0])):
        got = resp.evaluate(w)
        np.testing.assert_allclose(got, _reference(model, w), rtol=1e-11, atol=1e-13)
        np.testing.assert_array_equal(got[:, ~reached], np.broadcast_to(D[~reached], (len(w), (~reached).sum())))


@pytest.mark.parametrize("method", ["auto", "modal", "schur", "direct"])
def test_frequency_derivative_and_sub_blocks(method):
    """``dG/dw`` of every method equals the closed form ``-j C (jwI - A)^-2 B`` (dense solves);
    a sub-block (rows, cols) equals that block of the whole response, with its derivative."""
    model = _flexible_plant(6, seed=5)
    if method == "schur":         # a defective Jordan block keeps one part on the Schur path
        from scipy.linalg import block_diag

        A = block_diag(model.A, np.array([[-1.0, 1.0], [0.0, -1.0]]))
        model = LinearModel(A, np.vstack([model.B, np.ones((2, 4))]), np.hstack([model.C, np.ones((4, 2))]),
                            model.D)
    resp = FrequencyResponder(model.A, model.B, model.C, model.D, method)
    w = np.array([0.05, 1.7, 9.0, 40.0])
    G, dG = resp.evaluate(w, derivative=True)
    n = model.n_states
    for k, wk in enumerate(w):
        X = np.linalg.solve(1j * wk * np.eye(n) - model.A, model.B)
        np.testing.assert_allclose(G[k], model.C @ X + model.D, rtol=1e-9, atol=1e-12 * np.abs(G[k]).max())
        want = -1j * model.C @ np.linalg.solve(1j * wk * np.eye(n) - model.A, X)
        np.testing.assert_allclose(dG[k], want, rtol=1e-8, atol=1e-11 * np.abs(want).max())
    rows, cols = np.array([3, 0]), np.array([2])
    Gb, dGb = resp.evaluate(w, rows, cols, derivative=True)
    np.testing.assert_allclose(Gb, G[:, rows][:, :, cols], rtol=1e-13, atol=1e-15 * np.abs(G).max())
    np.testing.assert_allclose(dGb, dG[:, rows][:, :, cols], rtol=1e-13, atol=1e-15 * np.abs(dG).max())
    np.testing.assert_array_equal(resp.evaluate(w, rows, cols), Gb)
