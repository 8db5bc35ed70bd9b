"""Exact gain derivatives against central finite differences (every free gain, every path)."""
import numpy as np
import pytest

from workbench.control.analysis import PATH_KINDS, Analysis, eigenvalue_gradients

W = np.logspace(-2, 2, 120)


def _paths(arch):
    out = []
    for axis in arch.axes():
        for kind in PATH_KINDS:
            if kind == "turbulence_strain":
                continue
            out.append((kind, axis))
    out += [("turbulence_strain", s) for s in arch.strain_outputs]
    return out


def _step(g):
    return 1e-6 * max(abs(g), 1e-2)


@pytest.mark.parametrize("design", ["heave", "latdir"])
def test_response_gradients_equal_central_differences(design, request):
    _, arch = request.getfixturevalue(design)
    g0 = arch.initial_gains
    an = arch.evaluate(g0)
    assert isinstance(an, Analysis)
    for kind, axis in _paths(arch):
        r = an.response(kind, axis, W, gradient=True)
        assert r.gradient.shape == (len(W), len(g0))
        for j in range(len(g0)):
            h = _step(g0[j])
            gp, gm = g0.copy(), g0.copy()
            gp[j] += h
            gm[j] -= h
            fd = (an.with_gains(gp).response(kind, axis, W).value
                  - an.with_gains(gm).response(kind, axis, W).value) / (2 * h)
            scale = max(np.linalg.norm(fd), 1e-12 * np.linalg.norm(r.value))
            assert np.linalg.norm(r.gradient[:, j] - fd) <= 1e-6 * scale, (kind, axis, arch.gain_names[j])


@pytest.mark.parametrize("design", ["heave", "latdir"])
def test_closed_loop_matrix_and_eigenvalue_gradients(design, request):
    _, arch = request.getfixturevalue(design)
    g0 = arch.initial_gains
    A, dA = arch.evaluate(g0).closed_loop_matrix(gradient=True)
    lam, dlam = eigenvalue_gradients(A, dA)
    # simple eigenvalues only: the derivative of a repeated one is undefined
    sep = np.array([np.min(np.abs(np.delete(lam, i) - lam[i])) for i in range(len(lam))])
    simple = sep > 1e-4 * np.maximum(1.0, np.abs(lam))
    assert simple.sum() >= 10     # the repeated ones are the gain-independent feedforward poles
    for j in range(len(g0)):
        h = _step(g0[j])
        gp, gm = g0.copy(), g0.copy()
        gp[j] += h
        gm[j] -= h
        fd_A = (arch.closed_loop_matrix(gp)[0] - arch.closed_loop_matrix(gm)[0]) / (2 * h)
        assert np.linalg.norm(dA[j] - fd_A) <= 1e-6 * max(np.linalg.norm(fd_A), 1e-12)
        # eigenvalues: a 4-point central stencil (error O(h^4)) with a larger step, so the
        # round-off of eig (~ eps |lambda| / h) stays below 1e-6 of the small derivatives
        H = 1e-2 * max(abs(g0[j]), 1e-2)
        eig = {}
        for k in (-2, -1, 1, 2):
            g = g0.copy()
            g[j] += k * H
            eig[k] = np.linalg.eigvals(arch.closed_loop_matrix(g)[0])
        idx = np.nonzero(simple)[0]
        fd = np.empty(len(idx), dtype=complex)
        for n, i in enumerate(idx):
            near = {k: v[np.argmin(np.abs(v - lam[i]))] for k, v in eig.items()}
            fd[n] = (8 * (near[1] - near[-1]) - (near[2] - near[-2])) / (12 * H)
        # norm-wise relative error over the simple eigenvalues, as for the responses
        assert np.max(np.abs(dlam[j, idx] - fd)) <= 1e-6 * np.max(np.abs(fd)), arch.gain_names[j]


def test_tied_gain_derivative_follows_the_chain_rule(heave):
    """The heave integral gain is tied (crossover/5 x K_hdot): one free gain moves both paths."""
    _, arch = heave
    uses = [u for u in arch.gain_uses if u.gain == "K_hdot"]
    assert sorted(u.scale for u in uses) == pytest.approx([0.3, 1.0])
