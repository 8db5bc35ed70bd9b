"""Trim (Sec. 3.4): convergence, closed-form checks of the equilibrium, located failures."""
from pathlib import Path

import numpy as np
import pytest

from workbench.aircraft.aircraft_data import aircraft_from_mapping, load_aircraft
from workbench.aircraft.trim import TrimCondition, TrimProblem, trim
from workbench.aircraft.tree import rotation_matrix
from workbench.config import loads_yaml
from workbench.errors import TrimError

from tests.support.trims import assert_same_trim

EXAMPLES = Path(__file__).parents[2] / "models" / "examples"
G = 9.80665


@pytest.fixture(scope="module")
def rigid():
    return load_aircraft(EXAMPLES / "rigid_point_force.yaml")


@pytest.fixture(scope="module")
def aero():
    return load_aircraft(EXAMPLES / "rigid_aero.yaml")


def rotor_forces(u):
    """Hub forces (body axes) and moments about the CG from the file's numbers."""
    dlat, dlon, dcol, dped = u
    F, M = np.zeros(3), np.zeros(3)
    for side, y, sgn in (("right", 3.0, -1.0), ("left", -3.0, 1.0)):
        col = dcol + sgn * 0.2 * dlat
        lon = dlon + sgn * dped
        f = np.array([0, 0, -11000.0]) + col * np.array([0, 0, -500.0]) \
            + lon * np.array([300.0, 0, 0]) + dlat * np.array([0, 300.0, 0])
        m = lon * np.array([0, -200.0, 0])
        r = np.array([0.5, y, -0.7])
        F += f
        M += m + np.cross(r, f)
    return F, M


def test_hover_trim_balances_weight(rigid):
    result = trim(rigid, TrimCondition())
    assert result.max_residual < 1e-9
    y = result.unknowns
    F, M = rotor_forces([y["dlat"], y["dlon"], y["dcol"], y["dped"]])
    S = rotation_matrix([(2, y["theta"]), (1, y["phi"])])  # inertial (yaw 0) -> body
    assert np.allclose(S.T @ F + np.array([0, 0, 2400.0 * G]), 0.0, atol=1e-7)
    assert np.allclose(M, 0.0, atol=1e-7)


def test_turn_trim_is_coordinated_and_on_the_flight_path(aero):
    V, gamma, rate = 40.0, np.deg2rad(3.0), np.deg2rad(6.0)
    result = trim(aero, TrimCondition(speed=V, climb=gamma, turn_rate=rate))
    assert result.max_residual < 1e-9
    y = result.unknowns
    a, b, phi, th = y["alpha"], y["beta"], y["phi"], y["theta"]
    v_body = V * np.array([np.cos(a) * np.cos(b), np.sin(b), np.sin(a) * np.cos(b)])
    S = rotation_matrix([(2, th), (1, phi)])
    v_inertial = S.T @ v_body
    assert v_inertial[2] == pytest.approx(-V * np.sin(gamma), abs=1e-9)
    # Coordinated: the body-y specific force is zero, r u - p w = g sin(phi) cos(theta).
    omega = rate * np.array([-np.sin(th), np.sin(phi) * np.cos(th), np.cos(phi) * np.cos(th)])
    lateral = omega[2] * v_body[0] - omega[0] * v_body[2] - G * np.sin(phi) * np.cos(th)
    assert lateral == pytest.approx(0.0, abs=1e-9)
    # Bank of a coordinated turn (closed form at small alpha): tan(phi) ~ V rate / g.
    assert np.tan(phi) == pytest.approx(V * rate / G, rel=0.05)


def test_level_flight_trim(aero):
    result = trim(aero, TrimCondition(speed=40.0))
    assert result.max_residual < 1e-9
    assert result.unknowns["phi"] == pytest.approx(0.0, abs=1e-12)
    assert result.unknowns["alpha"] == pytest.approx(result.unknowns["theta"], abs=1e-12)


def test_structurally_singular_trim_names_the_unknown(rigid):
    with pytest.raises(TrimError, match="structurally singular.*beta"):
        trim(rigid, TrimCondition(speed=30.0))


def _variant(old: str, new: str):
    text = (EXAMPLES / "rigid_aero.yaml").read_text()
    assert old in text
    doc = loads_yaml(text.replace(old, new), source="variant.yaml")
    return aircraft_from_mapping(doc, source="variant.yaml")


