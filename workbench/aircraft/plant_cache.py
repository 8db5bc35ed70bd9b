"""The linear plant of an aircraft model file at a flight condition, and its cache.

:func:`aircraft_plant` loads a model file, trims it at a condition given in knots and degrees
(the units of the command line and of a design file's ``plant.condition``) and linearizes it;
:func:`cached_aircraft_plant` is the same through a content-keyed cache of ``.npz`` files, the
route the design stage takes for ``plant: {aircraft: ..., condition: ...}``.
"""
from __future__ import annotations

import hashlib
import json
from importlib import metadata
from pathlib import Path
from typing import Any, Mapping, Sequence

from workbench.aircraft.aircraft_data import load_aircraft
from workbench.aircraft.linearize import linearize
from workbench.aircraft.trim import trim, trim_condition
from workbench.config import atomic_write, recording_inputs
from workbench.errors import ConfigError, WorkbenchError
from workbench.lti.linear_model import LinearModel


def aircraft_plant(model_path, speed_kt: float = 0.0, climb_deg: float = 0.0,
                   turn_rate_deg_s: float = 0.0, reduce: Sequence[str] | None = None,
                   mbc: bool = True, symmetric: bool = True,
                   nacelle_deg: dict | None = None) -> LinearModel:
    """Trim and linearize a model file at a condition.

    Parameters
    ----------
    model_path : path-like
        The aircraft model file.
    speed_kt, climb_deg, turn_rate_deg_s : float
        Flight speed (kt), flight-path angle (deg), turn rate (deg/s); see
        :func:`~workbench.aircraft.trim.trim_condition`.
    reduce : sequence of str, optional
        State groups eliminated quasi-statically (:func:`~workbench.aircraft.linearize.linearize`).
    mbc, symmetric : bool
        Multi-blade and symmetric/antisymmetric transforms.
    nacelle_deg : dict, optional
        Nacelle hinge angles by body name, deg (default each nacelle's ``trim_angle_deg``).

    Returns
    -------
    LinearModel
        ``metadata["condition"]`` holds the condition as given (kt, deg).

    Raises
    ------
    WorkbenchError
        ConfigError for the file or the condition, TrimError for the trim, ModelError for the
        linearization.
    """
    aircraft = load_aircraft(model_path)
    result = trim(aircraft, trim_condition(aircraft, speed_kt, climb_deg, turn_rate_deg_s,
                                           nacelle_deg))
    model = linearize(aircraft, result.point, mbc=mbc, symmetric=symmetric, reduce=reduce)
    return model.replace(metadata={**dict(model.metadata),
                                   "condition": {"speed_kt": speed_kt, "climb_deg": climb_deg,
                                                 "turn_rate_deg_s": turn_rate_deg_s,
                                                 "nacelle_deg": dict(nacelle_deg or {})}})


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
        ({nacelle: deg}); missing entries take :func:`aircraft_plant`'s defaults.
    reduce : sequence of state groups, optional
        Quasi-static reduction (see :func:`aircraft_plant`).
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
        model = aircraft_plant(path, reduce=reduce or None, nacelle_deg=nacelles or None,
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
