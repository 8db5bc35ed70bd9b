"""The model-following architecture of Fig. 6.1, assembled once as fast functions of the gains.

Structure
---------
A design's ``architecture:`` section (schema below) is turned into one *fixed* linear system
``Sigma`` — plant, actuators, CETI filters, command models, delays, inverses, notches and every
feedback filter — whose only open connections are the gains. Each use of a gain (a proportional,
integral or derivative path, a crossfeed, and one unit "break" entry per actuator) is one entry
``gamma_m`` of a diagonal matrix ``Gamma`` closing ``v = Gamma z``::

    [y]   [S11 S12] [u]          T(Gamma) = S11 + S12 Gamma (I - S22 Gamma)^-1 S21
    [z] = [S21 S22] [v]

and ``gamma = gamma_0 + W g`` is affine in the free gains ``g`` (ties such as "integral = ratio x
proportional" are rows of ``W``). The derivative of any closed-loop transfer with respect to one
entry is the outer product ``dT/dgamma_m = P[:, m] Q[m, :]`` with ``P = S12 (I - Gamma S22)^-1``
and ``Q = (I - S22 Gamma)^-1 S21``, so exact gradients cost about as much as the values.

Speed by structure: ``Sigma(jw)`` is formed once per frequency grid from the plant's frequency
response (:meth:`LinearModel.freqresp`, factorised once) and the small controller system's,
``Sigma = Cf_oe + Cf_oy G Cf_ue`` (the controller part never feeds the plant back without a
gain, so no inverse is needed); gain-dependent paths are then batched ``m x m`` solves per
frequency, ``m`` being the number of gain uses (about 10-25).

The state-space closed loop uses the same LFT on the state-space ``Sigma`` (``A_cl = A + B2
Gamma (I - D22 Gamma)^-1 C2``), with the analytic derivative of ``A_cl``.

Loop breaking: the break entry ``beta_a`` of axis ``a`` sits between the actuator command
``u_cmd`` (the sum of feedforward and feedback) and the actuator. Setting it to zero and
injecting ``e`` at the actuator gives the broken-loop transfer ``L = -u_cmd/e`` with every other
loop closed (negative-feedback convention, closed loop ``1/(1+L)``).

Definition
----------
The architecture is described by a typed
:class:`~workbench.control.architecture_definition.ArchitectureDefinition` and a
:class:`~workbench.control.gains.GainTable`; a design file's ``architecture:`` and ``gains:``
sections are read into them by the design stage (:mod:`workbench.design.architecture_file`,
which documents the YAML). This module validates what needs the plant (signal names, fits) at
the locations the definitions carry, and wires the system.
"""
from __future__ import annotations

from collections import OrderedDict
from dataclasses import dataclass, field, replace
from typing import Sequence

import numpy as np
import scipy.linalg as sla

from workbench.control import control_law as cl
from workbench.control.analysis import PATH_KINDS, Response
from workbench.control.architecture_definition import (ArchitectureDefinition, AxisDefinition,
                                                       FeedbackDefinition, NacelleDefinition, SignalRef)
from workbench.control.blocks import (Actuator, CommandModel, InversePlant, PadeDelay, TurbulenceFilter,
                                      static_model, transfer_function_model)
from workbench.control.gains import GainTable
from workbench.control.plant_fits import crossfeed_gain, fit_inverse_plant
from workbench.errors import ArchitectureError, ConfigError
from workbench.lti.linear_model import LinearModel

#: Broken-loop convention recorded in exported loop files.
LOOP_CONVENTION = ("L is the loop transfer from the signal injected at the actuator input to the "
                   "actuator command returning to the break, sign-inverted: the closed loop is "
                   "1/(1+L) (negative feedback); all other loops closed")


# ====================================================================== parsed architecture
#: Condition number of I - D22 Gamma (the algebraic loop's matrix, module docstring) above which
#: the loop counts as singular: beyond ~1e12 the closed loop's matrices lose all but ~4 digits.
ALGEBRAIC_LOOP_MAX_CONDITION = 1e12


@dataclass
class _Use:
    """One entry of the diagonal gain matrix (a gain use)."""

    label: str
    axis: str
    gain: str | None       # gain name, or None for a constant
    scale: float           # gamma = scale * theta[gain]  (or = scale when gain is None)
    structural: bool = False
    beta: bool = False
    where: str = ""


@dataclass
class _Entry:
    """A feedback entry: a signal, its reference and its P / I / D paths."""

    label: str
    weights: dict
    reference: int | None
    notches: list
    paths: list            # [(kind 'P'|'I'|'D', use index, filter parameter)]
    structural: bool
    where: str


@dataclass
class _Axis:
    name: str
    stick: str
    actuator_input: str
    actuator: Actuator | None
    response: dict
    command_model: CommandModel | None
    delay: PadeDelay | None
    inverse: InversePlant | None
    ff_notches: list
    fb_notches: list
    entries: list = field(default_factory=list)
    disturbance: dict = field(default_factory=dict)
    turbulence: TurbulenceFilter | None = None
    where: str = ""
    crossover: float | None = None


