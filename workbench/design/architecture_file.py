"""The ``architecture:`` and ``gains:`` sections of a design file, read into typed definitions.

Everything about the sections' *form* is checked here, once, with the file and line of the
field: unknown fields, wrong types, a reference order beyond the command model, a crossfeed to
an unknown axis, a plant input driven by two axes, ratios such as ``crossover/5``. What needs
the plant (an output that does not exist, an inverse to fit) is checked by
:class:`~workbench.control.architecture.Architecture`, at the locations these objects carry.

The sections' schema, as a design file writes it::

    architecture:
      actuators: {natural_frequency_hz: 8.0, damping: 0.7, position_limit: 10, rate_limit: 100}
      delay_order: 2                      # Pade order of the equivalent delays
      algebraic_loops: error              # or "solve" (ideal actuators, exact LFT)
      signals:                            # derived feedback signals (plant-output combinations)
        a_z_mode: {combine: {a_z_wingtip: 1.0, p_dot: 38.7}}          # Eqn 6.6, or
        a_z_mode2: {isolate: {left: a_l, right: a_r, cg: p_dot, arm: 38.7, symmetric: false}}
      turbulence:                         # CETI at the actuators (one white-noise source)
        provenance: "assumed: ..."
        strain: [strain_root_beam]
        filters: {roll: {gain: 0.05, break_frequency: 1.0}}
      nacelles: [{torque: tq, angle: nac, rate: nac_dot, proportional: 64, derivative: 14.4}]
      axes:
        roll:
          stick: dlat                     # name of the pilot input of this axis (in)
          actuator: dlat                  # plant input the axis drives
          actuator_dynamics: none         # optional: override of `actuators` (or none = ideal)
          response: phi                   # controlled response (plant output or signal)
          crossover: 2.0                  # expected crossover, rad/s (for crossover/5)
          command_model: {type: acah, gain: 0.2, natural_frequency: 1.0, damping: 1.0}
          delay: auto                     # s, or auto = actuator 2 zeta / wn
          inverse: {type: fit, output: p, order: 1, range: [1, 10]}   # or {gain:, time_constant:}
          notches:
            feedforward: [{frequency: 16.6, damping_num: 0.05, damping_den: 0.7}]
            feedback: [...]               # on the summed rigid-body PID output (Fig. 6.4)
          crossfeeds: [{to: yaw, gain: fit, output: r}]    # Eqn 6.5; or a number or gain name
          feedback:
            - {signal: phi, reference: 0, proportional: K_phi, integral_ratio: crossover/5}
            - {signal: p_meas, reference: 1, proportional: K_p, notches: [...]}
          structural:
            - {signal: a_z_mode, proportional: K_str, pi_ratio: 10}
          disturbance: {phi: 1.0}         # output disturbance weights (default: the response)
    gains:
      K_phi: {initial: -2.0, bounds: [-20.0, 0.0]}      # free
      K_phi_I: {tie: K_phi, ratio: 0.4}                # tied
      K_x: {value: 1.0}                                # fixed

``reference`` is the derivative order of the (delayed) command-model output the signal is
compared with (0: the command, 1: its rate, ...; ``none``: regulate to zero). ``proportional``,
``integral``, ``derivative`` take a gain name or a fixed number; ``integral_ratio`` (number or
``crossover/5``) ties the integral to the proportional gain, as does ``pi_ratio`` for structural
PI (Eqn 6.7). Gains multiply the error ``reference - signal``, so a positive gain is negative
feedback when the plant's on-axis response is positive.
"""
from __future__ import annotations

import math
import re
from typing import Any

from workbench.config import as_number, check_keys, require, where
from workbench.control.architecture_definition import (ALGEBRAIC_LOOP_OPTIONS, ArchitectureDefinition,
                                                       AxisDefinition, CrossfeedDefinition,
                                                       FeedbackDefinition, InverseDefinition,
                                                       NacelleDefinition, SignalDefinition, SignalRef,
                                                       TurbulenceDefinition)
from workbench.control.blocks import (Actuator, CommandModel, NacelleController, Notch, TurbulenceFilter,
                                      acah_command_model, first_order_command_model,
                                      integral_ratio_for_crossover)
from workbench.control.architecture import Architecture
from workbench.control.structural_feedback import modal_acceleration_weights
from workbench.control.gains import GainDefinition, gain_table
from workbench.errors import ArchitectureError, ConfigError

