"""Reading and writing :class:`LinearModel` files in every supported format.

The format is chosen by the file's suffix. :func:`read_model` and :func:`write_model` are the
one way in and out; :func:`workbench.lti.load_model` (what a design file's ``plant.model`` and
``design model show`` use) hands every file path to :func:`read_model`.

Generic state-space YAML (``.yaml``, ``.yml``)
    A model of the user's own as matrices with names; no ``structure:`` key::

        name: heli_hover                 # optional (default: the file name)
        description: ...                 # optional
        source: ...                      # optional
        states:  [u, w, q, theta, v, p, r, phi]
        inputs:  [dlon, dcol, dlat, dped]
        outputs: [u, w, q, theta, v, p, r, phi]
        units: {u: ft/s, q: rad/s, theta: rad, dlon: in}   # optional, any named signal
        A: [[...], ...]                  # n x n, one list of numbers per row
        B: [[...], ...]                  # n x m
        C: [[...], ...]                  # p x n
        D: [[...], ...]                  # optional p x m (default zero)
        E: [[...], ...]                  # optional n x n: descriptor form E xdot = A x + B u

    A descriptor model is brought to the standard form ``xdot = E^-1 A x + E^-1 B u`` when
    read (a singular ``E``, i.e. algebraic constraints, is an error). A YAML file *with* a
    ``structure:`` key is one of the stability-derivative formats of the published LCTR2 models
    (:mod:`workbench.lti.published`); ``structure: state_space`` is this format again.

MATLAB ``.mat`` (v4 to v7; read and written with :mod:`scipy.io`)
    Variables ``A``, ``B``, ``C``, optional ``D`` and ``E``; the names as cell arrays of char (or
    char matrices), under ``states`` / ``inputs`` / ``outputs`` or MATLAB's ``ss`` property
    names ``StateName`` / ``InputName`` / ``OutputName``; units as ``StateUnit`` /
    ``InputUnit`` / ``OutputUnit`` cell arrays (``''`` for none) or a struct ``units`` of
    signal name to unit; ``Name`` (char); ``Metadata`` (JSON text). Missing or empty names
    become ``x1..``, ``u1..``, ``y1..`` as in MATLAB. A struct variable holding these fields is
    read too. An ``ss`` object saved as such cannot be read outside MATLAB (it is an opaque
    class object); save its matrices and name lists. From MATLAB, after
    ``[A,B,C,D] = ssdata(sys); StateName = sys.StateName; InputName = sys.InputName;
    OutputName = sys.OutputName;``::

        save heli.mat A B C D StateName InputName OutputName

    and back: ``sys = ss(A, B, C, D, 'StateName', StateName, 'InputName', InputName,
    'OutputName', OutputName)``. :func:`write_model` writes this layout (names and units as
    column cell arrays, as MATLAB's own ``ss`` properties are).

NumPy ``.npz``
    A file written by :meth:`LinearModel.save` (lossless: also the metadata), or plain arrays
    with the variable names of the ``.mat`` layout (``numpy.savez(f, A=A, B=B, C=C,
    states=[...])``). :func:`write_model` writes the former.

python-control
    :meth:`LinearModel.to_control` and :meth:`LinearModel.from_control` convert to and from a
    ``StateSpace`` with the same state, input and output labels (python-control has no units:
    pass them to ``from_control``).

Every format keeps the matrices bit-exactly, the names and the units of the model's signals;
``.npz`` and ``.mat`` also keep the metadata, the YAML its ``description`` and ``source``.
Every output file is written atomically; every problem a user can cause is a
:class:`~workbench.errors.ConfigError` (YAML: ``file:line: field``) or
:class:`~workbench.errors.ModelError` (``file: variable``).
"""
from __future__ import annotations

import io
import json
import os
from pathlib import Path
from typing import Any, Mapping

import numpy as np

from workbench.config import atomic_write, check_keys, dump_yaml, load_yaml, note_input, require, where
from workbench.errors import ConfigError, ModelError
from workbench.lti.linear_model import LinearModel

#: File suffixes :func:`read_model` and :func:`write_model` understand.
MODEL_SUFFIXES = (".yaml", ".yml", ".npz", ".mat")

#: Top-level keys of the generic state-space YAML.
STATE_SPACE_KEYS = ("name", "description", "source", "states", "inputs", "outputs", "units",
                    "A", "B", "C", "D", "E")

