"""Broken-loop gain and phase margins: StbMgG1 (rigid-body range) and StbMgG2 (structural range).

Sources: Table 6.1 and Sec. 6.2 of the dissertation: 6 dB / 45 deg in the rigid-body range
(MIL-F-9490D, [D]) and 8 dB / 60 deg near the structural modes ([D]). The ranges
0.1–12 rad/s and 10–40 rad/s are those of the dissertation's rigid and structural Nichols plots
(captions of Figs. 6.51 and 6.52, [D]). The Level 2/3 margins are not in any source we could read
(MIL-F-9490D's table is not available, hq_boundaries.md): assumed half the Level 1/2 values.

Every crossing in the range the edge rule of :mod:`workbench.specs.ranges` evaluates counts
(the spec's range, extended beyond an edge where the loop is still within ``gm_level12`` dB of
deciding; a crossover just beyond an edge is never dropped). The spec's gain margin is the
smallest ``|GM|`` over the phase crossovers, its phase margin the smallest ``|PM|`` over the gain
crossovers (distance to the critical point either way; stability itself is EigLcG1's job). The
raw value reports them signed, in the workbench's one convention: ``gain_margin_db`` the
governing margin with its sign (negative: a gain *reduction* margin), and the smallest upper and
lower margins ``gain_margin_upper_db`` (> 0) / ``gain_margin_lower_db`` (< 0), each with its
frequency and where it lies (``in range``, ``above range``, ``below range``). A loop still above
``-gm_level12`` dB a decade beyond the upper edge is not evaluable (Level 3, with that reason).
Normalized = worst of the GM and PM components (box rule, see :mod:`workbench.specs.base`);
a component with no crossing in the range is ignored (both absent: ``ABSENT_COMPONENT``).
Path: ``broken`` (or ``broken_nostruct`` for the "structural feedback lost" check of Sec. 6.2).
"""
from __future__ import annotations

import math

import numpy as np

from workbench.specs import core, figures, ranges
from workbench.specs.base import Parameter, Spec, component, register, shared_result, worst_component
from workbench.errors import SpecError

_PATH = Parameter("broken", "", "D: Sec. 6.2 (loop broken at the actuator; broken_nostruct: "
                  "structural feedback lost)", "analysis path", "choice:broken|broken_nostruct")


def margins(spec, analysis, kind: str, gradient: bool, band_db: float = ranges.DEFAULT_EDGE_BAND_DB) -> dict:
    """:func:`workbench.specs.ranges.range_margins` of the ``kind`` loop of the spec's axis over
    its ``w_range`` (edge rule with ``band_db``), computed once per analysis for every spec that
    reads it (StbMgG1, CrsMnG2 and CrsLnG1 share the rigid-body one)."""
    w_range = tuple(spec.params["w_range"])
    return shared_result(analysis, ("range_margins", kind, spec.axis, w_range, float(band_db)), gradient,
                         lambda: ranges.range_margins(spec.path(analysis, kind, gradient=gradient),
                                                      w_range, band_db, gradient=gradient))


