"""Spec sets: YAML lists of specifications (``specs/acah_hover.yaml`` = Table 6.1 for ACAH) and a
design file's ``specs:`` section that references one and overrides parameters.

Spec-set file::

    name: acah_hover
    description: ...
    specs:
      - {spec: EigLcG1, axis: all}                  # fixed label: always included
      - spec: DstBwG1
        axes: [roll, yaw, pitch, heave]             # design axes: filtered by the design's axes
        per_axis: {roll: {level12: 0.9}}            # parameters for one axis
        parameters: {w_range: [0.01, 100]}          # parameters for every axis
        type: soft                                  # optional, default from Table 6.1

Design-file section::

    specs:
      set: specs/acah_hover.yaml        # relative to the design file, its parents, or the repo
      override: {DstBwG1.roll: {level12: 0.9}, StbMgG2: {w_range: [8, 40]}}
      add: [{spec: RmsAcG1, axis: strain_chord, parameters: {signal: strain_root_chord}}]
      remove: [BnwAtH1.yaw]

``override`` keys are ``Name.axis.variant`` (one instance), ``Name.axis`` (every variant on
that axis) or ``Name`` (every instance); values are parameters, plus ``type``. Every error (unknown spec or parameter, Level 1 outside Level 2, a
frequency range with min >= max, an override that matches nothing) is a :class:`SpecError`
naming the file, line and field.

``design specs --set FILE [--axes roll,yaw]`` checks and lists a set (exit 2 on a bad one).
"""
from __future__ import annotations

import os
from pathlib import Path
from dataclasses import dataclass, field
from typing import Any, Iterable, Mapping

from workbench.config import YamlMap, check_keys, load_yaml, where
from workbench.errors import ConfigError, SpecError, WorkbenchError
from workbench.specs.base import Spec, get_spec_class

ENTRY_KEYS = ("spec", "axis", "axes", "variant", "type", "parameters", "per_axis", "description")
SECTION_KEYS = ("set", "override", "add", "remove")
FILE_KEYS = ("name", "description", "source", "notes", "specs")


def repo_root() -> Path:
    """The folder holding the ``workbench`` package (the repository root of a source checkout)."""
    return Path(__file__).resolve().parents[2]


def resolve_set_path(name: str, relative_to: str | os.PathLike | None = None) -> Path:
    """Find a spec-set file: absolute, else relative to ``relative_to`` (a design file or folder)
    and each of its parents, else the repository root, else the working directory."""
    p = Path(name)
    if p.is_absolute():
        return p
    bases = []
    if relative_to is not None:
        base = Path(relative_to).resolve()
        base = base if base.is_dir() else base.parent
        bases += [base, *base.parents]
    bases += [repo_root(), Path.cwd()]
    for b in bases:
        if (b / p).is_file():
            return b / p
    return (bases[0] / p) if bases else p


def _entry_specs(entry: Any, idx: int, seq: Any, axes: set[str] | None) -> list[Spec]:
    loc = where(seq, idx)
    if not isinstance(entry, dict):
        raise SpecError("a spec entry must be a mapping with at least 'spec'", loc)
    check_keys(entry, ENTRY_KEYS, loc)
    if "spec" not in entry:
        raise SpecError("missing required field 'spec'", loc)
    try:
        cls = get_spec_class(entry["spec"])
    except SpecError as exc:
        raise SpecError(exc.message, where(entry, "spec", loc)) from None
    if "axis" in entry and "axes" in entry:
        raise SpecError("give either 'axis' (a fixed label) or 'axes' (design axes), not both", loc)
    if "axes" in entry:
        names = entry["axes"]
        if not isinstance(names, list) or not all(isinstance(a, str) for a in names):
            raise SpecError("'axes' must be a list of axis names", where(entry, "axes", loc))
        labels = [a for a in names if axes is None or a in axes]
    else:
        labels = [str(entry.get("axis", "all"))]
    common = entry.get("parameters", {}) or {}
    per_axis = entry.get("per_axis", {}) or {}
    if not isinstance(common, dict) or not isinstance(per_axis, dict):
        raise SpecError("'parameters' and 'per_axis' must be mappings", loc)
    for a in per_axis:
        if "axes" in entry and a not in entry["axes"]:
            raise SpecError(f"per_axis names axis {a!r} that is not in 'axes'", where(per_axis, a, loc))
    out = []
    for label in labels:
        params = dict(common)
        own = per_axis.get(label, {}) or {}
        if not isinstance(own, dict):
            raise SpecError(f"per_axis.{label} must be a mapping of parameters", where(per_axis, label, loc))
        params.update(own)
        ploc = where(own, None, loc) if own else where(entry, "parameters", loc) if common else loc
        try:
            variant = entry.get("variant")
            out.append(cls(label, type=entry.get("type"), location=ploc,
                           variant=None if variant is None else str(variant), **params))
        except SpecError as exc:
            # point at the offending field when we can
            field = next((k for k in params if f"'{k}'" in exc.message or f"{k} " in exc.message), None)
            at = where(own if field in own else common, field, ploc) if field else ploc
            raise SpecError(exc.message, at) from None
    return out


