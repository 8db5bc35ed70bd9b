"""YAML loading with located errors.

Every YAML input of the workbench (design files, model files, spec sets, beam data) is read with
:func:`load_yaml`, which returns ordinary Python containers whose mappings and sequences remember
the file and line of every entry. Validation code then reports problems with
:func:`located` (``"designs/x.yaml:14: field plant.model: unknown model 'foo' (known: ...)"``),
so a user can go straight to the line.

Non-finite numbers (``.nan``, ``.inf``) are rejected at load time unless ``allow_nonfinite`` is
set: a NaN in a design file is always a typo.
"""
from __future__ import annotations

import contextlib
import contextvars
import math
import os
import tempfile
from pathlib import Path
from typing import Any, Iterable

import yaml

from workbench.errors import ConfigError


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


class _LocatingLoader(yaml.SafeLoader):
    """SafeLoader that builds :class:`YamlMap` / :class:`YamlList` with line numbers."""


def _construct(loader: _LocatingLoader, node: yaml.Node, path: str, allow_nonfinite: bool):
    source = loader.name
    if isinstance(node, yaml.MappingNode):
        loader.flatten_mapping(node)
        out = YamlMap()
        out.source, out.line, out.path = source, node.start_mark.line + 1, path
        for key_node, value_node in node.value:
            key = loader.construct_object(key_node, deep=True)
            if key in out:
                raise ConfigError(f"duplicate key {key!r}",
                                  f"{source}:{key_node.start_mark.line + 1}: field {_join(path, key)}")
            out.key_lines[key] = key_node.start_mark.line + 1
            out[key] = _construct(loader, value_node, _join(path, key), allow_nonfinite)
        return out
    if isinstance(node, yaml.SequenceNode):
        out = YamlList()
        out.source, out.line, out.path = source, node.start_mark.line + 1, path
        for i, item in enumerate(node.value):
            out.item_lines.append(item.start_mark.line + 1)
            out.append(_construct(loader, item, f"{path}[{i}]", allow_nonfinite))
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
        The file does not exist, is not valid YAML (with its line and column), or holds a
        non-finite number.
    """
    path = Path(path)
    try:
        text = path.read_text()
    except OSError as exc:
        raise ConfigError(f"cannot read file ({exc.strerror})", str(path)) from None
    note_input(path)
    return loads_yaml(text, source=str(path), allow_nonfinite=allow_nonfinite)


def loads_yaml(text: str, source: str = "<string>", allow_nonfinite: bool = False) -> Any:
    """Parse YAML text into located containers (see :func:`load_yaml`)."""
    loader = _LocatingLoader(text)
    loader.name = source
    try:
        node = loader.get_single_node()
        if node is None:
            raise ConfigError("empty document", source)
        return _construct(loader, node, "", allow_nonfinite)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark
        where = f"{source}:{mark.line + 1}:{mark.column + 1}" if mark else source
        raise ConfigError(f"invalid YAML: {exc.problem}", where) from None
    finally:
        loader.dispose()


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
    """Reject unknown keys (typos) with a located message listing the allowed ones."""
    allowed = list(allowed)
    for key in mapping:
        if key not in allowed:
            raise ConfigError(f"unknown field {key!r} (allowed: {', '.join(allowed)})",
                              where(mapping, key, context))


def as_number(mapping: Any, key: Any, context: str = "<input>") -> float:
    """``mapping[key]`` as a finite float, or a located :class:`ConfigError`."""
    value = mapping[key]
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise ConfigError(f"expected a finite number, got {value!r}", where(mapping, key, context))
    return float(value)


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
    """
    path = Path(path)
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