def test_control_beyond_its_range_is_located():
    ac = _variant("dlon: [-20, 20]", "dlon: [-5, 5]")
    with pytest.raises(TrimError) as info:
        trim(ac, TrimCondition())
    assert "variant.yaml: field controls.limits.dlon" in str(info.value)
    assert "out of the controls' reach" in str(info.value)


def test_unreachable_trim_names_worst_residuals():
    # Both rotors lose their collective authority and a tenth of the thrust is left.
    ac = _variant("force: [0.0, 0.0, -11000.0]\n      controls:\n        collective: "
                  "{force: [0.0, 0.0, -500.0]}",
                  "force: [0.0, 0.0, -1000.0]\n      controls:\n        collective: "
                  "{moment: [0.0, 0.0, 1.0]}")
    with pytest.raises(TrimError, match=r"did not converge.*largest scaled residuals: .*w \(force\)"):
        trim(ac, TrimCondition(), max_iterations=20)


# ---------------------------------------------------------------- blade 1 vs every blade
# Sec. 3.4.2: the dissertation carries blade 1's harmonics only; every other blade follows
# blade 1 shifted by 2 pi (b - 1) / N_b. The reference for the blade-1 trim is the trim that
# carries every blade's harmonics and balances every blade's equation (blades="all").

XV15 = Path(__file__).parents[2] / "models" / "xv15.yaml"
KNOT_FT_S = 1.6878098571011957


def _bladed(path):
    return load_aircraft(path)


@pytest.mark.parametrize("path, speed", [
    (EXAMPLES / "rigid_point_force.yaml", 0.0),
    (EXAMPLES / "rigid_aero.yaml", 0.0),
    (EXAMPLES / "rigid_aero.yaml", 40.0),
    (EXAMPLES / "tiltrotor_rigid_rotors.yaml", 0.0),
    (EXAMPLES / "tiltrotor_rigid_rotors.yaml", 30.0),
    (EXAMPLES / "coaxial.yaml", 30.0),
])
def test_blade_one_trim_equals_the_every_blade_trim(path, speed):
    aircraft = _bladed(path)
    condition = TrimCondition(speed=speed)
    every = trim(aircraft, condition, blades="all", tol=1e-11)
    one = trim(aircraft, condition, tol=1e-11)
    assert_same_trim(aircraft, condition, every, one)
    problem = TrimProblem(aircraft, condition)
    rotors = [r for r in aircraft.rotors() if r.model.blade_states]
    assert problem.blade_one == tuple(r.name for r in rotors)
    # (N_b - 1) x (2 N_h + 1) unknowns fewer per blade coordinate and rotor
    dropped = sum((r.model.n_blades - 1) * len(r.model.blade_states)
                  * (2 * r.trim_harmonics + 1) for r in rotors)
    assert len(one.unknowns) == len(every.unknowns) - dropped
    assert set(one.unknowns) <= set(every.unknowns)


def test_xv15_trim_unknowns_are_the_28_of_sec_4_1_1_and_the_hover_trims_agree():
    """Sec. 4.1.1: 8 rigid-body + 2 x 3 inflow + 2 rotors x 7 flapping (constant and three
    harmonics of blade 1) = 28; in hover alpha and beta do not exist (26)."""
    aircraft = load_aircraft(XV15)
    for speed_kt, rigid_count in ((0.0, 6), (40.0, 8)):
        names = TrimProblem(aircraft, TrimCondition(speed=speed_kt * KNOT_FT_S)).names
        assert sum(".beta_" in n for n in names) == 2 * 7
        assert all(n.split(".beta_")[1].split("_")[0] == "1" for n in names if ".beta_" in n)
        assert sum(".lambda_" in n for n in names) == 6
        assert len(names) == rigid_count + 6 + 14
    assert len(TrimProblem(aircraft, TrimCondition(speed=40.0 * KNOT_FT_S)).names) == 28
    condition = TrimCondition()
    assert_same_trim(aircraft, condition, trim(aircraft, condition, blades="all", tol=1e-11),
                     trim(aircraft, condition, tol=1e-11))


