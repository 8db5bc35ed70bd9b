"""A design file, read once into frozen, typed objects that carry their file:line.

Sections::

    name: lctr_hover_latdir              # default: the file's stem
    description: ...
    plant: {...}                         # workbench.design.plant_source
    architecture: {...}                  # workbench.design.architecture_file
    gains: {...}                         # workbench.design.architecture_file
    specs: {set: ..., override: ..., add: [...], remove: [...]}   # workbench.design.spec_sets
    optimizer: {max_iterations: 100, ftol: 1e-6, xtol: 1e-7, trust_radius: 0.2,
                constraint_push: 1e-3, max_rejections: 3}
    dmo: {specs: [RmsAcG1.strain_beam], step_percent: 10, start_percent: 0, steps: 10,
          freeze_after: 40}

Every later stage takes these objects; nothing after :func:`read_design_file` reads the YAML.
"""
from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Mapping

from workbench.config import check_keys, load_yaml, require, where
from workbench.control.architecture_definition import ArchitectureDefinition
from workbench.control.gains import GainDefinition
from workbench.design.architecture_file import read_architecture, read_gains
from workbench.design.plant_source import PlantSource, read_plant_source
from workbench.design.spec_sets import SpecSetReference, read_specs_section
from workbench.errors import ConfigError

#: A design name becomes a folder name (``reports/<name>/``): letters, digits, ``_ . -``, not
#: starting with a dot, at most this long (well inside every file system's 255-byte limit).
NAME_MAX_LENGTH = 100
_NAME = re.compile(r"[A-Za-z0-9_][A-Za-z0-9_.-]*")
DESIGN_SECTIONS = ("name", "description", "plant", "architecture", "gains", "specs", "optimizer", "dmo")
OPTIMIZER_KEYS = ("max_iterations", "ftol", "xtol", "trust_radius", "constraint_push", "max_rejections")
DMO_KEYS = ("specs", "step_percent", "start_percent", "steps", "freeze_after")


@dataclass(frozen=True)
class OptimizerSettings:
    """The ``optimizer:`` section: what the file sets of the minimax stages' tuning.

    Parameters
    ----------
    values : mapping of str to float
        The given subset of ``max_iterations`` (per stage), ``ftol`` (relative predicted
        decrease), ``xtol`` (scaled step), ``trust_radius`` (fraction of each gain's range),
        ``constraint_push`` (normalized units), ``max_rejections``; the rest keep the
        optimiser's defaults.
    where : str
    field_where : mapping of str to str
    """

    values: Mapping[str, float] = field(default_factory=dict)
    where: str = "<optimizer>"
    field_where: Mapping[str, str] = field(default_factory=dict)


@dataclass(frozen=True)
class DmoSection:
    """The ``dmo:`` section (checked against the spec set by the DMO itself).

    Parameters
    ----------
    specs : tuple of str
        The specs whose Level 1 boundary is moved (``Name.axis``).
    step_percent, start_percent : float, optional
        Margin step and first margin, % of each spec's Level 2 width; ``start_percent`` may be
        ``"auto"`` (checked, with the numbers, by ``workbench.optimize.dmo.dmo_settings``).
    steps : int, optional
    freeze_after : float or mapping of str to float, optional
        Margin (%) after which a spec's requirement stops moving.
    where : str
    field_where : mapping of str to str
        Locations of the fields, and ``"specs.<i>"`` of each spec named.
    """

    specs: tuple[str, ...]
    step_percent: float | None = None
    start_percent: float | None = None
    steps: int | None = None
    freeze_after: Any = None
    where: str = "<dmo>"
    field_where: Mapping[str, str] = field(default_factory=dict)

    def at(self, key: str) -> str:
        """Location of field ``key``."""
        return self.field_where.get(key, self.where)


@dataclass(frozen=True)
class DesignFile:
    """Everything a design file says, typed.

    Parameters
    ----------
    path : Path
        The file (resolved).
    name : str
    description : str
    plant : PlantSource
    architecture : ArchitectureDefinition
    gains : tuple of GainDefinition
    specs : SpecSetReference, optional
        The ``specs:`` section, checked and its set file found (the Spec objects are built with
        the design's axes). A design without one can be analysed (loops, responses) but not
        optimised.
    optimizer : OptimizerSettings
    dmo : DmoSection, optional
    """

    path: Path
    name: str
    description: str
    plant: PlantSource
    architecture: ArchitectureDefinition
    gains: tuple[GainDefinition, ...]
    specs: SpecSetReference | None
    optimizer: OptimizerSettings
    dmo: DmoSection | None = None


