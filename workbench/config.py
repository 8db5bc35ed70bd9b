"""YAML loading with located errors.

Every YAML input of the workbench (design files, model files, spec sets, beam data) is read with
:func:`load_yaml`, which returns ordinary Python containers whose mappings and sequences remember
the file and line of every entry. Validation code then reports problems with
:func:`located` (``"designs/x.yaml:14: field plant.model: unknown model 'foo' (known: ...)"``),
so a user can go straight to the line.

Non-finite numbers (``.nan``, ``.inf``) are rejected at load time unless ``allow_nonfinite`` is
set: a NaN in a design file is always a typo.

Safe by construction: a file must be UTF-8 text; only plain YAML types are built (mappings with
scalar keys, sequences, strings, numbers, booleans, null) and every tag other than those
(``!!python/...``, ``!!binary``, ``!!timestamp``, local ``!tags``) is refused at its line;
scalars resolve by the YAML 1.2 core schema (``1e-5`` and ``3e300`` are numbers; ``yes``,
``on`` and ``2024-01-01`` are strings; no ``<<`` merge keys); alias expansion is bounded
(:data:`MAX_YAML_NODES`) and a recursive alias is an error, so a small file cannot expand into a
huge document.
"""
from __future__ import annotations

import contextlib
import contextvars
import math
import os
import re
import tempfile
from pathlib import Path
from typing import Any, Iterable

import yaml

from workbench.errors import ConfigError, OutputError


class YamlMap(dict):
    """A mapping read from YAML that remembers where each key stood.

    Attributes
    ----------
    source : str
        File the mapping came from.
    line : int
        1-based line of the mapping itself.
    key_lines : dict
        1-based line of each key.
    path : str
        Dotted field path from the document root (``"architecture.axes.roll"``).
    """

    source: str = "<string>"
    line: int = 0
    path: str = ""

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self.key_lines: dict[Any, int] = {}

    def where(self, key: Any | None = None) -> str:
        """Location string of ``key`` (or of the mapping) for an error message."""
        line = self.key_lines.get(key, self.line) if key is not None else self.line
        field = _join(self.path, key) if key is not None else self.path
        loc = f"{self.source}:{line}"
        return f"{loc}: field {field}" if field else loc


class YamlList(list):
    """A sequence read from YAML that remembers where each item stood."""

    source: str = "<string>"
    line: int = 0
    path: str = ""

    def __init__(self, *args):
        super().__init__(*args)
        self.item_lines: list[int] = []

    def where(self, index: int | None = None) -> str:
        """Location string of item ``index`` (or of the sequence) for an error message."""
        line = self.line
        if index is not None and 0 <= index < len(self.item_lines):
            line = self.item_lines[index]
        field = f"{self.path}[{index}]" if index is not None else self.path
        loc = f"{self.source}:{line}"
        return f"{loc}: field {field}" if field else loc


def _join(path: str, key: Any) -> str:
    return f"{path}.{key}" if path else str(key)


#: The most nodes one document may expand to (aliases counted at every use): the largest input
#: of the repository (models/lctr2.yaml) has 635, so this is 300 times the largest real input,
#: and a "billion laughs" document stops here in well under a second.
MAX_YAML_NODES = 200_000
_TAG = "tag:yaml.org,2002:"
#: Tags a document may carry (implicitly, or written out as ``!!str`` etc.).
_PLAIN_SCALAR_TAGS = {_TAG + t for t in ("str", "int", "float", "bool", "null")}


class _CoreSchemaResolver(yaml.resolver.BaseResolver):
    """Implicit scalar resolution of the YAML 1.2 core schema (PyYAML resolves by YAML 1.1,
    where ``1e-5`` is a string and ``no`` a boolean)."""


for _tag, _pattern, _first in (
        ("bool", r"true|True|TRUE|false|False|FALSE", "tTfF"),
        ("int", r"[-+]?[0-9]+|0x[0-9a-fA-F]+", "-+0123456789"),
        ("float", r"[-+]?(?:\.[0-9]+|[0-9]+(?:\.[0-9]*)?)(?:[eE][-+]?[0-9]+)?|[-+]?\.(?:inf|Inf|INF)|\.(?:nan|NaN|NAN)",
         "-+0123456789."),
        ("null", r"~|null|Null|NULL|", ["~", "n", "N", ""])):
    _CoreSchemaResolver.add_implicit_resolver(_TAG + _tag, re.compile(f"^(?:{_pattern})$"), list(_first))


