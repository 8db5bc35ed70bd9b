"""Airfoil section coefficients C_L, C_D, C_M as smooth CasADi functions (Eqns. 2.99-2.100).

The blade-element aerodynamics of :mod:`workbench.aircraft.rotor` needs section coefficients
that CasADi can differentiate exactly, so every :class:`Airfoil` gives ``lift``, ``drag`` and
``moment`` as functions of angle of attack (rad) and Mach number that accept CasADi symbols:

* :func:`analytic_airfoil` -- the smooth default: thin-airfoil lift slope ``a`` (2 pi per rad
  unless given), optionally Prandtl-Glauert corrected, blended smoothly into a flat plate
  beyond a stall angle. With ``sigma = (1 + tanh(k (alpha^2 - alpha_s^2))) / 2`` (``k`` set
  so the blend is about 2 deg wide),

      C_L = (1 - sigma) a alpha + sigma sin(2 alpha)
      C_D = cd0 + cd2 alpha^2 + sigma 2 sin^2(alpha)
      C_M = cm0

  ``sin 2 alpha`` and ``2 sin^2 alpha`` are the flat-plate (Newtonian) post-stall values, so the
  model stays bounded and smooth at any angle (reverse flow, hub region). Without a stall
  angle the linear ``a alpha`` holds at all angles (the closed-form comparisons use that).
  Optional refinements (defaults leave the above unchanged): a zero-lift angle ``alpha_0``
  (``alpha`` above is then ``alpha - alpha_0``, a cambered section); a broadside drag
  ``C_D90`` other than 2 (the flat plate of normal force ``C_N = C_D90 sin alpha``:
  ``sigma (C_D90/2) sin 2 alpha`` and ``sigma C_D90 sin^2 alpha``; Hoerner, Fluid-Dynamic
  Drag, 1965, p. 3-16: 1.98 for a two-dimensional plate); and the post-stall travel of the
  centre of pressure from the quarter chord to mid chord broadside,
  ``C_M = (1 - sigma) cm0 - sigma C_N x_cp``, ``x_cp = |sin alpha| / 4`` chords aft of the
  quarter chord (a flat plate's normal force acts near mid chord at 90 deg).
* :func:`table_airfoil` -- tables ``C(alpha, M)`` interpolated by a CasADi ``bspline``
  interpolant (cubic in alpha when there are at least four angles, cubic or linear in Mach),
  which is twice differentiable so exact Jacobians exist.

YAML (inside a rotor file, see :mod:`workbench.aircraft.rotor`)::

    airfoils:
      thin: {type: analytic, lift_slope: 5.73, cd0: 0.008, cd2: 0.3, stall_angle_deg: 15}
      vr12:
        alpha_deg: [-180, -10, 0, 10, 180]     # strictly increasing
        mach: [0.0, 0.5]                        # optional (one table if absent)
        cl: [[...], ...]                        # one row per alpha, one column per Mach
        cd: [[...], ...]
        cm: [[...], ...]                        # optional, default 0
      naca0012: {table: naca0012.csv}           # CSV columns alpha_deg, mach, cl, cd[, cm]
"""
from __future__ import annotations

import csv
import math
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable

import casadi as ca
import numpy as np

from workbench.config import as_number, as_text, as_vector, check_keys, load_yaml, note_input, where
from workbench.errors import ConfigError

Coefficient = Callable[[Any, Any], Any]