def load_spec_file(path: str | os.PathLike, axes: Iterable[str] | None = None) -> list[Spec]:
    """Read a spec-set YAML file into Spec instances (see module docstring).

    Parameters
    ----------
    path : path-like
        The spec-set file.
    axes : iterable of str, optional
        The design's axes: entries given with ``axes:`` are kept only for these.

    Returns
    -------
    list of Spec

    Raises
    ------
    SpecError, ConfigError
        Located, one line.
    """
    doc = load_yaml(path)
    if not isinstance(doc, dict) or "specs" not in doc:
        raise SpecError("a spec set needs a 'specs' list", where(doc, None, str(path)))
    check_keys(doc, FILE_KEYS, str(path))
    seq = doc["specs"]
    if not isinstance(seq, list):
        raise SpecError("'specs' must be a list of entries", where(doc, "specs", str(path)))
    axes_set = None if axes is None else set(axes)
    specs: list[Spec] = []
    for i, entry in enumerate(seq):
        specs.extend(_entry_specs(entry, i, seq, axes_set))
    _check_unique(specs)
    return specs


def _check_unique(specs: list[Spec]) -> None:
    seen = {}
    for s in specs:
        if s.id in seen:
            raise SpecError(f"spec {s.id} defined twice (give one of them another axis label)", s.location)
        seen[s.id] = s


def apply_overrides(specs: list[Spec], overrides: Mapping[str, Any] | None,
                    context: str = "<overrides>") -> list[Spec]:
    """Apply ``{"Name.axis" or "Name": {param: value, type: ...}}`` to a list of specs (in place).

    Raises
    ------
    SpecError
        A key that matches no spec, an unknown parameter, or a value that breaks the boundaries.
    """
    if not overrides:
        return specs
    if not isinstance(overrides, dict):
        raise SpecError("'override' must be a mapping of Name.axis -> {parameter: value}", context)
    for key, values in overrides.items():
        loc = where(overrides, key, context)
        name, _, rest = str(key).partition(".")
        axis, _, variant = rest.partition(".")
        targets = [s for s in specs if s.name == name and (not axis or s.axis == axis)
                   and (not variant or s.variant == variant)]
        if not targets:
            known = ", ".join(sorted(s.id for s in specs))
            raise SpecError(f"override {key!r} matches no spec of the set (specs: {known})", loc)
        if not isinstance(values, dict):
            raise SpecError("an override must be a mapping {parameter: value}", loc)
        for s in targets:
            saved = (dict(s.params), dict(s.parameter_provenance), s.type)
            for pkey, value in values.items():
                ploc = where(values, pkey, loc)
                try:
                    if pkey == "type":
                        from workbench.specs.base import SPEC_TYPES
                        if value not in SPEC_TYPES:
                            raise SpecError(f"spec type must be one of {', '.join(SPEC_TYPES)}, got {value!r}")
                        s.type = value
                    else:
                        s.set(pkey, value, f"set: {ploc}")
                except SpecError as exc:
                    raise SpecError(exc.message, ploc) from None
            try:
                s.validate()
            except SpecError as exc:
                s.params, s.parameter_provenance, s.type = saved
                raise SpecError(exc.message, loc) from None
    return specs


def load_spec_set(path_or_section: Any, axes: Iterable[str] | None = None,
                  overrides: Mapping[str, Any] | None = None,
                  relative_to: str | os.PathLike | None = None) -> list[Spec]:
    """Load a spec set from a file or from a design file's ``specs:`` section.

    Parameters
    ----------
    path_or_section : path-like, mapping or SpecSetReference
        A spec-set YAML file, or a section ``{set: ..., override: ..., add: ..., remove: ...}``
        (a located mapping from :func:`workbench.config.load_yaml` resolves ``set`` relative to
        its own file), or the section already read (:func:`read_specs_section`).
    axes : iterable of str, optional
        The design's axes (entries with ``axes:`` are kept only for these).
    overrides : mapping, optional
        Further overrides applied last (same form as the section's ``override``).
    relative_to : path-like, optional
        Where to resolve a relative ``set`` path (default: the section's file).

    Returns
    -------
    list of Spec

    Raises
    ------
    SpecError, ConfigError
        One located line (file:line: field ...: what is wrong).
    """
    if isinstance(path_or_section, (str, os.PathLike)):
        specs = load_spec_file(resolve_set_path(str(path_or_section), relative_to), axes)
        return apply_overrides(specs, overrides)
    reference = path_or_section if isinstance(path_or_section, SpecSetReference) else \
        read_specs_section(path_or_section, relative_to)
    return build_spec_set(reference, axes, overrides)


