"""OLOP: OlpOpG1, the open-loop onset point of Cat. II (rate-limit) PIO (Duda 1997, the
dissertation's Ref. 112; [D] Table 6.1, soft).

The onset frequency ``w_on`` is the lowest frequency at which a stick sinusoid of amplitude
``stick_amplitude`` drives the actuator (``actuator_command`` path: stick -> actuator position) at
its rate limit ``rate_limit``: ``w A |F(jw)| = R``. The OLOP is the point of the broken-loop
response at that frequency (``broken`` path) in the Nichols plane (phase deg in (-360, 0], gain
dB). The boundary lines (Duda 1997; rotorcraft variant Jones 2019) were not found
(hq_boundaries.md): ``level12_line`` / ``level23_line`` are polylines (phase, gain) with assumed
defaults, worse above. The actuator rate limit and stick amplitude are assumed too (set them
per aircraft). Normalized: the point's gain above the Level 1/2 line divided by the gap between
the lines at its phase (for parallel lines this is the signed normal distance over the normal
separation). No onset in the range (the rate limit is never reached) counts as
``ABSENT_COMPONENT``. The maths: :func:`rate_limit_onset`.
"""
from __future__ import annotations

import math

import numpy as np

from workbench.errors import SpecError
from workbench.specs.base import ABSENT_COMPONENT, Parameter, Spec, register
from workbench.specs.frequency_function import (DB_PER_NEPER, DEG, POINTS_PER_DECADE, frequency_function,
                                                implicit_derivative, local_response, solve_brackets)
from workbench.specs.window import LineRegions


# ---------------------------------------------------------------------------- the maths
def rate_limit_onset(F, rate_limit: float, amplitude: float, w_range=(0.1, 100.0),
                     gradient: bool = False, points_per_decade: int = POINTS_PER_DECADE) -> dict:
    """Lowest frequency at which a sinusoidal input of ``amplitude`` drives the actuator through
    ``F`` (input -> actuator position) at its rate limit: ``w A |F(jw)| = R`` (Duda's onset
    frequency for OLOP).

    Returns
    -------
    dict
        ``onset_frequency`` (rad/s, nan if the rate limit is never reached in the range).
    """
    if rate_limit <= 0 or amplitude <= 0:
        raise SpecError(f"rate limit and amplitude must be positive, got {rate_limit!r}, {amplitude!r}")
    f = frequency_function(F)
    w, v = f.grid(w_range, points_per_decade)
    c = math.log(rate_limit / amplitude)
    # the root function depends on w explicitly (the ln w term): evaluate through the frequency
    h_grid = np.log(np.maximum(np.abs(v), 1e-300)) + np.log(w) - c
    idx = np.nonzero((h_grid[:-1] < 0) & (h_grid[1:] >= 0))[0]
    out = {"onset_frequency": math.nan, "plot": {"w": w, "value": v}}
    if h_grid[0] >= 0:
        idx = np.array([-1])
    if idx.size:
        i = idx[0]
        if i < 0:
            wo = float(w[0])
        else:
            fn = lambda t: np.log(np.maximum(np.abs(f.value(np.exp(t))), 1e-300)) + t - c
            wo = math.exp(solve_brackets(fn, [math.log(w[i])], [math.log(w[i + 1])], [h_grid[i]],
                                         [h_grid[i + 1]])[0]) if f.exact \
                else float(math.exp(math.log(w[i]) + (math.log(w[i + 1]) - math.log(w[i])) * h_grid[i] / (h_grid[i] - h_grid[i + 1])))
        out["onset_frequency"] = wo
        if gradient:
            vk, gk, dk = local_response(f, wo, True)
            out["onset_frequency_gradient"] = (np.zeros(gk.shape) if i < 0 else
                                               implicit_derivative((gk / vk).real, (dk / vk).real + 1.0 / wo))
    elif gradient:
        out["onset_frequency_gradient"] = np.zeros(f.gain_count())
    return out




def _interp_slope(x, line):
    line = np.asarray(line, dtype=float)
    xs, ys = line[:, 0], line[:, 1]
    y = float(np.interp(x, xs, ys))
    i = int(np.clip(np.searchsorted(xs, x) - 1, 0, len(xs) - 2))
    slope = (ys[i + 1] - ys[i]) / (xs[i + 1] - xs[i]) if xs[0] <= x <= xs[-1] else 0.0
    return y, slope


