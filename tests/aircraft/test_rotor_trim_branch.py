"""The isolated-rotor trim in forward flight lands on the branch continuous with hover.

Independent source: continuation in advance ratio. Stepping mu from hover to 0.2 in small steps,
each trim started from the last, follows the physical solution branch (a small change of mu moves
the solution a little); a trim started cold at mu = 0.2 must reach the same solution, and its
coning must stay small (a few degrees: the UH-60A tail rotor has a Lock number of about 3-4, so
beta_0 ~ gamma theta_0 / 8). The previous rotor Newton (a max-norm growth limit) jumped to a
spurious root with 95 deg of coning here.
"""
import math
from pathlib import Path

import numpy as np
import pytest

from workbench.aircraft.rotor import load_rotor

ROTOR = Path(__file__).parents[2] / "models" / "rotors" / "uh60a_tail.yaml"


def _trim(rotor, analysis, mu, initial=None):
    hub = rotor.hub_motion(mu=mu, gravity=analysis["gravity"])
    return rotor.trim(collective=math.radians(8.0), hub=hub, n_harmonics=analysis["n_harmonics"],
                      n_azimuth=analysis["n_azimuth"], initial=initial)


def test_cold_trim_at_mu_0_2_matches_continuation_from_hover():
    """Cold start at mu 0.2 equals the continuation from hover (relative 1e-8 on C_T and every
    unknown, the Newton's 1e-11 residual tolerance leaves far less) with coning below 10 deg."""
    rotor, analysis = load_rotor(ROTOR)
    step = None
    for mu in np.linspace(0.0, 0.2, 9):
        step = _trim(rotor, analysis, float(mu), initial=step)
    cold = _trim(rotor, analysis, 0.2)
    assert cold.outputs["C_T"] == pytest.approx(step.outputs["C_T"], rel=1e-8)
    for name, value in step.unknowns.items():
        assert abs(cold.unknowns[name] - value) <= 1e-8 * max(1.0, abs(value)), name
    # the flap angle's constant harmonic of blade 1 (``beta_1``; ``beta_1_1c`` etc. are cyclic)
    coning = [v for k, v in cold.unknowns.items() if k.startswith("beta") and k.count("_") == 1]
    assert coning and all(abs(b) < math.radians(10.0) for b in coning), cold.unknowns
