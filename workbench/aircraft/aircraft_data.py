"""Aircraft model files (YAML): bodies, controls/mixing, environment, sensors, trim options.

Shape (units fixed per file and written in it; docstrings quote SI)::

    name: example
    units: {length: m, mass: kg, time: s, angle: rad, stick: in}
    environment: {gravity: 9.80665, density: 1.225}
    controls:
      pilot: [dlat, dlon, dcol, dped]          # pilot stick inputs (trim unknowns, Eqn. 3.32)
      mixing: {rotor_right.collective: {dcol: 400.0, dlat: -50.0}, elevator.deflection: {dlon: 0.05}}
      offsets: {}                              # actuator values at zero stick
    bodies:
      - {name: fuselage, kind: fuselage, mass: 2000, inertia: {Ixx: 1500, Iyy: 4000, Izz: 5000},
         aero: {...}}                           # see workbench.aircraft.airframe
      - {name: wing_right, kind: wing, parent: fuselage, offset: [0, 0.5, 0],
         rotations: [{axis: 3, angle_deg: 90}, {axis: 1, angle_deg: 180}], beam: {...}}
      - {name: nacelle_right, kind: nacelle, parent: wing_right, station: 5.0, ...}
      - {name: rotor_right, kind: rotor, parent: nacelle_right, offset: [...],
         model: {type: point_force, force: [0, 0, -10000], controls: {...}}}
      - {name: rotor_main, kind: rotor, parent: fuselage, offset: [...], phase: 0.0,
         model: {type: blade_element, file: ../rotors/articulated_demo.yaml}}
    sensors:
      - {name: wingtip_right, body: wing_right, station: 5.0, offset: [0, 0, 0]}

A body's ``offset`` places its origin in the parent frame (for a wing parent: from the elastic
axis at ``station``, deformed section frame); ``rotations`` is the sequence from the parent's
frame to the body's (Eqn. A.2: axis 1, 2 or 3 and ``angle_deg``).
"""
from __future__ import annotations

from pathlib import Path
from typing import Any

from workbench.aircraft.assembly import Aircraft, Mixing
from workbench.aircraft.rotor_data import MAX_GRAVITY
from workbench.aircraft.tree import BodySpec, BodyTree, check_name, parse_rotations
from workbench.config import (YamlMap, as_mapping, as_number, as_text, as_text_list, as_vector,
                              check_keys, load_yaml, require, where)
from workbench.errors import ConfigError

KINDS = ("fuselage", "rigid", "wing", "nacelle", "surface", "rotor")
_COMMON = ("name", "kind", "parent", "offset", "rotations", "station")
_UNITS = ("length", "mass", "time", "angle", "force", "stick")


def load_aircraft(path: str | Path) -> Aircraft:
    """Read and assemble an aircraft model file.

    Parameters
    ----------
    path : path-like

    Returns
    -------
    Aircraft

    Raises
    ------
    ConfigError
        Located (``file:line: field ...``) for malformed entries, a missing parent, a cycle.
    """
    document = load_yaml(path)
    return aircraft_from_mapping(document, source=str(path))


