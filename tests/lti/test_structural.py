"""Structural-coupling tools of Chapter 5 (workbench.lti.structural, .mean_axis, .hybrid_flexible)
against the dissertation.

Independent sources: the printed equations of Chapter 5 (flex factors 5.39, 5.47, 5.61, 5.65;
influence coefficients 5.45, 5.50, 5.51, 5.63; the high-frequency asymptote 5.68), the
unrounded identification tables B.2 (hover) and B.5 (cruise), closed-form results of the 3-state
roll model of Eqns 5.12-5.22 (with scipy's partial-fraction expansion), and the multi-body
model's own frequency response.
"""
import math

import numpy as np
import pytest
import scipy.signal

from workbench.errors import ModelError, SignalError, WorkbenchError
from workbench.lti import LinearModel, load_model
from workbench.lti.hybrid_flexible import to_decoupled, to_hybrid_flexible
from workbench.lti.mean_axis import to_mean_axis
from workbench.lti.structural import (
    flex_factors,
    high_frequency_asymptote,
    influence_coefficient,
    stability_derivatives,
    structural_mode,
    with_derivatives,
)

MODE = ("eta_dot", "eta")

# ------------------------------------------------------------------------------------ tables
# Table B.2 (hover identification), the fixed rigid-body parameters, unrounded. The OCR prints
# the "fixed parameter" superscript after some values as a digit (e.g. "Lp -1.0242" is -1.024^a,
# "Nlat 0.028142" is 0.02814^a); read the same way as the comment of hover_latdir_rigid.yaml.
# Ylat of Table B.2 (-0.2282) is the freed mean-axis value, so the rigid Ydlat stays 0.045
# (Eqn 5.37).
TABLE_B2_RIGID = {
    "Yv": -0.07988, "Yp": -3.206, "Yr": -1.279,
    "Lv": -0.008238, "Lp": -1.024, "Lr": 0.2546,
    "Nv": 0.001022, "Np": 0.06284, "Nr": -0.1941,
    "Ydped": -0.3815, "Ldlat": -0.2288, "Ldped": -0.05041, "Ndlat": 0.02814, "Ndped": 0.03574,
}
# Table B.2, identified mean-axis parameters (Yn, Ln, Nn, Ev, tzo = -2 zeta omega, om2 = -omega^2,
# Ylat, Elat, Eped); Ep = Er = 0 (eliminated).
TABLE_B2_MEAN_AXIS = {
    **TABLE_B2_RIGID,
    "Yeta": 25.48, "Leta": -0.6678, "Neta": -0.2369, "eta_v": 0.2676, "eta_p": 0.0, "eta_r": 0.0,
    "eta_eta_dot": -2.158, "eta_eta": -278.5,
    "Ydlat": -0.2282, "eta_dlat": 0.4141, "eta_dped": 0.2864,
}
# Table B.5 (cruise identification): fixed rigid-body parameters, unrounded. The rigid-body
# control derivatives exist only as printed in Eqn 5.59 (the model file's values).
TABLE_B5_RIGID = {
    "Yv": -0.2887, "Yp": 39.29, "Yr": -264.5,
    "Lv": 0.0005355, "Lp": -1.136, "Lr": 0.5671,
    "Nv": 0.003426, "Np": -0.07298, "Nr": -0.2797,
}
# Table B.5, identified mean-axis parameters (Yn = 0 and Nlat = 0 eliminated).
TABLE_B5_MEAN_AXIS = {
    **TABLE_B5_RIGID,
    "Yeta": 0.0, "Leta": -41.32, "Neta": -49.29,
    "eta_v": 0.006217, "eta_p": -1.249, "eta_r": -0.2038,
    "eta_eta_dot": -2.009, "eta_eta": -277.5,
    "Ydlat": -0.2782, "Ydped": -3.007, "Ldlat": -0.09573, "Ldped": -0.0974,
    "Ndlat": 0.0, "Ndped": 0.06407, "eta_dlat": 0.1126, "eta_dped": -0.3342,
}