# ---------------------------------------------------------------------------- the spec
@register
class OlpOpG1(Spec):
    """Open-loop onset point (Cat. II PIO with actuator rate limits)."""

    name = "OlpOpG1"
    description = "Open loop onset point (Cat II PIO)"
    default_type = "soft"
    parameters = {
        "rate_limit": Parameter(10.0, "actuator units/s", "assumed: actuator rate limit not given for the "
                                "swashplate actuators", "actuator rate limit"),
        "stick_amplitude": Parameter(5.0, "in", "assumed: full-stick sinusoid amplitude", "stick amplitude"),
        "level12_line": Parameter([[-300.0, 0.0], [-60.0, -12.0]], "deg, dB",
                                  "assumed: OLOP boundary (Duda 1997) not found", "Level 1/2 line", "lines"),
        "level23_line": Parameter([[-300.0, 6.0], [-60.0, -6.0]], "deg, dB",
                                  "assumed: OLOP boundary (Duda 1997) not found", "Level 2/3 line", "lines"),
        "w_range": Parameter((0.1, 100.0), "rad/s", "assumed: onset search range", "frequency range", "range"),
    }

    def validate(self):
        p = self.params
        for key in ("level12_line", "level23_line"):
            xs = np.asarray(p[key])[:, 0]
            if np.any(np.diff(xs) <= 0):
                raise SpecError(f"{self.name}: {key} phases must increase", self.location)
        xs = np.linspace(-360, 0, 73)
        gap = (np.interp(xs, *np.asarray(p["level23_line"]).T) - np.interp(xs, *np.asarray(p["level12_line"]).T))
        if np.any(gap <= 0):
            raise SpecError(f"{self.name}: Level 1 outside Level 2: level23_line must lie above level12_line",
                            self.location)
        if p["rate_limit"] <= 0 or p["stick_amplitude"] <= 0:
            raise SpecError(f"{self.name}: rate_limit and stick_amplitude must be positive", self.location)

    def _evaluate(self, analysis, gradient):
        p = self.params
        F = self.path(analysis, "actuator_command", gradient=gradient)
        on = rate_limit_onset(F, p["rate_limit"], p["stick_amplitude"], p["w_range"], gradient=gradient)
        wo = on["onset_frequency"]
        ng = len(analysis.gains)
        if not math.isfinite(wo):
            raw = {"onset_frequency": math.nan, "phase_deg": math.nan, "gain_db": math.nan}
            return raw, ABSENT_COMPONENT, {"raw": raw}, (np.zeros(ng) if gradient else None)
        L = self.path(analysis, "broken", gradient=gradient)
        if gradient:
            v, g = L.value_and_gradient([wo])
            v, g = v[0], g[0]
        else:
            v, g = L.value([wo])[0], None
        if v == 0:
            # no feedback at all (every loop gain 0): the OLOP lies at -inf dB, below any boundary;
            # graded like "no onset" instead of failing on log(0)
            raw = {"onset_frequency": wo, "phase_deg": math.nan, "gain_db": -math.inf}
            return raw, ABSENT_COMPONENT, {"raw": raw}, (np.zeros(ng) if gradient else None)
        phase = float(np.angle(v, deg=True))
        phase = phase - 360.0 if phase > 0 else phase
        gain = DB_PER_NEPER * math.log(abs(v))
        y12, s12 = _interp_slope(phase, p["level12_line"])
        y23, s23 = _interp_slope(phase, p["level23_line"])
        gap = y23 - y12
        n = (gain - y12) / gap
        dn = None
        if gradient:
            dv = L.dvalue_dw([wo])[0]
            dvg = g + dv * on["onset_frequency_gradient"]        # total derivative along w_on(g)
            dphase = DEG * (dvg / v).imag
            dgain = DB_PER_NEPER * (dvg / v).real
            dn = (dgain - s12 * dphase) / gap - (gain - y12) * (s23 - s12) * dphase / gap ** 2
        raw = {"onset_frequency": wo, "phase_deg": phase, "gain_db": gain}
        return raw, n, {"raw": raw}, dn

    def window(self, result):
        """The OLOP plane with the two boundary lines and the onset point
        (:class:`~workbench.specs.window.LineRegions`)."""
        p = self.params
        return LineRegions(p["level12_line"], p["level23_line"], (result.raw["phase_deg"], result.raw["gain_db"]),
                           "OLOP phase [deg]", "OLOP gain [dB]")
