"""Isolated rotor against classical closed forms (blade-element momentum, Lock number, flap
frequency with hinge offset, forward-flight flapping) and exact Jacobians against central
differences."""
import math

import numpy as np
import pytest
import scipy.optimize

from workbench.aircraft.beam import uniform_beam
from workbench.aircraft.rotor import Rotor
from workbench.aircraft.rotor_data import RotorData, uniform_stations

from tests.support.rotors import CHORD, LIFT_SLOPE, MASS, OMEGA, RADIUS, RHO, TWIST, articulated


@pytest.fixture(scope="module")
def hover_rotor():
    return articulated()


def hub_loads(trim):
    """Mean hub forces and moments of a rotor trim, N and N m (non-rotating shaft axes)."""
    return np.array([trim.outputs[k] for k in ("F_x", "F_y", "F_z", "M_x", "M_y", "M_z")])


def lock_number():
    inertia = MASS * RADIUS**3 / 3.0
    return RHO * LIFT_SLOPE * CHORD * RADIUS**4 / inertia


@pytest.mark.parametrize("collective_deg", [8.0, 10.0, 12.0])
def test_hover_thrust_matches_blade_element_momentum(hover_rotor, collective_deg):
    # C_T = (sigma a / 2)(theta_0/3 + theta_tw/4 - lambda/2), lambda = sqrt(C_T/2): solve the
    # closed form on its own and compare with the trimmed rotor (uniform Pitt-Peters inflow in
    # hover, constant chord, linear twist, no tip loss).
    theta0 = math.radians(collective_deg)
    sigma = 4 * CHORD / (math.pi * RADIUS)

    def closed_form(ct):
        return sigma * LIFT_SLOPE / 2 * (theta0 / 3 + TWIST / 4 - math.sqrt(ct / 2) / 2) - ct

    expected = scipy.optimize.brentq(closed_form, 1e-7, 0.05)
    trim = hover_rotor.trim(collective=theta0)
    assert trim.outputs["C_T"] == pytest.approx(expected, rel=0.01)


@pytest.mark.parametrize("collective_deg", [0.0, 2.0, 4.0, 6.0])
def test_negative_hover_thrust_matches_blade_element_momentum(collective_deg):
    """A 3-bladed rotor with -8.6 deg (-0.15 rad) of linear twist at low collective pushes the
    air up: its thrust is negative. Blade-element theory with momentum theory over the whole
    disk (the uniform inflow that steady Pitt-Peters gives in hover), both signs of the thrust,
    ``C_T = (sigma a / 2)(theta_0/3 + theta_tw/4 - lambda/2)`` with ``2 |lambda| lambda = C_T``,
    solved here on its own, must give the trimmed rotor's thrust and inflow (flow up through
    the disk, ``lambda = -sqrt(-C_T/2)``) to the 1 % of the positive-thrust check."""
    twist = -0.15
    rotor = articulated(n_blades=3, twist=twist)
    theta0 = math.radians(collective_deg)
    sigma = 3 * CHORD / (math.pi * RADIUS)

    def closed_form(ct):
        lam = math.copysign(math.sqrt(abs(ct) / 2), ct)
        return sigma * LIFT_SLOPE / 2 * (theta0 / 3 + twist / 4 - lam / 2) - ct

    expected = scipy.optimize.brentq(closed_form, -0.05, 0.0)
    trim = rotor.trim(collective=theta0)
    assert expected < 0.0
    assert trim.outputs["C_T"] == pytest.approx(expected, rel=0.01)
    assert trim.unknowns["lambda_0"] == pytest.approx(-math.sqrt(-expected / 2), rel=0.01)
    # and the inflow is momentum theory's for the rotor's own thrust
    assert trim.unknowns["lambda_0"] == pytest.approx(-math.sqrt(-trim.outputs["C_T"] / 2),
                                                      rel=1e-9)


def test_steady_pitt_peters_is_momentum_inflow(hover_rotor):
    trim = hover_rotor.trim(collective=math.radians(10.0))
    assert trim.unknowns["lambda_0"] == pytest.approx(math.sqrt(trim.outputs["C_T"] / 2), abs=1e-6)
    assert max(abs(trim.unknowns["lambda_s"]), abs(trim.unknowns["lambda_c"])) < 1e-10


