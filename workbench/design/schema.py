"""The design-file reference as data: every field the loaders accept, with its type, units,
default, meaning and an example; ``docs/design_file.md`` is rendered from it.

A field's ``path`` names where it stands in the file: ``.`` separates mapping keys, ``[]`` marks
the entries of a list and ``<...>`` a name the user chooses (``architecture.axes.<axis>.
feedback[].proportional`` is the ``proportional`` field of any entry of the ``feedback`` list of
any axis). Paths under ``<spec_set>`` are fields of a spec-set file (``specs/*.yaml``), which a
design names in ``specs.set``.

The loaders (:mod:`workbench.design.design_file`, :mod:`~workbench.design.plant_source`,
:mod:`~workbench.design.architecture_file`, :mod:`~workbench.design.spec_sets`) stay the only
readers of YAML; ``tests/design/test_schema_doc.py`` checks that :data:`FIELDS` covers exactly
the keys they accept, that the documented defaults are theirs (and the optimiser's) and that
``docs/design_file.md`` is current. After changing a field::

    python -m workbench.design.schema --write      # regenerate docs/design_file.md
    python -m workbench.design.schema --check      # exit 1 when it is out of date

The spec library (the parameters a ``specs.override`` or a spec entry's ``parameters`` may set)
is described by the specs themselves: :mod:`workbench.specs.library` gathers it for ``design
specs [NAME]``, and the reference lists each spec's parameter names.
"""
from __future__ import annotations

import argparse
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from workbench.config import atomic_write
from workbench.control.blocks import ACTUATOR_DAMPING, ACTUATOR_NATURAL_FREQUENCY_HZ, COMMAND_MODEL_DEFAULTS
from workbench.design.spec_sets import repo_root
from workbench.specs.base import SPEC_TYPES, get_spec_class
from workbench.specs.library import format_value as _fmt, spec_library

#: Where the rendered reference lives in the repository.
DOC_PATH = Path("docs") / "design_file.md"
#: The command that regenerates it.
REGENERATE = "python -m workbench.design.schema --write"

REQUIRED = "required"
NONE = "—"
#: How a gain field is written, and its units.
GAIN_REF = "gain name or number"
GAIN_UNITS = "actuator unit / signal unit"

#: The minimax optimiser's defaults (``workbench.optimize.minimax.MinimaxOptions``), written out
#: here because the design stage does not import ``optimize``; a test compares them.
OPTIMIZER_DEFAULTS = {"max_iterations": 100, "ftol": 1e-6, "xtol": 1e-7, "trust_radius": 0.2,
                      "constraint_push": 1e-3, "max_rejections": 3}
#: The DMO's defaults (``workbench.optimize.dmo.dmo_settings``), compared by the same test.
DMO_DEFAULTS = {"step_percent": 10.0, "start_percent": 0.0, "steps": 30}

#: What each ``command_model.type`` is (Sec. 6.1.3); a test compares the keys with the loader's.
COMMAND_MODEL_KINDS = {
    "acah": "attitude command (Eqn 6.1), K w^2/(s^2 + 2 zeta w s + w^2), rad per in",
    "heave": "vertical-rate command (Eqn 6.2), K/(tau s + 1), ft/s per in",
    "yaw": "yaw-rate command (Eqn 6.2), K/(tau s + 1), rad/s per in",
    "trc": "translational-rate command (Eqn 6.3), K/(tau s + 1), ft/s per in",
    "rate": "first-order rate command K/(tau s + 1) with no defaults: gain and time_constant given",
}


@dataclass(frozen=True)
class Field:
    """One field of a design file (or of a spec-set file).

    Parameters
    ----------
    path : str
        Where it stands: ``architecture.axes.<axis>.feedback[].proportional`` (``.`` between
        keys, ``[]`` a list entry, ``<...>`` a name the user chooses).
    type : str
        What the value is (``number``, ``str``, ``list of str``, ``mapping``, a choice ...).
    units : str
        Units of the value (empty when it has none).
    default : str
        The value when the field is left out; ``"required"``, or ``"—"`` for none.
    meaning : str
        What it does, with the dissertation equation or section where there is one.
    example : str
        The field as a design file writes it.
    """

    path: str
    type: str
    units: str
    default: str
    meaning: str
    example: str

    @property
    def key(self) -> str:
        """The last component of the path, without ``[]`` (``proportional``)."""
        return self.path.rsplit(".", 1)[-1].removesuffix("[]")

    @property
    def parent(self) -> str:
        """The path of the mapping the field is a key of (``""`` at the top level)."""
        return self.path.rsplit(".", 1)[0] if "." in self.path else ""

    @property
    def is_placeholder(self) -> bool:
        """True when the key is a name the user chooses (``<axis>``), not a fixed word."""
        return self.key.startswith("<")





def _command_model_default(key: str) -> str:
    """Default of a command-model field by type, from ``COMMAND_MODEL_DEFAULTS``."""
    parts = []
    for kind, values in COMMAND_MODEL_DEFAULTS.items():
        if key in values:
            parts.append(f"{kind.replace('_', ' ')} {_fmt(values[key])}")
    return "by type: " + ", ".join(parts) + ("; rate: required" if key in ("gain", "time_constant") else "")


