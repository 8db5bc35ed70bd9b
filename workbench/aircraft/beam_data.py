"""Beam section data: properties at spanwise stations, lumped masses, YAML input.

The dissertation (Sec. 2.2, assumption 6) gives chord, twist, stiffness, mass properties and all
offsets at discrete spanwise stations, varying linearly in between. :class:`BeamData` holds those
stations; :class:`LumpedMass` holds a concentrated body (a nacelle at a wing tip, a tip weight).
:func:`load_beam_data` reads both from YAML with located errors.

Frames and units
----------------
Stations ``x`` are measured along the undeformed elastic axis from the start of the elastic beam
(``x = 0``) outboard. The section frame has axis 2 chordwise, positive forward (lead), and axis 3
normal to the chord (flap, up for the standard frame of Sec. 2.1.3.1). Any consistent unit set is
accepted (SI: m, kg, N, rad; the LCTR files use ft, slug, lbf, rad); docstrings quote SI.

YAML shape::

    beam:
      n_elements: 4              # optional, default 4
      elastic_offset: 0.0        # m, hub centre to start of elastic beam (Sec. 2.5.1)
      precone: 0.0               # rad
      connection_node: 0         # node the beam hangs from (tension integrated towards it)
      stations:
        - {x: 0.0, mass_per_length: 10.0, EI_flap: 1.0e5, EI_lag: 1.0e6, GJ: 5.0e4,
           polar_inertia_per_length: 0.5, cg_offset: 0.0, ac_offset: 0.0, twist: 0.0, chord: 0.5}
        - {x: 8.0, ...}
      lumped_masses:
        - {station: 8.0, mass: 100.0, offset: [0.0, 0.3, 0.0], radii_of_gyration: [0.5, 0.5, 0.5]}
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

import numpy as np

from workbench.config import as_integer, as_number, check_keys, load_yaml, require, where
from workbench.errors import ConfigError

#: Station fields that must be given, with a short description used in error messages.
REQUIRED_STATION_FIELDS = ("x", "mass_per_length", "EI_flap", "EI_lag", "GJ",
                           "polar_inertia_per_length")
#: Optional station fields and their defaults.
OPTIONAL_STATION_FIELDS = {"flap_inertia_per_length": 0.0, "cg_offset": 0.0, "ac_offset": 0.0,
                           "twist": 0.0, "chord": 0.0}
_POSITIVE_FIELDS = ("mass_per_length", "EI_flap", "EI_lag", "GJ", "polar_inertia_per_length")
#: Range of beam lengths (m or ft): rotorcraft wings and blades are between a metre and tens of
#: metres; the element matrices hold powers of the element length up to the cube, which
#: overflow (or divide by zero) far outside this range.
BEAM_LENGTH_RANGE = (1e-3, 1e3)


@dataclass(frozen=True)
class LumpedMass:
    """A concentrated rigid body attached to the beam (tip weight, nacelle, Sec. 2.5.6).

    Parameters
    ----------
    station : float
        Spanwise position of the attachment on the elastic axis, m.
    mass : float
        Mass, kg (> 0).
    offset : sequence of 3 floats
        Position of the body's centre of mass from the elastic axis at ``station``, in the
        deformed section frame (spanwise, chordwise forward, normal), m.
    radii_of_gyration : sequence of 3 floats
        Radii of gyration about axes through the body's centre of mass parallel to the section
        axes 1, 2, 3, m; the moments of inertia are ``mass * k_i**2``. They must satisfy the
        triangle inequality of a real body (``k_i**2 <= k_j**2 + k_k**2``).
    """

    station: float
    mass: float
    offset: tuple[float, float, float] = (0.0, 0.0, 0.0)
    radii_of_gyration: tuple[float, float, float] = (0.0, 0.0, 0.0)

    def second_moments(self) -> np.ndarray:
        """Central second moments of the mass distribution per unit mass, m^2.

        Returns
        -------
        ndarray, shape (3,)
            ``J_i = (1/m) * integral(r_i**2 dm)`` about the centre of mass, from the moments of
            inertia ``I_1 = m (J_2 + J_3)`` etc., i.e. ``J_1 = (k_2^2 + k_3^2 - k_1^2) / 2``.
        """
        k2 = np.asarray(self.radii_of_gyration, dtype=float) ** 2
        return 0.5 * (k2.sum() - 2.0 * k2)


@dataclass(frozen=True)
class BeamData:
    """Section properties of a beam at spanwise stations, linear in between (Sec. 2.2).

    Parameters
    ----------
    x : array_like
        Stations along the elastic axis from the start of the elastic beam, m; strictly
        increasing, first 0, last = beam length.
    mass_per_length : array_like
        Section mass per unit length, kg/m (> 0).
    EI_flap, EI_lag : array_like
        Bending stiffness about the chordwise axis (flap, beamwise) and about the normal axis
        (lag, chordwise), N m^2 (> 0), in the principal (pitched) section axes.
    GJ : array_like
        Torsional stiffness, N m^2 (> 0).
    polar_inertia_per_length : array_like
        Section mass polar moment of inertia about the elastic axis, kg m (> 0).
    flap_inertia_per_length : array_like, optional
        Part of the polar inertia due to mass spread normal to the chord,
        ``integral(rho z^2 dA)``, kg m; default 0 (thin section: all spread chordwise).
    cg_offset : array_like, optional
        Chordwise offset of the section centre of mass ahead of the elastic axis, m.
    ac_offset : array_like, optional
        Chordwise offset of the aerodynamic centre ahead of the elastic axis, m (kept for the
        aerodynamics; not used by the structure).
    twist : array_like, optional
        Built-in twist, rad, added to the pitch angle theta_G.
    chord : array_like, optional
        Chord, m (kept for the aerodynamics).
    lumped_masses : sequence of LumpedMass, optional
        Concentrated bodies.
    source : str, optional
        Where the data came from, used to locate error messages.

    Raises
    ------
    ConfigError
        Non-increasing stations, non-positive stiffness, mass or inertia, a polar inertia
        smaller than ``mass * cg_offset**2``, a lumped mass off the beam or unphysical.
    """

    x: np.ndarray
    mass_per_length: np.ndarray
    EI_flap: np.ndarray
    EI_lag: np.ndarray
    GJ: np.ndarray
    polar_inertia_per_length: np.ndarray
    flap_inertia_per_length: np.ndarray | float = 0.0
    cg_offset: np.ndarray | float = 0.0
    ac_offset: np.ndarray | float = 0.0
    twist: np.ndarray | float = 0.0
    chord: np.ndarray | float = 0.0
    lumped_masses: tuple[LumpedMass, ...] = ()
    source: str = "beam data"
    locate: Callable[[str, int | None], str] | None = field(default=None, repr=False,
                                                             compare=False)

    def __post_init__(self):
        n = np.size(self.x)
        for name in REQUIRED_STATION_FIELDS + tuple(OPTIONAL_STATION_FIELDS):
            value = np.array(getattr(self, name), dtype=float)
            if value.ndim == 0:
                value = np.full(n, float(value))
            if value.shape != (n,):
                raise ConfigError(f"expected {n} values (one per station), got {value.size}",
                                  self._where(name))
            value.setflags(write=False)
            object.__setattr__(self, name, value)
        object.__setattr__(self, "lumped_masses", tuple(self.lumped_masses))
        self._validate()

    def _where(self, name: str, index: int | None = None) -> str:
        if self.locate is not None:
            return self.locate(name, index)
        return f"{self.source}: field {name}" + (f"[{index}]" if index is not None else "")

    def _validate(self) -> None:
        x = self.x
        if x.size < 2:
            raise ConfigError("need at least two stations (root and tip)", self._where("x"))
        for name in REQUIRED_STATION_FIELDS + tuple(OPTIONAL_STATION_FIELDS):
            values = getattr(self, name)
            bad = np.flatnonzero(~np.isfinite(values))
            if bad.size:
                raise ConfigError(f"{name} must be a finite number", self._where(name, bad[0]))
        if x[0] != 0.0:
            raise ConfigError(f"first station must be x = 0 (start of the elastic beam), "
                              f"got {x[0]:g}", self._where("x", 0))
        steps = np.diff(x)
        if np.any(steps <= 0.0):
            i = int(np.flatnonzero(steps <= 0.0)[0]) + 1
            raise ConfigError(f"stations must be strictly increasing: x = {x[i]:g} follows "
                              f"x = {x[i - 1]:g}", self._where("x", i))
        low, high = BEAM_LENGTH_RANGE
        if not low <= x[-1] <= high:
            raise ConfigError(f"beam length {x[-1]:g} is outside {low:g} to {high:g} (m or ft): not a "
                              f"wing or blade", self._where("x", x.size - 1))
        for name in ("chord", "cg_offset", "ac_offset"):    # section sizes, squared in the loads
            values = np.abs(getattr(self, name))
            if np.any(values > high):
                i = int(np.flatnonzero(values > high)[0])
                raise ConfigError(f"{name} {values[i]:g} is beyond {high:g} (m or ft): not a section",
                                  self._where(name, i))
        for name in _POSITIVE_FIELDS:
            values = getattr(self, name)
            if np.any(values <= 0.0):
                i = int(np.flatnonzero(values <= 0.0)[0])
                raise ConfigError(f"{name} must be positive, got {values[i]:g}",
                                  self._where(name, i))
        if np.any(self.flap_inertia_per_length < 0.0):
            i = int(np.flatnonzero(self.flap_inertia_per_length < 0.0)[0])
            raise ConfigError("flap_inertia_per_length must not be negative",
                              self._where("flap_inertia_per_length", i))
        # integral(rho y^2) = I_p - I_flap must hold the CG's own share m e^2 (Cauchy-Schwarz).
        chordwise = self.polar_inertia_per_length - self.flap_inertia_per_length
        short = chordwise < self.mass_per_length * self.cg_offset ** 2 * (1.0 - 1e-12)
        if np.any(short):
            i = int(np.flatnonzero(short)[0])
            raise ConfigError("polar_inertia_per_length - flap_inertia_per_length is smaller "
                              "than mass_per_length * cg_offset^2; no real section has that",
                              self._where("polar_inertia_per_length", i))
        for k, lump in enumerate(self.lumped_masses):
            loc = self._where("lumped_masses", k)
            if not (0.0 <= lump.station <= self.length):
                raise ConfigError(f"lumped mass station {lump.station:g} is off the beam "
                                  f"(0 to {self.length:g})", loc)
            if not lump.mass > 0.0:
                raise ConfigError(f"lumped mass must be positive, got {lump.mass:g}", loc)
            if len(lump.offset) != 3 or len(lump.radii_of_gyration) != 3:
                raise ConfigError("offset and radii_of_gyration need 3 values each", loc)
            if np.any(np.asarray(lump.radii_of_gyration) < 0.0) or np.any(
                    lump.second_moments() < -1e-12 * max(1.0, max(lump.radii_of_gyration) ** 2)):
                raise ConfigError("radii_of_gyration must be non-negative and satisfy "
                                  "k_i^2 <= k_j^2 + k_k^2", loc)

    @property
    def length(self) -> float:
        """Length of the elastic beam, m."""
        return float(self.x[-1])

    def at(self, name: str, stations: np.ndarray | float) -> np.ndarray:
        """Property ``name`` linearly interpolated at ``stations`` (m)."""
        return np.interp(stations, self.x, getattr(self, name))


def uniform_beam_data(length: float, mass_per_length: float, EI_flap: float, EI_lag: float,
                      GJ: float, polar_inertia_per_length: float, **optional: Any) -> BeamData:
    """Station data of a uniform beam (two stations), see :class:`BeamData` for units."""
    lumped = optional.pop("lumped_masses", ())
    if not (isinstance(length, (int, float)) and length > 0.0):
        raise ConfigError(f"length must be positive, got {length!r}", "uniform beam: field length")
    return BeamData(x=np.array([0.0, float(length)]), mass_per_length=mass_per_length,
                    EI_flap=EI_flap, EI_lag=EI_lag, GJ=GJ,
                    polar_inertia_per_length=polar_inertia_per_length,
                    lumped_masses=tuple(lumped), source="uniform beam", **optional)


# ---------------------------------------------------------------------------------------------
# YAML
# ---------------------------------------------------------------------------------------------

#: Beam-level YAML fields besides ``stations`` and ``lumped_masses`` with their defaults.
BEAM_OPTIONS = {"n_elements": 4, "elastic_offset": 0.0, "precone": 0.0, "connection_node": 0}
#: Most finite elements a beam may have: the committed models use 4 (the dissertation's choice,
#: Sec. 4.4) and keep a few of the lowest modes, converged well before; the symbolic model grows
#: with the element count (20 elements already take seconds to build per beam), so a huge count
#: would make a load hang.
MAX_ELEMENTS = 20


def load_beam_data(path: str | Path) -> tuple[BeamData, dict[str, Any]]:
    """Read beam station data from a YAML file (see the module docstring for the shape).

    Parameters
    ----------
    path : path-like
        YAML file whose root holds ``beam:`` (or the beam mapping itself).

    Returns
    -------
    BeamData
        The validated station data.
    dict
        Beam options ``n_elements``, ``elastic_offset`` (m), ``precone`` (rad),
        ``connection_node``, for :class:`workbench.aircraft.beam.Beam`.

    Raises
    ------
    ConfigError
        With ``file:line: field ...`` for any malformed or unphysical entry.
    """
    document = load_yaml(path)
    return beam_data_from_mapping(document.get("beam", document)
                                  if isinstance(document, dict) else document)


def beam_data_from_mapping(mapping: Any) -> tuple[BeamData, dict[str, Any]]:
    """Validate a (located) mapping of beam data; see :func:`load_beam_data`."""
    if not isinstance(mapping, dict):
        raise ConfigError("expected a mapping with 'stations'", where(mapping))
    check_keys(mapping, ("stations", "lumped_masses", *BEAM_OPTIONS))
    stations = require(mapping, "stations", list)
    if len(stations) < 2:
        raise ConfigError("need at least two stations (root and tip)", where(mapping, "stations"))
    allowed = REQUIRED_STATION_FIELDS + tuple(OPTIONAL_STATION_FIELDS)
    columns: dict[str, list[float]] = {name: [] for name in allowed}
    for i, station in enumerate(stations):
        if not isinstance(station, dict):
            raise ConfigError("each station must be a mapping of properties", where(stations, i))
        check_keys(station, allowed)
        for name in allowed:
            if name in station:
                columns[name].append(_number(station, name))
            elif name in OPTIONAL_STATION_FIELDS:
                columns[name].append(OPTIONAL_STATION_FIELDS[name])
            else:
                raise ConfigError(f"missing required field {name!r}", where(stations, i))

    def locate(name: str, index: int | None) -> str:
        if name == "lumped_masses":
            return where(mapping["lumped_masses"], index)
        if index is None:
            return where(mapping, "stations")
        station = stations[index]
        return where(station, name) if name in station else where(stations, index)

    lumps = []
    entries = mapping.get("lumped_masses") or []
    if not isinstance(entries, list):
        raise ConfigError("lumped_masses must be a list of {station, mass, offset, radii_of_gyration}",
                          where(mapping, "lumped_masses"))
    for k, entry in enumerate(entries):
        if not isinstance(entry, dict):
            raise ConfigError("each lumped mass must be a mapping",
                              where(mapping["lumped_masses"], k))
        check_keys(entry, ("station", "mass", "offset", "radii_of_gyration"))
        lumps.append(LumpedMass(station=_number(entry, "station", required=True),
                                mass=_number(entry, "mass", required=True),
                                offset=_triple(entry, "offset"),
                                radii_of_gyration=_triple(entry, "radii_of_gyration")))
    data = BeamData(**{name: np.array(values) for name, values in columns.items()},
                    lumped_masses=tuple(lumps), source=getattr(mapping, "source", "beam data"),
                    locate=locate)
    options = {"n_elements": as_integer(mapping, "n_elements", default=4, low=1, high=MAX_ELEMENTS),
               "connection_node": as_integer(mapping, "connection_node", default=0, low=0),
               "elastic_offset": as_number(mapping, "elastic_offset", default=0.0, low=0.0),
               # beyond 90 deg the beam would fold back through the hub
               "precone": as_number(mapping, "precone", default=0.0, low=-math.pi / 2, high=math.pi / 2)}
    if options["connection_node"] > options["n_elements"]:
        raise ConfigError(f"connection node {options['connection_node']} does not exist (nodes "
                          f"0..{options['n_elements']} for {options['n_elements']} elements)",
                          where(mapping, "connection_node"))
    return data, options


def _number(mapping: Any, key: str, required: bool = False) -> float:
    if required and key not in mapping:
        raise ConfigError(f"missing required field {key!r}", where(mapping))
    value = mapping[key]
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise ConfigError(f"expected a finite number, got {value!r}", where(mapping, key))
    return float(value)


def _triple(mapping: Any, key: str) -> tuple[float, float, float]:
    if key not in mapping:
        return (0.0, 0.0, 0.0)
    value = mapping[key]
    if not isinstance(value, (list, tuple)) or len(value) != 3 or any(
            isinstance(v, bool) or not isinstance(v, (int, float)) for v in value):
        raise ConfigError(f"expected a list of 3 numbers, got {value!r}", where(mapping, key))
    return tuple(float(v) for v in value)
