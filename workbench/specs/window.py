"""A spec's CONDUIT-like window as plain data: its plane, the Level 1/2 and 2/3 boundaries in it,
and the design's point or curve.

:meth:`workbench.specs.base.Spec.window` returns one of these for an evaluated result; the
report draws it (:mod:`workbench.report.spec_windows`). The spec library itself draws nothing and
imports no plotting library. Units are those of the axes named by the labels: frequencies rad/s,
phases deg, gains dB, times s, eigenvalues 1/s.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class LevelBands:
    """A one-dimensional spec: its value axis split into Level 1/2/3 bands.

    Attributes
    ----------
    value : float
        The design's value (units of ``unit``).
    level12, level23 : float
        Level 1/2 and Level 2/3 boundaries.
    bigger_is_better : bool
        Level 1 lies above ``level12`` (else below).
    label, unit : str
        Axis label and unit.
    log : bool
        Logarithmic value axis.
    """

    value: float
    level12: float
    level23: float
    bigger_is_better: bool
    label: str
    unit: str = ""
    log: bool = False


@dataclass(frozen=True)
class BoxRegions:
    """A two-dimensional spec whose Level regions are boxes (margins GM x PM, bandwidth x phase
    delay, T x tau).

    Attributes
    ----------
    level12 : (x_min, x_max, y_min, y_max)
        The Level 1 region (None for a side that is unbounded).
    level23 : (x_min, x_max, y_min, y_max)
        The Level 1 + 2 region (outside it: Level 3).
    point : (float, float)
        The design.
    xlabel, ylabel : str
        Axis labels with units.
    xlog : bool
        Logarithmic x axis.
    xlim, ylim : (float, float), optional
        The plane's extent (default: around the boundaries and the point).
    """

    level12: tuple
    level23: tuple
    point: tuple
    xlabel: str
    ylabel: str
    xlog: bool = False
    xlim: tuple | None = None
    ylim: tuple | None = None


@dataclass(frozen=True)
class NicholsZones:
    """The Nichols plane with nested exclusion zones around (-180 deg, 0 dB) and the loop's curve.

    Attributes
    ----------
    w : ndarray
        Frequencies of the curve, rad/s.
    curve : ndarray complex
        The loop transfer at ``w``.
    zones : tuple of (gm_db, pm_deg, level)
        Zone half-height (dB), half-width (deg) and the Level inside it, outermost first.
    worst : (float, float), optional
        The curve's worst point (phase deg in (-360, 0], gain dB).
    shape : {"ellipse", "diamond"}
        Zone outline (:func:`workbench.specs.nichols.nichols_gauge`).
    """

    w: np.ndarray
    curve: np.ndarray
    zones: tuple
    worst: tuple | None = None
    shape: str = "ellipse"


@dataclass(frozen=True)
class LineRegions:
    """A plane whose Level regions are separated by two polylines, worse above (OLOP).

    Attributes
    ----------
    line12, line23 : sequence of (x, y)
        Level 1/2 and Level 2/3 boundary polylines.
    point : (float, float)
        The design.
    xlabel, ylabel : str
    """

    line12: tuple
    line23: tuple
    point: tuple
    xlabel: str
    ylabel: str


@dataclass(frozen=True)
class SPlaneRegions:
    """Closed-loop eigenvalues in the s-plane with the Level regions of an eigenvalue spec.

    Attributes
    ----------
    eigenvalues : ndarray complex
        1/s.
    active : complex, optional
        The eigenvalue that sets the spec's value.
    xlim, ylim : (float, float)
        The plane's extent, 1/s and rad/s.
    real_part_levels : (float, float), optional
        Largest-real-part boundaries (Level 1 left of the first, Level 3 right of the second).
    damping_levels : (float, float), optional
        Damping-ratio boundaries (Level 1 above the first, Level 3 below the second and in the
        right half plane), drawn as wedges out to ``radius``.
    band : (float, float), optional
        Natural-frequency band of the spec (circles), rad/s.
    radius : float
        Extent of the damping wedges and the right-half-plane region, 1/s.
    """

    eigenvalues: np.ndarray
    active: complex | None
    xlim: tuple
    ylim: tuple
    real_part_levels: tuple | None = None
    damping_levels: tuple | None = None
    band: tuple | None = None
    radius: float = 1.0


#: Every kind of window a spec may describe.
WINDOW_KINDS = (LevelBands, BoxRegions, NicholsZones, LineRegions, SPlaneRegions)

__all__ = ["LevelBands", "BoxRegions", "NicholsZones", "LineRegions", "SPlaneRegions", "WINDOW_KINDS"]
