"""LCTR2 hover lateral/directional model reduced as in Sec. 4.2.3 / 5.10.1 to
``[v, p, r, phi, eta_dot, eta]`` with the antisymmetric beam mode (55-state model: two modes per
wing, nacelles fixed, as Ch. 5 uses), against Eqn 5.34, the static-elastic derivatives of
Eqn 5.38 (L_p and L_dlat only: our static-elastic Y_r is -0.0003 against +0.653, the Y_r
of Eqn 5.38 follows Eqn 5.34's, see test_dissertation_models_obey_the_multibody_identity) and
the rigid-body ones of Eqn 5.37.

What agrees with Eqn 5.34 in sign (asserted below): the whole side-force row (``Y_v, Y_p < 0``;
``Y_r, Y_eta_dot, Y_eta > 0``; ``Y_dlat, Y_dped < 0``), the roll row except ``L_r`` and
``L_dlat`` (``L_v, L_p, L_dped > 0``, ``L_eta_dot, L_eta < 0``), the whole yaw row (``N_v, N_p,
N_eta_dot, N_eta > 0``, ``N_r < 0``, ``N_dlat, N_dped > 0``; N_p,mb = +0.007 is a 96 %
cancellation of the rigid +0.041 by the roll-yaw coupling, fragile: Ixz = -0.024 Izz flips it) and the modal row (``eta_v, eta_p >
0``, ``eta_r < 0``, ``eta_dlat, eta_dped > 0``, its frequency and a positive damping). Every sign
of the rigid-body model of Eqn 5.37 agrees. What does not: the two small fuselage-only roll
terms ``L_r`` and ``L_dlat`` of the multi-body form (test_roll_residuals_L_r_and_L_dlat says
why, with the multi-body identity that the dissertation's own Eqns 5.34 and 5.37 obey).
"""
import numpy as np
import pytest

from tests.support.lctr2 import (hover_model, hover_trim, latdir_reduced, latdir_rigid, lctr2,
                                lctr2_document)
from workbench.lti.published import load_model

# Eqn 5.34 (multi-body): rows of A over [v, p, r, eta_dot, eta] and of B over [dlat, dped]
MB_534 = {
    "v": {"v": -0.0778, "p": -4.75, "r": 0.853, "eta_dot": 2.04, "eta": 102.0,
          "dlat": -0.375, "dped": -0.528},
    "p": {"v": 0.0170, "p": 0.785, "r": -0.061, "eta_dot": -1.73, "eta": -163.0,
          "dlat": 0.0175, "dped": 0.120},
    "r": {"v": 0.00013, "p": 0.0254, "r": -0.179, "eta_dot": 0.0385, "eta": 3.93,
          "dlat": 0.0205, "dped": 0.030},
    "eta_dot": {"v": 0.0434, "p": 3.02, "r": -0.541, "dlat": 0.414, "dped": 0.286},
}
# Eqn 5.37 (rigid body): rows of A over [v, p, r] and of B over [dlat, dped]
RIGID_537 = {
    "v": {"v": -0.0799, "p": -3.21, "r": -1.28, "dlat": 0.045, "dped": -0.382},
    "p": {"v": -0.00824, "p": -1.02, "r": 0.255, "dlat": -0.229, "dped": -0.0504},
    "r": {"v": 0.0010, "p": 0.0628, "r": -0.194, "dlat": 0.0281, "dped": 0.0357},
}
# the two multi-body signs we do not reproduce (test_roll_residuals_L_r_and_L_dlat)
NOT_MET = {("p", "r"), ("p", "dlat")}
COLUMNS = ("v", "p", "r", "dlat", "dped")
# documented gap of the static-elastic roll damping against the momentum-theory heave estimate
RATIO = 1.63


@pytest.fixture(scope="module")
def reduced():
    return latdir_reduced(hover_model(2, False), lctr2(2, False))


@pytest.fixture(scope="module")
def rigid():
    return latdir_rigid(hover_model(None, False))


def _entry(model, row, column):
    """A or B entry of ``model`` (row state, column state or stick)."""
    i = model.states.index(row)
    if column in model.states:
        return float(model.A[i, model.states.index(column)])
    return float(model.B[i, model.inputs.index(column)])


def _row(model, state):
    return dict(zip(model.states, model.A[model.states.index(state)]))


def _shaft_tilt_aft_deg() -> float:
    """The right nacelle's last mounting rotation (about the conversion axis), deg: the shaft
    tilt aft of the body z axis, from the model data."""
    nacelle = {b["name"]: b for b in lctr2_document(2, False)["bodies"]}["nacelle_right"]
    tilt = [r for r in nacelle["rotations"] if r.get("axis") == 2]
    assert len(tilt) == 1
    return float(tilt[0]["angle_deg"])


