"""Small sticks: the nonlinear closed loop flies as the linear one, with a nonlinearity error of the
order the aircraft's mirror symmetry predicts.

Contract: ``designs/lctr_acah_full.yaml``'s control law closed around the nonlinear LCTR2
(:class:`NonlinearClosedLoopSimulation`, from the hover trim) and around its linearization
(:class:`ClosedLoopSimulation`, the plant the design was tuned on), 4 s after a roll step of
``a`` = 0.1 and 0.2 in. The linear plant is the constant Fourier term of a periodic system, so
both records pass a moving average over one blade passage ``2 pi / (N_b Omega)`` (the output
rate is chosen to hold it in a whole number of samples), which removes the rotor's periodic
content the linear model does not have. What remains is the linearisation error:

* the LCTR2 is left-right symmetric, so the response of antisymmetric outputs (``phi``, ``p``,
  ``r``) and of the roll actuator to a lateral stick is odd in ``a``: their error is O(a^3),
  i.e. relative to the response O(a^2) — doubling ``a`` multiplies it by 4 (asserted within
  [3, 5.5], the O(a^4) relative term and the integration error move it: measured 4.2, 4.0, 4.7,
  4.3; a wrong unit, sign or sensor mapping would be O(a) relative, a ratio of 1);
* symmetric outputs (``theta``, ``hdot``) do not respond at all in the linear loop; in the
  nonlinear one they respond at O(a^2) (ratio 4 of the absolute response, asserted likewise;
  measured 4.00 and 4.00);
* at ``a`` = 0.1 in the relative error is below 1e-3 (far below the O(1) of a mapping error);
  the amplitudes are large enough for the O(a^2) relative error to stand above the IDAS
  tolerance (rtol 1e-6: at 0.05 in over 4 s ``phi``'s error is 2e-6, and its ratio to 0.1 in
  5.0 instead of 4).

The nonlinear 4 s runs and their wall time are printed (``-s``).
"""
import math
from pathlib import Path

import numpy as np
import pytest

from workbench.design import load_design
from workbench.simulation.nonlinear_simulation import NonlinearClosedLoopSimulation, trimmed_aircraft
from workbench.simulation.stick_inputs import step_input

DESIGN = Path(__file__).resolve().parents[2] / "designs" / "lctr_acah_full.yaml"
ODD = ("phi", "p", "r", "roll/actuator")
EVEN = ("theta", "hdot")
SAMPLES_PER_PASSAGE = 8


def moving_average(x, n):
    c = np.cumsum(np.concatenate([[0.0], x]))
    return (c[n:] - c[:-n]) / n


@pytest.mark.slow
def test_small_roll_step_nonlinear_agrees_with_linear():
    design = load_design(DESIGN)
    aircraft, point = trimmed_aircraft(design.file.plant)
    rotor = aircraft.rotors()[0].model
    passage_hz = rotor.n_blades * rotor.rotation_speed / (2 * math.pi)
    rate = SAMPLES_PER_PASSAGE * passage_hz
    sim = NonlinearClosedLoopSimulation(design.architecture, design.initial_gains, aircraft, point)
    odd, even = {}, {}
    for a in (0.1, 0.2):
        nl = sim.run(step_input("roll", a), 4.0, rate)
        lin = sim.linear.run(step_input("roll", a), 4.0, rate)
        print(f"nonlinear 4 s, roll {a} in: IDAS {nl.metadata['integration_seconds']:.1f} s "
              f"(build {nl.metadata['build_seconds']:.1f} s), {nl.metadata['idas']}")
        f = {s: (moving_average(nl.signals[s], SAMPLES_PER_PASSAGE), moving_average(lin.signals[s], SAMPLES_PER_PASSAGE))
             for s in ODD + EVEN}
        odd[a] = {s: np.abs(f[s][0] - f[s][1]).max() / np.abs(f[s][1]).max() for s in ODD}
        even[a] = {s: np.abs(f[s][0]).max() for s in EVEN}
        assert max(np.abs(f[s][1]).max() for s in EVEN) < 1e-12      # symmetric outputs: no linear response
        assert not any(v["rate_s"] or v["position_s"] for v in nl.saturation.values())
    print("relative error:", odd, "symmetric response:", even)
    for s in ODD:
        assert odd[0.1][s] < 1e-3, s
        assert 3.0 < odd[0.2][s] / odd[0.1][s] < 5.5, (s, odd[0.2][s] / odd[0.1][s])
    for s in EVEN:
        assert 3.0 < even[0.2][s] / even[0.1][s] < 5.5, (s, even[0.2][s] / even[0.1][s])