def test_reduced_azimuths_reproduce_the_residual_and_its_jacobian():
    """The residual evaluated at N_psi / N_b azimuths and permuted gives the every-azimuth
    residual and Jacobian; the Jacobian matches central differences of the residual."""
    aircraft = load_aircraft(EXAMPLES / "tiltrotor_rotors.yaml")
    problem = TrimProblem(aircraft, TrimCondition(speed=20.0))
    assert len(problem.psi) == 12 and problem.evaluated_azimuths == 4
    rng = np.random.default_rng(3)
    y = 0.02 * rng.standard_normal(len(problem.names))
    y[problem.names.index("rotor_left.lambda_0")] = 0.05
    y[problem.names.index("rotor_right.lambda_0")] = 0.05
    R, J = problem.evaluate(y)
    R_all, J_all = problem.evaluate(y, every_azimuth=True)
    np.testing.assert_allclose(R, R_all, rtol=1e-12, atol=1e-12 * np.abs(R_all).max())
    np.testing.assert_allclose(J, J_all, rtol=1e-12, atol=1e-12 * np.abs(J_all).max())
    for j in range(len(y)):
        h = 1e-6
        up, down = y.copy(), y.copy()
        up[j] += h
        down[j] -= h
        column = (problem.evaluate(up)[0] - problem.evaluate(down)[0]) / (2 * h)
        np.testing.assert_allclose(J[:, j], column, rtol=1e-5,
                                   atol=1e-6 * np.abs(J).max(), err_msg=problem.names[j])


def _with_a_stiffer_blade_two(path, rotor="rotor_right", extra=0.1):
    """The aircraft with ``extra`` x its flap stiffness added to blade 2 of one rotor."""
    from workbench.aircraft.assembly import Aircraft
    from workbench.aircraft.rotor_adapter import RotorAdapter
    import casadi as ca

    class StifferBladeTwo(RotorAdapter):
        def hub_loads(self, hub, states, rates, actuators, psi, environment):
            force, moment, equations = super().hub_loads(hub, states, rates, actuators, psi,
                                                         environment)
            beta = states["beta_2"]
            out = []
            for state, expr in equations:
                if state == "beta_dot_2":
                    expr = expr + extra * ca.substitute(ca.jacobian(expr, beta), beta, 0) * beta
                out.append((state, expr))
            return force, moment, out

    base = load_aircraft(path)
    base.bodies[rotor].model.__class__ = StifferBladeTwo
    return Aircraft(base.tree, base.bodies, base.mixing, base.environment, base.sensors,
                    base.name, base.units, base.source)


def test_a_dissimilar_blade_is_trimmed_on_every_blade():
    aircraft = _with_a_stiffer_blade_two(EXAMPLES / "tiltrotor_rigid_rotors.yaml")
    condition = TrimCondition(speed=30.0)
    problem = TrimProblem(aircraft, condition)
    assert problem.blade_one == ("rotor_left",)          # the other rotor keeps blade 1 only
    assert problem.evaluated_azimuths == len(problem.psi)  # no azimuth symmetry left
    assert "rotor_right.beta_2_1c" in problem.names and "rotor_left.beta_2" not in problem.names
    every = trim(aircraft, condition, blades="all", tol=1e-11)
    auto = trim(aircraft, condition, tol=1e-11)
    assert_same_trim(aircraft, condition, every, auto)
    # the stiffer blade really flaps differently from its neighbours
    y = every.unknowns
    assert abs(y["rotor_right.beta_2"] - y["rotor_right.beta_1"]) > 1e-3 * abs(y["rotor_right.beta_1"])
    with pytest.raises(TrimError, match="rotor 'rotor_right' cannot be trimmed on blade 1: its "
                                        "blades are not identical"):
        TrimProblem(aircraft, condition, blades="one")
    with pytest.raises(TrimError, match="blades must be one of auto, one, all"):
        TrimProblem(aircraft, condition, blades="first")


def test_structural_check_names_the_unknown_on_the_blade_one_problem():
    """Without longitudinal-stick gearing no blade-1 equation (nor any other) fixes ``dlon``."""
    path = EXAMPLES / "tiltrotor_rigid_rotors.yaml"
    text = path.read_text()
    assert text.count("{dlon: -0.01, ") == 2
    doc = loads_yaml(text.replace("{dlon: -0.01, ", "{"), source=str(path))
    aircraft = aircraft_from_mapping(doc, source=str(path))
    assert TrimProblem(aircraft, TrimCondition()).blade_one == ("rotor_right", "rotor_left")
    with pytest.raises(TrimError, match=r"structurally singular: no equation determines dlon "
                                        r"\(equations left without an unknown: .*\)"):
        trim(aircraft, TrimCondition())