@dataclass(frozen=True)
class SpecSetReference:
    """A design file's ``specs:`` section, read and checked (the spec-set file found).

    Parameters
    ----------
    set_file : Path, optional
        The spec-set file (resolved by :func:`resolve_set_path`).
    add : tuple of mapping
        Spec entries added (located YAML; read into Spec objects with the design's axes).
    remove : tuple of str
        ``Name.axis`` or ``Name`` of specs removed.
    override : mapping
        ``{Name.axis[.variant] or Name: {parameter: value}}``.
    where : str
        Location of the section; ``add_list``/``remove_list`` the located lists (messages).
    """

    set_file: Path | None = None
    add: tuple = ()
    remove: tuple[str, ...] = ()
    override: Mapping[str, Any] = field(default_factory=dict)
    where: str = "<specs section>"
    add_list: Any = None
    remove_list: Any = None
    override_where: str = "<specs section>"


def read_specs_section(section: Any, relative_to: str | os.PathLike | None = None) -> SpecSetReference:
    """Check a design file's ``specs:`` section and find its spec-set file.

    Parameters
    ----------
    section : mapping
        ``{set, override, add, remove}`` as :func:`workbench.config.load_yaml` read it.
    relative_to : path-like, optional
        Where a relative ``set`` is resolved (default: the section's own file).

    Returns
    -------
    SpecSetReference

    Raises
    ------
    SpecError
        Located: an unknown field, a set file that does not exist, a malformed list.
    """
    ctx = where(section, None, "<specs section>")
    if not isinstance(section, dict):
        raise SpecError("the specs section must be a mapping with 'set' (and optional 'override')", ctx)
    check_keys(section, SECTION_KEYS, ctx)
    base = relative_to
    if base is None and isinstance(section, YamlMap) and section.source not in ("<string>", ""):
        base = section.source
    path = None
    if "set" in section:
        if not isinstance(section["set"], str):
            raise SpecError("'set' must be the path of a spec-set file", where(section, "set", ctx))
        path = resolve_set_path(section["set"], base)
        if not path.is_file():
            raise SpecError(f"spec set file {section['set']!r} not found (looked relative to the design "
                            f"file, its parents and {repo_root()})", where(section, "set", ctx))
    add = section.get("add", [])
    if not isinstance(add, list):
        raise SpecError("'add' must be a list of spec entries", where(section, "add", ctx))
    remove = section.get("remove", [])
    if not isinstance(remove, list) or not all(isinstance(k, str) for k in remove):
        raise SpecError("'remove' must be a list of Name.axis", where(section, "remove", ctx))
    override = section.get("override") or {}
    if not isinstance(override, dict):
        raise SpecError("'override' must be a mapping of Name.axis -> {parameter: value}", where(section, "override", ctx))
    if path is None and not add:
        raise SpecError("the specs section defines no specs (give 'set' or 'add')", ctx)
    return SpecSetReference(path, tuple(add), tuple(remove), override, ctx, add, remove,
                            where(section, "override", ctx))


def build_spec_set(reference: SpecSetReference, axes: Iterable[str] | None = None,
                   overrides: Mapping[str, Any] | None = None) -> list[Spec]:
    """The specs a :class:`SpecSetReference` names, for a design's axes.

    Parameters
    ----------
    reference : SpecSetReference
    axes : iterable of str, optional
        The design's axes (entries with ``axes:`` are kept only for these).
    overrides : mapping, optional
        Further overrides applied last.

    Returns
    -------
    list of Spec

    Raises
    ------
    SpecError
        Located: an unknown spec or parameter, a removal or override that matches nothing.
    """
    specs: list[Spec] = load_spec_file(reference.set_file, axes) if reference.set_file is not None else []
    axes_set = None if axes is None else set(axes)
    for i, entry in enumerate(reference.add):
        specs.extend(_entry_specs(entry, i, reference.add_list if reference.add_list is not None else
                                  list(reference.add), axes_set))
    for i, key in enumerate(reference.remove):
        keep = [s for s in specs if s.id != key and s.name != key]
        if len(keep) == len(specs):
            raise SpecError(f"remove {key!r} matches no spec of the set", where(reference.remove_list, i, reference.where))
        specs = keep
    if not specs:
        raise SpecError("the specs section defines no specs (give 'set' or 'add')", reference.where)
    _check_unique(specs)
    apply_overrides(specs, reference.override or None, reference.override_where)
    return apply_overrides(specs, overrides)


def describe(specs: list[Spec]) -> str:
    """One line per spec: id, type, key parameters, provenance."""
    lines = []
    for s in specs:
        params = ", ".join(f"{k}={v}" for k, v in s.params.items() if v is not None)
        lines.append(f"{s.id:28s} {s.type:7s} {params}")
    return "\n".join(lines)


def describe_set_file(path, axes=None) -> str:
    """Check a spec-set file, or a design file's ``specs:`` section, and describe its specs
    (``design specs --set FILE``).

    Parameters
    ----------
    path : path-like
        A spec-set file, or a design file (its ``specs:`` section is read).
    axes : sequence of str, optional
        The design axes entries with ``axes:`` are filtered to.

    Returns
    -------
    str
        One line per spec (:func:`describe`).

    Raises
    ------
    SpecError, ConfigError
        One located line.
    """
    doc = load_yaml(path)
    if isinstance(doc, dict) and isinstance(doc.get("specs"), dict):
        return describe(load_spec_set(doc["specs"], axes=axes))       # a design file
    return describe(load_spec_set(Path(path), axes=axes))
