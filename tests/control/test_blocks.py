"""Blocks against their closed forms (Eqns 6.1-6.7 and C.33-C.34 of the dissertation)."""
import math

import numpy as np
import pytest

from workbench.control import blocks as B
from workbench.control.plant_fits import crossfeed_gain, fit_inverse_plant
from workbench.control.structural_feedback import modal_acceleration_weights
from workbench.errors import ArchitectureError
from workbench.lti import LinearModel, load_model

W = np.logspace(-2, 2, 300)


@pytest.mark.parametrize("block", [
    B.acah_command_model("lateral"), B.acah_command_model("longitudinal"),
    B.first_order_command_model("heave"), B.first_order_command_model("yaw"),
    B.first_order_command_model("trc"), B.PadeDelay(0.08, 3), B.Notch(16.6, 0.05, 0.7),
    B.PIDFeedback(2.0, 0.4, 0.3, 0.02),
    B.PIDFeedback(0.01, 10.0), B.PIDFeedback(0.01, 10.0, integral_leak=0.1),    # structural PI, Eqn 6.7
    B.Actuator(),
    B.TurbulenceFilter(0.1, 1.0)])
def test_realisation_matches_closed_form(block):
    H = block.freqresp(W)[:, 0, 0]
    assert np.max(np.abs(H - block.transfer(W)) / np.abs(block.transfer(W))) < 1e-12


def test_command_model_defaults_sec_6_1_3():
    lat, lon = B.acah_command_model("lateral"), B.acah_command_model("longitudinal")
    assert (lat.gain, lat.natural_frequency, lat.damping) == (0.2, 1.0, 1.0)
    assert lon.damping == 1.45
    heave, yaw, trc = (B.first_order_command_model(k) for k in ("heave", "yaw", "trc"))
    assert (heave.gain, heave.time_constant) == (10.0, 0.76)
    assert (yaw.gain, yaw.time_constant) == (0.15, 0.7)
    assert (trc.gain, trc.time_constant) == (10.0, 5.0)
    # Eqn 6.1: DC gain K, and -90 deg at the natural frequency
    m = lat.model()
    assert m.dcgain()[0, 0] == pytest.approx(0.2)
    assert np.angle(lat.transfer([1.0])[0], deg=True) == pytest.approx(-90.0)
    # the derivative outputs are the derivatives: d1 = s d0, d2 = s^2 d0
    H = m.freqresp(W)[:, :, 0]
    assert np.allclose(H[:, 1], 1j * W * H[:, 0], rtol=1e-12)
    assert np.allclose(H[:, 2], (1j * W) ** 2 * H[:, 0], rtol=1e-10)
    # Eqn 6.2: magnitude K/sqrt(2) at 1/tau
    assert abs(heave.transfer([1 / 0.76])[0]) == pytest.approx(10 / math.sqrt(2))


def test_notch_depth_and_unit_gain_away_from_it():
    n = B.Notch(16.6, 0.05, 0.7)
    assert abs(n.transfer([16.6])[0]) == pytest.approx(0.05 / 0.7)
    assert abs(n.transfer([1e-3])[0]) == pytest.approx(1.0, abs=1e-6)
    assert abs(n.transfer([1e5])[0]) == pytest.approx(1.0, abs=1e-3)


def test_pade_delay_is_allpass_with_the_delay_phase():
    d = B.PadeDelay(0.05, 2)
    assert np.allclose(np.abs(d.transfer(W)), 1.0, atol=1e-12)
    # phase equals -w T at low frequency (Pade matches the Taylor series to order 2n)
    assert np.angle(d.transfer([1.0])[0]) == pytest.approx(-0.05, rel=1e-8)


def test_actuator_8hz_and_delay():
    a = B.Actuator()
    wn = 2 * math.pi * 8.0
    assert np.angle(a.transfer([wn])[0], deg=True) == pytest.approx(-90.0)
    assert abs(a.transfer([wn])[0]) == pytest.approx(1 / (2 * 0.7))
    assert a.equivalent_delay == pytest.approx(1.4 / wn)


def test_loes_fit_recovers_a_first_order_plant():
    K, T = -0.7, 0.45
    plant = LinearModel([[-1 / T]], [[K / T]], [[1.0]], inputs=["d"], outputs=["q"])
    inv = fit_inverse_plant(plant, "d", "q")
    assert inv.gain == pytest.approx(K, rel=1e-6)
    assert inv.time_constant == pytest.approx(T, rel=1e-6)
    assert inv.fit_cost < 1e-8
    # the inverse cancels the plant: (T s + 1)/K * K/(T s + 1) = 1
    assert np.allclose(inv.transfer(W) * inv.fitted_response(W), 1.0)


