"""Functions behind ``design trim``, ``design linearize``, ``design modes`` and the
``plant: {aircraft: ..., condition: ...}`` section of a design file.

Speeds are given in knots and converted to the model's velocity unit (``units.length`` of the
model file: ``m`` or ``ft``); angles in degrees on the command line, radians inside.
"""
from __future__ import annotations

import hashlib
import json
import math
from importlib import metadata
from pathlib import Path
from typing import Any, Mapping, Sequence

import numpy as np
import pandas as pd

from workbench.aircraft.aircraft_data import load_aircraft
from workbench.aircraft.linearize import linearize
from workbench.aircraft.trim import TrimCondition, trim
from workbench.config import atomic_write, check_writable, recording_inputs
from workbench.errors import ConfigError, WorkbenchError
from workbench.lti.linear_model import LinearModel

_KNOT = {"m": 0.5144444444444445, "ft": 1.6878098571011957}


def _condition(aircraft, speed_kt: float, climb_deg: float, turn_rate_deg_s: float,
               nacelle_deg: dict | None = None) -> TrimCondition:
    for label, value, low, high in (("speed_kt (--speed)", speed_kt, 0.0, math.inf),
                                    ("climb_deg (--climb)", climb_deg, -90.0, 90.0),
                                    ("turn_rate_deg_s (--turn-rate)", turn_rate_deg_s, -math.inf, math.inf),
                                    *((f"nacelle angle {k} (--nacelle)", v, -math.inf, math.inf)
                                      for k, v in (nacelle_deg or {}).items())):
        if not (isinstance(value, (int, float)) and math.isfinite(value) and low <= value <= high
                and not (high == 90.0 and abs(value) == 90.0)):
            bounds = {0.0: ">= 0", -90.0: "strictly between -90 and 90"}.get(low, "finite")
            raise ConfigError(f"{label} must be a number {bounds}, got {value!r}", "trim condition")
    unit = aircraft.units.get("length", "m")
    if unit not in _KNOT:
        raise ConfigError(f"units.length must be m or ft to convert knots, got {unit!r}",
                          f"{aircraft.source}: field units.length")
    return TrimCondition(speed=float(speed_kt) * _KNOT[unit], climb=np.deg2rad(climb_deg),
                         turn_rate=np.deg2rad(turn_rate_deg_s),
                         nacelle_angles={k: np.deg2rad(v) for k, v in (nacelle_deg or {}).items()})


def _check_nacelles(aircraft, nacelle_deg: dict | None) -> None:
    known = [n for n, b in aircraft.bodies.items() if b.hinge_state is not None]
    for name in nacelle_deg or {}:
        if name not in known:
            raise ConfigError(f"no nacelle {name!r} to set (nacelles: "
                              f"{', '.join(known) or 'none'})", aircraft.source)


def trim_command(model_path, speed_kt: float = 0.0, climb_deg: float = 0.0,
                 turn_rate_deg_s: float = 0.0, progress=None,
                 nacelle_deg: dict | None = None) -> dict:
    """Trim a model file at a condition.

    ``nacelle_deg`` sets nacelle hinge angles by body name (deg from the file's geometry;
    default each nacelle's ``trim_angle_deg``).

    Returns
    -------
    dict
        ``{"model", "condition", "unknowns" (name -> value; angles also as <name>_deg),
        "max_residual", "iterations", "method", "seconds", "residuals"}`` (JSON-ready).

    Raises
    ------
    WorkbenchError
        ConfigError for the file, TrimError for the trim (the CLI prints it and exits 2).
    """
    aircraft = load_aircraft(model_path)
    _check_nacelles(aircraft, nacelle_deg)
    result = trim(aircraft, _condition(aircraft, speed_kt, climb_deg, turn_rate_deg_s,
                                       nacelle_deg), progress=progress)
    unknowns = dict(result.unknowns)
    for key in ("alpha", "beta", "phi", "theta"):
        if key in unknowns:
            unknowns[f"{key}_deg"] = float(np.rad2deg(unknowns[key]))
    return {"model": str(model_path),
            "condition": {"speed_kt": speed_kt, "climb_deg": climb_deg,
                          "turn_rate_deg_s": turn_rate_deg_s,
                          "nacelle_deg": dict(nacelle_deg or {})},
            "unknowns": unknowns, "max_residual": result.max_residual,
            "iterations": result.iterations, "method": result.method,
            "seconds": result.seconds, "residuals": result.residuals}


def linearize_command(model_path, out_path=None, speed_kt: float = 0.0, climb_deg: float = 0.0,
                      turn_rate_deg_s: float = 0.0, reduce: Sequence[str] | None = None,
                      mbc: bool = True, symmetric: bool = True,
                      nacelle_deg: dict | None = None) -> LinearModel:
    """Trim and linearize a model file; save the LinearModel (``.npz``) when ``out_path``.

    ``nacelle_deg``: nacelle hinge angles by body name, deg (see :func:`trim_command`).
    The output file is checked for writability before the trim starts (an ``OutputError``).
    """
    if out_path is not None:
        check_writable(out_path, location=f"--out {out_path}")
    aircraft = load_aircraft(model_path)
    _check_nacelles(aircraft, nacelle_deg)
    result = trim(aircraft, _condition(aircraft, speed_kt, climb_deg, turn_rate_deg_s,
                                       nacelle_deg))
    model = linearize(aircraft, result.point, mbc=mbc, symmetric=symmetric, reduce=reduce)
    model = model.replace(metadata={**dict(model.metadata),
                                    "condition": {"speed_kt": speed_kt, "climb_deg": climb_deg,
                                                  "turn_rate_deg_s": turn_rate_deg_s,
                                                  "nacelle_deg": dict(nacelle_deg or {})}})
    if out_path is not None:
        model.save(out_path)
    return model


