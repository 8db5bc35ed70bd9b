"""``design simulate``: fly a design at one or more gain sets and write what it did.

:func:`simulate_design` loads the design, flies it at each gain set with the same sticks and the
same turbulence (a replay, as Figs 7.3-7.4 compare designs), and writes, atomically, per run:

* ``simulation.csv``: ``time``, every signal of :class:`SimulationResult`, then per limited
  actuator ``limit:<axis>`` (0 linear, +-1 at the rate limit, +-2 at the position limit); a
  header row of names, a second row of units, then one row per output sample
  (:func:`read_simulation` reads it back);
* ``simulation.json``: the grid, inputs, gains; RMS and peak of every signal; the time each
  actuator spent at its rate and position limits; each stick's pilot cut-off frequency
  (:func:`~workbench.simulation.spectra.pilot_cutoff`) and each strain's RMS over the band its
  RmsAcG1 spec integrates (default 1-100 rad/s); in a turbulence-only record (every stick at zero)
  also that spec's frequency-domain value and the record's expected statistical error
  (:mod:`workbench.simulation.turbulence`).

One gain set writes into ``out_dir``; several (``--compare``) write one folder per set, named
after its result folder or file, and ``comparison.json`` with every run's strain band RMS.
"""
from __future__ import annotations

import csv
import io
import json
import math
from pathlib import Path
from typing import Sequence

import numpy as np

from workbench.config import atomic_write, check_writable
from workbench.design.design import load_design
from workbench.errors import ConfigError
from workbench.simulation.closed_loop_simulation import MAX_STEP, ClosedLoopSimulation, SimulationResult
from workbench.simulation.nonlinear_simulation import NonlinearClosedLoopSimulation, trimmed_aircraft
from workbench.simulation.spectra import CUTOFF_UPPER_FREQUENCY, autospectrum, band_rms, pilot_cutoff
from workbench.simulation.stick_inputs import StickTrace, read_stick_csv, step_input
from workbench.simulation.turbulence import rms_relative_error

__all__ = ["simulate_design", "write_simulation", "read_simulation", "csv_text", "strain_bands", "spectra_summary",
           "run_labels", "LIMIT_COLUMN"]


#: Column prefix of an actuator's limit mode in ``simulation.csv``.
LIMIT_COLUMN = "limit:"


def csv_text(result: SimulationResult) -> str:
    """``simulation.csv``: names, units, then one row per output sample (module docstring)."""
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    names = list(result.signals)
    limits = list(result.limit_modes)
    w.writerow(["time", *names, *[f"{LIMIT_COLUMN}{a}" for a in limits]])
    w.writerow(["s", *[result.units.get(n, "") for n in names], *["mode" for _ in limits]])
    data = np.column_stack([result.time, *result.signals.values(), *result.limit_modes.values()])
    for row in data:
        w.writerow([f"{v:.10g}" for v in row])
    return buf.getvalue()


def strain_bands(design) -> dict[str, tuple[float, float]]:
    """Per strain output the band (rad/s) its RmsAcG1 spec integrates (1-100 without a spec)."""
    bands = {s: (1.0, 100.0) for s in design.architecture.strain_outputs}
    for spec in design.specs:
        if spec.name == "RmsAcG1" and spec.params.get("path") == "turbulence_strain":
            sig = spec.params.get("signal") or spec.axis
            if sig in bands:
                bands[sig] = tuple(float(v) for v in spec.params["w_range"])
    return bands


def _rms_spec_values(design, gains) -> dict[str, dict]:
    """Per strain: the frequency-domain RMS (Eqn 6.8 over its band) and the response on the band."""
    analysis = design.architecture.evaluate(gains)
    out = {}
    for s, (lo, hi) in strain_bands(design).items():
        w = np.geomspace(lo, hi, 4000)
        H = analysis.response("turbulence_strain", s, w).value
        out[s] = {"w": w, "H": H, "rms": math.sqrt(float(np.trapezoid(np.abs(H) ** 2, w)) / math.pi)}
    return out