# Flex factors as printed. Eqn 5.39 / 5.47 list Lp, Lv, Yv, Nr, Nv, Ldlat, Ndped. Eqns 5.61 and
# 5.65 list seven in the same layout with OCR-mangled subscripts ("ffy, ffr, ffy, ffn, ffn, ffrs,
# ffn"); cruise Lv changes sign (0.0005 -> -0.0007, no meaningful ratio), so the third entry is
# Yp: 37.46 / 39.29 = 0.953 (Eqn 5.60 / 5.59), which fixes the reading below.
EQN_5_39 = {"Lp": 0.98, "Lv": 1.055, "Yv": 0.773, "Nr": 0.96, "Nv": 0.736, "Ldlat": 0.995, "Ndped": 0.954}
EQN_5_47 = {"Lp": 1.00, "Lv": 1.078, "Yv": 0.694, "Nr": 1.00, "Nv": 0.777, "Ldlat": 1.004, "Ndped": 0.993}
EQN_5_61 = {"Yv": 0.973, "Lp": 0.907, "Yp": 0.953, "Nr": 1.022, "Nv": 0.787, "Ldlat": 0.994, "Ndped": 1.00}
EQN_5_65 = {"Yv": 1.00, "Lp": 0.836, "Yp": 1.00, "Nr": 0.871, "Nv": 0.678, "Ldlat": 1.021, "Ndped": 0.913}


def hover_rigid():
    """Rigid-body hover model, Eqn 5.37 with the unrounded Table B.2 values."""
    return with_derivatives(load_model("hover_latdir_rigid"), TABLE_B2_RIGID, name="hover_rigid_tableB2")


def cruise_rigid():
    """Rigid-body cruise model, Eqn 5.59 with the unrounded Table B.5 values."""
    return with_derivatives(load_model("cruise_latdir_rigid"), TABLE_B5_RIGID, name="cruise_rigid_tableB5")


def reduce(model):
    return model.quasi_static(list(MODE))


def response_error(model, reference, w, output="p_meas", input="dlat"):
    """Largest |magnitude| (dB) and |phase| (deg) difference of one response over ``w``."""
    ratio = (model.freqresp(w, inputs=[input], outputs=[output])[:, 0, 0]
             / reference.freqresp(w, inputs=[input], outputs=[output])[:, 0, 0])
    return float(np.max(np.abs(20 * np.log10(np.abs(ratio))))), float(np.max(np.abs(np.angle(ratio, deg=True))))


def assert_flex_factors(got, want, tol=0.01, tolerances=None):
    tolerances = tolerances or {}
    bad = {k: (round(got[k], 4), v) for k, v in want.items() if abs(got[k] - v) > tolerances.get(k, tol)}
    assert not bad, f"flex factors off (got, published): {bad}"


# ------------------------------------------------------------------------------------ derivatives
def test_stability_derivatives_are_named_by_force_letter_and_mode():
    model = load_model("hover_latdir_multibody")
    d = stability_derivatives(model)
    # Eqn 5.34 as transcribed
    assert d["Lp"] == 0.785 and d["Leta"] == -163.0 and d["Leta_dot"] == -1.73
    assert d["eta_p"] == 3.02 and d["eta_dlat"] == 0.414 and d["Ldlat"] == 0.0175 and d["Ndped"] == 0.030
    assert d["eta_eta"] == pytest.approx(-16.6 ** 2) and d["eta_eta_dot"] == pytest.approx(-2 * 0.112 * 16.6)
    assert "Yphi" not in d and not any(k.startswith("phi") for k in d)   # gravity/kinematics left out
    grouped = stability_derivatives(model, grouped=True)
    assert grouped["L"]["p"] == 0.785 and grouped["eta"]["v"] == 0.0434
    heave = stability_derivatives(load_model("heave_multibody"))
    assert heave["Zw"] == -0.023 and heave["Zeta"] == -701.0 and heave["eta_dcol"] == 0.45
    assert set(stability_derivatives(hover_rigid(), controls=False)) == {
        "Yv", "Yp", "Yr", "Lv", "Lp", "Lr", "Nv", "Np", "Nr"}


def test_with_derivatives_sets_entries_by_name():
    rigid = hover_rigid()
    d = stability_derivatives(rigid)
    assert d["Lp"] == -1.024 and d["Nv"] == 0.001022 and d["Ydlat"] == 0.045   # Table B.2 / Eqn 5.37
    assert rigid.A[rigid.states.index("p"), rigid.states.index("p")] == -1.024


# ------------------------------------------------------------------------------------ flex factors
def test_flex_factors_hover_multibody_eqn_5_39():
    published = load_model("hover_static_elastic_from_multibody").metadata["flex_factors"]
    assert published == EQN_5_39                      # the file carries Eqn 5.39 as printed
    ff = flex_factors(hover_rigid(), reduce(load_model("hover_latdir_multibody")), list(EQN_5_39))
    assert list(ff) == list(EQN_5_39)
    assert_flex_factors(ff, EQN_5_39)
    # why Table B.2 is needed: with Eqn 5.37's rounded Nv = 0.0010 the Nv factor is 0.749
    rounded = flex_factors(load_model("hover_latdir_rigid"), reduce(load_model("hover_latdir_multibody")), ["Nv"])
    assert abs(rounded["Nv"] - EQN_5_39["Nv"]) > 0.01


