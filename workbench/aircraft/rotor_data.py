"""Isolated-rotor data: the blade's stations, the rotor's parameters and its YAML reader.

:class:`RotorData` is everything that defines an isolated rotor (dissertation Ch. 2): blade
count, radius, speed and direction, the blade's aerodynamic and mass stations
(:class:`BladeStations`), the root (articulated hinge or hingeless beam), the air and the
aerodynamic options. :func:`rotor_from_mapping` reads it from the ``rotor:`` mapping of a rotor
file (``models/rotors/*.yaml``) with located errors; the bounds below keep every number a file
may give within what a rotor is.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Mapping

import numpy as np

from workbench.aircraft.airfoil import Airfoil, airfoil_from_mapping, analytic_airfoil
from workbench.aircraft.beam import Beam
from workbench.aircraft.beam_data import beam_data_from_mapping
from workbench.aircraft.tree import check_name
from workbench.config import as_integer, as_text, check_keys, require, where
from workbench.errors import ConfigError

ROOTS = ("articulated", "hingeless")
INFLOW_MODELS = ("pitt_peters", "prescribed")
#: Most blades a rotor may have: rotorcraft rotors have 2 to 8; the bound keeps the per-blade
#: states and the trim's 4 N_b azimuth samples small whatever a file says.
MAX_BLADES = 12
#: Most trim harmonics per blade coordinate (Eqn. 3.49): the dissertation uses 2 to 3 (Sec.
#: 3.4.2, 4.1.1); each adds two unknowns per coordinate and four azimuth samples.
MAX_HARMONICS = 10
#: Most azimuth samples of the harmonic-balance integrals: one per degree.
MAX_AZIMUTHS = 360
#: Largest rotor radius (m or ft): the largest rotors flown have 16 m; the bound keeps the
#: rotor's scales (R^2 (Omega R)^2 in every coefficient) far from overflow.
MAX_RADIUS = 1000.0
#: Largest tip speed Omega R (m/s or ft/s): Mach 1.3 at sea level in ft/s, 4.4 in m/s; no rotor
#: tip moves faster (the compressible drag rise stops them below Mach 1).
MAX_TIP_SPEED = 1500.0
#: Largest gravitational acceleration (m/s^2 or ft/s^2): 10 g in m/s^2, 3 g in ft/s^2 (Jupiter's
#: is 24.8 m/s^2); far beyond, the trim's Newton steps never come back to finite residuals.
MAX_GRAVITY = 100.0
#: Most Gauss points along an articulated blade: 12 by default; the blade's symbolic model
#: grows with the count.
MAX_GAUSS_POINTS = 48


@dataclass(frozen=True)
class BladeStations:
    """Aerodynamic (and, for articulated blades, mass) properties along a blade.

    Parameters
    ----------
    r : array_like
        Radial stations from the hub centre, m, strictly increasing; the first is the root
        cut-out (start of the aerodynamic blade), the last the radius R.
    chord : array_like
        Chord, m (> 0).
    twist : array_like
        Built-in twist, rad (positive nose up), linear in between.
    airfoil : sequence of str
        Airfoil name at each station; a segment uses the airfoil of its inboard station.
    mass_per_length : array_like
        kg/m (articulated blades; hingeless blades take the beam's).
    ac_offset : array_like
        Aerodynamic centre ahead of the elastic (pitch) axis, m.
    """

    r: np.ndarray
    chord: np.ndarray
    twist: np.ndarray
    airfoil: tuple[str, ...]
    mass_per_length: np.ndarray
    ac_offset: np.ndarray

    def at(self, name: str, radius: float) -> float:
        """Property ``name`` linearly interpolated at ``radius`` (m)."""
        return float(np.interp(radius, self.r, getattr(self, name)))

    def airfoil_at(self, radius: float) -> str:
        """Airfoil of the segment holding ``radius``."""
        index = int(np.searchsorted(self.r, radius, side="right")) - 1
        return self.airfoil[min(max(index, 0), len(self.airfoil) - 1)]


def uniform_stations(radius: float, chord: float, twist_root: float = 0.0,
                     twist_tip: float = 0.0, mass_per_length: float = 0.0,
                     root_cutout: float = 0.0, airfoil: str = "default") -> BladeStations:
    """Constant-chord blade with linear twist (tests and quick studies).

    Parameters
    ----------
    radius, chord, root_cutout : float
        m.
    twist_root, twist_tip : float
        Twist at the root cut-out and at the tip, rad; linear twist in between. (For the
        classical ``theta = theta_0 + theta_tw r`` use ``root_cutout = 0``, ``twist_tip =
        theta_tw``.)
    mass_per_length : float
        kg/m.
    airfoil : str
        Airfoil name.
    """
    return BladeStations(np.array([root_cutout, radius], float), np.full(2, float(chord)),
                         np.array([twist_root, twist_tip], float), (airfoil, airfoil),
                         np.full(2, float(mass_per_length)), np.zeros(2))


@dataclass(frozen=True)
class RotorData:
    """Everything that defines an isolated rotor (units of one consistent system).

    Parameters
    ----------
    n_blades : int
    radius : float
        R, m.
    rotation_speed : float
        Omega, rad/s (> 0; the direction is ``direction``).
    stations : BladeStations
    airfoils : mapping of str to Airfoil
        Known airfoils; every station's airfoil must be here. Default: one thin airfoil
        ``"default"`` (2 pi, no drag).
    direction : {1, -1}
        +1 counter-clockwise, -1 clockwise seen from above (Sec. 2.1.3).
    root : {"articulated", "hingeless"}
    hinge_offset : float
        Flap hinge offset ``e`` from the hub centre, m (articulated).
    hinge_spring : float
        N m/rad (articulated).
    precone : float
        rad; spring neutral angle (articulated).
    pitch_flap_coupling : float
        ``K_P = tan delta_3`` (articulated).
    beam : Beam, optional
        Hingeless blade structure (its elastic offset and precone are the blade's).
    modes : BeamModes or ndarray, optional
        Modes to keep (default: the beam's ``n_modes`` lowest cantilever modes at Omega).
    n_modes : int
        Number of beam modes (hingeless).
    modal_damping : float
        Artificial modal damping ratio (hingeless, Sec. 3.2.2).
    density, speed_of_sound : float
        Air density (kg/m^3; 0 for in-vacuo studies) and speed of sound (m/s).
    inflow : {"pitt_peters", "prescribed"}
    tip_loss, yawed_flow, quasi_steady : bool
        Aerodynamic options (module docstring).
    n_gauss : int
        Gauss points along an articulated blade.
    name : str
    """

    n_blades: int
    radius: float
    rotation_speed: float
    stations: BladeStations
    airfoils: Mapping[str, Airfoil] = field(default_factory=dict)
    direction: int = 1
    root: str = "articulated"
    hinge_offset: float = 0.0
    hinge_spring: float = 0.0
    precone: float = 0.0
    pitch_flap_coupling: float = 0.0
    beam: Any = None
    modes: Any = None
    n_modes: int = 2
    modal_damping: float = 0.0
    density: float = 1.225
    speed_of_sound: float = 340.0
    inflow: str = "pitt_peters"
    tip_loss: bool = False
    yawed_flow: bool = True
    quasi_steady: bool = True
    n_gauss: int = 12
    name: str = "rotor"
    units: str = "SI"

    @property
    def solidity(self) -> float:
        """Thrust-weighted solidity ``N_b c_e / (pi R)`` (chord weighted by r^2)."""
        r = np.linspace(self.stations.r[0], self.radius, 201)
        c = np.interp(r, self.stations.r, self.stations.chord)
        c_e = np.trapezoid(c * r**2, r) / np.trapezoid(r**2, r)
        return self.n_blades * c_e / (math.pi * self.radius)


ROTOR_FIELDS = ("name", "units", "n_blades", "radius", "rotation_speed", "direction", "density",
                "speed_of_sound", "gravity", "root", "hinge_offset", "hinge_spring", "precone",
                "pitch_flap_coupling", "inflow", "tip_loss", "yawed_flow", "quasi_steady",
                "n_gauss", "n_harmonics", "n_azimuth", "blade", "structure", "airfoils")
STATION_FIELDS = ("r", "chord", "twist", "airfoil", "mass_per_length", "ac_offset")


def _number(mapping, key, default=None, positive=False, minimum=None, maximum=None):
    if key not in mapping:
        if default is None:
            raise ConfigError(f"missing required field {key!r}", where(mapping))
        return default
    value = mapping[key]
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise ConfigError(f"expected a finite number, got {value!r}", where(mapping, key))
    if positive and not value > 0:
        raise ConfigError(f"must be positive, got {value!r}", where(mapping, key))
    if minimum is not None and value < minimum:
        raise ConfigError(f"must be >= {minimum:g}, got {value!r}", where(mapping, key))
    if maximum is not None and value > maximum:
        raise ConfigError(f"must be <= {maximum:g}, got {value!r}", where(mapping, key))
    return float(value)


def rotor_from_mapping(mapping: Any, base: Path | None = None) -> tuple[RotorData, dict]:
    """Validate a (located) rotor mapping; see :func:`load_rotor`.

    Returns
    -------
    RotorData
    dict
        Analysis options ``n_harmonics``, ``n_azimuth``, ``gravity`` (m/s^2).
    """
    if not isinstance(mapping, dict):
        raise ConfigError("expected a rotor mapping", where(mapping))
    check_keys(mapping, ROTOR_FIELDS)
    blade = require(mapping, "blade", dict)
    check_keys(blade, ("stations",))
    stations = require(blade, "stations", list)
    if len(stations) < 2:
        raise ConfigError("need at least two blade stations (root cut-out and tip)",
                          where(blade, "stations"))
    columns = {k: [] for k in STATION_FIELDS}
    for i, st in enumerate(stations):
        if not isinstance(st, dict):
            raise ConfigError("each station must be a mapping", where(stations, i))
        check_keys(st, STATION_FIELDS)
        columns["r"].append(_number(st, "r", minimum=0.0))
        if i and columns["r"][-1] <= columns["r"][-2]:
            raise ConfigError(f"blade stations must be in increasing r: r = "
                              f"{columns['r'][-1]:g} follows r = {columns['r'][-2]:g}",
                              where(st, "r"))
        columns["chord"].append(_number(st, "chord", positive=True))
        columns["twist"].append(_number(st, "twist", 0.0))
        columns["mass_per_length"].append(_number(st, "mass_per_length", 0.0, minimum=0.0))
        columns["ac_offset"].append(_number(st, "ac_offset", 0.0))
        columns["airfoil"].append(as_text(st, "airfoil", default="default"))
    airfoils = {}
    airfoil_block = mapping.get("airfoils") or {}
    if not isinstance(airfoil_block, dict):
        raise ConfigError("airfoils must be a mapping of name -> airfoil",
                          where(mapping, "airfoils"))
    for name, entry in airfoil_block.items():
        airfoils[name] = airfoil_from_mapping(check_name(name, where(airfoil_block, name)), entry, base)
    if not airfoils:
        airfoils["default"] = analytic_airfoil("default")
    for i, name in enumerate(columns["airfoil"]):
        if name not in airfoils:
            raise ConfigError(f"unknown airfoil {name!r} (known: {', '.join(airfoils)})",
                              where(stations[i], "airfoil") if "airfoil" in stations[i]
                              else where(stations, i))
    radius = _number(mapping, "radius", positive=True, maximum=MAX_RADIUS)
    for i, chord in enumerate(columns["chord"]):
        if chord > radius:
            raise ConfigError(f"chord {chord:g} is longer than the radius {radius:g}: not a blade",
                              where(stations[i], "chord"))
    if abs(columns["r"][-1] - radius) > 1e-9 * radius:
        raise ConfigError(f"last blade station r = {columns['r'][-1]:g} must equal the radius "
                          f"{radius:g}", where(stations[-1], "r"))
    station_data = BladeStations(
        np.array(columns["r"]), np.array(columns["chord"]), np.array(columns["twist"]),
        tuple(columns["airfoil"]), np.array(columns["mass_per_length"]),
        np.array(columns["ac_offset"]))
    direction = mapping.get("direction", "counterclockwise")
    if direction not in ("counterclockwise", "clockwise"):
        raise ConfigError(f"direction must be counterclockwise or clockwise, got {direction!r}",
                          where(mapping, "direction"))
    root = mapping.get("root", "articulated")
    if root not in ROOTS:
        raise ConfigError(f"unknown root {root!r} (known: {', '.join(ROOTS)})",
                          where(mapping, "root"))
    inflow = mapping.get("inflow", "pitt_peters")
    if inflow not in INFLOW_MODELS:
        raise ConfigError(f"unknown inflow {inflow!r} (known: {', '.join(INFLOW_MODELS)})",
                          where(mapping, "inflow"))
    n_blades = as_integer(mapping, "n_blades", low=1, high=MAX_BLADES)
    rotation_speed = _number(mapping, "rotation_speed", positive=True)
    if rotation_speed * radius > MAX_TIP_SPEED:
        raise ConfigError(f"tip speed Omega R = {rotation_speed * radius:g} is above "
                          f"{MAX_TIP_SPEED:g} (m/s or ft/s): no rotor tip moves that fast",
                          where(mapping, "rotation_speed"))
    units = as_text(mapping, "units", default="SI")
    if units.upper() not in ("SI", "US"):
        raise ConfigError(f"units must be SI or US, got {units!r}", where(mapping, "units"))
    options = dict(
        n_blades=n_blades, radius=radius,
        rotation_speed=rotation_speed,
        stations=station_data, airfoils=airfoils,
        direction=1 if direction == "counterclockwise" else -1, root=root,
        hinge_offset=_number(mapping, "hinge_offset", 0.0, minimum=0.0),
        hinge_spring=_number(mapping, "hinge_spring", 0.0, minimum=0.0),
        precone=_number(mapping, "precone", 0.0, minimum=-math.pi / 2, maximum=math.pi / 2),
        pitch_flap_coupling=_number(mapping, "pitch_flap_coupling", 0.0),
        density=_number(mapping, "density", 1.225, minimum=0.0),
        speed_of_sound=_number(mapping, "speed_of_sound", 340.0, positive=True),
        inflow=inflow, name=check_name(as_text(mapping, "name", default="rotor"), where(mapping, "name")),
        units=units)
    for flag in ("tip_loss", "yawed_flow", "quasi_steady"):
        if flag in mapping:
            if not isinstance(mapping[flag], bool):
                raise ConfigError("expected true or false", where(mapping, flag))
            options[flag] = mapping[flag]
    options["n_gauss"] = as_integer(mapping, "n_gauss", default=12, low=2, high=MAX_GAUSS_POINTS)
    if options["hinge_offset"] >= radius:
        raise ConfigError("hinge_offset must be smaller than the radius",
                          where(mapping, "hinge_offset"))
    if root == "hingeless":
        structure = require(mapping, "structure", dict)
        check_keys(structure, ("beam", "n_modes", "modal_damping"))
        beam_data, beam_options = beam_data_from_mapping(require(structure, "beam", dict))
        # a cantilevered beam of n elements has 6 n free DOFs, so at most that many modes
        options["n_modes"] = as_integer(structure, "n_modes", default=2, low=1,
                                        high=6 * beam_options["n_elements"])
        options["modal_damping"] = _number(structure, "modal_damping", 0.0, minimum=0.0, maximum=1.0)
        tip = beam_options["elastic_offset"] + beam_data.length * math.cos(beam_options["precone"])
        if abs(tip - radius) > 1e-6 * radius:
            raise ConfigError(f"beam ends at r = {tip:g}, not at the radius {radius:g}",
                              where(structure, "beam"))
        options["beam"] = Beam(beam_data, name=options["name"] + "_blade", **beam_options)
    elif "structure" in mapping:
        raise ConfigError("structure is for hingeless rotors; set root: hingeless",
                          where(mapping, "structure"))
    n_harmonics = as_integer(mapping, "n_harmonics", default=2, low=1, high=MAX_HARMONICS)
    # the 2 N_h + 1 harmonics of a blade coordinate are independent on N_psi azimuth samples
    # only when N_psi > 2 N_h (otherwise the trim Jacobian is singular)
    n_azimuth = as_integer(mapping, "n_azimuth", default=0, low=0, high=MAX_AZIMUTHS)
    if 0 < n_azimuth <= 2 * n_harmonics:
        raise ConfigError(f"n_azimuth must exceed 2 n_harmonics = {2 * n_harmonics} (or be 0 for "
                          f"the default)", where(mapping, "n_azimuth"))
    analysis = {"n_harmonics": n_harmonics, "n_azimuth": n_azimuth or None,
                "gravity": _number(mapping, "gravity", 0.0, minimum=-MAX_GRAVITY, maximum=MAX_GRAVITY)}
    return RotorData(**options), analysis
