"""The rate-limit onset in time: the lowest stick frequency at which the actuator saturates.

OlpOpG1 (:mod:`workbench.specs.olop`) predicts the onset frequency from the linear closed loop
(``w A |F(jw)| = R``, ``F`` stick -> actuator position). Here the loop is *flown* with its true
rate limits: a stick sinusoid of amplitude ``A`` (faded in over two periods, so the start adds no
transient of its own) for ``cycles`` periods, and the actuator counts as saturating when it sits
at its rate limit during the last ``cycles - 3`` of them (the steady state). The onset is found
by bisection in frequency between a frequency that does not saturate and one that does.
"""
from __future__ import annotations

import math

from workbench.simulation.closed_loop_simulation import ClosedLoopSimulation
from workbench.simulation.stick_inputs import sine_input

__all__ = ["saturates_at", "saturation_onset"]


def saturates_at(simulation: ClosedLoopSimulation, axis: str, amplitude: float, frequency: float,
                 cycles: int = 8, actuator: str | None = None) -> float:
    """Time (s) the actuator of ``actuator`` (default ``axis``) spends rate-saturated in the
    steady part of a sinusoidal stick of ``amplitude`` in at ``frequency`` rad/s."""
    period = 2 * math.pi / frequency
    duration = cycles * period
    res = simulation.run(sine_input(axis, amplitude, frequency, duration, step=min(1e-3, period / 200),
                                    ramp_cycles=2.0), duration, output_rate=max(100.0, 40 / period))
    steady = res.time >= 3 * period
    name = actuator or axis
    at_rate_limit = (abs(res.limit_modes[name]) == 1) & steady
    return float(at_rate_limit.sum() / res.metadata["output_rate_hz"])


def saturation_onset(simulation: ClosedLoopSimulation, axis: str, amplitude: float, low: float, high: float,
                     iterations: int = 8, actuator: str | None = None) -> float:
    """Onset frequency (rad/s) by bisection on ``[low, high]`` (geometric midpoints).

    Returns
    -------
    float
        nan when ``low`` already saturates or ``high`` does not.
    """
    if saturates_at(simulation, axis, amplitude, low, actuator=actuator) > 0 or \
            saturates_at(simulation, axis, amplitude, high, actuator=actuator) == 0:
        return math.nan
    for _ in range(iterations):
        mid = math.sqrt(low * high)
        if saturates_at(simulation, axis, amplitude, mid, actuator=actuator) > 0:
            high = mid
        else:
            low = mid
    return math.sqrt(low * high)