class _CoreSchemaConstructor(yaml.constructor.SafeConstructor):
    """Plain scalars only; decimal integers are base 10 (YAML 1.1 read ``010`` as 8)."""

    def construct_yaml_int(self, node):
        value = self.construct_scalar(node)
        return int(value, 16) if value.lower().startswith("0x") else int(value, 10)


_CoreSchemaConstructor.add_constructor(_TAG + "int", _CoreSchemaConstructor.construct_yaml_int)


class _LocatingLoader(yaml.reader.Reader, yaml.scanner.Scanner, yaml.parser.Parser, yaml.composer.Composer,
                      _CoreSchemaConstructor, _CoreSchemaResolver):
    """A safe loader of plain YAML (core schema) whose containers remember their lines."""

    def __init__(self, stream):
        yaml.reader.Reader.__init__(self, stream)
        yaml.scanner.Scanner.__init__(self)
        yaml.parser.Parser.__init__(self)
        yaml.composer.Composer.__init__(self)
        _CoreSchemaConstructor.__init__(self)
        _CoreSchemaResolver.__init__(self)
        self.nodes_built = 0
        self.open_nodes: set[int] = set()


def _at(loader, node, path) -> str:
    return f"{loader.name}:{node.start_mark.line + 1}: field {path or '<root>'}"


def _check_node(loader, node, path) -> None:
    """Refuse what is not plain YAML: tags, too many nodes, a recursive alias."""
    loader.nodes_built += 1
    if loader.nodes_built > MAX_YAML_NODES:
        raise ConfigError(f"the document expands to more than {MAX_YAML_NODES} nodes (aliases "
                          "included): not a workbench input", _at(loader, node, path))
    if id(node) in loader.open_nodes:
        raise ConfigError("a recursive alias (a node that contains itself)", _at(loader, node, path))
    expected = {yaml.MappingNode: _TAG + "map", yaml.SequenceNode: _TAG + "seq"}.get(type(node))
    if (node.tag != expected) if expected else (node.tag not in _PLAIN_SCALAR_TAGS):
        raise ConfigError(f"YAML tag {node.tag!r} is not allowed: inputs hold plain mappings, lists, "
                          "strings, numbers, booleans and null", _at(loader, node, path))


def _construct(loader: _LocatingLoader, node: yaml.Node, path: str, allow_nonfinite: bool):
    source = loader.name
    _check_node(loader, node, path)
    if isinstance(node, yaml.MappingNode):
        out = YamlMap()
        out.source, out.line, out.path = source, node.start_mark.line + 1, path
        loader.open_nodes.add(id(node))
        for key_node, value_node in node.value:
            if not isinstance(key_node, yaml.ScalarNode):
                raise ConfigError("a key must be a plain name or number, not a mapping or list ('? [...]')",
                                  _at(loader, key_node, path))
            _check_node(loader, key_node, path)
            key = loader.construct_object(key_node, deep=True)
            if key in out:
                raise ConfigError(f"duplicate key {key!r}",
                                  f"{source}:{key_node.start_mark.line + 1}: field {_join(path, key)}")
            out.key_lines[key] = key_node.start_mark.line + 1
            out[key] = _construct(loader, value_node, _join(path, key), allow_nonfinite)
        loader.open_nodes.discard(id(node))
        return out
    if isinstance(node, yaml.SequenceNode):
        out = YamlList()
        out.source, out.line, out.path = source, node.start_mark.line + 1, path
        loader.open_nodes.add(id(node))
        for i, item in enumerate(node.value):
            out.item_lines.append(item.start_mark.line + 1)
            out.append(_construct(loader, item, f"{path}[{i}]", allow_nonfinite))
        loader.open_nodes.discard(id(node))
        return out
    value = loader.construct_object(node, deep=True)
    if isinstance(value, float) and not math.isfinite(value) and not allow_nonfinite:
        raise ConfigError(f"non-finite number {value!r}; give a finite value",
                          f"{source}:{node.start_mark.line + 1}: field {path or '<root>'}")
    return value