def test_flex_factors_hover_mean_axis_eqn_5_47():
    published = load_model("hover_static_elastic_from_mean_axis").metadata["flex_factors"]
    assert published == EQN_5_47
    mean_axis = with_derivatives(load_model("hover_latdir_mean_axis"), TABLE_B2_MEAN_AXIS)
    ff = flex_factors(hover_rigid(), reduce(mean_axis), list(EQN_5_47))
    assert_flex_factors(ff, EQN_5_47)
    # the rounded Eqn 5.43 (Nv = 0.0010, N_eta = -0.237, eta_v = 0.268) is not enough for Nv
    rounded = flex_factors(hover_rigid(), reduce(load_model("hover_latdir_mean_axis")), ["Nv"])
    assert abs(rounded["Nv"] - EQN_5_47["Nv"]) > 0.01


def test_flex_factors_cruise_multibody_eqn_5_61():
    ff = flex_factors(cruise_rigid(), reduce(load_model("cruise_latdir_multibody")), list(EQN_5_61))
    # Nv: the multi-body N_v is printed as 0.0032 (Eqn 5.52), +-0.00005, which moves ff_Nv by
    # +-0.00005 / 0.003426 = 0.015; our 0.798 vs the printed 0.787 is inside that, not inside 0.01.
    nv_rounding = 0.00005 / TABLE_B5_RIGID["Nv"]
    assert_flex_factors(ff, EQN_5_61, tolerances={"Nv": nv_rounding})


def test_flex_factors_cruise_mean_axis_eqn_5_65():
    mean_axis = with_derivatives(load_model("cruise_latdir_mean_axis"), TABLE_B5_MEAN_AXIS)
    ff = flex_factors(cruise_rigid(), reduce(mean_axis), list(EQN_5_65))
    assert_flex_factors(ff, EQN_5_65)


def test_flex_factors_default_set_skips_zero_rigid_derivatives():
    ff = flex_factors(hover_rigid(), reduce(load_model("hover_latdir_multibody")))
    assert "Lp" in ff and "Ydlat" in ff and len(ff) == 15
    assert ff["Yr"] == pytest.approx(0.6528 / -1.279, rel=1e-3)   # sign change, Eqn 5.38 vs 5.37


# ------------------------------------------------------------------------------------ influence
def test_influence_coefficient_hover_eqns_5_50_and_5_51():
    mb = load_model("hover_latdir_multibody")
    pf = influence_coefficient(mb, MODE, "p", method="partial_fraction")
    eig = influence_coefficient(mb, MODE, "p", method="eigenvector")
    assert pf == pytest.approx(0.5915, abs=0.001)       # Eqn 5.50: -L_eta / omega^2
    assert eig == pytest.approx(0.5918, abs=0.001)      # Eqn 5.51: eigenvector
    assert pf == pytest.approx(163.0 / 16.6 ** 2, rel=1e-12)
    ratio = influence_coefficient(mb, MODE, "p", complex_value=True)
    assert ratio.real == eig and abs(math.degrees(np.angle(ratio))) < 1.0   # nearly real mode shape
    # the measured roll rate of the multi-body model is the fuselage rate: same coefficient
    assert influence_coefficient(mb, "eta", "p_meas", method="partial_fraction") == pf


def test_influence_coefficient_of_mean_axis_output_eqn_5_50():
    # Eqn 5.50: Phi_phf = -L_eta,ma / omega^2 + Phi_pma = 0.668 / 16.7^2 + 0.5891 = 0.5915
    ma = load_model("hover_latdir_mean_axis")
    assert influence_coefficient(ma, MODE, "p_meas", method="partial_fraction") == pytest.approx(0.5915, abs=0.0002)
    assert influence_coefficient(ma, MODE, "p_meas") == pytest.approx(0.5915, abs=0.001)


def test_influence_coefficient_cruise_eqn_5_63():
    # Eqn 5.63: Phi = 0.5932 (= 161.5 / 16.5^2); the mean-axis model's measured roll rate carries
    # Phi_pma = 0.4442, which with -L_eta,ma / omega^2 = 41.32 / 16.65^2 returns the same 0.5932
    mb, ma = load_model("cruise_latdir_multibody"), load_model("cruise_latdir_mean_axis")
    assert influence_coefficient(mb, MODE, "p", method="partial_fraction") == pytest.approx(0.5932, abs=0.0001)
    assert influence_coefficient(ma, MODE, "p_meas", method="partial_fraction") == pytest.approx(0.5932, abs=0.0002)
    assert influence_coefficient(mb, MODE, "p") == pytest.approx(0.5932, abs=0.001)