ARCHITECTURE_KEYS = ("actuators", "delay_order", "algebraic_loops", "signals", "turbulence", "nacelles",
                     "axes")
AXIS_KEYS = ("stick", "actuator", "actuator_dynamics", "response", "crossover", "command_model", "delay",
             "inverse", "notches", "crossfeeds", "feedback", "structural", "disturbance", "description")
FEEDBACK_KEYS = ("signal", "proportional", "integral", "integral_ratio", "derivative", "derivative_filter",
                 "reference", "notches", "pi_ratio", "integral_leak")
GAIN_KEYS = ("initial", "bounds", "free", "value", "tie", "ratio", "units", "description")
COMMAND_MODEL_TYPES = ("acah", "heave", "yaw", "trc", "rate")


def _num(mapping, key, context, default=None) -> float:
    if key not in mapping:
        if default is None:
            raise ConfigError(f"missing required field {key!r}", where(mapping, None, context))
        return default
    return as_number(mapping, key, context)


def _located(exc: ArchitectureError, loc: str) -> ArchitectureError:
    """A block's own error (no location) re-raised at the field that defined the block."""
    return ArchitectureError(exc.message, loc)


# ---------------------------------------------------------------------------- gains
def read_gains(section: Any, context: str = "<gains>") -> tuple[GainDefinition, ...]:
    """The ``gains:`` section as gain definitions.

    Each entry is ``{initial: x, bounds: [lo, hi]}`` (free), ``{value: x}`` or ``{initial: x,
    free: false}`` or a bare number (fixed), or ``{tie: other, ratio: r}`` (tied: ``r x other``).

    Parameters
    ----------
    section : mapping
        The section, as :func:`workbench.config.load_yaml` read it.
    context : str
        The file, for messages.

    Returns
    -------
    tuple of GainDefinition

    Raises
    ------
    ConfigError
        A malformed entry (located).
    """
    if not isinstance(section, dict) or not section:
        raise ConfigError("the gains section must be a non-empty mapping of gain definitions",
                          where(section, None, context))
    out = []
    for name, entry in section.items():
        loc = where(section, name, context)
        if isinstance(entry, (int, float)) and not isinstance(entry, bool):
            out.append(GainDefinition(str(name), "fixed", value=float(entry), where=loc))
            continue
        if not isinstance(entry, dict):
            raise ConfigError("a gain is a number (fixed) or a mapping with initial/bounds, value, "
                              "or tie/ratio", loc)
        check_keys(entry, GAIN_KEYS, context)
        doc = {k: entry.get(k) for k in ("units", "description")}
        if "tie" in entry:
            out.append(GainDefinition(str(name), "tie", tie=require(entry, "tie", str, context),
                                      ratio=as_number(entry, "ratio", context) if "ratio" in entry else 1.0,
                                      where=loc, **doc))
            continue
        if "value" in entry:
            out.append(GainDefinition(str(name), "fixed", value=as_number(entry, "value", context), where=loc, **doc))
            continue
        if "initial" not in entry and "bounds" not in entry:
            raise ConfigError("a free gain needs 'initial' or 'bounds' (or use 'value' to fix it)", loc)
        initial = as_number(entry, "initial", context) if "initial" in entry else None
        if entry.get("free", True) is False:
            if initial is None:
                raise ConfigError("a fixed gain needs 'initial' or 'value'", loc)
            out.append(GainDefinition(str(name), "fixed", value=initial, where=loc, **doc))
            continue
        bounds = (-math.inf, math.inf)
        if "bounds" in entry:
            b = entry["bounds"]
            if (not isinstance(b, list) or len(b) != 2
                    or not all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in b)):
                raise ConfigError("bounds must be [lower, upper] numbers", where(entry, "bounds", context))
            bounds = (float(b[0]), float(b[1]))
            if not all(math.isfinite(x) for x in bounds):
                raise ConfigError("bounds must be finite numbers", where(entry, "bounds", context))
            if not bounds[0] < bounds[1]:
                raise ConfigError(f"bounds [{bounds[0]}, {bounds[1]}]: lower must be below upper",
                                  where(entry, "bounds", context))
        if initial is not None and not bounds[0] <= initial <= bounds[1]:
            raise ConfigError(f"initial value {initial} is outside the bounds [{bounds[0]}, {bounds[1]}]",
                              where(entry, "initial", context))
        out.append(GainDefinition(str(name), "free", initial=initial, bounds=bounds, where=loc, **doc))
    return tuple(out)


