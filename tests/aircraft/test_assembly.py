"""Assembled flexible tiltrotor: mass bookkeeping, mirror symmetry, sym/antisym decoupling."""
from pathlib import Path

import numpy as np
import pytest

from workbench.aircraft.aircraft_data import load_aircraft
from workbench.aircraft.linearize import linearize
from workbench.aircraft.trim import TrimCondition, trim

MODEL = Path(__file__).parents[2] / "models" / "examples" / "tiltrotor_point_force.yaml"
LONGITUDINAL = ("u", "w", "q", "theta")
LATERAL = ("v", "p", "r", "phi", "psi")


@pytest.fixture(scope="module")
def tiltrotor():
    return load_aircraft(MODEL)


@pytest.fixture(scope="module")
def hover(tiltrotor):
    return trim(tiltrotor, TrimCondition())


def test_total_mass_is_sum_of_bodies(tiltrotor):
    # fuselage + two linearly tapered wings (60 -> 40 kg/m over 5 m) + two nacelles
    mass, cg, _ = tiltrotor.mass_properties()
    assert mass == pytest.approx(3000.0 + 2 * 0.5 * (60.0 + 40.0) * 5.0 + 2 * 400.0, rel=1e-12)
    assert cg[1] == pytest.approx(0.0, abs=1e-12)


def test_hover_trim_is_symmetric(hover):
    y = hover.unknowns
    assert hover.max_residual < 1e-9
    assert abs(y["dlat"]) < 1e-10 and abs(y["dped"]) < 1e-10 and abs(y["phi"]) < 1e-10
    for mode in ("beam1", "chord1", "beam2"):
        assert y[f"wing_left.{mode}"] == pytest.approx(y[f"wing_right.{mode}"], rel=1e-9,
                                                       abs=1e-12)
    assert y["tau_nacelle_left"] == pytest.approx(y["tau_nacelle_right"], rel=1e-9)


def test_symmetric_and_antisymmetric_blocks_decouple(tiltrotor, hover):
    model = linearize(tiltrotor, hover.point)
    lon = [s for s in model.states if s in LONGITUDINAL or "_sym_" in s]
    lat = [s for s in model.states if s in LATERAL or "_antisym_" in s]
    assert len(lon) + len(lat) == model.n_states
    il, ia = model.state_index(lon), model.state_index(lat)
    A = model.A
    scale = np.abs(A).max()
    assert np.abs(A[np.ix_(il, ia)]).max() <= 1e-8 * scale
    assert np.abs(A[np.ix_(ia, il)]).max() <= 1e-8 * scale
    # and without the transform the wing states do couple both axes
    raw = linearize(tiltrotor, hover.point, symmetric=False)
    wing = raw.state_index(["wing_right.beam1"])
    assert np.abs(raw.A[np.ix_(raw.state_index(list(LATERAL)), wing)]).max() > 1e-6 * scale


def test_linear_model_outputs_and_names(tiltrotor, hover):
    model = linearize(tiltrotor, hover.point)
    assert "beam1_antisym_wing" in model.states and "angle_sym_nacelle" in model.states
    assert model.inputs[-2:] == ("tau_nacelle_right", "tau_nacelle_left")


def test_wing_tip_acceleration_is_rigid_body_kinematics_of_the_tip(tiltrotor):
    """Independent: the undeformed right tip sits at r = (0, 0.8 + 5.0, -0.6) m from the
    fuselage origin (wing offset plus station 5 along the wing's axis 1 = body y), so its
    absolute acceleration is a = a_0 + w_dot x r + w x (w x r): da_z/dp_dot = r_y,
    da_x/dq_dot = r_z, da_y/dp_dot = -r_z, and at a roll rate p, da_y/dp = -2 p r_y."""
    ac = tiltrotor
    n, m = len(ac.states), len(ac.inputs)
    r = np.array([0.0, 5.8, -0.6])
    x = np.zeros(n)
    p = 0.5
    x[ac.states.index("p")] = p
    _, _, _, Cp, C, _ = (np.array(M) for M in ac.jacobians.linearization(np.zeros(n), x,
                                                                   np.zeros(m), 0.0))
    row = {axis: ac.outputs.index(f"a_{axis}_wingtip_right") for axis in "xyz"}
    left = ac.outputs.index("a_z_wingtip_left")
    col = ac.states.index
    assert Cp[row["z"], col("p")] == pytest.approx(r[1], rel=1e-12)
    assert Cp[left, col("p")] == pytest.approx(-r[1], rel=1e-12)
    assert Cp[row["z"], col("w")] == pytest.approx(1.0, rel=1e-12)
    assert Cp[row["x"], col("q")] == pytest.approx(r[2], rel=1e-12)
    assert Cp[row["y"], col("p")] == pytest.approx(-r[2], rel=1e-12)
    assert C[row["y"], col("p")] == pytest.approx(-2 * p * r[1], rel=1e-12)
    assert C[row["z"], col("p")] == pytest.approx(-2 * p * r[2], rel=1e-12)
