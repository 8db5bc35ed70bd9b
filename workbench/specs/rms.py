"""RMS responses to CETI turbulence: RmsAcG1 for structural strain (soft) and for actuator
activity (summed objective). One CONDUIT name, two uses (Table 6.1), chosen by ``path``.

Eqn 6.8 of the dissertation ([D]): RMS of the strain response to CETI turbulence, integrated from
1 to 100 rad/s (rigid-body motion below 1 rad/s ignored); read as
``RMS = sqrt((1/pi) int |H(jw)|^2 Phi dw)`` with ``H`` the turbulence -> output path, whose CETI
shaping filter the architecture includes, driven by unit white noise (``input_psd`` scales it).
Boundaries ([D] Sec. 6.2.2): Level 1/2 = the best strain RMS *without* structural feedback,
Level 2/3 = as set by the DMO study — both design-specific, so they must be set per design; the
defaults here are placeholders marked assumed. The actuator RMS is a summed objective: its
boundaries only scale it (assumed). The maths: :func:`rms` (Eqn 6.8 by frequency integration, with
its exact derivative) on the grid of :func:`rms_grid`.
"""
from __future__ import annotations

import math

import numpy as np

from workbench.errors import SpecError
from workbench.specs.base import OneDimensionalSpec, Parameter, register
from workbench.specs.frequency_function import check_w_range, frequency_function


# ---------------------------------------------------------------------------- the maths
def rms_grid(w_range, points_per_decade: int = 400, extra=None) -> np.ndarray:
    """Fixed integration grid (rad/s): log-spaced, plus optional extra points (model poles)."""
    lo, hi = check_w_range(w_range)
    n = max(16, int(math.ceil(points_per_decade * math.log10(hi / lo))) + 1)
    w = np.geomspace(lo, hi, n)
    if extra is not None and len(extra):
        extra = np.asarray(extra, dtype=float)
        w = np.unique(np.concatenate([w, extra[(extra > lo) & (extra < hi)]]))
    return w


def rms(H, w_range=(1.0, 100.0), input_psd=None, gradient: bool = False,
        points_per_decade: int = 400) -> dict:
    """RMS of the response of ``H`` to a stationary random input, by frequency integration.

    Eqn 6.8 of the dissertation (garbled in the text: ``RMS = sqrt(1/pi int F(w) dw)``), read as
    ``RMS = sqrt( (1/pi) int_{w1}^{w2} |H(jw)|^2 Phi(w) dw )`` with ``Phi`` the two-sided input
    power spectral density (``Phi = 1``: unit-intensity white noise, ``E[n(t)n(t+s)] =
    delta(s)``). Limiting case: over (0, inf) this equals ``sqrt(C P C^T)`` with ``P`` the
    solution of ``A P + P A^T + B B^T = 0``. Integrated by the trapezoidal rule on a fixed
    log-spaced grid plus points at the model's lightly damped poles (for a LinearModel), so the
    gradient is the exact derivative of the computed value.

    Parameters
    ----------
    H : any accepted SISO source
        Input -> output (e.g. CETI turbulence -> wing-root strain).
    w_range : (float, float)
        Integration range, rad/s (Eqn 6.8: 1 to 100 rad/s).
    input_psd : None, float, or callable ``Phi(w)``
        Two-sided input PSD (units of input^2 per rad/s); None means 1.
    gradient : bool
        Add ``rms_gradient``.
    points_per_decade : int
        Integration density.

    Returns
    -------
    dict
        ``rms`` (output units), ``variance``.
    """
    f = frequency_function(H)
    extra = f.grid_points if f.grid_points.size else None
    if f.data_w is not None:
        lo, hi = check_w_range(w_range)
        w = f.data_w[(f.data_w >= lo) & (f.data_w <= hi)]
        if w.size < 2:
            raise SpecError(f"no sampled frequencies inside [{lo:g}, {hi:g}] rad/s", f.name)
    else:
        w = rms_grid(w_range, points_per_decade, extra)
    psd = np.ones_like(w) if input_psd is None else (
        np.asarray(input_psd(w), dtype=float) if callable(input_psd) else np.full_like(w, float(input_psd)))
    if np.any(psd < 0):
        raise SpecError("input PSD must be non-negative")
    weights = np.zeros_like(w)
    dw = np.diff(w)
    weights[:-1] += dw / 2
    weights[1:] += dw / 2
    weights *= psd / math.pi
    if gradient:
        v, g = f.value_and_gradient(w)
    else:
        v = f.value(w)
    var = float(weights @ np.abs(v) ** 2)
    out = {"rms": math.sqrt(var), "variance": var, "plot": {"w": w, "value": v, "psd": psd}}
    if gradient:
        dvar = weights @ (2.0 * (np.conj(v)[:, None] * g).real)
        out["variance_gradient"] = dvar
        out["rms_gradient"] = dvar / (2.0 * math.sqrt(var)) if var > 0 else np.zeros_like(dvar)
    return out


# ---------------------------------------------------------------------------- the spec


@register
class RmsAcG1(OneDimensionalSpec):
    """RMS of a turbulence response (strain or actuator), smaller is better."""

    name = "RmsAcG1"
    description = "RMS response to CETI turbulence"
    default_type = "soft"
    bigger_is_better = False
    raw_label = "RMS"
    parameters = {
        "path": Parameter("turbulence_strain", "", "D: Table 6.1 (structural RMS soft, actuator RMS summed)",
                          "analysis path", "choice:turbulence_strain|turbulence_actuator"),
        "signal": Parameter(None, "", "", "axis/output name passed to the analysis (default: the spec axis)",
                            "text_or_null"),
        "level12": Parameter(1.0, "output units", "assumed: set per design to the best RMS without structural "
                             "feedback (Sec. 6.2.2)", "Level 1/2 RMS"),
        "level23": Parameter(2.0, "output units", "assumed: set per design (DMO study, Sec. 6.2.3)",
                             "Level 2/3 RMS"),
        "w_range": Parameter((1.0, 100.0), "rad/s", "D: Eqn 6.8 (1 to 100 rad/s)", "integration range", "range"),
        "input_psd": Parameter(1.0, "input^2/(rad/s)", "assumed: unit white noise into the CETI filter",
                               "two-sided input PSD"),
        "points_per_decade": Parameter(400.0, "", "", "integration density"),
    }

    def _coerce(self, key, value):
        if self.parameters[key].kind == "text_or_null":
            if value is not None and not isinstance(value, str):
                raise SpecError(f"parameter {key!r} must be a signal name, got {value!r}", self.location)
            return value
        return super()._coerce(key, value)

    def value(self, analysis, gradient):
        p = self.params
        H = self.path(analysis, p["path"], axis=p["signal"] or self.axis, gradient=gradient)
        out = rms(H, p["w_range"], input_psd=p["input_psd"], gradient=gradient,
                  points_per_decade=int(p["points_per_decade"]))
        return out["rms"], out.get("rms_gradient"), {"w": out["plot"]["w"], "curve": out["plot"]["value"]}