# ---------------------------------------------------------------------------- blocks
def _notches(seq, context, prefix) -> tuple[Notch, ...]:
    if seq is None:
        return ()
    if not isinstance(seq, list):
        raise ConfigError("notches must be a list of {frequency, damping_num, damping_den}",
                          where(seq, None, context))
    out = []
    for i, n in enumerate(seq):
        if not isinstance(n, dict):
            raise ConfigError("a notch is a mapping {frequency, damping_num, damping_den}", where(seq, i, context))
        check_keys(n, ["frequency", "damping_num", "damping_den"], context)
        try:
            out.append(Notch(_num(n, "frequency", context), _num(n, "damping_num", context),
                             _num(n, "damping_den", context), name=f"{prefix}{i}"))
        except ArchitectureError as exc:
            raise _located(exc, where(seq, i, context)) from None
    return tuple(out)


def _actuator(spec, context, name, default: Actuator | None) -> Actuator | None:
    if spec is None:
        return default
    if spec == "none":
        return None
    if not isinstance(spec, dict):
        raise ConfigError("actuator dynamics: a mapping {natural_frequency_hz, damping, "
                          "position_limit, rate_limit} or 'none' (ideal)", where(spec, None, context))
    check_keys(spec, ["natural_frequency_hz", "damping", "position_limit", "rate_limit"], context)
    base = default or Actuator()
    try:
        return Actuator(_num(spec, "natural_frequency_hz", context, base.natural_frequency_hz),
                        _num(spec, "damping", context, base.damping),
                        _num(spec, "position_limit", context, 0.0) or base.position_limit,
                        _num(spec, "rate_limit", context, 0.0) or base.rate_limit, name=name)
    except ArchitectureError as exc:
        raise _located(exc, where(spec, None, context)) from None


def _command_model(ax, aname, src) -> CommandModel | None:
    spec = ax.get("command_model")
    if spec is None or spec == "none":
        return None
    if not isinstance(spec, dict):
        raise ConfigError("command_model is a mapping {type, ...} or 'none'", where(ax, "command_model", src))
    check_keys(spec, ["type", "axis", "gain", "natural_frequency", "damping", "time_constant"], src)
    kind = require(spec, "type", str, src)
    name = f"{aname}/cm"
    opt = {k: as_number(spec, k, src) for k in ("gain", "natural_frequency", "damping", "time_constant")
           if k in spec}
    try:
        if kind == "acah":
            ax_kind = spec.get("axis", "lateral")
            if ax_kind not in ("lateral", "longitudinal"):
                raise ConfigError("command_model.axis must be lateral or longitudinal", where(spec, "axis", src))
            return acah_command_model(ax_kind, opt.get("gain"), opt.get("natural_frequency"),
                                      opt.get("damping"), name=name)
        if kind in ("heave", "yaw", "trc"):
            return first_order_command_model(kind, opt.get("gain"), opt.get("time_constant"), name=name)
        if kind == "rate":
            return CommandModel(1, _num(spec, "gain", src), time_constant=_num(spec, "time_constant", src),
                                name=name)
    except ArchitectureError as exc:
        raise _located(exc, where(ax, "command_model", src)) from None
    raise ConfigError(f"unknown command model type {kind!r} ({', '.join(COMMAND_MODEL_TYPES)})",
                      where(spec, "type", src))


def _range(spec, key, default, src) -> tuple[float, float]:
    if key not in spec:
        return default
    value = spec[key]
    if (not isinstance(value, list) or len(value) != 2
            or not all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in value)
            or not 0 < value[0] < value[1]):
        raise ConfigError(f"{key} must be [low, high] frequencies, 0 < low < high rad/s", where(spec, key, src))
    return float(value[0]), float(value[1])


