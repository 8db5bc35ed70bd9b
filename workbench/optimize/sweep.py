"""``design sweep``: independent design variants, each a full three-stage optimisation, through
one executor (serial, local processes, Dask).

A sweep takes one or more ``--param PATH=v1,v2,...``; the points are the Cartesian product of
the values, the first parameter varying slowest, numbered in that order (the order of the rows
of ``sweep.csv`` whichever executor ran them). ``PATH`` is a dotted path into the design file:

``specs.override.DstBwG1.heave.level12``
    a spec parameter (the spec key may itself contain dots: under ``specs.override`` everything
    but the last component is the key);
``architecture.axes.heave.crossover``, ``architecture.axes.roll.command_model.natural_frequency``
    a block parameter (list items by index: ``...feedback.0.integral_ratio``);
``plant.A.w.w``, ``plant.B.w.dcol``, ``plant.scale.A.w.w``
    a plant perturbation: the matrix entry (row name, column name) set to the value, or, under
    ``scale``, multiplied by it. Outputs that are exact state derivatives (a row of ``C``/``D``
    equal to the row of ``A``/``B`` of the perturbed state) are perturbed with it; other
    outputs keep their published rows. The perturbed plant is saved as ``plant.npz`` beside
    the point's design file.

Each point's design file is written to ``DIR/point_NNN/design.yaml`` (relative references made
absolute) and the worker rebuilds its :class:`~workbench.design.Design` from that
path. Outputs: ``DIR/point_NNN/result.json`` (as ``design run`` writes) and ``DIR/sweep.csv``
(one row per point: ``point``, ``param:<PATH>``, ``success``, then the columns of
:func:`design_row`), rewritten atomically as points finish.
"""
from __future__ import annotations

import hashlib
import itertools
import time
from pathlib import Path
from typing import Any, Sequence

import numpy as np
import yaml

from workbench.config import atomic_write, check_writable, dump_yaml, load_yaml, plain, where
from workbench.design.design import load_design
from workbench.design.plant_source import MODEL_FILE_SUFFIXES, resolve_input_path
from workbench.design.spec_sets import resolve_set_path
from workbench.errors import ConfigError
from workbench.lti.published import load_model

#: Frequency range of the actuator RMS columns, rad/s (Table 6.1's actuator RMS, Eqn 6.8 form).
ACTUATOR_RMS_RANGE = (0.1, 100.0)
_MATRICES = ("A", "B", "C", "D")


# ---------------------------------------------------------------------------- shared helpers
def file_sha256(path: str | Path) -> str:
    """SHA-256 of a file's bytes (hex)."""
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


_DESIGNS: dict[tuple[str, str], Any] = {}


def cached_design(path: str | Path):
    """The :class:`Design` of a YAML file, built once per process and file content.

    Workers call this: a worker that runs several steps or points of the same file builds its
    architecture and spec set once.
    """
    path = Path(path).resolve()
    key = (str(path), file_sha256(path))
    if key not in _DESIGNS:
        if len(_DESIGNS) >= 4:
            _DESIGNS.pop(next(iter(_DESIGNS)))
        _DESIGNS[key] = load_design(path)
    return _DESIGNS[key]


def prepare_design(path: str | Path) -> str:
    """Build and cache a design in this process (a task to warm up workers); returns its name."""
    return cached_design(path).name