def test_influence_coefficient_closed_form_three_state_roll_model():
    # Eqns 5.12-5.22: states [p, eta_dot, eta], undamped mode, no rigid-body coupling
    Lp, Leta, omega, Ld, etad = -1.0, -163.0, 16.6, 0.0175, 0.414
    A = [[Lp, 0.0, Leta], [0.0, 0.0, -omega ** 2], [0.0, 1.0, 0.0]]
    model = LinearModel(A, [[Ld], [etad], [0.0]], np.eye(3), states=["p", "eta_dot", "eta"],
                        inputs=["dlat"], outputs=["p", "eta_dot", "eta"], name="roll3")
    # Eqn 5.14 (eigenvector, L_p kept): Re(L_eta / (i w (i w - L_p))) = -L_eta / (w^2 + L_p^2)
    eig = influence_coefficient(model, MODE, "p")
    assert eig == pytest.approx(-Leta / (omega ** 2 + Lp ** 2), rel=1e-10)
    # ... which is the exact partial-fraction B1 / eta_delta of Eqn 5.19, here from scipy
    num, den = scipy.signal.ss2tf(np.array(A), np.array([[Ld], [etad], [0.0]]), np.array([[1.0, 0, 0]]),
                                  np.zeros((1, 1)))
    r, p, _ = scipy.signal.residue(num[0], den)
    pair = [k for k in range(3) if abs(p[k].imag) > 1]
    B1 = sum(r[k] for k in pair).real           # R/(s-l) + conj: numerator B1 s + B0, B1 = 2 Re R
    assert B1 / etad == pytest.approx(eig, rel=1e-8)
    # Eqn 5.16 / 5.21 (L_p dropped, the partial-fraction method): -L_eta / omega^2
    assert influence_coefficient(model, MODE, "p", method="partial_fraction") == pytest.approx(-Leta / omega ** 2)


# ------------------------------------------------------------------------------------ hybrid-flexible
W_FIG_5_5 = np.logspace(-1, 1, 400)     # 0.1 - 10 rad/s


@pytest.mark.parametrize("condition", ["hover", "cruise"])
def test_hybrid_flexible_roll_response_matches_multibody_fig_5_5(condition):
    mb = load_model(f"{condition}_latdir_multibody")
    hf = to_hybrid_flexible(mb)
    assert hf.name == f"{condition}_latdir_hybrid_flexible"
    dB, deg = response_error(hf, mb, W_FIG_5_5)
    assert dB < 1.0 and deg < 5.0, (dB, deg)
    # (we measure 0.06 dB / 0.75 deg in hover, 0.05 dB / 0.35 deg in cruise)


def test_hybrid_flexible_structure_eqns_5_48_to_5_50():
    mb = load_model("hover_latdir_multibody")
    hf = to_hybrid_flexible(mb)
    se = reduce(mb)
    R, E = hf.state_index(["v", "p", "r", "phi"]), hf.state_index(list(MODE))
    np.testing.assert_allclose(hf.A[np.ix_(R, R)], se.A)          # static-elastic A_R (5.48)
    np.testing.assert_allclose(hf.B[R], se.B)
    assert not np.any(hf.A[np.ix_(R, E)])                           # no aeroelastic coupling
    np.testing.assert_allclose(hf.A[E[0], R], mb.A[E[0], R])        # rigid-body coupling kept
    np.testing.assert_allclose(hf.B[E[0]], mb.B[E[0]])              # eta_dlat, eta_dped kept
    # the structural mode's frequency and damping preserved (Sec. 5.6, hybrid-flexible step 4)
    lam_mb = [l for l in mb.eig() if l.imag > 10][0]
    assert np.min(np.abs(hf.eig() - lam_mb)) < 1e-9
    # its quasi-static reduction changes no derivative (Sec. 5.10.4)
    np.testing.assert_allclose(reduce(hf).A, se.A, atol=1e-14)
    # Eqn 5.49 with Phi = 0.5915
    phi = hf.metadata["influence_coefficients"]["p_meas"]
    assert phi == pytest.approx(0.5915, abs=0.001)
    row = hf.C[hf.output_index("p_meas")[0]]
    np.testing.assert_allclose(row, [0, 1, 0, 0, phi, 0])
    assert hf.metadata["model_structure"] == "hybrid_flexible"
    assert set(hf.metadata["dropped_outputs"]) == {"a_z_wingtip", "strain_root_beam"}
    assert "p_dot" in hf.outputs                                    # rebuilt from the new rows
    np.testing.assert_allclose(hf.C[hf.output_index("p_dot")[0]], hf.A[1])
    # the eigenvector variant: 0.5918
    eig = to_hybrid_flexible(mb, method="eigenvector").metadata["influence_coefficients"]["p_meas"]
    assert eig == pytest.approx(0.5918, abs=0.001)
    given = to_hybrid_flexible(mb, measured={"p_meas": 0.5918})
    assert given.C[given.output_index("p_meas")[0], 4] == 0.5918


