"""LCTR2 hover structural dynamics against Sec. 4.2.2: the first flap frequency (1.44/rev) and the
coupled aircraft wing modes (antisymmetric beam ~16.5, antisymmetric chord ~14.5, symmetric
beam ~9.9, symmetric chord ~12 rad/s), on the 59-state model with the nacelles fixed (the
validation model of Sec. 4.2.2), and the beam-theory roll coupling of Eqns 5.53-5.58."""
import numpy as np
import pytest

from tests.support.lctr2 import RADIUS, TIP_ARM, hover_model, lctr2, structural_modes


def test_first_flap_frequency_is_1p44_per_rev():
    """Sec. 4.2.2: 'The first flap mode from HeliUM is at 1.44/rev' (CAMRAD 1.43/rev)."""
    for side in ("right", "left"):
        blade = lctr2(3, False).bodies[f"rotor_{side}"].model.rotor.blade
        omega = lctr2(3, False).bodies[f"rotor_{side}"].model.rotation_speed
        flap = [f for f, label in zip(blade.frequencies, blade.labels) if label == "flap"]
        assert flap[0] / omega == pytest.approx(1.44, abs=0.03)
        # the two modes kept are flap and lag (Sec. 4.2.2: 'two rotor modes; flap and lag')
        assert sorted(blade.labels) == ["flap", "lag"]


@pytest.mark.slow
def test_coupled_wing_modes_match_sec_4_2_2():
    """Sec. 4.2.2: antisymmetric beam ~16.5, antisymmetric chord ~14.5 rad/s (the two the
    stiffness was tuned to), symmetric beam 9.9 ("the first symmetric coupled rigid-body/wing
    mode from the model occurs at 9.9 rad/sec") within 5 %, symmetric chord ~12 within 10 %.
    The symmetric modes are not tuned: they follow from the mass data (tip group against the
    free fuselage in heave, surge and pitch), chosen in models/lctr2.yaml by the parametric
    study tests/benchmarks/lctr2_tuning.py. Measured with the wing aerodynamics and rotor-wake
    download of Sec. 4.2.1: 16.51, 14.51, 9.83 (-0.7 %), 11.67 (-2.8 %) rad/s."""
    modes = structural_modes(hover_model(3, False))
    assert modes["beam1_antisym_wing"][0] == pytest.approx(16.5, rel=0.05)
    assert modes["chord1_antisym_wing"][0] == pytest.approx(14.5, rel=0.05)
    assert modes["beam1_sym_wing"][0] == pytest.approx(9.9, rel=0.05)
    assert modes["chord1_sym_wing"][0] == pytest.approx(12.0, rel=0.10)
    for name in ("beam1_antisym_wing", "chord1_antisym_wing", "beam1_sym_wing",
                 "chord1_sym_wing"):
        frequency, damping, share = modes[name]
        assert share == pytest.approx(1.0)          # the wing coordinate dominates its mode
        # stable; below the 6 % of the bare-wing modes for the chord modes, whose modal mass is
        # mostly nacelle and rotor (undamped bodies)
        assert damping > 0.015


def test_beam_theory_roll_coupling_of_eqns_5_53_to_5_58():
    """Eqns 5.53-5.58: a tip force P deflects a cantilever by w = P L^3 / (3 EI), so the root
    carries P (L + y_root) about the CG: p_dot = -2 (3 EI / L^3)(L + y_root) R eta / Ixx_fus.
    With the dissertation's numbers (EI 5.073e8 lb ft^2, L = 38.71 ft, Ixx 4.16e5 slug ft^2,
    y_root = 0) it is -158.7 (Eqn 5.58); with ours it must be close to both."""
    dissertation = -2 * 3 * 5.073e8 * RADIUS / (38.71**2 * 4.16e5)
    assert dissertation == pytest.approx(-158.7, abs=0.1)
    aircraft = lctr2(2, False)
    wing = aircraft.bodies["wing_right"]
    EI, L = float(wing.beam.data.EI_flap[0]), wing.beam.length
    y_root = TIP_ARM - L
    fuselage = aircraft.bodies["fuselage"]
    cabin = aircraft.bodies["cabin"]
    ixx = fuselage.inertia[0, 0] + cabin.mass * float(np.sum(np.asarray(
        aircraft.tree.specs["cabin"].offset)[1:] ** 2))
    assert ixx == pytest.approx(4.16e5, rel=1e-3)    # Eqn 5.57's fuselage-only roll inertia
    ours = -2 * 3 * EI / L**3 * (L + y_root) * RADIUS / ixx
    assert ours == pytest.approx(dissertation, rel=0.25)