# keys that only the derivative formats use: a file with them but no ``structure:`` was meant
# to be one of those, and "unknown field 'L'" would not tell the user what is missing
_DERIVATIVE_ONLY_KEYS = ("Y", "L", "N", "Z", "eta", "zeta", "omega", "controls", "theta0")

# (group, generic name, MATLAB ss property, MATLAB unit property, default-name letter)
_GROUPS = (("states", "states", "StateName", "StateUnit", "x"),
           ("inputs", "inputs", "InputName", "InputUnit", "u"),
           ("outputs", "outputs", "OutputName", "OutputUnit", "y"))


# ---------------------------------------------------------------------------------- dispatch
def read_model(path: str | os.PathLike) -> LinearModel:
    """Read a linear model from a file, in the format its suffix names.

    Parameters
    ----------
    path : path-like
        A ``.yaml`` / ``.yml`` (generic state-space, or a derivative format with a
        ``structure:`` key), ``.mat`` or ``.npz`` file (see the module docstring). Matrices are
        in the file's own units (``A`` in 1/s, ``B`` in state units per input unit per second).

    Returns
    -------
    LinearModel
        Named after the file's ``name`` (default: the file name without suffix).

    Raises
    ------
    ModelError
        Unknown suffix, unreadable file, or an inconsistent ``.mat`` / ``.npz`` model (the
        message names the file and variable).
    ConfigError
        A malformed YAML model (file, line and field named).
    """
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix in (".yaml", ".yml"):
        return _read_yaml(path)
    if suffix in (".npz", ".mat") and not path.is_file():
        # the readers' own messages for a missing file are obscure (scipy: "Reader needs file name")
        raise ModelError("cannot read file (No such file or directory)", str(path))
    if suffix == ".npz":
        return _read_npz(path)
    if suffix == ".mat":
        return _read_mat(path)
    raise ModelError(f"unknown model file type {path.suffix or '(no suffix)'!r} "
                     f"(known: {', '.join(MODEL_SUFFIXES)})", str(path))


def write_model(model: LinearModel, path: str | os.PathLike) -> Path:
    """Write a linear model in the format its suffix names, atomically.

    Parameters
    ----------
    model : LinearModel
        The model (matrices in its own units, written unchanged).
    path : path-like
        ``.npz`` (lossless), ``.mat`` (MATLAB layout of the module docstring) or ``.yaml`` /
        ``.yml`` (generic state-space YAML).

    Returns
    -------
    Path
        The file written.

    Raises
    ------
    ModelError
        Unknown suffix.
    """
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix in (".yaml", ".yml"):
        return atomic_write(path, state_space_yaml(model))
    if suffix == ".npz":
        return model.save(path)
    if suffix == ".mat":
        return write_mat(model, path)
    raise ModelError(f"cannot write a model as {path.suffix or '(no suffix)'!r} "
                     f"(known: {', '.join(MODEL_SUFFIXES)})", str(path))


# ---------------------------------------------------------------------------------- YAML
def _read_yaml(path: Path) -> LinearModel:
    doc = load_yaml(path)
    if not isinstance(doc, dict):
        raise ConfigError("a model file must be a mapping (states, inputs, outputs, A, B, C, ...)",
                          str(path))
    if "structure" in doc:
        # the derivative formats live with the published models that use them; that module
        # imports this one (its load_model reads files here), so the import waits until needed
        from workbench.lti.published import model_from_document

        return model_from_document(doc, path)
    hinted = [k for k in _DERIVATIVE_ONLY_KEYS if k in doc]
    if hinted and "A" not in doc:
        raise ConfigError(f"missing required field 'structure' (field {hinted[0]!r} belongs to a "
                          "stability-derivative model: structure: lateral_directional or heave); "
                          "a state-space model gives states, inputs, outputs, A, B, C instead",
                          where(doc))
    return state_space_from_document(doc, path)