#: The input-file records open in this context (see :func:`recording_inputs`).
_RECORDS: contextvars.ContextVar[tuple[set, ...]] = contextvars.ContextVar("workbench_input_records", default=())


@contextlib.contextmanager
def recording_inputs():
    """Record every input file read inside the ``with`` block.

    Every loader of input data (:func:`load_yaml`, airfoil tables, mode-shape files) reports the
    files it reads through :func:`note_input`, so a cache can be keyed on the content of
    everything a result depends on, includes and tables as well as the top-level file.

    Yields
    ------
    set of Path
        The resolved paths read so far; complete when the block ends.
    """
    seen: set[Path] = set()
    token = _RECORDS.set(_RECORDS.get() + (seen,))
    try:
        yield seen
    finally:
        _RECORDS.reset(token)


def note_input(path: str | os.PathLike) -> None:
    """Report an input file read to every open :func:`recording_inputs` block.

    Parameters
    ----------
    path : path-like
        The file read.
    """
    records = _RECORDS.get()
    if records:
        resolved = Path(path).resolve()
        for seen in records:
            seen.add(resolved)


def load_yaml(path: str | os.PathLike, allow_nonfinite: bool = False) -> Any:
    """Read a YAML file into located containers.

    Parameters
    ----------
    path : path-like
        The YAML file.
    allow_nonfinite : bool
        Accept ``.nan`` / ``.inf`` values (rejected by default).

    Returns
    -------
    YamlMap or YamlList or scalar
        The document; mappings and sequences carry ``source``, ``line`` and ``where()``.

    Raises
    ------
    ConfigError
        The file does not exist, is not UTF-8 text, is not valid YAML (with its line and
        column), holds a tag, a non-scalar key, a recursive or too-expansive alias, or a
        non-finite number.
    """
    path = Path(path)
    try:
        data = path.read_bytes()
    except OSError as exc:
        raise ConfigError(f"cannot read file ({exc.strerror})", str(path)) from None
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise ConfigError(f"not UTF-8 text (byte 0x{data[exc.start]:02x} at offset {exc.start}): a YAML "
                          "input is a UTF-8 text file", str(path)) from None
    note_input(path)
    return loads_yaml(text, source=str(path), allow_nonfinite=allow_nonfinite)


def loads_yaml(text: str, source: str = "<string>", allow_nonfinite: bool = False) -> Any:
    """Parse YAML text into located containers (see :func:`load_yaml`)."""
    loader = None
    try:
        loader = _LocatingLoader(text)
        loader.name = source
        node = loader.get_single_node()
        if node is None:
            raise ConfigError("empty document", source)
        return _construct(loader, node, "", allow_nonfinite)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark
        where = f"{source}:{mark.line + 1}:{mark.column + 1}" if mark else source
        raise ConfigError(f"invalid YAML: {exc.problem}", where) from None
    except yaml.YAMLError as exc:          # e.g. a control character the reader refuses
        raise ConfigError(f"invalid YAML: {' '.join(str(exc).split())}", source) from None
    finally:
        if loader is not None:
            loader.dispose()


class _CoreSchemaDumper(yaml.emitter.Emitter, yaml.serializer.Serializer, yaml.representer.SafeRepresenter,
                        _CoreSchemaResolver):
    """A safe dumper that quotes exactly the strings :func:`loads_yaml` would read as something
    else (``"1e3"``, ``"true"``, ``"null"``), by the same core-schema resolver."""

    def __init__(self, stream, **kwargs):
        yaml.emitter.Emitter.__init__(self, stream, **{k: kwargs[k] for k in ("width", "allow_unicode")
                                                       if k in kwargs})
        yaml.serializer.Serializer.__init__(self)
        yaml.representer.SafeRepresenter.__init__(self, default_flow_style=kwargs.get("default_flow_style"),
                                                  sort_keys=kwargs.get("sort_keys", False))
        _CoreSchemaResolver.__init__(self)