def test_thrust_target_trim(hover_rotor):
    trim = hover_rotor.trim(thrust_coefficient=0.0025)
    assert trim.outputs["C_T"] == pytest.approx(0.0025, rel=1e-9)
    # And the collective found reproduces it when given.
    again = hover_rotor.trim(collective=trim.inputs["theta_0"])
    assert again.outputs["C_T"] == pytest.approx(0.0025, rel=1e-8)


def test_lock_number_coning():
    # beta_0 = gamma (theta_0/8 + theta_tw/10 - lambda/6): zero offset, uniform prescribed
    # inflow, gravity off, theta = theta_0 + theta_tw r.
    rotor = articulated(inflow="prescribed")
    lam = 0.04
    for theta0 in (math.radians(8.0), math.radians(12.0)):
        trim = rotor.trim(collective=theta0, inflow=[lam, 0.0, 0.0])
        expected = lock_number() * (theta0 / 8 + TWIST / 10 - lam / 6)
        assert trim.harmonics("beta_1")[0] == pytest.approx(expected, rel=0.02)


@pytest.mark.parametrize("offset", [0.0, 0.05, 0.1])
def test_rigid_flap_frequency_with_hinge_offset(offset):
    rotor = articulated(n_blades=1, inflow="prescribed", hinge_offset=offset * RADIUS,
                        density=0.0)
    trim = rotor.trim(collective=0.0, inflow=[0.0, 0.0, 0.0])
    model = rotor.linearize(trim).model
    frequency = np.max(np.abs(model.eig().imag)) / OMEGA
    assert frequency == pytest.approx(math.sqrt(1 + 1.5 * offset / (1 - offset)), rel=0.005)


def test_forward_flight_flapping_matches_classical_closed_form():
    # Classical articulated-rotor flapping, hinge at the centre, uniform inflow, linear twist,
    # no cyclic, small angles, radial flow ignored (Johnson, Helicopter Theory, 1980, Sec. 5.4;
    # Leishman, Principles of Helicopter Aerodynamics, 2006, Sec. 4.8):
    #   beta_0  = gamma [theta_0/8 (1 + mu^2) + theta_tw/10 (1 + 5 mu^2 / 6) - lambda/6]
    #   beta_1c = -(8/3 mu theta_0 + 2 mu theta_tw - 2 mu lambda) / (1 - mu^2 / 2)
    #   beta_1s = -(4/3 mu beta_0) / (1 + mu^2 / 2)
    theta0, twist, lam, mu = 0.15, -0.1, 0.04, 0.2
    rotor = articulated(inflow="prescribed", twist=twist, yawed_flow=False)
    trim = rotor.trim(collective=theta0, hub=rotor.hub_motion(mu=mu), inflow=[lam, 0, 0],
                      n_harmonics=3)
    gamma = lock_number()
    beta0 = gamma * (theta0 / 8 * (1 + mu**2) + twist / 10 * (1 + 5 * mu**2 / 6) - lam / 6)
    beta1c = -(8 / 3 * mu * theta0 + 2 * mu * twist - 2 * mu * lam) / (1 - mu**2 / 2)
    beta1s = -(4 / 3 * mu * beta0) / (1 + mu**2 / 2)
    beta = trim.harmonics("beta_1")
    assert beta[0] == pytest.approx(beta0, rel=0.05)
    assert beta[1] == pytest.approx(beta1c, rel=0.05)
    assert beta[2] == pytest.approx(beta1s, rel=0.05)


def test_clockwise_rotor_mirrors_counter_clockwise():
    # Same blades turning the other way: same thrust and coning, opposite torque, side force
    # and roll moment mirrored (y -> -y). Flap is measured along each blade frame's third axis,
    # which points down in the non-standard (clockwise) frame of Sec. 2.1.3, so in each
    # rotor's own azimuth the harmonics are equal and opposite.
    ccw = articulated(inflow="prescribed", yawed_flow=False)
    cw = articulated(inflow="prescribed", yawed_flow=False, direction=-1)
    kwargs = dict(collective=0.15, hub=ccw.hub_motion(mu=0.2), inflow=[0.04, 0, 0])
    a, b = ccw.trim(**kwargs), cw.trim(**kwargs)
    np.testing.assert_allclose(b.harmonics("beta_1"), -a.harmonics("beta_1"), atol=1e-10)
    mirror = np.array([1, -1, 1, -1, 1, -1])
    np.testing.assert_allclose(hub_loads(b), mirror * hub_loads(a), rtol=1e-8,
                               atol=1e-8 * np.max(np.abs(hub_loads(a))))