def state_space_from_document(doc: Mapping, path: str | os.PathLike,
                              extra_keys: tuple[str, ...] = ()) -> LinearModel:
    """Build a model from a parsed generic state-space YAML document.

    Parameters
    ----------
    doc : mapping
        The document as :func:`workbench.config.load_yaml` returns it (located, so every error
        names the file and line).
    path : path-like
        The file, for the default model name.
    extra_keys : tuple of str
        Further top-level keys to accept and ignore (``structure`` for the published format).

    Returns
    -------
    LinearModel
        In the standard form ``xdot = A x + B u`` (a descriptor ``E`` is solved away);
        ``metadata`` holds ``description`` and ``source`` when given.

    Raises
    ------
    ConfigError
        Missing or unknown key, a name that is not a string or appears twice, a matrix of the
        wrong shape or with a non-numeric entry, a unit for a signal the model does not have,
        or a singular ``E``; each located (``file:line: field``).
    """
    check_keys(doc, list(STATE_SPACE_KEYS) + list(extra_keys))
    names = {key: _yaml_names(doc, key) for key in ("states", "inputs", "outputs")}
    n, m, p = (len(names[k]) for k in ("states", "inputs", "outputs"))
    A = _yaml_matrix(doc, "A", (n, n), "states x states")
    B = _yaml_matrix(doc, "B", (n, m), "states x inputs")
    C = _yaml_matrix(doc, "C", (p, n), "outputs x states")
    D = _yaml_matrix(doc, "D", (p, m), "outputs x inputs") if "D" in doc else np.zeros((p, m))
    if "E" in doc:
        E = _yaml_matrix(doc, "E", (n, n), "states x states")
        A, B = _standard_form(E, A, B, where(doc, "E"))
    units = _yaml_units(doc, names)
    meta = {}
    for key in ("description", "source"):
        if key in doc:
            meta[key] = str(require(doc, key, (str, int, float)))
    name = str(require(doc, "name", (str, int, float))) if "name" in doc else Path(path).stem
    try:
        return LinearModel(A, B, C, D, units=units, name=name, metadata=meta, **names)
    except ModelError as exc:       # the checks above should leave nothing; locate it anyway
        raise ConfigError(exc.message, where(doc)) from None


def _yaml_names(doc, key: str) -> list[str]:
    value = require(doc, key, list)
    out, first = [], {}
    for i, item in enumerate(value):
        # YAML 1.1 reads on/off/yes/no as booleans and 1 as a number: say how to keep the name
        if not isinstance(item, str) or not item:
            raise ConfigError(f"expected a signal name (a non-empty string), got {item!r}; quote it "
                              f"('{item}') if it is meant as a name", where(value, i))
        if item in first:
            raise ConfigError(f"duplicate {key[:-1]} name {item!r} (also {key}[{first[item]}])",
                              where(value, i))
        first[item] = i
        out.append(item)
    return out


def _yaml_matrix(doc, key: str, shape: tuple[int, int], meaning: str) -> np.ndarray:
    rows = require(doc, key)
    loc = where(doc, key)
    if not isinstance(rows, list):
        raise ConfigError(f"matrix {key} must be a list of rows, each a list of numbers ({meaning})", loc)
    if not rows and 0 in shape:
        return np.zeros(shape)
    values = []
    for i, row in enumerate(rows):
        if not isinstance(row, list):
            raise ConfigError(f"row {i} of matrix {key} must be a list of numbers, got {row!r}",
                              where(rows, i))
        for j, entry in enumerate(row):
            if isinstance(entry, bool) or not isinstance(entry, (int, float)):
                raise ConfigError(f"matrix {key} entry [{i}][{j}] must be a number, got {entry!r}",
                                  where(row, j))
        if values and len(row) != len(values[0]):
            raise ConfigError(f"row {i} of matrix {key} has {len(row)} entries, row 0 has "
                              f"{len(values[0])}", where(rows, i))
        values.append([float(v) for v in row])
    M = np.array(values, dtype=float).reshape(len(values), len(values[0]) if values else 0)
    if M.shape != shape:
        raise ConfigError(f"matrix {key} has shape {M.shape[0]}x{M.shape[1]}, expected "
                          f"{shape[0]}x{shape[1]} ({meaning})", loc)
    return M


def _yaml_units(doc, names: Mapping[str, list[str]]) -> dict[str, str]:
    if "units" not in doc:
        return {}
    units = require(doc, "units", dict)
    signals = {s for group in names.values() for s in group}
    for key, value in units.items():
        if key not in signals:
            raise ConfigError(f"unit for {key!r}, which is not a state, input or output of the model "
                              "(units maps signal names to unit strings, e.g. {p: rad/s})",
                              where(units, key))
        if not isinstance(value, str):
            raise ConfigError(f"unit of {key!r} must be a string, got {value!r}", where(units, key))
    return {str(k): str(v) for k, v in units.items()}


