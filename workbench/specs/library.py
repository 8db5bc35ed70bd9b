"""The spec library as a user reads it: every registered spec, and one spec's parameters and
Level boundaries with their provenance (``design specs [NAME]``).

Pure data about the Spec classes of this stage (:func:`workbench.specs.base.list_specs`); no
YAML, no design.
"""
from __future__ import annotations

import math
import re
from typing import Any

from workbench.errors import SpecError
from workbench.specs.base import get_spec_class, list_specs


def format_value(value: Any) -> str:
    """A parameter value as a design file writes it (``[0.1, 12]``, ``null``, ``true``, ``0.01``).

    Parameters
    ----------
    value : any

    Returns
    -------
    str
    """
    if isinstance(value, bool):
        return "true" if value else "false"
    if value is None:
        return "null"
    if isinstance(value, float):
        if math.isinf(value):
            return "inf" if value > 0 else "-inf"
        return re.sub(r"e([+-])0*(\d)", lambda m: "e" + m.group(1).lstrip("+") + m.group(2), f"{value:g}")
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(format_value(v) for v in value) + "]"
    return str(value)


def _plain(value: Any) -> Any:
    """Tuples as lists (JSON output)."""
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    return value


def _family(cls) -> str:
    return cls.__module__.rsplit(".", 1)[-1]


def spec_library() -> list[dict[str, str]]:
    """Every registered spec, one row each.

    Returns
    -------
    list of dict
        ``name`` (CONDUIT), ``family`` (the module of ``workbench.specs`` it lives in),
        ``default_type`` and ``description``, sorted by name.
    """
    rows = []
    for name in list_specs():
        cls = get_spec_class(name)
        rows.append({"name": name, "family": _family(cls), "default_type": cls.default_type,
                     "description": cls.description})
    return rows


#: Axes a spec's per-axis defaults are looked up for.
REFERENCE_AXES = ("roll", "pitch", "yaw", "heave")


def _boundary_level(parameter: str) -> str | None:
    if "level12" in parameter:
        return "1/2"
    if "level23" in parameter:
        return "2/3"
    return None


def spec_reference(name: str) -> dict[str, Any]:
    """One spec's parameters and Level boundaries, with their provenance.

    Parameters
    ----------
    name : str
        CONDUIT name (``"StbMgG1"``).

    Returns
    -------
    dict
        ``name``, ``family``, ``default_type``, ``description``, ``summary`` (first line of the
        class docstring), ``parameters`` (``name``, ``default``, ``units``, ``kind``, ``meaning``,
        ``provenance``, in the spec's order) and ``boundaries``: the Level 1/2 and 2/3 boundary
        parameters (those named ``*level12*``/``*level23*``), first their defaults for every axis
        (``axis`` ``"all"``), then each axis of :data:`REFERENCE_AXES` whose default or
        provenance differs (``axis``, ``parameter``, ``level``, ``value``, ``units``,
        ``provenance``).

    Raises
    ------
    SpecError
        An unknown name (the message lists the known ones).
    """
    cls = get_spec_class(name)
    params = [{"name": key, "default": _plain(p.default), "units": p.unit, "kind": p.kind, "meaning": p.doc,
               "provenance": p.provenance} for key, p in cls.parameters.items()]
    bounds = [{"axis": "all", "parameter": key, "level": _boundary_level(key), "value": _plain(p.default),
               "units": p.unit, "provenance": p.provenance}
              for key, p in cls.parameters.items() if _boundary_level(key)]
    for axis in REFERENCE_AXES:
        try:
            spec = cls(axis)
        except SpecError:
            continue
        for key, p in cls.parameters.items():
            if not _boundary_level(key):
                continue
            value, prov = spec.params[key], spec.parameter_provenance.get(key, "")
            if _plain(value) != _plain(p.default) or prov != p.provenance:
                bounds.append({"axis": axis, "parameter": key, "level": _boundary_level(key),
                               "value": _plain(value), "units": p.unit, "provenance": prov})
    doc = (cls.__doc__ or "").strip().splitlines()
    return {"name": cls.name, "family": _family(cls), "default_type": cls.default_type,
            "description": cls.description, "summary": doc[0] if doc else "", "parameters": params,
            "boundaries": bounds}


__all__ = ["spec_library", "spec_reference", "format_value", "REFERENCE_AXES"]
