"""The designed controller, out: its elements as JSON and its control law as state-space models.

Why this module exists: ``design run`` optimises gains, but the law a flight-control engineer
must implement also holds what the architecture *realised* from the plant (the fitted inverse
plant ``K/(T s + 1)``, the fitted crossfeed gains, the Pade delays) and what the gains were tied
to (integral = ratio x proportional). :meth:`Architecture.controller_elements` lists every
element per axis (``result.json``'s ``controller`` section); :meth:`Architecture.control_law`
gives the law as one :class:`~workbench.lti.LinearModel`; :func:`export_controller` writes both
(``design export-controller``). This module holds the logic, as functions of the blocks and of the
architecture's public outputs, so that the architecture keeps only small methods.

The control law
---------------
Inputs ``<axis>/stick`` (in, axes with a command model) and ``y:<plant output>`` (each measured
plant output a feedback entry uses, in the plant's units); outputs ``<axis>/ucmd``, the command
into the axis' actuator (the plant input's units). It is the controller ``Cf`` of the architecture
with every gain use closed at its value and the loop-break entries open: feedforward (command
model, inverse plant, feedforward notches), crossfeeds, the delayed reference model, every
feedback entry (notches, P / I / D paths) and the notches on the summed rigid-body feedback.
Not part of it (they are plant side): the actuators (the law ends at their command), the CETI
turbulence filters and the disturbance / injection test inputs of the analysis, and the nacelle
loops, which the architecture closes around the plant before the axes; :func:`nacelle_law` gives
each nacelle controller as its own model (``nacelle<i>`` files).

Closing the law around the plant (the architecture's ``plant``, nacelle loops closed) and the
actuators, ``ucmd -> actuator -> plant input`` and ``plant output -> y:<output>``, gives the
design's closed loop (:meth:`Architecture.closed_loop`) exactly.

Crossfeeds couple the axes: axis A's feedforward, times the crossfeed gain, is added to axis B's
actuator command. The full law (``control_law`` file) is the one to implement; the per-axis
files (:func:`restrict`) are the same law restricted to one output, so B's file also takes A's
stick and realises A's command model and inverse (a copy of the states of A's file) — each
file's metadata lists the crossfeeds entering it.

Discretisation
--------------
Tustin (bilinear) with prewarping, block by block (:func:`discretise_blocks`): one prewarp
frequency cannot serve several notches, so every notch is discretised prewarped at its own
frequency (its depth lands at the right frequency, exactly) and every other dynamic block of an
axis (command and reference models, Pade delay, integrators, derivative filters) at the axis'
design crossover (plain Tustin when the file gives none). The discrete blocks are then wired as
the continuous ones, which is the bilinear substitution applied per block. A ``LinearModel`` has
no sample-time field: a discrete model says so in its metadata (``time_domain: discrete``,
``dt_s``, the prewarp frequency of every block) and means ``x[k+1] = A x[k] + B u[k]``,
``y[k] = C x[k] + D u[k]``.

Units: frequencies rad/s, times s, gains in actuator units per signal unit (each element names
its own).
"""
from __future__ import annotations

import json
import math
from dataclasses import replace
from pathlib import Path
from typing import TYPE_CHECKING, Iterable, Mapping, Sequence

import numpy as np

from workbench.config import atomic_write, check_writable
from workbench.control.architecture_definition import (CrossfeedDefinition, FeedbackDefinition,
                                                       InverseDefinition, NacelleDefinition)
from workbench.control.blocks import Actuator, CommandModel, InversePlant, Notch, PadeDelay
from workbench.control.signal_names import SignalKind
from workbench.errors import ConfigError
from workbench.lti.linear_model import LinearModel
from workbench.lti.model_files import write_model

if TYPE_CHECKING:  # the architecture imports this module; the type only annotates
    from workbench.control.architecture import Architecture

#: How the law's signals combine, recorded in the elements and in every exported model.
LAW_CONVENTION = ("<axis>/ucmd = feedforward (inverse plant of the command model, through the "
                  "feedforward notches) + crossfeeds from other axes' feedforward + structural "
                  "feedback + rigid-body feedback through the feedback notches; each feedback "
                  "gain multiplies the error (reference - signal), the signal through its "
                  "entry's notches; references are the delayed command model's derivatives; "
                  "structural entries regulate to zero")