def test_hub_thrust_equals_aerodynamic_thrust_in_hover(hover_rotor):
    # Force summation (Eqn. 2.134) with gravity off: the mean vertical hub force is the blade
    # aerodynamic thrust (inertial loads average out).
    trim = hover_rotor.trim(collective=math.radians(10.0))
    norm = RHO * math.pi * RADIUS**2 * (OMEGA * RADIUS) ** 2
    loads = hub_loads(trim)
    assert -loads[2] == pytest.approx(trim.outputs["C_T"] * norm, rel=1e-9)
    assert np.max(np.abs(loads[[0, 1, 3, 4]])) < 1e-6 * abs(loads[2])


def _central_differences(function, args, index, step):
    base = [np.array(a, float) for a in args]
    columns = []
    for j in range(base[index].size):
        plus = [b.copy() for b in base]
        minus = [b.copy() for b in base]
        plus[index][j] += step
        minus[index][j] -= step
        columns.append((np.array(function(*plus)).ravel()
                        - np.array(function(*minus)).ravel()) / (2 * step))
    return np.array(columns).T


def test_exact_jacobians_match_central_differences():
    rotor = articulated(n_blades=3)
    trim = rotor.trim(collective=0.15, cyclic=(0.02, -0.03), hub=rotor.hub_motion(mu=0.15))
    psi = 0.7
    point = rotor.operating_point(trim, [psi])
    xd, x, u = point.xdot[0], point.x[0], point.u.copy()
    # Exercise hub motion: angular rates and accelerations.
    u[3 + 3:3 + 12] += np.array([0.05, -0.04, 0.02, 0.3, -0.2, 0.1, 0.01, 0.02, -0.03])
    E, F, G = (np.array(m) for m in rotor.jacobians.linearization(xd, x, u, psi)[:3])
    exact = [E, -F, -G]             # d(residual)/d(xdot, x, u)
    # Rows carry different units (kinematic, modal N m, inflow coefficients): relative to
    # the largest derivative of each residual row.
    row_scale = np.max(np.abs(np.hstack(exact)), axis=1, keepdims=True)
    for index, jac in zip(range(3), exact):
        fd = _central_differences(rotor.residual, (xd, x, u, psi), index, 1e-5)
        assert np.max(np.abs(fd - jac) / row_scale) < 1e-6


def test_hingeless_blade_flap_frequency_from_rotating_beam_modes():
    # A uniform cantilever blade (elastic offset 5 % R) tuned to 1.44/rev first flap
    # frequency (the LCTR2 value, dissertation Sec. 4.1.3) by the beam's rotating modes; the
    # rotor built on those modes reproduces it from its own residual (hub kinematics +
    # modal beam), and after the multi-blade transform the cyclic modes sit at nu -+ 1/rev.
    offset = 0.05 * RADIUS
    length = RADIUS - offset

    def blade(ei):
        return uniform_beam(length, MASS, ei, 20 * ei, 1e5, 0.02, n_elements=4,
                            elastic_offset=offset, name="blade")

    def first_flap(ei):
        modes = blade(ei).modes(rotation_speed=OMEGA, n_modes=3)
        return modes.frequencies[list(modes.labels).index("flap")] / OMEGA

    ei = scipy.optimize.brentq(lambda e: first_flap(e) - 1.44, 1e4, 1e7, xtol=1e-3)
    beam = blade(ei)
    stations = uniform_stations(RADIUS, CHORD, 0.0, 0.0, root_cutout=offset)
    data = RotorData(n_blades=4, radius=RADIUS, rotation_speed=OMEGA, stations=stations,
                     root="hingeless", beam=beam, n_modes=1, density=0.0, inflow="prescribed")
    rotor = Rotor(data)
    assert rotor.blade.labels[0] == "flap"
    trim = rotor.trim(collective=0.0, inflow=[0, 0, 0], n_harmonics=1)
    lin = rotor.linearize(trim)
    rotating = np.linalg.eigvals(lin.A_rotating[0])
    assert np.max(np.abs(rotating.imag)) / OMEGA == pytest.approx(1.44, abs=0.02)
    fixed = np.sort(np.abs(lin.model.eig().imag)) / OMEGA
    expected = np.sort([0.44, 0.44, 1.44, 1.44, 1.44, 1.44, 2.44, 2.44])
    np.testing.assert_allclose(fixed, expected, atol=0.02)
