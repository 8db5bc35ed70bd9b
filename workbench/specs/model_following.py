"""Model following: ModFoG2, the mismatch cost between the closed-loop command response and the
command model with its equivalent delay.

``J = 20/n sum[(dG_dB)^2 + 0.01745 (dphase_deg)^2]`` ([V] OpenFlightAnalysis ``LoesCost.m``; the
CONDUIT cost) over 0.1–10 rad/s, reduced to 4 rad/s for the flexible-wing cases ([D] Table 6.1
footnote). Paths ``command`` and ``command_model``. Level boundaries not found (hq_boundaries.md):
assumed 50 (Level 1/2) and 200 (Level 2/3), with 30 log-spaced frequencies (assumed). The maths:
:func:`model_following_cost` (with :data:`PHASE_WEIGHT`, which the LOES fits of
:mod:`workbench.specs.loes` minimise too).
"""
from __future__ import annotations

import numpy as np

from workbench.errors import SpecError
from workbench.specs.base import OneDimensionalSpec, Parameter, register
from workbench.specs.frequency_function import DB_PER_NEPER, DEG, check_w_range, frequency_function, wrap_pi

#: Model-following weight of the phase error: 0.01745 = pi/180 (deg^2 weighted like dB^2 per rad).
PHASE_WEIGHT = 0.01745


# ---------------------------------------------------------------------------- the maths
def model_following_cost(H, H_cmd, w_range=(0.1, 10.0), n_points: int = 30,
                         gradient: bool = False) -> dict:
    """Model-following mismatch cost ``J = 20/n sum[(dG_dB)^2 + 0.01745 (dphase_deg)^2]``.

    ``dG_dB = 20 log10|H/H_cmd|`` and ``dphase_deg = arg(H/H_cmd)`` (deg, wrapped to
    (-180, 180]) at ``n`` log-spaced frequencies of ``w_range`` (CONDUIT / LOES cost as in
    OpenFlightAnalysis ``LoesCost.m``; a perfect match gives 0).

    Parameters
    ----------
    H : any accepted SISO source
        Achieved response (e.g. closed-loop phi/dlat).
    H_cmd : any accepted SISO source
        Command model with its equivalent delay (same units).
    w_range : (float, float)
        Range, rad/s (Table 6.1: up to 10 rad/s; 4 rad/s for the flexible-wing cases).
    n_points : int
        Number of frequencies.
    gradient : bool
        Add ``cost_gradient`` (derivative through ``H`` and, if it has one, ``H_cmd``).

    Returns
    -------
    dict
        ``cost``, ``w`` (rad/s), ``gain_error_db``, ``phase_error_deg``.
    """
    lo, hi = check_w_range(w_range)
    if n_points < 2:
        raise SpecError(f"model following needs at least 2 frequencies, got {n_points}")
    f, fc = frequency_function(H), frequency_function(H_cmd)
    w = np.geomspace(lo, hi, int(n_points))
    if gradient:
        v, g = f.value_and_gradient(w)
        if fc.has_gradient:
            vc, gc = fc.value_and_gradient(w)
        else:
            vc, gc = fc.value(w), np.zeros_like(g)
    else:
        v, vc = f.value(w), fc.value(w)
    ratio = v / vc
    dg = DB_PER_NEPER * np.log(np.abs(ratio))
    dp = wrap_pi(np.angle(ratio)) * DEG
    n = len(w)
    cost = float(20.0 / n * np.sum(dg ** 2 + PHASE_WEIGHT * dp ** 2))
    out = {"cost": cost, "w": w, "gain_error_db": dg, "phase_error_deg": dp,
           "plot": {"w": w, "value": v, "command": vc}}
    if gradient:
        dlog = g / v[:, None] - gc / vc[:, None]
        ddg = DB_PER_NEPER * dlog.real
        ddp = DEG * dlog.imag
        out["cost_gradient"] = 20.0 / n * np.sum(2 * dg[:, None] * ddg + PHASE_WEIGHT * 2 * dp[:, None] * ddp, axis=0)
    return out


# ---------------------------------------------------------------------------- the spec


@register
class ModFoG2(OneDimensionalSpec):
    """Model-following cost, smaller is better."""

    name = "ModFoG2"
    description = "Model following"
    default_type = "soft"
    bigger_is_better = False
    raw_label = "mismatch cost J"
    parameters = {
        "level12": Parameter(50.0, "", "assumed: ModFoG2 boundaries not found", "Level 1/2 cost"),
        "level23": Parameter(200.0, "", "assumed: ModFoG2 boundaries not found", "Level 2/3 cost"),
        "w_range": Parameter((0.1, 10.0), "rad/s", "D: Table 6.1 footnote (10 rad/s; 4 rad/s flexible wing)",
                             "frequency range", "range"),
        "n_points": Parameter(30.0, "", "assumed: CONDUIT's point count not found", "number of frequencies", "count"),
    }

    def value(self, analysis, gradient):
        p = self.params
        H = self.path(analysis, "command", gradient=gradient)
        Hc = self.path(analysis, "command_model", gradient=gradient)
        out = model_following_cost(H, Hc, p["w_range"], int(p["n_points"]), gradient=gradient)
        return out["cost"], out.get("cost_gradient"), {"w": out["w"], "curve": out["plot"]["value"],
                                                        "command": out["plot"]["command"]}