#: What the law leaves to the plant side.
NOT_IN_LAW = ("actuators (the law's outputs are their commands), CETI turbulence filters, the "
              "analysis' disturbance and injection inputs; nacelle loops are closed around the "
              "plant before the axes and exported as their own models (nacelle<i>)")
#: Formats ``export_controller`` writes (the suffix picks the writer of ``lti.model_files``).
EXPORT_FORMATS = ("npz", "mat")


# ====================================================================== elements (JSON-ready)
def unit_ratio(numerator: str | None, denominator: str | None) -> str | None:
    """A gain unit ``numerator per denominator``, or None when either is unknown."""
    if not numerator or not denominator:
        return None
    return f"{numerator} per {denominator}"


def signal_units(weights: Mapping[str, float], units: Mapping[str, str]) -> str | None:
    """Units of a signal given over plant outputs: their common unit, or None when they differ
    (a modal acceleration mixes ft/s^2 and rad/s^2) or are not known."""
    found = {units.get(o) for o in weights}
    return found.pop() if len(found) == 1 else None


def notch_elements(notch: Notch) -> dict:
    """A notch (Eqn 6.4) as JSON-ready numbers.

    Parameters
    ----------
    notch : Notch

    Returns
    -------
    dict
        ``frequency_rad_s``, ``damping_num``, ``damping_den`` and ``depth`` (``|N|`` at the
        notch frequency, dimensionless).
    """
    return {"frequency_rad_s": float(notch.frequency), "damping_num": float(notch.damping_num),
            "damping_den": float(notch.damping_den), "depth": float(notch.damping_num / notch.damping_den)}


def command_model_elements(cm: CommandModel | None, response_units: str | None) -> dict | None:
    """A command model (Eqns 6.1-6.3) as JSON-ready numbers.

    Parameters
    ----------
    cm : CommandModel or None
        ``None``: a regulator axis (no stick path).
    response_units : str or None
        Units of the axis response (the gain is response units per inch of stick).

    Returns
    -------
    dict or None
        ``order``, ``gain`` (``gain_units``), and ``natural_frequency_rad_s`` / ``damping``
        (order 2) or ``time_constant_s`` (order 1).
    """
    if cm is None:
        return None
    out = {"order": cm.order, "gain": float(cm.gain), "gain_units": unit_ratio(response_units, "in")}
    if cm.order == 2:
        out.update(natural_frequency_rad_s=float(cm.natural_frequency), damping=float(cm.damping),
                   transfer="gain wn^2 / (s^2 + 2 damping wn s + wn^2)")
    else:
        out.update(time_constant_s=float(cm.time_constant), transfer="gain / (time_constant s + 1)")
    return out


def delay_elements(delay: PadeDelay | None) -> dict | None:
    """The equivalent delay of the command path (Sec. 6.1.1): ``time_s`` and ``pade_order``."""
    if delay is None:
        return None
    return {"time_s": float(delay.time), "pade_order": int(delay.order),
            "acts_on": "the stick into the reference model, whose derivatives are the feedback references"}


def inverse_elements(inverse: InversePlant | None, definition: InverseDefinition | None,
                     response_units: str | None, actuator_units: str | None) -> dict | None:
    """The inverse plant (Sec. 6.1.4), fitted or given.

    Parameters
    ----------
    inverse : InversePlant or None
        The realised block (for a fit: the fit's ``K`` and ``T``).
    definition : InverseDefinition or None
        What the file asked for (fit output and range).
    response_units, actuator_units : str or None
        Units of the fitted output and of the actuator (K is the former per the latter).

    Returns
    -------
    dict or None
        ``gain`` (K), ``time_constant_s`` (T), ``order`` (the command derivative taken as q),
        ``fitted``, and for a fit ``fit_output``, ``fit_range_rad_s``, ``fit_cost``.
    """
    if inverse is None:
        return None
    out = {"gain": float(inverse.gain), "gain_units": unit_ratio(response_units, actuator_units),
           "time_constant_s": float(inverse.time_constant), "order": int(inverse.order),
           "law": f"ff = (q + T q_dot) / K with q the command model's d{inverse.order}",
           "fitted": bool(definition is not None and definition.fit_output is not None)}
    if out["fitted"]:
        out.update(fit_output=definition.fit_output, fit_range_rad_s=[float(v) for v in definition.fit_range],
                   fit_cost=None if inverse.fit_cost is None else float(inverse.fit_cost))
    return out


