"""Crossings at and beyond a spec's range edges (the edge rule of ``workbench.specs.ranges``):
a crossover that moves through the 12 rad/s edge of the rigid-body range as the loop gain grows
is found by StbMgG1 and CrsMnG2 alike, on both sides of the edge, with margins equal to the
independent values (the crossover solved with scipy's brentq on the transfer function, the phase
margin from its phase; python-control's ``stability_margins`` on the same rational loop), so the
spec never reads Level 1 without a crossing when one lies just outside its range.
"""
from __future__ import annotations

import math

import control as ct
import numpy as np
import pytest
from scipy import optimize

from workbench.control.analysis import Response
from workbench.specs import get_spec_class
from workbench.specs.ranges import evaluated_range

#: Loop L = K / (s (s/p1 + 1) (s/p2 + 1)): crossover ~ K at low K, phase margin
#: 90 - atan(wc/p1) - atan(wc/p2) deg, poor above 10 rad/s (19 deg at 12.3 rad/s).
P1, P2 = 15.0, 20.0


def loop(K, w):
    s = 1j * np.asarray(w, dtype=float)
    return K / (s * (s / P1 + 1.0) * (s / P2 + 1.0))


class LoopAnalysis:
    """The Analysis contract reduced to one broken loop whose only gain is K (exact derivative
    dL/dK = L/K)."""

    gain_names = ("K",)

    def __init__(self, K):
        self.gains = np.array([float(K)])

    def axes(self):
        return ["roll"]

    def with_gains(self, gains):
        return LoopAnalysis(gains[0])

    def response(self, kind, axis, w, gradient=False):
        value = loop(self.gains[0], w)
        return Response(np.asarray(w, dtype=float), value, (value / self.gains[0])[:, None] if gradient else None)


def true_crossover(K):
    return optimize.brentq(lambda w: abs(loop(K, w)) - 1.0, 1e-3, 1e3, xtol=1e-14)


def true_phase_margin(K):
    wc = true_crossover(K)
    return 180.0 + math.degrees(np.angle(loop(K, wc)))


GAINS = np.linspace(9.0, 22.0, 53)   # crossover 7.5 -> 13.5 rad/s, phase margin 43 -> 14 deg


def _spec(name, **params):
    return get_spec_class(name)("roll", **params)


@pytest.mark.parametrize("w_high", [8.0, 12.0])
def test_crossover_through_the_upper_edge_is_found_on_both_sides(w_high):
    """For every K the phase margin StbMgG1 reports is the loop's own (brentq, 1e-7 deg), at the
    true crossover, whether that lies inside the range or beyond its upper edge; CrsMnG2 reads the
    same crossover (never the edge value)."""
    stb = _spec("StbMgG1", w_range=(0.1, w_high))
    crs = _spec("CrsMnG2", w_range=(0.1, w_high))
    sides = set()
    for K in GAINS:
        analysis = LoopAnalysis(K)
        res = stb.evaluate(analysis, gradient=True)
        wc = true_crossover(K)
        sides.add(wc > w_high)
        assert res.raw["phase_margin_frequency"] == pytest.approx(wc, rel=1e-9)
        assert res.raw["phase_margin_deg"] == pytest.approx(true_phase_margin(K), abs=1e-7)
        assert res.raw["phase_margin_where"] == ("above range" if wc > w_high else "in range")
        assert crs.evaluate(analysis).raw == pytest.approx(wc, rel=1e-9)
    assert sides == {False, True}, "the sweep must carry the crossover through the edge"


def test_spec_values_are_continuous_through_the_edge_and_never_level_1_without_a_crossing():
    """Through the 8 rad/s edge (a narrowed range, so the poor-margin region lies beyond it),
    StbMgG1's normalized value changes by no more than its slope allows between neighbouring K
    (continuity: the largest jump is bounded by the finite-difference slope times dK, with a
    factor 3 of slack for curvature), and where the crossover lies outside with a Level 3 phase
    margin the spec says Level 3."""
    spec = _spec("StbMgG1", w_range=(0.1, 8.0))
    values, slopes = [], []
    for K in GAINS:
        res = spec.evaluate(LoopAnalysis(K), gradient=True)
        values.append(res.normalized)
        slopes.append(abs(res.gradient[0]))
        if true_phase_margin(K) < spec.params["pm_level23"]:
            assert res.level == 3, (K, res.raw)
    dK = GAINS[1] - GAINS[0]
    jumps = np.abs(np.diff(values))
    assert np.all(jumps <= 3.0 * dK * np.maximum(slopes[:-1], slopes[1:]) + 1e-12), jumps
    assert min(true_phase_margin(K) for K in GAINS) < spec.params["pm_level23"]


def test_margins_agree_with_python_control_on_the_rational_loop():
    """python-control's stability_margins on L = K/(s(s/15+1)(s/20+1)) (its PM and crossover, its
    GM at the phase crossover sqrt(15*20) rad/s) equals StbMgG2's, whose 10-40 rad/s range holds
    the phase crossing, and StbMgG1's crossover where it lies beyond 12 rad/s."""
    K = 14.0
    sys = ct.tf([K], np.polymul([1.0 / P1, 1.0, 0.0], [1.0 / P2, 1.0]))
    gm, pm, wpc, wgc = ct.margin(sys)
    rigid = _spec("StbMgG1").evaluate(LoopAnalysis(K)).raw
    structural = _spec("StbMgG2").evaluate(LoopAnalysis(K)).raw
    assert rigid["phase_margin_deg"] == pytest.approx(pm, abs=1e-6)
    assert rigid["phase_margin_frequency"] == pytest.approx(wgc, rel=1e-7)
    assert structural["gain_margin_upper_db"] == pytest.approx(20 * math.log10(gm), abs=1e-6)
    assert structural["gain_margin_upper_frequency"] == pytest.approx(wpc, rel=1e-7)
    assert structural["gain_margin_lower_db"] == -math.inf


def test_a_loop_far_below_0_db_at_the_lower_edge_leaves_the_range_as_it_is():
    """The rigid crossover (~2 rad/s) of a typical loop lies below the structural range 10-40
    rad/s with the loop ~14 dB down at 10 rad/s: the structural range is not extended (that
    crossover belongs to the rigid-body range)."""
    K = 2.0
    assert 20 * math.log10(abs(loop(K, 10.0))) < -8.0
    rng = evaluated_range(lambda w: loop(K, w), (10.0, 40.0), 8.0)
    assert rng.evaluated == (10.0, 40.0) and not rng.undecided
    assert _spec("StbMgG2").evaluate(LoopAnalysis(K)).raw["phase_margin_deg"] == math.inf


def test_a_loop_still_above_0_db_a_decade_beyond_the_edge_is_not_evaluable():
    """K = 1e4 (an unstable loop whose gain is still above -6 dB at 120 rad/s): its crossover is out of the
    rigid-body spec's reach: Level 3 with that reason, not Level 1."""
    res = _spec("StbMgG1").evaluate(LoopAnalysis(1e4))
    assert res.level == 3 and "out of this spec's reach" in res.raw["not_evaluable"]
