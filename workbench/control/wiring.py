"""The wiring of Fig. 6.1: realised blocks connected into the fixed system ``Sigma``.

The architecture (:class:`~workbench.control.architecture.Architecture`) checks a definition
against the plant and realises its blocks per axis (:class:`RealisedAxis`, its
:class:`FeedbackEntry` list) and the gain uses (:class:`GainUse`); :func:`wire` connects them. The
result, an :class:`Interconnection`, is the controller ``Cf`` (every block of every axis, the
gains left open) and ``Sigma`` (``Cf`` closed around the plant), with the names of its external
signals and of its gain ports.

Signal flow of one axis ``a`` (``->`` a connection, ``+`` a sum at the block input)::

    a/stick -> command model a/cm -> inverse a/inv -> feedforward notches -> a/ff
            -> Pade delay a/delay -> reference model a/ref (its d0 is a/command_model)
    a/ff + crossfeeds + structural paths + (rigid-body paths -> feedback notches) = a/ucmd
    a/ucmd -> z:a/beta,  v:a/beta + a/injection -> actuator a/act -> u:<plant input>
    ym:<output> -> entry signal -> entry notches -> error (reference - signal) -> P / I / D
                filters -> z:<use>,  v:<use> -> a/ucmd (structural) or a/rigid (rigid-body)

Port names (``y:``, ``ym:``, ``z:``, ``v:``, ``u:``, ``strain:``) are made by
:class:`~workbench.control.signal_names.SignalKind`. The order in which blocks and connections
are added fixes the order of the states and signals of ``Cf`` and ``Sigma``.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import NamedTuple, Sequence

from workbench.control.analysis import PATH_KINDS
from workbench.control.blocks import (Actuator, CommandModel, InversePlant, Notch, PadeDelay, PIDFeedback,
                                      TurbulenceFilter, static_model, transfer_function_model)
from workbench.control.signal_names import SignalKind
from workbench.errors import ArchitectureError
from workbench.lti.linear_model import LinearModel

# the port kinds by their letters in the LFT (the table of workbench.control.signal_names)
Y, YM, Z, V, U, STRAIN = (SignalKind.PLANT_OUTPUT, SignalKind.MEASURED, SignalKind.GAIN_INPUT,
                          SignalKind.GAIN_OUTPUT, SignalKind.PLANT_INPUT, SignalKind.STRAIN)


# ====================================================================== the realised architecture
@dataclass(frozen=True)
class GainUse:
    """One entry ``gamma_m`` of the diagonal gain matrix: one use of a gain.

    Attributes
    ----------
    label : str
        Names the ports ``z:<label>`` and ``v:<label>`` (``roll/fb0/phi/P``, ``roll/beta``,
        ``roll/cf/yaw``).
    axis : str
        The axis whose loops it is in (a crossfeed: the axis it adds to).
    gain : str or None
        The gain-table name; None for a constant.
    scale : float
        ``gamma = scale * gain value`` (or ``= scale`` for a constant).
    structural : bool
        A path of a structural feedback entry.
    beta : bool
        The loop-break entry of ``axis`` (1 closes the loop at the actuator).
    where : str
        Location in the design file.
    """

    label: str
    axis: str
    gain: str | None
    scale: float
    structural: bool = False
    beta: bool = False
    where: str = ""


@dataclass(frozen=True)
class FeedbackEntry:
    """A realised feedback entry: its signal, reference, notches and P / I / D paths.

    Attributes
    ----------
    label : str
        ``<axis>/fb<i>/<signal>`` or ``<axis>/str<i>/<signal>``.
    weights : dict
        The signal over plant outputs.
    reference : int or None
        Derivative order of the delayed command model it is compared with (None: regulated to 0).
    notches : list of Notch
    paths : list of (str, int)
        ``(kind, gain-use index)``, kind ``"P"``, ``"I"`` or ``"D"``.
    structural : bool
    where : str
    derivative_filter : float
        Time constant of the derivative's filter, s.
    integral_leak : float
        Leak of the integrator, rad/s.
    """

    label: str
    weights: dict
    reference: int | None
    notches: list
    paths: list
    structural: bool
    where: str
    derivative_filter: float
    integral_leak: float

    def path_filter(self, kind: str) -> tuple[list[float], list[float]]:
        """The unit-gain filter of path ``kind`` (:meth:`PIDFeedback.path_filter`)."""
        return PIDFeedback.path_filter(kind, self.derivative_filter, self.integral_leak)

    def filter_parameter(self, kind: str) -> float:
        """The integrator's leak (rad/s) for ``I``, the derivative's filter time constant (s) else."""
        return self.integral_leak if kind == "I" else self.derivative_filter


@dataclass
class RealisedAxis:
    """The realised blocks of one axis (canonical names ``<axis>/cm``, ``<axis>/inv``, ...).

    Attributes
    ----------
    name, stick, actuator_input : str
        Axis, pilot input, the plant input it drives.
    actuator : Actuator or None
        None: an ideal actuator.
    response : dict
        The controlled response over plant outputs.
    command_model, delay, inverse : CommandModel, PadeDelay, InversePlant or None
    ff_notches, fb_notches : list of Notch
        On the feedforward and on the summed rigid-body feedback.
    entries : list of FeedbackEntry
    disturbance : dict
        Plant outputs the output disturbance is added to, with weights.
    turbulence : TurbulenceFilter or None
    where : str
    crossover : float or None
        Design crossover, rad/s.
    """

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


class Crossfeed(NamedTuple):
    """A realised crossfeed: ``source``'s feedforward times gain use ``use`` into ``target``."""

    source: str
    target: str
    use: int