@dataclass(frozen=True)
class Airfoil:
    """Section aerodynamic coefficients of one airfoil.

    Parameters
    ----------
    name : str
        Name used by blade stations.
    lift : callable
        ``lift(alpha, mach) -> C_L``; alpha in rad, both may be CasADi symbols.
    drag : callable
        ``drag(alpha, mach) -> C_D``.
    moment : callable
        ``moment(alpha, mach) -> C_M`` about the aerodynamic centre, positive nose up.
    lift_slope : float
        Lift-curve slope at small angles, 1/rad (the ``a`` of the quasi-steady terms of
        Sec. 2.5.8.1).
    """

    name: str
    lift: Coefficient
    drag: Coefficient
    moment: Coefficient
    lift_slope: float

    def coefficients(self, alpha, mach) -> tuple[Any, Any, Any]:
        """``(C_L, C_D, C_M)`` at ``alpha`` (rad) and ``mach``."""
        return self.lift(alpha, mach), self.drag(alpha, mach), self.moment(alpha, mach)


def analytic_airfoil(name: str = "thin", lift_slope: float = 2.0 * math.pi, cd0: float = 0.0,
                     cd2: float = 0.0, cm0: float = 0.0, stall_angle: float | None = None,
                     compressibility: bool = False, zero_lift_angle: float = 0.0,
                     normal_drag: float = 2.0, post_stall_moment: bool = False) -> Airfoil:
    """Smooth analytic airfoil (thin-airfoil slope, optional flat-plate post-stall blend).

    Parameters
    ----------
    name : str
        Airfoil name.
    lift_slope : float
        ``a``, 1/rad (> 0); 2 pi is thin-airfoil theory.
    cd0, cd2 : float
        Profile drag ``cd0 + cd2 alpha^2`` (alpha in rad).
    cm0 : float
        Constant pitching moment about the aerodynamic centre.
    stall_angle : float, optional
        Angle (rad) around which lift blends into the flat plate; ``None`` keeps ``a alpha``.
    compressibility : bool
        Divide the slope by ``sqrt(1 - M^2)`` (Prandtl-Glauert; M is limited to 0.95).
    zero_lift_angle : float
        ``alpha_0``, rad (negative for positive camber); every formula uses ``alpha - alpha_0``.
    normal_drag : float
        ``C_D90``, the post-stall flat plate's broadside drag (> 0; 2 is Newtonian).
    post_stall_moment : bool
        Move the post-stall normal force's centre of pressure aft towards mid chord.

    Returns
    -------
    Airfoil
    """
    if not lift_slope > 0.0:
        raise ConfigError(f"lift_slope must be positive, got {lift_slope!r}",
                          f"airfoil {name}: field lift_slope")
    if not normal_drag > 0.0:
        raise ConfigError(f"normal_drag must be positive, got {normal_drag!r}",
                          f"airfoil {name}: field normal_drag")

    def slope(mach):
        if not compressibility:
            return lift_slope
        m2 = ca.fmin(mach**2, 0.95**2)
        return lift_slope / ca.sqrt(1.0 - m2)

    def blend(alpha):
        if stall_angle is None:
            return 0.0
        # Transition about 2 deg wide in alpha around the stall angle.
        k = 1.0 / (stall_angle * math.radians(2.0))
        return 0.5 * (1.0 + ca.tanh(k * (alpha**2 - stall_angle**2)))

    def lift(alpha, mach):
        alpha = alpha - zero_lift_angle
        s = blend(alpha)
        return (1.0 - s) * slope(mach) * alpha + s * 0.5 * normal_drag * ca.sin(2.0 * alpha)

    def drag(alpha, mach):
        alpha = alpha - zero_lift_angle
        return cd0 + cd2 * alpha**2 + blend(alpha) * normal_drag * ca.sin(alpha) ** 2

    def moment(alpha, mach):
        if not post_stall_moment:
            return cm0 + 0.0 * alpha
        alpha = alpha - zero_lift_angle
        s = blend(alpha)
        sine = ca.sin(alpha)
        # |sin| smoothed so that the coefficient stays twice differentiable at zero
        return (1.0 - s) * cm0 - s * normal_drag * sine * ca.sqrt(sine**2 + 1e-8) / 4.0

    return Airfoil(name, lift, drag, moment, float(lift_slope))


