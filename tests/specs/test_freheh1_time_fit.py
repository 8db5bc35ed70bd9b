"""FreHeH1 with the ADS-33E time-domain fit (``fit: time``): the first-order step fit against
closed-form step responses, its implicit-function gradient against re-fitting, the closed-loop
step response against python-control, and the spec gradient against central differences."""
import control
import numpy as np
import pytest

from workbench.design import load_design
from workbench.specs.loes import FreHeH1, closed_loop_step, first_order_step_fit
from workbench.design.spec_sets import repo_root

T_GRID = np.linspace(0.0, 5.0, 501)


def first_order_delay_step(K, T, tau, t=T_GRID):
    """Closed form: K (1 - exp(-(t - tau)/T)) after the delay, 0 before."""
    return np.where(t > tau, K * (1 - np.exp(-(t - tau) / T)), 0.0)


def test_exact_first_order_step_is_recovered():
    fit = first_order_step_fit(T_GRID, first_order_delay_step(9.5, 0.76, 0.123))
    assert fit["gain"] == pytest.approx(9.5, rel=1e-9)
    assert fit["time_constant"] == pytest.approx(0.76, rel=1e-9)
    assert fit["delay"] == pytest.approx(0.123, abs=1e-9)
    assert fit["cost"] < 1e-9


def _second_order_step(g):
    """A response that is not first order (so the residual curvature matters): the step of
    10 wn^2/(s^2 + 2 0.6 wn s + wn^2) with wn = 3 + g (python-control)."""
    wn = 3.0 + g
    sys = control.tf([10 * wn ** 2], [1, 1.2 * wn, wn ** 2])
    return control.step_response(sys, T_GRID).outputs


def test_implicit_gradient_matches_refitting():
    g0, h = 0.2, 1e-5
    y = _second_order_step(g0)
    dy = ((_second_order_step(g0 + h) - _second_order_step(g0 - h)) / (2 * h))[:, None]
    fit = first_order_step_fit(T_GRID, y, dy)
    assert fit["cost"] > 1e-2            # genuinely not first order
    plus, minus = first_order_step_fit(T_GRID, _second_order_step(g0 + h)), first_order_step_fit(
        T_GRID, _second_order_step(g0 - h))
    for key in ("gain", "time_constant", "delay"):
        fd = (plus[key] - minus[key]) / (2 * h)
        assert fit[f"{key}_gradient"][0] == pytest.approx(fd, rel=1e-5, abs=1e-8)


@pytest.fixture(scope="module")
def heave():
    arch = load_design(repo_root() / "designs" / "lctr_hover_heave.yaml").architecture
    return arch.evaluate(np.array([0.45, -0.03]))


def test_closed_loop_step_matches_python_control(heave):
    y, _ = closed_loop_step(heave, "heave", T_GRID)
    model = heave.closed_loop().select(inputs=["heave/stick"], outputs=["heave/response"])
    ref = control.step_response(model.to_control(), T_GRID).outputs
    np.testing.assert_allclose(y, np.ravel(ref), rtol=0, atol=1e-8 * np.max(np.abs(ref)))


def test_time_fit_spec_gradient_matches_central_differences(heave):
    spec = FreHeH1("heave", fit="time")
    res = spec.evaluate(heave, gradient=True)
    assert 0.0 < res.raw["delay"] < 0.3 and 0.3 < res.raw["time_constant"] < 1.5
    fd = np.zeros(2)
    for k in range(2):
        h = 1e-6 * max(1.0, abs(heave.gains[k]))
        gp, gm = heave.gains.copy(), heave.gains.copy()
        gp[k] += h
        gm[k] -= h
        fd[k] = (spec.evaluate(heave.with_gains(gp)).normalized - spec.evaluate(heave.with_gains(gm)).normalized) / (2 * h)
    np.testing.assert_allclose(res.gradient, fd, rtol=1e-4, atol=1e-6 * np.max(np.abs(fd)))


def test_frequency_fit_stays_the_default():
    assert FreHeH1("heave").params["fit"] == "frequency"
    assert "assumed" in FreHeH1.parameters["fit"].provenance
