"""Disturbance rejection: DstBwG1 (bandwidth, -3 dB crossing of the sensitivity) and DstPkG1
(peak of the sensitivity), Sec. 6.3.4 of the dissertation.

Sources ([D] Sec. 6.3.4, "ADS-33E requirement"): Level 1 minimum DRB roll (phi) 0.9, yaw (psi)
0.7, pitch (theta) 0.5, heave 1.0 rad/s; maximum DRP 5 dB for any axis. TRC loops (Sec. 6.2.1,
Ref. 110): DRB at 1/5 of the ACAH values, DRP unchanged (set in ``specs/trc_hover.yaml``).
Level 2/3 values were not found (hq_boundaries.md): assumed half the Level 1 DRB and 8 dB DRP.
Path: ``disturbance`` (output disturbance injected at the sensor -> response; 1 at high frequency).
The maths: :func:`disturbance_rejection` (DRB and DRP of a sensitivity, with their derivatives).
"""
from __future__ import annotations

import math

import numpy as np

from workbench.specs.base import OneDimensionalSpec, Parameter, register, shared_result
from workbench.specs.frequency_function import (DB_PER_NEPER, POINTS_PER_DECADE, crossings, frequency_function,
                                                implicit_derivative, local_response, maximize)


# ---------------------------------------------------------------------------- the maths
def disturbance_rejection(S, w_range=(0.01, 100.0), gradient: bool = False,
                          points_per_decade: int = POINTS_PER_DECADE) -> dict:
    """Disturbance rejection bandwidth and peak of a sensitivity ``S`` (Sec. 6.3.4).

    DRB is the lowest frequency where ``|S|`` rises through -3 dB (``1/sqrt(2)``); DRP the largest
    ``|S|`` in the range, dB. First-order check: ``L = K/s`` gives ``S = s/(s+K)`` and DRB = K.

    Parameters
    ----------
    S : any accepted SISO source
        Output disturbance -> response (1 at high frequency).
    w_range : (float, float)
        Range, rad/s. If ``|S|`` is above -3 dB already at its low end, DRB is that low end; if it
        never reaches -3 dB, DRB is the high end (both flagged by ``drb_bounded``).
    gradient : bool
        Add ``drb_gradient`` and ``drp_db_gradient``.

    Returns
    -------
    dict
        ``drb`` (rad/s), ``drp_db`` (dB), ``drp_frequency`` (rad/s), ``drb_bounded`` (bool).
    """
    f = frequency_function(S)
    w, v = f.grid(w_range, points_per_decade)
    level = -0.5 * math.log(2.0)
    h = lambda x: np.log(np.maximum(np.abs(x), 1e-300)) - level
    hv = h(v)
    up = np.nonzero((hv[:-1] < 0) & (hv[1:] >= 0))[0]
    ng = f.gain_count() if gradient else 0
    out = {"plot": {"w": w, "value": v}}
    if hv[0] >= 0:
        out["drb"], out["drb_bounded"], ddrb = float(w[0]), True, np.zeros(ng)
    elif up.size == 0:
        out["drb"], out["drb_bounded"], ddrb = float(w[-1]), True, np.zeros(ng)
    else:
        i = up[0]
        roots = crossings(f, w[i:i + 2], v[i:i + 2], h) if f.exact else []
        if roots:
            wd = roots[0]
        else:
            t = math.log(w[i]) + (math.log(w[i + 1]) - math.log(w[i])) * hv[i] / (hv[i] - hv[i + 1])
            wd = math.exp(t)
        out["drb"], out["drb_bounded"] = wd, False
        if gradient:
            vk, gk, dk = local_response(f, wd, True)
            ddrb = implicit_derivative((gk / vk).real, (dk / vk).real)
    wp, peak = maximize(f, w, v, lambda x: np.log(np.maximum(np.abs(x), 1e-300)))
    out["drp_db"], out["drp_frequency"] = DB_PER_NEPER * peak, wp
    if gradient:
        vk, gk, _ = local_response(f, wp, True)
        out["drb_gradient"] = np.asarray(ddrb, dtype=float)
        out["drp_db_gradient"] = DB_PER_NEPER * (gk / vk).real
    return out


# ---------------------------------------------------------------------------- the specs


def _rejection(spec, analysis, gradient: bool) -> dict:
    """:func:`disturbance_rejection` of the axis' sensitivity over the spec's ``w_range``,
    once per analysis for DstBwG1 and DstPkG1 together."""
    w_range = tuple(spec.params["w_range"])
    return shared_result(analysis, ("disturbance_rejection", spec.axis, w_range), gradient,
                         lambda: disturbance_rejection(spec.path(analysis, "disturbance", gradient=gradient),
                                                       w_range, gradient=gradient))

_RANGE = Parameter((0.01, 100.0), "rad/s", "assumed: scan range wide enough for hover DRB",
                   "frequency range", "range")
_DRB_L23 = "assumed: half the Level 1/2 DRB (Level 2/3 not found)"


@register
class DstBwG1(OneDimensionalSpec):
    """Disturbance rejection bandwidth (-3 dB crossing of |S|), bigger is better."""

    name = "DstBwG1"
    description = "Disturbance rejection bandwidth"
    bigger_is_better = True
    raw_label, raw_unit, log_axis = "DRB", "rad/s", True
    parameters = {
        "level12": Parameter(0.9, "rad/s", "D: Sec. 6.3.4 (roll 0.9 rad/s)", "Level 1/2 DRB"),
        "level23": Parameter(0.45, "rad/s", _DRB_L23, "Level 2/3 DRB"),
        "w_range": _RANGE,
    }
    axis_defaults = {
        "roll": {"level12": (0.9, "D: Sec. 6.3.4 (phi, ADS-33E)"), "level23": (0.45, _DRB_L23)},
        "yaw": {"level12": (0.7, "D: Sec. 6.3.4 (psi, ADS-33E)"), "level23": (0.35, _DRB_L23)},
        "pitch": {"level12": (0.5, "D: Sec. 6.3.4 (theta, ADS-33E)"), "level23": (0.25, _DRB_L23)},
        "heave": {"level12": (1.0, "D: hq_boundaries.md / Sec. 6.3.4 (heave)"), "level23": (0.5, _DRB_L23)},
    }

    def value(self, analysis, gradient):
        out = _rejection(self, analysis, gradient)
        return out["drb"], out.get("drb_gradient"), {"w": out["plot"]["w"], "curve": out["plot"]["value"],
                                                      "bounded": out["drb_bounded"]}


@register
class DstPkG1(OneDimensionalSpec):
    """Disturbance rejection peak (max |S|, dB), smaller is better."""

    name = "DstPkG1"
    description = "Disturbance rejection peak"
    bigger_is_better = False
    raw_label, raw_unit = "DRP", "dB"
    parameters = {
        "level12": Parameter(5.0, "dB", "D: Sec. 6.3.4 (5 dB, any axis)", "Level 1/2 DRP"),
        "level23": Parameter(8.0, "dB", "assumed: Level 2/3 DRP not found", "Level 2/3 DRP"),
        "w_range": _RANGE,
    }

    def value(self, analysis, gradient):
        out = _rejection(self, analysis, gradient)
        return out["drp_db"], out.get("drp_db_gradient"), {"w": out["plot"]["w"], "curve": out["plot"]["value"],
                                                            "frequency": out["drp_frequency"]}