def test_crossfeed_eqn_6_5_cancels_the_off_axis_response():
    plant = load_model("hover_latdir_multibody")
    g = crossfeed_gain(plant, "dlat", "dped", "r")
    w = np.logspace(np.log10(0.5), np.log10(5.0), 20)
    G = plant.freqresp(w, inputs=["dlat", "dped"], outputs=["r"])[:, 0, :]
    without, with_cf = np.abs(G[:, 0]), np.abs(G[:, 0] + g * G[:, 1])
    assert np.all(with_cf < 0.5 * without)
    assert np.linalg.norm(with_cf) < 0.3 * np.linalg.norm(without)


def test_pid_integral_tied_to_ratio_times_p():
    pid = B.PIDFeedback(3.0, B.integral_ratio_for_crossover(2.0))
    assert B.integral_ratio_for_crossover(2.0) == pytest.approx(0.4)
    s = 1j * 1e-4
    assert pid.transfer([1e-4])[0] * s == pytest.approx(3.0 * 0.4, rel=1e-3)


def test_pid_paths_are_the_filters_the_architecture_wires():
    """Each path of a feedback entry, wired on its own with its gain left to the LFT
    (``PIDFeedback.path_filter``), is its closed form: P 1, I 1/(s + leak), D s/(tau s + 1); the
    block is their gain-weighted sum with I = R P (Sec. 6.1.7.1; Eqn 6.7 with the leak)."""
    s = 1j * W
    tau, leak = 0.02, 0.1
    closed = {"P": np.ones_like(s), "I": 1 / (s + leak), "D": s / (tau * s + 1)}
    for kind, want in closed.items():
        model = B.transfer_function_model(*B.PIDFeedback.path_filter(kind, tau, leak), "e", "u", kind)
        assert np.max(np.abs(model.freqresp(W)[:, 0, 0] - want) / np.abs(want)) < 1e-12
    pid = B.PIDFeedback(2.0, 0.4, 0.3, tau, leak)
    assert pid.path_gains() == pytest.approx({"P": 2.0, "I": 0.8, "D": 0.3})
    total = sum(g * closed[k] for k, g in pid.path_gains().items())
    assert np.max(np.abs(pid.transfer(W) - total) / np.abs(total)) < 1e-12
    with pytest.raises(ArchitectureError, match="unknown feedback path"):
        B.PIDFeedback.path_filter("Q")


def test_modal_acceleration_eqn_6_6():
    w = modal_acceleration_weights("a_left", "a_right", "p_dot", 38.7)
    assert w == {"a_left": 0.5, "a_right": -0.5, "p_dot": -38.7}
    w = modal_acceleration_weights("a_left", "a_right", "w_dot", 1.0, symmetric=True)
    assert w == {"a_left": 0.5, "a_right": 0.5, "w_dot": -1.0}
    # on the multibody lat/dir model the isolated signal is exactly 32.5 eta_ddot (Eqn 5.42)
    plant = load_model("hover_latdir_multibody")
    w = modal_acceleration_weights("a_z_wingtip", None, "p_dot", -38.7)
    rows = plant.output_index(list(w))
    C = sum(wt * plant.C[i] for wt, i in zip(w.values(), rows))
    D = sum(wt * plant.D[i] for wt, i in zip(w.values(), rows))
    ie = plant.state_index("eta_dot")[0]
    assert np.allclose(C, 32.5 * plant.A[ie]) and np.allclose(D, 32.5 * plant.B[ie])


def test_nacelle_gains_place_8_rad_s():
    J, c, k = 2.0, 0.3, 5.0
    P, D = B.nacelle_gains(J, c, k, 8.0, 0.9)
    nac = LinearModel([[0, 1], [-k / J, -c / J]], [[0], [1 / J]], np.eye(2), inputs=["torque"],
                      outputs=["angle", "rate"])
    ctrl = B.NacelleController(P, 0.0, D).model()
    closed = nac.append(ctrl).connect([("angle", "nacelle/angle"), ("rate", "nacelle/rate"),
                                       ("nacelle/torque", "torque")], inputs=["nacelle/angle_cmd"],
                                      outputs=["angle"])
    lam = closed.eig()
    assert np.allclose(np.abs(lam), 8.0)
    assert np.allclose(-lam.real / np.abs(lam), 0.9)
    assert closed.dcgain()[0, 0] == pytest.approx(P / (P + k))
    assert ctrl.metadata["limit_deg"] == 9.0 and ctrl.metadata["trim_deg"] == 86.0
