"""A sinusoidal stick saturates the actuator's rate where OlpOpG1 predicts the onset.

Independent source: the spec OlpOpG1 (frequency domain, ``w A |F(jw)| = R`` on the linear
stick -> actuator path) evaluated by the design's spec set; the simulation flies the loop with the
true rate limit (position limits off: at 5 in both designs hit the 10 in position stop below the
rate onset, which the OLOP criterion is not about). Asserted: no rate saturation at 0.9 w_on,
saturation at 1.1 w_on, and the bisected onset within 10 % of the spec's (measured: yaw 2.995
vs 2.993 rad/s, heave 4.629 vs 4.634 rad/s, 0.1 %).
"""
import math

import pytest

from workbench.simulation import ClosedLoopSimulation
from workbench.simulation.olop_onset import saturates_at, saturation_onset


@pytest.mark.parametrize("name,axis", [("latdir", "yaw"), ("heave", "heave")])
def test_rate_saturation_begins_at_the_olop_onset(request, name, axis):
    design = request.getfixturevalue(name)
    g = design.initial_gains
    i = design.spec_index(f"OlpOpG1.{axis}")
    onset = design.evaluate(g).results[i].raw["onset_frequency"]
    amplitude = design.specs[i].params["stick_amplitude"]
    assert design.specs[i].params["rate_limit"] == design.architecture.actuator_limits()[axis]["rate_limit"]
    sim = ClosedLoopSimulation(design.architecture, g, position_limits=False)
    assert saturates_at(sim, axis, amplitude, 0.9 * onset) == 0.0
    assert saturates_at(sim, axis, amplitude, 1.1 * onset) > 0.0
    found = saturation_onset(sim, axis, amplitude, 0.8 * onset, 1.25 * onset)
    assert math.isfinite(found) and abs(found / onset - 1) < 0.1
