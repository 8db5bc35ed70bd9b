"""Pitt-Peters inflow (Eqn. 2.133): momentum limit, time constant, wake-skew gains."""
import math

import casadi as ca
import numpy as np
import pytest
import scipy.optimize

from workbench.aircraft.inflow import (APPARENT_MASS, gain_matrix, hover_inflow,
                                       hover_time_constant, pitt_peters_residual)


def steady_inflow(forcing, mu_x=0.0, mu_y=0.0, direction=1, start=0.05):
    lam = ca.SX.sym("lam", 3)
    r = ca.Function("r", [lam], [pitt_peters_residual(ca.DM.zeros(3), lam, forcing, mu_x,
                                                      mu_y, 0.0, direction)])
    return scipy.optimize.fsolve(lambda v: np.array(r(v)).ravel(), [start, 0.0, 0.0],
                                 xtol=1e-14)


def test_hover_gain_matrix_and_momentum_inflow():
    np.testing.assert_allclose(np.array(gain_matrix(0.0, 0.0, 0.05, 0.05)),
                               np.diag([0.5, 2.0, 2.0]), atol=1e-15)
    ct = 0.006
    assert steady_inflow([ct, 0, 0])[0] == pytest.approx(math.sqrt(ct / 2), abs=1e-10)


def test_apparent_mass():
    np.testing.assert_allclose(np.diag(APPARENT_MASS),
                               [8 / (3 * math.pi), 16 / (45 * math.pi), 16 / (45 * math.pi)])


def test_time_constant_at_fixed_thrust():
    # Linearise the lambda_0 equation at fixed C_T: tau = (dr/dlambda_0') / (dr/dlambda_0).
    ct = 0.008
    lam0 = math.sqrt(ct / 2)
    rate, lam = ca.SX.sym("rate", 3), ca.SX.sym("lam", 3)
    r = pitt_peters_residual(rate, lam, [ct, 0, 0], 0.0, 0.0, 0.0)
    jac = ca.Function("j", [rate, lam], [ca.jacobian(r, rate), ca.jacobian(r, lam)])
    e, f = (np.array(m) for m in jac(np.zeros(3), [lam0, 0, 0]))
    tau = e[0, 0] / f[0, 0]
    assert tau == pytest.approx((8 / (3 * math.pi)) / (4 * lam0), rel=0.01)
    assert tau == pytest.approx(hover_time_constant(lam0), rel=1e-12)


@pytest.mark.parametrize("mu", [0.1, 0.3])
def test_forward_flight_longitudinal_gradient_is_pitt_peters_kappa(mu):
    # With thrust forcing only, lambda_c / lambda_0 = (15 pi / 32) tan(chi / 2) (the
    # Pitt-Peters/Coleman skewed-wake gradient, more downwash at the rear), lambda_s = 0.
    lam = steady_inflow([0.006, 0, 0], mu_x=mu)
    chi = math.atan2(mu, lam[0])
    assert lam[2] / lam[0] == pytest.approx(15 * math.pi / 32 * math.tan(chi / 2), rel=1e-9)
    assert abs(lam[1]) < 1e-12
    # Flying sideways to starboard skews the wake to port: for a counter-clockwise rotor port
    # is psi = 270 deg, so the gradient appears as negative lambda_s; clockwise: positive.
    side = steady_inflow([0.006, 0, 0], mu_y=mu)
    np.testing.assert_allclose(side, [lam[0], -lam[2], 0.0], atol=1e-12)
    side_cw = steady_inflow([0.006, 0, 0], mu_y=mu, direction=-1)
    np.testing.assert_allclose(side_cw, [lam[0], lam[2], 0.0], atol=1e-12)


def test_edgewise_limit_of_gain_matrix():
    # chi -> 90 deg (lambda -> 0): along-wind gradient gain 4 cos chi/(1 + cos chi) -> 0,
    # cross-wind 4/(1 + cos chi) -> 4, coupling 15 pi/64 tan(chi/2) -> 15 pi/64.
    mu, lam = 0.3, 1e-9
    v_t = math.hypot(mu, lam)
    gains = np.array(gain_matrix(mu, 0.0, lam, v_t))
    np.testing.assert_allclose(gains, [[0.5, 0, 15 * math.pi / 64], [0, 4, 0],
                                       [15 * math.pi / 64, 0, 0]], atol=1e-7)


@pytest.mark.parametrize("mu", [0.0, 0.1, 0.3])
def test_negative_thrust_is_the_mirror_image_of_positive(mu):
    """A rotor with thrust -C_T is the mirror image in the disk plane of one with +C_T: the
    flow through the disk, the freestream and the first moments all change sign, the advance
    ratio does not, so the Pitt-Peters residual is odd, r(-lambda, -F, -lambda_f) =
    -r(lambda, F, lambda_f), and the steady solution flips sign; in hover it is momentum
    theory's lambda_0 = -sqrt(-C_T/2) (2 |lambda| lambda = C_T)."""
    rng = np.random.default_rng(0)
    for _ in range(3):
        lam = np.array([0.02, 0.0, 0.0]) + 0.01 * rng.standard_normal(3)
        forcing, rate = 0.004 * rng.standard_normal(3), 0.01 * rng.standard_normal(3)
        lambda_f = 0.005 * rng.standard_normal()
        plus = np.array(pitt_peters_residual(rate, lam, forcing, mu, 0.02, lambda_f)).ravel()
        minus = np.array(pitt_peters_residual(-rate, -lam, -forcing, mu, 0.02,
                                              -lambda_f)).ravel()
        np.testing.assert_allclose(minus, -plus, rtol=1e-12, atol=1e-15)
    ct = 0.006
    up, down = steady_inflow([ct, 0.001, 0.0005], mu), steady_inflow([-ct, -0.001, -0.0005], mu, start=-0.05)
    np.testing.assert_allclose(down, -up, rtol=1e-9, atol=1e-12)
    if mu == 0.0:
        assert down[0] == pytest.approx(-math.sqrt(ct / 2), abs=1e-10)
        assert hover_inflow(-ct) == pytest.approx(down[0], abs=1e-10)