def path_elements(kind: str, gain: str | None, value: float, parameter: float, units: str | None) -> dict:
    """One P, I or D path of a feedback entry.

    Parameters
    ----------
    kind : {"P", "I", "D"}
    gain : str or None
        The gain-table name it follows (None: a fixed number of the file).
    value : float
        The realised gain (actuator units per signal unit; per signal unit-second for I, times s
        for D).
    parameter : float
        The integrator's leak (rad/s) or the derivative's filter time constant (s).
    units : str or None
        Units of the proportional gain.
    """
    out = {"gain": gain, "value": float(value), "units": units}
    if kind == "I":
        out.update(leak_rad_s=float(parameter), transfer="value / (s + leak)")
    elif kind == "D":
        out.update(filter_s=float(parameter), transfer="value s / (filter s + 1)")
    return out


def feedback_elements(label: str, definition: FeedbackDefinition, weights: Mapping[str, float],
                      reference: int | None, notches: Sequence[Notch], paths: Mapping[str, tuple],
                      units: str | None) -> dict:
    """A feedback entry: signal, reference, notches, P / I / D paths and the PI ratio.

    Parameters
    ----------
    label : str
        The entry's name (``<axis>/fb<i>/<signal>`` or ``<axis>/str<i>/<signal>``).
    definition : FeedbackDefinition
    weights : mapping
        The signal over plant outputs.
    reference : int or None
        Derivative order of the delayed command the signal is compared with.
    notches : sequence of Notch
    paths : mapping
        ``{"P" | "I" | "D": (gain name, value, filter parameter)}``.
    units : str or None
        Units of the proportional gain (actuator per signal).
    """
    out = {"label": label, "signal": definition.signal.label, "weights": {k: float(v) for k, v in weights.items()},
           "structural": bool(definition.structural), "reference_derivative": reference,
           "notches": [notch_elements(n) for n in notches]}
    for kind, key in (("P", "proportional"), ("I", "integral"), ("D", "derivative")):
        if kind in paths:
            gain, value, parameter = paths[kind]
            # I is value/(s + leak) and D value s/(filter s + 1): their gains carry 1/s and s
            path_units = units if kind == "P" or units is None else f"({units})/s" if kind == "I" else f"({units}) s"
            out[key] = path_elements(kind, gain, value, parameter, path_units)
    if "P" in paths and "I" in paths:
        p, i = paths["P"][1], paths["I"][1]
        ratio = definition.integral_ratio if definition.integral_ratio is not None else (i / p if p else None)
        # the file's ratio (pi_ratio / integral_ratio) is what the optimiser holds: the
        # integral gain moves with the proportional one
        out["ratio_rad_s"] = None if ratio is None else float(ratio)
        out["ratio_key"] = "pi_ratio" if definition.structural else "integral_ratio"
    return out


def crossfeed_elements(source: str, target: str, definition: CrossfeedDefinition, gain: str | None,
                       value: float, units: str | None) -> dict:
    """A mixer crossfeed (Eqn 6.5) and the path it acts on.

    Parameters
    ----------
    source, target : str
        The axis whose feedforward it takes and the axis whose actuator command it adds to.
    definition : CrossfeedDefinition
    gain : str or None
        The gain-table name (None: fitted or a fixed number).
    value : float
        The realised gain (target actuator units per source actuator unit).
    units : str or None
    """
    origin = "fit" if definition.gain is None else "gain" if gain is not None else "fixed"
    out = {"from": source, "to": target, "value": float(value), "units": units, "source": origin,
           "gain": gain,
           "acts_on": (f"{source}'s feedforward (inverse-plant output after {source}'s feedforward "
                       f"notches) times the gain, added to {target}/ucmd")}
    if origin == "fit":
        out.update(fit_output=definition.output, fit_range_rad_s=[float(v) for v in definition.fit_range])
    return out