def structural_mode_damping(plant, closed_loop) -> dict[str, float]:
    """Closed-loop damping ratio of each structural mode of the plant.

    A plant mode is structural when its participation factors (``|w_i v_i|``, left times right
    eigenvector, normalised to sum 1) lie mostly (> 0.5) on the plant's elastic states
    (``metadata["elastic_states"]``). Its closed-loop counterpart is the closed-loop
    oscillatory eigenvalue with the largest participation of those same elastic states (the
    closed loop keeps the plant's state names); the eigenvalue nearest the open-loop one breaks
    ties. Participation, not distance, chooses, because notch filters place closed-loop poles
    at the structural frequency that the states of the mode do not take part in.

    Parameters
    ----------
    plant : LinearModel
        Open-loop plant with ``metadata["elastic_states"]``.
    closed_loop : LinearModel
        The closed loop (states named as in the plant, then the controller's).

    Returns
    -------
    dict
        ``"<state>_<frequency>"`` (the dominant elastic state and the open-loop natural
        frequency, rad/s, 3 significant digits) -> damping ratio ``-Re(lambda)/|lambda|`` (-).
    """
    import scipy.linalg as sla

    elastic = [s for s in plant.metadata.get("elastic_states", []) if s in plant.states]
    if not elastic:
        return {}

    def participation(A):
        lam, W, V = sla.eig(A, left=True, right=True)
        part = np.abs(W.conj() * V)
        part = part / np.maximum(part.sum(axis=0, keepdims=True), 1e-300)
        return lam, part

    lam_ol, part_ol = participation(plant.A)
    lam_cl, part_cl = participation(closed_loop.A)
    rows_ol = [plant.states.index(s) for s in elastic]
    cl_index = {s: i for i, s in enumerate(closed_loop.states)}
    rows_cl = [cl_index[s] for s in elastic if s in cl_index]
    out: dict[str, float] = {}
    used: set[int] = set()
    order = np.argsort(np.abs(lam_ol))
    for k in order:
        lk = lam_ol[k]
        if lk.imag <= 0 or part_ol[rows_ol, k].sum() <= 0.5:
            continue
        mode_states = [elastic[i] for i, r in enumerate(rows_ol) if part_ol[r, k] > 0.1]
        rows = [cl_index[s] for s in mode_states if s in cl_index] or rows_cl
        best, best_key = None, None
        for j, lj in enumerate(lam_cl):
            if lj.imag <= 0 or j in used:
                continue
            key = (-round(float(part_cl[rows, j].sum()), 6), abs(lj - lk))
            if best_key is None or key < best_key:
                best, best_key = j, key
        if best is None:
            continue
        used.add(best)
        dominant = elastic[int(np.argmax([part_ol[r, k] for r in rows_ol]))]
        lj = lam_cl[best]
        out[f"{dominant}_{abs(lk):.3g}"] = float(-lj.real / abs(lj))
    return out


def design_row(design, x, evaluation=None) -> dict[str, Any]:
    """One table row of a design at free gains ``x``.

    Columns (the convention of ``workbench.report.dmo_figures.DMO_COLUMNS``): ``raw:<spec key>``
    (dict-valued raws flattened to ``raw:<spec key>/<field>``, non-scalar fields left out),
    ``normalized:<spec key>``, ``gain:<name>`` (every gain: free, fixed, tied),
    ``actuator_rms:<axis>`` (RMS actuator position response to the design's turbulence over
    :data:`ACTUATOR_RMS_RANGE`, actuator units) and ``damping:<mode>``
    (:func:`structural_mode_damping`).

    Parameters
    ----------
    design : Design
    x : array_like
        Free gains.
    evaluation : Evaluation, optional
        ``design.evaluate(x)`` if already at hand.

    Returns
    -------
    dict
    """
    from workbench.errors import WorkbenchError
    from workbench.specs.rms import rms
    from workbench.specs.base import analysis_path

    x = np.asarray(x, float)
    evaluation = evaluation if evaluation is not None else design.evaluate(x)
    row: dict[str, Any] = {}
    for key, res in zip(design.spec_ids, evaluation.results):
        raw = res.raw
        if isinstance(raw, dict):
            for field, value in raw.items():
                if isinstance(value, (int, float, np.number)) and not isinstance(value, bool):
                    row[f"raw:{key}/{field}"] = float(value)
        elif isinstance(raw, (int, float, np.number)) and not isinstance(raw, bool):
            row[f"raw:{key}"] = float(raw)
    for key, res in zip(design.spec_ids, evaluation.results):
        row[f"normalized:{key}"] = float(res.normalized)
    for name, value in design.all_gains(x).items():
        row[f"gain:{name}"] = float(value)
    analysis = design.analysis(x)
    for axis in design.axes():
        try:
            path = analysis_path(analysis, "turbulence_actuator", axis)
        except WorkbenchError:
            continue
        row[f"actuator_rms:{axis}"] = float(rms(path, ACTUATOR_RMS_RANGE)["rms"])
    closed = analysis.closed_loop() if hasattr(analysis, "closed_loop") else design.architecture.closed_loop(x)
    for mode, zeta in structural_mode_damping(design.plant, closed).items():
        row[f"damping:{mode}"] = zeta
    return row