def _inverse(ax, cm, src) -> InverseDefinition | None:
    spec = ax.get("inverse")
    if spec is None or spec == "none":
        return None
    loc = where(ax, "inverse", src)
    if cm is None:
        raise ArchitectureError("an inverse plant needs a command model", loc)
    if not isinstance(spec, dict):
        raise ConfigError("inverse is {type: fit, output, order, range} or {gain, time_constant, "
                          "order} or 'none'", loc)
    check_keys(spec, ["type", "output", "order", "range", "gain", "time_constant"], src)
    order = int(_num(spec, "order", src, float(cm.order - 1)))
    if not 0 <= order <= cm.order - 1:
        raise ConfigError(f"inverse order must be 0..{cm.order - 1} for this command model "
                          "(it needs the command derivative above it)", where(spec, "order", src))
    kind = spec.get("type", "given")
    if kind not in ("fit", "given"):
        raise ConfigError(f"inverse type must be 'fit' or 'given', got {kind!r}", where(spec, "type", src))
    if kind == "fit":
        return InverseDefinition(order, fit_output=require(spec, "output", str, src),
                                 fit_range=_range(spec, "range", (1.0, 10.0), src), where=where(spec, "output", src))
    gain, tc = _num(spec, "gain", src), _num(spec, "time_constant", src)
    if gain == 0 or tc < 0:
        raise ArchitectureError("a given inverse needs gain != 0 and time_constant >= 0 s", loc)
    return InverseDefinition(order, gain=gain, time_constant=tc, where=loc)


def _signal_ref(spec, mapping, key, src) -> SignalRef:
    loc = where(mapping, key, src)
    if isinstance(spec, str):
        return SignalRef(spec, where=loc)
    if isinstance(spec, dict):
        return SignalRef(weights={str(k): as_number(spec, k, src) for k in spec}, where=loc,
                         weight_where={str(k): where(spec, k, src) for k in spec})
    raise ConfigError("a signal is a plant output name or a mapping {output: weight}", loc)


def _gain_field(entry, key, src):
    value = entry[key]
    if isinstance(value, str):
        return value
    return as_number(entry, key, src)


def _ratio(entry, key, crossover, src) -> float:
    value = entry[key]
    if isinstance(value, str):
        m = re.fullmatch(r"\s*crossover\s*/\s*([0-9.]+)\s*", value)
        if not m:
            raise ConfigError(f"{key} is a number or 'crossover/5'", where(entry, key, src))
        if crossover is None:
            raise ConfigError(f"{key}: {value!r} needs the axis' crossover (rad/s)", where(entry, key, src))
        return integral_ratio_for_crossover(crossover) * 5.0 / float(m.group(1))
    return as_number(entry, key, src)


def _feedback(entry, seq, i, structural, cm, crossover, aname, src) -> FeedbackDefinition:
    loc = where(seq, i, src)
    if not isinstance(entry, dict):
        raise ConfigError("a feedback entry is a mapping {signal, proportional, ...}", loc)
    # a structural entry's integral is its pi_ratio, a rigid-body entry's its integral_ratio: the
    # other is refused, not ignored (a structural reference gets its own message below)
    check_keys(entry, [k for k in FEEDBACK_KEYS if k != ("integral_ratio" if structural else "pi_ratio")], src)
    signal = _signal_ref(require(entry, "signal", (str, dict), src), entry, "signal", src)
    if structural:
        if "reference" in entry:
            raise ConfigError("structural feedback has no reference (it regulates the mode to zero)",
                              where(entry, "reference", src))
        reference = None
    else:
        r = entry.get("reference", 0)
        if r in (None, "none"):
            reference = None
        else:
            if isinstance(r, bool) or not isinstance(r, int) or r < 0:
                raise ConfigError("reference is a derivative order 0, 1, 2 or none", where(entry, "reference", src))
            if cm is None:
                raise ArchitectureError("a reference needs a command model on the axis", where(entry, "reference", src))
            if r > cm.order:
                raise ConfigError(f"reference {r}: the command model gives derivatives up to {cm.order}",
                                  where(entry, "reference", src))
            reference = r
    if not any(k in entry for k in ("proportional", "integral", "derivative")):
        raise ConfigError("a feedback entry needs a proportional, integral or derivative gain", loc)
    ratio_key = "pi_ratio" if structural else "integral_ratio"
    ratio = None
    if ratio_key in entry:
        if "proportional" not in entry:
            raise ConfigError(f"{ratio_key} needs a proportional gain", where(entry, ratio_key, src))
        if "integral" in entry:
            raise ConfigError(f"give either integral or {ratio_key}", where(entry, ratio_key, src))
        ratio = _ratio(entry, ratio_key, crossover, src)
    tau = _num(entry, "derivative_filter", src, 0.01)
    if not tau > 0:
        raise ConfigError("derivative_filter must be > 0 s", where(entry, "derivative_filter", src))
    leak = _num(entry, "integral_leak", src, 0.0)
    if leak < 0:
        raise ConfigError("integral_leak must be >= 0 rad/s", where(entry, "integral_leak", src))
    gains = {k: _gain_field(entry, k, src) for k in ("proportional", "integral", "derivative") if k in entry}
    label = f"{aname}/{'str' if structural else 'fb'}{i}/{signal.name if signal.name is not None else f'signal{i}'}"
    return FeedbackDefinition(signal, integral_ratio=ratio, derivative_filter=tau, reference=reference,
                              notches=_notches(entry.get("notches"), src, f"{label}/n"), integral_leak=leak,
                              structural=structural, where=loc,
                              field_where={k: where(entry, k, src) for k in (*gains, ratio_key) if k in entry},
                              **gains)