def _notch_fields(prefix: str, where: str) -> tuple[Field, ...]:
    return (
        Field(f"{prefix}[]", "mapping", "", NONE, f"A notch filter {where} (Eqn 6.4): "
              "(s^2 + 2 zn w s + w^2)/(s^2 + 2 zd w s + w^2).",
              "{frequency: 16.6, damping_num: 0.11, damping_den: 0.6}"),
        Field(f"{prefix}[].frequency", "number > 0", "rad/s", REQUIRED,
              "Notch frequency w, matched to the structural mode.", "frequency: 16.6"),
        Field(f"{prefix}[].damping_num", "number >= 0", "", REQUIRED,
              "Numerator damping zn: the depth at w is damping_num/damping_den.", "damping_num: 0.11"),
        Field(f"{prefix}[].damping_den", "number > 0", "", REQUIRED,
              "Denominator damping zd: the width of the notch.", "damping_den: 0.6"),
    )


def _actuator_fields(prefix: str, inherited: bool) -> tuple[Field, ...]:
    def default(value: str) -> str:
        return "architecture.actuators'" if inherited else value

    zero = "0: architecture.actuators' limit" if inherited else "0: none"

    return (
        Field(f"{prefix}.natural_frequency_hz", "number > 0", "Hz",
              default(_fmt(float(ACTUATOR_NATURAL_FREQUENCY_HZ))),
              "Natural frequency of the second-order actuator w^2/(s^2 + 2 zeta w s + w^2) (Sec. 6.1.1).",
              "natural_frequency_hz: 8.0"),
        Field(f"{prefix}.damping", "number > 0", "", default(_fmt(float(ACTUATOR_DAMPING))),
              "Damping ratio zeta of the actuator.", "damping: 0.7"),
        Field(f"{prefix}.position_limit", "number", "in", default("none"),
              f"+- position limit, carried for time simulation (the linear analysis ignores it); {zero}.",
              "position_limit: 10.0"),
        Field(f"{prefix}.rate_limit", "number", "in/s", default("none"),
              "+- rate limit, carried for time simulation (OlpOpG1 takes its own rate_limit parameter); "
              f"{zero}.", "rate_limit: 100.0"),
    )


def _feedback_fields(structural: bool) -> tuple[Field, ...]:
    p = f"architecture.axes.<axis>.{'structural' if structural else 'feedback'}[]"
    what = "structural-feedback entry (regulates a structural mode to zero)" if structural else \
        "rigid-body feedback entry (PID on reference - signal, Sec. 6.1.7.1)"
    out = [
        Field(p, "mapping", "", NONE, f"One {what}.",
              "{signal: a_z_modal_sym, proportional: K_str_heave, pi_ratio: 10.0}" if structural else
              "{signal: phi, reference: 0, proportional: K_phi, integral_ratio: crossover/5}"),
        Field(f"{p}.signal", "str or {output: weight}", "", REQUIRED,
              ("The isolated modal signal (usually one of architecture.signals, Eqn 6.6)." if structural else
               "The signal fed back: a plant output, one of architecture.signals, or an inline combination "
               "{output: weight}."), "signal: a_z_modal_sym" if structural else "signal: phi"),
        Field(f"{p}.proportional", GAIN_REF, GAIN_UNITS, NONE,
              "Proportional gain P (a name of gains: or a fixed number); gains multiply reference - signal. "
              "At least one of proportional, integral, derivative.",
              "proportional: K_str_heave" if structural else "proportional: K_phi"),
        Field(f"{p}.integral", GAIN_REF, "actuator unit / (signal unit x s)", NONE,
              f"Integral gain, instead of {'pi_ratio' if structural else 'integral_ratio'}.",
              "integral: K_str_I" if structural else "integral: K_phi_I"),
    ]
    if structural:
        out += [
            Field(f"{p}.pi_ratio", "number or crossover/N", "rad/s", NONE,
                  "Structural PI ratio R of P (1 + R/s): the integral gain tied to the proportional one "
                  "(Eqn 6.7, typically 3-15); needs proportional.", "pi_ratio: 10.0"),
        ]
    else:
        out += [
            Field(f"{p}.integral_ratio", "number or crossover/N", "rad/s", NONE,
                  "K_I/K_P: the integral gain tied to the proportional one; crossover/5 is the axis' "
                  "crossover over 5 (Sec. 6.1.7.1); needs proportional.", "integral_ratio: crossover/5"),
            Field(f"{p}.reference", "0, 1, 2 or none", "", "0",
                  "Derivative order of the delayed command-model output the signal is compared with (0: "
                  "the command, 1: its rate; at most the command model's order); none regulates to zero.",
                  "reference: 1"),
        ]
    out += [
        Field(f"{p}.derivative", GAIN_REF, "actuator unit x s / signal unit", NONE,
              "Derivative gain D of D s/(tau s + 1).", "derivative: K_d"),
        Field(f"{p}.derivative_filter", "number > 0", "s", "0.01",
              "Time constant tau of the derivative's first-order filter.", "derivative_filter: 0.02"),
        Field(f"{p}.integral_leak", "number >= 0", "rad/s", "0",
              "Leak of the integrator 1/(s + leak); 0 is a pure integrator (a small leak keeps the "
              "integral of an acceleration from leaving an eigenvalue at s = 0).", "integral_leak: 0.1"),
        Field(f"{p}.notches", "list of notches", "", "[]", "Notches in series with this entry's paths.",
              "notches: [{frequency: 9.73, damping_num: 0.08, damping_den: 0.5}]"),
        *_notch_fields(f"{p}.notches", "in series with the entry"),
    ]
    return tuple(out)