def spectra_summary(result: SimulationResult, design, turbulent: bool) -> dict:
    """Pilot cut-off of each moving stick; band RMS of each strain with the spec's value."""
    rate = result.metadata["output_rate_hz"]
    sticks = {}
    for name, x in result.signals.items():
        if name.endswith("/stick") and np.ptp(x) > 0 and len(x) >= 16:
            w, G = autospectrum(x, rate)
            sticks[name] = {"pilot_cutoff_rad_s": pilot_cutoff(w, G),
                            "upper_integration_rad_s": CUTOFF_UPPER_FREQUENCY}
    flown = any(np.any(x != 0) for n, x in result.signals.items() if n.endswith("/stick"))
    strains = {}
    spec = _rms_spec_values(design, np.array([result.metadata["gains"][n] for n in design.gain_names]))
    for s, (lo, hi) in strain_bands(design).items():
        key = f"strain:{s}"
        if key not in result.signals or hi >= math.pi * rate:
            continue
        entry = {"band_rad_s": [lo, hi], "band_rms": band_rms(result.signals[key], rate, (lo, hi))}
        if turbulent and flown:
            entry["note"] = "no RmsAcG1 comparison: the record includes stick inputs"
        elif turbulent:
            scale = result.metadata["turbulence_scale"]
            entry["rms_spec_value"] = spec[s]["rms"] * scale
            entry["expected_relative_error"] = rms_relative_error(spec[s]["w"], spec[s]["H"],
                                                                  result.metadata["duration_s"])
        strains[key] = entry
    return {"sticks": sticks, "strains": strains}