def actuator_elements(actuator: Actuator | None) -> dict:
    """The axis' actuator (plant side: the law's output is its command)."""
    if actuator is None:
        return {"ideal": True, "in_law": False}
    return {"ideal": False, "in_law": False, "natural_frequency_hz": float(actuator.natural_frequency_hz),
            "damping": float(actuator.damping), "position_limit": actuator.position_limit,
            "rate_limit": actuator.rate_limit}


def nacelle_elements(definition: NacelleDefinition, index: int) -> dict:
    """A nacelle loop (Sec. 6.1.2): signals, gains and limits of its PID controller."""
    c = definition.controller
    return {"index": index, "command": definition.command or f"{definition.torque}/angle_cmd",
            "torque": definition.torque, "angle": definition.angle, "rate": definition.rate,
            "proportional": float(c.proportional), "integral_ratio_rad_s": float(c.integral_ratio),
            "derivative": float(c.derivative), "trim_deg": float(c.trim_deg), "limit_deg": float(c.limit_deg),
            "rate_limit_deg_s": float(c.rate_limit_deg_s),
            "law": "torque = P (1 + R/s)(angle_cmd - angle) - D rate",
            "in_law": False, "closed_around": "the plant, before the axes (part of the plant the axes see)"}


# ====================================================================== the law as a model
def prune_states(model: LinearModel) -> LinearModel:
    """Drop the states no input reaches or no output sees, by the sparsity pattern.

    Structural, not numerical: a state is kept when a chain of non-zero entries of ``B`` and
    ``A`` leads to it from an input and one of ``A`` and ``C`` leads from it to an output. The
    kept rows and columns are copied unchanged, so the transfer function is exactly the same.
    """
    A = model.A != 0
    reach = (model.B != 0).any(axis=1)
    see = (model.C != 0).any(axis=0)
    while True:
        more = reach | A[:, reach].any(axis=1)
        seen = see | A[see, :].any(axis=0)
        if (more == reach).all() and (seen == see).all():
            break
        reach, see = more, seen
    keep = np.nonzero(reach & see)[0]
    return model.replace(A=model.A[np.ix_(keep, keep)], B=model.B[keep], C=model.C[:, keep],
                         states=[model.states[i] for i in keep])


def close_gains(controller: LinearModel, gains: Mapping[str, float], inputs: Sequence[str],
                outputs: Sequence[str], name: str, units: Mapping[str, str] | None = None,
                metadata: Mapping | None = None) -> LinearModel:
    """Close the gain ports of the architecture's controller: ``v:<use> = gain * z:<use>``.

    Parameters
    ----------
    controller : LinearModel
        ``Cf`` (continuous or discrete), open at ``z:<use>`` -> ``v:<use>``.
    gains : mapping
        ``{use label: value}``; a zero leaves the port open (a loop-break entry set to zero cuts
        the actuators off the law).
    inputs, outputs : sequence of str
        The law's signals.
    name : str
    units, metadata : mapping, optional

    Returns
    -------
    LinearModel
        The law, without the states its inputs do not reach or its outputs do not see.
    """
    connections = [(SignalKind.GAIN_INPUT.of(label), SignalKind.GAIN_OUTPUT.of(label), float(g))
                   for label, g in gains.items() if g != 0.0]
    law = controller.connect(connections, inputs=inputs, outputs=outputs, name=name)
    return prune_states(law).replace(units=dict(units or {}), metadata=dict(metadata or {}))


def restrict(law: LinearModel, outputs: Sequence[str], name: str | None = None) -> LinearModel:
    """The law restricted to some outputs, with only the inputs and states that reach them.

    Parameters
    ----------
    law : LinearModel
    outputs : sequence of str
    name : str, optional

    Returns
    -------
    LinearModel
        Exactly the rows ``outputs`` of the law's transfer matrix; an input stays when it drives
        a kept state or has a feedthrough to ``outputs``.
    """
    part = prune_states(law.select(outputs=list(outputs)))
    used = [u for j, u in enumerate(part.inputs) if (part.B[:, j] != 0).any() or (part.D[:, j] != 0).any()]
    part = part.select(inputs=used)
    units = {k: v for k, v in law.units.items() if k in set(part.inputs) | set(part.outputs)}
    return part.replace(name=name or part.name, units=units)