def _entry_fields(prefix: str) -> tuple[Field, ...]:
    """The keys of one spec entry (a spec-set file's ``specs[]`` or a design's ``specs.add[]``)."""
    return (
        Field(prefix, "mapping", "", NONE, "One spec entry: a spec of the library on one or more axes.",
              "{spec: DstBwG1, axes: [roll, yaw], per_axis: {roll: {level12: 0.9}}}"),
        Field(f"{prefix}.spec", "str", "", REQUIRED,
              "CONDUIT name of the spec (design specs lists them).", "spec: StbMgG1"),
        Field(f"{prefix}.axis", "str", "", "all",
              "A fixed label, kept whatever the design's axes are (eigenvalue bands, strain labels); not "
              "with axes.", "axis: strain_beam"),
        Field(f"{prefix}.axes", "list of str", "", NONE,
              "Design axes: one instance per axis the design has (the others are dropped); not with axis.",
              "axes: [roll, yaw, pitch, heave]"),
        Field(f"{prefix}.variant", "str", "", NONE,
              "Tells two instances on one axis apart: the spec's key becomes Name.axis.variant.",
              "variant: nostruct"),
        Field(f"{prefix}.type", " or ".join(SPEC_TYPES), "", "the spec's own (design specs)",
              "Optimisation stage: hard (stage 1), soft (2), summed (3, objective), check (reported only).",
              "type: check"),
        Field(f"{prefix}.parameters", "mapping {parameter: value}", "", "{}",
              "Parameters for every axis of the entry (design specs NAME lists them with units and "
              "provenance).", "parameters: {w_range: [0.1, 10.0]}"),
        Field(f"{prefix}.per_axis", "mapping {axis: {parameter: value}}", "", "{}",
              "Parameters for one axis, over parameters; with axes, only axes listed there.",
              "per_axis: {roll: {level12: 0.9}}"),
        Field(f"{prefix}.description", "str", "", NONE, "Free text (documentation only).",
              "description: rigid-body margins with the structural feedback cut"),
    )


_CM = "architecture.axes.<axis>.command_model"
_INV = "architecture.axes.<axis>.inverse"
_CF = "architecture.axes.<axis>.crossfeeds[]"
_NAC = "architecture.nacelles[]"
_ISO = "architecture.signals.<signal>.isolate"