class Path(NamedTuple):
    """Where an analysed path is in ``Sigma``'s external signals.

    ``output``/``input`` index :attr:`Interconnection.outputs` / :attr:`Interconnection.inputs`;
    ``sign`` multiplies the transfer (-1 for a broken loop, negative-feedback convention);
    ``loops`` is the loop configuration: ``"full"`` (every gain closed), ``"broken"``,
    ``"broken_nostruct"`` (the axis' break, and the structural paths, open) or ``"fixed"`` (the
    path passes no gain).
    """

    output: int
    input: int
    sign: float
    loops: str


# ====================================================================== the result
def connect_blocks(blocks: Sequence[LinearModel], connections: Sequence[tuple], inputs: Sequence[str],
                   outputs: Sequence[str], name: str) -> LinearModel:
    """The blocks side by side (:meth:`LinearModel.append`), then ``connections`` closed.

    Parameters
    ----------
    blocks : sequence of LinearModel
    connections : sequence of (str, str, float)
        ``(output, input, gain)``, as :meth:`LinearModel.connect`.
    inputs, outputs : sequence of str
        External signals kept.
    name : str
    """
    return blocks[0].append(*blocks[1:]).connect(connections, inputs=list(inputs),
                                                               outputs=list(outputs), name=name)


@dataclass(frozen=True)
class Interconnection:
    """The fixed system of the architecture: every block wired, the gains left open.

    Attributes
    ----------
    blocks, connections : tuple
        The block models and ``(output, input, gain)`` connections of ``Cf`` (kept so that an
        independent tool can rebuild the same wiring).
    inputs, outputs : tuple of str
        External signals: ``turbulence``, per axis ``<a>/stick``, ``<a>/disturbance``,
        ``<a>/injection`` (and ``turbulence/<a>``); per axis ``<a>/ucmd``, ``<a>/actuator_rate``
        (with an actuator), ``<a>/actuator``, ``<a>/response``, ``<a>/command_model``, then
        ``strain:<s>``.
    gain_inputs, gain_outputs : tuple of str
        ``z:<use>`` and ``v:<use>`` of every gain use, in gain-use order.
    measured : tuple of str
        Plant outputs the controller reads (``y:<output>``).
    driven : tuple of str
        Plant inputs it drives (``u:<input>``).
    controller : LinearModel
        ``Cf``: inputs ``inputs + gain_outputs + y:measured``, outputs ``outputs + gain_inputs +
        u:driven``.
    sigma : LinearModel
        ``Cf`` closed around the plant: inputs ``inputs + gain_outputs``, outputs ``outputs +
        gain_inputs`` and every plant output.
    plant_part : LinearModel
        The plant from ``driven`` to ``measured``.
    strains : tuple of str
        Strain outputs analysed for turbulence.
    command_axes, turbulence_axes : tuple of str
        Axes with a command model, with a turbulence filter.
    name : str
    """

    blocks: tuple
    connections: tuple
    inputs: tuple
    outputs: tuple
    gain_inputs: tuple
    gain_outputs: tuple
    measured: tuple
    driven: tuple
    controller: LinearModel
    sigma: LinearModel
    plant_part: LinearModel
    strains: tuple
    axes: tuple
    command_axes: tuple
    turbulence_axes: tuple
    name: str

    def path(self, kind: str, axis: str) -> Path:
        """Where path ``kind`` of ``axis`` is (``analysis.PATH_KINDS``; for ``turbulence_strain``
        ``axis`` is a strain output, ``"<strain>@<axis>"`` one axis' turbulence channel).

        Raises
        ------
        ArchitectureError
            Unknown kind, axis or strain; a path the design lacks (no command model, no
            turbulence filters).
        """
        out, inp = self.outputs.index, self.inputs.index
        if kind == "turbulence_strain":
            strain, _, chan = axis.partition("@")
            if strain not in self.strains:
                raise ArchitectureError(f"no strain output {strain!r} for turbulence_strain (strain "
                                        f"outputs: {', '.join(self.strains) or 'none'})", self.name)
            src = "turbulence" if not chan else f"turbulence/{chan}"
            if src not in self.inputs:
                raise ArchitectureError(f"axis {chan!r} has no turbulence filter", self.name)
            self._require_turbulence()
            return Path(out(STRAIN.of(strain)), inp(src), 1.0, "full")
        if axis not in self.axes:
            raise ArchitectureError(f"unknown axis {axis!r} (axes: {', '.join(self.axes)})", self.name)
        if kind in ("broken", "broken_nostruct"):
            return Path(out(f"{axis}/ucmd"), inp(f"{axis}/injection"), -1.0, kind)
        if kind == "command":
            return Path(out(f"{axis}/response"), inp(f"{axis}/stick"), 1.0, "full")
        if kind == "command_model":
            if axis not in self.command_axes:
                raise ArchitectureError(f"axis {axis!r} has no command model", self.name)
            return Path(out(f"{axis}/command_model"), inp(f"{axis}/stick"), 1.0, "fixed")
        if kind == "disturbance":
            return Path(out(f"{axis}/response"), inp(f"{axis}/disturbance"), 1.0, "full")
        if kind == "turbulence_actuator":
            self._require_turbulence()
            return Path(out(f"{axis}/actuator"), inp("turbulence"), 1.0, "full")
        if kind == "actuator_command":
            return Path(out(f"{axis}/actuator"), inp(f"{axis}/stick"), 1.0, "full")
        raise ArchitectureError(f"unknown path kind {kind!r} (kinds: {', '.join(PATH_KINDS)})", self.name)

    def _require_turbulence(self):
        if not self.turbulence_axes:
            raise ArchitectureError("the design has no turbulence filters (architecture.turbulence)", self.name)


