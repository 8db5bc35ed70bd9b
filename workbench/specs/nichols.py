"""Nichols margin: NicMgG1 (rigid-body range, 6 dB / 45 deg) and NicMgSt (structural range,
8 dB / 60 deg).

Sources: Table 6.1 and Fig. 6.12 of the dissertation ([D]): an exclusion zone centred at the
(-180 deg, 0 dB) instability point, sized by the GM/PM requirement, larger in the structural
range. CONDUIT's exact zone outline was not found (hq_boundaries.md), so the shape is the
parameter ``shape``: ``"ellipse"`` (default, assumed: the smooth zone through (-180 +- PM, 0 dB)
and (-180, +- GM) that Fig. 6.12 shows) or ``"diamond"`` (straight lines through the same four
points). The Level 2/3 zone is assumed half the size. Normalized: the ray rule of
:func:`workbench.specs.core.nichols_margin` (0 on the Level 1/2 zone, 1 on the Level 2/3 zone).
The curve is evaluated over the range the edge rule of :mod:`workbench.specs.ranges` gives with
the zone's gain margin as band: beyond an upper edge until the curve has passed below the zone,
below a lower edge while it is still within the zone's gain band (a curve beyond that cannot
enter the zone).
"""
from __future__ import annotations

import numpy as np

from workbench.errors import SpecError
from workbench.specs import core, figures, ranges
from workbench.specs.base import Parameter, Spec, register

_SHAPE = Parameter("ellipse", "", "assumed: CONDUIT zone outline not found; ellipse through "
                   "(-180 +- PM, 0) and (-180, +- GM) (Fig. 6.12)", "zone shape", "choice:ellipse|diamond")
_PATH = Parameter("broken", "", "D: Sec. 6.2", "analysis path", "choice:broken|broken_nostruct")


class _NicholsSpec(Spec):
    default_type = "hard"

    def validate(self):
        p = self.params
        if not (p["gm_level23"] < p["gm_level12"] and p["pm_level23"] < p["pm_level12"]):
            raise SpecError(f"{self.name}: Level 1 outside Level 2: the Level 2/3 zone "
                            f"({p['gm_level23']:g} dB, {p['pm_level23']:g} deg) must lie inside the Level 1/2 "
                            f"zone ({p['gm_level12']:g} dB, {p['pm_level12']:g} deg)", self.location)

    def _evaluate(self, analysis, gradient):
        p = self.params
        L = self.path(analysis, p["path"], gradient=gradient)
        rng = ranges.evaluated_range(L, p["w_range"], p["gm_level12"])
        if rng.undecided:
            raise core.NotEvaluable(f"the loop is still above -{p['gm_level12']:g} dB at {rng.evaluated[1]:.4g} "
                                    f"rad/s, a decade beyond the range: it may still enter the zone")
        out = core.nichols_margin(L, p["gm_level12"], p["pm_level12"], rng.evaluated, shape=p["shape"],
                                  level23=(p["gm_level23"], p["pm_level23"]), gradient=gradient)
        raw = {"gauge": out["gauge"], "frequency": out["frequency"], "where": rng.where(out["frequency"]),
               "phase_deg": out["phase_deg"] - 180.0, "gain_db": out["gain_db"],
               "evaluated_range": list(rng.evaluated)}
        plot = {"w": out["plot"]["w"], "curve": out["plot"]["value"], "raw": raw}
        return raw, out["normalized"], plot, out.get("normalized_gradient")

    def _plot(self, result, ax):
        p = self.params
        pd = result.plot_data
        figures.nichols(ax, pd["w"], pd["curve"],
                        [(p["gm_level12"], p["pm_level12"], 2), (p["gm_level23"], p["pm_level23"], 3)],
                        worst=(result.raw["phase_deg"], result.raw["gain_db"]), shape=p["shape"])


@register
class NicMgG1(_NicholsSpec):
    """Nichols exclusion zone, rigid-body range (6 dB, 45 deg)."""

    name = "NicMgG1"
    description = "Nichols margin (6 dB, 45 deg)"
    parameters = {
        "gm_level12": Parameter(6.0, "dB", "D: Table 6.1", "Level 1/2 zone half-height"),
        "pm_level12": Parameter(45.0, "deg", "D: Table 6.1", "Level 1/2 zone half-width"),
        "gm_level23": Parameter(3.0, "dB", "assumed: half the Level 1/2 zone", "Level 2/3 zone half-height"),
        "pm_level23": Parameter(22.5, "deg", "assumed: half the Level 1/2 zone", "Level 2/3 zone half-width"),
        "w_range": Parameter((0.1, 12.0), "rad/s", "D: Fig. 6.51 caption (0.1-12 rad/s)", "frequency range", "range"),
        "shape": _SHAPE,
        "path": _PATH,
    }


@register
class NicMgSt(_NicholsSpec):
    """Nichols exclusion zone, structural range (8 dB, 60 deg)."""

    name = "NicMgSt"
    description = "Structural Nichols margin (8 dB, 60 deg)"
    parameters = {
        "gm_level12": Parameter(8.0, "dB", "D: Table 6.1", "Level 1/2 zone half-height"),
        "pm_level12": Parameter(60.0, "deg", "D: Table 6.1", "Level 1/2 zone half-width"),
        "gm_level23": Parameter(4.0, "dB", "assumed: half the Level 1/2 zone", "Level 2/3 zone half-height"),
        "pm_level23": Parameter(30.0, "deg", "assumed: half the Level 1/2 zone", "Level 2/3 zone half-width"),
        "w_range": Parameter((10.0, 40.0), "rad/s", "D: Fig. 6.52 caption (10-40 rad/s)", "frequency range", "range"),
        "shape": _SHAPE,
        "path": _PATH,
    }