class Architecture:
    """The model-following control architecture over one plant, as functions of the gains.

    Parameters
    ----------
    plant : LinearModel
        Bare airframe with named inputs (actuators) and outputs (sensors, strains).
    definition : ArchitectureDefinition
        Axes, signals, nacelle loops and turbulence (:mod:`workbench.control.architecture_definition`).
    gains : GainTable
        Every gain the definition names (:func:`workbench.control.gains.gain_table`).
    name : str
        Design name.
    source : str
        The design file, if any (recorded in exported models; messages use the definitions'
        own locations).

    Raises
    ------
    ArchitectureError, ConfigError
        At the location the definition carries: an unknown plant signal, a gain used but not
        defined or defined but not used, an algebraic loop.
    """

    def __init__(self, plant: LinearModel, definition: ArchitectureDefinition, gains: GainTable,
                 name: str = "design", source: str = "<design>"):
        self.name = name
        self.source = source
        self.bare_plant = plant
        self.definition = definition
        self.gain_table = gains
        self._grid_cache: OrderedDict = OrderedDict()
        self._small_grid_cache: OrderedDict = OrderedDict()
        self._realise(definition)
        self._build()

    # ------------------------------------------------------------------ public facts
    @property
    def gain_names(self) -> tuple[str, ...]:
        """Free gains, the order of every gradient."""
        return self.gain_table.free

    @property
    def initial_gains(self) -> np.ndarray:
        """Initial free-gain values."""
        return self.gain_table.initial.copy()

    @property
    def gain_bounds(self) -> np.ndarray:
        """Bounds of the free gains, shape (n_free, 2)."""
        return self.gain_table.bounds.copy()

    def axes(self) -> tuple[str, ...]:
        """Axis names, in file order."""
        return tuple(self._axes)

    @property
    def axis_crossovers(self) -> dict[str, float]:
        """Design crossover of each axis (rad/s) where the file gives one."""
        return {name: ax.crossover for name, ax in self._axes.items() if ax.crossover is not None}

    def _uses_of(self, free_gain: str) -> list:
        j = self.gain_table.free.index(free_gain)
        gains = {n for i, n in enumerate(self.gain_table.names) if self.gain_table.J[i, j] != 0}
        return [u for u in self._uses if u.gain in gains]

    def axis_of_gain(self, free_gain: str) -> str | None:
        """The axis whose loops a free gain enters first (None if it enters none)."""
        uses = self._uses_of(free_gain)
        return uses[0].axis if uses else None

    def is_structural_gain(self, free_gain: str) -> bool:
        """True when every use of a free gain is in a structural feedback path."""
        uses = self._uses_of(free_gain)
        return bool(uses) and all(u.structural for u in uses)

    @property
    def strain_outputs(self) -> tuple[str, ...]:
        """Plant outputs analysed for turbulence response."""
        return tuple(self._strains)

    def actuator_limits(self) -> dict[str, dict]:
        """Per axis: the actuator's position and rate limits (for time simulation)."""
        return {a.name: {"position_limit": a.actuator.position_limit if a.actuator else None,
                         "rate_limit": a.actuator.rate_limit if a.actuator else None}
                for a in self._axes.values()}

    def evaluate(self, gains=None) -> "DesignAnalysis":
        """The design at free-gain values ``gains`` (default: initial) as an ``Analysis``."""
        return DesignAnalysis(self, self.initial_gains if gains is None else gains)

    # ------------------------------------------------------------------ realisation
    def _signal(self, ref: SignalRef) -> dict[str, float]:
        """Weights over plant outputs of a signal given by name or as an inline combination."""
        if ref.name is not None:
            if ref.name in self.plant.outputs:
                return {ref.name: 1.0}
            if ref.name in self._signals:
                return dict(self._signals[ref.name])
            raise ArchitectureError(f"unknown signal {ref.name!r}: not an output of plant "
                                    f"{self.plant.name!r} ({', '.join(self.plant.outputs)}) nor a "
                                    f"signal of architecture.signals", ref.where)
        return self._combination(ref.weights, ref.weight_where, ref.where)

    def _combination(self, weights, weight_where, loc) -> dict[str, float]:
        out = {}
        for k, v in weights.items():
            if k not in self.plant.outputs:
                raise ArchitectureError(f"unknown plant signal {k!r} (outputs of {self.plant.name!r}: "
                                        f"{', '.join(self.plant.outputs)})", weight_where.get(k, loc))
            out[k] = float(v)
        return out

    def _gain_ref(self, value, loc) -> tuple[str | None, float]:
        """A gain field: a gain name (must be defined) or a fixed number."""
        if isinstance(value, str):
            if value not in self.gain_table.names:
                raise ArchitectureError(f"gain {value!r} is used but not defined in the gains section "
                                        f"(defined: {', '.join(self.gain_table.names)})", loc)
            self._used_gains.add(value)
            return value, 1.0
        return None, float(value)

    def _output(self, name: str, loc: str) -> str:
        if name not in self.plant.outputs:
            raise ArchitectureError(f"unknown plant signal {name!r}: not an output of plant "
                                    f"{self.plant.name!r} ({', '.join(self.plant.outputs)})", loc)
        return name

    def _realise(self, d: ArchitectureDefinition):
        """Check the definition against the plant and realise its blocks (canonical block names:
        the wiring of :meth:`_build` refers to them)."""
        self._used_gains: set[str] = set()
        self.algebraic_loops = d.algebraic_loops
        self.delay_order = d.delay_order
        if not d.axes:
            raise ConfigError("an architecture needs at least one axis", d.where)
        # nacelle loops are closed around the plant first: their gains are fixed (Sec. 6.2.1)
        self.plant = self._close_nacelles(self.bare_plant, d.nacelles)
        self._signals = {sd.name: self._combination(sd.weights, sd.weight_where, sd.where) for sd in d.signals}
        self._axes: dict[str, _Axis] = {}
        self._uses: list[_Use] = []
        self._crossfeeds: list[tuple] = []
        for ax in d.axes:
            self._axes[ax.name] = self._axis(ax)
        for ax in d.axes:
            for cf in ax.crossfeeds:
                self._crossfeed(ax, cf)
        self._turbulence(d)
        used = set(self._used_gains)
        for g in list(used):
            while g in self.gain_table.ties:
                g = self.gain_table.ties[g]
                used.add(g)
        unused = [g for g in self.gain_table.names if g not in used]
        if unused:
            raise ArchitectureError(f"gain {unused[0]!r} is defined but not used by the architecture",
                                    self.gain_table.where[unused[0]])

    def _axis(self, ax: AxisDefinition) -> "_Axis":
        a = ax.name
        if a in self._axes:
            raise ArchitectureError(f"axis {a!r} is defined twice", ax.where)
        if ax.actuator_input not in self.plant.inputs:
            raise ArchitectureError(f"unknown plant signal {ax.actuator_input!r}: not an input of plant "
                                    f"{self.plant.name!r} ({', '.join(self.plant.inputs)})", ax.at("actuator"))
        if any(other.actuator_input == ax.actuator_input for other in self._axes.values()):
            raise ArchitectureError(f"plant input {ax.actuator_input!r} is driven by two axes", ax.at("actuator"))
        actuator = None if ax.actuator is None else replace(ax.actuator, name=f"{a}/act")
        response = self._signal(ax.response)
        cm = None if ax.command_model is None else replace(ax.command_model, name=f"{a}/cm")
        delay = None
        if cm is not None:
            try:
                delay = PadeDelay(ax.delay, self.delay_order, name=f"{a}/delay")
            except ArchitectureError as exc:
                raise ArchitectureError(exc.message, ax.at("delay")) from None
        axis = _Axis(a, ax.stick, ax.actuator_input, actuator, response, cm, delay, self._inverse(ax, cm),
                     [replace(n, name=f"{a}/ffn{i}") for i, n in enumerate(ax.feedforward_notches)],
                     [replace(n, name=f"{a}/fbn{i}") for i, n in enumerate(ax.feedback_notches)],
                     where=ax.where, crossover=ax.crossover)
        count = {False: 0, True: 0}
        for entry in ax.feedback:
            axis.entries.append(self._entry(axis, entry, count[entry.structural]))
            count[entry.structural] += 1
        if ax.disturbance is not None:
            axis.disturbance = self._signal(ax.disturbance)
        else:
            if len(response) != 1 or next(iter(response.values())) != 1.0:
                raise ConfigError("the response is a combination: give `disturbance:` (the plant "
                                  "outputs the output disturbance is added to)", ax.at("response"))
            axis.disturbance = dict(response)
        self._uses.append(_Use(f"{a}/beta", a, None, 1.0, beta=True, where=axis.where))
        return axis

    def _close_nacelles(self, plant, nacelles: Sequence[NacelleDefinition]):
        model = plant
        for i, n in enumerate(nacelles):
            for sig, pool, kind in ((n.torque, model.inputs, "input"), (n.angle, model.outputs, "output"),
                                    (n.rate, model.outputs, "output")):
                if sig not in pool:
                    raise ArchitectureError(f"unknown plant signal {sig!r}: not an {kind} of plant "
                                            f"{plant.name!r}", n.where)
            ctrl = replace(n.controller, name=f"nacelle{i}")
            cmd = n.command or f"{n.torque}/angle_cmd"
            joined = model.append(ctrl.model())
            ins = [u for u in model.inputs if u != n.torque] + [f"nacelle{i}/angle_cmd"]
            model = joined.connect([(n.angle, f"nacelle{i}/angle"), (n.rate, f"nacelle{i}/rate"),
                                    (f"nacelle{i}/torque", n.torque)], inputs=ins, outputs=model.outputs,
                                   name=plant.name)
            if cmd in model.inputs:
                # nacelles sharing one command (both tilted together, e.g. the symmetric nacelle
                # angle that longitudinal TRC uses, Sec. 6.1.3.2): one input drives both loops
                model = model.tie_inputs(cmd, f"nacelle{i}/angle_cmd")
            else:
                model = model.rename(inputs={f"nacelle{i}/angle_cmd": cmd})
        return model

    def _inverse(self, ax: AxisDefinition, cm: CommandModel | None) -> InversePlant | None:
        spec = ax.inverse
        if spec is None:
            return None
        if cm is None:
            raise ArchitectureError("an inverse plant needs a command model", spec.where)
        if not 0 <= spec.order <= cm.order - 1:
            raise ArchitectureError(f"inverse order must be 0..{cm.order - 1} for this command model "
                                    "(it needs the command derivative above it)", spec.where)
        name = f"{ax.name}/inv"
        if spec.fit_output is not None:
            out = self._output(spec.fit_output, spec.where)
            return fit_inverse_plant(self.plant, ax.actuator_input, out, spec.order, spec.fit_range, name=name)
        try:
            return InversePlant(spec.gain, spec.time_constant, spec.order, name=name)
        except ArchitectureError as exc:
            raise ArchitectureError(exc.message, spec.where) from None

    def _entry(self, axis: "_Axis", e: FeedbackDefinition, i: int) -> "_Entry":
        weights = self._signal(e.signal)
        sig_name = e.signal.name if e.signal.name is not None else f"signal{i}"
        label = f"{axis.name}/{'str' if e.structural else 'fb'}{i}/{sig_name}"
        ref = None if e.structural else e.reference
        if ref is not None:
            if axis.command_model is None:
                raise ArchitectureError("a reference needs a command model on the axis", e.at("reference"))
            if ref > axis.command_model.order:
                raise ArchitectureError(f"reference {ref}: the command model gives derivatives up to "
                                        f"{axis.command_model.order}", e.at("reference"))
        if e.proportional is None and e.integral is None and e.derivative is None:
            raise ConfigError("a feedback entry needs a proportional, integral or derivative gain", e.where)
        paths = []
        pgain = None
        if e.proportional is not None:
            pgain = self._gain_ref(e.proportional, e.at("proportional"))
            paths.append(("P", self._add_use(f"{label}/P", axis.name, *pgain, e.structural, e.at("proportional"))))
        ratio_key = "pi_ratio" if e.structural else "integral_ratio"
        if e.integral_ratio is not None:
            if pgain is None or e.integral is not None:
                raise ConfigError(f"{ratio_key} needs a proportional gain and no integral gain", e.at(ratio_key))
            paths.append(("I", self._add_use(f"{label}/I", axis.name, pgain[0], pgain[1] * e.integral_ratio,
                                             e.structural, e.at(ratio_key))))
        if e.integral is not None:
            g, sc = self._gain_ref(e.integral, e.at("integral"))
            paths.append(("I", self._add_use(f"{label}/I", axis.name, g, sc, e.structural, e.at("integral"))))
        if e.derivative is not None:
            g, sc = self._gain_ref(e.derivative, e.at("derivative"))
            paths.append(("D", self._add_use(f"{label}/D", axis.name, g, sc, e.structural, e.at("derivative"))))
        if not e.derivative_filter > 0 or e.integral_leak < 0:
            raise ConfigError("derivative_filter must be > 0 s and integral_leak >= 0 rad/s", e.where)
        # the filter parameter of each path: the integrator's leak (rad/s), the derivative's
        # filter time constant (s)
        paths = [(k, m, e.integral_leak if k == "I" else e.derivative_filter) for k, m in paths]
        notches = [replace(n, name=f"{label}/n{j}") for j, n in enumerate(e.notches)]
        return _Entry(label, weights, ref, notches, paths, e.structural, e.where)

    def _add_use(self, label, axis, gain, scale, structural, loc) -> int:
        self._uses.append(_Use(label, axis, gain, scale, structural=structural, where=loc))
        return len(self._uses) - 1

    def _crossfeed(self, ax: AxisDefinition, cf):
        if cf.to not in self._axes or cf.to == ax.name:
            raise ArchitectureError(f"crossfeed to unknown axis {cf.to!r} (axes: {', '.join(self._axes)})", cf.where)
        if self._axes[ax.name].inverse is None:
            raise ArchitectureError("a crossfeed acts on the axis' feedforward: give the axis an inverse", cf.where)
        if cf.gain is None:
            out = self._output(cf.output, cf.where)
            g, sc = None, crossfeed_gain(self.plant, ax.actuator_input, self._axes[cf.to].actuator_input, out,
                                         cf.fit_range)
        else:
            g, sc = self._gain_ref(cf.gain, cf.where)
        self._uses.append(_Use(f"{ax.name}/cf/{cf.to}", cf.to, g, sc, where=cf.where))
        self._crossfeeds.append((ax.name, cf.to, len(self._uses) - 1))

    def _turbulence(self, d: ArchitectureDefinition):
        default = [o for o in self.plant.outputs if o.startswith("strain")]
        spec = d.turbulence
        if spec is None:
            self._strains = default
            return
        strains = list(spec.strain) if spec.strain is not None else default
        for j, s in enumerate(strains):
            if s not in self.plant.outputs:
                raise ArchitectureError(f"unknown plant signal {s!r}: not an output of plant "
                                        f"{self.plant.name!r}", spec.field_where.get(f"strain.{j}", spec.where))
        self._strains = strains
        for aname, f in spec.filters.items():
            loc = spec.field_where.get(f"filters.{aname}", spec.where)
            if aname not in self._axes:
                raise ArchitectureError(f"turbulence filter for unknown axis {aname!r}", loc)
            self._axes[aname].turbulence = replace(f, name=f"{aname}/ceti")

    # ------------------------------------------------------------------ assembly
    def _build(self):
        """Wire the fixed system: controller part ``Cf`` and ``Sigma`` = plant + ``Cf``."""
        blocks: list[LinearModel] = []
        conns: list[tuple] = []
        ext_in: list[str] = []
        ext_out: list[str] = []

        def ident(inp, out, name):
            blocks.append(static_model([[1.0]], [inp], [out], name))

        axes = list(self._axes.values())
        used_y: list[str] = []

        def use_y(weights):
            for o in weights:
                if o not in used_y:
                    used_y.append(o)

        for ax in axes:
            use_y(ax.response)
            use_y(ax.disturbance)
            for e in ax.entries:
                use_y(e.weights)
        use_y({s: 1.0 for s in self._strains})
        self._used_y = used_y
        driven = [ax.actuator_input for ax in axes]
        # plant-output inputs of Cf, with the output disturbances added (measured signals)
        for o in used_y:
            blocks.append(static_model([[1.0]], [f"y:{o}"], [f"y:{o}/sig"], f"y:{o}"))
            ident(f"ym:{o}/in", f"ym:{o}", f"ym:{o}")
            conns.append((f"y:{o}/sig", f"ym:{o}/in", 1.0))
        ident("turbulence", "turbulence/sig", "turbulence")
        ext_in.append("turbulence")
        for ax in axes:
            a = ax.name
            ident(f"{a}/stick", f"{a}/stick/sig", f"{a}/stick")
            ident(f"{a}/disturbance", f"{a}/disturbance/sig", f"{a}/disturbance")
            ident(f"{a}/injection", f"{a}/injection/sig", f"{a}/injection")
            ext_in += [f"{a}/stick", f"{a}/disturbance", f"{a}/injection"]
            for o, wgt in ax.disturbance.items():
                conns.append((f"{a}/disturbance/sig", f"ym:{o}/in", wgt))
            # command model (feedforward) and its delayed copy (references)
            ident(f"{a}/cmout/in", f"{a}/command_model", f"{a}/cmout")
            if ax.command_model is not None:
                cm = ax.command_model
                blocks.append(cm.model())
                ref = CommandModel(cm.order, cm.gain, cm.natural_frequency, cm.damping, cm.time_constant,
                                   name=f"{a}/ref")
                blocks.append(ref.model())
                blocks.append(ax.delay.model())
                conns += [(f"{a}/stick/sig", f"{a}/cm/stick", 1.0), (f"{a}/stick/sig", f"{a}/delay/in", 1.0),
                          (f"{a}/delay/out", f"{a}/ref/stick", 1.0), (f"{a}/ref/d0", f"{a}/cmout/in", 1.0)]
            # feedforward: inverse, notches -> ff
            ident(f"{a}/ff/in", f"{a}/ff", f"{a}/ff")
            if ax.inverse is not None:
                inv = ax.inverse
                blocks.append(inv.model())
                k = inv.order
                conns += [(f"{a}/cm/d{k}", f"{a}/inv/q", 1.0), (f"{a}/cm/d{k + 1}", f"{a}/inv/q_dot", 1.0)]
                prev = f"{a}/inv/out"
                for n in ax.ff_notches:
                    blocks.append(n.model())
                    conns.append((prev, f"{n.name}/in", 1.0))
                    prev = f"{n.name}/out"
                conns.append((prev, f"{a}/ff/in", 1.0))
            # actuator command = feedforward + crossfeeds + structural + notched rigid-body feedback
            ident(f"{a}/ucmd/in", f"{a}/ucmd", f"{a}/ucmd")
            ident(f"{a}/rigid/in", f"{a}/rigid", f"{a}/rigid")
            ext_out.append(f"{a}/ucmd")
            if ax.inverse is not None:
                conns.append((f"{a}/ff", f"{a}/ucmd/in", 1.0))
            prev = f"{a}/rigid"
            for n in ax.fb_notches:
                blocks.append(n.model())
                conns.append((prev, f"{n.name}/in", 1.0))
                prev = f"{n.name}/out"
            conns.append((prev, f"{a}/ucmd/in", 1.0))
            # the break: u_cmd -> z:beta, v:beta (+ injection) -> actuator
            ident(f"{a}/zbeta/in", f"z:{a}/beta", f"{a}/zbeta")
            conns.append((f"{a}/ucmd", f"{a}/zbeta/in", 1.0))
            ident(f"{a}/actin/in", f"{a}/actin", f"{a}/actin")
            conns.append((f"{a}/injection/sig", f"{a}/actin/in", 1.0))
            if ax.actuator is not None:
                blocks.append(ax.actuator.model())
                conns.append((f"{a}/actin", f"{a}/act/cmd", 1.0))
                pos = f"{a}/act/pos"
                ident(f"{a}/actrate/in", f"{a}/actuator_rate", f"{a}/actrate")
                conns.append((f"{a}/act/rate", f"{a}/actrate/in", 1.0))
                ext_out.append(f"{a}/actuator_rate")
            else:
                pos = f"{a}/actin"
            ident(f"{a}/actpos/in", f"{a}/actuator", f"{a}/actpos")
            conns.append((pos, f"{a}/actpos/in", 1.0))
            ext_out.append(f"{a}/actuator")
            ident(f"u:{ax.actuator_input}/in", f"u:{ax.actuator_input}", f"u:{ax.actuator_input}")
            conns.append((pos, f"u:{ax.actuator_input}/in", 1.0))
            if ax.turbulence is not None:
                blocks.append(ax.turbulence.model())
                ident(f"turbulence/{a}", f"turbulence/{a}/sig", f"turbulence/{a}")
                ext_in.append(f"turbulence/{a}")
                conns += [("turbulence/sig", f"{a}/ceti/in", 1.0), (f"turbulence/{a}/sig", f"{a}/ceti/in", 1.0),
                          (f"{a}/ceti/out", f"u:{ax.actuator_input}/in", 1.0)]
            # response
            ws = list(ax.response.items())
            blocks.append(static_model([[w for _, w in ws]], [f"{a}/resp/{o}" for o, _ in ws], [f"{a}/response"],
                                  f"{a}/resp"))
            conns += [(f"ym:{o}", f"{a}/resp/{o}", 1.0) for o, _ in ws]
            ext_out += [f"{a}/response", f"{a}/command_model"]
            # feedback entries
            for e in ax.entries:
                ws = list(e.weights.items())
                blocks.append(static_model([[w for _, w in ws]], [f"{e.label}/meas/{o}" for o, _ in ws],
                                      [f"{e.label}/meas"], f"{e.label}/meas"))
                conns += [(f"ym:{o}", f"{e.label}/meas/{o}", 1.0) for o, _ in ws]
                prev = f"{e.label}/meas"
                for n in e.notches:
                    blocks.append(n.model())
                    conns.append((prev, f"{n.name}/in", 1.0))
                    prev = f"{n.name}/out"
                ident(f"{e.label}/err/in", f"{e.label}/err", f"{e.label}/err")
                conns.append((prev, f"{e.label}/err/in", -1.0))
                if e.reference is not None:
                    conns.append((f"{a}/ref/d{e.reference}", f"{e.label}/err/in", 1.0))
                for kind, m, tau in e.paths:
                    lab = self._uses[m].label
                    num, den = {"P": ([1.0], [1.0]), "I": ([1.0], [1.0, tau]), "D": ([1.0, 0.0], [tau, 1.0])}[kind]
                    blocks.append(transfer_function_model(num, den, f"{lab}/f/in", f"z:{lab}", f"{lab}/f"))
                    conns.append((f"{e.label}/err", f"{lab}/f/in", 1.0))
                    ident(f"v:{lab}", f"v:{lab}/sig", f"v:{lab}")
                    conns.append((f"v:{lab}/sig", f"{a}/ucmd/in" if e.structural else f"{a}/rigid/in", 1.0))
            ident(f"v:{a}/beta", f"v:{a}/beta/sig", f"v:{a}/beta")
            conns.append((f"v:{a}/beta/sig", f"{a}/actin/in", 1.0))
        for a, to, m in self._crossfeeds:
            lab = self._uses[m].label
            ident(f"{lab}/zin", f"z:{lab}", f"{lab}/z")
            conns.append((f"{a}/ff", f"{lab}/zin", 1.0))
            ident(f"v:{lab}", f"v:{lab}/sig", f"v:{lab}")
            conns.append((f"v:{lab}/sig", f"{to}/ucmd/in", 1.0))
        for s in self._strains:
            ident(f"strain:{s}/in", f"strain:{s}", f"strain:{s}")
            conns.append((f"y:{s}/sig", f"strain:{s}/in", 1.0))
            ext_out.append(f"strain:{s}")
        self._ext_in, self._ext_out = ext_in, ext_out
        self._v = [f"v:{u.label}" for u in self._uses]
        self._z = [f"z:{u.label}" for u in self._uses]
        self._y_in = [f"y:{o}" for o in used_y]
        self._u_out = [f"u:{i}" for i in driven]
        # kept so that an independent tool (python-control, a test) can rebuild the same wiring
        self.blocks, self.connections = tuple(blocks), tuple(conns)
        big = _append_many(blocks, "controller")
        cf = big.connect(conns, inputs=ext_in + self._v + self._y_in,
                         outputs=ext_out + self._z + self._u_out, name=f"{self.name} controller")
        self.controller = cf
        nE, nV = len(ext_in), len(self._v)
        nO, nZ = len(ext_out), len(self._z)
        # state-space Sigma: plant + Cf
        plant = self.plant
        joined = plant.append(cf, name=self.name)
        sigma = joined.connect([(o, f"y:{o}", 1.0) for o in used_y] + [(f"u:{i}", i, 1.0) for i in driven],
                               inputs=ext_in + self._v, outputs=ext_out + self._z + list(plant.outputs),
                               name=self.name)
        self.sigma = sigma
        self._plant_sub = plant.select(inputs=driven, outputs=used_y)
        # gain-use -> free-gain map: gamma = gamma0 + W free
        gt = self.gain_table
        m = len(self._uses)
        self._gamma_offset = np.zeros(m)
        self._W = np.zeros((m, len(gt.free)))
        self._gain_index = np.full(m, -1)
        for k, u in enumerate(self._uses):
            if u.gain is None:
                self._gamma_offset[k] = u.scale
            else:
                i = gt.index(u.gain)
                self._gain_index[k] = i
                self._gamma_offset[k] = u.scale * gt.offset[i]
                self._W[k] = u.scale * gt.J[i]
        self._structural = np.array([u.structural for u in self._uses])
        self._beta = {u.axis: k for k, u in enumerate(self._uses) if u.beta}
        self._check_algebraic_loops()

    def _check_algebraic_loops(self):
        nO, nE = len(self._ext_out), len(self._ext_in)
        D22 = self.sigma.D[nO:nO + len(self._z), nE:nE + len(self._v)]
        adj = (np.abs(D22) > 1e-14).astype(float)
        P = adj.copy()
        for _ in range(len(self._v)):
            if not P.any():
                return
            P = (P @ adj > 0).astype(float)
        if self.algebraic_loops == "solve":
            return
        # locate: a gain use on a cycle whose loop passes a plant feedthrough
        cyc = [k for k in range(len(self._uses)) if P[k].any() and not self._uses[k].beta]
        k = cyc[0] if cyc else int(np.nonzero(P.any(axis=1))[0][0])
        u = self._uses[k]
        ax = self._axes[u.axis]
        raise ArchitectureError(f"algebraic loop: the feedback {u.label!r} responds instantly (plant "
                                f"feedthrough, no actuator dynamics) to the actuator of axis {u.axis!r} "
                                "it drives; give the axis actuator dynamics or set "
                                "architecture.algebraic_loops: solve", u.where or ax.where)

    # ------------------------------------------------------------------ frequency domain
    #: Grids of at least this many frequencies are the specs' scan and integration grids, the
    #: same at every gain vector: kept in their own LRU so the many few-point calls of root
    #: refinement (new frequencies at every gain vector) never evict them.
    _LARGE_GRID = 64
    _LARGE_GRIDS_KEPT = 32
    _SMALL_GRIDS_KEPT = 256

    def _grid(self, w: np.ndarray):
        key = w.tobytes()
        cache = self._grid_cache if len(w) >= self._LARGE_GRID else self._small_grid_cache
        hit = cache.get(key)
        if hit is not None:
            cache.move_to_end(key)
            return hit
        cf = self._controller_response(w)
        G = self._plant_sub.freqresp(w)
        nE, nV = len(self._ext_in), len(self._v)
        nO, nZ = len(self._ext_out), len(self._z)
        oz, ev = slice(0, nO + nZ), slice(0, nE + nV)
        ys, us = slice(nE + nV, None), slice(nO + nZ, None)
        sig = cf[:, oz, ev] + (cf[:, oz, ys] @ G) @ cf[:, us, ev]
        blocks = {"S11": sig[:, :nO, :nE], "S12": np.ascontiguousarray(sig[:, :nO, nE:]),
                  "S21": np.ascontiguousarray(sig[:, nO:, :nE]), "S22": np.ascontiguousarray(sig[:, nO:, nE:])}
        cache[key] = blocks
        if len(cache) > (self._LARGE_GRIDS_KEPT if cache is self._grid_cache else self._SMALL_GRIDS_KEPT):
            cache.popitem(last=False)
        return blocks

    def _controller_response(self, w: np.ndarray) -> np.ndarray:
        """Frequency response of the fixed controller part ``Cf`` at ``w`` (rad/s).

        At one or two frequencies (root refinement, the crossing points) ``C (jwI - A)^-1 B + D``
        by an LU solve: the Schur back-substitution of :meth:`LinearModel.freqresp` costs a
        Python loop over the controller's states per call, four times the solve there; the same
        quantity (backward-stable, roundoff-level differences). Longer grids use the
        factorised :meth:`LinearModel.freqresp`.
        """
        cf = self.controller
        n = cf.n_states
        if len(w) > 2:
            # a batched LU per frequency loses to the factorised evaluation beyond a few points
            return cf.freqresp(w)
        D = np.broadcast_to(cf.D.astype(complex), (len(w),) + cf.D.shape)
        if n == 0:
            return D.copy()
        M = (1j * w)[:, None, None] * np.eye(n)[None] - cf.A[None]
        return cf.C[None] @ np.linalg.solve(M, np.broadcast_to(cf.B, (len(w),) + cf.B.shape)) + D

    def gamma(self, free) -> np.ndarray:
        """Diagonal gain-use entries at free gains ``free``."""
        return self._gamma_offset + self._W @ np.asarray(free, dtype=float)

    def _variant(self, kind: str, axis: str | None):
        """Mask of the gain uses kept in a loop configuration."""
        mask = np.ones(len(self._uses))
        if kind in ("broken", "broken_nostruct"):
            mask[self._beta[axis]] = 0.0
        if kind == "broken_nostruct":
            mask[self._structural] = 0.0
        return mask

    def _path_io(self, kind: str, axis: str) -> tuple[int, int, float, str]:
        """(output index, input index, sign, variant kind) of a path in Sigma's external I/O."""
        out, inp = self._ext_out.index, self._ext_in.index
        if kind in ("turbulence_strain",):
            strain, _, chan = axis.partition("@")
            if strain not in self._strains:
                raise ArchitectureError(f"no strain output {strain!r} for turbulence_strain (strain "
                                        f"outputs: {', '.join(self._strains) or 'none'})", self.name)
            src = "turbulence" if not chan else f"turbulence/{chan}"
            if src not in self._ext_in:
                raise ArchitectureError(f"axis {chan!r} has no turbulence filter", self.name)
            if not any(a.turbulence is not None for a in self._axes.values()):
                raise ArchitectureError("the design has no turbulence filters (architecture.turbulence)",
                                        self.name)
            return out(f"strain:{strain}"), inp(src), 1.0, "full"
        if axis not in self._axes:
            raise ArchitectureError(f"unknown axis {axis!r} (axes: {', '.join(self._axes)})", self.name)
        if kind in ("broken", "broken_nostruct"):
            return out(f"{axis}/ucmd"), inp(f"{axis}/injection"), -1.0, kind
        if kind == "command":
            return out(f"{axis}/response"), inp(f"{axis}/stick"), 1.0, "full"
        if kind == "command_model":
            if self._axes[axis].command_model is None:
                raise ArchitectureError(f"axis {axis!r} has no command model", self.name)
            return out(f"{axis}/command_model"), inp(f"{axis}/stick"), 1.0, "fixed"
        if kind == "disturbance":
            return out(f"{axis}/response"), inp(f"{axis}/disturbance"), 1.0, "full"
        if kind == "turbulence_actuator":
            if not any(a.turbulence is not None for a in self._axes.values()):
                raise ArchitectureError("the design has no turbulence filters (architecture.turbulence)",
                                        self.name)
            return out(f"{axis}/actuator"), inp("turbulence"), 1.0, "full"
        if kind == "actuator_command":
            return out(f"{axis}/actuator"), inp(f"{axis}/stick"), 1.0, "full"
        raise ArchitectureError(f"unknown path kind {kind!r} (kinds: {', '.join(PATH_KINDS)})", self.name)

    # ------------------------------------------------------------------ state space
    def _ss_parts(self):
        s = self.sigma
        nE, nV = len(self._ext_in), len(self._v)
        nO, nZ = len(self._ext_out), len(self._z)
        zr = slice(nO, nO + nZ)
        yr = np.r_[0:nO, nO + nZ:s.n_outputs]
        return (s.A, s.B[:, :nE], s.B[:, nE:], s.C[yr], s.C[zr], s.D[np.ix_(yr, np.arange(nE))],
                s.D[yr, nE:], s.D[zr, :nE], s.D[zr, nE:], [s.outputs[i] for i in yr])

    def _lft_ss(self, gamma):
        A, B1, B2, C1, C2, D11, D12, D21, D22, outs = self._ss_parts()
        G = np.diag(gamma)
        M = np.eye(len(gamma)) - D22 @ G
        condition = np.linalg.cond(M)
        if not condition <= ALGEBRAIC_LOOP_MAX_CONDITION:
            raise ArchitectureError(f"the algebraic loop is singular at these gains (I - D Gamma has condition "
                                    f"number {condition:.3g}): {self._loop_gains_text(D22, gamma)}; keep "
                                    f"these gains away from the values that close the loop at unit gain "
                                    f"(narrow their bounds) or give the actuators dynamics", self.name)
        E = np.linalg.inv(M)
        GE = G @ E
        return (A + B2 @ GE @ C2, B1 + B2 @ GE @ D21, C1 + D12 @ GE @ C2, D11 + D12 @ GE @ D21, outs, E, G)

    def _loop_gains_text(self, D22, gamma) -> str:
        """The gains on the instantaneous (feedthrough) loops, with their values, for a message."""
        on_loop = [k for k in range(len(self._uses))
                   if gamma[k] != 0 and np.any(np.abs(D22[k]) > 0) and np.any(np.abs(D22[:, k]) > 0)]
        names = [f"{self._uses[k].gain or self._uses[k].label} = {gamma[k] / (self._uses[k].scale or 1.0):.4g}"
                 for k in on_loop]
        return "gains on the loop: " + (", ".join(dict.fromkeys(names)) or "none identified")

    def closed_loop(self, gains=None) -> LinearModel:
        """The closed-loop state-space model at free gains ``gains`` (default: initial).

        Inputs ``<axis>/stick`` (in), ``<axis>/disturbance`` (output disturbance, units of the
        response), ``<axis>/injection`` (actuator in), ``turbulence`` (unit white noise) and
        ``turbulence/<axis>``; outputs ``<axis>/response``, ``<axis>/command_model``,
        ``<axis>/ucmd`` (actuator command), ``<axis>/actuator`` (position), ``<axis>/actuator_rate``,
        ``strain:<name>`` and every plant output under its own name. States: plant states, then
        the controller's (``<axis>/cm/*``, ``<axis>/delay/*``, ``<axis>/act/*``, ...).
        """
        free = self.initial_gains if gains is None else np.asarray(gains, dtype=float)
        A, B, C, D, outs, _, _ = self._lft_ss(self.gamma(free))
        return LinearModel(A, B, C, D, states=self.sigma.states, inputs=self._ext_in, outputs=outs,
                           units=dict(self.sigma.units), name=f"{self.name} closed loop",
                           metadata={"design": self.name, "gains": self.gain_table.as_dict(free),
                                     "actuator_limits": self.actuator_limits()})

    def closed_loop_matrix(self, gains=None, gradient: bool = False):
        """``A_cl`` and, if asked, ``d A_cl / d free gains`` (shape (n_free, n, n)), exact."""
        free = self.initial_gains if gains is None else np.asarray(gains, dtype=float)
        gamma = self.gamma(free)
        A_cl, _, _, _, _, E, G = self._lft_ss(gamma)
        if not gradient:
            return A_cl, None
        _, _, B2, _, C2, _, _, _, D22, _ = self._ss_parts()
        # d(Gamma E)/d gamma_m = (I - Gamma D22)^-1 e_m e_m^T E
        left = B2 @ np.linalg.inv(np.eye(len(gamma)) - G @ D22)
        right = E @ C2
        dA = np.einsum("im,mj,mk->jik", left, self._W, right, optimize=True)
        return A_cl, dA

    def loop_model(self, kind: str, axis: str, gains=None) -> LinearModel:
        """One analysed path as a state-space ``LinearModel`` (for export and checks).

        ``broken``/``broken_nostruct``: input ``<axis>/injection``, output ``<axis>/L`` (the loop
        transfer, closed loop 1/(1+L)); ``command``: input ``<axis>/stick``, outputs
        ``<axis>/response`` and ``<axis>/command_model``; ``disturbance``: input
        ``<axis>/disturbance``, output ``<axis>/response``; the other kinds as in
        :meth:`DesignAnalysis.response`.
        """
        free = self.initial_gains if gains is None else np.asarray(gains, dtype=float)
        o, i, sign, variant = self._path_io(kind, axis)
        mask = self._variant(kind, axis) if variant in ("broken", "broken_nostruct") else np.ones(len(self._uses))
        A, B, C, D, outs, _, _ = self._lft_ss(mask * self.gamma(free))
        rows = [o]
        names = [f"{axis}/L" if kind.startswith("broken") else self._ext_out[o]]
        if kind == "command":
            rows.append(self._ext_out.index(f"{axis}/command_model"))
            names.append(f"{axis}/command_model")
        meta = {"design": self.name, "path": kind, "axis": axis, "gains": self.gain_table.as_dict(free)}
        if kind.startswith("broken"):
            meta["convention"] = LOOP_CONVENTION
        return LinearModel(A, B[:, [i]], sign * C[rows], sign * D[np.ix_(rows, [i])], states=self.sigma.states,
                           inputs=[self._ext_in[i]], outputs=names, units=dict(self.sigma.units),
                           name=f"{self.name} {kind} {axis}", metadata=meta)

    # ------------------------------------------------------------------ the designed controller
    # (the formatting and the model algebra are in workbench.control.control_law; these methods
    # only hand it the realised blocks, which are private to this class)
    def control_law_signals(self) -> tuple[list[str], list[str]]:
        """Inputs and outputs of :meth:`control_law`.

        Returns
        -------
        (list of str, list of str)
            Inputs ``<axis>/stick`` (in; axes with a command model) then ``y:<plant output>``
            (every measured plant output a feedback entry uses, in file order); outputs
            ``<axis>/ucmd`` (the command into the axis' actuator, the plant input's units).
        """
        sticks = [f"{a}/stick" for a, ax in self._axes.items() if ax.command_model is not None]
        sensors = dict.fromkeys(o for ax in self._axes.values() for e in ax.entries for o in e.weights)
        return sticks + [f"y:{o}" for o in sensors], [f"{a}/ucmd" for a in self._axes]

    def controller_elements(self, gains=None) -> dict:
        """Every realised element of the controller at free gains ``gains`` (default: initial),
        JSON-ready: ``result.json``'s ``controller`` section.

        Per axis (``axes``): stick, actuator input and response weights; the command model
        (gain in response units per in, rad/s, s); the delay of the reference path (s, Pade
        order); the inverse plant (``K``, ``T`` in s, and for a fit its output, range in rad/s
        and cost); the feedforward and summed-feedback notches (rad/s, dampings, depth); every
        feedback entry (signal weights, reference, notches, P / I / D values with the gain
        names they follow, the PI ratio in rad/s); the crossfeeds leaving the axis (value,
        source, the path they act on); the actuator (plant side). Top level: the nacelle loops,
        the law's convention, what it leaves to the plant side, and its inputs and outputs.
        """
        free = self.initial_gains if gains is None else np.asarray(gains, dtype=float)
        gamma, units = self.gamma(free), self.plant.units
        cf_defs = [cf for d in self.definition.axes for cf in d.crossfeeds]   # the order of _crossfeeds
        axes = {}
        for d in self.definition.axes:
            ax = self._axes[d.name]
            act_u, resp_u = units.get(ax.actuator_input), cl.signal_units(ax.response, units)
            fit = d.inverse.fit_output if d.inverse is not None else None
            feedback = [cl.feedback_elements(e.label, fd, e.weights, e.reference, e.notches,
                                             {k: (self._uses[m].gain, gamma[m], p) for k, m, p in e.paths},
                                             cl.unit_ratio(act_u, cl.signal_units(e.weights, units)))
                        for e, fd in zip(ax.entries, d.feedback)]
            crossfeeds = [cl.crossfeed_elements(a, to, cf, self._uses[m].gain, gamma[m],
                                                cl.unit_ratio(units.get(self._axes[to].actuator_input), act_u))
                          for (a, to, m), cf in zip(self._crossfeeds, cf_defs) if a == d.name]
            axes[d.name] = {
                "stick": ax.stick, "actuator_input": ax.actuator_input,
                "response": {k: float(v) for k, v in ax.response.items()}, "crossover_rad_s": ax.crossover,
                "command_model": cl.command_model_elements(ax.command_model, resp_u),
                "delay": cl.delay_elements(ax.delay),
                "inverse": cl.inverse_elements(ax.inverse, d.inverse, units.get(fit) if fit else resp_u, act_u),
                "feedforward_notches": [cl.notch_elements(n) for n in ax.ff_notches],
                "feedback_notches": [cl.notch_elements(n) for n in ax.fb_notches],
                "feedback": feedback, "crossfeeds": crossfeeds, "actuator": cl.actuator_elements(ax.actuator)}
        inputs, outputs = self.control_law_signals()
        return {"convention": cl.LAW_CONVENTION, "not_in_law": cl.NOT_IN_LAW,
                "units": {"frequency": "rad/s", "time": "s", "gain": "actuator units per signal unit"},
                "law_inputs": inputs, "law_outputs": outputs, "axes": axes,
                "nacelles": [cl.nacelle_elements(n, i) for i, n in enumerate(self.definition.nacelles)]}

    def control_law(self, gains=None, sample_rate: float | None = None) -> LinearModel:
        """The control law at free gains ``gains`` (default: initial), continuous or discrete.

        The controller with every gain closed, from each axis' stick and the measured plant
        outputs to each axis' actuator command (:meth:`control_law_signals`); actuators, CETI
        filters, test inputs and nacelle loops are plant side
        (:mod:`workbench.control.control_law`). Closed around :attr:`plant` and the actuators it
        gives :meth:`closed_loop`.

        Parameters
        ----------
        gains : array_like, optional
            Free gains.
        sample_rate : float, optional
            Hz: the Tustin discretisation, block by block, every notch prewarped at its own
            frequency (rad/s) and the axis' other dynamic blocks at its crossover; the sample
            time (s) and prewarp frequencies are in the metadata.

        Returns
        -------
        LinearModel
            States: the controller's (``<axis>/cm/*``, ``<axis>/ref/*``, ``<axis>/delay/*``,
            notches, integrators), without those the law's signals do not reach.
        """
        free = self.initial_gains if gains is None else np.asarray(gains, dtype=float)
        gamma = self.gamma(free)
        gamma[list(self._beta.values())] = 0.0      # the law ends at the actuator command
        inputs, outputs = self.control_law_signals()
        units = {u: "in" for u in inputs if u.endswith("/stick")}
        units.update({u: self.plant.units[u[2:]] for u in inputs if u[2:] in self.plant.units})
        units.update({f"{a}/ucmd": self.plant.units[ax.actuator_input] for a, ax in self._axes.items()
                      if ax.actuator_input in self.plant.units})
        meta = {"design": self.name, "gains": self.gain_table.as_dict(free), "time_domain": "continuous",
                "convention": cl.LAW_CONVENTION, "not_in_law": cl.NOT_IN_LAW}
        controller, prewarp = self.controller, None
        if sample_rate is not None:
            notches = {n.name: n.frequency for ax in self._axes.values()
                       for n in [*ax.ff_notches, *ax.fb_notches, *(m for e in ax.entries for m in e.notches)]}
            axis_of = {b.name: b.name.split("/")[0] for b in self.blocks}
            prewarp = {b.name: notches.get(b.name, getattr(self._axes.get(axis_of[b.name]), "crossover", None))
                       for b in self.blocks if b.n_states}
            blocks = cl.discretise_blocks(self.blocks, sample_rate, prewarp)
            controller = _append_many(blocks, "controller").connect(
                self.connections, inputs=controller.inputs, outputs=controller.outputs,
                name=f"{self.name} controller (discrete)")
        law = cl.close_gains(controller, {u.label: g for u, g in zip(self._uses, gamma)}, inputs, outputs,
                             f"{self.name} control law", units, meta)
        if prewarp is not None:
            kept = {k: w for k, w in prewarp.items() if any(s.startswith(f"{k}/") for s in law.states)}
            law = law.replace(metadata={**meta, **cl.discrete_metadata(sample_rate, kept)})
        return law