#: Every field of a design file (and of a spec-set file), in the order of the reference.
FIELDS: tuple[Field, ...] = (
    # ------------------------------------------------------------------ top level
    Field("name", "str", "", "the file's stem",
          "Design name: titles results and reports; default output folder reports/<name>/.",
          "name: lctr_hover_latdir"),
    Field("description", "str", "", '""', "Free text about the design.",
          "description: LCTR2 hover lateral/directional ACAH"),
    Field("plant", "mapping", "", REQUIRED, "Where the plant comes from (section plant).",
          "plant: {model: hover_latdir_multibody}"),
    Field("architecture", "mapping", "", REQUIRED,
          "The model-following control architecture of Fig. 6.1 (sections architecture, axes, feedback).",
          "architecture: {axes: {...}}"),
    Field("gains", "mapping", "", REQUIRED, "The gains the architecture names: free, fixed or tied (section gains).",
          "gains: {K_phi: {initial: -13.0, bounds: [-60.0, 0.0]}}"),
    Field("specs", "mapping", "", NONE,
          "The spec set the gains are optimised against (section specs); without it a design can be "
          "analysed (loops, responses) but not optimised.", "specs: {set: specs/acah_hover.yaml}"),
    Field("optimizer", "mapping", "", "{}", "Tuning of the minimax stages (section optimizer).",
          "optimizer: {max_iterations: 60}"),
    Field("dmo", "mapping", "", NONE, "The design-margin optimisation of design dmo (section dmo).",
          "dmo: {specs: [RmsAcG1.strain_beam], step_percent: 10}"),
    # ------------------------------------------------------------------ plant
    Field("plant.model", "str", "", "required (or aircraft)",
          "A published linear model (design model list) or a model file (.yaml/.yml state-space, .npz, "
          ".mat), found by the path rule; not with aircraft.", "model: hover_latdir_multibody"),
    Field("plant.aircraft", "str (path)", "", "required (or model)",
          "Instead of model: an aircraft model file, trimmed and linearized at condition (cached under "
          "reports/.cache/ by the content of every file it read).", "aircraft: models/lctr2.yaml"),
    Field("plant.condition", "mapping", "", "{} (hover)", "Trim condition of an aircraft plant (aircraft only).",
          "condition: {speed_kt: 0}"),
    Field("plant.condition.speed_kt", "number", "kt", "0", "Airspeed.", "speed_kt: 40"),
    Field("plant.condition.climb_deg", "number", "deg", "0", "Flight-path angle.", "climb_deg: 3"),
    Field("plant.condition.turn_rate_deg_s", "number", "deg/s", "0", "Turn rate.", "turn_rate_deg_s: 3"),
    Field("plant.condition.nacelle_deg", "mapping {nacelle: deg}", "deg", "each nacelle's trim_angle_deg",
          "Nacelle hinge angles by nacelle body name.", "nacelle_deg: {nacelle_right: 90, nacelle_left: 90}"),
    Field("plant.condition.nacelle_deg.<nacelle>", "number", "deg", NONE,
          "The hinge angle of one nacelle body of the aircraft file.", "nacelle_right: 90"),
    Field("plant.reduce", "list of str", "", "[]",
          "State-name prefixes or substrings (inflow, a rotor name) whose states are eliminated "
          "quasi-statically after linearization (Sec. 4.2.3; aircraft only).", "reduce: [inflow]"),
    Field("plant.drop_states", "list of str", "", "[]",
          "Ignorable states removed from the plant (no other state depends on them, e.g. the heading).",
          "drop_states: [psi]"),
    # ------------------------------------------------------------------ architecture
    Field("architecture.actuators", "mapping", "", "8 Hz, 0.7, no limits",
          "The actuator of every axis (Sec. 6.1.1); an axis overrides it with actuator_dynamics.",
          "actuators: {natural_frequency_hz: 8.0, damping: 0.7, position_limit: 10, rate_limit: 100}"),
    *_actuator_fields("architecture.actuators", inherited=False),
    Field("architecture.delay_order", "int 0..8", "", "2", "Padé order of the equivalent delays (Sec. 6.1.1).",
          "delay_order: 2"),
    Field("architecture.algebraic_loops", "error or solve", "", "error",
          "An algebraic loop (a feedback path without dynamics around an ideal actuator) is an error, or "
          "is solved exactly in the closed-loop LFT.", "algebraic_loops: solve"),
    Field("architecture.signals", "mapping {name: signal}", "", "{}",
          "Derived feedback signals: combinations of plant outputs that feedback entries name.",
          "signals: {a_z_modal_sym: {combine: {a_z_wingtip: 1.0, w_dot: -1.0}}}"),
    Field("architecture.signals.<signal>", "mapping: combine or isolate", "", NONE,
          "One derived signal: exactly one of combine, isolate.", "a_z_mode: {combine: {a_z_wingtip: 1.0}}"),
    Field("architecture.signals.<signal>.combine", "mapping {output: weight}", "", NONE,
          "The signal as sum of weight x plant output.", "combine: {a_z_wingtip: 1.0, w_dot: -1.0}"),
    Field("architecture.signals.<signal>.combine.<output>", "number", "signal unit / output unit", NONE,
          "Weight of one plant output.", "a_z_wingtip: 1.0"),
    Field(_ISO, "mapping", "", NONE,
          "Isolated modal acceleration (Eqn 6.6): (left -+ right)/2 - arm x cg, or left - arm x cg "
          "without right.", "isolate: {left: a_z_wingtip, cg: p_dot, arm: -38.7}"),
    Field(f"{_ISO}.left", "str", "", REQUIRED,
          "Left wing-tip accelerometer (the combined tip acceleration when right is left out).",
          "left: a_z_wingtip_left"),
    Field(f"{_ISO}.right", "str", "", NONE, "Right wing-tip accelerometer.", "right: a_z_wingtip_right"),
    Field(f"{_ISO}.cg", "str", "", REQUIRED,
          "The rigid-body response the tip sensors also see (roll acceleration for the antisymmetric "
          "mode, CG vertical acceleration for the symmetric one).", "cg: p_dot"),
    Field(f"{_ISO}.arm", "number", "ft (model length unit)", REQUIRED,
          "Weight of cg: its lateral arm (antisymmetric), 1 for the symmetric mode.", "arm: -38.7"),
    Field(f"{_ISO}.symmetric", "bool", "", "false", "Sum (true) or difference (false) of left and right.",
          "symmetric: true"),
    Field("architecture.turbulence", "mapping", "", "none (no turbulence paths)",
          "CETI turbulence at the actuators, one white-noise source (Sec. 6.1.1); RmsAcG1 needs it.",
          "turbulence: {provenance: 'assumed: ...', filters: {roll: {gain: 0.1, break_frequency: 1.0}}}"),
    Field("architecture.turbulence.provenance", "str", "", REQUIRED,
          "Where the filter parameters come from (\"assumed: ...\" when not from a source).",
          "provenance: 'assumed: CETI hover parameters not available'"),
    Field("architecture.turbulence.strain", "list of str", "", "plant outputs named strain*",
          "Plant outputs analysed for the turbulence response.", "strain: [strain_root_beam]"),
    Field("architecture.turbulence.filters", "mapping {axis: filter}", "", "{}",
          "Shaping filter gain wb/(s + wb) of the turbulence entering each axis' actuator.",
          "filters: {roll: {gain: 0.1, break_frequency: 1.0}}"),
    Field("architecture.turbulence.filters.<axis>", "mapping", "", NONE, "The filter of one axis of axes.",
          "roll: {gain: 0.1, break_frequency: 1.0}"),
    Field("architecture.turbulence.filters.<axis>.gain", "number", "in per unit white noise", REQUIRED,
          "Equivalent control input per unit white noise.", "gain: 0.1"),
    Field("architecture.turbulence.filters.<axis>.break_frequency", "number > 0", "rad/s", REQUIRED,
          "Break frequency wb (V/L).", "break_frequency: 1.0"),
    Field("architecture.nacelles", "list of nacelle loops", "", "[]",
          "Nacelle-angle loops closed around the plant before the axes (Sec. 6.1.2, Fig. 6.2).",
          "nacelles: [{torque: tq, angle: nac, rate: nac_dot, proportional: 64, derivative: 14.4}]"),
    Field(_NAC, "mapping", "", NONE,
          "One loop: torque = P (1 + R/s)(command - angle) - D rate.",
          "{torque: tau_nacelle_right, angle: angle_nacelle_right, rate: angle_dot_nacelle_right, "
          "proportional: 1.93e+6, derivative: 4.34e+5}"),
    Field(f"{_NAC}.torque", "str", "", REQUIRED, "Plant input: the nacelle torque.", "torque: tau_nacelle_right"),
    Field(f"{_NAC}.angle", "str", "", REQUIRED, "Plant output: the nacelle angle (rad).", "angle: angle_nacelle_right"),
    Field(f"{_NAC}.rate", "str", "", REQUIRED, "Plant output: the nacelle rate (rad/s).",
          "rate: angle_dot_nacelle_right"),
    Field(f"{_NAC}.command", "str", "", "<torque>/angle_cmd",
          "Name of the new plant input, the angle command; nacelles naming the same one tilt together.",
          "command: nacelle_angle_cmd"),
    Field(f"{_NAC}.proportional", "number", "torque unit / rad", REQUIRED, "Proportional gain P (fixed).",
          "proportional: 1.93e+6"),
    Field(f"{_NAC}.integral_ratio", "number", "rad/s", "0", "R = K_I/P.", "integral_ratio: 0.5"),
    Field(f"{_NAC}.derivative", "number", "torque unit / (rad/s)", "0", "Rate gain D (fixed).",
          "derivative: 4.34e+5"),
    Field(f"{_NAC}.trim_deg", "number", "deg", "86", "Trim angle the limits are about (time simulation).",
          "trim_deg: 86"),
    Field(f"{_NAC}.limit_deg", "number", "deg", "9", "+- angle limit about trim (time simulation).",
          "limit_deg: 9"),
    Field(f"{_NAC}.rate_limit_deg_s", "number", "deg/s", "7.5", "+- rate limit (time simulation).",
          "rate_limit_deg_s: 7.5"),
    Field("architecture.axes", "mapping {axis: axis}", "", REQUIRED,
          "The controlled axes, at least one, in order (section axes).", "axes: {roll: {...}, yaw: {...}}"),
    # ------------------------------------------------------------------ axes
    Field("architecture.axes.<axis>", "mapping", "", NONE,
          "One controlled axis (roll, pitch, yaw, heave or any label, e.g. longitudinal_trc): command "
          "model, feedforward, feedback and structural loops.", "roll: {stick: dlat, actuator: dlat, response: phi}"),
    Field("architecture.axes.<axis>.stick", "str", "", REQUIRED,
          "Name of the axis' pilot input (a new input of the closed loop, in).", "stick: dlat"),
    Field("architecture.axes.<axis>.actuator", "str", "", REQUIRED,
          "The plant input the axis drives (one axis per input).", "actuator: dlat"),
    Field("architecture.axes.<axis>.actuator_dynamics", "mapping or none", "", "architecture.actuators",
          "This axis' actuator: fields over architecture.actuators, or none (ideal).", "actuator_dynamics: none"),
    *_actuator_fields("architecture.axes.<axis>.actuator_dynamics", inherited=True),
    Field("architecture.axes.<axis>.response", "str or {output: weight}", "", REQUIRED,
          "The controlled response: a plant output, one of architecture.signals, or a combination.",
          "response: phi"),
    Field("architecture.axes.<axis>.crossover", "number", "rad/s", NONE,
          "Expected crossover; needed by ratios written crossover/N.", "crossover: 2.0"),
    Field(_CM, "mapping or none", "", "none (a regulator axis: no stick path)",
          "Command model of the axis (Sec. 6.1.3), giving the command and its derivatives.",
          "command_model: {type: acah, axis: lateral}"),
    Field(f"{_CM}.type", " or ".join(COMMAND_MODEL_KINDS), "", REQUIRED,
          "; ".join(f"{k}: {v}" for k, v in COMMAND_MODEL_KINDS.items()) + ".", "type: heave"),
    Field(f"{_CM}.axis", "lateral or longitudinal", "", "lateral",
          "acah only: picks the default damping.", "axis: longitudinal"),
    Field(f"{_CM}.gain", "number", "response unit / in", _command_model_default("gain"),
          "Control sensitivity K (DC gain).", "gain: 0.2"),
    Field(f"{_CM}.natural_frequency", "number > 0", "rad/s", _command_model_default("natural_frequency"),
          "w of the acah model.", "natural_frequency: 1.0"),
    Field(f"{_CM}.damping", "number > 0", "", _command_model_default("damping"), "zeta of the acah model.",
          "damping: 1.0"),
    Field(f"{_CM}.time_constant", "number > 0", "s", _command_model_default("time_constant"),
          "tau of a first-order model.", "time_constant: 0.76"),
    Field("architecture.axes.<axis>.delay", "number >= 0 or auto", "s", "auto",
          "Equivalent delay of the command path (Sec. 6.1.1); auto is the actuator's 2 zeta/wn (0 for an "
          "ideal one). Only with a command model.", "delay: auto"),
    Field(_INV, "mapping or none", "", "none",
          "Inverse plant of the feedforward (Sec. 6.1.4): fitted K/(T s + 1) to the bare airframe, or "
          "given. Needs a command model.", "inverse: {type: fit, output: p, order: 1, range: [1.0, 10.0]}"),
    Field(f"{_INV}.type", "fit or given", "", "given", "Fit to the plant, or take gain and time_constant.",
          "type: fit"),
    Field(f"{_INV}.output", "str", "", "required (fit)", "Plant output the fit uses (per actuator unit).",
          "output: p"),
    Field(f"{_INV}.order", "int", "", "command-model order - 1",
          "Command-model derivatives the inverse uses: 0 .. order - 1.", "order: 1"),
    Field(f"{_INV}.range", "[low, high]", "rad/s", "[1, 10]", "Fit frequencies (fit).", "range: [1.0, 4.0]"),
    Field(f"{_INV}.gain", "number != 0", "response unit / actuator unit", "required (given)",
          "K of a given inverse.", "gain: -2000.0"),
    Field(f"{_INV}.time_constant", "number >= 0", "s", "required (given)", "T of a given inverse.",
          "time_constant: 100.0"),
    Field("architecture.axes.<axis>.notches", "mapping", "", "{}",
          "Notch filters (Eqn 6.4) of the axis: on the feedforward and on the summed rigid-body feedback "
          "(Fig. 6.4).", "notches: {feedback: [{frequency: 16.6, damping_num: 0.05, damping_den: 0.7}]}"),
    Field("architecture.axes.<axis>.notches.feedforward", "list of notches", "", "[]", "On the feedforward path.",
          "feedforward: [{frequency: 9.73, damping_num: 0.08, damping_den: 0.5}]"),
    *_notch_fields("architecture.axes.<axis>.notches.feedforward", "on the feedforward"),
    Field("architecture.axes.<axis>.notches.feedback", "list of notches", "", "[]",
          "On the summed rigid-body PID output.", "feedback: [{frequency: 16.6, damping_num: 0.05, damping_den: 0.7}]"),
    *_notch_fields("architecture.axes.<axis>.notches.feedback", "on the summed feedback"),
    Field("architecture.axes.<axis>.crossfeeds", "list of crossfeeds", "", "[]",
          "Mixer crossfeeds from this axis' feedforward to other axes' actuators (Eqn 6.5); need an inverse.",
          "crossfeeds: [{to: yaw, gain: fit, output: r}]"),
    Field(_CF, "mapping", "", NONE, "One crossfeed.", "{to: yaw, gain: fit, output: r}"),
    Field(f"{_CF}.to", "str", "", REQUIRED, "The axis whose actuator it drives.", "to: yaw"),
    Field(f"{_CF}.gain", f"{GAIN_REF} or fit", "to-actuator unit / from-actuator unit", "fit",
          "fit: from the bare-airframe coupling ratio of output (Eqn 6.5).", "gain: fit"),
    Field(f"{_CF}.output", "str", "", "required (fit)", "The off-axis plant output of the fit.", "output: r"),
    Field(f"{_CF}.range", "[low, high]", "rad/s", "[0.5, 5]", "Fit frequencies (fit).", "range: [0.5, 5.0]"),
    Field("architecture.axes.<axis>.feedback", "list of entries", "", "[]",
          "Rigid-body feedback entries, in order (section feedback).",
          "feedback: [{signal: phi, proportional: K_phi}]"),
    Field("architecture.axes.<axis>.structural", "list of entries", "", "[]",
          "Structural-feedback entries (section feedback).",
          "structural: [{signal: a_z_mode, proportional: K_str, pi_ratio: 10}]"),
    Field("architecture.axes.<axis>.disturbance", "str or {output: weight}", "", "the response",
          "Outputs the output disturbance of DstBwG1/DstPkG1 is added to.", "disturbance: {phi: 1.0}"),
    Field("architecture.axes.<axis>.description", "str", "", NONE, "Free text (documentation only).",
          "description: longitudinal TRC on the nacelles"),
    # ------------------------------------------------------------------ feedback, structural
    *_feedback_fields(structural=False),
    *_feedback_fields(structural=True),
    # ------------------------------------------------------------------ gains
    Field("gains.<gain>", "number or mapping", GAIN_UNITS, NONE,
          "One gain the architecture names: a bare number is fixed; {initial, bounds} free; {value} or "
          "{initial, free: false} fixed; {tie, ratio} tied.", "K_phi: {initial: -13.0, bounds: [-60.0, 0.0]}"),
    Field("gains.<gain>.initial", "number", GAIN_UNITS, "set by the loop-shaping heuristic",
          "Starting value of a free gain (inside bounds); left out, the optimiser's heuristic picks it "
          "(bounds must then be finite).", "initial: -13.0"),
    Field("gains.<gain>.bounds", "[lower, upper]", GAIN_UNITS, "[-inf, inf]",
          "Bounds of a free gain, finite, lower < upper (the optimiser scales by them).", "bounds: [-60.0, 0.0]"),
    Field("gains.<gain>.free", "bool", "", "true", "false fixes the gain at initial.", "free: false"),
    Field("gains.<gain>.value", "number", GAIN_UNITS, NONE, "A fixed gain's value.", "value: 1.0"),
    Field("gains.<gain>.tie", "str", "", NONE, "A tied gain is ratio x this gain.", "tie: K_phi"),
    Field("gains.<gain>.ratio", "number", "", "1", "Factor of a tied gain.", "ratio: 0.4"),
    Field("gains.<gain>.units", "str", "", NONE, "Units, for reports (documentation only).", "units: in/rad"),
    Field("gains.<gain>.description", "str", "", NONE, "Free text (documentation only).",
          "description: roll attitude gain"),
    # ------------------------------------------------------------------ specs
    Field("specs.set", "str (path)", "", NONE,
          "A spec-set file (section spec-set files), relative to the design file, its parents, the "
          "repository or the working directory.", "set: specs/acah_hover.yaml"),
    Field("specs.override", "mapping {key: {parameter: value}}", "", "{}",
          "Parameter changes after set and add; a key that matches no spec is an error.",
          "override: {DstBwG1.roll: {level12: 0.9}}"),
    Field("specs.override.<key>", "mapping", "", NONE,
          "Name.axis.variant (one instance), Name.axis (every variant on the axis) or Name (every instance).",
          "OlpOpG1: {rate_limit: 100.0}"),
    Field("specs.override.<key>.type", " or ".join(SPEC_TYPES), "", "the entry's",
          "Moves the matched specs to another stage.", "type: check"),
    Field("specs.override.<key>.<parameter>", "per parameter", "per parameter", "the spec's",
          "A parameter of the spec (design specs NAME); its provenance becomes \"set: file:line\".",
          "level12: 0.9"),
    Field("specs.add", "list of spec entries", "", "[]", "Spec entries added to the set (keys below).",
          "add: [{spec: RmsAcG1, axis: strain_chord, parameters: {signal: strain_root_chord}}]"),
    *_entry_fields("specs.add[]"),
    Field("specs.remove", "list of str", "", "[]", "Spec keys (Name.axis) or names removed from the set.",
          "remove: [BnwAtH1.yaw]"),
    # ------------------------------------------------------------------ optimizer
    Field("optimizer.max_iterations", "int >= 1", "", _fmt(OPTIMIZER_DEFAULTS["max_iterations"]),
          "Iteration limit per stage.", "max_iterations: 60"),
    Field("optimizer.ftol", "number > 0", "", _fmt(OPTIMIZER_DEFAULTS["ftol"]),
          "Relative predicted decrease below which a stage is stationary.", "ftol: 1e-5"),
    Field("optimizer.xtol", "number > 0", "", _fmt(OPTIMIZER_DEFAULTS["xtol"]),
          "Step (scaled gains, infinity norm) below which a stage stops.", "xtol: 1e-6"),
    Field("optimizer.trust_radius", "number > 0", "fraction of each gain's range",
          _fmt(OPTIMIZER_DEFAULTS["trust_radius"]), "Initial trust-region radius.", "trust_radius: 0.1"),
    Field("optimizer.constraint_push", "number > 0", "normalized units", _fmt(OPTIMIZER_DEFAULTS["constraint_push"]),
          "How far inside the earlier stages' Level 1 boundaries the linearised constraints ask steps to stay.",
          "constraint_push: 1e-2"),
    Field("optimizer.max_rejections", "int >= 1", "", _fmt(OPTIMIZER_DEFAULTS["max_rejections"]),
          "Consecutive rejected steps after which a stage stops (stalled).", "max_rejections: 5"),
    # ------------------------------------------------------------------ dmo
    Field("dmo.specs", "list of str (or one str)", "", REQUIRED,
          "Spec keys (Name.axis) whose Level 1/2 boundary the DMO moves; hard or soft specs of the design.",
          "specs: [RmsAcG1.strain_beam]"),
    Field("dmo.step_percent", "number > 0", "% of the Level 2 width", _fmt(DMO_DEFAULTS["step_percent"]),
          "Boundary move per step (design dmo --step).", "step_percent: 10"),
    Field("dmo.start_percent", "number or auto", "% of the Level 2 width", _fmt(DMO_DEFAULTS["start_percent"]),
          "Margin of the first step; negative loosens (design dmo --start, a number). auto: each DMO spec starts where "
          "its boundary first binds, at the first whole step from 0 % whose requirement the baseline "
          "(optimised at 0 %) misses, so no step repeats a margin the baseline already meets (capped at "
          "freeze_after).", "start_percent: auto"),
    Field("dmo.steps", "int >= 1", "", _fmt(DMO_DEFAULTS["steps"]), "Most DMO steps (design dmo --steps).",
          "steps: 10"),
    Field("dmo.freeze_after", "number or {spec key: percent}", "%", "none",
          "Margin after which a spec's requirement stops moving (one number for every spec).",
          "freeze_after: {RmsAcG1.strain_beam: 40}"),
    # ------------------------------------------------------------------ spec-set files
    Field("<spec_set>.name", "str", "", NONE, "Name of the set.", "name: acah_hover"),
    Field("<spec_set>.description", "str", "", NONE, "Free text.",
          "description: ACAH hover optimisation specifications (dissertation Table 6.1)"),
    Field("<spec_set>.source", "str", "", NONE, "Where the set comes from.", "source: dissertation Table 6.1"),
    Field("<spec_set>.notes", "str", "", NONE, "Free text.",
          "notes: frequency ranges for the slow outer loops are assumed"),
    Field("<spec_set>.specs", "list of spec entries", "", REQUIRED, "The set's spec entries (keys below).",
          "specs: [{spec: EigLcG1, axis: all}]"),
    *_entry_fields("<spec_set>.specs[]"),
)

