"""The gains of a design: each gain's definition, and the table that maps the free ones to all.

A gain is *free* (an optimiser variable with an initial value and bounds), *fixed* (a number)
or *tied* (``ratio`` times another gain, e.g. an integral gain that follows its proportional
gain). :func:`gain_table` resolves the ties into the affine map ``theta = offset + J @ free``
that the architecture's gain uses are written in. The design stage reads the ``gains:`` section
of a design file into :class:`GainDefinition` objects; Python users build them directly.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Sequence

import numpy as np

from workbench.config import where
from workbench.errors import ArchitectureError, ConfigError

GAIN_KINDS = ("free", "fixed", "tie")
#: Largest magnitude of a gain's value, initial value or finite bound: gains are inches of stick
#: or degrees per unit of a response (O(1e-3..1e2) in every published design); a value beyond
#: this overflows the closed loop's matrices and is a typo.
MAX_GAIN_MAGNITUDE = 1e6


@dataclass(frozen=True)
class GainDefinition:
    """One gain of a design.

    Parameters
    ----------
    name : str
        The gain's name, as the architecture's fields refer to it (``K_phi``).
    kind : {"free", "fixed", "tie"}
        An optimiser variable, a number, or ``ratio`` times the gain ``tie``.
    value : float, optional
        The value of a fixed gain (gain units: actuator units per signal unit).
    initial : float, optional
        Initial value of a free gain; ``None`` starts it at the middle of its bounds (the
        optimiser's loop-shaping heuristic then sets it).
    bounds : (float, float)
        Lower and upper bound of a free gain (``-inf``/``inf`` when not given; the optimiser
        needs finite ones).
    tie : str, optional
        The gain a tied gain follows.
    ratio : float
        Factor of a tied gain (dimensionless, or the units' ratio).
    units, description : str, optional
        Documentation only.
    where : str
        Location of the definition, for messages.
    """

    name: str
    kind: str
    value: float | None = None
    initial: float | None = None
    bounds: tuple[float, float] = (-math.inf, math.inf)
    tie: str | None = None
    ratio: float = 1.0
    units: str | None = None
    description: str | None = None
    where: str = "<gains>"

    def __post_init__(self):
        for label, number in (("value", self.value), ("initial", self.initial), *(
                ("bound", v) for v in (self.bounds or ()) if math.isfinite(v))):
            if number is not None and not abs(number) <= MAX_GAIN_MAGNITUDE:
                raise ConfigError(f"gain {label} {number!r} is beyond +-{MAX_GAIN_MAGNITUDE:g} (no loop of "
                                  f"the workbench's models has a gain that large in its units; a typo?)",
                                  self.where)
        if self.kind not in GAIN_KINDS:
            raise ConfigError(f"gain kind must be one of {', '.join(GAIN_KINDS)}, got {self.kind!r}", self.where)
        if self.kind == "fixed" and (self.value is None or not math.isfinite(self.value)):
            raise ConfigError("a fixed gain needs a finite value", self.where)
        if self.kind == "tie" and not self.tie:
            raise ConfigError("a tied gain names the gain it follows ('tie')", self.where)
        if self.kind == "free":
            lo, hi = self.bounds
            if not lo < hi:
                raise ConfigError(f"bounds [{lo}, {hi}]: lower must be below upper", self.where)
            if self.initial is None and not (math.isfinite(lo) and math.isfinite(hi)):
                raise ConfigError("a free gain needs 'initial' or finite 'bounds' (or a 'value' to fix it)",
                                  self.where)
            if self.initial is not None and not lo <= self.initial <= hi:
                raise ConfigError(f"initial value {self.initial} is outside the bounds [{lo}, {hi}]", self.where)


#: Relative slack within which a given gain value counts as on its bound (a result written with
#: 17 significant digits and read back lands within a few ulps of where the optimiser left it).
BOUND_SLACK = 1e-12


@dataclass(frozen=True)
class GainTable:
    """All gains of a design: free, fixed and tied, and the affine map from the free ones.

    Attributes
    ----------
    names : tuple of str
        Every gain, in file order.
    free : tuple of str
        The free gains (the optimiser's variables), in file order.
    initial : ndarray
        Initial values of the free gains.
    bounds : ndarray, shape (n_free, 2)
        Lower and upper bounds (``-inf``/``inf`` when not given).
    offset : ndarray
        ``theta = offset + J @ free``: values of fixed gains (and of gains tied to them).
    J : ndarray, shape (n_gains, n_free)
        Sensitivity of every gain to the free ones (1 on a free gain, ratio on a tied one).
    where : dict
        Location of every gain's definition, for messages.
    ties : dict
        ``{tied gain: the gain it is tied to}``.
    """

    names: tuple
    free: tuple
    initial: np.ndarray
    bounds: np.ndarray
    offset: np.ndarray
    J: np.ndarray
    where: dict
    ties: dict = field(default_factory=dict)
    #: Free gains given without an initial value (started at the middle of their bounds; the
    #: optimiser's loop-shaping heuristic then sets them).
    missing_initial: tuple = ()

    def index(self, name: str) -> int:
        """Index of a gain in :attr:`names`."""
        return self.names.index(name)

    def values(self, free) -> np.ndarray:
        """Every gain's value for free-gain values ``free``."""
        free = np.asarray(free, dtype=float).reshape(-1)
        if free.shape != (len(self.free),):
            raise ArchitectureError(f"expected {len(self.free)} free gains ({', '.join(self.free)}), "
                                    f"got {free.size}")
        return self.offset + self.J @ free

    def as_dict(self, free) -> dict[str, float]:
        """``{gain name: value}`` of every gain."""
        return dict(zip(self.names, map(float, self.values(free))))

    def free_from_mapping(self, mapping: dict, source: str = "<gains>") -> np.ndarray:
        """Free-gain vector from ``{name: value}`` (missing free gains keep their initial value).

        A value must lie inside the gain's bounds (the optimiser's iterates stay inside them, and
        a spec is only promised to be evaluable there); a value within roundoff of a bound
        (:data:`BOUND_SLACK` relative) is moved onto it.

        Raises
        ------
        ConfigError
            A name is not a free gain of the design; a value is not a finite number or lies
            outside the gain's bounds.
        """
        out = self.initial.copy()
        for name, value in mapping.items():
            if name not in self.free:
                kind = "a fixed or tied gain" if name in self.names else "not a gain of this design"
                raise ConfigError(f"gain {name!r} is {kind} (free gains: {', '.join(self.free)})",
                                  where(mapping, name, source))
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
                raise ConfigError(f"gain {name!r} must be a finite number, got {value!r}",
                                  where(mapping, name, source))
            k = self.free.index(name)
            lo, hi = self.bounds[k]
            slack = BOUND_SLACK * max(1.0, abs(float(value)))
            if not lo - slack <= value <= hi + slack:
                raise ConfigError(f"gain {name!r} = {value:g} is outside its bounds [{lo:g}, {hi:g}] "
                                  f"(set at {self.where.get(name, 'the design file')}); widen the bounds "
                                  f"there or give a value inside them", where(mapping, name, source))
            out[k] = min(max(float(value), lo), hi)
        return out


def gain_table(definitions: Sequence[GainDefinition]) -> GainTable:
    """Resolve gain definitions (ties included) into a :class:`GainTable`.

    Parameters
    ----------
    definitions : sequence of GainDefinition
        Every gain of the design, in file order.

    Returns
    -------
    GainTable

    Raises
    ------
    ConfigError
        No gains, or a name defined twice.
    ArchitectureError
        A tie to an unknown gain, a cycle of ties (located at the tied gain).
    """
    definitions = list(definitions)
    if not definitions:
        raise ConfigError("a design needs at least one gain", "<gains>")
    kind = {}
    for d in definitions:
        if d.name in kind:
            raise ConfigError(f"gain {d.name!r} is defined twice", d.where)
        kind[d.name] = d
    names = [d.name for d in definitions]
    free = [d.name for d in definitions if d.kind == "free"]
    locs = {d.name: d.where for d in definitions}

    def resolve(name, chain):
        d = kind[name]
        if d.kind == "free":
            return None, free.index(name), 1.0
        if d.kind == "fixed":
            return d.value, None, 1.0
        if d.tie not in kind:
            raise ArchitectureError(f"gain {name!r} is tied to unknown gain {d.tie!r} "
                                    f"(defined: {', '.join(names)})", locs[name])
        if d.tie in chain:
            raise ArchitectureError(f"ties form a cycle: {' -> '.join(chain + [d.tie])}", locs[name])
        value, j, r = resolve(d.tie, chain + [d.tie])
        return (None if value is None else d.ratio * value), j, d.ratio * r

    J = np.zeros((len(names), len(free)))
    offset = np.zeros(len(names))
    for i, name in enumerate(names):
        value, j, r = resolve(name, [name])
        if j is None:
            offset[i] = value
        else:
            J[i, j] = r
    initial = np.array([kind[f].initial if kind[f].initial is not None else 0.5 * sum(kind[f].bounds)
                        for f in free], dtype=float)
    bounds = np.array([list(kind[f].bounds) for f in free], dtype=float).reshape(len(free), 2)
    ties = {d.name: d.tie for d in definitions if d.kind == "tie"}
    missing = tuple(f for f in free if kind[f].initial is None)
    return GainTable(tuple(names), tuple(free), initial, bounds, offset, J, locs, ties, missing)
