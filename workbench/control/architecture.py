"""The model-following architecture of Fig. 6.1 over one plant, as fast functions of the gains.

An :class:`Architecture` takes a plant, a typed
:class:`~workbench.control.architecture_definition.ArchitectureDefinition` and a
:class:`~workbench.control.gains.GainTable` (a design file's ``architecture:`` and ``gains:``
sections, read by the design stage, :mod:`workbench.design.architecture_file`, which documents
the YAML), and

1. checks the definition against the plant and realises its blocks, at the locations the
   definitions carry (this module: signal names, fitted inverses and crossfeeds, the nacelle
   loops closed around the plant, every use of a gain);
2. wires them into one fixed system ``Sigma`` whose only open connections are the gains
   (:mod:`workbench.control.wiring`);
3. evaluates the closed loop as a linear fractional transformation of ``Sigma`` over the gains,
   with exact gradients (:mod:`workbench.control.closed_loop`, which states the maths), in the
   frequency domain (:meth:`Architecture.evaluate`, the specs' ``Analysis``) and in state
   space (:meth:`Architecture.closed_loop`, :meth:`Architecture.closed_loop_matrix`).

It also gives the designed controller out (:meth:`Architecture.controller_elements`,
:meth:`Architecture.control_law`; the logic is in :mod:`workbench.control.control_law`).
"""
from __future__ import annotations

from dataclasses import replace
from types import MappingProxyType
from typing import Mapping, Sequence

import numpy as np

from workbench.control import control_law as cl
from workbench.control.architecture_definition import (ArchitectureDefinition, AxisDefinition,
                                                       FeedbackDefinition, NacelleDefinition, SignalRef)
from workbench.control.blocks import CommandModel, InversePlant, PadeDelay
from workbench.control.closed_loop import DesignAnalysis, GainLFT
from workbench.control.gains import GainTable
from workbench.control.plant_fits import crossfeed_gain, fit_inverse_plant
from workbench.control.signal_names import SignalKind
from workbench.control.wiring import (Crossfeed, FeedbackEntry, GainUse, Interconnection, RealisedAxis,
                                      connect_blocks, wire)
from workbench.errors import ArchitectureError, ConfigError
from workbench.lti.linear_model import LinearModel