def aircraft_from_mapping(doc: Any, source: str = "<input>") -> Aircraft:
    """Assemble an aircraft from a (located) mapping; see :func:`load_aircraft`."""
    if not isinstance(doc, dict):
        raise ConfigError("an aircraft file is a mapping with 'bodies'", source)
    check_keys(doc, ("name", "description", "source", "units", "environment", "controls",
                     "bodies", "sensors", "trim"), source)
    entries = require(doc, "bodies", list, source)
    specs = [_spec(entry, entries, k, source) for k, entry in enumerate(entries)]
    tree = BodyTree(specs)
    env = as_mapping(doc, "environment", source, default={})
    at = where(doc, "environment", source)
    check_keys(env, ("gravity", "density"), at)
    environment = {"gravity": as_number(env, "gravity", at, default=9.80665, low=0.0, high=MAX_GRAVITY),
                   "density": as_number(env, "density", at, default=1.225, low=0.0)}
    bodies = {spec.name: _body(spec, environment) for spec in specs}
    for spec in specs:
        partner = bodies[spec.name].mirror_of
        if partner is not None and (partner not in bodies or partner == spec.name):
            raise ConfigError(f"mirror_of names body {partner!r}, which is not another body of "
                              f"the aircraft", where(spec.data, "mirror_of", spec.location))
    controls = as_mapping(doc, "controls", source, default={})
    mixing = _mixing(controls, where(doc, "controls", source),
                     {a for body in bodies.values() for a in body.actuators})
    units = as_mapping(doc, "units", source, default={})
    check_keys(units, _UNITS, where(doc, "units", source))
    for key in ("description", "source"):
        as_text(doc, key, source, default=None)
    aircraft = Aircraft(tree, bodies, mixing, environment, _sensors(doc, bodies, source),
                        name=as_text(doc, "name", source, default=Path(source).stem),
                        units={k: as_text(units, k, where(doc, "units", source)) for k in units},
                        source=source)
    aircraft.trim_options = dict(as_mapping(doc, "trim", source, default={}))
    limits = {}
    table = as_mapping(controls, "limits", where(doc, "controls", source), default={})
    for key in table:
        low, high = as_vector(table, key, 2, source)
        if key not in aircraft.inputs or not low <= high:
            raise ConfigError(f"limits need an input name ({', '.join(aircraft.inputs)}) and "
                              f"[low, high]", where(table, key, source))
        limits[key] = (low, high)
    aircraft.control_limits = limits
    return aircraft


def _mixing(controls: Any, at: str, actuators: set) -> Mixing:
    """The pilot inputs and their linear mixing to the actuators (``controls`` of the file)."""
    check_keys(controls, ("pilot", "mixing", "offsets", "trim", "limits"), at)
    pilot = as_text_list(controls, "pilot", at, default=("dlat", "dlon", "dcol", "dped"))
    if len(set(pilot)) != len(pilot):
        raise ConfigError(f"pilot inputs must be distinct, got {list(pilot)}", where(controls, "pilot", at))
    table = as_mapping(controls, "mixing", at, default={})
    gains = {}
    for actuator in table:
        row = as_mapping(table, actuator, at)
        if actuator not in actuators:
            raise ConfigError(f"mixing drives actuator {actuator!r}, which no body has (actuators: "
                              f"{', '.join(sorted(actuators)) or 'none'})", where(table, actuator, at))
        for stick in row:
            if stick not in pilot:
                raise ConfigError(f"mixing of {actuator!r} uses pilot input {stick!r}, not one of "
                                  f"{', '.join(pilot)}", where(row, stick, at))
        gains[actuator] = {stick: as_number(row, stick, where(table, actuator, at)) for stick in row}
    offsets = as_mapping(controls, "offsets", at, default={})
    trim = as_text_list(controls, "trim", at, default=None)
    if trim is not None and not set(trim) <= set(pilot):
        raise ConfigError(f"trim inputs must be pilot inputs ({', '.join(pilot)}), got {list(trim)}",
                          where(controls, "trim", at))
    return Mixing(tuple(pilot), gains, {a: as_number(offsets, a, at) for a in offsets}, trim)


def _sensors(doc: Any, bodies: dict, source: str) -> list[dict]:
    """The sensor points (``sensors`` of the file), each ``{name, body, position | station, offset}``."""
    entries = doc.get("sensors")
    if entries is None:
        return []
    if not isinstance(entries, list):
        raise ConfigError("sensors must be a list of {name, body, ...}", where(doc, "sensors", source))
    sensors = []
    for k, sensor in enumerate(entries):
        loc = where(entries, k, source)
        check_keys(sensor, ("name", "body", "position", "station", "offset"), loc)
        name, body = as_text(sensor, "name", loc), as_text(sensor, "body", loc)
        if body not in bodies:
            raise ConfigError(f"sensor {name!r} is on body {body!r}, which does not exist", loc)
        clean = {"name": name, "body": body}
        for key in ("position", "offset"):
            if sensor.get(key) is not None:
                clean[key] = as_vector(sensor, key, 3, loc)
        if sensor.get("station") is not None:
            clean["station"] = as_number(sensor, "station", loc)
            length = bodies[body].data.length if bodies[body].spec.kind == "wing" else None
            if length is not None and not 0.0 <= clean["station"] <= length:
                raise ConfigError(f"station {clean['station']:g} is off wing {body!r} (0 to "
                                  f"{length:g})", where(sensor, "station", loc))
        sensors.append(clean)
    return sensors


