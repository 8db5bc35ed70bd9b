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
evaluable (Level 3, with the reason). That crossover is :func:`loop_crossover`, read from the
margins of :mod:`workbench.specs.stability` (this family builds on that one: the crossover specs
see the crossings StbMgG1 counts). The range is the rigid-body one of
:data:`workbench.specs.margin_levels.MARGIN_LEVELS`.
"""
from __future__ import annotations

from workbench.specs import ranges, stability
from workbench.specs.base import OneDimensionalSpec, Parameter, register
from workbench.specs.frequency_function import NotEvaluable
from workbench.specs.margin_levels import margin_parameter

_RANGE = margin_parameter("rigid", "w_range", "frequency range")


def loop_crossover(L, margins: dict, floor_decades: float = 3.0, gradient: bool = False):
    """The loop's crossover as the crossover specs and the key figures read it: the lowest gain
    crossover of the evaluated range, else (the loop below 0 dB over all of it) the nearest one
    below, searched ``floor_decades`` below the evaluated range.

    Parameters
    ----------
    L : FrequencyFunction
        Loop transfer.
    margins : dict
        :func:`~workbench.specs.stability.range_margins` of the loop (its ``range`` and crossovers).
    floor_decades : float
        How far below the evaluated range to look, decades.
    gradient : bool
        Also return ``d crossover / d gains``.

    Returns
    -------
    (float, ndarray or None, str)
        Crossover (rad/s), its gradient (with ``gradient``), and where it lies relative to the
        spec's range.

    Raises
    ------
    NotEvaluable
        The loop has no gain crossover in reach (above 0 dB beyond the upper search, or below
        0 dB down to the floor).
    """
    rng = margins["range"]
    if rng.undecided:
        raise NotEvaluable(f"the loop is still above -{rng.band_db:g} dB at {rng.evaluated[1]:.4g} rad/s, "
                           f"{ranges.EDGE_SEARCH_DECADES:g} decade beyond the range: no crossover in reach")
    wc = margins["crossover_frequencies"]
    if wc.size:
        return (float(wc[0]), margins["crossover_frequencies_gradient"][0] if gradient else None,
                rng.where(float(wc[0])))
    lo = rng.evaluated[0]
    below = stability.stability_margins(L, (lo * 10.0 ** -floor_decades, lo), gradient=gradient)
    wb = below["crossover_frequencies"]
    if not wb.size:
        raise NotEvaluable(f"the loop has no gain crossover from {lo * 10.0 ** -floor_decades:.3g} to "
                           f"{rng.evaluated[1]:.4g} rad/s")
    return float(wb[-1]), below["crossover_frequencies_gradient"][-1] if gradient else None, "below range"


def _crossover(spec, analysis, gradient):
    m = stability.margins(spec, analysis, "broken", gradient)
    plot = {"w": m["plot"]["w"], "curve": m["plot"]["value"]}
    L = spec.path(analysis, "broken", gradient=gradient)
    wc, dwc, where = loop_crossover(L, m, gradient=gradient)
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