def tustin(model: LinearModel, dt: float, prewarp_frequency: float | None = None) -> LinearModel:
    """One block, Tustin (bilinear), matched exactly at ``prewarp_frequency``.

    Parameters
    ----------
    model : LinearModel
        Continuous block (a static one is returned unchanged).
    dt : float
        Sample time, s.
    prewarp_frequency : float, optional
        rad/s, below the Nyquist frequency ``pi/dt``; None: plain Tustin.

    Returns
    -------
    LinearModel
        The discrete block, same names (``x[k+1] = A x[k] + B u[k]``).
    """
    if model.n_states == 0:
        return model
    import control

    sysd = control.sample_system(control.ss(model.A, model.B, model.C, model.D), dt, method="tustin",
                                 prewarp_frequency=prewarp_frequency)
    return model.replace(A=sysd.A, B=sysd.B, C=sysd.C, D=sysd.D)


def discretise_blocks(blocks: Iterable[LinearModel], sample_rate: float,
                      prewarp: Mapping[str, float | None]) -> list[LinearModel]:
    """Every block Tustin-discretised with its own prewarp frequency.

    Parameters
    ----------
    blocks : iterable of LinearModel
        The architecture's blocks (``Architecture.blocks``).
    sample_rate : float
        Hz.
    prewarp : mapping
        ``{block name: rad/s or None}`` for the dynamic blocks (missing: plain Tustin).

    Raises
    ------
    ConfigError
        The sample rate is not a positive number, or a prewarp frequency (a notch, a crossover)
        is at or above the Nyquist frequency.
    """
    dt = sample_time(sample_rate)
    nyquist = math.pi / dt
    out = []
    for block in blocks:
        w = prewarp.get(block.name)
        if block.n_states and w is not None and not w < nyquist:
            raise ConfigError(f"sample rate {sample_rate:g} Hz is too low for block {block.name!r} "
                              f"(prewarp {w:.4g} rad/s, Nyquist {nyquist:.4g} rad/s): sample above "
                              f"{w / math.pi:.3g} Hz", "sample_rate")
        out.append(tustin(block, dt, w))
    return out


def sample_time(sample_rate: float) -> float:
    """``1/sample_rate`` (s) of a sample rate in Hz, or a ConfigError if it is not positive."""
    if isinstance(sample_rate, bool) or not isinstance(sample_rate, (int, float)) \
            or not math.isfinite(sample_rate) or sample_rate <= 0:
        raise ConfigError(f"sample rate must be a positive number of Hz, got {sample_rate!r}", "sample_rate")
    return 1.0 / float(sample_rate)


def discrete_metadata(sample_rate: float, prewarp: Mapping[str, float | None]) -> dict:
    """What a discrete model records of its discretisation (LinearModel has no sample time)."""
    return {"time_domain": "discrete", "dt_s": sample_time(sample_rate), "sample_rate_hz": float(sample_rate),
            "discretisation": "tustin (bilinear), block by block, each prewarped at prewarp_rad_s",
            "prewarp_rad_s": {k: (None if v is None else float(v)) for k, v in prewarp.items()}}


def nacelle_law(definition: NacelleDefinition, index: int, sample_rate: float | None = None) -> LinearModel:
    """One nacelle controller (Sec. 6.1.2) as a model over the plant's signal names.

    Parameters
    ----------
    definition : NacelleDefinition
        From ``Architecture.definition.nacelles``.
    index : int
    sample_rate : float, optional
        Hz: Tustin without prewarp (its only dynamics are the integrator).

    Returns
    -------
    LinearModel
        Inputs ``<command>`` (angle command, rad; the plant input the axes drive),
        ``y:<angle>`` (rad), ``y:<rate>`` (rad/s); output ``<torque>`` (the bare plant's torque
        input).
    """
    n = f"nacelle{index}"
    cmd = definition.command or f"{definition.torque}/angle_cmd"
    block = replace(definition.controller, name=n).model()
    sensor = SignalKind.PLANT_OUTPUT.of
    model = block.rename(inputs={f"{n}/angle_cmd": cmd, f"{n}/angle": sensor(definition.angle),
                                 f"{n}/rate": sensor(definition.rate)}, outputs={f"{n}/torque": definition.torque},
                         name=n)
    meta = {**model.metadata, **nacelle_elements(definition, index), "time_domain": "continuous"}
    if sample_rate is not None:
        model = tustin(model, sample_time(sample_rate))
        meta.update(discrete_metadata(sample_rate, {n: None}))
    return model.replace(metadata=meta)


