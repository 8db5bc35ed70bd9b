"""Rotor-wake impingement on the wing (download, Sec. 4.2.1) against momentum theory in hover.

Closed form: a wing section of chord c immersed in the rotor's induced flow
``v = k lambda_0 Omega R`` (hover: uniform inflow, momentum ``T = 2 rho A v^2`` for k = 1)
broadside to it carries ``dD = 1/2 rho v^2 c C_D90`` per span, so the download of a wing of
planform area S is ``D = 1/2 rho k^2 v^2 C_D90 S``, i.e. ``D / T = k^2 C_D90 S / (4 A)``.
The model's download follows from the hover force balance ``2 T = W + D``, with each rotor's
thrust from its trimmed inflow (steady Pitt-Peters in hover is momentum theory, C_T = 2
lambda_0^2).

The linearization of the download (below) is checked against the closed forms of a broadside
section in the wake: the relative velocity (wake speed minus the section's own, from the
aircraft's w, the roll rate p y or the elastic velocity), the inflow harmonics at the section's
radius ratio and azimuth (geometric, or the fixed 270 deg of the LCTR2 file, for both rotor
directions), the wake speed's own change through the quasi-static inflow (blade-element
momentum theory: the model's Omega R dlambda_0/dw = 0.659 against 0.665), and central
differences of the nonlinear expressions.
"""
from pathlib import Path

import numpy as np
import pytest

from workbench.aircraft.aircraft_data import aircraft_from_mapping
from workbench.aircraft.trim import TrimCondition, trim
from workbench.config import loads_yaml
from workbench.errors import ConfigError

MODEL = Path(__file__).parents[2] / "models" / "examples" / "tiltrotor_rotors.yaml"
RHO, G, R, OMEGA, CD90 = 1.225, 9.80665, 5.0, 35.0, 1.2
AREA = 0.5 * (1.6 + 1.2) * 5.0          # planform of one wing, m^2


def _variant_text(factor: float) -> str:
    """The example's YAML made axisymmetric, with the wake at ``factor`` times the inflow."""
    text = MODEL.read_text()
    # an axisymmetric hover: masses and aerodynamic centres on the elastic axis, no twist
    for old, new in (("cg_offset: 0.1", "cg_offset: 0.0"), ("cg_offset: 0.05", "cg_offset: 0.0"),
                     ("ac_offset: 0.2", "ac_offset: 0.0"), ("ac_offset: 0.15", "ac_offset: 0.0"),
                     ("twist: 0.03", "twist: 0.0"), ("cg: [0.5, 0.0, -0.3]", "cg: [0.0, 0.0, -0.3]"),
                     ("cg: [0.5, 0.0, -0.3]", "cg: [0.0, 0.0, -0.3]")):
        assert old in text
        text = text.replace(old, new, 1)
    for side in ("right", "left"):
        old = "CM0: -0.02,"
        text = text.replace(old, f"CM0: 0.0, CD90: {CD90}, wake: {{rotor: rotor_{side}, "
                                 f"velocity_factor: {factor}}},", 1)
    return text


def _variant(factor: float):
    # rotor files resolve next to the model
    return _aircraft(_variant_text(factor))


def _surplus(aircraft):
    """Trim in hover; return ``2 T - W`` (N) and the inflow ``v = lambda_0 Omega R`` (m/s)."""
    result = trim(aircraft, TrimCondition())
    assert result.max_residual < 1e-9
    y = result.unknowns
    assert abs(y["rotor_left.lambda_c"]) < 1e-2 * y["rotor_left.lambda_0"]   # ~uniform inflow
    v = y["rotor_left.lambda_0"] * OMEGA * R
    mass, _, _ = aircraft.mass_properties()
    return 2 * (2 * RHO * np.pi * R**2 * v**2) - mass * G, v


@pytest.fixture(scope="module")
def dry():
    """The flexible-wing aircraft without the wake (velocity factor 0)."""
    return _variant(0.0)


@pytest.fixture(scope="module")
def baseline(dry):
    """Without the wake (velocity factor 0) the balance 2 T = W holds to the small tilts and
    in-plane hub forces of the trimmed rotors; that remainder is not download."""
    surplus, _ = _surplus(dry)
    return surplus


@pytest.mark.parametrize("factor", [1.0, pytest.param(2.0, marks=pytest.mark.slow)])
def test_hover_download_matches_momentum_estimate(baseline, factor):
    surplus, v = _surplus(_variant(factor))
    download = surplus - baseline
    expected = 2 * 0.5 * RHO * (factor * v) ** 2 * CD90 * AREA
    # the rest is the non-uniform inflow (lambda_s, lambda_c) and the wing's droop
    assert download == pytest.approx(expected, rel=0.03)