def _append_many(models: Sequence[LinearModel], name: str) -> LinearModel:
    """Block-diagonal combination of many models at once (``LinearModel.append`` is pairwise)."""
    A = sla.block_diag(*[m.A for m in models])
    B = sla.block_diag(*[m.B for m in models])
    C = sla.block_diag(*[m.C for m in models])
    D = sla.block_diag(*[m.D for m in models])
    n = sum(m.n_states for m in models)
    nin = sum(m.n_inputs for m in models)
    nout = sum(m.n_outputs for m in models)
    A, B, C, D = (np.asarray(M, dtype=float) for M in (A, B, C, D))
    A, B, C, D = A.reshape(n, n), B.reshape(n, nin), C.reshape(nout, n), D.reshape(nout, nin)
    units = {}
    for m in models:
        units.update(m.units)
    return LinearModel(A, B, C, D, states=sum((list(m.states) for m in models), []),
                       inputs=sum((list(m.inputs) for m in models), []),
                       outputs=sum((list(m.outputs) for m in models), []), units=units, name=name)


# ====================================================================== the Analysis
class DesignAnalysis:
    """A design evaluated at one free-gain vector; implements ``workbench.control.analysis.Analysis``.

    Closed-loop transfers are cached per frequency grid and loop configuration, so asking for
    several paths on one grid costs one ``m x m`` batched inverse per configuration.
    """

    def __init__(self, architecture: Architecture, gains):
        self.architecture = architecture
        self.gain_names = architecture.gain_names
        self.gains = np.array(gains, dtype=float).reshape(-1)
        if self.gains.shape != (len(self.gain_names),):
            raise ArchitectureError(f"expected {len(self.gain_names)} free gains "
                                    f"({', '.join(self.gain_names)}), got {self.gains.size}",
                                    architecture.name)
        self._gamma = architecture.gamma(self.gains)
        self._cache: dict = {}
        self._small_cache: dict = {}

    def with_gains(self, gains) -> "DesignAnalysis":
        """The same design at other free-gain values."""
        return DesignAnalysis(self.architecture, gains)

    def axes(self):
        """Axis names."""
        return self.architecture.axes()

    def _x(self, w, variant, axis):
        key = (w.tobytes(), variant, axis)
        # scan grids and refinement points in separate caches (see Architecture._grid)
        cache = self._cache if len(w) >= Architecture._LARGE_GRID else self._small_cache
        hit = cache.get(key)
        if hit is None:
            arch = self.architecture
            S = arch._grid(w)
            mask = arch._variant(variant, axis)
            gamma = mask * self._gamma
            m = len(gamma)
            X = np.linalg.inv(np.eye(m)[None] - S["S22"] * gamma[None, None, :])
            hit = (S, gamma, X, mask)
            if len(cache) > (64 if cache is self._cache else 512):
                cache.clear()
            cache[key] = hit
        return hit

    def response(self, kind: str, axis: str, w, gradient: bool = False) -> Response:
        """The SISO path ``kind`` of ``axis`` at ``w`` (rad/s); see ``analysis.PATH_KINDS``.

        ``turbulence_strain`` takes a strain output name as ``axis`` (one unit white-noise source
        drives every axis' CETI filter, "turbulence inputs excite all the axes simultaneously",
        Sec. 6.5); ``"<strain>@<axis>"`` selects one axis' channel. ``turbulence_actuator`` gives
        the actuator position (in per unit noise); its rate is ``jw`` times it.
        """
        arch = self.architecture
        w = np.atleast_1d(np.asarray(w, dtype=float))
        o, i, sign, variant = arch._path_io(kind, axis)
        name = f"{kind} {axis}"
        nf = len(self.gain_names)
        if variant == "fixed":
            S = arch._grid(w)
            value = S["S11"][:, o, i].copy()
            return Response(w, value, np.zeros((len(w), nf), dtype=complex) if gradient else None, name)
        S, gamma, X, mask = self._x(w, variant, axis if variant != "full" else None)
        s12g = S["S12"][:, o, :] * gamma[None, :]
        q = (X @ S["S21"][:, :, i, None])[:, :, 0]
        value = sign * (S["S11"][:, o, i] + np.einsum("km,km->k", s12g, q))
        grad = None
        if gradient:
            # P row = S12 (I - Gamma S22)^-1 = S12 + S12 Gamma X S22
            p = S["S12"][:, o, :] + ((s12g[:, None, :] @ X) @ S["S22"])[:, 0, :]
            grad = sign * ((p * q) @ (mask[:, None] * arch._W))
        return Response(w, value, grad, name)

    def closed_loop_matrix(self, gradient: bool = False):
        """Closed-loop ``A`` (n x n) and, if asked, ``dA/dgains`` (n_gains, n, n)."""
        return self.architecture.closed_loop_matrix(self.gains, gradient)

    def closed_loop(self):
        """The closed-loop ``LinearModel`` at these gains."""
        return self.architecture.closed_loop(self.gains)