def dump_yaml(data: Any, **options) -> str:
    """YAML text that :func:`loads_yaml` reads back as ``data`` (strings that look like numbers
    or booleans are quoted by the loader's own YAML 1.2 rules).

    Parameters
    ----------
    data : any
        Plain data (see :func:`plain`).
    **options
        ``default_flow_style``, ``sort_keys`` (default False), ``width``, ``allow_unicode``.

    Returns
    -------
    str
    """
    return yaml.dump(plain(data), Dumper=_CoreSchemaDumper, **options)


def plain(value: Any) -> Any:
    """Located YAML containers (:class:`YamlMap`, :class:`YamlList`) as plain dicts and lists,
    keys as strings: what ``yaml.safe_dump`` and ``json`` take.

    Parameters
    ----------
    value : any
        A document or part of one, as :func:`load_yaml` read it.

    Returns
    -------
    any
        The same data without locations.
    """
    if isinstance(value, dict):
        return {str(k): plain(v) for k, v in value.items()}
    if isinstance(value, list):
        return [plain(v) for v in value]
    return value


def where(container: Any, key: Any | None = None, default: str = "<input>") -> str:
    """Location of ``key`` in a located container, or ``default`` for plain containers."""
    if isinstance(container, (YamlMap, YamlList)):
        return container.where(key)
    return default if key is None else f"{default}: field {key}"


def require(mapping: Any, key: str, kind: type | tuple[type, ...] | None = None,
            context: str = "<input>") -> Any:
    """Return ``mapping[key]``, raising a located :class:`ConfigError` if absent or mistyped.

    Parameters
    ----------
    mapping : mapping
        A (preferably located) mapping.
    key : str
        Required key.
    kind : type or tuple of types, optional
        Accepted Python types of the value.
    context : str
        Location used when ``mapping`` is not a located container.
    """
    if not isinstance(mapping, dict):
        raise ConfigError(f"expected a mapping with key {key!r}", where(mapping, None, context))
    if key not in mapping:
        raise ConfigError(f"missing required field {key!r}", where(mapping, None, context))
    value = mapping[key]
    if kind is not None and not isinstance(value, kind) or isinstance(value, bool) and kind in (float, int, (int, float)):
        names = kind.__name__ if isinstance(kind, type) else " or ".join(k.__name__ for k in kind)
        raise ConfigError(f"expected {names}, got {type(value).__name__} {value!r}",
                          where(mapping, key, context))
    return value


def check_keys(mapping: Any, allowed: Iterable[str], context: str = "<input>") -> None:
    """Reject unknown keys (typos) with a located message listing the allowed ones (and a value
    that is not a mapping at all)."""
    allowed = list(allowed)
    if not isinstance(mapping, dict):
        raise ConfigError(f"expected a mapping (fields: {', '.join(allowed)}), got "
                          f"{type(mapping).__name__} {mapping!r}"[:300], where(mapping, None, context))
    for key in mapping:
        if key not in allowed:
            raise ConfigError(f"unknown field {key!r} (allowed: {', '.join(allowed)})",
                              where(mapping, key, context))


#: Marks a field without a default (required).
REQUIRED = object()


def _field(mapping: Any, key: Any, context: str, default: Any) -> Any:
    """``mapping[key]``, the default when absent, or a located error (not a mapping; missing)."""
    if not isinstance(mapping, dict):
        raise ConfigError(f"expected a mapping with field {key!r}, got {type(mapping).__name__}",
                          where(mapping, None, context))
    if key not in mapping or mapping[key] is None and default is not REQUIRED:
        if default is REQUIRED:
            raise ConfigError(f"missing required field {key!r}", where(mapping, None, context))
        return default
    return mapping[key]


def as_number(mapping: Any, key: Any, context: str = "<input>", default: Any = REQUIRED,
              low: float = -math.inf, high: float = math.inf, open_low: bool = False) -> float:
    """``mapping[key]`` as a finite float in ``[low, high]`` (``(low, high]`` with ``open_low``).

    Parameters
    ----------
    mapping : mapping
        A (preferably located) mapping.
    key : str
        The field.
    context : str
        Location used when ``mapping`` is not a located container.
    default : float, optional
        Value when the field is absent (or null); required without it.
    low, high : float
        Accepted range.
    open_low : bool
        Exclude ``low`` itself (``low=0, open_low=True``: a positive number).

    Raises
    ------
    ConfigError
        Located: missing, not a number, not finite, or out of range.
    """
    value = _field(mapping, key, context, default)
    if value is default and default is not REQUIRED:
        return default
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise ConfigError(f"expected a finite number, got {value!r}"[:200], where(mapping, key, context))
    if not (low < value if open_low else low <= value) or not value <= high:
        side = f"> {low:g}" if open_low else f">= {low:g}"
        bounds = (f"{side} and <= {high:g}" if math.isfinite(high) and math.isfinite(low) else
                  side if math.isfinite(low) else f"<= {high:g}")
        raise ConfigError(f"expected a number {bounds}, got {value!r}", where(mapping, key, context))
    return float(value)