def _rigid(text: str) -> str:
    """The same wings with their modes frozen (n_modes 0: no strain gauges either)."""
    assert text.count("n_modes: 3") == 2
    text = text.replace("n_modes: 3", "n_modes: 0")
    return text.replace("    strain_gauges: {beam: [0.0, 0.15], chord: [0.6, 0.0]}\n", "")


def _aircraft(text: str):
    source = str(MODEL.parent / "download.yaml")
    return aircraft_from_mapping(loads_yaml(text, source=source), source=source)


def test_rigid_wing_download_matches_momentum_estimate(dry):
    """n_modes 0: the wing keeps its mass and carries the same download as the flexible wing
    (the closed form of the module docstring), with no states of its own. Without droop the
    remainder is only the slightly non-uniform inflow, so the match is tighter."""
    flexible = dry
    rigid = _aircraft(_rigid(_variant_text(1.0)))
    assert not any(s.startswith("wing_") for s in rigid.states)
    assert len(flexible.states) - len(rigid.states) == 2 * 2 * 3
    assert rigid.mass_properties()[0] == pytest.approx(flexible.mass_properties()[0], rel=1e-12)
    surplus, v = _surplus(rigid)
    base, _ = _surplus(_aircraft(_rigid(_variant_text(0.0))))
    expected = 2 * 0.5 * RHO * v**2 * CD90 * AREA
    assert surplus - base == pytest.approx(expected, rel=0.01)


@pytest.mark.parametrize("old, new, message", [
    ("n_modes: 3", "n_modes: 0", "has no root strain"),
    ("CM0: -0.02,", "CM0: -0.02, airfoil: {type: analytic, lift_slope: 5.7},",
     "aero.airfoil replaces CD0, CM0, lift_slope"),
    ("CM0: -0.02,", "CM0: -0.02, CDD90: 1.2,", "unknown field 'CDD90' in a wing's aero"),
])
def test_wing_input_errors_are_one_located_line(old, new, message):
    text = MODEL.read_text().replace(old, new, 1)
    with pytest.raises(ConfigError) as error:
        _aircraft(text)
    assert message in str(error.value) and "\n" not in str(error.value)
    assert str(error.value).startswith(str(MODEL.parent / "download.yaml") + ":")


# --------------------------------------------------------------------------------------------
# Linearization of the download against closed forms (Sec. 4.2.1 reading of workbench/aircraft/
# wing.py): a broadside section of chord c in the wake ``v = k lambda(r, psi) Omega R`` (along
# the shaft, Eqn. 2.132: ``lambda = lambda_0 + r (lambda_s sin psi + lambda_c cos psi)``, ``r``
# the section's distance from the hub over R) moving along the shaft at ``w_s`` carries
# ``dD = 1/2 rho c C_D90 (v - w_s)^2``, so
#     dD/dw_s = -rho c C_D90 v,   dD/dlambda_j = rho c C_D90 v k Omega R dlambda/dlambda_j;
# the section's own velocity is the aircraft's w, the roll rate's p y, or the elastic
# velocity phi_z xi_dot. At exact broadside (C_L = a sin cos = 0 and dC_D/dalpha = 0 at
# -90 deg) the chordwise velocity does not change the normal force to first order.

def _azimuth_variant(text: str) -> str:
    for side in ("right", "left"):
        old = f"wake: {{rotor: rotor_{side}, velocity_factor: 1.0}}"
        assert old in text
        text = text.replace(old, f"wake: {{rotor: rotor_{side}, velocity_factor: 1.0, "
                                 f"azimuth_deg: 270}}")
    return text


def _download_jacobian(aircraft, x0, names):
    """Body-axis aero force (down positive) and rolling moment about the CG of each wing,
    their Jacobian in the states, and the same by central differences of the nonlinear
    expressions."""
    import casadi as ca
    rows = []
    for name in names:
        motion = aircraft.motions[name]
        F, M = aircraft.bodies[name].aero_resultant(aircraft.context, motion)
        F_b = ca.mtimes(motion.S.T, F)
        M_b = ca.mtimes(motion.S.T, M) + ca.cross(motion.position, F_b)
        rows.append(ca.vertcat(F_b[2], M_b[0]))
    out = ca.vertcat(*rows)
    fn = ca.Function("download", [aircraft.x, aircraft.u], [out, ca.jacobian(out, aircraft.x)])
    value, jac = fn(x0, np.zeros(aircraft.u.numel()))
    h = 1e-6
    fd = np.zeros(jac.shape)
    for i in range(x0.size):
        step = np.zeros(x0.size)
        step[i] = h
        fd[:, i] = (np.array(fn(x0 + step, np.zeros(aircraft.u.numel()))[0]).ravel()
                    - np.array(fn(x0 - step, np.zeros(aircraft.u.numel()))[0]).ravel()) / (2 * h)
    return np.array(value).ravel(), np.array(jac), fd