def table_airfoil(name: str, alpha: np.ndarray, cl: np.ndarray, cd: np.ndarray,
                  cm: np.ndarray | None = None, mach: np.ndarray | None = None,
                  location: str | None = None) -> Airfoil:
    """Airfoil from tables, interpolated by CasADi ``bspline`` (exact derivatives).

    Parameters
    ----------
    name : str
        Airfoil name.
    alpha : array_like
        Angles of attack, rad, strictly increasing (>= 2 values).
    cl, cd, cm : array_like
        Coefficients, shape ``(n_alpha,)`` without ``mach`` or ``(n_alpha, n_mach)``.
        ``cm`` defaults to zero.
    mach : array_like, optional
        Mach numbers, strictly increasing.
    location : str, optional
        Where the table came from, for error messages.

    Returns
    -------
    Airfoil
        ``lift_slope`` is the table's slope at the angle nearest zero (first Mach).

    Raises
    ------
    ConfigError
        Non-monotonic alpha or Mach, wrong table shapes, non-finite values.
    """
    loc = location or f"airfoil {name}"
    alpha = np.asarray(alpha, dtype=float).ravel()
    _check_increasing(alpha, "alpha", loc)
    grids = [alpha]
    if mach is not None:
        mach = np.asarray(mach, dtype=float).ravel()
        _check_increasing(mach, "mach", loc)
        grids.append(mach)
    shape = tuple(g.size for g in grids)
    tables = {}
    for label, values in (("cl", cl), ("cd", cd), ("cm", np.zeros(shape) if cm is None else cm)):
        values = np.asarray(values, dtype=float)
        if values.size != int(np.prod(shape)):
            raise ConfigError(f"table {label} has {values.size} values; expected "
                              f"{' x '.join(map(str, shape))} (alpha x mach)", loc)
        values = values.reshape(shape)
        if not np.all(np.isfinite(values)):
            raise ConfigError(f"table {label} holds a non-finite value", loc)
        tables[label] = values
    degree = [3 if g.size >= 4 else 1 for g in grids]
    # a CasADi function name is letters, digits and single underscores (a file stem may be
    # "naca-0012"); the name only labels the interpolant
    stem = "_".join(re.findall(r"[A-Za-z0-9]+", name)) or "airfoil"
    stem = stem if stem[0].isalpha() else f"airfoil_{stem}"
    functions = {label: ca.interpolant(f"{stem}_{label}", "bspline", grids,
                                       values.ravel(order="F"), {"degree": degree})
                 for label, values in tables.items()}

    def make(function: ca.Function) -> Coefficient:
        if mach is None:
            return lambda a, m: function(a)
        return lambda a, m: function(ca.vertcat(a, m))

    i0 = int(np.argmin(np.abs(alpha)))
    j0 = min(max(i0, 1), alpha.size - 1)
    slope = float((tables["cl"].reshape(alpha.size, -1)[j0, 0]
                   - tables["cl"].reshape(alpha.size, -1)[j0 - 1, 0]) / (alpha[j0] - alpha[j0 - 1]))
    return Airfoil(name, make(functions["cl"]), make(functions["cd"]), make(functions["cm"]),
                   slope if slope > 0.0 else 2.0 * math.pi)


def _check_increasing(values: np.ndarray, label: str, loc: str) -> None:
    if values.size < 2:
        raise ConfigError(f"{label} needs at least two values", loc)
    if not np.all(np.isfinite(values)):
        raise ConfigError(f"{label} holds a non-finite value", loc)
    steps = np.diff(values)
    if np.any(steps <= 0.0):
        i = int(np.flatnonzero(steps <= 0.0)[0]) + 1
        raise ConfigError(f"{label} must be strictly increasing: {values[i]:g} follows "
                          f"{values[i - 1]:g} (entry {i})", loc)


ANALYTIC_FIELDS = ("type", "lift_slope", "cd0", "cd2", "cm0", "stall_angle_deg",
                   "zero_lift_angle_deg", "normal_drag", "post_stall_moment", "source",
                   "compressibility")
