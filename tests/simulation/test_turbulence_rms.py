"""The simulated strain RMS in CETI turbulence agrees with the RMS spec within the record's
statistical error.

Independent sources: the RMS spec RmsAcG1's own frequency-domain value (Eqn 6.8, evaluated by
the design's spec set, not by the simulation), and the statistical error of a Gaussian record's
mean square (Bendat & Piersol), which a first-order (Ornstein-Uhlenbeck) process checks in
closed form (rel. sd of the mean square ``sqrt(2 tau / T)``). Two record lengths: the tolerance is
three standard errors of each, and the longer record's error bound is sqrt(10) times smaller.
"""
import math

import numpy as np
import pytest

from workbench.simulation import ClosedLoopSimulation, SaturatingSystem, record_length, rms_relative_error
from workbench.simulation.simulation_files import spectra_summary
from workbench.simulation.turbulence import turbulence_noise


@pytest.mark.parametrize("duration", [60.0, 600.0])
def test_strain_rms_matches_the_rms_spec(heave, duration):
    """Heave design, seed 11, wing-root strain over RmsAcG1's 1-100 rad/s band (Welch)."""
    g = heave.initial_gains
    spec_value = heave.evaluate(g).results[heave.spec_index("RmsAcG1.strain_beam")].raw
    res = ClosedLoopSimulation(heave.architecture, g).run(None, duration, output_rate=50.0, turbulence_seed=11,
                                                          max_step=2e-3)
    entry = spectra_summary(res, heave, True)["strains"]["strain:strain_root_beam"]
    assert entry["rms_spec_value"] == pytest.approx(spec_value, rel=1e-4)
    error = entry["band_rms"] / spec_value - 1
    print(f"T = {duration:g} s: simulated {entry['band_rms']:.5g}, spec {spec_value:.5g}, error {error:+.4f}, "
          f"expected sd {entry['expected_relative_error']:.4f}")
    assert abs(error) < 3 * entry["expected_relative_error"], (error, entry["expected_relative_error"])
    assert entry["expected_relative_error"] == pytest.approx(0.01854 * math.sqrt(600 / duration), rel=0.01)


def test_statistical_error_of_a_first_order_process():
    """Unit noise through 1/(s+1): the RMS of 150 records of 60 s scatters by
    sqrt(2/T)/2 (closed form), which :func:`rms_relative_error` gives; record_length inverts it."""
    w = np.geomspace(1e-4, 1e4, 100000)
    H = 1 / (1j * w + 1)
    assert rms_relative_error(w, H, 100.0) == pytest.approx(math.sqrt(2 / 100.0) / 2, rel=1e-3)
    assert record_length(w, H, rms_relative_error(w, H, 100.0)) == pytest.approx(100.0, rel=1e-9)
    h, T = 2e-2, 60.0
    system = SaturatingSystem([[-1.0]], [[1.0]], [], h, [0])
    rms = [math.sqrt(np.mean(system.advance(np.zeros(1), turbulence_noise(s, h, int(T / h) + 501)[:, None])[0][500:, 0]
                             ** 2)) for s in range(150)]
    scatter = np.std(np.array(rms) / math.sqrt(0.5), ddof=1)
    assert scatter == pytest.approx(math.sqrt(2 / T) / 2, rel=0.2)
