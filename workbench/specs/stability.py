"""Broken-loop gain and phase margins: StbMgG1 (rigid-body range) and StbMgG2 (structural range).

Sources: Table 6.1 and Sec. 6.2 of the dissertation: 6 dB / 45 deg in the rigid-body range
(MIL-F-9490D, [D]) and 8 dB / 60 deg near the structural modes ([D]). The ranges
0.1–12 rad/s and 10–40 rad/s are those of the dissertation's rigid and structural Nichols plots
(captions of Figs. 6.51 and 6.52, [D]). The Level 2/3 margins are not in any source we could read
(MIL-F-9490D's table is not available, hq_boundaries.md): assumed half the Level 1/2 values. The
one table of these levels is :data:`workbench.specs.margin_levels.MARGIN_LEVELS`.

The maths: :func:`stability_margins` finds every gain and phase crossover of a loop in a range
(with the implicit derivatives of the crossings and margins), :func:`range_margins` applies the
edge rule of :mod:`workbench.specs.ranges` first, :func:`margin_text` states the result in one line.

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

from workbench.errors import SpecError
from workbench.specs import ranges
from workbench.specs.base import Parameter, Spec, component, register, shared_result, worst_component
from workbench.specs.frequency_function import (DB_PER_NEPER, DEFAULT_W_RANGE, DEG, POINTS_PER_DECADE,
                                                NotEvaluable, crossings, frequency_function,
                                                implicit_derivative, local_responses, wrap_pi)
from workbench.specs.margin_levels import margin_parameters
from workbench.specs.window import BoxRegions


# ---------------------------------------------------------------------------- the maths
def stability_margins(L, w_range=DEFAULT_W_RANGE, gradient: bool = False,
                      points_per_decade: int = POINTS_PER_DECADE) -> dict:
    """Every gain and phase margin of a negative-feedback loop transfer ``L`` in a frequency range.

    The loop is scanned on a dense log grid (plus points clustered at its lightly damped poles and
    zeros, plus adaptive refinement where phase or gain move fast), every crossing is bracketed
    and refined on the exact response (:func:`~workbench.specs.frequency_function.crossings`), so
    100+ state loops with several crossings are handled where python-control's
    ``stability_margins`` (one grid, no refinement) loses crossings.

    Parameters
    ----------
    L : LinearModel (SISO), callable, (w, values), Response or FrequencyFunction
        Loop transfer, closed loop ``1/(1+L)``.
    w_range : (float, float)
        Frequency range, rad/s.
    gradient : bool
        Add ``*_gradient`` keys (rows per crossing, columns per gain).
    points_per_decade : int
        Base scan density.

    Returns
    -------
    dict
        ``crossover_frequencies`` (rad/s, every ``|L| = 1``), ``phase_margins_deg`` (one per
        crossover, ``arg L + 180`` wrapped to (-180, 180]), ``phase_margin_frequencies`` (rad/s,
        the same as the crossovers), ``gain_margins_db`` (one per phase crossover ``arg L = -180``:
        ``-20 log10 |L|``, negative when the gain must fall to reach instability),
        ``gain_margin_frequencies`` (rad/s), ``gain_margin_db`` / ``phase_margin_deg`` (the
        smallest ``|margin|``, inf if none) and their frequencies, and the signed
        ``gain_margin_upper_db`` (smallest positive margin: the gain may rise by it; inf if none)
        and ``gain_margin_lower_db`` (negative margin closest to 0: the gain may fall by its
        magnitude; -inf if none) with their ``*_frequency``.
    """
    f = frequency_function(L)
    w, v = f.grid(w_range, points_per_decade)
    wc = crossings(f, w, v, lambda x: np.log(np.maximum(np.abs(x), 1e-300)))
    w180 = crossings(f, w, v, lambda x: x.imag / np.maximum(np.abs(x), 1e-300), accept=lambda x: x.real < 0)
    out = {"crossover_frequencies": np.array(wc), "phase_margin_frequencies": np.array(wc),
           "gain_margin_frequencies": np.array(w180)}
    pm, gm, dpm, dgm, dwc, dw180 = [], [], [], [], [], []
    # every crossing's value, gains derivative and slope in one call each
    V, Gr, Dw = local_responses(f, list(wc) + list(w180), gradient)
    nc = len(wc)
    for k, wk in enumerate(wc):
        vk, gk, dk = V[k], (Gr[k] if gradient else None), Dw[k]
        pm.append(float(wrap_pi(np.angle(vk) + np.pi) * DEG))
        if gradient:
            dw = implicit_derivative((gk / vk).real, (dk / vk).real)
            dwc.append(dw)
            dpm.append(DEG * ((gk / vk).imag + (dk / vk).imag * dw))
    for k, wk in enumerate(w180):
        vk, gk, dk = V[nc + k], (Gr[nc + k] if gradient else None), Dw[nc + k]
        gm.append(float(-DB_PER_NEPER * math.log(abs(vk))))
        if gradient:
            dw = implicit_derivative((gk / vk).imag, (dk / vk).imag)
            dw180.append(dw)
            dgm.append(-DB_PER_NEPER * ((gk / vk).real + (dk / vk).real * dw))
    out["phase_margins_deg"] = np.array(pm)
    out["gain_margins_db"] = np.array(gm)
    i_pm = int(np.argmin(np.abs(pm))) if pm else None
    i_gm = int(np.argmin(np.abs(gm))) if gm else None
    out["phase_margin_deg"] = pm[i_pm] if pm else math.inf
    out["phase_margin_frequency"] = wc[i_pm] if pm else math.nan
    out["gain_margin_db"] = gm[i_gm] if gm else math.inf
    out["gain_margin_frequency"] = w180[i_gm] if gm else math.nan
    # the one convention of every report: signed upper (gain may rise by) and lower (gain may fall
    # by, negative) margins, the smallest of each, with their frequencies
    ups = [k for k, g in enumerate(gm) if g > 0]
    downs = [k for k, g in enumerate(gm) if g <= 0]
    i_up = min(ups, key=lambda k: gm[k]) if ups else None
    i_down = max(downs, key=lambda k: gm[k]) if downs else None
    out["gain_margin_upper_db"] = gm[i_up] if ups else math.inf
    out["gain_margin_upper_frequency"] = w180[i_up] if ups else math.nan
    out["gain_margin_lower_db"] = gm[i_down] if downs else -math.inf
    out["gain_margin_lower_frequency"] = w180[i_down] if downs else math.nan
    out["plot"] = {"w": w, "value": v}
    if gradient:
        ng = f.gain_count()
        out["crossover_frequencies_gradient"] = np.array(dwc).reshape(-1, ng)
        out["phase_margins_deg_gradient"] = np.array(dpm).reshape(-1, ng)
        out["gain_margin_frequencies_gradient"] = np.array(dw180).reshape(-1, ng)
        out["gain_margins_db_gradient"] = np.array(dgm).reshape(-1, ng)
        out["phase_margin_deg_gradient"] = dpm[i_pm] if pm else np.zeros(ng)
        out["gain_margin_db_gradient"] = dgm[i_gm] if gm else np.zeros(ng)
    return out


def range_margins(L, w_range, band_db: float = ranges.DEFAULT_EDGE_BAND_DB, gradient: bool = False) -> dict:
    """:func:`stability_margins` over the range the edge rule evaluates.

    Parameters
    ----------
    L : FrequencyFunction or any source :func:`~workbench.specs.frequency_function.frequency_function` accepts
        Loop transfer (negative feedback).
    w_range : (float, float)
        The spec's range, rad/s.
    band_db : float
        The rule's gain band, dB.
    gradient : bool
        Add the ``*_gradient`` keys of :func:`stability_margins`.

    Returns
    -------
    dict
        The margins dict, plus ``range`` (the :class:`~workbench.specs.ranges.EvaluatedRange`), and
        ``phase_margin_where`` / ``gain_margin_upper_where`` / ``gain_margin_lower_where``
        (``"in range"``, ``"above range"``, ``"below range"`` or None where there is no such
        crossing).
    """
    f = frequency_function(L)
    rng = ranges.evaluated_range(f, w_range, band_db)
    out = stability_margins(f, rng.evaluated, gradient=gradient)
    out["range"] = rng
    for key in ("phase_margin", "gain_margin_upper", "gain_margin_lower", "gain_margin"):
        w = out[f"{key}_frequency"]
        out[f"{key}_where"] = rng.where(w) if math.isfinite(w) else None
    return out


def margin_text(margins: dict) -> str:
    """One line of a loop's margins in the workbench's one convention: the phase margin at the
    governing crossover, and the signed upper and lower gain margins, each with its frequency
    and where it lies (``"PM 52.1° @ 2.03 rad/s; GM +12.4 dB @ 9.1 rad/s, -32.3 dB @ 0.593 rad/s
    (in range)"``)."""
    parts = []
    for key, label, unit, fmt in (("phase_margin", "PM", "°", "{:.3g}"), ("gain_margin_upper", "GM", " dB", "{:+.3g}"),
                                  ("gain_margin_lower", "GM", " dB", "{:+.3g}")):
        value = margins[f"{key}_deg" if key == "phase_margin" else f"{key}_db"]
        if math.isfinite(value):
            where = margins.get(f"{key}_where")
            note = "" if where in (None, "in range") else f" ({where})"
            parts.append(f"{label} {fmt.format(value)}{unit} @ {margins[f'{key}_frequency']:.3g} rad/s{note}")
    return "; ".join(parts) if parts else "no crossing"


# ---------------------------------------------------------------------------- the specs
_PATH = Parameter("broken", "", "D: Sec. 6.2 (loop broken at the actuator; broken_nostruct: "
                  "structural feedback lost)", "analysis path", "choice:broken|broken_nostruct")
#: What each entry of the margin table means for these specs.
_MEANINGS = {"gm_level12": "Level 1/2 gain margin", "pm_level12": "Level 1/2 phase margin",
             "gm_level23": "Level 2/3 gain margin", "pm_level23": "Level 2/3 phase margin",
             "w_range": "frequency range"}


def margins(spec, analysis, kind: str, gradient: bool, band_db: float = ranges.DEFAULT_EDGE_BAND_DB) -> dict:
    """:func:`range_margins` of the ``kind`` loop of the spec's axis over its ``w_range`` (edge
    rule with ``band_db``), computed once per analysis for every spec that reads it (StbMgG1,
    CrsMnG2 and CrsLnG1 share the rigid-body one)."""
    w_range = tuple(spec.params["w_range"])
    return shared_result(analysis, ("range_margins", kind, spec.axis, w_range, float(band_db)), gradient,
                         lambda: range_margins(spec.path(analysis, kind, gradient=gradient),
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
            raise NotEvaluable(f"the loop is still above -{p['gm_level12']:g} dB at "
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

    def window(self, result):
        """The GM x PM plane with the Level boxes; margins beyond the plane (none: infinite)
        drawn at its edge (:class:`~workbench.specs.window.BoxRegions`)."""
        p = self.params
        r = result.raw
        cap = lambda v, hi: min(v, hi) if math.isfinite(v) else hi
        gm_hi = max(2 * p["gm_level12"], 20.0)
        pm_hi = max(2 * p["pm_level12"], 120.0)
        return BoxRegions((p["pm_level12"], None, p["gm_level12"], None),
                          (p["pm_level23"], None, p["gm_level23"], None),
                          (cap(r["phase_margin_deg"], pm_hi), cap(abs(r["gain_margin_db"]), gm_hi)),
                          "phase margin [deg]", "gain margin [dB]", xlim=(0, pm_hi), ylim=(0, gm_hi))


@register
class StbMgG1(_MarginSpec):
    """Gain/phase margins in the rigid-body range (6 dB, 45 deg)."""

    name = "StbMgG1"
    description = "Gain/phase margin (6 dB, 45 deg), rigid-body range"
    parameters = {**margin_parameters("rigid", _MEANINGS), "path": _PATH}


@register
class StbMgG2(_MarginSpec):
    """Gain/phase margins in the structural range (8 dB, 60 deg)."""

    name = "StbMgG2"
    description = "Structural gain/phase margin (8 dB, 60 deg)"
    parameters = {**margin_parameters("structural", _MEANINGS), "path": _PATH}
