"""What a model-following architecture is made of, as frozen, typed objects (Fig. 6.1).

:class:`~workbench.control.architecture.Architecture` wires an :class:`ArchitectureDefinition`
around a plant. The design stage builds the definition from a design file's ``architecture:``
section (every object carries the file:line of its YAML, so errors that need the plant, such as
an unknown output, still point at the field); a Python user builds it directly::

    from workbench.control import (ArchitectureDefinition, AxisDefinition, FeedbackDefinition,
                                   SignalRef, acah_command_model)
    roll = AxisDefinition(name="roll", stick="dlat", actuator_input="dlat",
                          response=SignalRef("phi"), command_model=acah_command_model("lateral"),
                          delay=0.02, feedback=(FeedbackDefinition(SignalRef("phi"), proportional="K_phi"),))
    definition = ArchitectureDefinition(axes=(roll,))

Blocks that need no plant (actuators, command models, notches, the nacelle controller, CETI
filters) are the :mod:`workbench.control.blocks` objects themselves; what needs the plant (an
inverse or crossfeed fitted to the bare airframe, the weights of signals over its outputs) is
described here and realised by the architecture. Units: rad/s for frequencies, s for times;
gains in actuator units per signal unit.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Mapping, Union

from workbench.control.blocks import Actuator, CommandModel, NacelleController, Notch, TurbulenceFilter
from workbench.errors import ConfigError

#: A gain field: the name of a gain of the gain table, or a fixed number.
GainRef = Union[str, float]
#: How algebraic loops (a feedback path with no dynamics around an ideal actuator) are treated.
ALGEBRAIC_LOOP_OPTIONS = ("error", "solve")


@dataclass(frozen=True)
class SignalRef:
    """A feedback or response signal: a plant output, a derived signal, or an inline combination.

    Parameters
    ----------
    name : str, optional
        A plant output or a signal of :attr:`ArchitectureDefinition.signals`.
    weights : mapping of str to float, optional
        Instead of ``name``: ``{plant output: weight}`` (signal units per output unit).
    where : str
        Location, for messages.
    weight_where : mapping of str to str
        Location of each weight (an unknown output is reported there).
    """

    name: str | None = None
    weights: Mapping[str, float] | None = None
    where: str = "<architecture>"
    weight_where: Mapping[str, str] = field(default_factory=dict)

    def __post_init__(self):
        if (self.name is None) == (self.weights is None):
            raise ConfigError("a signal is a name or a combination {output: weight}, not both", self.where)

    @property
    def label(self) -> str:
        """The name, or ``"combination"`` for an inline combination."""
        return self.name if self.name is not None else "combination"


@dataclass(frozen=True)
class SignalDefinition:
    """A derived feedback signal: a combination of plant outputs (Eqn 6.6's modal acceleration).

    Parameters
    ----------
    name : str
    weights : mapping of str to float
        ``{plant output: weight}``.
    where : str
    weight_where : mapping of str to str
    """

    name: str
    weights: Mapping[str, float]
    where: str = "<architecture>"
    weight_where: Mapping[str, str] = field(default_factory=dict)


@dataclass(frozen=True)
class FeedbackDefinition:
    """One feedback entry: a signal and its proportional, integral and derivative paths.

    Parameters
    ----------
    signal : SignalRef
    proportional, integral, derivative : GainRef, optional
        Gain names or numbers; at least one is given.
    integral_ratio : float, optional
        Integral gain as ``ratio x proportional`` (rad/s; ``pi_ratio`` of structural PI, Eqn 6.7).
    derivative_filter : float
        Time constant of the derivative's first-order filter, s.
    reference : int, optional
        Derivative order of the (delayed) command-model output the signal is compared with
        (0: the command, 1: its rate); ``None`` regulates to zero. Structural entries have none.
    notches : tuple of Notch
        In series with this entry's paths.
    integral_leak : float
        Leak of the integrator ``1/(s + leak)``, rad/s (0: a pure integrator).
    structural : bool
        A structural-feedback entry (gains reported and varied as such).
    where : str
        Location of the entry.
    field_where : mapping of str to str
        Location of each gain field (``"proportional"``, ...).
    """

    signal: SignalRef
    proportional: GainRef | None = None
    integral: GainRef | None = None
    integral_ratio: float | None = None
    derivative: GainRef | None = None
    derivative_filter: float = 0.01
    reference: int | None = 0
    notches: tuple[Notch, ...] = ()
    integral_leak: float = 0.0
    structural: bool = False
    where: str = "<architecture>"
    field_where: Mapping[str, str] = field(default_factory=dict)

    def at(self, key: str) -> str:
        """Location of field ``key`` (the entry's own where not given)."""
        return self.field_where.get(key, self.where)


@dataclass(frozen=True)
class InverseDefinition:
    """The axis' inverse plant (Sec. 6.1.4): given, or fitted to the bare airframe.

    Parameters
    ----------
    order : int
        Command-model derivatives the inverse uses (0 or 1 for a second-order command model).
    fit_output : str, optional
        Fit ``K/(T s + 1)`` to the plant's ``fit_output`` per actuator over ``fit_range``.
    fit_range : (float, float)
        Fit frequencies, rad/s.
    gain, time_constant : float, optional
        A given inverse (``fit_output`` None): ``K`` (response units per actuator unit), ``T`` (s).
    where : str
    """

    order: int
    fit_output: str | None = None
    fit_range: tuple[float, float] = (1.0, 10.0)
    gain: float | None = None
    time_constant: float | None = None
    where: str = "<architecture>"


@dataclass(frozen=True)
class CrossfeedDefinition:
    """A mixer crossfeed from this axis' feedforward to another axis' actuator (Eqn 6.5).

    Parameters
    ----------
    to : str
        The axis whose actuator it drives.
    gain : GainRef, optional
        A gain name or number; ``None`` fits it from the bare-airframe coupling ratio of
        ``output`` over ``fit_range``.
    output : str, optional
        The off-axis plant output of the fit.
    fit_range : (float, float)
        rad/s.
    where : str
    """

    to: str
    gain: GainRef | None = None
    output: str | None = None
    fit_range: tuple[float, float] = (0.5, 5.0)
    where: str = "<architecture>"


@dataclass(frozen=True)
class AxisDefinition:
    """One controlled axis: command model, feedforward, feedback and structural loops.

    Parameters
    ----------
    name : str
        ``roll``, ``yaw``, ``pitch``, ``heave``, ...
    stick : str
        Name of the pilot input (in).
    actuator_input : str
        The plant input the axis drives.
    response : SignalRef
        The controlled response.
    actuator : Actuator, optional
        The axis' actuator; ``None`` is ideal.
    crossover : float, optional
        Expected crossover, rad/s.
    command_model : CommandModel, optional
        ``None``: a regulator axis (no stick path).
    delay : float
        Equivalent delay of the command path, s (the design file's ``auto`` is the actuator's
        ``2 zeta / wn``).
    inverse : InverseDefinition, optional
    feedforward_notches, feedback_notches : tuple of Notch
        On the feedforward, and on the summed rigid-body feedback (Fig. 6.4).
    crossfeeds : tuple of CrossfeedDefinition
    feedback : tuple of FeedbackDefinition
        Rigid-body and structural entries (``structural=True``), in file order.
    disturbance : SignalRef, optional
        Outputs the output disturbance is added to (default: the response, a single output).
    description : str, optional
    where : str
    field_where : mapping of str to str
        Location of each field (``"actuator"``, ``"response"``, ``"delay"``, ...).
    """

    name: str
    stick: str
    actuator_input: str
    response: SignalRef
    actuator: Actuator | None = None
    crossover: float | None = None
    command_model: CommandModel | None = None
    delay: float = 0.0
    inverse: InverseDefinition | None = None
    feedforward_notches: tuple[Notch, ...] = ()
    feedback_notches: tuple[Notch, ...] = ()
    crossfeeds: tuple[CrossfeedDefinition, ...] = ()
    feedback: tuple[FeedbackDefinition, ...] = ()
    disturbance: SignalRef | None = None
    description: str | None = None
    where: str = "<architecture>"
    field_where: Mapping[str, str] = field(default_factory=dict)

    def at(self, key: str) -> str:
        """Location of field ``key`` (the axis' own where when not given)."""
        return self.field_where.get(key, self.where)


@dataclass(frozen=True)
class NacelleDefinition:
    """A nacelle-angle loop closed around the plant before the axes (Sec. 6.2.1).

    Parameters
    ----------
    torque : str
        Plant input (nacelle torque).
    angle, rate : str
        Plant outputs (nacelle angle, rad; its rate, rad/s).
    controller : NacelleController
    command : str, optional
        Name of the new plant input (the angle command); default ``<torque>/angle_cmd``. Nacelles
        naming the same command are tilted together.
    where : str
    """

    torque: str
    angle: str
    rate: str
    controller: NacelleController
    command: str | None = None
    where: str = "<architecture>"


@dataclass(frozen=True)
class TurbulenceDefinition:
    """CETI turbulence at the actuators and the strains analysed for it.

    Parameters
    ----------
    provenance : str
        Where the filter parameters come from (they are assumptions for the LCTR2).
    strain : tuple of str, optional
        Plant outputs analysed for turbulence response (default: outputs named ``strain*``).
    filters : mapping of str to TurbulenceFilter
        Per axis.
    where : str
    field_where : mapping of str to str
        Locations: ``"strain.<i>"`` and ``"filters.<axis>"``.
    """

    provenance: str
    strain: tuple[str, ...] | None = None
    filters: Mapping[str, TurbulenceFilter] = field(default_factory=dict)
    where: str = "<architecture>"
    field_where: Mapping[str, str] = field(default_factory=dict)


@dataclass(frozen=True)
class ArchitectureDefinition:
    """The whole architecture: axes, derived signals, nacelle loops, turbulence.

    Parameters
    ----------
    axes : tuple of AxisDefinition
        At least one, in order.
    signals : tuple of SignalDefinition
    nacelles : tuple of NacelleDefinition
    turbulence : TurbulenceDefinition, optional
    delay_order : int
        Pade order of the equivalent delays.
    algebraic_loops : {"error", "solve"}
    where : str
    """

    axes: tuple[AxisDefinition, ...]
    signals: tuple[SignalDefinition, ...] = ()
    nacelles: tuple[NacelleDefinition, ...] = ()
    turbulence: TurbulenceDefinition | None = None
    delay_order: int = 2
    algebraic_loops: str = "error"
    where: str = "<architecture>"


__all__ = ["GainRef", "SignalRef", "SignalDefinition", "FeedbackDefinition", "InverseDefinition",
           "CrossfeedDefinition", "AxisDefinition", "NacelleDefinition", "TurbulenceDefinition",
           "ArchitectureDefinition", "ALGEBRAIC_LOOP_OPTIONS"]
