"""The closed loop reduced to the plant inputs (workbench.control.actuator_loop) against the
LFT it replaces: the closed form ``T = S11 + S12 Gamma (I - S22 Gamma)^-1 S21`` with its
outer-product gain derivative, on random blocks (gain graphs of depth 1-3) and on every path of
the shipped designs (the ``m x m`` form of GainLFT), plus the structural pattern it relies on."""
from pathlib import Path

import numpy as np
import pytest

from workbench.control.actuator_loop import ActuatorLoop, GainGraph, gain_graph_depth, transfer_pattern
from workbench.control.analysis import PATH_KINDS
from workbench.control.closed_loop import DesignAnalysis, GainLFT
from workbench.design import load_design
from workbench.lti.linear_model import LinearModel

W = np.logspace(-2, 2, 90)
#: Both forms are backward-stable evaluations of the same LFT; they differ by roundoff times the
#: conditioning of the loop (return differences of these designs reach ~1e3 near crossover), far
#: below this bound and far above eps.
FORM_RTOL = 1e-9


class _RandomGrid:
    """Random controller and plant blocks with a gain graph of given depth (duck type of
    GridResponses), and the same system as Sigma blocks for the closed form."""

    def __init__(self, depth, rng, nw=7, n_e=3, m=6, n_y=4, n_u=2, n_o=3):
        pattern = np.zeros((m, m), dtype=bool)
        for k in range(1, depth):                   # a chain 0 -> 1 -> ... -> depth-1
            pattern[k, k - 1] = True
        if depth > 1:
            pattern[m - 1, 0] = True                # and one more edge off the chain
        self.graph = GainGraph.from_pattern(pattern)
        c = lambda *shape: rng.standard_normal((nw,) + shape) + 1j * rng.standard_normal((nw,) + shape)
        self.z_v = c(m, m) * pattern[None]
        self.z_y, self.u_v, self.u_y, self.plant = 0.3 * c(m, n_y), 0.3 * c(n_u, m), 0.1 * c(n_u, n_y), 0.3 * c(n_y, n_u)
        self.zv = np.ascontiguousarray(self.z_v[:, self.graph.rows][:, :, self.graph.cols])
        self.o_e, self.o_v, self.o_y, self.z_e, self.u_e = c(n_o, n_e), c(n_o, m), c(n_o, n_y), c(m, n_e), c(n_u, n_e)

    def output_row(self, o):
        return self.o_v[:, o], self.o_y[:, o]

    def input_column(self, i):
        return self.z_e[:, :, i:i + 1], self.u_e[:, :, i:i + 1]

    def direct(self, o, i):
        return self.o_e[:, o, i]

    def sigma(self):
        """Sigma blocks by closing the plant loop with a dense solve."""
        n_u = self.plant.shape[2]
        Lp = np.eye(n_u)[None] - self.u_y @ self.plant
        right = np.linalg.solve(Lp, np.concatenate([self.u_e, self.u_v], axis=2))
        top = np.concatenate([np.concatenate([self.o_e, self.o_v], 2), np.concatenate([self.z_e, self.z_v], 2)], 1)
        sig = top + np.concatenate([self.o_y, self.z_y], 1) @ self.plant @ right
        n_o, n_e = self.o_e.shape[1:]
        return sig[:, :n_o, :n_e], sig[:, :n_o, n_e:], sig[:, n_o:, :n_e], sig[:, n_o:, n_e:]


@pytest.mark.parametrize("depth", [1, 2, 3])
def test_actuator_loop_equals_the_lft_closed_form(depth):
    """Value and d/dgamma of every transfer equal the dense LFT and its outer-product derivative
    P[:, m] Q[m, :], for gain graphs with chains of length 1 to 3."""
    rng = np.random.default_rng(depth)
    grid = _RandomGrid(depth, rng)
    assert grid.graph.depth == depth
    gamma = rng.standard_normal(grid.z_v.shape[1])
    S11, S12, S21, S22 = grid.sigma()
    m = len(gamma)
    G = np.diag(gamma)
    X = np.linalg.inv(np.eye(m)[None] - S22 @ G)
    T = S11 + S12 @ G @ X @ S21
    P = S12 @ np.linalg.inv(np.eye(m)[None] - G @ S22)
    Q = X @ S21
    loop = ActuatorLoop(grid, gamma)
    for o in range(S11.shape[1]):
        for i in range(S11.shape[2]):
            value, d_gamma = loop.transfer(o, i, gradient=True)
            np.testing.assert_allclose(value, T[:, o, i], rtol=1e-12, atol=1e-12 * np.abs(T).max())
            want = P[:, o, :] * Q[:, :, i]
            np.testing.assert_allclose(d_gamma, want, rtol=1e-11, atol=1e-12 * np.abs(want).max())


