"""Actuator position and rate limits act as true saturations.

Independent source: ``scipy.integrate.solve_ivp`` (RK45, tolerance 1e-10, events locating each
switch) of the limited second-order actuator written out here: rate held at +-R while the linear
law would push it further, position held at +-P with zero rate until the command returns inside.
The exact per-mode stepping agrees with it to the switch error the module states (order h^2 per
switch), and inside a designed loop the limits are never exceeded.
"""
import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from workbench.simulation import ClosedLoopSimulation, LimitedActuator, SaturatingSystem, step_input

W, Z = 2 * math.pi * 8.0, 0.7          # the designs' 8 Hz, 0.7 actuator
P, R = 3.0, 40.0


def _command(t):
    return 5.0 * np.sin(12.0 * t)


def _event(function, direction):
    function.terminal, function.direction = True, direction
    return function


def _reference(t_end):
    """Event-located solve_ivp of the limited actuator, mode by mode: [(t0, t1, dense)]."""
    def law(t, x):
        return W ** 2 * (_command(t) - x[0]) - 2 * Z * W * x[1]

    def rhs(t, x, mode):
        return [x[1], law(t, x)] if mode == 0 else [x[1], 0.0] if abs(mode) == 1 else [0.0, 0.0]

    t, x, mode, segments = 0.0, np.zeros(2), 0, []
    while t < t_end - 1e-9:
        s = float(np.sign(mode))
        if mode == 0:
            events = [_event(lambda t, x, m: x[1] - R, 1), _event(lambda t, x, m: x[1] + R, -1),
                      _event(lambda t, x, m: x[0] - P, 1), _event(lambda t, x, m: x[0] + P, -1)]
        elif abs(mode) == 1:
            events = [_event(lambda t, x, m: law(t, x), -s), _event(lambda t, x, m: x[0] - s * P, s)]
        else:
            events = [_event(lambda t, x, m: law(t, x), -s)]
        sol = solve_ivp(rhs, (t, t_end), x, args=(mode,), events=events, rtol=1e-10, atol=1e-12,
                        dense_output=True, max_step=0.01)
        segments.append((t, sol.t[-1], sol.sol))
        t, x = sol.t[-1], sol.y[:, -1].copy()
        if sol.status != 1:
            break
        hit = next(i for i, e in enumerate(sol.t_events) if e.size)
        if mode == 0 and hit >= 2:
            sign = 1.0 if hit == 2 else -1.0
            x[0], x[1], mode = sign * P, 0.0, int(sign) * 2
        elif mode == 0:
            sign = 1.0 if hit == 0 else -1.0
            x[1], mode = sign * R, int(sign)
        elif abs(mode) == 1 and hit == 1:
            x[0], x[1], mode = s * P, 0.0, int(s) * 2
        else:
            mode = 0
    return segments


def _sample(segments, t):
    out = np.empty((len(t), 2))
    for i, ti in enumerate(t):
        t0, t1, dense = next(seg for seg in segments if seg[0] <= ti <= seg[1] + 1e-12)
        out[i] = dense(min(max(ti, t0), t1))
    return out


@pytest.mark.parametrize("step,tolerance", [(1e-3, 1e-3), (1e-4, 1e-5)])
def test_limited_actuator_matches_event_located_integration(step, tolerance):
    """A 5 in, 12 rad/s sinusoidal command into an actuator limited to 3 in and 40 in/s: the
    position agrees with the event-located reference within ``tolerance`` (in) for the step,
    the error falling with the step; the limits hold exactly."""
    segments = _reference(3.0)
    system = SaturatingSystem([[0.0, 1.0], [-W ** 2, -2 * Z * W]], [[0.0], [W ** 2]],
                              [LimitedActuator("a", 0, 1, P, R)], step)
    t = np.arange(0, 3.0 + step / 2, step)
    X, modes = system.advance(np.zeros(2), _command(t)[:, None])
    ref = _sample(segments, t[::10])
    assert np.max(np.abs(X[::10, 0] - ref[:, 0])) < tolerance
    assert np.max(np.abs(X[:, 0])) <= P and np.max(np.abs(X[:, 1])) <= R
    assert {1, 2} <= set(np.abs(modes[:, 0]).tolist())      # both limits were reached


def test_limits_hold_in_the_designed_loop(latdir):
    """A 5 in pedal step drives the yaw actuator into its 100 in/s rate limit (the design's
    OLOP concern); its rate never exceeds the limit and the saturation time is reported."""
    arch, g = latdir.architecture, latdir.initial_gains
    res = ClosedLoopSimulation(arch, g).run(step_input("yaw", 5.0), duration=4.0)
    R_yaw = arch.actuator_limits()["yaw"]["rate_limit"]
    assert np.max(np.abs(res.signals["yaw/actuator_rate"])) <= R_yaw * (1 + 1e-12)
    assert res.saturation["yaw"]["rate_s"] > 0.0
    assert (abs(res.limit_modes["yaw"]) == 1).any()
