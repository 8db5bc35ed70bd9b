"""XV-15 model (models/xv15.yaml) against Sec. 4.1.1 (27 states, 28 trim unknowns with rigid
wings and one blade mode) and the GTRS hover trim (NASA CR-166536): thrust about 7,330 lb per
rotor at 13,000 lb within 5 %, pitch attitude about 1.1 deg nose up within 1 deg, and the
attitude against a closed-form pendulum balance of the download moment about the hubs.
Where the download and the attitude come from, and their uncertainties: docs/validation_xv15.md.
"""
from pathlib import Path

import casadi as ca
import numpy as np
import pytest

from workbench.aircraft.aircraft_data import aircraft_from_mapping, load_aircraft
from workbench.aircraft.trim import TrimCondition, TrimProblem, trim
from workbench.config import load_yaml, loads_yaml

MODEL = Path(__file__).parents[2] / "models" / "xv15.yaml"
AIRFOIL = Path(__file__).parents[2] / "models" / "airfoils" / "naca64a223.yaml"
KNOT = 1.6878098571011957
GTRS_THRUST_LB, GTRS_THETA_DEG, WEIGHT_LB = 7330.0, 1.1, 13000.0
RHO, RADIUS, OMEGA, G = 0.0023769, 12.5, 61.68, 32.174


@pytest.fixture(scope="module")
def xv15():
    return load_aircraft(MODEL)


@pytest.fixture(scope="module")
def hover(xv15):
    return trim(xv15, TrimCondition())


def ca_dm(expression):
    """A constant CasADi expression (the undeformed geometry) as numbers."""
    return ca.evalf(expression)


def _thrust(result):
    """Thrust per rotor (lb) from the trimmed uniform inflow: steady Pitt-Peters in hover is
    momentum theory, ``T = 2 rho A (lambda_0 Omega R)^2``."""
    lam = result.unknowns["rotor_right.lambda_0"]
    assert result.unknowns["rotor_left.lambda_0"] == pytest.approx(lam, rel=1e-9)
    return 2 * RHO * np.pi * RADIUS**2 * (lam * OMEGA * RADIUS) ** 2


def test_public_data_and_states_of_sec_4_1_1(xv15):
    mass, cg, _ = xv15.mass_properties()
    assert mass * G == pytest.approx(WEIGHT_LB, rel=1e-3)
    np.testing.assert_allclose(cg, 0.0, atol=1e-2)
    rotor = xv15.bodies["rotor_right"].model.rotor.data
    assert rotor.solidity == pytest.approx(0.089, abs=0.001)
    assert rotor.rotation_speed * 60 / (2 * np.pi) == pytest.approx(589.0, abs=0.5)
    # rigid wings: wing bodies without modal states
    assert all(xv15.bodies[w].n_modes == 0 for w in ("wing_right", "wing_left"))
    # 9 rigid + 3 inflow per rotor + 3 blades x (flap, flap rate) per rotor = 27
    assert len(xv15.states) == 27
    assert sum(".lambda_" in s for s in xv15.states) == 6
    assert sum(".beta" in s for s in xv15.states) == 12


def test_trim_unknowns_of_sec_4_1_1(xv15):
    """28 = 8 rigid + 2 x 3 inflow + 2 x 7 flapping (constant + 3 harmonics of blade 1; the other
    blades follow it shifted in azimuth, workbench.aircraft.trim) in forward flight; in hover
    alpha and beta do not exist, so 26. The rigid wings add none."""
    for speed_kt, rigid in ((0.0, 6), (40.0, 8)):
        names = TrimProblem(xv15, TrimCondition(speed=speed_kt * KNOT)).names
        assert not any(n.startswith("wing_") for n in names)
        blade = [n for n in names if ".beta_" in n]
        assert all(n.split(".beta_")[1].split("_")[0] == "1" for n in blade)
        assert len(blade) == 2 * 7
        assert sum(".lambda_" in n for n in names) == 6
        assert len(names) == rigid + 6 + 2 * 7 == (28 if speed_kt else 26)


def test_hover_trim_against_gtrs(xv15, hover):
    assert hover.max_residual < 1e-9
    thrust = _thrust(hover)
    assert thrust == pytest.approx(GTRS_THRUST_LB, rel=0.05)
    theta_deg = np.rad2deg(hover.unknowns["theta"])
    assert abs(theta_deg - GTRS_THETA_DEG) < 1.0
    assert theta_deg > 0.0            # nose up, as GTRS: the download acts aft of the mast


def _airfoil_broadside_drag(incidence: float) -> float:
    """C_D of the wing section in the hover wake from the airfoil file's numbers (closed
    form of the flat-plate branch): the wake is normal to the untwisted chord, so the section
    angle is ``-90 deg + incidence`` and ``C_D = cd0 + C_D90 sin^2(alpha - alpha_0)``."""
    foil = load_yaml(AIRFOIL)
    alpha = -np.pi / 2 + incidence - np.deg2rad(foil["zero_lift_angle_deg"])
    return foil["cd0"] + foil["normal_drag"] * np.sin(alpha) ** 2


