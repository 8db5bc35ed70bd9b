"""Real rotors on the aircraft: the isolated rotor's trim reproduced through the tree, exact
Jacobians, MBC leaving no periodic residue in axisymmetric hover, sym/antisym decoupling."""
from pathlib import Path

import numpy as np
import pytest

from workbench.aircraft.aircraft_data import load_aircraft
from workbench.aircraft.jacobians import central_difference_jacobians
from workbench.aircraft.linearize import linearize
from workbench.aircraft.rotor import load_rotor
from workbench.aircraft.trim import TrimCondition, trim

ROOT = Path(__file__).parents[2] / "models"
RIGID = ROOT / "examples" / "tiltrotor_rigid_rotors.yaml"
FLEXIBLE = ROOT / "examples" / "tiltrotor_rotors.yaml"
G = 9.80665
LONGITUDINAL = ("u", "w", "q", "theta")
LATERAL = ("v", "p", "r", "phi", "psi")


@pytest.fixture(scope="module")
def rigid():
    aircraft = load_aircraft(RIGID)
    return aircraft, trim(aircraft, TrimCondition())


@pytest.fixture(scope="module")
def flexible():
    aircraft = load_aircraft(FLEXIBLE)
    return aircraft, trim(aircraft, TrimCondition())


def test_hover_trim_matches_the_isolated_rotor(rigid):
    aircraft, result = rigid
    assert result.max_residual < 1e-9
    y = result.unknowns
    collective = 0.1 + 0.02 * y["dcol"]
    rotor, _ = load_rotor(ROOT / "rotors" / "tiltrotor_3blade.yaml")
    alone = rotor.trim(collective=collective, hub=rotor.hub_motion(gravity=G), n_harmonics=2)
    # the same inflow and coning from the rotor's own harmonic balance ...
    assert y["rotor_left.lambda_0"] == pytest.approx(alone.unknowns["lambda_0"], rel=1e-9)
    assert y["rotor_left.beta_1"] == pytest.approx(alone.unknowns["beta_1"], rel=1e-9)
    # ... the clockwise mirror image flaps the other way along its frame's third axis ...
    assert y["rotor_right.beta_1"] == pytest.approx(-y["rotor_left.beta_1"], rel=1e-12)
    # ... and two hub forces (blade weight included) carry the rest of the aircraft
    rest = 3000.0 + 2 * 650.0
    assert -2 * alone.outputs["F_z"] == pytest.approx(rest * G, rel=1e-9)


def test_exact_jacobians_with_rotors_match_central_differences(rigid):
    aircraft, result = rigid
    point = result.point
    j = 5
    exact = [np.array(M) for M in aircraft.jacobians.linearization(point.xdot[j], point.x[j],
                                                              point.u, point.psi[j])]
    fd = central_difference_jacobians(aircraft, point.xdot[j], point.x[j], point.u,
                                     point.psi[j], step=1e-4)
    for name, A, B in zip(("E", "F", "G", "C'", "C", "D"), exact, fd):
        big = np.abs(A) > 1e-8
        row = np.abs(A).max(axis=1, keepdims=True) * np.ones_like(A)
        ok = (np.abs(A - B) <= 1e-6 * np.abs(A)) | (np.abs(A - B) <= 1e-8 * row)
        assert ok[big].all(), name


def test_mbc_leaves_no_periodic_residue_in_axisymmetric_hover(rigid):
    aircraft, result = rigid
    model = linearize(aircraft, result.point)
    assert model.metadata["periodic_residue"] < 1e-8
    assert {"beta_0_sym_rotor", "beta_1c_antisym_rotor", "beta_1s_dot_sym_rotor",
            "lambda_c_antisym_rotor"} <= set(model.states)
    # in the rotating frame the same model is strongly periodic
    rotating = linearize(aircraft, result.point, mbc=False)
    assert rotating.metadata["periodic_residue"] > 1.0


def test_real_rotor_tiltrotor_decouples_after_the_symmetric_transform(flexible):
    aircraft, result = flexible
    assert result.max_residual < 1e-9
    model = linearize(aircraft, result.point)
    lon = [s for s in model.states if s in LONGITUDINAL or "_sym_" in s]
    lat = [s for s in model.states if s in LATERAL or "_antisym_" in s]
    assert len(lon) + len(lat) == model.n_states
    assert any(s.startswith("beta_1c") for s in lon) and any(s.startswith("beta_1c") for s in lat)
    il, ia = model.state_index(lon), model.state_index(lat)
    scale = np.abs(model.A).max()
    assert np.abs(model.A[np.ix_(il, ia)]).max() <= 1e-8 * scale
    assert np.abs(model.A[np.ix_(ia, il)]).max() <= 1e-8 * scale
    # the blade states do couple the axes before the transform
    raw = linearize(aircraft, result.point, symmetric=False)
    assert np.abs(raw.A[np.ix_(raw.state_index(["p"]),
                               raw.state_index(["rotor_right.beta_0"]))]).max() > 1e-6 * scale