@pytest.mark.slow
def test_structure_of_eqn_5_32(reduced):
    """Eqn 5.32's structure and the trim attitude of Eqn 5.33, theta0 = -0.039 rad (Table B.2
    ST = sin theta0 = -0.0396), within 0.005 rad. This is a calibration, not a validation: the
    shaft tilt of models/lctr2.yaml is chosen for it.

    What is checked independently is the physics of that choice: with the composite CG under
    the hubs (no steady hub moment) the body pitches until the shafts are vertical (Sec. 4.3.2:
    the rotors "remain vertical in the inertial frame"), so theta0 = -(shaft tilt aft of the
    body z axis), read from the model data, within 0.006 rad: the rest is the tip-path-plane
    tilt that the download's pitching moment asks for (0.002 rad with rigid wings, 0.005 with
    the flexible ones). theta0 enters Eqn 5.32 through ``phi_dot = p + tan(theta0) r`` and
    ``g cos(theta0)``.
    """
    assert reduced.states == ("v", "p", "r", "phi", "eta_dot", "eta")
    A = reduced.A
    theta0 = hover_trim(2, False).unknowns["theta"]
    assert theta0 == pytest.approx(-0.039, abs=0.005)
    assert theta0 == pytest.approx(-np.deg2rad(_shaft_tilt_aft_deg()), abs=0.006)
    # phi_dot = p + tan(theta0) r (Eqn 2.28 linearised at phi = 0, the row of Eqn 5.32)
    np.testing.assert_allclose(A[3], [0, 1, np.tan(theta0), 0, 0, 0], atol=1e-9)
    np.testing.assert_allclose(A[5], [0, 0, 0, 0, 1, 0], atol=1e-12)
    # eta_ddot = ... - 2 zeta omega eta_dot - omega^2 eta, omega ~ 16.6, zeta ~ 0.112 (Eqn 5.34)
    omega = np.sqrt(-A[4, 5])
    zeta = -A[4, 4] / (2 * omega)
    assert omega == pytest.approx(16.6, rel=0.10)
    assert 0.06 < zeta < 0.2
    # gravity in the side-force row, X_phi = g cos(theta0)
    assert A[0, 3] == pytest.approx(32.174 * np.cos(theta0), rel=1e-6)


@pytest.mark.slow
def test_aeroelastic_roll_coupling_L_eta(reduced):
    """L_eta,mb = -163 (Eqn 5.34); the beam-theory value is -158.7 (Eqn 5.58)."""
    L = _row(reduced, "p")
    assert L["eta"] == pytest.approx(-163.0, rel=0.25)
    assert L["eta"] == pytest.approx(-158.7, rel=0.25)


def _tip_group_first_moment() -> float:
    """First moment (slug ft, positive up) of the right tip group, nacelle + blades, about the
    wing elastic axis, from the model data: nacelle CG down the shaft, blades at the hub."""
    bodies = {b["name"]: b for b in lctr2_document(2, False)["bodies"]}
    nacelle = bodies["nacelle_right"]
    rotor = bodies["rotor_right"]["model"]["rotor"]
    stations = rotor["structure"]["beam"]["stations"]
    blade_mass = float(stations[0]["mass_per_length"]) * float(stations[-1]["x"])
    hub_height = -float(bodies["rotor_right"]["offset"][2])
    return (-float(nacelle["mass"]) * float(nacelle["cg"][2])
            + rotor["n_blades"] * blade_mass * hub_height)


@pytest.mark.slow
def test_side_force_row_has_the_signs_of_eqn_5_34(reduced):
    """Eqn 5.34's side-force row (Y_v -0.0778, Y_p -4.75, Y_r +0.853, Y_eta_dot 2.04, Y_eta 102,
    Y_dlat -0.375, Y_dped -0.528): every sign; ``sign(Y_eta) = -sign(first moment of the tip
    group about the elastic axis)`` from the model data (inertial coupling); Y_eta and Y_p
    within 30 %. Why each sign holds, and why Y_r's magnitude cannot: docs/validation_lctr2_latdir.md."""
    Y = _row(reduced, "v")
    for column, value in MB_534["v"].items():
        assert np.sign(_entry(reduced, "v", column)) == np.sign(value), column
    assert np.sign(Y["eta"]) == -np.sign(_tip_group_first_moment())
    # magnitudes where the model data and Eqn 5.34 meet: Y_eta and Y_p within 30 %
    assert Y["eta"] == pytest.approx(MB_534["v"]["eta"], rel=0.30)
    assert Y["p"] == pytest.approx(MB_534["v"]["p"], rel=0.30)


