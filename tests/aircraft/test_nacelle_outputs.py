"""The nacelle hinge-rate outputs ``angle_dot_<nacelle>`` and the inertial climb rate ``hdot``.

Independent references: the body-to-earth rotation of scipy (Euler 3-2-1) for ``hdot`` of the
nonlinear model, central differences of the nonlinear output function and the closed-form
linearization (see :mod:`workbench.aircraft.rigid_body`) for its Jacobian, and the kinematics ``d(angle)/dt = C_angle (A x + B u)`` of the linear model for the hinge rate.
"""
from pathlib import Path

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from workbench.aircraft.aircraft_data import load_aircraft
from workbench.aircraft.linearize import linearize
from workbench.aircraft.trim import TrimCondition, trim

MODEL = Path(__file__).parents[2] / "models" / "examples" / "tiltrotor_point_force.yaml"
NACELLES = ("nacelle_right", "nacelle_left")


@pytest.fixture(scope="module")
def tiltrotor():
    return load_aircraft(MODEL)


@pytest.fixture(scope="module")
def hover(tiltrotor):
    return trim(tiltrotor, TrimCondition())


def _output(aircraft, x, u=None, xdot=None):
    n, m = len(aircraft.states), len(aircraft.inputs)
    u = np.zeros(m) if u is None else u
    xdot = np.zeros(n) if xdot is None else xdot
    y = np.array(aircraft.output(xdot, x, u, 0.0)).ravel()
    return dict(zip(aircraft.outputs, y))


def test_climb_rate_is_minus_the_earth_down_velocity(tiltrotor):
    rng = np.random.default_rng(7)
    index = tiltrotor.state_index
    for _ in range(5):
        x = np.zeros(len(tiltrotor.states))
        body_velocity = rng.uniform(-30.0, 30.0, 3)
        phi, theta, psi = rng.uniform(-0.6, 0.6, 3)
        for name, value in zip(("u", "v", "w", "phi", "theta", "psi"),
                               (*body_velocity, phi, theta, psi)):
            x[index[name]] = value
        earth = Rotation.from_euler("ZYX", [psi, theta, phi]).apply(body_velocity)
        assert _output(tiltrotor, x)["hdot"] == pytest.approx(-earth[2], rel=1e-12, abs=1e-12)


def test_hover_climb_rate_is_minus_w_when_level(tiltrotor):
    x = np.zeros(len(tiltrotor.states))
    x[tiltrotor.state_index["w"]] = 3.0
    assert _output(tiltrotor, x)["hdot"] == pytest.approx(-3.0, abs=1e-14)


def _climbing_point(aircraft):
    """A state with forward and vertical speed, pitch and roll (not a trim: the output map alone)."""
    x = np.zeros(len(aircraft.states))
    for name, value in {"u": 25.0, "v": -3.0, "w": 4.0, "phi": 0.0, "theta": 0.2}.items():
        x[aircraft.state_index[name]] = value
    return x


def test_climb_rate_jacobian_matches_finite_differences_and_the_closed_form(tiltrotor):
    x0 = _climbing_point(tiltrotor)
    n, m = len(tiltrotor.states), len(tiltrotor.inputs)
    _, _, _, Cp, C, D = (np.array(M) for M in tiltrotor.jacobians.linearization(
        np.zeros(n), x0, np.zeros(m), 0.0))
    k = tiltrotor.outputs.index("hdot")
    h = 1e-6
    for name in ("u", "v", "w", "phi", "theta"):
        j = tiltrotor.state_index[name]
        plus, minus = x0.copy(), x0.copy()
        plus[j] += h
        minus[j] -= h
        fd = (_output(tiltrotor, plus)["hdot"] - _output(tiltrotor, minus)["hdot"]) / (2 * h)
        assert C[k, j] == pytest.approx(fd, rel=1e-7, abs=1e-9)
    # closed form at phi0 = 0: sin(theta0) du - v0 cos(theta0) dphi - cos(theta0) dw
    # + (u0 cos(theta0) + w0 sin(theta0)) dtheta
    u0, v0, w0, theta0 = 25.0, -3.0, 4.0, 0.2
    row = {s: C[k, tiltrotor.state_index[s]] for s in ("u", "v", "w", "phi", "theta")}
    assert row["u"] == pytest.approx(np.sin(theta0), rel=1e-12)
    assert row["v"] == pytest.approx(0.0, abs=1e-14)
    assert row["w"] == pytest.approx(-np.cos(theta0), rel=1e-12)
    assert row["phi"] == pytest.approx(-v0 * np.cos(theta0), rel=1e-12)
    assert row["theta"] == pytest.approx(u0 * np.cos(theta0) + w0 * np.sin(theta0), rel=1e-12)
    assert np.abs(Cp[k]).max() == 0.0 and np.abs(D[k]).max() == 0.0


def test_hover_linear_model_climb_rate_row(tiltrotor, hover):
    model = linearize(tiltrotor, hover.point)
    theta0 = hover.unknowns["theta"]
    row = dict(zip(model.states, model.C[model.outputs.index("hdot")]))
    assert row["u"] == pytest.approx(np.sin(theta0), rel=1e-9)
    assert row["w"] == pytest.approx(-np.cos(theta0), rel=1e-9)
    others = [abs(v) for s, v in row.items() if s not in ("u", "w", "theta")]
    assert max(others) < 1e-12          # phi0 and v0 are zero to round-off in the hover trim


def test_nacelle_rate_output_is_the_time_derivative_of_the_angle(tiltrotor, hover):
    model = linearize(tiltrotor, hover.point, symmetric=False)
    rng = np.random.default_rng(3)
    x = rng.standard_normal(model.n_states)
    u = rng.standard_normal(model.n_inputs)
    y = model.C @ x + model.D @ u
    xdot = model.A @ x + model.B @ u
    for nacelle in NACELLES:
        angle = model.outputs.index(f"angle_{nacelle}")
        rate = model.outputs.index(f"angle_dot_{nacelle}")
        assert np.abs(model.D[angle]).max() == 0.0
        expected = model.C[angle] @ xdot
        assert y[rate] == pytest.approx(expected, rel=1e-10)
        # the rate is the hinge-rate state itself: no feed-through from the torque
        assert np.abs(model.D[rate]).max() == 0.0


def test_nacelle_rate_output_reads_the_hinge_rate_state(tiltrotor):
    x = np.zeros(len(tiltrotor.states))
    for k, nacelle in enumerate(NACELLES):
        x[tiltrotor.state_index[f"{nacelle}.angle_dot"]] = 0.1 * (k + 1)
    y = _output(tiltrotor, x)
    assert y["angle_dot_nacelle_right"] == pytest.approx(0.1, abs=1e-15)
    assert y["angle_dot_nacelle_left"] == pytest.approx(0.2, abs=1e-15)
