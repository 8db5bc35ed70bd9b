"""Every spec's exact derivative of the normalized value against central finite differences
(within 1e-5 relative), on an independent toy Analysis with analytic gain derivatives."""
import numpy as np
import pytest

from workbench.control.analysis import Analysis, Response
from workbench.specs import list_specs

from tests.support.spec_cases import CASES, make
from tests.support.toy_analysis import LATDIR_GAINS, ToyAnalysis, central_difference, latdir_toy, siso_toy

@pytest.fixture(scope="module")
def analysis():
    return ToyAnalysis(latdir_toy(), LATDIR_GAINS.copy())


def test_toy_is_an_analysis(analysis):
    assert isinstance(analysis, Analysis)


def test_every_registered_spec_is_covered():
    assert {c[0] for c in CASES} == set(list_specs())


@pytest.mark.parametrize("name,axis,params", CASES, ids=[f"{c[0]}.{c[1]}.{i}" for i, c in enumerate(CASES)])
def test_exact_gradient_matches_central_differences(analysis, name, axis, params):
    spec = make(name, axis, params)
    res = spec.evaluate(analysis, gradient=True)
    assert res.gradient_method == "exact"
    assert res.gradient.shape == (len(analysis.gain_names),)
    fd = central_difference(spec, analysis)
    scale = np.max(np.abs(fd))
    assert scale > 0, "the test point must make the spec depend on the gains"
    np.testing.assert_allclose(res.gradient, fd, rtol=0, atol=1e-5 * scale)


def test_finite_difference_fallback_is_explicit(analysis):
    spec = make("DstBwG1", "roll", {})
    exact = spec.evaluate(analysis, gradient=True)
    spec.exact_gradient = False
    fallback = spec.evaluate(analysis, gradient=True)
    assert fallback.gradient_method == "finite-difference"
    np.testing.assert_allclose(fallback.gradient, exact.gradient, rtol=0,
                               atol=1e-5 * np.max(np.abs(exact.gradient)))


class NoGradientAnalysis:
    """An analysis whose paths carry no derivative: specs must fall back, and say so."""

    def __init__(self, inner):
        self.inner = inner
        self.gain_names, self.gains = inner.gain_names, inner.gains

    def with_gains(self, g):
        return NoGradientAnalysis(self.inner.with_gains(g))

    def response(self, kind, axis, w, gradient=False):
        r = self.inner.response(kind, axis, w, False)
        return Response(r.w, r.value, None, r.name)

    def closed_loop_matrix(self, gradient=False):
        return self.inner.closed_loop_matrix(gradient)

    def axes(self):
        return self.inner.axes()


def test_path_without_gradient_falls_back(analysis):
    spec = make("StbMgG1", "roll", {})
    res = spec.evaluate(NoGradientAnalysis(analysis), gradient=True)
    assert res.gradient_method == "finite-difference"
    exact = spec.evaluate(analysis, gradient=True).gradient
    np.testing.assert_allclose(res.gradient, exact, rtol=0, atol=1e-5 * np.max(np.abs(exact)))


def test_toy_paths_against_closed_form():
    """The SISO toy: plant 5/(s(s+5)), PI on phi: L = (K + Ki/s) 5/(s(s+5)); S = 1/(1+L)."""
    a = siso_toy(K=2.0, Ki=0.8)
    w = np.geomspace(0.1, 10, 7)
    s = 1j * w
    L = (2.0 + 0.8 / s) * 5.0 / (s * (s + 5.0))
    np.testing.assert_allclose(a.response("broken", "roll", w).value, L, rtol=1e-12)
    np.testing.assert_allclose(a.response("disturbance", "roll", w).value, 1 / (1 + L), rtol=1e-12)
    np.testing.assert_allclose(a.response("command", "roll", w).value, L / (1 + L), rtol=1e-12)
    dL = np.stack([5.0 / (s * (s + 5.0)), 5.0 / (s * s * (s + 5.0))], axis=1)
    np.testing.assert_allclose(a.response("broken", "roll", w, gradient=True).gradient, dL, rtol=1e-12)
    dS = -dL / (1 + L)[:, None] ** 2
    np.testing.assert_allclose(a.response("disturbance", "roll", w, gradient=True).gradient, dS, rtol=1e-10)
