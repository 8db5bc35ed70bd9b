"""ADS-33E attitude bandwidth and phase delay: BnwAtH1 (check only; roll "Lat", yaw "Dir", pitch).

The definitions are those of ADS-33E as used in Sec. 6.3.3 of the dissertation
(:func:`attitude_bandwidth`, the maths of this family). The boundary polygons themselves were not
found in any source we could read (hq_boundaries.md), so every boundary is a parameter and the
defaults are boxes marked assumed, except the ADS-33E yaw Level 1 bandwidth of 2 rad/s for
"all other MTEs" ([V] Malpica et al. 2010: relaxed "from 2 to 0.25 rad/s" for large tiltrotors)
and the LCTR2 yaw relaxation to 0.25 rad/s ([V], same). Two default sets, chosen with
``boundaries``: ``"ads33e"`` (hover, all other MTEs, UCE > 1 as Table 6.1 says) and ``"lctr2"``
(the piloted-simulation boundaries of the dissertation's Ref. 28, which also bound the bandwidth
from above because high bandwidth gave objectionable pilot-station accelerations). The assumed
defaults reproduce the placements the dissertation reports for its designs (Sec. 6.3.3 with
Table 6.3/6.4: roll (1.87 rad/s, 0.21 s) Level 2 for ADS-33E; pitch (2.44, 0.06) Level 1 for
ADS-33E and on the Level 1/2 border for LCTR2; yaw (1.10, 0.09) Level 2 for ADS-33E, Level 1 for
LCTR2).

Normalization: box rule on the axes as plotted (log bandwidth, linear phase delay): the worst of
``normalize_1d(log w_BW, log b12, log b23)`` for the lower (and optional upper) bandwidth limits
and ``normalize_1d(tau_p, t12, t23)``.
"""
from __future__ import annotations

import math

import numpy as np

from workbench.errors import SpecError
from workbench.specs.base import Parameter, Spec, component, register, worst_component
from workbench.specs.frequency_function import (POINTS_PER_DECADE, check_w_range, crossings, frequency_function,
                                                implicit_derivative, integrated, local_response, solve_brackets,
                                                wrap_pi)
from workbench.specs.window import BoxRegions


# ---------------------------------------------------------------------------- the maths
def _phase_crossing(f, w, unwrapped, target_rad, first_only=True):
    """Frequencies where the unwrapped phase crosses ``target_rad`` (refined on the exact phase,
    locally wrapped about the target)."""
    d = unwrapped - target_rad
    idx = np.nonzero(np.sign(d[:-1]) * np.sign(d[1:]) <= 0)[0]
    out = []
    if f.exact and idx.size:
        fn = lambda t: wrap_pi(np.angle(f.value(np.exp(t))) - target_rad)
        # the locally wrapped phase at the bracket ends (a bracket where it does not change sign
        # is a wrap artefact of the unwrapped scan: skipped)
        hw = wrap_pi(unwrapped - target_rad)
    for i in idx:
        if d[i] == 0:
            out.append(float(w[i]))
        elif f.exact:
            ha, hb = hw[i], hw[i + 1]
            if ha * hb > 0:
                continue
            if ha == 0 or hb == 0:
                out.append(float(w[i] if ha == 0 else w[i + 1]))
            else:
                t = solve_brackets(fn, [math.log(w[i])], [math.log(w[i + 1])], [ha], [hb])[0]
                out.append(math.exp(t))
        else:
            t = math.log(w[i]) + (math.log(w[i + 1]) - math.log(w[i])) * d[i] / (d[i] - d[i + 1])
            out.append(math.exp(t))
        if first_only:
            break
    return out