def _own_fields(entry: Any) -> Any:
    """A body entry less the common fields, still located when the entry is (so that each kind's
    validation names the line of its own fields)."""
    data = {key: value for key, value in entry.items() if key not in _COMMON}
    if not isinstance(entry, YamlMap):
        return data
    located = YamlMap(data)
    located.source, located.line, located.path = entry.source, entry.line, entry.path
    located.key_lines = {k: v for k, v in entry.key_lines.items() if k in data}
    return located


def _spec(entry: Any, entries: Any, k: int, source: str = "<input>") -> BodySpec:
    loc = where(entries, k, source)
    if not isinstance(entry, dict):
        raise ConfigError("each body must be a mapping with name and kind", loc)
    name = check_name(as_text(entry, "name", loc), where(entry, "name", loc))
    kind = as_text(entry, "kind", loc)
    if kind not in KINDS:
        raise ConfigError(f"unknown body kind {kind!r} (kinds: {', '.join(KINDS)})",
                          where(entry, "kind", loc))
    parent = as_text(entry, "parent", loc, default=None)
    if kind == "fuselage" and parent is not None:
        raise ConfigError("the fuselage is the root of the tree and has no parent",
                          where(entry, "parent", loc))
    if kind != "fuselage" and parent is None:
        raise ConfigError(f"body {name!r} needs a parent", loc)
    offset = as_vector(entry, "offset", 3, loc, default=(0.0, 0.0, 0.0))
    rotations = parse_rotations(entry.get("rotations"), lambda i: where(entry, "rotations", loc)
                                if i is None else where(entry["rotations"], i, loc))
    station = as_number(entry, "station", loc, default=None)
    return BodySpec(name=name, kind=kind, parent=parent, offset=offset, rotations=rotations,
                    station=station, data=_own_fields(entry), location=loc)


def _body(spec: BodySpec, environment: dict):
    """Construct the body object of a spec (each kind validates its own data)."""
    if spec.kind == "fuselage":
        from workbench.aircraft.airframe import FuselageAero
        from workbench.aircraft.rigid_body import Fuselage
        _allowed(spec, ("mass", "inertia", "cg", "aero"))
        aero = as_mapping(spec.data, "aero", spec.location, default=None)
        return Fuselage(spec, FuselageAero.from_mapping(aero, spec) if aero else None)
    if spec.kind == "rigid":
        from workbench.aircraft.rigid_body import RigidMass
        _allowed(spec, ("mass", "inertia", "cg"))
        return RigidMass(spec)
    if spec.kind == "surface":
        from workbench.aircraft.airframe import LiftingSurface
        return LiftingSurface(spec)
    if spec.kind == "wing":
        from workbench.aircraft.wing import Wing
        return Wing(spec)
    if spec.kind == "nacelle":
        from workbench.aircraft.nacelle import Nacelle
        return Nacelle(spec)
    from workbench.aircraft.hub import PointForceRotor, RotorBody
    _allowed(spec, ("model", "phase", "mirror_of"))
    model = spec.data.get("model")
    if not isinstance(model, dict) or "type" not in model:
        raise ConfigError("a rotor needs model: {type: point_force | blade_element, ...}",
                          where(spec.data, "model", spec.location))
    at = where(spec.data, "model", spec.location)
    if as_text(model, "type", at, choices=("point_force", "blade_element")) == "point_force":
        check_keys(model, ("type", "force", "moment", "controls", "n_blades",
                           "rotation_speed", "direction"), at)
        return RotorBody(spec, PointForceRotor.from_mapping(model, at))
    from workbench.aircraft.rotor_adapter import rotor_model_from_mapping
    return RotorBody(spec, rotor_model_from_mapping(model, spec, environment))


def _allowed(spec: BodySpec, keys) -> None:
    for key in spec.data:
        if key not in keys:
            raise ConfigError(f"unknown field {key!r} for a {spec.kind} body (allowed: "
                              f"{', '.join(_COMMON + tuple(keys))})", where(spec.data, key, spec.location))