@pytest.mark.slow
def test_every_other_sign_of_eqn_5_34(reduced):
    """The roll, yaw and modal rows and their control derivatives (Eqn 5.34), every sign but
    the two of NOT_MET; the modal row's eta_dot column is its damping (checked in
    test_structure_of_eqn_5_32)."""
    for row in ("p", "r", "eta_dot"):
        for column, value in MB_534[row].items():
            if (row, column) in NOT_MET:
                continue
            got = _entry(reduced, row, column)
            assert np.sign(got) == np.sign(value), (row, column, got, value)


@pytest.mark.slow
def test_yaw_coupling_N_eta_is_the_roll_yaw_product_of_inertia(reduced):
    """N_eta = +3.93 (Eqn 5.34) within 30 %. Independent check: bending imparts no yaw moment,
    so the fuselage's yaw acceleration per unit eta is the roll-yaw inertial coupling of its
    roll acceleration, ``N_eta / L_eta = Ixz / Izz`` of the whole aircraft (Eqn 2.25 with
    N = 0: Izz r_dot = Ixz p_dot), within 20 %; [D] gives N_eta / L_eta = -0.024, the product
    of inertia of models/lctr2.yaml is chosen for it."""
    row_p, row_r = _row(reduced, "p"), _row(reduced, "r")
    assert row_r["eta"] == pytest.approx(MB_534["r"]["eta"], rel=0.30)
    _, _, inertia = lctr2(2, False).mass_properties()
    ixz = -inertia[0, 2]                   # the tensor holds -Ixz off the diagonal
    assert row_r["eta"] / row_p["eta"] == pytest.approx(ixz / inertia[2, 2], rel=0.20)


@pytest.mark.slow
def test_rigid_body_model_has_every_sign_of_eqn_5_37(rigid):
    """The Lat/Dir Rigid Wing model against Eqn 5.37: all 15 stability and control derivative
    signs, and the two control powers the gearing is set to (L_dlat -0.229, N_dped 0.0357,
    models/lctr2.yaml) within 5 %, the roll damping L_p (-1.02) within 20 %."""
    for row, entries in RIGID_537.items():
        for column, value in entries.items():
            got = _entry(rigid, row, column)
            assert np.sign(got) == np.sign(value), (row, column, got, value)
    assert _entry(rigid, "p", "dlat") == pytest.approx(-0.229, rel=0.05)
    assert _entry(rigid, "r", "dped") == pytest.approx(0.0357, rel=0.05)
    assert _entry(rigid, "p", "p") == pytest.approx(-1.02, rel=0.20)


def _identity_prediction(rigid_entry: float, coupling: float, modal_entry: float) -> float:
    """Fuselage derivative of the multi-body form from the rigid-body one (see
    test_dissertation_models_obey_the_multibody_identity)."""
    return rigid_entry - coupling * modal_entry


def _side_force_couplings(rigid, multibody) -> list[float]:
    """g_v of the side-force row from its p and dped columns, one value each (see the
    identity test: the two columns the thrust tilt leaves alone)."""
    return [(_entry(rigid, "v", x) - _entry(multibody, "v", x)) / _entry(multibody, "eta_dot", x)
            for x in ("p", "dped")]


def test_dissertation_models_obey_the_multibody_identity():
    """Eqns 5.34 and 5.37 against the multi-body identity ``A_mb[row, x] = A_rig[row, x] - g_row
    A_mb[eta, x]``, ``g_row = -A_mb[row, eta] / A_mb[eta, eta]``, on the published numbers only:
    the roll and yaw rows obey it (within 0.02 and 0.008), the side-force row's Y_r does not
    (residual 1.85). Derivation and reading: docs/validation_lctr2_latdir.md."""
    mb, rg = load_model("hover_latdir_multibody"), load_model("hover_latdir_rigid")
    omega2 = -_entry(mb, "eta_dot", "eta")
    coupling = {row: _entry(mb, row, "eta") / omega2 for row in ("v", "p", "r")}
    assert coupling["p"] == pytest.approx(-0.591, abs=0.001)
    for row, tol in (("p", 0.02), ("r", 0.008)):
        for x in COLUMNS:
            predicted = _identity_prediction(_entry(rg, row, x), coupling[row],
                                             _entry(mb, "eta_dot", x))
            assert predicted == pytest.approx(_entry(mb, row, x), abs=tol), (row, x)
    # the side-force row's own coupling, from the two columns the thrust tilt leaves alone
    g_v = _side_force_couplings(rg, mb)
    assert g_v[0] == pytest.approx(g_v[1], abs=0.01) and np.mean(g_v) == pytest.approx(0.51,
                                                                                      abs=0.01)
    y_r = _identity_prediction(_entry(rg, "v", "r"), float(np.mean(g_v)),
                               _entry(mb, "eta_dot", "r"))
    assert y_r == pytest.approx(-1.00, abs=0.01)
    assert _entry(mb, "v", "r") - y_r > 1.5