TABLE_FIELDS = ("alpha_deg", "mach", "cl", "cd", "cm")


def airfoil_from_mapping(name: str, mapping: Any, base: Path | None = None) -> Airfoil:
    """One airfoil from a (located) YAML mapping; see the module docstring.

    Parameters
    ----------
    name : str
        Airfoil name (the mapping's key).
    mapping : mapping
        ``{type: analytic, ...}``, an inline table or ``{table: file.csv}``.
    base : Path, optional
        Folder relative table files are resolved against.

    Returns
    -------
    Airfoil

    Raises
    ------
    ConfigError
        Located at the offending field (non-monotonic alpha: the alpha entry's line).
    """
    if not isinstance(mapping, dict):
        raise ConfigError("an airfoil must be a mapping", where(mapping))
    if "table" in mapping:
        check_keys(mapping, ("table",))
        path = Path(as_text(mapping, "table"))
        if base is not None and not path.is_absolute():
            path = base / path
        return load_airfoil_csv(path, name)
    if as_text(mapping, "type", default="table", choices=("analytic", "table")) == "analytic":
        check_keys(mapping, ANALYTIC_FIELDS)
        as_text(mapping, "source", default=None)
        values = {key: as_number(mapping, key, default=None, low=0.0) for key in ("cd0", "cd2")}
        for key in ("lift_slope", "cm0", "normal_drag"):
            values[key] = as_number(mapping, key, default=None)
        # the blend is centred on the stall angle and about 2 deg wide (a zero angle divides by
        # zero); a stall beyond 90 deg is no stall
        stall = as_number(mapping, "stall_angle_deg", default=None, low=0.0, high=90.0, open_low=True)
        zero_lift = math.radians(as_number(mapping, "zero_lift_angle_deg", default=0.0, low=-90.0, high=90.0))
        try:
            return analytic_airfoil(name, stall_angle=None if stall is None else math.radians(stall),
                                    compressibility=_flag(mapping, "compressibility"),
                                    zero_lift_angle=zero_lift,
                                    post_stall_moment=_flag(mapping, "post_stall_moment"),
                                    **{k: v for k, v in values.items() if v is not None})
        except ConfigError as exc:
            field = "normal_drag" if "normal_drag" in exc.message else "lift_slope"
            raise ConfigError(exc.message, where(mapping, field)) from None
    check_keys(mapping, TABLE_FIELDS + ("type", "source"))
    for key in ("alpha_deg", "cl", "cd"):
        if key not in mapping:
            raise ConfigError(f"missing required field {key!r} of a table airfoil", where(mapping))
    alpha = np.array(as_vector(mapping, "alpha_deg"))
    steps = np.diff(alpha)
    if np.any(steps <= 0.0):
        i = int(np.flatnonzero(steps <= 0.0)[0]) + 1
        raise ConfigError(f"alpha_deg must be strictly increasing: {alpha[i]:g} follows "
                          f"{alpha[i - 1]:g}", where(mapping["alpha_deg"], i))
    if np.any(np.abs(alpha) > 180.0):
        raise ConfigError("alpha_deg must lie within +-180 deg", where(mapping, "alpha_deg"))
    mach = np.array(as_vector(mapping, "mach")) if "mach" in mapping else None
    if mach is not None and (np.any(np.diff(mach) <= 0.0) or np.any(mach < 0.0)):
        i = int(np.flatnonzero(np.diff(mach) <= 0.0)[0]) + 1 if np.any(np.diff(mach) <= 0.0) else None
        raise ConfigError("mach must be non-negative and strictly increasing",
                          where(mapping["mach"], i) if i is not None else where(mapping, "mach"))
    tables = {key: _numbers(mapping, key) for key in ("cl", "cd", "cm") if key in mapping}
    return table_airfoil(name, np.radians(alpha), tables["cl"], tables["cd"], tables.get("cm"),
                         mach, location=where(mapping))


