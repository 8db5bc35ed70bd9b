"""Step responses of :mod:`workbench.lti.time_response` against closed forms and python-control."""
import control
import numpy as np
import pytest

from workbench.lti import LinearModel
from workbench.lti.time_response import step_response


def test_step_response_first_order_and_python_control():
    """Exact first-order step, an exact input delay, and python-control's ``forced_response`` on a
    lightly damped mode with feedthrough (ZOH of a step is exact, so only roundoff differs)."""
    T = 0.7
    m = LinearModel([[-1.0 / T]], [[1.0 / T]], [[1.0]], name="lag")
    t = np.linspace(0.0, 5.0, 501)
    y = step_response(m, t)[:, 0]
    np.testing.assert_allclose(y, 1.0 - np.exp(-t / T), atol=1e-12)
    # a delay shifts the step exactly
    yd = step_response(m, t, delay=0.3)[:, 0]
    np.testing.assert_allclose(yd, np.where(t >= 0.3, 1.0 - np.exp(-(t - 0.3) / T), 0.0), atol=1e-9)
    # a lightly damped second-order mode with feedthrough against python-control
    A = np.array([[0.0, 1.0], [-16.6 ** 2, -2 * 0.05 * 16.6]])
    B = np.array([[0.0], [1.0]])
    C = np.array([[1.0, 0.0], [0.0, 1.0]])
    D = np.array([[0.0], [0.5]])
    m2 = LinearModel(A, B, C, D, inputs=["u"], outputs=["x", "xdot"])
    t = np.linspace(0.0, 3.0, 3001)
    y2 = step_response(m2, t, "u", ["x", "xdot"], amplitude=2.0)
    ref = control.forced_response(control.ss(A, B, C, D), t, 2.0 * np.ones_like(t)).outputs
    np.testing.assert_allclose(y2.T, ref, atol=1e-6 * np.max(np.abs(ref)))
    with pytest.raises(ValueError):
        step_response(m, np.array([0.0, 0.1, 0.3]))