def _crossfeed(cf, seq, i, src) -> CrossfeedDefinition:
    loc = where(seq, i, src)
    if not isinstance(cf, dict):
        raise ConfigError("a crossfeed is {to: axis, gain: number | gain name | fit, output}", loc)
    check_keys(cf, ["to", "gain", "output", "range"], src)
    to = require(cf, "to", str, src)
    gspec = cf.get("gain", "fit")
    if gspec == "fit":
        return CrossfeedDefinition(to, None, require(cf, "output", str, src), _range(cf, "range", (0.5, 5.0), src),
                                   where=loc)
    return CrossfeedDefinition(to, _gain_field(cf, "gain", src), where=loc)


def _axis(aname, ax, axes, default_act, src) -> AxisDefinition:
    if not isinstance(ax, dict):
        raise ConfigError("an axis is a mapping", where(axes, aname, src))
    check_keys(ax, AXIS_KEYS, src)
    act_in = require(ax, "actuator", str, src)
    actuator = _actuator(ax.get("actuator_dynamics"), src, f"{aname}/act", default_act)
    if actuator is not None:
        actuator = Actuator(actuator.natural_frequency_hz, actuator.damping, actuator.position_limit,
                            actuator.rate_limit, name=f"{aname}/act")
    response = _signal_ref(require(ax, "response", (str, dict), src), ax, "response", src)
    crossover = _num(ax, "crossover", src) if "crossover" in ax else None
    if crossover is not None and not crossover > 0:
        raise ConfigError(f"crossover must be a frequency > 0 rad/s, got {crossover}", where(ax, "crossover", src))
    cm = _command_model(ax, aname, src)
    delay = 0.0
    if cm is not None:
        dval = ax.get("delay", "auto")
        delay = (actuator.equivalent_delay if actuator is not None else 0.0) if dval == "auto" else _num(ax, "delay", src)
        if not delay >= 0:
            raise ArchitectureError("delay must be >= 0 s", where(ax, "delay", src))
    notches = ax.get("notches") or {}
    if not isinstance(notches, dict):
        raise ConfigError("notches is a mapping {feedforward: [...], feedback: [...]}", where(ax, "notches", src))
    check_keys(notches, ["feedforward", "feedback"], src)
    feedback = []
    for key, structural in (("feedback", False), ("structural", True)):
        seq = ax.get(key) or []
        if not isinstance(seq, list):
            raise ConfigError(f"{key} is a list of entries", where(ax, key, src))
        feedback += [_feedback(e, seq, i, structural, cm, crossover, aname, src) for i, e in enumerate(seq)]
    seq = ax.get("crossfeeds") or []
    if not isinstance(seq, list):
        raise ConfigError("crossfeeds is a list of {to, gain, output}", where(ax, "crossfeeds", src))
    disturbance = _signal_ref(ax["disturbance"], ax, "disturbance", src) if "disturbance" in ax else None
    description = ax.get("description")
    return AxisDefinition(
        aname, require(ax, "stick", str, src), act_in, response, actuator=actuator, crossover=crossover,
        command_model=cm, delay=delay, inverse=_inverse(ax, cm, src),
        feedforward_notches=_notches(notches.get("feedforward"), src, f"{aname}/ffn"),
        feedback_notches=_notches(notches.get("feedback"), src, f"{aname}/fbn"),
        crossfeeds=tuple(_crossfeed(cf, seq, i, src) for i, cf in enumerate(seq)), feedback=tuple(feedback),
        disturbance=disturbance, description=None if description is None else str(description),
        where=where(axes, aname, src), field_where={k: where(ax, k, src) for k in ax})


