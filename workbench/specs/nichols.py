"""Nichols margin: NicMgG1 (rigid-body range, 6 dB / 45 deg) and NicMgSt (structural range,
8 dB / 60 deg).

Sources: Table 6.1 and Fig. 6.12 of the dissertation ([D]): an exclusion zone centred at the
(-180 deg, 0 dB) instability point, sized by the GM/PM requirement, larger in the structural
range. CONDUIT's exact zone outline was not found (hq_boundaries.md), so the shape is the
parameter ``shape``: ``"ellipse"`` (default, assumed: the smooth zone through (-180 +- PM, 0 dB)
and (-180, +- GM) that Fig. 6.12 shows) or ``"diamond"`` (straight lines through the same four
points). The Level 2/3 zone is assumed half the size. Normalized: the ray rule of
:func:`nichols_margin` (0 on the Level 1/2 zone, 1 on the Level 2/3 zone).
The curve is evaluated over the range the edge rule of :mod:`workbench.specs.ranges` gives with
the zone's gain margin as band: beyond an upper edge until the curve has passed below the zone,
below a lower edge while it is still within the zone's gain band (a curve beyond that cannot
enter the zone). The zone sizes and ranges are the margin requirements of
:data:`workbench.specs.margin_levels.MARGIN_LEVELS` (the StbMgG1/G2 table).

The maths: :func:`nichols_gauge` (the zone's gauge at a point of the plane) and
:func:`nichols_margin` (the worst point of a loop's curve, with its Danskin derivative).
"""
from __future__ import annotations

import math

import numpy as np

from workbench.errors import SpecError
from workbench.specs import ranges
from workbench.specs.base import Parameter, Spec, register
from workbench.specs.frequency_function import (DB_PER_NEPER, DEG, POINTS_PER_DECADE, NotEvaluable, crossings,
                                                frequency_function, implicit_derivative, local_response, maximize,
                                                wrap_pi)
from workbench.specs.margin_levels import margin_parameters
from workbench.specs.window import NicholsZones


# ---------------------------------------------------------------------------- the maths
def nichols_gauge(dphase_deg, gain_db, gm_db, pm_deg, shape: str = "ellipse"):
    """Gauge of a Nichols exclusion zone centred at (-180 deg, 0 dB): < 1 inside, 1 on, > 1 out.

    ``shape="ellipse"``: ``sqrt((dphase/pm)^2 + (gain/gm)^2)``; ``"diamond"``:
    ``|dphase|/pm + |gain|/gm`` (the straight lines through (-180 +- pm, 0) and (-180, +- gm)).
    ``dphase_deg`` is the phase measured from -180 deg (wrapped), ``gain_db`` the gain.
    """
    x = np.asarray(dphase_deg, dtype=float) / pm_deg
    y = np.asarray(gain_db, dtype=float) / gm_db
    if shape == "ellipse":
        return np.hypot(x, y)
    if shape == "diamond":
        return np.abs(x) + np.abs(y)
    raise SpecError(f"unknown Nichols exclusion-zone shape {shape!r} (use 'ellipse' or 'diamond')")


def _gauge_gradient(x, y, gm, pm, shape):
    """d gauge / d (dphase_deg, gain_db)."""
    if shape == "ellipse":
        r = math.hypot(x / pm, y / gm)
        if r == 0:
            return 0.0, 0.0
        return x / pm ** 2 / r, y / gm ** 2 / r
    return math.copysign(1.0, x) / pm, math.copysign(1.0, y) / gm