# ====================================================================== the wiring, step by step
def wire(plant: LinearModel, axes: Sequence[RealisedAxis], uses: Sequence[GainUse],
         crossfeeds: Sequence[Crossfeed], strains: Sequence[str], name: str) -> Interconnection:
    """Connect the realised blocks of every axis into ``Cf`` and ``Sigma``.

    Parameters
    ----------
    plant : LinearModel
        The plant the axes see (nacelle loops closed).
    axes : sequence of RealisedAxis
        In file order.
    uses : sequence of GainUse
        Every gain use; the entries' paths, the crossfeeds and the breaks index it.
    crossfeeds : sequence of Crossfeed
    strains : sequence of str
        Plant outputs analysed for turbulence.
    name : str
        Design name.
    """
    w = _Wiring(uses)
    measured = _measured_outputs(axes, strains)
    w.plant_outputs(measured)
    w.external_input("turbulence")
    for ax in axes:
        w.axis(ax)
    for cf in crossfeeds:
        w.crossfeed(cf)
    for s in strains:
        w.strain(s)
    return w.assemble(plant, measured, [ax.actuator_input for ax in axes], strains, axes, name)


def _measured_outputs(axes: Sequence[RealisedAxis], strains: Sequence[str]) -> list[str]:
    """Plant outputs the controller reads, first use first: responses, disturbances, feedback
    signals (axis by axis), then the strains."""
    used = {}
    for ax in axes:
        used.update(dict.fromkeys(ax.response))
        used.update(dict.fromkeys(ax.disturbance))
        for e in ax.entries:
            used.update(dict.fromkeys(e.weights))
    used.update(dict.fromkeys(strains))
    return list(used)