def write_simulation(result: SimulationResult, out_dir, extra: dict | None = None) -> list[Path]:
    """Write ``simulation.csv`` and ``simulation.json`` into ``out_dir`` (created), atomically."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    doc = {"format": "workbench-simulation", "format_version": 1, **result.summary(), **(extra or {})}
    return [atomic_write(out_dir / "simulation.csv", csv_text(result)),
            atomic_write(out_dir / "simulation.json", json.dumps(doc, indent=2, default=_plain) + "\n")]


def read_simulation(directory) -> tuple[SimulationResult, dict]:
    """A record written by :func:`write_simulation`, and its ``simulation.json``.

    Raises
    ------
    ConfigError
        No ``simulation.csv``/``simulation.json`` there, or not one this module wrote.
    """
    directory = Path(directory)
    try:
        doc = json.loads((directory / "simulation.json").read_text(encoding="utf-8"))
        rows = list(csv.reader(io.StringIO((directory / "simulation.csv").read_text(encoding="utf-8"))))
    except (OSError, ValueError) as exc:
        raise ConfigError(f"not a simulation folder (design simulate --out DIR writes one): {exc}",
                          str(directory)) from None
    if not isinstance(doc, dict) or doc.get("format") != "workbench-simulation" or len(rows) < 4 \
            or rows[0][:1] != ["time"]:
        raise ConfigError("not a simulation folder (design simulate --out DIR writes one)", str(directory))
    names, units = rows[0], rows[1]
    try:
        data = np.array(rows[2:], dtype=float)
    except ValueError:
        raise ConfigError("simulation.csv holds a cell that is not a number", str(directory)) from None
    signals = {n: data[:, j] for j, n in enumerate(names) if j and not n.startswith(LIMIT_COLUMN)}
    modes = {n[len(LIMIT_COLUMN):]: data[:, j].astype(np.int8) for j, n in enumerate(names)
             if n.startswith(LIMIT_COLUMN)}
    meta = {k: doc[k] for k in ("design", "gains", "duration_s", "output_rate_hz", "controller", "sticks",
                                "turbulence_seed", "turbulence_scale") if k in doc}
    result = SimulationResult(data[:, 0], signals, {n: u for n, u in zip(names, units) if u and n != "time"},
                              doc.get("saturation", {}), modes, meta)
    return result, doc


def _plain(obj):
    if isinstance(obj, np.generic):
        return obj.item()
    if isinstance(obj, np.ndarray):
        return obj.tolist()
    raise TypeError(f"not JSON serialisable: {type(obj).__name__}")


def run_labels(gains_files: Sequence) -> list[str]:
    """Folder names for compared gain sets: the result folder's name (or the file's stem), made
    unique by a suffix."""
    labels = []
    for g in gains_files:
        p = Path(g)
        base = p.name if p.is_dir() else (p.parent.name if p.name == "result.json" and p.parent.name else p.stem)
        label, k = base or "run", 2
        while label in labels:
            label, k = f"{base}_{k}", k + 1
        labels.append(label)
    return labels


def _parse_step(text: str, axes) -> StickTrace:
    axis, _, amp = text.partition("=")
    if axis not in axes:
        raise ConfigError(f"--step axis {axis!r} takes no stick (axes: {', '.join(axes)})", "command line")
    try:
        amplitude = float(amp) if amp else 1.0
    except ValueError:
        raise ConfigError(f"--step amplitude must be a number of inches, got {amp!r}", "command line") from None
    return step_input(axis, amplitude)


def simulate_design(design_path, out_dir, gains: Sequence | None = None, input_csv=None, step: str | None = None,
                    turbulence_seed: int | None = None, duration: float | None = None, output_rate: float = 100.0,
                    controller_rate: float | None = None, max_step: float = MAX_STEP, nonlinear: bool = False):
    """Fly a design at one or more gain sets with identical inputs and write the records.

    Parameters
    ----------
    design_path : path-like
        Design YAML.
    out_dir : path-like
        Output folder.
    gains : sequence of path-like, optional
        ``result.json`` files (or result folders); none: the design's initial gains; several: a
        comparison (one subfolder each).
    input_csv : path-like, optional
        Stick CSV (:mod:`workbench.simulation.stick_inputs`).
    step : str, optional
        ``AXIS[=AMPLITUDE]``: a step of AMPLITUDE in (default 1) on AXIS.
    turbulence_seed : int, optional
        Seed of the CETI turbulence (None: none).
    duration : float, optional
        s (default: the stick file's length, else 10 s).
    output_rate, controller_rate : float
        Hz (controller_rate None: continuous controller).
    max_step : float
        Largest internal step, s.
    nonlinear : bool
        Fly the control law around the nonlinear aircraft the plant was linearized from
        (:mod:`workbench.simulation.nonlinear_simulation`; continuous controller, no turbulence),
        trimmed once for every gain set.

    Returns
    -------
    (list of (str, SimulationResult), list of Path)
        The runs by label, and the files written.

    Raises
    ------
    ConfigError, OutputError
        Bad inputs (located); an output folder that cannot be written (before any run).
    """
    out_dir = check_writable(out_dir, folder=True)
    if input_csv is not None and step is not None:
        raise ConfigError("give either --input or --step, not both", "command line")
    if nonlinear and (turbulence_seed is not None or controller_rate is not None):
        raise ConfigError("--nonlinear flies the continuous controller without turbulence: drop "
                          f"{'--turbulence' if turbulence_seed is not None else '--rate'}", "command line")
    design = load_design(design_path)
    aircraft = trimmed_aircraft(design.file.plant) if nonlinear else None
    arch = design.architecture
    sticks = {a: ax.stick for a, ax in arch.realised_axes.items() if ax.command_model is not None}
    trace = None
    if input_csv is not None:
        trace = read_stick_csv(input_csv, sticks)
    elif step is not None:
        trace = _parse_step(step, sticks)
    if duration is None:
        duration = trace.duration if input_csv is not None else 10.0
    gain_sets = [None] if not gains else list(gains)
    labels = run_labels(gain_sets) if len(gain_sets) > 1 else [""]
    runs, written = [], []
    for label, g in zip(labels, gain_sets):
        free = design.initial_gains if g is None else design.gains_from_file(g)
        if nonlinear:
            result = NonlinearClosedLoopSimulation(arch, free, *aircraft).run(trace, duration, output_rate, max_step)
        else:
            sim = ClosedLoopSimulation(arch, free, controller_rate)
            result = sim.run(trace, duration, output_rate, turbulence_seed, max_step=max_step)
        result.metadata["gains_file"] = None if g is None else str(g)
        spectra = spectra_summary(result, design, turbulence_seed is not None)
        written += write_simulation(result, out_dir / label if label else out_dir, {"spectra": spectra})
        runs.append((label or design.name, result, spectra))
    if len(runs) > 1:
        table = {label: spectra["strains"] for label, _, spectra in runs}
        written.append(atomic_write(out_dir / "comparison.json",
                                    json.dumps({"format": "workbench-simulation-comparison", "runs": table},
                                               indent=2, default=_plain) + "\n"))
    return [(label, result) for label, result, _ in runs], written
