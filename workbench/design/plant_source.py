"""Where a design's plant comes from: the ``plant:`` section, its one path rule, and the plant.

A plant is either a stored linear model (``plant.model``: a published model name or a model
file) or an aircraft model trimmed and linearized at a condition (``plant.aircraft`` with
``condition`` and ``reduce``), in both cases optionally with ignorable states dropped
(``drop_states``)::

    plant:
      model: hover_latdir_multibody        # or models/my_heli.yaml, plant.npz, plant.mat
      # aircraft: models/lctr2.yaml
      # condition: {speed_kt: 0, climb_deg: 0, turn_rate_deg_s: 0, nacelle_deg: {nac_r: 90}}
      # reduce: [inflow]                   # state-name substrings eliminated quasi-statically
      drop_states: [psi]

The path rule (:func:`resolve_input_path`), the only one: a relative path is taken relative to
the design file's folder, else its parent (the repository: ``designs/x.yaml`` naming
``models/lctr2.yaml``), else the working directory. Aircraft plants are cached under
``<repository>/reports/.cache/`` by the content of every file they were built from
(:func:`workbench.aircraft.plant_cache.cached_aircraft_plant`).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Mapping

from workbench.aircraft.plant_cache import cached_aircraft_plant
from workbench.config import check_keys, plain, require, where
from workbench.errors import ConfigError, WorkbenchError
from workbench.lti.linear_model import LinearModel
from workbench.lti.model_files import MODEL_SUFFIXES as MODEL_FILE_SUFFIXES
from workbench.lti.published import list_models, load_model

PLANT_KEYS = ("model", "aircraft", "condition", "reduce", "drop_states")
CONDITION_KEYS = ("speed_kt", "climb_deg", "turn_rate_deg_s", "nacelle_deg")


def resolve_input_path(name: str, design_path: Path) -> Path:
    """A path named in a design file, by the one path rule (see the module docstring).

    Parameters
    ----------
    name : str
        The field's value.
    design_path : Path
        The design file.

    Returns
    -------
    Path
        The first candidate that exists, else the one relative to the design's folder.
    """
    p = Path(name)
    if p.is_absolute():
        return p
    here = Path(design_path).resolve().parent
    for base in (here, here.parent, Path.cwd()):
        if (base / p).exists():
            return base / p
    return here / p


@dataclass(frozen=True)
class PlantSource:
    """A design's ``plant:`` section.

    Parameters
    ----------
    model : str, optional
        A published model name, or a resolved model file path (a name ending in one of
        ``MODEL_FILE_SUFFIXES`` is a file).
    aircraft : Path, optional
        Instead of ``model``: the aircraft model file (resolved).
    condition : mapping
        Trim condition of an aircraft plant (``speed_kt`` kt, ``climb_deg`` deg,
        ``turn_rate_deg_s`` deg/s, ``nacelle_deg`` {nacelle: deg}).
    reduce : tuple of str
        Substrings of the state names eliminated quasi-statically (aircraft plant).
    drop_states : tuple of str
        Ignorable states removed (:meth:`LinearModel.drop_ignorable_states`).
    cache_dir : Path, optional
        Where aircraft plants are cached (``None``: trimmed every time).
    given : str
        The ``model`` or ``aircraft`` field as written (what result files record).
    where : str
        Location of the section; ``field_where`` of each field.
    """

    model: str | None = None
    aircraft: Path | None = None
    condition: Mapping[str, Any] = field(default_factory=dict)
    reduce: tuple = ()
    drop_states: tuple[str, ...] = ()
    cache_dir: Path | None = None
    given: str = ""
    where: str = "<plant>"
    field_where: Mapping[str, str] = field(default_factory=dict)

    @property
    def label(self) -> str:
        """What the plant is, for result files: the field as written, else the resolved source."""
        return self.given or str(self.model if self.model is not None else self.aircraft)

    def load(self) -> LinearModel:
        """The plant.

        Returns
        -------
        LinearModel

        Raises
        ------
        ConfigError, ModelError, TrimError
            Located at the field: a model that cannot be read, a trim that fails, a state that
            cannot be dropped.
        """
        at = self.field_where.get
        if self.aircraft is not None:
            plant = cached_aircraft_plant(self.aircraft, self.condition, self.reduce, self.cache_dir)
        else:
            try:
                plant = load_model(self.model)
            except WorkbenchError as exc:
                # both places: the design's field, and where in the model file it went wrong
                inside = f" (in {exc.location})" if exc.location else ""
                raise type(exc)(exc.message + inside, at("model", self.where)) from None
        if self.drop_states:
            try:
                plant = plant.drop_ignorable_states(list(self.drop_states))
            except WorkbenchError as exc:
                raise ConfigError(f"drop_states: {exc.message} (plant {plant.name!r})",
                                  at("drop_states", self.where)) from None
        return plant


def read_plant_source(section: Any, design_path: Path) -> PlantSource:
    """The ``plant:`` section of the design file ``design_path`` as a :class:`PlantSource`.

    Parameters
    ----------
    section : mapping
        The section, as :func:`workbench.config.load_yaml` read it.
    design_path : Path

    Returns
    -------
    PlantSource

    Raises
    ------
    ConfigError
        An unknown field, neither or both of ``model`` and ``aircraft``, a model file that does
        not exist, a condition on a stored model, a malformed ``drop_states``: located.
    """
    src = str(design_path)
    if not isinstance(section, dict):
        raise ConfigError("plant is a mapping with 'model' or 'aircraft'", where(section, None, src))
    check_keys(section, PLANT_KEYS, src)
    locs = {k: where(section, k, src) for k in section}
    drop = section.get("drop_states", [])
    if not isinstance(drop, list) or not all(isinstance(d, str) for d in drop):
        raise ConfigError("drop_states is a list of state names", locs.get("drop_states", src))
    if ("model" in section) == ("aircraft" in section):
        raise ConfigError("plant needs 'model' (a published model name or a model file) or "
                          "'aircraft' (an aircraft model file, with 'condition'), not both",
                          where(section, None, src))
    if "model" in section:
        for key in ("condition", "reduce"):
            if key in section:      # only an aircraft plant is trimmed at a condition
                raise ConfigError(f"plant.{key} applies to an aircraft plant ('aircraft:'), not "
                                  "to a stored or published 'model'", locs[key])
        name = given = require(section, "model", str, src)
        if name.endswith(MODEL_FILE_SUFFIXES):
            path = resolve_input_path(name, design_path)
            if not path.is_file():
                raise ConfigError(f"plant model file {name!r} not found (relative to "
                                  f"{Path(design_path).parent}); build it first (see the design file's "
                                  "comments) or name a published model", locs["model"])
            name = str(path)
        elif name not in list_models():
            raise ConfigError(f"unknown published model {name!r} (published: {', '.join(list_models())}; "
                              f"or a model file ending in {', '.join(MODEL_FILE_SUFFIXES)})", locs["model"])
        return PlantSource(model=name, drop_states=tuple(drop), given=given, where=where(section, None, src),
                           field_where=locs)
    aircraft = require(section, "aircraft", str, src)
    path = resolve_input_path(aircraft, design_path)
    if not path.is_file():
        raise ConfigError(f"aircraft model {aircraft!r} not found", locs["aircraft"])
    condition = section.get("condition", {}) or {}
    if not isinstance(condition, dict):
        raise ConfigError("condition is a mapping {speed_kt, climb_deg, turn_rate_deg_s, nacelle_deg}",
                          locs["condition"])
    check_keys(condition, CONDITION_KEYS, src)
    for key, value in condition.items():
        if key == "nacelle_deg":
            if not isinstance(value, dict) or not all(isinstance(v, (int, float)) and not isinstance(v, bool)
                                                      for v in value.values()):
                raise ConfigError("nacelle_deg is a mapping {nacelle: angle in deg}", where(condition, key, src))
        elif isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ConfigError(f"condition.{key} must be a number", where(condition, key, src))
    reduce = section.get("reduce", []) or []
    if not isinstance(reduce, list) or not all(isinstance(r, str) for r in reduce):
        raise ConfigError("reduce is a list of state-name substrings (e.g. [inflow])", locs["reduce"])
    # the cache lives beside the folder the model was found from (the repository for
    # designs/x.yaml naming models/lctr2.yaml; the design's folder for a model beside it)
    here = Path(design_path).resolve().parent
    cache_root = next((b for b in (here, here.parent) if (b / aircraft).is_file()), here)
    return PlantSource(aircraft=path, condition=plain(condition), reduce=tuple(plain(reduce)),
                       drop_states=tuple(drop), cache_dir=cache_root / "reports" / ".cache", given=aircraft,
                       where=where(section, None, src), field_where=locs)





def plant_from_section(section: Any, base_dir) -> LinearModel:
    """The plant of a ``plant:`` section whose relative paths are relative to ``base_dir``.

    For a section written in Python or taken from elsewhere than a design file; a design file's
    own section is read by :func:`read_plant_source` with the file's path.

    Parameters
    ----------
    section : mapping
        ``model`` or ``aircraft`` (with ``condition``, ``reduce``), ``drop_states``.
    base_dir : path-like
        The folder that plays the design file's folder (aircraft plants are cached below it).

    Returns
    -------
    LinearModel

    Raises
    ------
    ConfigError, ModelError, TrimError
        As :func:`read_plant_source` and :meth:`PlantSource.load`.
    """
    return read_plant_source(section, Path(base_dir).resolve() / "<plant section>").load()


__all__ = ["PlantSource", "read_plant_source", "plant_from_section", "resolve_input_path",
           "MODEL_FILE_SUFFIXES"]