def as_integer(mapping: Any, key: Any, context: str = "<input>", default: Any = REQUIRED,
               low: float = -math.inf, high: float = math.inf) -> int:
    """``mapping[key]`` as an integer in ``[low, high]`` (a count, an index).

    Parameters
    ----------
    mapping : mapping
        A (preferably located) mapping.
    key : str
        The field.
    context : str
        Location used when ``mapping`` is not a located container.
    default : int, optional
        Value when the field is absent (or null); required without it.
    low, high : float
        Accepted range; give ``high`` for every count that sizes a model, so that a hostile
        value cannot make a load hang or exhaust memory.

    Raises
    ------
    ConfigError
        Located: missing, not an integer (``4.5``, ``true``, text), or out of range.
    """
    value = _field(mapping, key, context, default)
    if value is default and default is not REQUIRED:
        return default
    if isinstance(value, bool) or not isinstance(value, int):
        raise ConfigError(f"expected an integer, got {value!r}"[:200], where(mapping, key, context))
    if not low <= value <= high:
        bounds = (f">= {low:g} and <= {high:g}" if math.isfinite(high) and math.isfinite(low) else
                  f">= {low:g}" if math.isfinite(low) else f"<= {high:g}")
        raise ConfigError(f"expected an integer {bounds}, got {value!r}"[:200], where(mapping, key, context))
    return int(value)


def as_vector(mapping: Any, key: Any, length: int | None = None, context: str = "<input>",
              default: Any = REQUIRED) -> tuple[float, ...]:
    """``mapping[key]`` as a list of finite numbers (of ``length`` entries when given).

    Raises
    ------
    ConfigError
        Located: missing, not a list, an entry not a finite number, or the wrong length.
    """
    value = _field(mapping, key, context, default)
    if value is default and default is not REQUIRED:
        return default
    size = f"{length} " if length is not None else ""
    if (not isinstance(value, list) or (length is not None and len(value) != length)
            or not all(isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) for v in value)):
        raise ConfigError(f"expected a list of {size}finite numbers, got {value!r}"[:200], where(mapping, key, context))
    return tuple(float(v) for v in value)


def as_mapping(mapping: Any, key: Any, context: str = "<input>", default: Any = REQUIRED) -> dict:
    """``mapping[key]`` as a mapping (an empty or null field gives ``default`` when one is given).

    Raises
    ------
    ConfigError
        Located: missing or not a mapping.
    """
    value = _field(mapping, key, context, default)
    if value is default and default is not REQUIRED:
        return default
    if not isinstance(value, dict):
        raise ConfigError(f"expected a mapping, got {type(value).__name__} {value!r}"[:200], where(mapping, key, context))
    return value


def as_text(mapping: Any, key: Any, context: str = "<input>", default: Any = REQUIRED,
            choices: Iterable[str] | None = None) -> str:
    """``mapping[key]`` as a non-empty string (one of ``choices`` when given).

    Raises
    ------
    ConfigError
        Located: missing, not a string, empty, or not one of the choices.
    """
    value = _field(mapping, key, context, default)
    if value is default and default is not REQUIRED:
        return default
    if not isinstance(value, str) or not value:
        raise ConfigError(f"expected a name (text), got {value!r}"[:200], where(mapping, key, context))
    if choices is not None and value not in (choices := list(choices)):
        raise ConfigError(f"expected one of {', '.join(choices)}, got {value!r}", where(mapping, key, context))
    return value