def _signals(arch, src) -> tuple[SignalDefinition, ...]:
    sig = arch.get("signals") or {}
    if not isinstance(sig, dict):
        raise ConfigError("signals must be a mapping of name: {combine: ...} or {isolate: ...}", where(arch, "signals", src))
    out = []
    for sname, sdef in sig.items():
        loc = where(sig, sname, src)
        if not isinstance(sdef, dict) or len(sdef) != 1 or next(iter(sdef)) not in ("combine", "isolate"):
            raise ConfigError("a signal is {combine: {output: weight}} or {isolate: {left, right, "
                              "cg, arm, symmetric}} (Eqn 6.6)", loc)
        if "combine" in sdef:
            combo = sdef["combine"]
            if not isinstance(combo, dict) or not combo:
                raise ConfigError("combine is a mapping {output: weight}", where(sdef, "combine", src))
            out.append(SignalDefinition(str(sname), {str(k): as_number(combo, k, src) for k in combo}, loc,
                                        {str(k): where(combo, k, src) for k in combo}))
        else:
            iso = sdef["isolate"]
            if not isinstance(iso, dict):
                raise ConfigError("isolate is a mapping {left, right, cg, arm, symmetric}", where(sdef, "isolate", src))
            check_keys(iso, ["left", "right", "cg", "arm", "symmetric"], src)
            right = iso.get("right")
            if right is not None and not isinstance(right, str):
                raise ConfigError("isolate.right is a plant output name", where(iso, "right", src))
            weights = modal_acceleration_weights(require(iso, "left", str, src), right, require(iso, "cg", str, src),
                                                 _num(iso, "arm", src), bool(iso.get("symmetric", False)))
            at = where(iso, None, src)
            out.append(SignalDefinition(str(sname), dict(weights), loc, {k: at for k in weights}))
    return tuple(out)


def _nacelles(arch, src) -> tuple[NacelleDefinition, ...]:
    spec = arch.get("nacelles")
    if not spec:
        return ()
    if not isinstance(spec, list):
        raise ConfigError("nacelles is a list of nacelle loops", where(arch, "nacelles", src))
    out = []
    for i, n in enumerate(spec):
        if not isinstance(n, dict):
            raise ConfigError("a nacelle loop is a mapping {torque, angle, rate, proportional, ...}", where(spec, i, src))
        check_keys(n, ["torque", "angle", "rate", "command", "proportional", "integral_ratio",
                       "derivative", "trim_deg", "limit_deg", "rate_limit_deg_s"], src)
        torque, angle, rate = (require(n, k, str, src) for k in ("torque", "angle", "rate"))
        cmd = n.get("command")
        if cmd is not None and not isinstance(cmd, str):
            raise ConfigError("a nacelle command is the name of the new plant input", where(n, "command", src))
        try:
            ctrl = NacelleController(_num(n, "proportional", src), _num(n, "integral_ratio", src, 0.0),
                                     _num(n, "derivative", src, 0.0), _num(n, "trim_deg", src, 86.0),
                                     _num(n, "limit_deg", src, 9.0), _num(n, "rate_limit_deg_s", src, 7.5),
                                     name=f"nacelle{i}")
        except ArchitectureError as exc:
            raise _located(exc, where(spec, i, src)) from None
        out.append(NacelleDefinition(torque, angle, rate, ctrl, cmd, where(n, None, src)))
    return tuple(out)