def attitude_bandwidth(H, w_range=(0.01, 100.0), response_type: str = "rate",
                       gradient: bool = False, points_per_decade: int = POINTS_PER_DECADE) -> dict:
    """ADS-33E attitude bandwidth and phase delay of a stick -> attitude response.

    Reading of the ADS-33E definitions (as used in Sec. 6.3.3 of the dissertation): ``w180`` is
    the lowest frequency where the phase (unwrapped from low frequency) reaches -180 deg;
    ``bandwidth_phase`` = w135, where the phase is -135 deg (45 deg phase margin);
    ``bandwidth_gain`` is the frequency below w180 where the gain is 6 dB above the gain at w180
    (6 dB gain margin); the phase delay is ``tau_p = dphi_2w180 / (2 w180)`` with
    ``dphi_2w180 = -180 deg - phase(2 w180)`` in rad. Check: for ``e^(-tau s)/s``, w135 =
    pi/(4 tau), w180 = pi/(2 tau) and tau_p = tau/2 exactly.

    Parameters
    ----------
    H : any accepted SISO source
        Attitude response to stick (e.g. phi/dlat, rad/in).
    w_range : (float, float)
        Scan range, rad/s.
    response_type : {"rate", "attitude"}
        ``"rate"``: bandwidth = min(gain, phase bandwidths); ``"attitude"`` (ACAH): bandwidth =
        phase bandwidth.
    gradient : bool
        Add ``*_gradient`` keys.

    Returns
    -------
    dict
        ``bandwidth_phase``, ``bandwidth_gain``, ``bandwidth``, ``w180`` (rad/s; nan if the phase
        never reaches the level in the range), ``phase_delay`` (s; 0 if w180 is not reached or
        2 w180 is above the range), ``gain_limited`` (bool).
    """
    if response_type not in ("rate", "attitude"):
        raise SpecError(f"response_type must be 'rate' or 'attitude', got {response_type!r}")
    f = frequency_function(H)
    w, v = f.grid(w_range, points_per_decade)
    ph = np.unwrap(np.angle(v))
    w135 = (_phase_crossing(f, w, ph, -0.75 * np.pi) or [math.nan])[0]
    w180 = (_phase_crossing(f, w, ph, -np.pi) or [math.nan])[0]
    ng = f.gain_count() if gradient else 0
    out = {"bandwidth_phase": w135, "w180": w180, "bandwidth_gain": math.nan, "phase_delay": 0.0,
           "plot": {"w": w, "value": v}}
    grads = {k: np.zeros(ng) for k in ("bandwidth_phase", "w180", "bandwidth_gain", "phase_delay")}
    if gradient and math.isfinite(w135):
        vk, gk, dk = local_response(f, w135, True)
        grads["bandwidth_phase"] = implicit_derivative((gk / vk).imag, (dk / vk).imag)
    if math.isfinite(w180):
        v180, g180, d180 = local_response(f, w180, gradient)
        if gradient:
            dw180 = implicit_derivative((g180 / v180).imag, (d180 / v180).imag)
            grads["w180"] = dw180
        target = math.log(2.0 * abs(v180))
        below = w <= w180
        wg = crossings(f, w[below], v[below], lambda x: np.log(np.maximum(np.abs(x), 1e-300)) - target)
        if wg:
            wbg = max(wg)
            out["bandwidth_gain"] = wbg
            if gradient:
                vk, gk, dk = local_response(f, wbg, True)
                # h = ln|H(wbg)| - ln 2 - ln|H(w180)|, with w180 itself moving
                dh_g = (gk / vk).real - ((g180 / v180).real + (d180 / v180).real * dw180)
                grads["bandwidth_gain"] = implicit_derivative(dh_g, (dk / vk).real)
        w2 = 2.0 * w180
        if w2 <= check_w_range(w_range)[1] or f.exact:
            local = np.geomspace(w180, w2, 129)
            phl = np.unwrap(np.concatenate([[np.angle(v180)], np.angle(f.value(local[1:]))]))
            phl += -np.pi - phl[0]
            dphi = -np.pi - phl[-1]
            out["phase_delay"] = dphi / (2.0 * w180)
            if gradient:
                v2, g2, d2 = local_response(f, w2, True)
                dphase2 = (g2 / v2).imag + (d2 / v2).imag * 2.0 * dw180
                grads["phase_delay"] = -dphase2 / (2.0 * w180) - dphi / (2.0 * w180 ** 2) * dw180
    bg, bp = out["bandwidth_gain"], out["bandwidth_phase"]
    if response_type == "rate" and math.isfinite(bg) and (not math.isfinite(bp) or bg < bp):
        out["bandwidth"], out["gain_limited"] = bg, True
        grads["bandwidth"] = grads["bandwidth_gain"]
    else:
        out["bandwidth"], out["gain_limited"] = bp, False
        grads["bandwidth"] = grads["bandwidth_phase"]
    if gradient:
        for k, g in grads.items():
            out[f"{k}_gradient"] = np.asarray(g, dtype=float)
    return out


# ---------------------------------------------------------------------------- the spec

_A = "assumed: ADS-33E polygon not found (hq_boundaries.md)"
_L = "assumed: LCTR2 boundaries of Ref. 28 not found (hq_boundaries.md)"
#: Default boxes: (bw_min12, bw_max12, delay12, bw_min23, bw_max23, delay23), rad/s and s.
BOUNDARY_SETS = {
    "ads33e": {
        "roll": (2.0, None, 0.15, 1.0, None, 0.25),
        "pitch": (2.0, None, 0.15, 1.0, None, 0.25),
        "yaw": (2.0, None, 0.15, 1.0, None, 0.25),
    },
    "lctr2": {
        "roll": (1.0, 3.0, 0.25, 0.5, 6.0, 0.35),
        "pitch": (1.0, 2.5, 0.25, 0.5, 5.0, 0.35),
        "yaw": (0.25, None, 0.2, 0.125, None, 0.3),
    },
}
_KEYS = ("bandwidth_level12", "bandwidth_max_level12", "delay_level12",
         "bandwidth_level23", "bandwidth_max_level23", "delay_level23")


