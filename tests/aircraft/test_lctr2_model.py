"""LCTR2 model (models/lctr2.yaml): state and trim-unknown counts of Sec. 4.2.1, 4.2.3 and 4.3.1
(see tests/support/lctr2.py for the variants and the hover trim count without alpha and beta)."""
import math

import pytest

from tests.support.lctr2 import KNOT, TrimCondition, TrimProblem, lctr2
from tests.support.trims import assert_same_trim
from workbench.aircraft.trim import trim


@pytest.mark.parametrize("wing_modes, nacelles, expected", [
    (None, False, 47),      # Rigid Wing (Sec. 4.2.3)
    (2, False, 55),         # Flex Wing, two modes per wing (Sec. 4.2.3)
    (3, False, 59),         # three modes per wing (Sec. 4.2.1)
    (3, True, 63),          # with dynamic nacelles (Sec. 4.3.1)
])
def test_state_counts_match_sec_4_2_and_4_3(wing_modes, nacelles, expected):
    aircraft = lctr2(wing_modes, nacelles)
    states = aircraft.states
    assert len(states) == expected
    # the make-up of Sec. 4.2.1: 9 rigid, 3 inflow per rotor, 16 blade states per rotor
    assert states[:9] == ("u", "v", "w", "p", "q", "r", "phi", "theta", "psi")
    assert sum(".lambda_" in s for s in states) == 6
    assert sum(".xi" in s for s in states) == 2 * 4 * 2 * 2
    assert sum(s.startswith("wing_") for s in states) == 2 * 2 * (wing_modes or 0)
    assert sum(s.startswith("nacelle_") for s in states) == (4 if nacelles else 0)


@pytest.mark.parametrize("nacelles, torques", [(False, 0), (True, 2)])
def test_trim_unknowns_match_sec_4_2_1(nacelles, torques):
    """48 unknowns in forward flight (Sec. 4.2.1), +2 nacelle torques (Sec. 4.3.1); in hover
    alpha and beta do not exist (zero speed) and are dropped with the two equations they pair
    with, so 46 (+2)."""
    aircraft = lctr2(3, nacelles)
    for speed_kt, rigid, total in ((0.0, 6, 46), (40.0, 8, 48)):
        problem = TrimProblem(aircraft, TrimCondition(speed=speed_kt * KNOT))
        names = problem.names
        assert problem.blade_one == ("rotor_right", "rotor_left")
        # the residual is evaluated at a quarter of the 16 azimuths, the rest by blade symmetry
        assert len(problem.psi) == 16 and problem.evaluated_azimuths == 4
        # 8 rigid-body unknowns in forward flight, 6 in hover (no alpha, beta)
        assert len([n for n in names if n in ("dlat", "dlon", "dcol", "dped", "alpha", "beta",
                                              "phi", "theta")]) == rigid
        assert sum(".lambda_" in n for n in names) == 6
        # blade 1 only: 7 unknowns (constant + 3 harmonics) per mode and rotor, 2 x 2 x 7
        blade = [n for n in names if ".xi" in n]
        assert len(blade) == 2 * 2 * 7
        assert all(n.split(".", 1)[1].split("_")[1] == "1" for n in blade)
        assert sum(n.startswith("wing_") for n in names) == 6      # one constant per wing mode
        assert sum(n.startswith("tau_") for n in names) == torques
        assert len(names) == len(problem.labels) == total + torques


@pytest.mark.slow
@pytest.mark.parametrize("nacelles, speed_kt", [(False, 0.0), (True, 15.0)])
def test_blade_one_trim_equals_the_every_blade_trim(nacelles, speed_kt):
    """The trim of blade 1's harmonics against the trim of every blade's (blades="all"), and
    the redundancy that makes them equal: in the every-blade trim blade b's harmonic k is blade
    1's rotated by k * 2 pi (b - 1) / 4. 15 kt, not 40: the LCTR2 model has no trim beyond about
    20 kt on either path (tests/benchmarks/bench_trim.py)."""
    aircraft = lctr2(3, nacelles)
    condition = TrimCondition(speed=speed_kt * KNOT)
    every = trim(aircraft, condition, blades="all", tol=1e-11)
    one = trim(aircraft, condition, tol=1e-11)
    assert_same_trim(aircraft, condition, every, one)
    y = every.unknowns
    for rotor in ("rotor_right", "rotor_left"):
        for mode in ("xi1", "xi2"):
            for b in range(2, 5):
                assert y[f"{rotor}.{mode}_{b}"] == pytest.approx(y[f"{rotor}.{mode}_1"],
                                                                  rel=1e-8, abs=1e-10)
                for k in range(1, 4):
                    c1, s1 = y[f"{rotor}.{mode}_1_{k}c"], y[f"{rotor}.{mode}_1_{k}s"]
                    shift = k * 2 * math.pi * (b - 1) / 4
                    # x_b(psi) = x_1(psi + shift)
                    cb = c1 * math.cos(shift) + s1 * math.sin(shift)
                    sb = -c1 * math.sin(shift) + s1 * math.cos(shift)
                    assert y[f"{rotor}.{mode}_{b}_{k}c"] == pytest.approx(cb, abs=1e-9)
                    assert y[f"{rotor}.{mode}_{b}_{k}s"] == pytest.approx(sb, abs=1e-9)