def _flag(mapping: Any, key: str) -> bool:
    """An optional true/false field (default false)."""
    value = mapping.get(key, False)
    if not isinstance(value, bool):
        raise ConfigError(f"expected true or false, got {value!r}"[:200], where(mapping, key))
    return value


def load_airfoil_file(path: str | Path, name: str | None = None) -> Airfoil:
    """One airfoil from its own file (``models/airfoils/``), shared by several aircraft.

    Parameters
    ----------
    path : str or Path
        A YAML file holding one airfoil mapping (as in a rotor file's ``airfoils``, plus an
        optional ``source`` citation) or a CSV table (see :func:`load_airfoil_csv`).
    name : str, optional
        Airfoil name; default the file's stem.

    Returns
    -------
    Airfoil

    Raises
    ------
    ConfigError
        Missing or unreadable file, bad airfoil data (located in the file).
    """
    path = Path(path)
    name = name or path.stem
    if path.suffix.lower() == ".csv":
        return load_airfoil_csv(path, name)
    if not path.is_file():
        raise ConfigError(f"airfoil file not found: {path}", str(path))
    return airfoil_from_mapping(name, load_yaml(path), base=path.parent)


def _numbers(mapping: Any, key: str) -> np.ndarray:
    value = mapping[key]
    try:
        array = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise ConfigError(f"expected numbers (a list or a list of rows), got {value!r}",
                          where(mapping, key)) from None
    if array.ndim == 0 or not np.all(np.isfinite(array)):
        raise ConfigError("expected a list of finite numbers", where(mapping, key))
    return array


def load_airfoil_csv(path: str | Path, name: str | None = None) -> Airfoil:
    """Airfoil table from a CSV file with columns ``alpha_deg, mach, cl, cd[, cm]``.

    Rows may come in any order; they must fill the full ``alpha x mach`` grid.

    Raises
    ------
    ConfigError
        Unreadable file, missing columns, an incomplete grid (with the file and row).
    """
    path = Path(path)
    name = name or path.stem
    try:
        with path.open(newline="", encoding="utf-8-sig") as fh:
            rows = list(csv.DictReader(fh))
    except OSError as exc:
        raise ConfigError(f"cannot read airfoil table ({exc.strerror})", str(path)) from None
    except (UnicodeDecodeError, csv.Error) as exc:
        raise ConfigError(f"not a UTF-8 CSV table ({exc})", str(path)) from None
    note_input(path)
    needed = ("alpha_deg", "mach", "cl", "cd")
    if not rows or any(col not in rows[0] for col in needed):
        raise ConfigError(f"airfoil table needs columns {', '.join(needed)} (optional cm)",
                          f"{path}:1")
    records = []
    for line, row in enumerate(rows, start=2):
        try:
            records.append(tuple(float(row[c]) for c in needed)
                           + (float(row.get("cm") or 0.0),))
        except (TypeError, ValueError):
            raise ConfigError("expected numbers in every column", f"{path}:{line}") from None
    data = np.array(records)
    alphas, machs = np.unique(data[:, 0]), np.unique(data[:, 1])
    grid = np.full((alphas.size, machs.size, 3), np.nan)
    for rec in data:
        grid[np.searchsorted(alphas, rec[0]), np.searchsorted(machs, rec[1])] = rec[2:]
    if np.isnan(grid).any():
        raise ConfigError(f"table does not fill the alpha x mach grid ({alphas.size} x "
                          f"{machs.size})", str(path))
    mach = machs if machs.size > 1 else None
    squeeze = (lambda a: a[:, 0]) if mach is None else (lambda a: a)
    return table_airfoil(name, np.radians(alphas), squeeze(grid[..., 0]), squeeze(grid[..., 1]),
                         squeeze(grid[..., 2]), mach, location=str(path))