def test_download_is_momentum_wake_times_broadside_drag_times_area(xv15, hover):
    """Independent estimate of the download from the model's own trimmed inflow: the wake
    speed at the wing ``k lambda_0 Omega R`` (``k = 1 + z / sqrt(z^2 + R^2)``, the vortex-
    cylinder wake at the depth ``z`` of the wing below the disk, taken from the model's hub
    and wing positions), the section's broadside drag and the planform under each disk:
    ``D = 2 x 1/2 rho (k v)^2 C_D c L``. The model's download is the thrust surplus
    ``2 T - W`` against the same aircraft trimmed without the wake (velocity factor 0), which
    removes the small shaft tilt and hub-force effects that are not download."""
    text = MODEL.read_text()
    assert text.count("velocity_factor: 1.352") == 2
    source = str(MODEL)
    dry = aircraft_from_mapping(loads_yaml(text.replace("velocity_factor: 1.352",
                                                        "velocity_factor: 0.0"), source=source),
                                source=source)
    baseline = trim(dry, TrimCondition())
    assert baseline.max_residual < 1e-9
    weight = xv15.mass_properties()[0] * G
    # without the wake the rotors carry the weight (blade weight included)
    assert 2 * _thrust(baseline) == pytest.approx(weight, rel=0.005)
    download = 2 * _thrust(hover) - 2 * _thrust(baseline)

    wing = xv15.bodies["wing_right"]
    hub_z = float(xv15.motions["rotor_right"].position[2])
    wing_z = float(xv15.motions["wing_right"].position[2])
    depth = wing_z - hub_z
    k = 1 + depth / np.hypot(depth, RADIUS)
    assert k == pytest.approx(wing.wake["velocity_factor"], abs=1e-3)
    chord, span = float(wing.data.at("chord", 0.0)), wing.data.length
    incidence = float(wing.data.at("twist", 0.0))
    v = hover.unknowns["rotor_right.lambda_0"] * OMEGA * RADIUS
    expected = 2 * 0.5 * RHO * (k * v) ** 2 * _airfoil_broadside_drag(incidence) * chord * span
    assert download == pytest.approx(expected, rel=0.03)
    # about 13 % of the thrust: the order of published XV-15 hover download (10-15 %) and of
    # the GTRS trim (1,660 lb, 11.3 %)
    fraction = download / (2 * _thrust(hover))
    assert 0.10 < fraction < 0.15


def test_attitude_is_the_pendulum_balance_of_the_download_moment(xv15, hover):
    """Closed-form hover attitude: the aircraft hangs from its hubs. About the hub line, the
    nose-up moments of the download ``D`` (acting at ``x_d`` aft of the mast) and of the wing's
    forward force ``F_x`` (the section lift in the wake, at the wing ``z_w - z_h`` below the
    hubs), plus the hub springs' moment ``K (epsilon - theta)`` (``K = 2 x (N/2) K_beta``; the
    tip-path plane tilted aft by ``epsilon = F_x / 2T`` to balance ``F_x``), are balanced by
    the pendulum moment of the weight and the download, ``theta (W h + D (z_w - z_h))``.
    Section forces from the airfoil file's flat-plate closed forms (``C_L = (C_D90/2)
    sin 2 alpha'``, ``C_D = cd0 + C_D90 sin^2 alpha'``, centre of pressure ``|sin alpha'|/4``
    chords aft of the aerodynamic centre), geometry from the model's frames."""
    wing = xv15.bodies["wing_right"]
    motion = xv15.motions["wing_right"]
    S = np.array(ca_dm(motion.S))
    root = np.array(ca_dm(motion.position)).ravel()
    hub = np.array(ca_dm(xv15.motions["rotor_right"].position)).ravel()
    chord, span = float(wing.data.at("chord", 0.0)), wing.data.length
    ac = float(wing.data.at("ac_offset", 0.0))
    foil = load_yaml(AIRFOIL)
    alpha = (-np.pi / 2 + float(wing.data.at("twist", 0.0))
             - np.deg2rad(foil["zero_lift_angle_deg"]))
    v = hover.unknowns["rotor_right.lambda_0"] * OMEGA * RADIUS
    k = wing.wake["velocity_factor"]
    qS = 2 * 0.5 * RHO * (k * v) ** 2 * chord * span                 # both panels
    download = qS * _airfoil_broadside_drag(float(wing.data.at("twist", 0.0)))
    forward = -qS * 0.5 * foil["normal_drag"] * np.sin(2 * alpha)
    # mean of the swept elastic axis, forward to the ac, aft to the centre of pressure
    x_d = (root[0] + 0.5 * span * S[0, 0] + ac * S[1, 0]
           - 0.25 * chord * abs(np.sin(alpha)) * S[1, 0])
    weight = xv15.mass_properties()[0] * G
    thrust = _thrust(hover)
    rotor = xv15.bodies["rotor_right"].model.rotor.data
    spring = 2 * rotor.n_blades / 2 * rotor.hinge_spring
    below = root[2] - hub[2]                                           # wing below the hubs
    epsilon = forward / (2 * thrust)
    theta = ((-download * (x_d - hub[0]) + forward * below + spring * epsilon)
             / (weight * (0.0 - hub[2]) + download * below + spring))
    assert x_d < hub[0]                                   # the download acts aft of the mast
    assert np.rad2deg(hover.unknowns["theta"]) == pytest.approx(np.rad2deg(theta), rel=0.15)