def write_table(path: Path, rows: list[dict[str, Any]], first: Sequence[str]) -> Path:
    """Write rows as CSV atomically, columns ``first`` then the rest in first-seen order."""
    import pandas as pd

    columns = list(first)
    for row in rows:
        columns += [c for c in row if c not in columns]
    frame = pd.DataFrame(rows, columns=columns)
    return atomic_write(path, frame.to_csv(index=False))


# ---------------------------------------------------------------------------- parameters
def parse_param(text: str) -> tuple[str, list[Any]]:
    """``"PATH=v1,v2,..."`` -> ``(PATH, [v1, v2, ...])`` (values read as YAML scalars).

    Raises
    ------
    ConfigError
        No ``=``, an empty path, no values, or a value that is not a scalar.
    """
    if "=" not in text:
        raise ConfigError(f"expected PATH=v1,v2,... , got {text!r}", "--param")
    path, _, values = text.partition("=")
    path = path.strip()
    if not path or any(not part for part in path.split(".")):
        raise ConfigError(f"empty field name in path {path!r}", f"--param {text}")
    items = [v.strip() for v in values.split(",")]
    if not items or any(v == "" for v in items):
        raise ConfigError(f"give one or more comma-separated values after '=', got {values!r}",
                          f"--param {text}")
    parsed = []
    for item in items:
        try:
            value = yaml.safe_load(item)
        except yaml.YAMLError:
            value = item
        if isinstance(value, (dict, list)) or value is None:
            raise ConfigError(f"value {item!r} is not a scalar", f"--param {text}")
        parsed.append(value)
    return path, parsed


def sweep_points(params: Sequence[tuple[str, Sequence[Any]]]) -> list[list[tuple[str, Any]]]:
    """Cartesian product of the parameter values, first parameter slowest."""
    paths = [p for p, _ in params]
    if len(set(paths)) != len(paths):
        raise ConfigError("a parameter path is given twice", "--param")
    return [list(zip(paths, combo)) for combo in itertools.product(*[list(v) for _, v in params])]



def _assign(doc, located, path: str, value, source: str) -> None:
    """Set the field at dotted ``path`` of the plain ``doc`` (``located``: the same document as
    read with locations, for error messages)."""
    parts = path.split(".")
    node, loc_node, trail, i = doc, located, [], 0
    while i < len(parts):
        last_here = i == len(parts) - 1
        if isinstance(node, list):
            try:
                idx = int(parts[i])
                node[idx]
            except (ValueError, IndexError):
                raise ConfigError(f"--param {path}: {'.'.join(trail) or 'document'} is a list; "
                                  f"{parts[i]!r} is not one of its indices 0..{len(node) - 1}",
                                  where(loc_node, None, source)) from None
            if last_here:
                node[idx] = value
                return
            node, loc_node = node[idx], (loc_node[idx] if isinstance(loc_node, list) else None)
            trail.append(parts[i])
            i += 1
            continue
        if not isinstance(node, dict):
            raise ConfigError(f"--param {path}: field {'.'.join(trail)} is a value, not a mapping",
                              where(loc_node, None, source))
        if trail == ["specs", "override"]:
            # spec keys hold dots (DstBwG1.heave): the key is everything but the parameter
            if last_here:
                raise ConfigError(f"--param {path}: give specs.override.<spec key>.<parameter>",
                                  where(loc_node, None, source))
            key = ".".join(parts[i:-1])
            entry = node.setdefault(key, {})
            if not isinstance(entry, dict):
                raise ConfigError(f"--param {path}: specs.override.{key} is not a mapping",
                                  where(loc_node, key, source))
            entry[parts[-1]] = value
            return
        match = next(((".".join(parts[i:j]), j) for j in range(len(parts), i, -1)
                      if ".".join(parts[i:j]) in node), None)
        if match is not None:
            key, j = match
            if j == len(parts):
                if isinstance(node[key], (dict, list)):
                    raise ConfigError(f"--param {path}: field {'.'.join(trail + [key])} is a section, "
                                      "not a value", where(loc_node, key, source))
                node[key] = value
                return
            node, loc_node = node[key], (loc_node.get(key) if isinstance(loc_node, dict) else None)
            trail.append(key)
            i = j
            continue
        if last_here:
            node[parts[i]] = value          # a new parameter of an existing block
            return
        if trail == ["specs"] and parts[i] == "override":
            node["override"], loc_node = {}, None
            node, trail, i = node["override"], trail + ["override"], i + 1
            continue
        raise ConfigError(f"--param {path}: the design has no field {'.'.join(trail + [parts[i]])} "
                          f"(has: {', '.join(map(str, node)) or 'nothing'})", where(loc_node, None, source))