def _turbulence(arch, axis_names, src) -> TurbulenceDefinition | None:
    spec = arch.get("turbulence")
    if spec is None:
        return None
    if not isinstance(spec, dict):
        raise ConfigError("turbulence is {provenance, strain, filters}", where(arch, "turbulence", src))
    check_keys(spec, ["provenance", "strain", "filters"], src)
    prov = require(spec, "provenance", str, src)
    strains = spec.get("strain")
    at = {}
    if strains is not None:
        if not isinstance(strains, list) or not all(isinstance(s, str) for s in strains):
            raise ConfigError("turbulence.strain is a list of plant output names", where(spec, "strain", src))
        at.update({f"strain.{j}": where(strains, j, src) for j in range(len(strains))})
    filters = spec.get("filters") or {}
    if not isinstance(filters, dict):
        raise ConfigError("turbulence.filters is a mapping {axis: {gain, break_frequency}}", where(spec, "filters", src))
    built = {}
    for aname, f in filters.items():
        loc = where(filters, aname, src)
        if aname not in axis_names:
            raise ArchitectureError(f"turbulence filter for unknown axis {aname!r}", loc)
        if not isinstance(f, dict):
            raise ConfigError("a turbulence filter is {gain, break_frequency}", loc)
        check_keys(f, ["gain", "break_frequency"], src)
        try:
            built[str(aname)] = TurbulenceFilter(_num(f, "gain", src), _num(f, "break_frequency", src), prov,
                                                 name=f"{aname}/ceti")
        except ArchitectureError as exc:
            raise _located(exc, loc) from None
        at[f"filters.{aname}"] = loc
    return TurbulenceDefinition(prov, None if strains is None else tuple(strains), built,
                                where(arch, "turbulence", src), at)


def read_architecture(section: Any, context: str = "<design>") -> ArchitectureDefinition:
    """The ``architecture:`` section as an :class:`ArchitectureDefinition`.

    Parameters
    ----------
    section : mapping
        The section, as :func:`workbench.config.load_yaml` read it.
    context : str
        The file, for messages.

    Returns
    -------
    ArchitectureDefinition

    Raises
    ------
    ConfigError, ArchitectureError
        One located line: an unknown or malformed field, a crossfeed to an unknown axis, a plant
        input driven by two axes, a reference beyond the command model.
    """
    src = context
    if not isinstance(section, dict):
        raise ConfigError("the architecture section must be a mapping", where(section, None, src))
    check_keys(section, ARCHITECTURE_KEYS, src)
    loops = section.get("algebraic_loops", "error")
    if loops not in ALGEBRAIC_LOOP_OPTIONS:
        raise ConfigError("algebraic_loops must be 'error' or 'solve'", where(section, "algebraic_loops", src))
    delay_order = int(_num(section, "delay_order", src, 2.0))
    if not 0 <= delay_order <= 8:
        raise ConfigError("delay_order must be 0..8", where(section, "delay_order", src))
    default_act = _actuator(section.get("actuators", {}), src, "actuator", Actuator())
    axes = require(section, "axes", dict, src)
    if not axes:
        raise ConfigError("architecture.axes is empty", where(section, "axes", src))
    built: list[AxisDefinition] = []
    for aname, ax in axes.items():
        axis = _axis(str(aname), ax, axes, default_act, src)
        if any(a.actuator_input == axis.actuator_input for a in built):
            raise ArchitectureError(f"plant input {axis.actuator_input!r} is driven by two axes", axis.at("actuator"))
        built.append(axis)
    names = [a.name for a in built]
    for axis in built:
        for cf in axis.crossfeeds:
            if cf.to not in names or cf.to == axis.name:
                raise ArchitectureError(f"crossfeed to unknown axis {cf.to!r} (axes: {', '.join(names)})", cf.where)
            if axis.inverse is None:
                raise ArchitectureError("a crossfeed acts on the axis' feedforward: give the axis an inverse", cf.where)
    return ArchitectureDefinition(tuple(built), _signals(section, src), _nacelles(section, src),
                                  _turbulence(section, names, src), delay_order, loops,
                                  where(section, None, src))




def architecture_from_sections(plant, architecture: Any, gains: Any, name: str = "design",
                               source: str = "<design>"):
    """An :class:`~workbench.control.architecture.Architecture` from ``architecture:`` and
    ``gains:`` sections (YAML as read, or plain dicts) around a plant given in Python.

    Parameters
    ----------
    plant : LinearModel
    architecture, gains : mapping
        The two sections (see the module docstring).
    name : str
        Design name.
    source : str
        Where the sections come from, for messages.

    Returns
    -------
    Architecture

    Raises
    ------
    ConfigError, ArchitectureError
        Located.
    """
    return Architecture(plant, read_architecture(architecture, source), gain_table(read_gains(gains, source)),
                        name=name, source=source)


__all__ = ["read_architecture", "read_gains", "architecture_from_sections"]
