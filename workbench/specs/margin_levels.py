"""The broken-loop margin requirements of Table 6.1: the one table of their levels and ranges.

Two frequency ranges, each with its gain/phase margin requirement (Table 6.1 and Sec. 6.2 of the
dissertation, [D]):

- ``"rigid"``: 6 dB / 45 deg at the Level 1/2 boundary, "as set by MIL-F-9490D" (Sec. 6.2), over
  0.1-12 rad/s (the rigid-body Nichols range of Fig. 6.51);
- ``"structural"``: 8 dB / 60 deg, the "tighter stability margin requirements for frequencies
  near the structural modes" (Sec. 6.2; Table 6.1 rows StbMgG2 and NicMgSt), over 10-40 rad/s
  (the structural Nichols range of Fig. 6.52).

The Level 2/3 values are in no source we could read (MIL-F-9490D's table is not available,
``reference/hq_boundaries.md``): assumed half the Level 1/2 values. The gain/phase margin specs
(StbMgG1/G2, :mod:`workbench.specs.stability`) read the levels as margins, the Nichols specs
(NicMgG1/St, :mod:`workbench.specs.nichols`) as the half-height and half-width of their exclusion
zones (Fig. 6.12: the zone is sized by the GM/PM requirement), the crossover specs
(:mod:`workbench.specs.crossover`) the rigid-body range, and the report its defaults for a design
without margin specs.
"""
from __future__ import annotations

from typing import Any

from workbench.specs.base import Parameter

#: ``range name -> parameter -> (value, provenance)``; gains in dB, phases in deg, ranges in rad/s.
MARGIN_LEVELS: dict[str, dict[str, tuple[Any, str]]] = {
    "rigid": {
        "gm_level12": (6.0, "D: Table 6.1, Sec. 6.2 (MIL-F-9490D)"),
        "pm_level12": (45.0, "D: Table 6.1, Sec. 6.2 (MIL-F-9490D)"),
        "gm_level23": (3.0, "assumed: half the Level 1/2 value (MIL-F-9490D table not found)"),
        "pm_level23": (22.5, "assumed: half the Level 1/2 value (MIL-F-9490D table not found)"),
        "w_range": ((0.1, 12.0), "D: rigid-body Nichols range, Fig. 6.51 caption (0.1-12 rad/s)"),
    },
    "structural": {
        "gm_level12": (8.0, "D: Table 6.1, Sec. 6.2"),
        "pm_level12": (60.0, "D: Table 6.1, Sec. 6.2"),
        "gm_level23": (4.0, "assumed: half the Level 1/2 value"),
        "pm_level23": (30.0, "assumed: half the Level 1/2 value"),
        "w_range": ((10.0, 40.0), "D: structural Nichols range, Fig. 6.52 caption (10-40 rad/s)"),
    },
}


def margin_level(range_name: str, key: str) -> Any:
    """The value of one entry of :data:`MARGIN_LEVELS` (``margin_level("rigid", "gm_level12")``
    is 6.0 dB)."""
    return MARGIN_LEVELS[range_name][key][0]


#: Units of the entries of :data:`MARGIN_LEVELS`.
MARGIN_UNITS = {"gm_level12": "dB", "pm_level12": "deg", "gm_level23": "dB", "pm_level23": "deg",
                "w_range": "rad/s"}


def margin_parameter(range_name: str, key: str, meaning: str) -> Parameter:
    """One entry of :data:`MARGIN_LEVELS` as a spec parameter (value, unit, provenance).

    Parameters
    ----------
    range_name : {"rigid", "structural"}
    key : str
        ``gm_level12``, ``pm_level12``, ``gm_level23``, ``pm_level23`` or ``w_range``.
    meaning : str
        What the parameter means for the spec.

    Returns
    -------
    Parameter
    """
    value, provenance = MARGIN_LEVELS[range_name][key]
    return Parameter(value, MARGIN_UNITS[key], provenance, meaning, "range" if key == "w_range" else "number")


def margin_parameters(range_name: str, meanings: dict[str, str]) -> dict[str, Parameter]:
    """The spec parameters of one range's requirement, in the table's order, with its values,
    units and provenance.

    Parameters
    ----------
    range_name : {"rigid", "structural"}
    meanings : dict
        Parameter -> what it means for the spec (a margin, or a zone half-height).

    Returns
    -------
    dict of Parameter
    """
    return {key: margin_parameter(range_name, key, meanings[key]) for key in MARGIN_LEVELS[range_name]}


__all__ = ["MARGIN_LEVELS", "MARGIN_UNITS", "margin_level", "margin_parameter", "margin_parameters"]