FIELDS_BY_PATH: dict[str, Field] = {f.path: f for f in FIELDS}

#: The reference's sections: (title, path prefixes, introduction).
SECTIONS: tuple[tuple[str, tuple[str, ...], str], ...] = (
    ("Top level", ("",), "A design file is a YAML mapping with these sections; unknown keys are errors "
     "(one line naming file, line and field)."),
    ("plant", ("plant",), "A stored linear model (`model`) or an aircraft model trimmed and linearized at "
     "a condition (`aircraft`). Paths in a design file follow one rule: relative to the design file's "
     "folder, else its parent (the repository), else the working directory."),
    ("architecture", ("architecture",), "The model-following architecture of Fig. 6.1 of the "
     "dissertation: actuators, derived signals, turbulence, nacelle loops and the axes."),
    ("axes", ("architecture.axes.<axis>",), "One entry of `architecture.axes` per controlled axis."),
    ("feedback", ("architecture.axes.<axis>.feedback[]", "architecture.axes.<axis>.structural[]"),
     "Entries of an axis' `feedback` (rigid-body PID) and `structural` (structural PI, Eqn 6.7) lists. "
     "Gain fields take a name of `gains:` or a fixed number; gains multiply `reference - signal`, so a "
     "positive gain is negative feedback when the plant's on-axis response is positive."),
    ("gains", ("gains",), "Every gain the architecture names; free gains are the optimiser's variables."),
    ("specs", ("specs",), "The spec set: a spec-set file (`set`), entries added and removed, parameters "
     "overridden. `design specs` lists the spec library; `design specs NAME` one spec's parameters, "
     "defaults and Level boundaries with their provenance."),
    ("optimizer", ("optimizer",), "Tuning of the minimax stages (hard, soft, summed); left-out fields keep "
     "the optimiser's defaults."),
    ("dmo", ("dmo",), "The design margin optimisation of `design dmo` (Sec. 6.2.3); the command-line "
     "options win over these fields."),
    ("spec-set files", ("<spec_set>",), "A spec-set file (`specs/*.yaml`, named by `specs.set`); paths "
     "below start at the file's root, `<spec_set>`. Entries with `axes:` are kept for the axes a design "
     "has, entries with a fixed `axis:` label always."),
)