class _Wiring:
    """Collects blocks, connections and external signals in the order the steps add them."""

    def __init__(self, uses: Sequence[GainUse]):
        self.uses = uses
        self.blocks: list[LinearModel] = []
        self.connections: list[tuple] = []
        self.inputs: list[str] = []
        self.outputs: list[str] = []

    # ------------------------------------------------------------------ primitives
    def junction(self, inp: str, out: str, name: str):
        """A unit block: a named point where connections sum."""
        self.blocks.append(static_model([[1.0]], [inp], [out], name))

    def connect(self, *connections: tuple):
        """Add ``(output, input)`` (unit gain) or ``(output, input, gain)`` connections."""
        self.connections += [c if len(c) == 3 else (*c, 1.0) for c in connections]

    def external_input(self, signal: str):
        """An external input, through a junction whose output is ``<signal>/sig``."""
        self.junction(signal, f"{signal}/sig", signal)
        self.inputs.append(signal)

    def notch_chain(self, source: str, notches: Sequence[Notch]) -> str:
        """``source`` through ``notches`` in series; returns the signal after the last one."""
        for n in notches:
            self.blocks.append(n.model())
            self.connect((source, f"{n.name}/in"))
            source = f"{n.name}/out"
        return source

    def weighted_sum(self, weights: dict, out: str, name: str):
        """``out = sum weight * ym:<output>``: a response or a feedback entry's signal."""
        ws = list(weights.items())
        self.blocks.append(static_model([[w for _, w in ws]], [f"{name}/{o}" for o, _ in ws], [out], name))
        self.connect(*[(YM.of(o), f"{name}/{o}") for o, _ in ws])

    def gain_port(self, use: int, source: str, target: str):
        """The open gain of use ``use`` on a plain signal: ``source -> z:<label>`` through a
        junction, ``v:<label> -> target``."""
        label = self.uses[use].label
        self.junction(f"{label}/zin", Z.of(label), f"{label}/z")
        self.connect((source, f"{label}/zin"))
        self.gain_output(label, target)

    def gain_output(self, label: str, target: str):
        """``v:<label>``, the product of gain use ``label``, added to ``target``."""
        self.junction(V.of(label), f"{V.of(label)}/sig", V.of(label))
        self.connect((f"{V.of(label)}/sig", target))

    # ------------------------------------------------------------------ steps
    def plant_outputs(self, measured: Sequence[str]):
        """``y:<o>`` in, ``ym:<o>`` the measured signal (output disturbances add at ``ym:<o>/in``)."""
        for o in measured:
            self.junction(Y.of(o), f"{Y.of(o)}/sig", Y.of(o))
            self.junction(f"{YM.of(o)}/in", YM.of(o), YM.of(o))
            self.connect((f"{Y.of(o)}/sig", f"{YM.of(o)}/in"))

    def axis(self, ax: RealisedAxis):
        """Every block of one axis, in the order the states of ``Cf`` list them."""
        a = ax.name
        loop_break = next(u.label for u in self.uses if u.beta and u.axis == a)
        for signal in ("stick", "disturbance", "injection"):
            self.external_input(f"{a}/{signal}")
        self.connect(*[(f"{a}/disturbance/sig", f"{YM.of(o)}/in", wgt) for o, wgt in ax.disturbance.items()])
        self.command_path(ax)
        self.feedforward(ax)
        self.actuator_command(ax)
        self.loop_break_and_actuator(ax, loop_break)
        self.weighted_sum(ax.response, f"{a}/response", f"{a}/resp")
        self.outputs += [f"{a}/response", f"{a}/command_model"]
        for e in ax.entries:
            self.feedback_entry(a, e)
        self.gain_output(loop_break, f"{a}/actin/in")

    def command_path(self, ax: RealisedAxis):
        """The command model (feedforward) and its delayed copy ``<a>/ref`` (the references;
        its ``d0`` is the ``command_model`` output)."""
        a = ax.name
        self.junction(f"{a}/cmout/in", f"{a}/command_model", f"{a}/cmout")
        if ax.command_model is None:
            return
        cm = ax.command_model
        ref = CommandModel(cm.order, cm.gain, cm.natural_frequency, cm.damping, cm.time_constant, name=f"{a}/ref")
        self.blocks += [cm.model(), ref.model(), ax.delay.model()]
        self.connect((f"{a}/stick/sig", f"{a}/cm/stick"), (f"{a}/stick/sig", f"{a}/delay/in"),
                     (f"{a}/delay/out", f"{a}/ref/stick"), (f"{a}/ref/d0", f"{a}/cmout/in"))

    def feedforward(self, ax: RealisedAxis):
        """``<a>/ff``: the inverse plant of the command model through the feedforward notches."""
        a = ax.name
        self.junction(f"{a}/ff/in", f"{a}/ff", f"{a}/ff")
        if ax.inverse is None:
            return
        self.blocks.append(ax.inverse.model())
        k = ax.inverse.order
        self.connect((f"{a}/cm/d{k}", f"{a}/inv/q"), (f"{a}/cm/d{k + 1}", f"{a}/inv/q_dot"))
        self.connect((self.notch_chain(f"{a}/inv/out", ax.ff_notches), f"{a}/ff/in"))

    def actuator_command(self, ax: RealisedAxis):
        """``<a>/ucmd`` = feedforward + crossfeeds + structural + (rigid-body -> feedback notches)."""
        a = ax.name
        self.junction(f"{a}/ucmd/in", f"{a}/ucmd", f"{a}/ucmd")
        self.junction(f"{a}/rigid/in", f"{a}/rigid", f"{a}/rigid")
        self.outputs.append(f"{a}/ucmd")
        if ax.inverse is not None:
            self.connect((f"{a}/ff", f"{a}/ucmd/in"))
        self.connect((self.notch_chain(f"{a}/rigid", ax.fb_notches), f"{a}/ucmd/in"))

    def loop_break_and_actuator(self, ax: RealisedAxis, loop_break: str):
        """The break (gain use ``loop_break``): ``<a>/ucmd -> z:<break>``, ``v:<break> +
        <a>/injection -> <a>/actin``; the actuator, its position and rate outputs, the turbulence
        filter and ``u:<plant input>``."""
        a = ax.name
        self.junction(f"{a}/zbeta/in", Z.of(loop_break), f"{a}/zbeta")
        self.connect((f"{a}/ucmd", f"{a}/zbeta/in"))
        self.junction(f"{a}/actin/in", f"{a}/actin", f"{a}/actin")
        self.connect((f"{a}/injection/sig", f"{a}/actin/in"))
        if ax.actuator is not None:
            self.blocks.append(ax.actuator.model())
            self.connect((f"{a}/actin", f"{a}/act/cmd"))
            position = f"{a}/act/pos"
            self.junction(f"{a}/actrate/in", f"{a}/actuator_rate", f"{a}/actrate")
            self.connect((f"{a}/act/rate", f"{a}/actrate/in"))
            self.outputs.append(f"{a}/actuator_rate")
        else:
            position = f"{a}/actin"
        self.junction(f"{a}/actpos/in", f"{a}/actuator", f"{a}/actpos")
        self.connect((position, f"{a}/actpos/in"))
        self.outputs.append(f"{a}/actuator")
        drive = U.of(ax.actuator_input)
        self.junction(f"{drive}/in", drive, drive)
        self.connect((position, f"{drive}/in"))
        if ax.turbulence is not None:
            # one unit noise drives every axis' filter, and each axis has its own channel too
            self.blocks.append(ax.turbulence.model())
            self.junction(f"turbulence/{a}", f"turbulence/{a}/sig", f"turbulence/{a}")
            self.inputs.append(f"turbulence/{a}")
            self.connect(("turbulence/sig", f"{a}/ceti/in"), (f"turbulence/{a}/sig", f"{a}/ceti/in"),
                         (f"{a}/ceti/out", f"{drive}/in"))

    def feedback_entry(self, a: str, e: FeedbackEntry):
        """Signal -> entry notches -> error (reference - signal) -> one filter per path ->
        ``z:<use>``; ``v:<use>`` adds to ``<a>/ucmd`` (structural) or ``<a>/rigid``."""
        self.weighted_sum(e.weights, f"{e.label}/meas", f"{e.label}/meas")
        notched = self.notch_chain(f"{e.label}/meas", e.notches)
        self.junction(f"{e.label}/err/in", f"{e.label}/err", f"{e.label}/err")
        self.connect((notched, f"{e.label}/err/in", -1.0))
        if e.reference is not None:
            self.connect((f"{a}/ref/d{e.reference}", f"{e.label}/err/in"))
        for kind, use in e.paths:
            label = self.uses[use].label
            self.blocks.append(transfer_function_model(*e.path_filter(kind), f"{label}/f/in", Z.of(label),
                                                       f"{label}/f"))
            self.connect((f"{e.label}/err", f"{label}/f/in"))
            self.gain_output(label, f"{a}/ucmd/in" if e.structural else f"{a}/rigid/in")

    def crossfeed(self, cf: Crossfeed):
        """``source``'s feedforward through the crossfeed gain into ``target``'s actuator command."""
        self.gain_port(cf.use, f"{cf.source}/ff", f"{cf.target}/ucmd/in")

    def strain(self, s: str):
        """``strain:<s>``, the plant's strain output as an external output."""
        self.junction(f"{STRAIN.of(s)}/in", STRAIN.of(s), STRAIN.of(s))
        self.connect((f"{Y.of(s)}/sig", f"{STRAIN.of(s)}/in"))
        self.outputs.append(STRAIN.of(s))

    # ------------------------------------------------------------------ result
    def assemble(self, plant: LinearModel, measured: Sequence[str], driven: Sequence[str],
                 strains: Sequence[str], axes: Sequence[RealisedAxis], name: str) -> Interconnection:
        """``Cf`` from the collected blocks, and ``Sigma``: ``Cf`` closed around the plant."""
        v = [V.of(u.label) for u in self.uses]
        z = [Z.of(u.label) for u in self.uses]
        y_in, u_out = [Y.of(o) for o in measured], [U.of(i) for i in driven]
        controller = connect_blocks(self.blocks, self.connections, self.inputs + v + y_in,
                                    self.outputs + z + u_out, f"{name} controller")
        sigma = plant.append(controller, name=name).connect(
            [(o, Y.of(o), 1.0) for o in measured] + [(U.of(i), i, 1.0) for i in driven],
            inputs=self.inputs + v, outputs=self.outputs + z + list(plant.outputs), name=name)
        return Interconnection(
            blocks=tuple(self.blocks), connections=tuple(self.connections), inputs=tuple(self.inputs),
            outputs=tuple(self.outputs), gain_inputs=tuple(z), gain_outputs=tuple(v), measured=tuple(measured),
            driven=tuple(driven), controller=controller, sigma=sigma,
            plant_part=plant.select(inputs=list(driven), outputs=list(measured)), strains=tuple(strains),
            axes=tuple(ax.name for ax in axes),
            command_axes=tuple(ax.name for ax in axes if ax.command_model is not None),
            turbulence_axes=tuple(ax.name for ax in axes if ax.turbulence is not None), name=name)


__all__ = ["GainUse", "FeedbackEntry", "RealisedAxis", "Crossfeed", "Path", "Interconnection", "connect_blocks",
           "wire"]