@register
class BnwAtH1(Spec):
    """ADS-33E attitude bandwidth vs phase delay."""

    name = "BnwAtH1"
    description = "Bandwidth (other MTEs, UCE > 1)"
    default_type = "check"
    parameters = {
        "boundaries": Parameter("ads33e", "", "D: Sec. 6.3.3 (ADS-33E and the LCTR2 boundaries of Ref. 28)",
                                "default boundary set", "choice:ads33e|lctr2"),
        "bandwidth_level12": Parameter(2.0, "rad/s", _A, "Level 1/2 minimum bandwidth"),
        "bandwidth_max_level12": Parameter(None, "rad/s", "", "Level 1/2 maximum bandwidth (null: none)",
                                           "number_or_null"),
        "delay_level12": Parameter(0.15, "s", _A, "Level 1/2 maximum phase delay"),
        "bandwidth_level23": Parameter(1.0, "rad/s", _A, "Level 2/3 minimum bandwidth"),
        "bandwidth_max_level23": Parameter(None, "rad/s", "", "Level 2/3 maximum bandwidth (null: none)",
                                           "number_or_null"),
        "delay_level23": Parameter(0.25, "s", _A, "Level 2/3 maximum phase delay"),
        "response_type": Parameter("attitude", "", "D: ACAH response type (Sec. 6.1)",
                                   "ADS-33E response type", "choice:attitude|rate"),
        "w_range": Parameter((0.01, 100.0), "rad/s", "assumed: scan range", "frequency range", "range"),
        "integrate_rate": Parameter(False, "", "", "the command path gives a rate (e.g. r/dped of a rate "
                                    "command yaw axis): divide by jw for the attitude (heading)", "bool"),
    }

    def __init__(self, axis="roll", type=None, location=None, variant=None, **parameters):
        chosen = parameters.get("boundaries", "ads33e")
        table = BOUNDARY_SETS.get(chosen, {}).get(axis)
        defaults = {}
        if table is not None:
            prov = _A if chosen == "ads33e" else _L
            for key, value in zip(_KEYS, table):
                if key not in parameters:
                    defaults[key] = value
        super().__init__(axis, type, location, variant, **parameters)
        for key, value in defaults.items():
            self.params[key] = value
            self.parameter_provenance[key] = prov if value is not None else ""
        if chosen == "ads33e" and axis == "yaw" and "bandwidth_level12" not in parameters:
            self.parameter_provenance["bandwidth_level12"] = "V: Malpica et al. 2010 (2 rad/s, all other MTEs)"
        if chosen == "lctr2" and axis == "yaw" and "bandwidth_level12" not in parameters:
            self.parameter_provenance["bandwidth_level12"] = "V: Malpica et al. 2010 (relaxed to 0.25 rad/s)"
        self.validate()

    def validate(self):
        p = self.params
        if not p["bandwidth_level23"] < p["bandwidth_level12"] or not p["delay_level23"] > p["delay_level12"]:
            raise SpecError(f"{self.name}: Level 1 outside Level 2: Level 2/3 bandwidth must be below and "
                            "delay above the Level 1/2 values", self.location)
        m12, m23 = p["bandwidth_max_level12"], p["bandwidth_max_level23"]
        if (m12 is None) != (m23 is None) or (m12 is not None and not m23 > m12 > p["bandwidth_level12"]):
            raise SpecError(f"{self.name}: Level 1 outside Level 2: maximum bandwidths must be both null or "
                            "bandwidth_max_level23 > bandwidth_max_level12 > bandwidth_level12", self.location)

    def _evaluate(self, analysis, gradient):
        p = self.params
        H = self.path(analysis, "command", gradient=gradient)
        if p["integrate_rate"]:
            H = integrated(H)
        bw = attitude_bandwidth(H, p["w_range"], p["response_type"], gradient=gradient)
        wbw, tau = float(bw["bandwidth"]), float(bw["phase_delay"])
        dlogw = bw["bandwidth_gradient"] / wbw if gradient and math.isfinite(wbw) else (
            np.zeros(len(analysis.gains)) if gradient else None)
        logw = math.log(wbw) if math.isfinite(wbw) else math.nan
        comps = [component(logw, dlogw, math.log(p["bandwidth_level12"]), math.log(p["bandwidth_level23"])),
                 component(tau, bw.get("phase_delay_gradient"), p["delay_level12"], p["delay_level23"])]
        if p["bandwidth_max_level12"] is not None:
            comps.append(component(logw, dlogw, math.log(p["bandwidth_max_level12"]),
                                   math.log(p["bandwidth_max_level23"])))
        n, dn = worst_component(comps)
        raw = {"bandwidth": wbw, "phase_delay": tau, "bandwidth_phase": bw["bandwidth_phase"],
               "bandwidth_gain": bw["bandwidth_gain"], "w180": bw["w180"]}
        return raw, n, {"raw": raw}, dn

    def window(self, result):
        """Bandwidth (log) x phase delay with the Level boxes
        (:class:`~workbench.specs.window.BoxRegions`)."""
        p = self.params
        return BoxRegions((p["bandwidth_level12"], p["bandwidth_max_level12"], 0, p["delay_level12"]),
                          (p["bandwidth_level23"], p["bandwidth_max_level23"], 0, p["delay_level23"]),
                          (result.raw["bandwidth"], result.raw["phase_delay"]), "bandwidth [rad/s]",
                          "phase delay [s]", xlog=True, xlim=(0.1, 10.0),
                          ylim=(0, max(0.4, 1.2 * result.raw["phase_delay"])))