def _perturb_plant(plant, path: str, value, source: str):
    """The plant with one matrix entry set (``plant.A.row.col``) or scaled (``plant.scale.A...``)."""
    parts = path.split(".")
    scale = parts[1] == "scale"
    parts = parts[2:] if scale else parts[1:]
    if len(parts) != 3 or parts[0] not in _MATRICES:
        raise ConfigError(f"--param {path}: a plant perturbation is plant[.scale].A|B|C|D.<row>.<column>", source)
    name, row, col = parts
    rows = plant.states if name in ("A", "B") else plant.outputs
    cols = plant.states if name in ("A", "C") else plant.inputs
    for label, names, kind in ((row, rows, "row"), (col, cols, "column")):
        if label not in names:
            raise ConfigError(f"--param {path}: {label!r} is not a {kind} of {name} "
                              f"(has: {', '.join(names)})", source)
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ConfigError(f"--param {path}: value {value!r} is not a number", source)
    mats = {m: np.array(getattr(plant, m), dtype=float) for m in _MATRICES}
    i, j = rows.index(row), cols.index(col)
    if name in ("A", "B"):
        # outputs that are exactly this state's derivative follow the perturbation
        derived = [r for r in range(len(plant.outputs))
                   if np.array_equal(mats["C"][r], mats["A"][i]) and np.array_equal(mats["D"][r], mats["B"][i])]
    else:
        derived = []
    target = mats[name]
    target[i, j] = target[i, j] * float(value) if scale else float(value)
    for r in derived:
        mats["C"][r], mats["D"][r] = mats["A"][i], mats["B"][i]
    return plant.replace(A=mats["A"], B=mats["B"], C=mats["C"], D=mats["D"])


def point_design(design_path: str | Path, assignments: Sequence[tuple[str, Any]], folder: str | Path) -> Path:
    """Write the design file of one sweep point into ``folder`` and return its path.

    Relative references of the original (``plant.model`` file, ``plant.aircraft`` model,
    ``specs.set``) are made absolute so the point's file works from its own folder; plant
    perturbations write ``plant.npz`` (a stored plant only).

    Raises
    ------
    ConfigError
        A path the design does not have (located in the design file).
    """
    design_path = Path(design_path).resolve()
    source = str(design_path)
    located = load_yaml(design_path)
    doc = plain(located)
    folder = Path(folder)
    # the design stage's one path rule, so the point's file names the same files from its folder
    plant = doc.get("plant", {}) if isinstance(doc.get("plant"), dict) else {}
    plant_model = str(plant.get("model", ""))
    if plant_model.endswith(MODEL_FILE_SUFFIXES) and resolve_input_path(plant_model, design_path).is_file():
        doc["plant"]["model"] = str(resolve_input_path(plant_model, design_path).resolve())
    aircraft = plant.get("aircraft")
    if isinstance(aircraft, str) and resolve_input_path(aircraft, design_path).is_file():
        doc["plant"]["aircraft"] = str(resolve_input_path(aircraft, design_path).resolve())
    specs = doc.get("specs")
    if isinstance(specs, dict) and isinstance(specs.get("set"), str):
        try:
            specs["set"] = str(resolve_set_path(specs["set"], design_path))
        except Exception:       # an unresolvable set is reported by the Design, located
            pass
    perturbations = [(p, v) for p, v in assignments if p.split(".")[0] == "plant"
                     and len(p.split(".")) > 1 and p.split(".")[1] in (*_MATRICES, "scale")]
    for path, value in assignments:
        if (path, value) not in perturbations:
            _assign(doc, located, path, value, source)
    if perturbations:
        plant = load_model(doc["plant"]["model"])
        for path, value in perturbations:
            plant = _perturb_plant(plant, path, value, where(located.get("plant"), "model", source))
        folder.mkdir(parents=True, exist_ok=True)
        doc["plant"]["model"] = str(plant.save(folder / "plant.npz").resolve())
    out = folder / "design.yaml"
    header = (f"# sweep point of {design_path}\n# " + ", ".join(f"{p}={v!r}" for p, v in assignments) + "\n")
    atomic_write(out, header + dump_yaml(doc))
    return out