def state_space_yaml(model: LinearModel) -> str:
    """The model as generic state-space YAML text (what :func:`write_model` writes).

    Parameters
    ----------
    model : LinearModel
        Matrices in the model's own units.

    Returns
    -------
    str
        YAML that :func:`read_model` reads back to the same matrices (bit-exact: each number
        is written with the shortest text that reads back to the same float), names and the
        units of the model's signals.
    """
    header: dict[str, Any] = {"name": model.name}
    for key in ("description", "source"):
        if key in model.metadata:
            header[key] = str(model.metadata[key])
    header.update(states=list(model.states), inputs=list(model.inputs), outputs=list(model.outputs))
    # only the units of the model's own signals: the reader rejects any other (a typo guard)
    signals = dict.fromkeys(model.states + model.inputs + model.outputs)
    units = {s: model.units[s] for s in signals if s in model.units}
    if units:
        header["units"] = units
    text = ["# Linear state-space model: xdot = A x + B u, y = C x + D u (workbench.lti.model_files)",
            dump_yaml(header, default_flow_style=None, width=float("inf"), allow_unicode=True).rstrip()]
    for key in ("A", "B", "C", "D"):
        M = getattr(model, key)
        if M.shape[0] == 0 or M.shape[1] == 0:
            text.append(f"{key}: []")
            continue
        text.append(f"{key}:")
        text.extend("  - [" + ", ".join(_yaml_float(v) for v in row) + "]" for row in M)
    return "\n".join(text) + "\n"


def _yaml_float(value: float) -> str:
    text = repr(float(value))
    # YAML 1.1 (PyYAML) reads "1e-05" as a string: a float needs a '.' in its mantissa
    if "e" in text and "." not in text:
        text = text.replace("e", ".0e", 1)
    return text


# ---------------------------------------------------------------------------------- descriptor
def _standard_form(E: np.ndarray, A: np.ndarray, B: np.ndarray, loc: str,
                   error: type = ConfigError) -> tuple[np.ndarray, np.ndarray]:
    """``(E^-1 A, E^-1 B)`` of the descriptor model ``E xdot = A x + B u``; ``error`` (located
    at ``loc``) if ``E`` is singular."""
    # singular means rank-deficient, not badly scaled: equilibrate rows (equations) and columns
    # (states), which may carry very different units, before judging the condition number
    r = 1.0 / np.maximum(np.max(np.abs(E), axis=1), 1e-300)
    c = 1.0 / np.maximum(np.max(np.abs(E * r[:, None]), axis=0), 1e-300)
    scaled = E * r[:, None] * c[None, :]
    cond = np.linalg.cond(scaled) if E.size else 1.0
    if not np.isfinite(cond) or cond > 1e12:
        rank = np.linalg.matrix_rank(scaled)
        raise error(f"matrix E is singular (rank {rank} of {E.shape[0]}): the model has "
                          "algebraic constraints, not only differential equations; eliminate the "
                          "constrained states (e.g. quasi-statically) before reading it", loc)
    solved = np.linalg.solve(E, np.hstack([A, B]))
    n = A.shape[0]
    return solved[:, :n], solved[:, n:]


# ---------------------------------------------------------------------------------- .mat / .npz
def _read_mat(path: Path) -> LinearModel:
    import scipy.io
    import scipy.io.matlab

    try:
        data = scipy.io.loadmat(path, squeeze_me=False, chars_as_strings=True)
    except NotImplementedError:   # scipy raises this for the HDF5-based v7.3 files
        raise ModelError("MATLAB v7.3 (HDF5) .mat files are not readable; save with "
                         "save(..., '-v7')", str(path)) from None
    except (OSError, ValueError, TypeError, scipy.io.matlab.MatReadError) as exc:
        raise ModelError(f"not a readable MATLAB .mat file ({exc})", str(path)) from None
    note_input(path)
    variables = {k: v for k, v in data.items() if not k.startswith("__")}
    if "A" not in variables:
        opaque = [k for k, v in variables.items() if isinstance(v, scipy.io.matlab.MatlabOpaque)]
        structs = [k for k, v in variables.items() if _is_struct(v) and "A" in v.dtype.names]
        if len(structs) == 1:
            struct = variables[structs[0]]
            variables = {name: struct[name][0, 0] for name in struct.dtype.names}
        elif opaque:
            raise ModelError(f"variable {opaque[0]!r} is a MATLAB object (an ss?), which only MATLAB "
                             "can read; save its matrices and names instead: [A,B,C,D] = ssdata(sys); "
                             "StateName = sys.StateName; ...; save f.mat A B C D StateName InputName "
                             "OutputName", str(path))
        else:
            raise ModelError(f"no matrix 'A' in the file (variables: {', '.join(variables) or 'none'})",
                             str(path))
    return _model_from_arrays(variables, path, padded_chars=True)