def modes_command(model_path, speed_kt: float = 0.0) -> pd.DataFrame:
    """In-vacuo beam modes of every flexible body and the coupled aircraft's modes at trim.

    Returns
    -------
    pandas.DataFrame
        Columns ``source`` (``in-vacuo <body>`` or ``coupled``), ``name``, ``frequency_rad_s``,
        ``frequency_hz``, ``damping``.
    """
    aircraft = load_aircraft(model_path)
    rows = []
    for body in aircraft.bodies.values():
        if body.modes is None:
            continue
        for label, freq in zip(body.mode_labels, body.modes.frequencies):
            rows.append({"source": f"in-vacuo {body.name}", "name": label,
                         "frequency_rad_s": float(freq), "frequency_hz": float(freq) / (2 * np.pi),
                         "damping": 0.0})
    model = linearize_command(model_path, speed_kt=speed_kt)
    eig = np.linalg.eig(model.A)
    for k, lam in enumerate(eig.eigenvalues):
        if lam.imag < 0:
            continue
        wn = abs(lam)
        vec = np.abs(eig.eigenvectors[:, k])
        name = model.states[int(np.argmax(vec))]
        rows.append({"source": "coupled", "name": name, "frequency_rad_s": float(wn),
                     "frequency_hz": float(wn) / (2 * np.pi),
                     "damping": float(-lam.real / wn) if wn > 0 else 0.0})
    return pd.DataFrame(rows)


def cached_aircraft_plant(model_path, condition: Mapping[str, Any] | None = None,
                          reduce: Sequence | None = None, cache_dir=None) -> LinearModel:
    """An aircraft model trimmed and linearized at a condition, through a content-keyed cache.

    An entry of ``cache_dir`` is named by the SHA-256 of the model file's content, the condition,
    ``reduce`` and the code that builds plants (:func:`_plant_key`), and holds beside the model
    the content digest of every file the build read (``<entry>.inputs.json``: the model file,
    the files it includes, airfoil tables, mode shapes); it is used only while all of them are
    unchanged, so editing an included airfoil file trims afresh.

    Parameters
    ----------
    model_path : path-like
        The aircraft model file.
    condition : mapping, optional
        ``speed_kt`` (kt), ``climb_deg`` (deg), ``turn_rate_deg_s`` (deg/s), ``nacelle_deg``
        ({nacelle: deg}); missing entries take :func:`linearize_command`'s defaults.
    reduce : sequence of state groups, optional
        Quasi-static reduction (see :func:`linearize_command`).
    cache_dir : path-like, optional
        Folder of the cache; ``None`` trims every time.

    Returns
    -------
    LinearModel

    Raises
    ------
    ConfigError
        The model file does not exist; or what the trim raises.
    """
    path = Path(model_path)
    if not path.is_file():
        raise ConfigError("aircraft model file not found", str(path))
    condition = dict(condition or {})
    reduce = list(reduce or [])
    cache = None
    if cache_dir is not None:
        cache = Path(cache_dir) / f"{path.stem}_{_plant_key(path, condition, reduce)}.npz"
        model = _cached_plant(cache)
        if model is not None:
            return model
    nacelles = {str(k): float(v) for k, v in (condition.pop("nacelle_deg", {}) or {}).items()}
    with recording_inputs() as inputs:
        model = linearize_command(path, None, reduce=reduce or None, nacelle_deg=nacelles or None,
                                  **{k: float(v) for k, v in condition.items()})
    if cache is not None:
        cache.parent.mkdir(parents=True, exist_ok=True)
        model.save(cache)
        manifest = {"inputs": {str(p): _file_digest(p) for p in sorted(inputs | {path.resolve()})}}
        atomic_write(cache.with_suffix(".inputs.json"), json.dumps(manifest, indent=1) + "\n")
    return model


def _file_digest(path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def _code_digest() -> str:
    """Digest of the package version and the source of the stages that build a plant (config,
    lti, aircraft): a cached plant is stale when that code changes, installed or editable."""
    root = Path(__file__).resolve().parents[1]
    try:
        version = metadata.version("workbench")
    except metadata.PackageNotFoundError:
        version = "unknown"
    h = hashlib.sha256(version.encode())
    for src in [root / "config.py", *sorted((root / "lti").glob("*.py")), *sorted((root / "aircraft").glob("*.py"))]:
        h.update(src.name.encode() + src.read_bytes())
    return h.hexdigest()


def _plant_key(path: Path, condition: dict, reduce: list) -> str:
    """The cache entry's name: model file content, condition, ``reduce`` and code digest."""
    return hashlib.sha256(path.read_bytes() + json.dumps(
        {"condition": condition, "reduce": reduce, "code": _code_digest()}, sort_keys=True).encode()).hexdigest()[:20]


def _cached_plant(cache: Path) -> LinearModel | None:
    """The cached plant, if its entry exists and every input file it recorded is unchanged."""
    manifest_path = cache.with_suffix(".inputs.json")
    if not (cache.is_file() and manifest_path.is_file()):
        return None
    try:
        inputs = json.loads(manifest_path.read_text())["inputs"]
        if any(not Path(p).is_file() or _file_digest(p) != digest for p, digest in inputs.items()):
            return None
        return LinearModel.load(cache)
    except (OSError, ValueError, KeyError, TypeError, WorkbenchError):
        return None          # a damaged entry is rebuilt, never trusted
