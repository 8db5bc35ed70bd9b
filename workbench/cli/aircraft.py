"""The aircraft-model commands: ``design trim``, ``design linearize``, ``design modes``.

Speeds are given in knots and angles in degrees on the command line
(:func:`workbench.aircraft.trim.trim_condition` converts them to the model's units).
"""
from __future__ import annotations

from typing import Sequence

import numpy as np
import pandas as pd

from workbench.aircraft.aircraft_data import load_aircraft
from workbench.aircraft.plant_cache import aircraft_plant
from workbench.aircraft.trim import trim, trim_condition
from workbench.config import check_writable
from workbench.lti.linear_model import LinearModel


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
    result = trim(aircraft, trim_condition(aircraft, speed_kt, climb_deg, turn_rate_deg_s,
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
    """Trim and linearize a model file (:func:`~workbench.aircraft.plant_cache.aircraft_plant`);
    save the LinearModel (``.npz``) when ``out_path``.

    The output file is checked for writability before the trim starts (an ``OutputError``).
    """
    if out_path is not None:
        check_writable(out_path, location=f"--out {out_path}")
    model = aircraft_plant(model_path, speed_kt, climb_deg, turn_rate_deg_s, reduce, mbc,
                           symmetric, nacelle_deg)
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
    model = aircraft_plant(model_path, speed_kt=speed_kt)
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