def as_text_list(mapping: Any, key: Any, context: str = "<input>", default: Any = REQUIRED) -> tuple[str, ...]:
    """``mapping[key]`` as a list of non-empty strings.

    Raises
    ------
    ConfigError
        Located: missing, not a list, or an entry that is not a non-empty string.
    """
    value = _field(mapping, key, context, default)
    if value is default and default is not REQUIRED:
        return default
    if not isinstance(value, list) or not all(isinstance(v, str) and v for v in value):
        raise ConfigError(f"expected a list of names, got {value!r}"[:200], where(mapping, key, context))
    return tuple(value)


def _name_max(folder: Path) -> int:
    try:
        return os.pathconf(folder, "PC_NAME_MAX")
    except (OSError, ValueError, AttributeError):  # not every platform or file system says
        return 255


def _existing_ancestor(folder: Path, location: str) -> Path:
    """The nearest existing ancestor of ``folder``; every missing component must be creatable."""
    probe = folder
    while not probe.exists():
        if probe.is_symlink():  # a dangling link: mkdir would fail on it
            raise OutputError(f"{probe} is a broken symbolic link; remove it or choose another output",
                              location)
        if probe.parent == probe:
            break
        probe = probe.parent
    if not probe.is_dir():
        raise OutputError(f"{probe} is a file, so no folder can be made under it; choose another output",
                          location)
    return probe


def check_writable(path: str | os.PathLike, folder: bool = False, location: str | None = None) -> Path:
    """Check, before any long computation, that an output can be written.

    The check is a real probe, not a permission-bit test (``os.access`` says yes to root on a
    read-only mount): a temporary file is created and removed in the folder the output goes to
    (or, if that folder does not exist yet, in its nearest existing ancestor, where it would be
    made). Nothing is left behind; missing folders are not created.

    Parameters
    ----------
    path : path-like
        The output file, or with ``folder=True`` the output folder.
    folder : bool
        ``path`` names a folder (it may exist, as a folder) rather than a file.
    location : str, optional
        Where the path came from for the message (default: the path itself).

    Returns
    -------
    Path
        ``path``, as a Path.

    Raises
    ------
    OutputError
        The path (or a part of it) is a file where a folder is needed or a folder where a file
        is, a name is longer than the file system allows, or the folder cannot be written.
    """
    path = Path(path)
    where_ = location or str(path)
    limit = _name_max(Path("."))
    for part in path.parts:  # before any stat: a too-long name makes exists() raise
        if len(os.fsencode(part)) > limit:
            raise OutputError(f"the name {part[:40]!r}... is longer than the file system allows "
                              f"({len(os.fsencode(part))} > {limit} bytes); choose a shorter one", where_)
    if folder:
        if path.exists() and not path.is_dir():
            raise OutputError("exists and is not a folder; choose another output folder", where_)
        target = path
    else:
        if path.is_dir():
            raise OutputError("is a folder; name a file (or remove the folder)", where_)
        target = path.parent
    probe_in = _existing_ancestor(target, where_)
    try:
        fd, tmp = tempfile.mkstemp(prefix=".workbench-write-check.", dir=probe_in)
    except OSError as exc:
        raise OutputError(f"cannot write in {probe_in} ({exc.strerror}); choose another output", where_) from None
    os.close(fd)
    os.unlink(tmp)
    return path


def atomic_write(path: str | os.PathLike, data: str | bytes) -> Path:
    """Write a file atomically: a temporary file in the same folder, then rename.

    A failure leaves either the old file or nothing, never a half-written one.

    Parameters
    ----------
    path : path-like
        Destination.
    data : str or bytes
        Content (text is written as UTF-8).

    Returns
    -------
    Path
        The destination path.

    Raises
    ------
    OutputError
        The file cannot be written (read-only folder, a file in the way of a folder, a folder in
        the way of the file, a name too long, the disk full); nothing is left behind.
    """
    path = Path(path)
    try:
        return _atomic_write(path, data)
    except OSError as exc:
        reason = exc.strerror or type(exc).__name__
        raise OutputError(f"could not write this file ({reason})", str(path)) from None


def _atomic_write(path: Path, data: str | bytes) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    mode = "wb" if isinstance(data, bytes) else "w"
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, mode, **({} if mode == "wb" else {"encoding": "utf-8"})) as fh:
            fh.write(data)
        # mkstemp creates the file 0600; give it the permissions an ordinary open() would
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
    return path