def _read_npz(path: Path) -> LinearModel:
    import zipfile

    if not zipfile.is_zipfile(path):    # else numpy's message speaks of pickled data
        raise ModelError("not a .npz file (a .npz is a zip archive of arrays, numpy.savez)", str(path))
    try:
        with np.load(path, allow_pickle=False) as data:
            files = list(data.files)
            plain = None if "info" in files else {k: data[k] for k in files}
    except (OSError, ValueError) as exc:
        raise ModelError(f"not a readable .npz model file ({exc})", str(path)) from None
    note_input(path)
    if plain is None:               # written by LinearModel.save
        return LinearModel.load(path)
    if "A" not in plain:
        raise ModelError(f"no array 'A' in the file (arrays: {', '.join(files) or 'none'})", str(path))
    return _model_from_arrays(plain, path, padded_chars=False)


def _is_struct(value) -> bool:
    return isinstance(value, np.ndarray) and value.dtype.names is not None and value.size == 1


def _model_from_arrays(variables: Mapping[str, Any], path: Path, padded_chars: bool) -> LinearModel:
    """A model from the variables of a ``.mat`` or plain ``.npz`` file (module docstring)."""
    src = str(path)
    A = _array_matrix(variables, "A", src)
    n = A.shape[0]
    if A.shape != (n, n):
        raise ModelError(f"A must be square, got shape {A.shape[0]}x{A.shape[1]}", f"{src}: variable A")
    B = _array_matrix(variables, "B", src)
    C = _array_matrix(variables, "C", src)
    m, p = B.shape[1], C.shape[0]
    D = _array_matrix(variables, "D", src) if "D" in variables else np.zeros((p, m))
    for key, M, shape, meaning in (("B", B, (n, m), "states x inputs"), ("C", C, (p, n), "outputs x states"),
                                   ("D", D, (p, m), "outputs x inputs")):
        if M.shape != shape:
            raise ModelError(f"{key} has shape {M.shape[0]}x{M.shape[1]}, expected {shape[0]}x{shape[1]} "
                             f"({meaning})", f"{src}: variable {key}")
    if "E" in variables:
        E = _array_matrix(variables, "E", src)
        if E.shape != (n, n):
            raise ModelError(f"E has shape {E.shape[0]}x{E.shape[1]}, expected {n}x{n}", f"{src}: variable E")
        A, B = _standard_form(E, A, B, f"{src}: variable E", ModelError)
    sizes = {"states": n, "inputs": m, "outputs": p}
    names, units = {}, {}
    for group, generic, matlab, unit_key, letter in _GROUPS:
        given = [k for k in (generic, matlab) if k in variables]
        if len(given) == 2:
            raise ModelError(f"both {generic!r} and {matlab!r} name the {group}; keep one", src)
        count = sizes[group]
        listed = _strings(variables[given[0]], f"{src}: variable {given[0]}", padded_chars) if given else []
        if given and len(listed) != count:
            raise ModelError(f"{len(listed)} names for {count} {group}", f"{src}: variable {given[0]}")
        # MATLAB leaves unnamed signals '' (its default StateName); number them as MATLAB shows them
        group_names = [nm or f"{letter}{i + 1}" for i, nm in enumerate(listed)] if given else \
            [f"{letter}{i + 1}" for i in range(count)]
        dup = next((nm for i, nm in enumerate(group_names) if nm in group_names[:i]), None)
        if dup is not None:
            raise ModelError(f"duplicate {group[:-1]} name {dup!r}", f"{src}: variable {given[0]}")
        names[group] = group_names
        if unit_key in variables:
            unit_list = _strings(variables[unit_key], f"{src}: variable {unit_key}", padded_chars)
            if len(unit_list) != count:
                raise ModelError(f"{len(unit_list)} units for {count} {group}", f"{src}: variable {unit_key}")
            units.update({nm: u for nm, u in zip(group_names, unit_list) if u})
    if "units" in variables:
        units.update(_units_struct(variables["units"], names, src))
    name = "".join(_strings(variables["Name"], f"{src}: variable Name", padded_chars)) \
        if "Name" in variables else ""
    meta: Any = {}
    if "Metadata" in variables:
        text = "".join(_strings(variables["Metadata"], f"{src}: variable Metadata", padded_chars))
        try:
            meta = json.loads(text or "{}")
        except ValueError:
            meta = None
        if not isinstance(meta, dict):
            raise ModelError("Metadata must be JSON text of a mapping", f"{src}: variable Metadata")
    return LinearModel(A, B, C, D, units=units, name=name or path.stem, metadata=meta, **names)