def test_hybrid_flexible_either_route_gives_the_same_phi():
    # Sec. 5.6 step 3: "The effective influence coefficient, beginning with either method, will
    # be the same value" -- Eqn 5.9 from the (identified) mean-axis model = Eqn 5.10 from the
    # multi-body model
    mb = load_model("hover_latdir_multibody")
    direct = to_hybrid_flexible(mb).metadata["influence_coefficients"]["p_meas"]
    via = to_hybrid_flexible(mb, hover_rigid())
    assert via.metadata["influence_coefficients"]["p_meas"] == pytest.approx(direct, abs=1e-12)
    assert via.metadata["via_mean_axis"]["model_structure"] == "mean_axis"
    np.testing.assert_allclose(reduce(via).A, reduce(mb).A, atol=1e-14)    # A_R = Eqn 5.38
    dB, deg = response_error(via, mb, W_FIG_5_5)
    assert dB < 1.0 and deg < 5.0, (dB, deg)


def test_hybrid_flexible_from_multibody_beats_the_published_assembly_of_eqn_5_48():
    # Eqn 5.48 = static-elastic A_R of Eqn 5.38 + the published mean-axis rigid-body coupling
    # (eta_v = 0.268) and mode; built here from the published files for comparison.
    mb, ma = load_model("hover_latdir_multibody"), load_model("hover_latdir_mean_axis")
    eqn_5_48 = to_hybrid_flexible(ma, static_elastic=reduce(mb))
    assert eqn_5_48.metadata["influence_coefficients"]["p_meas"] == pytest.approx(0.5915, abs=0.0002)
    assert stability_derivatives(eqn_5_48)["eta_v"] == 0.268
    published = response_error(eqn_5_48, mb, W_FIG_5_5)
    ours = response_error(to_hybrid_flexible(mb), mb, W_FIG_5_5)
    assert published[0] < 1.0                           # within 1 dB (0.58) ...
    assert ours[0] < published[0] and ours[1] < published[1]   # ... ours closer (phase 0.75 vs 6.3 deg)


# ------------------------------------------------------------------------------------ decoupled
def test_decoupled_model_drops_rigid_body_coupling_and_keeps_mode():
    mb = load_model("hover_latdir_multibody")
    dec = to_decoupled(mb)
    assert dec.name == "hover_latdir_decoupled" and dec.metadata["model_structure"] == "decoupled"
    R, E = dec.state_index(["v", "p", "r", "phi"]), dec.state_index(list(MODE))
    assert not np.any(dec.A[np.ix_(R, E)]) and not np.any(dec.A[np.ix_(E, R)])
    lam_mb = [l for l in mb.eig() if l.imag > 10][0]
    assert np.min(np.abs(dec.eig() - lam_mb)) < 1e-9
    assert dec.metadata["influence_coefficients"]["p_meas"] == pytest.approx(0.5915, abs=0.001)
    # Fig. 5.5: all models match in roll; the decoupled one shows "slight differences at high
    # frequency in the phase" -- more phase error near 10 rad/s than the hybrid-flexible model
    dB, deg = response_error(dec, mb, W_FIG_5_5)
    assert dB < 1.0 and deg < 5.0, (dB, deg)
    assert deg > response_error(to_hybrid_flexible(mb), mb, W_FIG_5_5)[1]


# ------------------------------------------------------------------------------------ mean-axis
@pytest.mark.parametrize("condition, rigid", [("hover", hover_rigid), ("cruise", cruise_rigid)])
def test_mean_axis_conversion_structure_and_static_elastic_fit(condition, rigid):
    mb, rb = load_model(f"{condition}_latdir_multibody"), rigid()
    ma = to_mean_axis(mb, rb)
    assert ma.name == f"{condition}_latdir_mean_axis_identified"
    R, ir = ma.state_index(["v", "p", "r", "phi"]), ma.state_index("eta_dot")[0]
    np.testing.assert_array_equal(ma.A[np.ix_(R, R)], rb.A)        # Table 5.2: A_R,ma = A_R,rb
    np.testing.assert_array_equal(ma.B[R], rb.B)
    assert not np.any(ma.A[R, ir])                                  # no L_eta_dot (text after 5.41)
    np.testing.assert_array_equal(ma.B[ir], mb.B[ir])               # structural control kept
    lam_mb = [l for l in mb.eig() if l.imag > 10][0]
    assert np.min(np.abs(ma.eig() - lam_mb)) < 1e-8                 # same structural mode
    # the fit: static-elastic derivatives relative to their size (flex-factor errors); ours
    # reproduces the multi-body reduction better than the published (CIFER) mean-axis model
    target, rig = stability_derivatives(reduce(mb)), stability_derivatives(rb)
    published = stability_derivatives(reduce(load_model(f"{condition}_latdir_mean_axis")))
    res = ma.metadata["static_elastic_residual"]
    pub = {k: (published[k] - target[k]) / max(abs(target[k]), abs(rig[k])) for k in res}
    ours_rms, pub_rms = (float(np.sqrt(np.mean(np.square(list(r.values()))))) for r in (res, pub))
    assert ours_rms == pytest.approx(ma.metadata["static_elastic_rms"])
    assert ours_rms < 0.5 * pub_rms, (ours_rms, pub_rms)           # hover 0.10 vs 0.40, cruise 0.12 vs 0.51
    mine = stability_derivatives(reduce(ma))
    for k, r in res.items():
        assert (mine[k] - target[k]) / max(abs(target[k]), abs(rig[k])) == pytest.approx(r, abs=1e-12)