# ---------------------------------------------------------------------------- worker
def run_sweep_point(task: dict[str, Any]) -> dict[str, Any]:
    """Optimise one sweep point (the task function the executors run).

    Parameters
    ----------
    task : dict
        ``design_file`` (the point's YAML), ``index``, ``assignments`` [[path, value], ...].

    Returns
    -------
    dict
        ``index``, ``result`` (the ``result.json`` document) and ``row`` (:func:`design_row`).
    """
    from workbench.optimize.run import initial_point, optimize_design, result_document

    t0 = time.perf_counter()
    design = cached_design(task["design_file"])
    x_init, source = initial_point(design)
    t1 = time.perf_counter()
    result = optimize_design(design, x_init)
    t2 = time.perf_counter()
    doc = result_document(design, result.x, result, x_init, source,
                          {"setup_s": t1 - t0, "optimize_s": t2 - t1})
    doc["sweep"] = {"point": task["index"], "assignments": [list(a) for a in task["assignments"]]}
    row = {"success": bool(result.success), **design_row(design, result.x)}
    return {"index": task["index"], "result": doc, "row": row}


# ---------------------------------------------------------------------------- driver
def run_sweep(design_path, params: Sequence[str | tuple[str, Sequence[Any]]], out_dir=None,
              executor=None, quiet: bool = True) -> tuple[Path, Any]:
    """``design sweep``: every point of the parameter grid, through ``executor``.

    Parameters
    ----------
    design_path : path-like
        The design YAML.
    params : sequence
        ``"PATH=v1,v2"`` strings or ``(PATH, [values])`` pairs.
    out_dir : path-like, optional
        Output folder (default ``reports/<design name>_sweep/``).
    executor : Executor, optional
        Default: serial in this process.
    quiet : bool
        No progress display.

    Returns
    -------
    (Path, pandas.DataFrame)
        The output folder and the sweep table (rows in point order).

    Raises
    ------
    ConfigError
        Bad ``--param`` (located in the design file when the path does not exist); nothing is
        written then.
    """
    import pandas as pd

    from workbench.optimize.executors import SerialExecutor
    from workbench.optimize.run import default_output_dir

    design_path = Path(design_path)
    base = cached_design(design_path)      # validates the file itself before anything is written
    parsed = [parse_param(p) if isinstance(p, str) else (str(p[0]), list(p[1])) for p in params]
    if not parsed:
        raise ConfigError("give at least one --param PATH=v1,v2,...", "--param")
    points = sweep_points(parsed)
    out = Path(out_dir) if out_dir is not None else default_output_dir(base).parent / f"{base.name}_sweep"
    check_writable(out, folder=True)
    check_writable(out / "sweep.csv")
    # every point's file is checked in a scratch folder first, so a bad path writes nothing
    import tempfile

    with tempfile.TemporaryDirectory() as scratch:
        for k, assignments in enumerate(points):
            point_design(design_path, assignments, Path(scratch) / f"{k:03d}")
    tasks = []
    for k, assignments in enumerate(points):
        folder = out / f"point_{k:03d}"
        tasks.append({"design_file": str(point_design(design_path, assignments, folder).resolve()),
                      "index": k, "assignments": [list(a) for a in assignments]})
    executor = executor if executor is not None else SerialExecutor()
    first = ["point", *[f"param:{p}" for p, _ in parsed], "success"]
    rows: dict[int, dict[str, Any]] = {}
    progress = _progress(quiet, len(tasks), executor.describe())
    try:
        for index, answer in executor.imap(run_sweep_point, tasks):
            from workbench.optimize.result import write_result

            write_result(out / f"point_{index:03d}" / "result.json", answer["result"])
            rows[index] = {"point": index, **{f"param:{p}": v for p, v in points[index]}, **answer["row"]}
            write_table(out / "sweep.csv", [rows[i] for i in sorted(rows)], first)
            if progress is not None:
                progress.advance(0)
    finally:
        if progress is not None:
            progress.stop()
    return out, pd.read_csv(out / "sweep.csv")


def _progress(quiet: bool, total: int, label: str):
    import sys

    if quiet or not sys.stderr.isatty():
        return None
    from rich.console import Console
    from rich.progress import Progress

    progress = Progress(console=Console(stderr=True))
    progress.add_task(f"sweep ({label})", total=total)
    progress.start()
    return progress