def _sections(aircraft, x0, name, azimuth_deg=None):
    """Closed-form inputs per Gauss point of wing ``name`` in the undeformed aircraft: weight *
    chord (m^2), body y (m), radius ratio r, sin/cos of the azimuth, wake speed v (m/s)."""
    import casadi as ca
    from workbench.aircraft.beam_element import GAUSS_WEIGHTS
    wing = aircraft.bodies[name]
    motion, hub = aircraft.motions[name], aircraft.motions[wing.wake["rotor"]]
    model = aircraft.bodies[wing.wake["rotor"]].model
    geo = ca.Function("geo", [aircraft.x], [motion.position, motion.S, hub.position, hub.S])
    pos, S, hub_pos, hub_S = (np.array(v) for v in geo(x0))
    pos = pos.ravel()
    hub_pos = hub_pos.ravel()
    lam = [x0[aircraft.state_index[f"{wing.wake['rotor']}.{s}"]]
           for s in ("lambda_0", "lambda_s", "lambda_c")]
    out = []
    for k, x in enumerate(wing.beam.gauss_stations):
        r_body = pos + S.T @ np.array([x, 0.0, 0.0])
        d = hub_S @ (r_body - hub_pos)
        rho = np.hypot(d[0], d[1])
        if azimuth_deg is None:
            # Eqn. 2.9: azimuth from the tail in the direction of rotation (s = +1 CCW)
            sin_psi, cos_psi = model.direction * d[1] / rho, -d[0] / rho
        else:
            sin_psi, cos_psi = np.sin(np.deg2rad(azimuth_deg)), np.cos(np.deg2rad(azimuth_deg))
        r = rho / R
        v = (lam[0] + r * (lam[1] * sin_psi + lam[2] * cos_psi)) * OMEGA * R
        wc = wing.beam.element_length * GAUSS_WEIGHTS[k % 8] * float(wing.beam.data.at("chord", x))
        out.append((wc, r_body[1], r, sin_psi, cos_psi, v))
    return np.array(out)


@pytest.fixture(scope="module")
def rigid_trim():
    """The rigid-wing example in hover with the wake at the disk inflow (k = 1); its wings
    see the wake exactly broadside (no twist, shafts normal to the wing, theta = 0)."""
    aircraft = _aircraft(_rigid(_variant_text(1.0)))
    result = trim(aircraft, TrimCondition())
    return aircraft, result.point.x[0]


@pytest.mark.parametrize("azimuth", [None, 270.0])
def test_download_derivatives_match_closed_form(rigid_trim, azimuth):
    """Heave w, roll rate p and the three inflow states of each wing's own rotor, both rotor
    directions (the example's right rotor turns clockwise: the geometric azimuth over its
    wing is 90 deg for both rotors), with the geometric azimuth and with a fixed 270 deg."""
    aircraft, x0 = rigid_trim
    if azimuth is not None:
        aircraft = _aircraft(_azimuth_variant(_rigid(_variant_text(1.0))))
    names = ("wing_right", "wing_left")
    _, jac, fd = _download_jacobian(aircraft, x0, names)
    np.testing.assert_allclose(jac, fd, rtol=1e-5, atol=1e-6 * np.abs(jac).max())
    index = aircraft.state_index
    for row, name in enumerate(names):
        sec = _sections(aircraft, x0, name, azimuth)
        wc, y, r, sin_psi, cos_psi, v = sec.T
        if azimuth is None:
            np.testing.assert_allclose(sin_psi, 1.0, atol=1e-9)    # psi = 90 deg over the wing
        slope = RHO * CD90 * wc * v                                # -dD/dw_s per section, N s/m
        rotor = aircraft.bodies[name].wake["rotor"]
        expected = {
            ("w", 0): -slope.sum(),
            (f"{rotor}.lambda_0", 0): (slope * OMEGA * R).sum(),
            (f"{rotor}.lambda_s", 0): (slope * OMEGA * R * r * sin_psi).sum(),
            (f"{rotor}.lambda_c", 0): (slope * OMEGA * R * r * cos_psi).sum(),
            ("p", 1): -(slope * y**2).sum(),                      # w_s = p y, arm y
        }
        for (state, k), value in expected.items():
            got = jac[2 * row + k, index[state]]
            assert got == pytest.approx(value, rel=1e-6, abs=1e-9 * abs(slope.sum())), \
                (name, state)
        # the other rotor's inflow does not reach this wing
        other = "rotor_left" if rotor == "rotor_right" else "rotor_right"
        assert jac[2 * row, index[f"{other}.lambda_0"]] == 0.0


