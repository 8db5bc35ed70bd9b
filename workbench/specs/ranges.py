"""The frequency range a spec evaluates: one rule for crossings at and beyond its edges.

A frequency-range spec (StbMgG1/G2, NicMgG1/St, CrsMnG2, CrsLnG1) is written for a range of its
plane (0.1-12 rad/s rigid body, 10-40 rad/s structural). A loop's crossings do not stop at those
edges: a gain crossover at 12.2 rad/s belongs to the rigid-body loop as much as one at 11.9, and
an optimiser must not be able to walk a crossover out of a range to dodge its margin. So each spec
evaluates its range *extended* beyond an edge where the loop is still undecided there:

- **upper edge** ``hi``: undecided while the loop gain is above ``-band`` dB (it has not yet fallen
  clear below 0 dB: a gain crossover, or a phase crossing with less than ``band`` dB of gain
  margin, may still follow). The evaluated range runs on to the first frequency where
  ``20 log10 |L| <= -band``;
- **lower edge** ``lo``: undecided while the loop gain is within ``band`` dB of 0 dB at the edge
  (a crossing just below is as critical as one just inside); the evaluated range runs down while
  ``|20 log10 |L|| < band``. A loop far below 0 dB at the lower edge crossed over before the
  range began: that crossover belongs to a lower range (or to CrsMnG2, which searches for it),
  not to this one;
- ``band`` is the spec's Level 1/2 gain margin (6 dB rigid, 8 dB structural): beyond the point
  where the gain is that far from 0 dB no crossing can make the margin worse than Level 1;
- the search goes at most :data:`EDGE_SEARCH_DECADES` beyond an edge. A loop still above
  ``-band`` dB at the end of the upper search has no crossover this spec can reach: the spec is
  *not evaluable* there (Level 3 with that reason), never silently passed.

Every crossing in the evaluated range counts for the spec, and each is reported with whether it
lies inside the spec's own range or in the extension. A crossing never leaves the evaluated range
while it can matter: crossings pass an extended edge only where the gain there is ``band`` dB from
0 dB, i.e. where their gain margin equals the Level 1/2 value. The one documented step: when the
loop gain at an edge moves through ``band`` dB the extension appears or vanishes, and the margin
of a crossing in it appears or vanishes with it (both on the Level 1 side of the boundary).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from workbench.specs.frequency_function import DB_PER_NEPER, check_w_range, frequency_function
from workbench.specs.margin_levels import margin_level

#: How far beyond an edge the loop is searched, decades.
EDGE_SEARCH_DECADES = 1.0
#: Scan density of the edge search, points per decade (the crossings themselves are then found
#: and refined on the evaluated range by :func:`workbench.specs.stability.stability_margins`).
EDGE_POINTS_PER_DECADE = 200
#: Band used where a spec has no gain-margin boundary of its own (CrsMnG2, CrsLnG1): the
#: rigid-body Level 1/2 gain margin (6 dB, :mod:`workbench.specs.margin_levels`), so the crossover
#: specs see the range StbMgG1 sees.
DEFAULT_EDGE_BAND_DB = margin_level("rigid", "gm_level12")


@dataclass(frozen=True)
class EvaluatedRange:
    """The range a spec evaluates after the edge rule (module docstring).

    Attributes
    ----------
    spec_range : (float, float)
        The spec's own ``w_range``, rad/s.
    evaluated : (float, float)
        The range evaluated, rad/s (equal to ``spec_range`` unless an edge was undecided).
    band_db : float
        Gain band of the rule, dB.
    undecided : bool
        The loop is still above ``-band_db`` dB at the end of the upper search: no crossover in
        reach of the spec.
    """

    spec_range: tuple[float, float]
    evaluated: tuple[float, float]
    band_db: float
    undecided: bool = False

    def where(self, w: float) -> str:
        """``"in range"``, ``"above range"`` or ``"below range"`` for a crossing at ``w`` rad/s."""
        lo, hi = self.spec_range
        return "below range" if w < lo else "above range" if w > hi else "in range"


def evaluated_range(L, w_range, band_db: float = DEFAULT_EDGE_BAND_DB) -> EvaluatedRange:
    """Apply the edge rule (module docstring) to a loop and a spec range.

    Parameters
    ----------
    L : FrequencyFunction or any source :func:`~workbench.specs.frequency_function.frequency_function` accepts
        Loop transfer (negative feedback).
    w_range : (float, float)
        The spec's range, rad/s.
    band_db : float
        The rule's gain band, dB (the spec's Level 1/2 gain margin).

    Returns
    -------
    EvaluatedRange
    """
    f = frequency_function(L)
    lo, hi = check_w_range(w_range)
    band = float(band_db)
    gain_db = lambda w: DB_PER_NEPER * np.log(np.maximum(np.abs(f.value(np.asarray(w, dtype=float))), 1e-300))
    edges = gain_db([lo, hi])
    new_lo, new_hi, undecided = lo, hi, False
    n = int(math.ceil(EDGE_SEARCH_DECADES * EDGE_POINTS_PER_DECADE)) + 1
    if edges[1] > -band:
        w = hi * np.logspace(0.0, EDGE_SEARCH_DECADES, n)
        clear = np.nonzero(gain_db(w) <= -band)[0]
        new_hi = float(w[clear[0]]) if clear.size else float(w[-1])
        undecided = not clear.size
    if abs(edges[0]) < band:
        w = lo * np.logspace(0.0, -EDGE_SEARCH_DECADES, n)
        clear = np.nonzero(np.abs(gain_db(w)) >= band)[0]
        new_lo = float(w[clear[0]]) if clear.size else float(w[-1])
    return EvaluatedRange((lo, hi), (new_lo, new_hi), band, undecided)
