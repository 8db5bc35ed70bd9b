"""The saturating actuator of the nonlinear loop against the linear simulation's exact stepping.

Contract: :func:`limited_actuator_rates` (a switched right-hand side, integrated here by CVODES)
and :class:`SaturatingSystem` (exact per-mode discretisation, switches at step boundaries) model
the same limited servo. A command sequence that drives the 8 Hz actuator into its 100 in/s rate
limit, then its 10 in position stop and back out, gives the same position history to 3e-3 in: the
sum of the linear stepping's switch error (``|r'| h^2 / 2`` = 1e-3 in per switch at h = 1e-4 s
with ``|r'| <= 2e5 in/s^2``) and the stop's rate bleed (``STOP_TIME_CONSTANT`` 1 ms times the
100 in/s it stops from gives at most 0.1 in of rate-time, which the held position does not see).
The smooth limits (``width`` > 0) approach the same history as the width shrinks.
"""
import casadi as ca
import numpy as np

from workbench.simulation.nonlinear_simulation import limited_actuator_rates
from workbench.simulation.saturating_system import LimitedActuator, SaturatingSystem

W, ZETA, P_LIM, R_LIM = 2 * np.pi * 8.0, 0.7, 10.0, 100.0


def command(t):
    """20 in at 0 (rate limit, then the stop), back to -3 in at 0.5 s (out of the stop), 0 at 0.8 s."""
    return np.where(t < 0.5, 20.0, np.where(t < 0.8, -3.0, 0.0))


def test_switched_actuator_follows_the_exact_stepping():
    h, T = 1e-4, 1.2
    t = np.arange(int(round(T / h)) + 1) * h
    system = SaturatingSystem([[0.0, 1.0], [-W ** 2, -2 * ZETA * W]], [[0.0], [W ** 2]],
                              [LimitedActuator("a", 0, 1, P_LIM, R_LIM)], h, held_inputs=[0])
    X, modes = system.advance(np.zeros(2), command(t)[:, None])
    x, c = ca.SX.sym("x", 2), ca.SX.sym("c")
    ode = limited_actuator_rates(x[0], x[1], c, W, ZETA, P_LIM, R_LIM)
    grid = t[::100]
    p = np.zeros((grid.size, 2))
    for k in range(grid.size - 1):
        step = ca.integrator("a", "cvodes", {"x": x, "p": c, "ode": ode}, 0.0, float(grid[k + 1] - grid[k]),
                             {"abstol": 1e-10, "reltol": 1e-10})
        p[k + 1] = np.array(step(x0=p[k], p=float(command(grid[k])))["xf"]).ravel()
    assert set(np.unique(np.abs(modes))) == {0, 1, 2}          # every mode was visited
    assert np.abs(p[:, 0] - X[::100, 0]).max() < 3e-3
    assert np.abs(p[:, 0]).max() <= P_LIM + 1e-9 and np.abs(p[:, 1]).max() <= R_LIM + 1e-6


def _flown(width):
    """The position of :func:`limited_actuator_rates` at ``width`` under :func:`command`, on 10 ms."""
    x, c = ca.SX.sym("x", 2), ca.SX.sym("c")
    ode = limited_actuator_rates(x[0], x[1], c, W, ZETA, P_LIM, R_LIM, width)
    step = ca.integrator("a", "cvodes", {"x": x, "p": c, "ode": ode}, 0.0, 0.01, {"abstol": 1e-10, "reltol": 1e-10})
    grid = np.arange(121) * 0.01
    out = np.zeros((grid.size, 2))
    for k in range(grid.size - 1):
        out[k + 1] = np.array(step(x0=out[k], p=float(command(grid[k])))["xf"]).ravel()
    return grid, out


def test_smooth_limits_approach_the_exact_stepping_as_the_width_shrinks():
    """The smooth (C2) limits of width ``w`` (fraction of each limit) against the exact per-mode
    stepping of the hard limits (:class:`SaturatingSystem`, h = 1e-4 s) on the command of the
    test above: the position differs by at most about ``w`` times the position limit plus the
    hard-law switch error (the band slows the actuator only within ``w`` of a limit), the
    difference shrinks with ``w``, and the limits are never passed. Outside the bands the
    smooth law is the linear law exactly."""
    h = 1e-4
    t = np.arange(int(round(1.2 / h)) + 1) * h
    system = SaturatingSystem([[0.0, 1.0], [-W ** 2, -2 * ZETA * W]], [[0.0], [W ** 2]],
                              [LimitedActuator("a", 0, 1, P_LIM, R_LIM)], h, held_inputs=[0])
    X, _ = system.advance(np.zeros(2), command(t)[:, None])
    errors = []
    for width in (0.04, 0.01):
        grid, p = _flown(width)
        errors.append(np.abs(p[:, 0] - X[::100, 0]).max())
        assert errors[-1] < width * P_LIM + 3e-3
        assert np.abs(p[:, 0]).max() <= P_LIM + 1e-9 and np.abs(p[:, 1]).max() <= R_LIM + 1e-6
    assert errors[1] < errors[0]
    x, c = ca.SX.sym("x", 2), ca.SX.sym("c")
    f = ca.Function("f", [x, c], [limited_actuator_rates(x[0], x[1], c, W, ZETA, P_LIM, R_LIM, 0.01)])
    for state, cmd in (([1.0, 20.0], 5.0), ([-9.8, -98.0], -30.0), ([0.0, 0.0], 50.0)):
        expected = [state[1], W ** 2 * (cmd - state[0]) - 2 * ZETA * W * state[1]]
        assert np.array(f(state, cmd)).ravel().tolist() == expected