def _array_matrix(variables: Mapping[str, Any], key: str, src: str) -> np.ndarray:
    loc = f"{src}: variable {key}"
    if key not in variables:
        raise ModelError(f"missing matrix {key!r}", src)
    value = variables[key]
    if hasattr(value, "toarray"):       # MATLAB sparse matrices load as scipy.sparse
        value = value.toarray()
    value = np.asarray(value)
    if value.dtype.kind not in "biuf":
        kind = "complex" if value.dtype.kind == "c" else str(value.dtype)
        raise ModelError(f"{key} must be a real numeric matrix, got {kind} entries", loc)
    if value.ndim != 2:
        raise ModelError(f"{key} must be a 2-D matrix, got {value.ndim} dimension(s) {value.shape}", loc)
    if not np.all(np.isfinite(value)):
        raise ModelError(f"{key} has non-finite entries", loc)
    return value.astype(float)


def _strings(value, loc: str, padded_chars: bool) -> list[str]:
    """Names from a cell array of char, a char matrix, a string or a numpy string array."""
    if isinstance(value, str):
        return [value]
    arr = np.asarray(value)
    if arr.dtype.kind == "U":
        # a MATLAB char matrix pads its rows with blanks to equal length
        return [s.rstrip() if padded_chars else str(s) for s in arr.ravel(order="F")]
    if arr.dtype.kind == "O":
        out = []
        for item in arr.ravel(order="F"):
            inner = np.asarray(item)
            if inner.dtype.kind != "U" or inner.size > 1:
                raise ModelError("expected a cell array of char (one name per cell)", loc)
            out.append(str(inner.ravel()[0]).rstrip() if inner.size else "")
        return out
    raise ModelError(f"expected names as a cell array of char, got {arr.dtype} values", loc)


def _units_struct(value, names: Mapping[str, list[str]], src: str) -> dict[str, str]:
    loc = f"{src}: variable units"
    if not _is_struct(value):
        raise ModelError("units must be a struct of signal name to unit (units.p = 'rad/s')", loc)
    signals = {s for group in names.values() for s in group}
    out = {}
    for field in value.dtype.names:
        if field not in signals:
            raise ModelError(f"unit for {field!r}, which is not a state, input or output of the model", loc)
        unit = _strings(value[field][0, 0], f"{loc}.{field}", True)
        if len(unit) != 1:
            raise ModelError(f"unit of {field!r} must be one char string", loc)
        if unit[0]:
            out[field] = unit[0]
    return out


def write_mat(model: LinearModel, path: str | os.PathLike) -> Path:
    """Write a model for MATLAB (the layout of the module docstring), atomically.

    Parameters
    ----------
    model : LinearModel
        Matrices in the model's own units, written unchanged.
    path : path-like
        The ``.mat`` file.

    Returns
    -------
    Path
        The file written: ``A, B, C, D``; ``StateName, InputName, OutputName`` and
        ``StateUnit, InputUnit, OutputUnit`` (column cell arrays, ``''`` for no unit);
        ``Name``; ``Metadata`` (JSON text).
    """
    import scipy.io

    def cell(strings):
        out = np.empty((len(strings), 1), dtype=object)
        for i, s in enumerate(strings):
            out[i, 0] = s
        return out

    variables = {"A": model.A, "B": model.B, "C": model.C, "D": model.D, "Name": model.name,
                 "Metadata": json.dumps(dict(model.metadata))}
    for group, _, matlab, unit_key, _ in _GROUPS:
        signals = getattr(model, group)
        variables[matlab] = cell(list(signals))
        variables[unit_key] = cell([model.units.get(s, "") for s in signals])
    buf = io.BytesIO()
    scipy.io.savemat(buf, variables, oned_as="column")
    return atomic_write(path, buf.getvalue())