def crossfeeds_into(elements: Mapping, axis: str) -> list[dict]:
    """The crossfeeds of ``controller_elements`` that add to ``axis``' actuator command."""
    return [cf for ax in elements["axes"].values() for cf in ax["crossfeeds"] if cf["to"] == axis]


# ====================================================================== files
def export_controller(architecture: "Architecture", gains, out_dir, sample_rate: float | None = None,
                      fmt: str = "npz") -> list[Path]:
    """Write the designed controller: elements as JSON, the law per axis and in full.

    Files (in ``out_dir``, created): ``controller.json`` (:meth:`Architecture.controller_elements`),
    ``control_law.<fmt>`` (the full MIMO law, the one to implement), ``control_law_<axis>.<fmt>``
    (one axis' actuator command, with the crossfeed inputs from other axes' sticks),
    ``nacelle<i>.<fmt>`` (each nacelle controller) and, with ``sample_rate``, each law again as
    ``*_discrete.<fmt>`` (Tustin, prewarped; the sample time is in the metadata). Every model is
    built before any file is written, and each file is written atomically.

    Parameters
    ----------
    architecture : Architecture
    gains : array_like
        Free gains, in the order of ``architecture.gain_names``.
    out_dir : path-like
    sample_rate : float, optional
        Hz; also write the discrete laws.
    fmt : {"npz", "mat"}
        ``npz``: :meth:`LinearModel.save`; ``mat``: MATLAB ``A, B, C, D`` and name cell arrays
        (:func:`workbench.lti.model_files.write_mat`).

    Returns
    -------
    list of Path
        The files written, in the order above.

    Raises
    ------
    ConfigError
        Unknown format, a sample rate too low for a notch.
    OutputError
        ``out_dir`` or a file in it cannot be written (checked before the law is built).
    """
    if fmt not in EXPORT_FORMATS:
        raise ConfigError(f"unknown controller format {fmt!r} (formats: {', '.join(EXPORT_FORMATS)})", "format")
    out = check_writable(out_dir, folder=True)
    elements = architecture.controller_elements(gains)
    rates = [None] if sample_rate is None else [None, sample_rate]
    models: list[tuple[str, LinearModel]] = []
    for rate in rates:
        suffix = "" if rate is None else "_discrete"
        law = architecture.control_law(gains, sample_rate=rate)
        models.append((f"control_law{suffix}", law))
        for axis in architecture.axes():
            part = restrict(law, [f"{axis}/ucmd"], name=f"{law.name} {axis}")
            meta = {**law.metadata, "axis": axis, "crossfeeds_in": crossfeeds_into(elements, axis),
                    "coupling": ("restricted to this axis' actuator command; crossfeeds from other axes' "
                                 "feedforward enter through their sticks, whose command model and inverse "
                                 "this model realises again (the full law realises them once)")}
            models.append((f"control_law_{axis}{suffix}", part.replace(metadata=meta)))
        for i, nac in enumerate(architecture.definition.nacelles):
            models.append((f"nacelle{i}{suffix}", nacelle_law(nac, i, rate)))
    for stem, _ in models:
        check_writable(out / f"{stem}.{fmt}")
    paths = [atomic_write(out / "controller.json", json.dumps(elements, indent=2) + "\n")]
    paths += [write_model(model, out / f"{stem}.{fmt}") for stem, model in models]
    return paths


__all__ = ["LAW_CONVENTION", "NOT_IN_LAW", "EXPORT_FORMATS", "unit_ratio", "signal_units", "notch_elements",
           "command_model_elements", "delay_elements", "inverse_elements", "path_elements", "feedback_elements",
           "crossfeed_elements", "actuator_elements", "nacelle_elements", "prune_states", "close_gains", "restrict",
           "tustin", "discretise_blocks", "sample_time", "discrete_metadata", "nacelle_law", "crossfeeds_into",
           "export_controller"]
