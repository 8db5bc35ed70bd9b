"""Broken-loop crossover: CrsMnG2 (minimum crossover, soft) and CrsLnG1 (crossover as a summed
objective: the cost of feedback, minimised in the last stage).

Sources: design crossover 2.0 rad/s in roll, yaw and pitch, 1.5 rad/s in heave ([D] Sec. 6.3.1);
TRC loops at 1/5 of ACAH, 0.4 rad/s ([D] Sec. 6.2.1, Table 6.5; set in ``specs/trc_hover.yaml``).
CrsMnG2 Level boundaries are not published (hq_boundaries.md): Level 1/2 at the design crossover
([D]), Level 2/3 assumed at half of it. CrsLnG1 normalizes the crossover between the design value
(0) and twice it (1, assumed), so minimising it pulls the crossover down toward CrsMnG2's limit.

The crossover is the loop's lowest gain crossover ``|L| = 1`` in the range the edge rule of
:mod:`workbench.specs.ranges` evaluates (the same crossings StbMgG1 counts, so both agree); when
the loop is below 0 dB over all of it, the nearest crossover below, wherever it lies (three
decades down). It is never clamped to a range edge: a loop with no crossover in reach is not
evaluable (Level 3, with the reason).
"""
from __future__ import annotations

from workbench.specs import ranges
from workbench.specs.base import OneDimensionalSpec, Parameter, register
from workbench.specs.stability import margins

_RANGE = Parameter((0.1, 12.0), "rad/s", "D: rigid-body range of Fig. 6.51 (0.1-12 rad/s)",
                   "frequency range", "range")


def _crossover(spec, analysis, gradient):
    m = margins(spec, analysis, "broken", gradient)
    plot = {"w": m["plot"]["w"], "curve": m["plot"]["value"]}
    L = spec.path(analysis, "broken", gradient=gradient)
    wc, dwc, where = ranges.loop_crossover(L, m, gradient=gradient)
    plot["crossover_where"] = where
    return wc, dwc, plot


def _per_axis(factor, note):
    return {ax: {"level12": (v, f"D: Sec. 6.3.1 design crossover ({v} rad/s)"),
                 "level23": (v * factor, note)}
            for ax, v in (("roll", 2.0), ("yaw", 2.0), ("pitch", 2.0), ("heave", 1.5))}


@register
class CrsMnG2(OneDimensionalSpec):
    """Minimum broken-loop crossover frequency, bigger is better."""

    name = "CrsMnG2"
    description = "Minimum crossover frequency"
    bigger_is_better = True
    raw_label, raw_unit, log_axis = "crossover", "rad/s", True
    parameters = {
        "level12": Parameter(2.0, "rad/s", "D: Sec. 6.3.1 (2.0 rad/s)", "Level 1/2 minimum crossover"),
        "level23": Parameter(1.0, "rad/s", "assumed: half the design crossover", "Level 2/3 crossover"),
        "w_range": _RANGE,
    }
    axis_defaults = _per_axis(0.5, "assumed: half the design crossover")

    def value(self, analysis, gradient):
        return _crossover(self, analysis, gradient)


@register
class CrsLnG1(OneDimensionalSpec):
    """Crossover frequency as a summed objective (smaller is better)."""

    name = "CrsLnG1"
    description = "Crossover frequency (summed objective)"
    default_type = "summed"
    bigger_is_better = False
    raw_label, raw_unit, log_axis = "crossover", "rad/s", True
    parameters = {
        "level12": Parameter(2.0, "rad/s", "D: Sec. 6.3.1 (2.0 rad/s)", "crossover giving 0"),
        "level23": Parameter(4.0, "rad/s", "assumed: twice the design crossover", "crossover giving 1"),
        "w_range": _RANGE,
    }
    axis_defaults = _per_axis(2.0, "assumed: twice the design crossover")

    def value(self, analysis, gradient):
        return _crossover(self, analysis, gradient)