def test_transfer_pattern_marks_exactly_the_zero_transfers():
    """A False entry of the structural pattern is an exactly zero response, a True entry a
    non-zero one (random sparse model, two decoupled chains and a feedthrough)."""
    A = np.diag([-1.0, -2.0, -3.0, -4.0])
    A[1, 0] = 1.0                      # state 0 -> state 1; states 2, 3 separate
    B = np.zeros((4, 3))
    B[0, 0], B[2, 1] = 1.0, 1.0
    C = np.zeros((3, 4))
    C[0, 1], C[1, 3], C[2, 2] = 1.0, 1.0, 1.0
    D = np.zeros((3, 3))
    D[1, 2] = 0.5
    model = LinearModel(A, B, C, D, states=[f"x{k}" for k in range(4)], inputs=["a", "b", "c"],
                        outputs=["p", "q", "r"])
    pattern = transfer_pattern(model)
    H = model.freqresp([0.7, 3.0])
    assert np.array_equal(pattern, np.any(H != 0, axis=0))
    assert pattern[0, 0] and pattern[2, 1] and pattern[1, 2] and not pattern[1, 0]


def test_gain_graph_depth_is_the_nilpotency_index():
    """``(N Gamma)^d = 0`` first at the returned ``d``; a cycle gives None."""
    chain = np.zeros((4, 4), dtype=bool)
    chain[1, 0] = chain[2, 1] = True
    assert gain_graph_depth(chain) == 3
    assert gain_graph_depth(np.zeros((3, 3), dtype=bool)) == 1
    cycle = chain.copy()
    cycle[0, 2] = True
    assert gain_graph_depth(cycle) is None


def _design_paths(arch):
    for axis in arch.axes():
        for kind in PATH_KINDS:
            if kind != "turbulence_strain":
                yield kind, axis
    for strain in arch.strain_outputs:
        yield "turbulence_strain", strain


@pytest.mark.parametrize("design", ["heave", "latdir"])
def test_every_path_equals_the_gain_loop_form(design, request):
    """Every analysis path of the design (value and exact gain gradient, at gains off the
    initial ones) is the same in the actuator form and in the m x m gain-loop form."""
    _, arch = request.getfixturevalue(design)
    assert arch.lft.frequency_form == "actuator"
    other = GainLFT(arch.lft.interconnection, arch.lft.uses, arch.gain_table, frequency_form="gain")
    gains = np.asarray(arch.initial_gains) * 1.05
    reduced, general = DesignAnalysis(arch, gains), DesignAnalysis(arch, gains, other)
    checked = 0
    for kind, axis in _design_paths(arch):
        try:
            want = general.response(kind, axis, W, gradient=True)
        except Exception:                       # a path this design lacks (no command model ...)
            continue
        got = reduced.response(kind, axis, W, gradient=True)
        scale = np.abs(want.value).max()
        np.testing.assert_allclose(got.value, want.value, rtol=FORM_RTOL, atol=FORM_RTOL * scale)
        np.testing.assert_allclose(got.gradient, want.gradient, rtol=FORM_RTOL,
                                   atol=FORM_RTOL * max(np.abs(want.gradient).max(), 1e-300))
        checked += 1
    assert checked >= 8


@pytest.mark.slow
def test_full_order_paths_equal_the_gain_loop_form():
    """The same on the 63-state LCTR2 design (23 gain uses, 5 plant inputs)."""
    design = load_design(Path(__file__).resolve().parents[2] / "designs" / "lctr_acah_full.yaml")
    arch = design.architecture
    other = GainLFT(arch.lft.interconnection, arch.lft.uses, arch.gain_table, frequency_form="gain")
    gains = np.asarray(arch.initial_gains) * 1.05
    reduced, general = DesignAnalysis(arch, gains), DesignAnalysis(arch, gains, other)
    for kind, axis in _design_paths(arch):
        try:
            want = general.response(kind, axis, W, gradient=True)
        except Exception:
            continue
        got = reduced.response(kind, axis, W, gradient=True)
        np.testing.assert_allclose(got.value, want.value, rtol=FORM_RTOL, atol=FORM_RTOL * np.abs(want.value).max())
        np.testing.assert_allclose(got.gradient, want.gradient, rtol=FORM_RTOL,
                                   atol=FORM_RTOL * max(np.abs(want.gradient).max(), 1e-300))


@pytest.mark.parametrize("design", ["heave", "latdir"])
def test_frequency_derivative_equals_central_differences(design, request):
    """``Response.d_w`` (forward mode through the loop) equals a central difference of the
    value in frequency, ``h = 1e-6 w`` (truncation (h/width)^2 and roundoff eps/h, both below
    1e-7 relative for these designs' damping), on every path, and the batched value and gain
    gradient equal those of the per-grid path."""
    _, arch = request.getfixturevalue(design)
    an = arch.evaluate(np.asarray(arch.initial_gains) * 0.97)
    w = np.array([0.23, 1.3, 4.1, 17.0])
    h = 1e-6 * w
    checked = 0
    for kind, axis in _design_paths(arch):
        try:
            got = an.response(kind, axis, w, gradient=True, frequency_derivative=True)
        except Exception:
            continue
        plain = an.response(kind, axis, w, gradient=True)
        fd = (an.response(kind, axis, w + h).value - an.response(kind, axis, w - h).value) / (2 * h)
        scale = np.abs(plain.value).max() / w
        np.testing.assert_allclose(got.d_w, fd, rtol=1e-6, atol=1e-7 * scale.max())
        np.testing.assert_allclose(got.value, plain.value, rtol=1e-12, atol=1e-14 * np.abs(plain.value).max())
        np.testing.assert_allclose(got.gradient, plain.gradient, rtol=1e-12,
                                   atol=1e-14 * max(np.abs(plain.gradient).max(), 1e-300))
        checked += 1
    assert checked >= 8