#: Broken-loop convention recorded in exported loop files.
LOOP_CONVENTION = ("L is the loop transfer from the signal injected at the actuator input to the "
                   "actuator command returning to the break, sign-inverted: the closed loop is "
                   "1/(1+L) (negative feedback); all other loops closed")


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
        self._realise(definition)
        #: The wired system ``Sigma`` and its signal names (:mod:`workbench.control.wiring`).
        self.interconnection: Interconnection = wire(self.plant, list(self._axes.values()), self._uses,
                                                     self._crossfeeds, self._strains, name)
        #: The closed loop as a function of the gain uses (:mod:`workbench.control.closed_loop`).
        self.lft = GainLFT(self.interconnection, self._uses, gains, name)
        self.lft.check_algebraic_loops(self.algebraic_loops, {a: ax.where for a, ax in self._axes.items()})

    # ------------------------------------------------------------------ public facts
    @property
    def sigma(self) -> LinearModel:
        """``Sigma``: plant and controller, open at the gains (:class:`Interconnection`)."""
        return self.interconnection.sigma

    @property
    def controller(self) -> LinearModel:
        """``Cf``: every block of the controller wired, open at the gains and at the plant."""
        return self.interconnection.controller

    @property
    def blocks(self) -> tuple[LinearModel, ...]:
        """The block models ``Cf`` is wired from (an independent tool can rebuild the wiring)."""
        return self.interconnection.blocks

    @property
    def connections(self) -> tuple[tuple[str, str, float], ...]:
        """``Cf``'s connections ``(output, input, gain)`` between :attr:`blocks`."""
        return self.interconnection.connections

    @property
    def gain_uses(self) -> tuple[GainUse, ...]:
        """Every use of a gain: the diagonal of the LFT's ``Gamma``, in port order."""
        return tuple(self._uses)

    @property
    def realised_axes(self) -> Mapping[str, RealisedAxis]:
        """The realised blocks of each axis, in file order."""
        return MappingProxyType(self._axes)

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

    def evaluate(self, gains=None) -> DesignAnalysis:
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
        the wiring, :func:`workbench.control.wiring.wire`, refers to them)."""
        self._used_gains: set[str] = set()
        self.algebraic_loops = d.algebraic_loops
        self.delay_order = d.delay_order
        if not d.axes:
            raise ConfigError("an architecture needs at least one axis", d.where)
        # nacelle loops are closed around the plant first: their gains are fixed (Sec. 6.2.1)
        self.plant = self._close_nacelles(self.bare_plant, d.nacelles)
        self._signals = {sd.name: self._combination(sd.weights, sd.weight_where, sd.where) for sd in d.signals}
        self._axes: dict[str, RealisedAxis] = {}
        self._uses: list[GainUse] = []
        self._crossfeeds: list[Crossfeed] = []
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

    def _axis(self, ax: AxisDefinition) -> RealisedAxis:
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
        axis = RealisedAxis(a, ax.stick, ax.actuator_input, actuator, response, cm, delay, self._inverse(ax, cm),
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
        self._uses.append(GainUse(f"{a}/beta", a, None, 1.0, beta=True, where=axis.where))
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

    def _entry(self, axis: RealisedAxis, e: FeedbackDefinition, i: int) -> FeedbackEntry:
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
        notches = [replace(n, name=f"{label}/n{j}") for j, n in enumerate(e.notches)]
        return FeedbackEntry(label, weights, ref, notches, paths, e.structural, e.where, e.derivative_filter,
                             e.integral_leak)

    def _add_use(self, label, axis, gain, scale, structural, loc) -> int:
        self._uses.append(GainUse(label, axis, gain, scale, structural=structural, where=loc))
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
        self._uses.append(GainUse(f"{ax.name}/cf/{cf.to}", cf.to, g, sc, where=cf.where))
        self._crossfeeds.append(Crossfeed(ax.name, cf.to, len(self._uses) - 1))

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

    # ------------------------------------------------------------------ evaluation
    def gamma(self, free) -> np.ndarray:
        """Diagonal gain-use entries at free gains ``free`` (:attr:`gain_uses` order)."""
        return self.lft.gamma(free)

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
        A, B, C, D, outs, _, _ = self.lft.state_space(self.gamma(free))
        return LinearModel(A, B, C, D, states=self.sigma.states, inputs=self.interconnection.inputs,
                           outputs=outs, units=dict(self.sigma.units), name=f"{self.name} closed loop",
                           metadata={"design": self.name, "gains": self.gain_table.as_dict(free),
                                     "actuator_limits": self.actuator_limits()})

    def closed_loop_matrix(self, gains=None, gradient: bool = False):
        """``A_cl`` and, if asked, ``d A_cl / d free gains`` (shape (n_free, n, n)), exact."""
        return self.lft.closed_loop_matrix(self.initial_gains if gains is None else np.asarray(gains, dtype=float),
                                           gradient)

    def loop_model(self, kind: str, axis: str, gains=None) -> LinearModel:
        """One analysed path as a state-space ``LinearModel`` (for export and checks).

        ``broken``/``broken_nostruct``: input ``<axis>/injection``, output ``<axis>/L`` (the loop
        transfer, closed loop 1/(1+L)); ``command``: input ``<axis>/stick``, outputs
        ``<axis>/response`` and ``<axis>/command_model``; ``disturbance``: input
        ``<axis>/disturbance``, output ``<axis>/response``; the other kinds as in
        :meth:`DesignAnalysis.response`.
        """
        free = self.initial_gains if gains is None else np.asarray(gains, dtype=float)
        ic = self.interconnection
        o, i, sign, loops = ic.path(kind, axis)
        A, B, C, D, outs, _, _ = self.lft.state_space(self.lft.loop_mask(loops, axis) * self.gamma(free))
        rows = [o]
        names = [f"{axis}/L" if kind.startswith("broken") else ic.outputs[o]]
        if kind == "command":
            rows.append(ic.outputs.index(f"{axis}/command_model"))
            names.append(f"{axis}/command_model")
        meta = {"design": self.name, "path": kind, "axis": axis, "gains": self.gain_table.as_dict(free)}
        if kind.startswith("broken"):
            meta["convention"] = LOOP_CONVENTION
        return LinearModel(A, B[:, [i]], sign * C[rows], sign * D[np.ix_(rows, [i])], states=self.sigma.states,
                           inputs=[ic.inputs[i]], outputs=names, units=dict(self.sigma.units),
                           name=f"{self.name} {kind} {axis}", metadata=meta)

    # ------------------------------------------------------------------ the designed controller
    # (the formatting and the model algebra are in workbench.control.control_law; these methods
    # hand it the realised blocks and the gain uses' values)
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
        return sticks + [SignalKind.PLANT_OUTPUT.of(o) for o in sensors], [f"{a}/ucmd" for a in self._axes]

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
                                             {k: (self._uses[m].gain, gamma[m], e.filter_parameter(k))
                                              for k, m in e.paths},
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
        gamma[list(self.lft.break_use.values())] = 0.0      # the law ends at the actuator command
        inputs, outputs = self.control_law_signals()
        units = {u: "in" for u in inputs if u.endswith("/stick")}
        sensors = {u: SignalKind.parse(u) for u in inputs}
        units.update({u: self.plant.units[p[1]] for u, p in sensors.items()
                      if p is not None and p[0] is SignalKind.PLANT_OUTPUT and p[1] in self.plant.units})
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
            controller = connect_blocks(blocks, self.connections, controller.inputs, controller.outputs,
                                        f"{self.name} controller (discrete)")
        law = cl.close_gains(controller, {u.label: g for u, g in zip(self._uses, gamma)}, inputs, outputs,
                             f"{self.name} control law", units, meta)
        if prewarp is not None:
            kept = {k: w for k, w in prewarp.items() if any(s.startswith(f"{k}/") for s in law.states)}
            law = law.replace(metadata={**meta, **cl.discrete_metadata(sample_rate, kept)})
        return law


__all__ = ["LOOP_CONVENTION", "Architecture"]