def _number(section, key, src, integer=False) -> float:
    value = section[key]
    ok = isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value) and value > 0
    if not ok or (integer and not float(value).is_integer()):
        kind = "a whole number >= 1" if integer else "a positive number"
        raise ConfigError(f"optimizer.{key} must be {kind}, got {value!r}", where(section, key, src))
    return int(value) if integer else float(value)


def _optimizer(doc, src) -> OptimizerSettings:
    section = doc.get("optimizer") or {}
    if not isinstance(section, dict):
        raise ConfigError("optimizer must be a mapping", where(doc, "optimizer", src))
    check_keys(section, OPTIMIZER_KEYS, src)
    values = {k: _number(section, k, src, integer=k in ("max_iterations", "max_rejections")) for k in section}
    return OptimizerSettings(values, where(doc, "optimizer", src), {k: where(section, k, src) for k in section})


def _dmo(doc, src) -> DmoSection | None:
    section = doc.get("dmo")
    if section is None:
        return None
    if not isinstance(section, dict):
        raise ConfigError("dmo must be a mapping", where(doc, "dmo", src))
    check_keys(section, DMO_KEYS, src)
    names = section.get("specs")
    locs = {k: where(section, k, src) for k in section}
    if isinstance(names, str):
        names = [names]
    elif isinstance(names, list):
        locs.update({f"specs.{i}": where(section["specs"], i, locs["specs"]) for i in range(len(names))})
    if not isinstance(names, list) or not names or not all(isinstance(n, str) for n in names):
        raise ConfigError("dmo.specs must be a non-empty list of spec keys", locs.get("specs", where(section, None, src)))
    if len(set(names)) != len(names):
        raise ConfigError("dmo.specs names a spec twice", locs["specs"])
    freeze = section.get("freeze_after")
    if isinstance(freeze, dict):
        freeze = {str(k): v for k, v in freeze.items()}
    return DmoSection(tuple(names), section.get("step_percent"), section.get("start_percent"),
                      section.get("steps"), freeze, where(doc, "dmo", src), locs)


def read_design_file(path) -> DesignFile:
    """Read and check a design file.

    Parameters
    ----------
    path : path-like

    Returns
    -------
    DesignFile

    Raises
    ------
    ConfigError, ArchitectureError
        One located line (file:line: field ...) for anything about the file's form; what needs
        the plant is checked when the design is built (:class:`workbench.design.Design`).
    """
    path = Path(path).resolve()
    src = str(path)
    doc = load_yaml(path)
    if not isinstance(doc, dict):
        raise ConfigError("a design file is a mapping with plant, architecture, gains and specs", src)
    check_keys(doc, DESIGN_SECTIONS, src)
    for section in ("plant", "architecture", "gains"):
        require(doc, section, dict, src)
    if "specs" in doc:
        require(doc, "specs", dict, src)
    name = doc.get("name", path.stem)
    description = doc.get("description", "")
    if not isinstance(name, str) or not isinstance(description, str):
        raise ConfigError("name and description are text", where(doc, "name" if not isinstance(name, str)
                                                                 else "description", src))
    if not (_NAME.fullmatch(name) and len(name) <= NAME_MAX_LENGTH):
        # the name is the result folder's: no separators, no "..", no hidden or huge names
        raise ConfigError(f"name {name[:40]!r} must be letters, digits, '_', '.', '-' (not starting with "
                          f"'.' or '-'), at most {NAME_MAX_LENGTH} characters: it names the result folder",
                          where(doc, "name", src) if "name" in doc else src)
    return DesignFile(path, name, description, read_plant_source(doc["plant"], path),
                      read_architecture(doc["architecture"], src), read_gains(doc["gains"], src),
                      read_specs_section(doc["specs"], path) if "specs" in doc else None,
                      _optimizer(doc, src), _dmo(doc, src))


__all__ = ["DesignFile", "OptimizerSettings", "DmoSection", "read_design_file", "DESIGN_SECTIONS"]