def section_of(field: Field) -> str:
    """The title of the reference section a field is listed in (its longest matching prefix).

    Parameters
    ----------
    field : Field

    Returns
    -------
    str
        One of the titles of :data:`SECTIONS`.
    """
    best, length = SECTIONS[0][0], -1
    if "." not in field.path and not field.path.startswith("<"):
        return best                         # the sections themselves: the top-level table
    for title, prefixes, _ in SECTIONS:
        for prefix in prefixes:
            hit = field.path == prefix or field.path.startswith(prefix + ".")
            if prefix and hit and len(prefix) > length:
                best, length = title, len(prefix)
    return best


def _cell(text: str, code: bool = False) -> str:
    """A table cell: pipes escaped; outside code, also the characters Markdown would read as
    HTML or emphasis (``<name>``, ``strain*``)."""
    text = text.replace("|", "\\|")
    if code:
        return f"`{text}`" if text else text
    return text.replace("<", "\\<").replace("*", "\\*")


def render_markdown() -> str:
    """The design-file reference, ``docs/design_file.md``.

    Returns
    -------
    str
        Markdown: a title, an introduction saying how the file is generated, one table per
        section of :data:`SECTIONS` (field, type, units, default, meaning, example) and the spec
        library's parameter names.
    """
    lines = [
        "# Design file reference",
        "",
        f"Generated from `workbench/design/schema.py` by `{REGENERATE}`; do not edit it by hand "
        "(`tests/design/test_schema_doc.py` fails when it is out of date).",
        "",
        "Every command reads the same design file (`designs/*.yaml`), read once by the design stage "
        "into typed objects. A path names a field: `.` separates keys, `[]` marks the entries of a "
        "list, `<...>` is a name you choose (`architecture.axes.<axis>.feedback[].proportional`). "
        f"Default `{REQUIRED}` means the field must be given, `{NONE}` that it has none (left out, "
        "the feature is off). Units follow the plant model (the LCTR2 files: ft, slug, s, rad, inches "
        "of stick and actuator); frequencies are rad/s unless the name says `_hz`.",
        "",
    ]
    for title, _, intro in SECTIONS:
        rows = [f for f in FIELDS if section_of(f) == title]
        lines += [f"## {title}", "", intro, "",
                  "| field | type | units | default | meaning | example |", "|---|---|---|---|---|---|"]
        lines += [f"| {_cell(f.path, True)} | {_cell(f.type)} | {_cell(f.units)} | {_cell(f.default)} | "
                  f"{_cell(f.meaning)} | {_cell(f.example, True)} |" for f in rows]
        lines.append("")
    lines += ["## Spec parameters", "",
              "The parameters each spec takes in `parameters`, `per_axis` and `specs.override` "
              "(`design specs NAME` gives their defaults, units, meaning and provenance).", "",
              "| spec | family | default type | description | parameters |", "|---|---|---|---|---|"]
    for row in spec_library():
        params = ", ".join(get_spec_class(row["name"]).parameters)
        lines.append(f"| `{row['name']}` | {row['family']} | {row['default_type']} | "
                     f"{_cell(row['description'])} | {_cell(params)} |")
    lines.append("")
    return "\n".join(lines)