@pytest.mark.slow
def test_our_side_force_row_obeys_the_identity(reduced, rigid):
    """Our rigid and multi-body models are one aircraft: with g_v from the p and dped columns
    (0.56; [D] 0.51) every side-force entry of the multi-body model follows from the rigid one
    within 0.15 (Y_r, 0.12), where [D]'s Y_r misses by 1.85."""
    g_v = float(np.mean(_side_force_couplings(rigid, reduced)))
    assert g_v == pytest.approx(0.56, abs=0.03)
    for x in COLUMNS:
        predicted = _identity_prediction(_entry(rigid, "v", x), g_v,
                                         _entry(reduced, "eta_dot", x))
        assert predicted == pytest.approx(_entry(reduced, "v", x), abs=0.15), x


@pytest.mark.slow
def test_roll_residuals_L_r_and_L_dlat(reduced, rigid):
    """NOT met: L_r,mb = -0.061 and L_dlat,mb = +0.0175 (Eqn 5.34); ours +0.077 and -0.021
    (regression pins of the measured values, 20 %). The independent part: our model obeys the
    multi-body identity (within 0.015), so both are rigid-body terms nearly cancelled by the
    modal response; what was searched: docs/validation_lctr2_latdir.md."""
    L_mb = {x: _entry(reduced, "p", x) for x in COLUMNS}
    assert L_mb["r"] == pytest.approx(0.077, rel=0.20)
    assert L_mb["dlat"] == pytest.approx(-0.021, rel=0.20)
    g_l = _entry(reduced, "p", "eta") / -_entry(reduced, "eta_dot", "eta")
    for x in COLUMNS:
        predicted = _identity_prediction(_entry(rigid, "p", x), g_l,
                                         _entry(reduced, "eta_dot", x))
        assert predicted == pytest.approx(L_mb[x], abs=0.015), x
    for x in ("r", "dlat"):
        ratio = _entry(reduced, "eta_dot", x) / _entry(rigid, "p", x)
        assert ratio > 1.0 / g_l and ratio < 0.0, (x, ratio)   # under-cancelled: other sign


@pytest.mark.slow
def test_static_elastic_derivatives_against_eqn_5_38(reduced):
    """Quasi-static reduction of the mode (Eqns 5.23-5.24): L_p,se = -1.003 and
    L_dlat,se = -0.228 (Eqn 5.38) within 30 %.

    Independent check of L_p: the rotors' blade-element momentum heave damping on the 38.7 ft
    arm over the total roll inertia, ``-2 Z_w 38.7^2 / I_xx``. It is NOT all of the roll
    damping (documented gap, asserted as measured: the model's L_p is 1.63 x the estimate,
    +-10 %): a rolling hingeless rotor also tilts its tip-path plane behind the shaft, and the
    flap-spring hub moment of that lag (proportional to the Lock number, here raised by the
    blades' Prandtl-Glauert lift slope) adds the rest."""
    se = reduced.quasi_static(["eta_dot", "eta"])
    L = _row(se, "p")
    assert _entry(se, "p", "dlat") == pytest.approx(-0.228, rel=0.30)
    assert L["p"] == pytest.approx(-1.003, rel=0.30)
    # Z_w per rotor = -rho A (Omega R) 2 sigma a lambda / (16 lambda + sigma a) (hover, uniform
    # inflow), a the Prandtl-Glauert lift slope at 0.75 R (the blade section's, see the model)
    aircraft = lctr2(2, False)
    rotor = aircraft.bodies["rotor_right"].model.rotor.data
    lam = hover_trim(2, False).unknowns["rotor_right.lambda_0"]
    mach = 0.75 * 650.0 / 1116.4
    sigma_a = rotor.solidity * 5.73 / np.sqrt(1.0 - mach**2)
    z_w = (0.0023769 * np.pi * 32.5**2 * 650.0 * 2 * sigma_a * lam / (16 * lam + sigma_a))
    _, _, inertia = aircraft.mass_properties()
    estimate = -2 * z_w * 38.7**2 / inertia[0, 0]
    assert L["p"] / estimate == pytest.approx(RATIO, rel=0.10)