class _MarginSpec(Spec):
    default_type = "hard"

    def validate(self):
        p = self.params
        for a, b in (("gm_level12", "gm_level23"), ("pm_level12", "pm_level23")):
            if not p[b] < p[a]:
                raise SpecError(f"{self.name}: Level 1 outside Level 2: {b} ({p[b]:g}) must be smaller "
                                f"than {a} ({p[a]:g})", self.location)

    def _evaluate(self, analysis, gradient):
        p = self.params
        m = margins(self, analysis, p["path"], gradient, p["gm_level12"])
        if m["range"].undecided:
            raise core.NotEvaluable(f"the loop is still above -{p['gm_level12']:g} dB at "
                                    f"{m['range'].evaluated[1]:.4g} rad/s, a decade beyond the range: its "
                                    f"crossover is out of this spec's reach")
        gm = abs(m["gain_margin_db"])
        pm = abs(m["phase_margin_deg"])
        dgm = dpm = None
        if gradient:
            dgm = np.sign(m["gain_margin_db"]) * m["gain_margin_db_gradient"] if math.isfinite(gm) else np.zeros(len(analysis.gains))
            dpm = np.sign(m["phase_margin_deg"]) * m["phase_margin_deg_gradient"] if math.isfinite(pm) else np.zeros(len(analysis.gains))
        n, dn = worst_component([component(gm, dgm, p["gm_level12"], p["gm_level23"]),
                                 component(pm, dpm, p["pm_level12"], p["pm_level23"])])
        raw = {"gain_margin_db": m["gain_margin_db"], "phase_margin_deg": pm,
               "gain_margin_frequency": m["gain_margin_frequency"], "gain_margin_where": m["gain_margin_where"],
               "phase_margin_frequency": m["phase_margin_frequency"], "phase_margin_where": m["phase_margin_where"],
               "gain_margin_upper_db": m["gain_margin_upper_db"],
               "gain_margin_upper_frequency": m["gain_margin_upper_frequency"],
               "gain_margin_upper_where": m["gain_margin_upper_where"],
               "gain_margin_lower_db": m["gain_margin_lower_db"],
               "gain_margin_lower_frequency": m["gain_margin_lower_frequency"],
               "gain_margin_lower_where": m["gain_margin_lower_where"],
               "evaluated_range": list(m["range"].evaluated),
               "crossover_frequencies": m["crossover_frequencies"].tolist()}
        plot = {"raw": raw, "all_gm": m["gain_margins_db"].tolist(), "all_pm": m["phase_margins_deg"].tolist()}
        return raw, n, plot, dn

    def _plot(self, result, ax):
        p = self.params
        r = result.raw
        cap = lambda v, hi: min(v, hi) if math.isfinite(v) else hi
        gm_hi = max(2 * p["gm_level12"], 20.0)
        pm_hi = max(2 * p["pm_level12"], 120.0)
        figures.boxes(ax, (p["pm_level12"], None, p["gm_level12"], None),
                      (p["pm_level23"], None, p["gm_level23"], None),
                      (cap(r["phase_margin_deg"], pm_hi), cap(abs(r["gain_margin_db"]), gm_hi)),
                      "phase margin [deg]", "gain margin [dB]", xlim=(0, pm_hi), ylim=(0, gm_hi))


@register
class StbMgG1(_MarginSpec):
    """Gain/phase margins in the rigid-body range (6 dB, 45 deg)."""

    name = "StbMgG1"
    description = "Gain/phase margin (6 dB, 45 deg), rigid-body range"
    parameters = {
        "gm_level12": Parameter(6.0, "dB", "D: Table 6.1, Sec. 6.2 (MIL-F-9490D)", "Level 1/2 gain margin"),
        "pm_level12": Parameter(45.0, "deg", "D: Table 6.1, Sec. 6.2 (MIL-F-9490D)", "Level 1/2 phase margin"),
        "gm_level23": Parameter(3.0, "dB", "assumed: half the Level 1/2 value (MIL-F-9490D table not found)",
                                "Level 2/3 gain margin"),
        "pm_level23": Parameter(22.5, "deg", "assumed: half the Level 1/2 value (MIL-F-9490D table not found)",
                                "Level 2/3 phase margin"),
        "w_range": Parameter((0.1, 12.0), "rad/s", "D: rigid-body Nichols range, Fig. 6.51 caption (0.1-12 rad/s)",
                             "frequency range", "range"),
        "path": _PATH,
    }


@register
class StbMgG2(_MarginSpec):
    """Gain/phase margins in the structural range (8 dB, 60 deg)."""

    name = "StbMgG2"
    description = "Structural gain/phase margin (8 dB, 60 deg)"
    parameters = {
        "gm_level12": Parameter(8.0, "dB", "D: Table 6.1, Sec. 6.2", "Level 1/2 gain margin"),
        "pm_level12": Parameter(60.0, "deg", "D: Table 6.1, Sec. 6.2", "Level 1/2 phase margin"),
        "gm_level23": Parameter(4.0, "dB", "assumed: half the Level 1/2 value", "Level 2/3 gain margin"),
        "pm_level23": Parameter(30.0, "deg", "assumed: half the Level 1/2 value", "Level 2/3 phase margin"),
        "w_range": Parameter((10.0, 40.0), "rad/s", "D: structural Nichols range, Fig. 6.52 caption (10-40 rad/s)",
                             "frequency range", "range"),
        "path": _PATH,
    }