def test_mean_axis_with_table_b2_setup_compared_with_eqn_5_43():
    # Table B.2's set-up: eta_p, eta_r eliminated, Ydlat freed. The identified couplings match
    # Eqn 5.43 in size but not individually (the static problem fixes only the products
    # a_i * eta_v, and the overall sign through B_E); the static-elastic model they produce is
    # closer to the multi-body one (Eqn 5.39) than the published model's (Eqn 5.47).
    mb = load_model("hover_latdir_multibody")
    ma = to_mean_axis(mb, hover_rigid(), fixed={"eta_p": 0.0, "eta_r": 0.0}, free_controls=["Ydlat"])
    got = ma.metadata["couplings"]
    published = {"Yeta": 25.5, "Leta": -0.668, "Neta": -0.237, "eta_v": 0.268}
    for row in ("Yeta", "Leta", "Neta"):
        ours_product, pub_product = got[row] * got["eta_v"], published[row] * published["eta_v"]
        assert ours_product * pub_product > 0 and 0.6 < ours_product / pub_product < 1.5, row
    ff = flex_factors(hover_rigid(), reduce(ma), list(EQN_5_39))
    ours_dev = max(abs(ff[k] - EQN_5_39[k]) for k in EQN_5_39)
    pub_dev = max(abs(EQN_5_47[k] - EQN_5_39[k]) for k in EQN_5_39)
    assert ours_dev < 0.06 and ours_dev < pub_dev, (ours_dev, pub_dev)   # 0.057 vs 0.079


def test_mean_axis_influence_coefficient_eqns_5_45_and_5_63():
    # Eqn 5.7 read as Phi_pma = Phi + L_eta,ma / omega_ma^2 (Eqn 5.9 solved for Phi_pma):
    # with the published couplings and mode, hover 0.5891 (Eqn 5.45), cruise 0.4442 (Eqn 5.63)
    hover = to_mean_axis(load_model("hover_latdir_multibody"), hover_rigid(), fixed={
        "Yeta": 25.5, "Leta": -0.668, "Neta": -0.237, "eta_v": 0.268, "eta_p": 0.0, "eta_r": 0.0,
        "zeta": 0.0647, "omega": 16.7})
    assert hover.metadata["Phi_p"] == pytest.approx(0.5891, abs=0.001)
    assert hover.metadata["identified"] == {}
    cruise = to_mean_axis(load_model("cruise_latdir_multibody"), cruise_rigid(), fixed={
        "Yeta": 0.0, "Leta": -41.32, "Neta": -49.29, "eta_v": 0.0062, "eta_p": -1.250, "eta_r": -0.204,
        "zeta": 0.0603, "omega": 16.65})
    assert cruise.metadata["Phi_p"] == pytest.approx(0.4442, abs=0.001)
    row = cruise.C[cruise.output_index("p_meas")[0]]
    np.testing.assert_allclose(row, [0, 1, 0, 0, cruise.metadata["Phi_p"], 0])
    # and its own partial-fraction coefficient returns the multi-body one (Eqn 5.9)
    assert influence_coefficient(cruise, MODE, "p_meas", method="partial_fraction") == pytest.approx(0.5932, abs=1e-4)


def test_mean_axis_with_fixed_couplings_matches_eigenvalue_iteratively():
    # fixed aeroelastic couplings do not scale with omega^2: the eigenvalue match is iterated
    mb = load_model("cruise_latdir_multibody")
    ma = to_mean_axis(mb, cruise_rigid(), fixed={"Leta": -41.32})
    assert ma.metadata["couplings"]["Leta"] == -41.32
    lam_mb = [l for l in mb.eig() if l.imag > 10][0]
    assert np.min(np.abs(ma.eig() - lam_mb)) < 1e-8
    kept = to_mean_axis(mb, cruise_rigid(), structural="multibody")
    assert kept.metadata["structural_mode"]["omega"] == pytest.approx(16.5)