# ---------------------------------------------------------------------------- command line
def main(argv=None) -> int:
    """``python -m workbench.design.schema [--write | --check] [--file PATH]``.

    Without an option the reference is printed; ``--write`` writes it (atomically) to
    ``docs/design_file.md``; ``--check`` exits 1 when that file differs from it.

    Parameters
    ----------
    argv : list of str, optional
        Arguments (default: the command line).

    Returns
    -------
    int
        0, or 1 when ``--check`` finds the file out of date.
    """
    parser = argparse.ArgumentParser(prog="python -m workbench.design.schema",
                                     description="Render the design-file reference (docs/design_file.md).")
    group = parser.add_mutually_exclusive_group()
    group.add_argument("--write", action="store_true", help="write the reference to the file")
    group.add_argument("--check", action="store_true", help="exit 1 when the file is not the current reference")
    parser.add_argument("--file", default=None, metavar="PATH",
                        help=f"the reference file (default <repository>/{DOC_PATH.as_posix()})")
    args = parser.parse_args(argv)
    path = Path(args.file) if args.file else repo_root() / DOC_PATH
    text = render_markdown()
    if args.write:
        print(atomic_write(path, text))
        return 0
    if args.check:
        current = path.read_text(encoding="utf-8") if path.is_file() else None
        if current != text:
            print(f"{path} is out of date: run {REGENERATE}", file=sys.stderr)
            return 1
        return 0
    sys.stdout.write(text)
    return 0


__all__ = ["Field", "FIELDS", "FIELDS_BY_PATH", "SECTIONS", "section_of", "render_markdown", 
           "OPTIMIZER_DEFAULTS", "DMO_DEFAULTS", "COMMAND_MODEL_KINDS",
           "DOC_PATH", "main"]


if __name__ == "__main__":
    sys.exit(main())