def nichols_margin(L, gm_db: float, pm_deg: float, w_range, shape: str = "ellipse",
                   level23: tuple[float, float] | None = None, gradient: bool = False,
                   points_per_decade: int = POINTS_PER_DECADE) -> dict:
    """Penetration of a Nichols exclusion zone by the loop ``L`` over a frequency range.

    The zone is centred at the critical point (-180 deg, 0 dB) (nearest multiple of 360 deg)
    with half-width ``pm_deg`` in phase and half-height ``gm_db`` in gain (Fig. 6.12 of the
    dissertation: sized by the GM/PM requirement).

    Parameters
    ----------
    L : any accepted SISO source
        Loop transfer.
    gm_db, pm_deg : float
        Level 1/2 zone size, dB and deg.
    w_range : (float, float)
        Frequency range of the curve, rad/s.
    shape : {"ellipse", "diamond"}
        Zone shape.
    level23 : (gm_db, pm_deg), optional
        Level 2/3 (inner) zone; enables ``normalized``.
    gradient : bool
        Add ``*_gradient`` keys.

    Returns
    -------
    dict
        ``gauge`` (smallest zone gauge along the curve: < 1 means the zone is penetrated),
        ``penetration`` (``1 - gauge``), ``frequency`` (rad/s), ``phase_deg`` (of the worst point,
        relative to -180 deg), ``gain_db``, ``penetrated`` (bool); with ``level23``:
        ``normalized`` = worst over the curve of ``(1 - rho12)/(1 - rho12/rho23)``, the distance
        to the Level 1/2 zone boundary along the ray from the centre divided by the separation of
        the two boundaries along that ray (0 on the Level 1/2 boundary, 1 on the Level 2/3 one).
    """
    f = frequency_function(L)
    w, v = f.grid(w_range, points_per_decade)

    def coords(x):
        return wrap_pi(np.angle(x) + np.pi) * DEG, DB_PER_NEPER * np.log(np.maximum(np.abs(x), 1e-300))

    def score(x):
        ph, g = coords(x)
        r12 = nichols_gauge(ph, g, gm_db, pm_deg, shape)
        if level23 is None:
            return -r12
        r23 = nichols_gauge(ph, g, level23[0], level23[1], shape)
        ratio = np.where(r23 > 0, r12 / np.where(r23 > 0, r23, 1.0), level23[0] / gm_db)
        return (1.0 - r12) / (1.0 - ratio)

    w_star, best = maximize(f, w, v, score)
    kink = None
    if shape == "diamond":
        # the diamond gauge has kinks on the axes dphase = 0 and gain = 0, where a maximum along
        # the curve sits at a corner rather than a stationary point: check those points exactly
        for kind, h, acc in (("phase", lambda x: x.imag / np.maximum(np.abs(x), 1e-300), lambda x: x.real < 0),
                             ("gain", lambda x: np.log(np.maximum(np.abs(x), 1e-300)), None)):
            for wr in crossings(f, w, v, h, accept=acc):
                sc = float(score(f.value([wr]))[0])
                if sc > best:
                    w_star, best, kink = wr, sc, kind
    vk, gk, dk = local_response(f, w_star, gradient)
    ph, g = (float(c[0]) for c in coords(np.array([vk])))
    rho = float(nichols_gauge(ph, g, gm_db, pm_deg, shape))
    out = {"gauge": rho, "penetration": 1.0 - rho, "frequency": w_star, "phase_deg": ph,
           "gain_db": g, "penetrated": rho < 1.0, "plot": {"w": w, "value": v}}
    if level23 is not None:
        out["normalized"] = float(best)
    if gradient:
        # Danskin: derivative of the max is the partial at the active frequency; at a corner of
        # the diamond the active frequency moves with the gains along dphase = 0 (or gain = 0)
        dph = DEG * (gk / vk).imag
        dg = DB_PER_NEPER * (gk / vk).real
        if kink == "phase":
            dw = implicit_derivative((gk / vk).imag, (dk / vk).imag)
            dg = dg + DB_PER_NEPER * (dk / vk).real * dw
            dph = np.zeros_like(dph)
        elif kink == "gain":
            dw = implicit_derivative((gk / vk).real, (dk / vk).real)
            dph = dph + DEG * (dk / vk).imag * dw
            dg = np.zeros_like(dg)
        a, b = _gauge_gradient(ph, g, gm_db, pm_deg, shape)
        drho = a * dph + b * dg
        out["gauge_gradient"] = drho
        out["penetration_gradient"] = -drho
        if level23 is not None:
            r23 = float(nichols_gauge(ph, g, level23[0], level23[1], shape))
            a23, b23 = _gauge_gradient(ph, g, level23[0], level23[1], shape)
            drho23 = a23 * dph + b23 * dg
            ratio = rho / r23
            dratio = (drho * r23 - rho * drho23) / r23 ** 2
            out["normalized_gradient"] = (-drho * (1 - ratio) + (1 - rho) * dratio) / (1 - ratio) ** 2
    return out


# ---------------------------------------------------------------------------- the specs

_SHAPE = Parameter("ellipse", "", "assumed: CONDUIT zone outline not found; ellipse through "
                   "(-180 +- PM, 0) and (-180, +- GM) (Fig. 6.12)", "zone shape", "choice:ellipse|diamond")
_PATH = Parameter("broken", "", "D: Sec. 6.2", "analysis path", "choice:broken|broken_nostruct")
#: What each entry of the margin table means for these specs.
_MEANINGS = {"gm_level12": "Level 1/2 zone half-height", "pm_level12": "Level 1/2 zone half-width",
             "gm_level23": "Level 2/3 zone half-height", "pm_level23": "Level 2/3 zone half-width",
             "w_range": "frequency range"}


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
            raise NotEvaluable(f"the loop is still above -{p['gm_level12']:g} dB at {rng.evaluated[1]:.4g} "
                               f"rad/s, a decade beyond the range: it may still enter the zone")
        out = nichols_margin(L, p["gm_level12"], p["pm_level12"], rng.evaluated, shape=p["shape"],
                             level23=(p["gm_level23"], p["pm_level23"]), gradient=gradient)
        raw = {"gauge": out["gauge"], "frequency": out["frequency"], "where": rng.where(out["frequency"]),
               "phase_deg": out["phase_deg"] - 180.0, "gain_db": out["gain_db"],
               "evaluated_range": list(rng.evaluated)}
        plot = {"w": out["plot"]["w"], "curve": out["plot"]["value"], "raw": raw}
        return raw, out["normalized"], plot, out.get("normalized_gradient")

    def window(self, result):
        """The Nichols plane with the Level 1/2 and 2/3 zones, the loop's curve and its worst
        point (:class:`~workbench.specs.window.NicholsZones`)."""
        p = self.params
        pd = result.plot_data
        return NicholsZones(pd["w"], pd["curve"],
                            ((p["gm_level12"], p["pm_level12"], 2), (p["gm_level23"], p["pm_level23"], 3)),
                            worst=(result.raw["phase_deg"], result.raw["gain_db"]), shape=p["shape"])


@register
class NicMgG1(_NicholsSpec):
    """Nichols exclusion zone, rigid-body range (6 dB, 45 deg)."""

    name = "NicMgG1"
    description = "Nichols margin (6 dB, 45 deg)"
    parameters = {**margin_parameters("rigid", _MEANINGS), "shape": _SHAPE, "path": _PATH}


@register
class NicMgSt(_NicholsSpec):
    """Nichols exclusion zone, structural range (8 dB, 60 deg)."""

    name = "NicMgSt"
    description = "Structural Nichols margin (8 dB, 60 deg)"
    parameters = {**margin_parameters("structural", _MEANINGS), "shape": _SHAPE, "path": _PATH}
