"""What the report shows of one result directory: the result file, the responses recomputed at
its gains, the key figures of Tables 6.3-6.4, the spec windows and the DMO table.

A result directory holds ``result.json`` (format of :mod:`workbench.optimize.result`) and, for
a DMO, ``dmo.csv``. The responses are not stored: the design YAML named in the result is loaded
again (``workbench.design.Design``) and evaluated at the stored gains, so the figures
are exact at any frequency and never out of step with the code.

Key figures (Tables 6.3-6.4 of the dissertation), per axis, all on exact analysis paths through
the spec families' maths (:mod:`workbench.specs.stability`, ``crossover``, ``bandwidth``,
``loes``, ``disturbance``, ``rms``):

- crossover ``wc`` (rad/s): the lowest gain crossover of the broken loop in the rigid-body range;
- rigid PM/GM: smallest-magnitude phase and gain margins in the rigid-body range (footnote 1 of
  Table 6.3: requirement 6 dB / 45 deg); structural PM/GM: the same in the structural range
  (footnote 2: 8 dB / 60 deg), "-" when the loop has no crossing there;
- bandwidth and phase delay: ADS-33E ``w_BW`` and ``tau_p`` of the command response — the
  attitude response for attitude-command axes (roll, pitch), the integral of the rate response
  (``H/(jw)``) for rate-command axes (yaw); for heave the first-order LOES fit of ``hdot/dcol``
  gives ``1/T_hdot`` and ``tau_hdot`` instead (Table 6.4);
- DRB (rad/s) and DRP (dB) of the disturbance (sensitivity) response;
- strain RMS (Eqn 6.8, 1-100 rad/s) of every turbulence -> strain path and its change, in %,
  from the first design of the comparison.

The rigid-body and structural ranges and zone sizes come from the design's NicMgG1 / NicMgSt
(or StbMgG1 / StbMgG2) specs when it has them; otherwise the margin table of the spec library
(:data:`workbench.specs.margin_levels.MARGIN_LEVELS`: 0.1-12 and 10-40 rad/s, 6 dB/45 deg and
8 dB/60 deg, the dissertation's Table 6.1 and the captions of Figs 6.51-6.52).

Units of the stick -> response figures (:func:`axis_units`): the plant's units
(``LinearModel.units``) of each axis's response signal and stick input, angles shown in degrees
(rad -> deg, rad/s -> deg/s), other units as given; a plant without units is labelled by axis
name (:func:`axis_rule_units`: deg/in, deg/s/in for yaw, ft/s/in for heave).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from workbench.config import load_yaml, plain
from workbench.errors import WorkbenchError
from workbench.lti.time_response import step_response
from workbench.specs import crossover, stability
from workbench.specs.bandwidth import attitude_bandwidth
from workbench.specs.disturbance import disturbance_rejection
from workbench.specs.frequency_function import FrequencyFunction, NotEvaluable, integrated
from workbench.specs.loes import first_order_loes
from workbench.specs.margin_levels import margin_level
from workbench.specs.rms import rms

#: Rigid-body and structural frequency ranges (rad/s) when the design has no margin spec.
LOW_RANGE = margin_level("rigid", "w_range")
STRUCTURAL_RANGE = margin_level("structural", "w_range")
#: Exclusion zones (gm dB, pm deg, shape) when the design has no Nichols spec.
LOW_ZONE = (margin_level("rigid", "gm_level12"), margin_level("rigid", "pm_level12"), "ellipse")
STRUCTURAL_ZONE = (margin_level("structural", "gm_level12"), margin_level("structural", "pm_level12"),
                   "ellipse")
#: Frequency span of the report's figures, rad/s, and base density (points per decade).
W_SPAN = (0.01, 100.0)
POINTS_PER_DECADE = 150
#: Strain RMS integration range, rad/s (Eqn 6.8).
RMS_RANGE = (1.0, 100.0)
#: Step-response duration and step, s.
STEP_DURATION = 10.0
STEP_DT = 0.01
#: Path kinds drawn per control axis.
AXIS_KINDS = ("broken", "broken_nostruct", "command", "command_model", "disturbance",
              "turbulence_actuator", "actuator_command")
#: Axes whose command is a rate (bandwidth measured on the integrated response).
RATE_AXES = ("yaw", "directional", "heading")
#: Axes judged by a first-order LOES fit instead of the ADS-33E bandwidth.
LOES_AXES = ("heave", "vertical")


@dataclass
class AxisRanges:
    """Rigid-body and structural ranges (rad/s) and the exclusion zones of one axis."""

    low: tuple[float, float] = LOW_RANGE
    structural: tuple[float, float] = STRUCTURAL_RANGE
    low_zone: tuple[float, float, str] = LOW_ZONE
    structural_zone: tuple[float, float, str] = STRUCTURAL_ZONE
    #: Edge-rule bands (dB) of the two ranges: the margin specs' Level 1/2 gain margins
    #: (:mod:`workbench.specs.ranges`), so the key figures see the crossings the specs see.
    low_band: float = LOW_ZONE[0]
    structural_band: float = STRUCTURAL_ZONE[0]


@dataclass
class DesignView:
    """Everything the report draws of one result directory.

    Attributes
    ----------
    label : str
        Name shown in legends and tables (unique within a comparison).
    directory : Path
    result : dict
        The ``result.json`` content.
    plant : str
        Plant model name or file.
    axes : list of str
        Control axes of the design.
    w : ndarray
        Frequency grid of the responses, rad/s.
    responses : dict
        ``(kind, axis) -> complex ndarray`` on ``w``.
    strain_axes : list of str
        Strain outputs with a turbulence path.
    steps : dict
        ``axis -> (t, y, y_command)`` step responses (s; the model's response units per unit step
        of the stick), where available.
    units : dict
        ``axis -> AxisUnits``: how the stick -> response paths are shown (from the plant's units).
    ranges : dict
        ``axis -> AxisRanges``.
    key_figures : dict
        ``axis -> {figure name: value}`` and ``"strain" -> {strain axis: RMS}``.
    spec_windows : list
        ``(spec id, spec, SpecResult)`` for the spec windows.
    dmo : pandas.DataFrame or None
    dmo_spec_labels : dict
        DMO spec key -> :class:`workbench.report.dmo_figures.DmoSpecLabel` (the spec library's
        description, the requirement's units, strain RMS or not).
    dmo_structural_gains : list of str
        Gains of the design that act only in structural feedback paths.
    dmo_outcome : dict or None
        The ``dmo.outcome`` record of ``result.json`` (:mod:`workbench.optimize.dmo`): whether
        the DMO reached its own end (Pareto-optimal step) or stopped first (best so far).
    architecture_text : str
        The design's ``architecture:`` section as YAML.
    notes : list of str
        What could not be drawn and why.
    """

    label: str
    directory: Path
    result: dict
    plant: str = ""
    axes: list = field(default_factory=list)
    w: np.ndarray = field(default_factory=lambda: np.zeros(0))
    responses: dict = field(default_factory=dict)
    strain_axes: list = field(default_factory=list)
    steps: dict = field(default_factory=dict)
    units: dict = field(default_factory=dict)
    ranges: dict = field(default_factory=dict)
    key_figures: dict = field(default_factory=dict)
    spec_windows: list = field(default_factory=list)
    dmo: Any = None
    dmo_spec_labels: dict = field(default_factory=dict)
    dmo_structural_gains: list = field(default_factory=list)
    dmo_outcome: dict | None = None
    architecture_text: str = ""
    notes: list = field(default_factory=list)


def frequency_grid(eigenvalues=()) -> np.ndarray:
    """Log grid over :data:`W_SPAN` plus points around every lightly damped eigenvalue (rad/s):
    at ``wd + k zeta wn``, k in +-{0, 0.25, 0.5, 1, 2, 4}, so resonances are drawn at their true
    peak however light (the plant's and the closed loop's modes)."""
    lo, hi = W_SPAN
    w = np.geomspace(lo, hi, int(POINTS_PER_DECADE * math.log10(hi / lo)) + 1)
    extra = []
    offsets = np.array([-4.0, -2.0, -1.0, -0.5, -0.25, 0.0, 0.25, 0.5, 1.0, 2.0, 4.0])
    for lam in np.asarray(eigenvalues, dtype=complex).ravel():
        wn = abs(lam)
        if lam.imag <= 0 or wn == 0 or -lam.real / wn > 0.3:
            continue
        extra.extend(lam.imag + max(abs(lam.real), 1e-6 * wn) * offsets)
    extra = np.asarray(extra)
    extra = extra[(extra > lo) & (extra < hi)]
    return np.unique(np.concatenate([w, extra]))


def _spec_param(spec, key, default=None):
    params = getattr(spec, "params", None) or {}
    return params.get(key, default)


def axis_ranges(specs, axis: str) -> AxisRanges:
    """Ranges and zones of ``axis`` from the design's margin specs (defaults otherwise)."""
    r = AxisRanges()
    for spec in specs:
        if getattr(spec, "axis", None) != axis:
            continue
        name = getattr(spec, "name", "")
        w_range = _spec_param(spec, "w_range")
        if name in ("NicMgG1", "StbMgG1") and w_range is not None:
            r.low = tuple(float(x) for x in w_range)
        if name in ("NicMgSt", "StbMgG2") and w_range is not None:
            r.structural = tuple(float(x) for x in w_range)
        if name == "StbMgG1" and getattr(spec, "variant", None) is None:
            r.low_band = float(_spec_param(spec, "gm_level12", r.low_band))
        if name == "StbMgG2" and getattr(spec, "variant", None) is None:
            r.structural_band = float(_spec_param(spec, "gm_level12", r.structural_band))
        if name in ("NicMgG1", "NicMgSt"):
            default = LOW_ZONE if name == "NicMgG1" else STRUCTURAL_ZONE
            zone = (float(_spec_param(spec, "gm_level12", default[0])),
                    float(_spec_param(spec, "pm_level12", default[1])),
                    str(_spec_param(spec, "shape", default[2])))
            if name == "NicMgG1":
                r.low_zone = zone
            else:
                r.structural_zone = zone
    return r


def _exact_path(analysis, kind, axis):
    return FrequencyFunction(evaluate=lambda w: analysis.response(kind, axis, np.asarray(w, dtype=float)).value,
                             exact=True, name=f"{kind} {axis}")


def _finite(x):
    return float(x) if x is not None and math.isfinite(float(x)) else None


def key_figures(analysis, axis: str, ranges: AxisRanges, available: set) -> dict:
    """Table 6.3-6.4 figures of one axis (see module docstring); None where undefined."""
    out: dict[str, float | None] = {}
    if ("broken", axis) in available:
        # the margin specs' own rule and convention (workbench.specs.ranges): the crossover
        # CrsMnG2 reads, the crossings StbMgG1/G2 count, signed upper and lower gain margins
        L = _exact_path(analysis, "broken", axis)
        for label, w_range, band in (("rigid", ranges.low, ranges.low_band),
                                     ("structural", ranges.structural, ranges.structural_band)):
            m = stability.range_margins(L, w_range, band)
            if label == "rigid":
                try:
                    out["crossover"] = crossover.loop_crossover(L, m)[0]
                except NotEvaluable:
                    out["crossover"] = None
            out[f"pm_{label}"] = _finite(m["phase_margin_deg"])
            out[f"gm_{label}"] = _finite(m["gain_margin_db"])
            out[f"gm_{label}_upper"] = _finite(m["gain_margin_upper_db"])
            out[f"gm_{label}_lower"] = _finite(m["gain_margin_lower_db"])
            out[f"margins_{label}"] = stability.margin_text(m)
    if ("command", axis) in available:
        H = _exact_path(analysis, "command", axis)
        if axis in LOES_AXES:
            fit = first_order_loes(H, (0.1, 10.0))
            out["inverse_time_constant"] = 1.0 / fit["time_constant"] if fit["time_constant"] > 0 else None
            out["loes_delay"] = fit["delay"]
        else:
            if axis in RATE_AXES:
                H = integrated(H)
            bw = attitude_bandwidth(H, (0.01, 100.0), "rate" if axis in RATE_AXES else "attitude")
            out["bandwidth"] = _finite(bw["bandwidth"])
            out["phase_delay"] = _finite(bw["phase_delay"])
    if ("disturbance", axis) in available:
        d = disturbance_rejection(_exact_path(analysis, "disturbance", axis), (0.01, 100.0))
        out["drb"] = float(d["drb"])
        out["drp"] = float(d["drp_db"])
    return out


@dataclass(frozen=True)
class AxisUnits:
    """How the report shows the stick -> response paths of one axis (command response, command
    model, step response).

    Attributes
    ----------
    scale : float
        Shown value = ``scale`` x the value in the model's units (180/pi for a response in rad
        per inch shown in deg/in; 1 for ft/s/in).
    response : str
        Shown unit of the response (``"deg"``, ``"deg/s"``, ``"ft/s"``).
    input : str
        Shown unit of the stick (``"in"``); a step response is the response to a step of one
        such unit.
    source : str
        ``"model"`` when the plant's units gave the response or the stick unit, ``"axis rule"``
        when both came from the axis name (a model without units).
    """

    scale: float
    response: str
    input: str
    source: str = "axis rule"

    @property
    def label(self) -> str:
        """Unit of the command response, response per input: ``"deg/in"``, ``"ft/s/in"``, and
        ``"ft/s/(deg/s)"`` for an input unit with a ``/`` in it (so it cannot be misread)."""
        per = f"({self.input})" if "/" in self.input else self.input
        return f"{self.response}/{per}"


def display_unit(unit: str) -> tuple[float, str]:
    """The unit a report shows for a model unit, and the factor to it.

    Angles are radians inside the workbench and degrees in reports (DESIGN.md, Conventions):
    ``rad`` -> ``deg`` and ``rad/<anything>`` -> ``deg/<anything>`` (``rad/s`` -> ``deg/s``,
    ``rad/s^2`` -> ``deg/s^2``), scale 180/pi. Every other unit (``ft/s``, ``in``, ``deg``, or
    one the report does not know) is shown as given, scale 1.

    Parameters
    ----------
    unit : str
        Unit string of a signal, as in ``LinearModel.units``.

    Returns
    -------
    scale : float
        Shown value = ``scale`` x the value in ``unit``.
    shown : str
        The unit shown.
    """
    unit = unit.strip()
    if unit == "rad" or unit.startswith("rad/"):
        return 180.0 / math.pi, "deg" + unit[3:]
    return 1.0, unit


def axis_rule_units(axis: str) -> AxisUnits:
    """Units of an axis's command response from its name alone, for a plant without units
    (Sec. 6.3.2 of the dissertation, inches of stick): ft/s/in for heave (:data:`LOES_AXES`),
    deg/s/in for yaw rate (:data:`RATE_AXES`), deg/in (attitude) otherwise; the response is
    taken to be in ft/s or rad (/s), so the scale is 1 or 180/pi.

    Parameters
    ----------
    axis : str
        Axis name (``"roll"``, ``"yaw"``, ``"heave"``, ...).

    Returns
    -------
    AxisUnits
    """
    if axis in LOES_AXES:
        return AxisUnits(1.0, "ft/s", "in")
    if axis in RATE_AXES:
        return AxisUnits(180.0 / math.pi, "deg/s", "in")
    return AxisUnits(180.0 / math.pi, "deg", "in")


def signal_unit(signal, units, signals=None) -> str | None:
    """Unit of a response signal as an architecture section names it, from the plant's units.

    Parameters
    ----------
    signal : str or mapping
        A plant output name, the name of a derived signal of ``signals``, or an inline
        combination ``{plant output: weight}`` (the ``response:`` field of an axis).
    units : mapping of str to str
        The plant's ``LinearModel.units``.
    signals : mapping, optional
        The architecture's ``signals:`` section (``name -> {combine: {output: weight}}`` or
        ``{isolate: {left, right, cg, arm, symmetric}}``).

    Returns
    -------
    str or None
        The unit; for a combination the unit its terms share (None when they differ or one is
        unknown: the weights then carry units the report cannot see); for an ``isolate``
        signal (Eqn 6.6, a tip accelerometer minus the rigid-body part) the accelerometers'
        unit. None when the plant gives no unit.
    """
    units = units or {}
    if isinstance(signal, str):
        if signal in units:
            return str(units[signal])
        definition = (signals or {}).get(signal)
        if not isinstance(definition, dict):
            return None
        if isinstance(definition.get("combine"), dict):
            return signal_unit(definition["combine"], units)
        iso = definition.get("isolate")
        if isinstance(iso, dict):
            # the cg term is an angular acceleration times an arm: in the accelerometers' unit
            names = [iso[k] for k in ("left", "right") if isinstance(iso.get(k), str)]
            return signal_unit({n: 1.0 for n in names}, units) if names else None
        return None
    if isinstance(signal, dict) and signal:
        found = {str(units[k]) if k in units else None for k in signal}
        return found.pop() if len(found) == 1 else None
    return None


def axis_units(axis: str, units=None, response=None, stick: str | None = None, signals=None) -> AxisUnits:
    """Units of an axis's command response from the plant's units of its response signal and
    stick input, shown as :func:`display_unit` says (rad -> deg, rad/s -> deg/s, others as
    given).

    The stick is the axis's pilot input (``stick:`` of the axis); the committed designs name it
    after the plant input it drives, whose unit the plant gives (``dlat: in``). A part the
    plant has no unit for comes from :func:`axis_rule_units` (a response in ft/s or rad (/s),
    inches of stick), so a model without units is labelled exactly as before.

    Parameters
    ----------
    axis : str
        Axis name (for the fallback rule).
    units : mapping of str to str, optional
        The plant's ``LinearModel.units``.
    response : str or mapping, optional
        The axis's response signal (see :func:`signal_unit`).
    stick : str, optional
        The axis's stick input name.
    signals : mapping, optional
        The architecture's ``signals:`` section.

    Returns
    -------
    AxisUnits
        ``scale`` = response scale / stick scale (a stick in rad shown per deg).
    """
    rule = axis_rule_units(axis)
    units = units or {}
    resp = signal_unit(response, units, signals) if response is not None else None
    inp = units.get(stick) if stick is not None else None
    if resp is None and inp is None:
        return rule
    r_scale, r_unit = display_unit(resp) if resp is not None else (rule.scale, rule.response)
    i_scale, i_unit = display_unit(str(inp)) if inp is not None else (1.0, rule.input)
    return AxisUnits(r_scale / i_scale, r_unit, i_unit, "model")


def design_axis_units(design, axes) -> dict[str, AxisUnits]:
    """:class:`AxisUnits` of every axis of a design.

    The response and stick of each axis come from the architecture's typed definition
    (``design.architecture.definition``: each axis' ``stick`` and ``response``, the derived
    signals' weights), the units from the design's plant (``design.plant.units``).

    Parameters
    ----------
    design : object
        A loaded design (``.plant`` a LinearModel, ``.architecture.definition`` an
        ArchitectureDefinition; either may be absent, giving the per-axis rule).
    axes : sequence of str

    Returns
    -------
    dict
        ``axis -> AxisUnits``.
    """
    units = dict(getattr(getattr(design, "plant", None), "units", None) or {})
    definition = getattr(getattr(design, "architecture", None), "definition", None)
    by_name = {a.name: a for a in getattr(definition, "axes", ())}
    signals = {s.name: {"combine": dict(s.weights)} for s in getattr(definition, "signals", ())}
    out = {}
    for axis in axes:
        ax = by_name.get(axis)
        if ax is None:
            out[axis] = axis_units(axis, units)
            continue
        response = ax.response.name if ax.response.name is not None else dict(ax.response.weights)
        out[axis] = axis_units(axis, units, response, ax.stick, signals)
    return out


def collect(directory, label: str | None = None, load_design=None) -> DesignView:
    """Load a result directory and recompute what the report draws.

    Parameters
    ----------
    directory : path-like
        A result directory (``result.json`` inside) or the ``result.json`` itself.
    label : str, optional
        Legend name (default: the design name).
    load_design : callable, optional
        ``path -> design`` (default :func:`workbench.design.load_design`); a design has
        ``.plant``, ``.architecture``, ``.specs``, ``.gain_names``, ``.analysis(free gains)``
        and ``.evaluate(free gains)`` (an Evaluation with ``.results`` in the order of
        ``.specs``).

    Returns
    -------
    DesignView

    Raises
    ------
    WorkbenchError
        No result there, a result of another format version, or a design that cannot be
        loaded or analysed at the stored gains (one located line).
    """
    from workbench.optimize.result import read_result

    directory = Path(directory)
    result = read_result(directory)
    if directory.is_file():
        directory = directory.parent
    design_info = result.get("design", {})
    view = DesignView(label=label or design_info.get("name", directory.name), directory=directory,
                      result=result, plant=str(design_info.get("plant", "")),
                      axes=list(design_info.get("axes", [])))
    design_file = design_info.get("file")
    if not design_file:
        raise WorkbenchError("the result names no design file; re-run `design run`", str(directory / "result.json"))
    if not Path(design_file).exists():
        raise WorkbenchError(f"design file {design_file} of this result does not exist; the report recomputes "
                             "the responses from it (restore it or re-run `design run`)",
                             str(directory / "result.json"))
    if load_design is None:
        from workbench.design.design import load_design
    design = load_design(design_file)
    stored = result.get("gains")
    missing = [n for n in design.gain_names if not isinstance(stored, dict) or n not in stored]
    if missing:
        raise WorkbenchError(f"the result has no value for gain(s) {', '.join(missing)} of the design "
                             "(the design file changed since the run; re-run `design run`)",
                             str(directory / "result.json"))
    # every value a finite number inside the design's bounds (a located error otherwise)
    gains = design.gains_dict(design.gains_from_file(directory / "result.json"))
    analysis = design_analysis(design, gains)
    view.axes = list(analysis.axes())
    specs = list(getattr(design, "specs", []) or [])
    architecture = _architecture_section(design_file)
    view.architecture_text = _architecture_text(architecture)
    view.units = design_axis_units(design, view.axes)
    plant = getattr(design, "plant", None)
    eig = list(np.linalg.eigvals(plant.A)) if getattr(plant, "n_states", 0) else []
    eig += list(np.linalg.eigvals(analysis.closed_loop_matrix()[0]))
    view.w = frequency_grid(eig)
    available = set()
    for axis in view.axes:
        view.ranges[axis] = axis_ranges(specs, axis)
        for kind in AXIS_KINDS:
            try:
                view.responses[(kind, axis)] = np.asarray(analysis.response(kind, axis, view.w).value, dtype=complex)
                available.add((kind, axis))
            except WorkbenchError:
                continue
    for name in _strain_candidates(design, specs, view.axes):
        try:
            view.responses[("turbulence_strain", name)] = np.asarray(
                analysis.response("turbulence_strain", name, view.w).value, dtype=complex)
            view.strain_axes.append(name)
        except WorkbenchError:
            continue
    for axis in view.axes:
        view.key_figures[axis] = key_figures(analysis, axis, view.ranges[axis], available)
        step = _step(design, analysis, axis)
        if step is not None:
            view.steps[axis] = step
    if view.strain_axes:
        view.key_figures["strain"] = {
            s: rms(_exact_path(analysis, "turbulence_strain", s), RMS_RANGE)["rms"] for s in view.strain_axes}
    for spec, res in spec_results(design, gains):
        view.spec_windows.append((getattr(spec, "id", f"{spec.name}.{spec.axis}"), spec, res))
    dmo_file = directory / "dmo.csv"
    if dmo_file.exists():
        import pandas as pd

        try:
            view.dmo = pd.read_csv(dmo_file)
        except (ValueError, OSError) as exc:
            raise WorkbenchError(f"cannot read the DMO table ({exc})", str(dmo_file)) from None
        dmo_keys = [str(c).split(":", 1)[1] for c in view.dmo.columns if str(c).startswith("required:")]
        view.dmo_spec_labels = dmo_spec_labels(specs, dmo_keys)
        view.dmo_structural_gains = structural_gains(design)
        record = result.get("dmo")
        view.dmo_outcome = record.get("outcome") if isinstance(record, dict) else None
    return view


def dmo_spec_labels(specs, keys) -> dict:
    """DMO spec key -> :class:`workbench.report.dmo_figures.DmoSpecLabel` from the design's specs: the
    spec library's description, the units of the Level 1/2 boundary (the ``required:`` column)
    and whether it is a strain RMS (``RmsAcG1`` on the turbulence -> strain path)."""
    from workbench.report.dmo_figures import DmoSpecLabel, dmo_spec_label

    by_key = {getattr(s, "id", f"{s.name}.{s.axis}"): s for s in specs}
    out = {}
    for key in keys:
        spec = by_key.get(key)
        if spec is None:        # the design changed since the DMO: name it by its key
            out[key] = dmo_spec_label(key)
            continue
        boundary = getattr(spec, "parameters", {}).get("level12")
        params = getattr(spec, "params", {})
        out[key] = DmoSpecLabel(str(getattr(spec, "description", "")), getattr(boundary, "unit", "") or "",
                                "path" in params and params["path"] == "turbulence_strain")
    return out


def structural_gains(design) -> list[str]:
    """Every gain of the design that moves only with free gains acting in structural feedback
    paths only (``Architecture.is_structural_gain``)."""
    arch = getattr(design, "architecture", None)
    table = getattr(arch, "gain_table", None)
    if table is None or not hasattr(arch, "is_structural_gain"):
        return []
    free = [arch.is_structural_gain(name) for name in table.free]
    out = []
    for i, name in enumerate(table.names):
        uses = np.flatnonzero(np.asarray(table.J)[i] != 0)
        if uses.size and all(free[j] for j in uses):
            out.append(name)
    return out


def free_gains(design, gains: dict) -> np.ndarray:
    """The design's free-gain vector (order of ``design.gain_names``) from a gains mapping."""
    return np.array([float(gains[n]) for n in design.gain_names])


def design_analysis(design, gains: dict):
    """The design's Analysis at the gains of a result (``design.analysis`` takes the free-gain
    vector)."""
    return design.analysis(free_gains(design, gains))


def spec_results(design, gains: dict) -> list:
    """``[(spec, SpecResult)]`` of every spec of the design at the gains of a result."""
    ev = design.evaluate(free_gains(design, gains))
    results = getattr(ev, "results", None)
    if results is not None:
        return list(zip(design.specs, results))
    return list(ev)


def _architecture_section(design_file) -> dict:
    """The design file's ``architecture:`` section as written, for the report's text of it ({}
    when the file cannot be read again)."""
    try:
        doc = load_yaml(design_file)
    except WorkbenchError:
        return {}
    arch = doc.get("architecture") if isinstance(doc, dict) else None
    return arch if isinstance(arch, dict) else {}


def _architecture_text(architecture: dict) -> str:
    import yaml

    if not architecture:
        return ""
    return yaml.safe_dump(plain(architecture), sort_keys=False, default_flow_style=None)



def _strain_candidates(design, specs, axes) -> list[str]:
    arch = getattr(design, "architecture", None)
    strains = getattr(arch, "strain_outputs", ())
    names = list(strains() if callable(strains) else strains)
    for spec in specs:
        ax = getattr(spec, "axis", "")
        if getattr(spec, "name", "").startswith("RmsAc") and ax not in axes and ax not in names:
            names.append(ax)
    plant = getattr(design, "plant", None)
    for out in getattr(plant, "outputs", ()) or ():
        if "strain" in out and out not in names:
            names.append(out)
    return names


def _step(design, analysis, axis):
    """Step responses of one axis: the closed loop (stick -> response) and the command model
    with its equivalent delay (the architecture's Pade form), simulated on the command path's
    state-space model: ``architecture.loop_model("command", axis, gains)`` (input the stick,
    outputs the response and the command model, the layout ``design loops`` exports). Returns
    ``(t, y, y_command)`` (s, the model's response units per unit of the stick; ``y_command``
    None when the path has no command-model output) or None when the architecture has no such
    model."""
    arch = getattr(design, "architecture", None)
    if arch is None or not hasattr(arch, "loop_model"):
        return None
    try:
        model = arch.loop_model("command", axis, np.asarray(analysis.gains, dtype=float))
    except WorkbenchError:
        return None
    t = np.arange(0.0, STEP_DURATION + STEP_DT / 2, STEP_DT)
    y = step_response(model, t, 0, list(range(min(2, model.n_outputs))))
    return t, y[:, 0], (y[:, 1] if y.shape[1] > 1 else None)