MEAN_AXIS_CASES = [(cond, rigid, fixed)
                   for cond, fixes in (("hover", ({}, {"eta_p": 0.0, "eta_r": 0.0}, {"Leta": -0.6678})),
                                       ("cruise", ({}, {"Leta": -41.32}, {"Yeta": 0.0, "Neta": -49.29})))
                   for rigid in ("published", "table_b")
                   for fixed in fixes]


@pytest.mark.parametrize("condition, rigid, fixed", MEAN_AXIS_CASES)
def test_mean_axis_eigenvalue_match_converges_on_every_published_model(condition, rigid, fixed):
    """The mean-axis mode's eigenvalue equals the multi-body one to the Newton bound on every
    published model, with either rigid model (the published file or Table B.2/B.5) and with free
    or fixed couplings (those Tables B.2/B.5 fixed or eliminated), in a few quadratic steps.

    Independent check: the eigenvalues of the converged matrix (numpy) against the multi-body
    model's. The Newton iteration uses no generic solver, so this holds with any scipy."""
    mb = load_model(f"{condition}_latdir_multibody")
    rb = {"published": lambda: load_model(f"{condition}_latdir_rigid"),
          "table_b": hover_rigid if condition == "hover" else cruise_rigid}[rigid]()
    ma = to_mean_axis(mb, rb, fixed=fixed)
    match = ma.metadata["structural_mode"]["matching"]
    print(f"{condition} {rigid} fixed={fixed}: {match['iterations']} Newton steps in "
          f"{match['outer_iterations']} refits, residual {match['residual']:.1e} rad/s")
    lam_mb = [l for l in mb.eig() if l.imag > 5][0]
    assert match["residual"] <= match["tolerance"] < 1e-9 * abs(lam_mb)
    assert np.min(np.abs(ma.eig() - lam_mb)) <= 2 * match["tolerance"]
    assert match["iterations"] <= 4 * match["outer_iterations"] + 4
    for name, value in fixed.items():
        assert ma.metadata["couplings"][name] == value


# ------------------------------------------------------------------------------------ asymptote
@pytest.mark.parametrize("condition, L_dlat_mb", [("hover", 0.0175), ("cruise", -0.044)])
def test_high_frequency_asymptote_eqn_5_68(condition, L_dlat_mb):
    mb = load_model(f"{condition}_latdir_multibody")
    se = reduce(mb)
    for model in (to_hybrid_flexible(mb), to_decoupled(mb)):
        # s p_meas / dlat -> L_dlat,se + Phi eta_dlat = L_dlat of the multi-body model (5.68)
        assert high_frequency_asymptote(model, "dlat") == pytest.approx(L_dlat_mb, abs=1e-12)
        w = np.array([1e4])
        numeric = abs(1j * w[0] * model.freqresp(w, inputs=["dlat"], outputs=["p_meas"])[0, 0, 0])
        assert numeric == pytest.approx(abs(L_dlat_mb), rel=0.01)
    assert high_frequency_asymptote(mb, "dlat", "p") == pytest.approx(L_dlat_mb)
    assert high_frequency_asymptote(se, "dlat", "p") == pytest.approx(se.B[1, 0])   # -0.228 in hover
    if condition == "hover":
        assert 20 * math.log10(abs(high_frequency_asymptote(to_decoupled(mb), "dlat"))) == pytest.approx(-35.1, abs=0.1)


# ------------------------------------------------------------------------------------ other models
def test_heave_model_conversions_keep_static_elastic_derivatives():
    heave = load_model("heave_multibody")
    hf = to_hybrid_flexible(heave, measured=["w"])
    assert hf.states == heave.states
    assert reduce(hf).A[0, 0] == pytest.approx(-0.19, rel=0.02)      # text after Eqn C.7
    assert reduce(hf).B[0, 0] == pytest.approx(-3.09, rel=0.02)
    lam = [l for l in heave.eig() if l.imag > 5][0]
    assert np.min(np.abs(hf.eig() - lam)) < 1e-9
    assert hf.metadata["influence_coefficients"]["w"] == pytest.approx(701.0 / 9.73 ** 2)