def test_download_elastic_velocity_is_relative(dry):
    """Flexible wings, undeformed (modal coordinates 0, broadside) in the trimmed inflow: a
    modal velocity moves each section along the shaft at ``phi_z xi_dot`` and changes the
    download by ``-rho c C_D90 v phi_z`` per span (the wake speed minus the section's own)."""
    import casadi as ca
    from workbench.aircraft.beam_element import GAUSS_WEIGHTS
    aircraft = _variant(1.0)
    result = trim(aircraft, TrimCondition())
    x0 = result.point.x[0].copy()
    index = aircraft.state_index
    for name in ("wing_right", "wing_left"):
        wing = aircraft.bodies[name]
        for s, _ in wing.second_order:
            x0[index[s]] = 0.0
    for name in ("wing_right", "wing_left"):
        wing = aircraft.bodies[name]
        _, jac, fd = _download_jacobian(aircraft, x0, (name,))
        np.testing.assert_allclose(jac[0], fd[0], rtol=1e-5, atol=1e-6 * np.abs(jac[0]).max())
        sec = _sections(aircraft, x0, name)
        wc, _, _, _, _, v = sec.T
        motion = aircraft.motions[name]
        q = wing._nodal(aircraft.context)
        z_body = ca.vertcat(*[ca.mtimes(motion.S.T, wing._position(
            wing._section(q, float(x)), float(x), np.zeros(3)))[2]
            for x in wing.beam.gauss_stations])
        for disp, rate in wing.second_order:
            phi = ca.Function("phi", [aircraft.x], [ca.jacobian(z_body, aircraft.x)[:, index[disp]]])
            phi_z = np.array(phi(x0)).ravel()                      # m per unit modal coordinate
            expected = -(RHO * CD90 * wc * v * phi_z).sum()
            assert jac[0, index[rate]] == pytest.approx(
                expected, rel=1e-6, abs=1e-6 * (RHO * CD90 * wc * v).sum()), (name, rate)


def test_download_heave_damping_through_the_inflow(rigid_trim):
    """The download's total heave derivative adds the change of the wake speed: with the
    inflow and blade states quasi-static (nacelles held), ``dD/dw = -rho C_D90 sum(c v) (1 -
    Omega R dlambda_0/dw)`` (lambda_s, lambda_c add < 1 %). Blade-element momentum theory in
    hover (uniform inflow, ``C_T = sigma a / 2 (theta / 3 - lambda / 2)``, ``C_T = 2 lambda_i
    (lambda_c + lambda_i)``, descent ``lambda_c = -w / Omega R``) gives ``Omega R dlambda_i/dw
    = (sigma a / 4 + 2 lambda_i) / (sigma a / 4 + 4 lambda_i)`` (articulated blades: coning
    does not change the thrust quasi-statically). It is below 1, so the download adds heave
    damping (here about a third of the frozen-inflow value); the linear model must agree with
    the momentum value within 10 % (root cut-out, twist and the non-uniform inflow)."""
    from workbench.aircraft.linearize import linearize
    aircraft, x0 = rigid_trim
    model = linearize(aircraft, trim(aircraft, TrimCondition()).point, symmetric=False)
    fast = [s for s in model.states if ".lambda_" in s or ".beta_" in s]
    index = [model.states.index(s) for s in fast]
    A = model.A
    response = -np.linalg.solve(A[np.ix_(index, index)], A[index, model.states.index("w")])
    dlam0 = dict(zip(fast, response))
    names = ("wing_right", "wing_left")
    _, jac, _ = _download_jacobian(aircraft, x0, names)
    sigma, a = 3 * 0.45 / (np.pi * R), 5.73                       # tiltrotor_3blade.yaml
    state = aircraft.state_index
    for row, name in enumerate(names):
        rotor = aircraft.bodies[name].wake["rotor"]
        lam = x0[state[f"{rotor}.lambda_0"]]
        momentum = (sigma * a / 4 + 2 * lam) / (sigma * a / 4 + 4 * lam)
        assert OMEGA * R * dlam0[f"{rotor}.lambda_0"] == pytest.approx(momentum, rel=0.10)
        total = jac[2 * row, state["w"]] + sum(
            jac[2 * row, state[s]] * dlam0[s] for s in fast if s.startswith(rotor + ".lambda"))
        sec = _sections(aircraft, x0, name)
        slope = (RHO * CD90 * sec[:, 0] * sec[:, 5]).sum()
        assert total == pytest.approx(-slope * (1 - OMEGA * R * dlam0[f"{rotor}.lambda_0"]),
                                      rel=0.01)
        assert -slope * (1 - momentum) * 1.3 < total < -slope * (1 - momentum) * 0.7 < 0