def test_converted_model_round_trips_through_npz(tmp_path):
    hf = to_hybrid_flexible(load_model("hover_latdir_multibody"), hover_rigid())
    back = LinearModel.load(hf.save(tmp_path / "hf.npz"))
    np.testing.assert_array_equal(back.A, hf.A)
    assert back.outputs == hf.outputs and back.name == hf.name
    assert back.metadata["influence_coefficients"] == hf.metadata["influence_coefficients"]


# ------------------------------------------------------------------------------------ bad input
def _one_line(exc_info, *needles):
    text = str(exc_info.value)
    assert "\n" not in text
    for needle in needles:
        assert needle in text, text
    return text


def test_wrong_mode_names_raise_located_signal_error():
    mb = load_model("hover_latdir_multibody")
    with pytest.raises(SignalError) as err:
        influence_coefficient(mb, ("eta_dt", "eta"), "p")
    _one_line(err, "influence_coefficient: model 'hover_latdir_multibody'", "'eta_dt'", "('eta_dot', 'eta')")
    with pytest.raises(SignalError) as err:
        to_hybrid_flexible(mb, mode="zeta")
    _one_line(err, "to_hybrid_flexible: model 'hover_latdir_multibody'", "zeta_dot")
    with pytest.raises(SignalError) as err:
        influence_coefficient(load_model("hover_latdir_rigid"), MODE, "p")
    _one_line(err, "model 'hover_latdir_rigid'", "no structural-mode states")


def test_states_that_are_not_a_mode_raise_model_error():
    mb = load_model("hover_latdir_multibody")
    with pytest.raises(ModelError) as err:
        influence_coefficient(mb, ("p", "r"), "p")
    _one_line(err, "influence_coefficient: model 'hover_latdir_multibody'", "not a structural mode")
    assert structural_mode(mb, ("eta", "eta_dot")) == MODE         # either order is accepted
    with pytest.raises(ModelError):
        structural_mode(mb, ("eta", "eta"))
    with pytest.raises(ModelError) as err:
        influence_coefficient(mb, MODE, "p", method="residue")
    _one_line(err, "unknown method 'residue'")


def test_missing_outputs_states_and_derivatives_raise_located_errors():
    mb, rigid = load_model("hover_latdir_multibody"), hover_rigid()
    with pytest.raises(SignalError) as err:
        influence_coefficient(mb, MODE, "q")
    _one_line(err, "no output or state named 'q'", "p_meas")
    with pytest.raises(ModelError) as err:
        flex_factors(rigid, mb)                                     # forgot the reduction
    _one_line(err, "flex_factors", "['eta_dot', 'eta']", "quasi_static")
    with pytest.raises(SignalError) as err:
        flex_factors(rigid, reduce(mb), ["Lq"])
    _one_line(err, "no derivative 'Lq'")
    with pytest.raises(SignalError) as err:
        to_mean_axis(mb, rigid.truncate(["v", "p", "r"]))
    _one_line(err, "to_mean_axis: model 'hover_latdir_multibody'", "missing ['phi']")
    with pytest.raises(SignalError) as err:
        to_mean_axis(mb, rigid.select(inputs=["dlat"]))
    _one_line(err, "lacks the inputs ['dped']")
    with pytest.raises(SignalError) as err:
        to_mean_axis(mb, rigid, fixed={"Leta_dot": 0.0})
    _one_line(err, "fixed ['Leta_dot']", "Leta")
    with pytest.raises(SignalError) as err:
        to_mean_axis(mb, rigid, free_controls=["Xdlat"])
    _one_line(err, "free_controls ['Xdlat']")
    with pytest.raises(ModelError) as err:
        to_mean_axis(mb, rigid, fixed={"zeta": 0.1})
    _one_line(err, "'zeta' and 'omega'")
    with pytest.raises(SignalError) as err:
        to_hybrid_flexible(mb, measured=["a_y"])
    _one_line(err, "to_hybrid_flexible", "'a_y'")
    with pytest.raises(SignalError) as err:
        to_hybrid_flexible(mb, static_elastic=rigid.truncate(["v", "p", "r"]))
    _one_line(err, "static_elastic model", "missing ['phi']")
    with pytest.raises(ModelError) as err:
        to_hybrid_flexible(mb, free_controls=["Ydlat"])             # mean-axis option, no rigid
    _one_line(err, "apply only with a rigid model")
    with pytest.raises(ModelError) as err:
        high_frequency_asymptote(load_model("heave_multibody"), "dcol", "a_z_wingtip")   # D = -14.4
    _one_line(err, "high_frequency_asymptote", "'a_z_wingtip'")
    with pytest.raises(SignalError) as err:
        with_derivatives(rigid, {"Lpp": 1.0})
    _one_line(err, "no derivative named 'Lpp'")
    assert issubclass(SignalError, WorkbenchError) and issubclass(ModelError, WorkbenchError)
