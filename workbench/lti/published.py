"""The dissertation's published linear LCTR2 models, loaded by name or from a file.

:func:`load_model` takes a published name or any model file (``.yaml``, ``.yml``, ``.mat``,
``.npz``: :mod:`workbench.lti.model_files`). Model files of the published models
(``models/published/*.yaml``) hold stability and control derivatives as the dissertation
prints them, in a file with a ``structure:`` key. The structures understood:

``lateral_directional`` (Eqn 5.32), states ``[v, p, r, phi]`` plus ``[eta_dot, eta]`` when the
antisymmetric wing beam mode is present::

    v_dot    = Yv v + Yp p + Yr r + g cos(theta0) phi + Y_etad eta_dot + Y_eta eta + Y_u u
    p_dot    = Lv v + Lp p + Lr r                     + L_etad eta_dot + L_eta eta + L_u u
    r_dot    = Nv v + Np p + Nr r                     + N_etad eta_dot + N_eta eta + N_u u
    phi_dot  = p + sin(theta0) r                      (as printed in Eqn 5.32)
    eta_ddot = eta_v v + eta_p p + eta_r r - 2 zeta omega eta_dot - omega^2 eta + eta_u u

``state_space``: explicit matrices for a model of the user's own, the generic state-space YAML
of :mod:`workbench.lti.model_files` (which needs no ``structure:`` key at all).

``heave`` (Eqns C.2-C.3), states ``[w, eta_dot, eta]`` (w positive down)::

    w_dot    = Zw w + Z_etad eta_dot + Z_eta eta + Z_dcol dcol
    eta_ddot = eta_w w - 2 zeta omega eta_dot - omega^2 eta + eta_dcol dcol

Outputs: every state under its own name; ``p_meas`` (lateral/directional: the roll rate a gyro
measures, ``p + Phi_p eta_dot`` for a mean-axis model, Eqn 5.44, else ``p``); ``hdot = -w`` (heave);
the derivatives ``p_dot``, ``r_dot``, ``w_dot`` where they exist; and the file's ``outputs:``
section, each output a linear combination of named states, inputs and state derivatives
(``p_dot``; ``eta_ddot`` is the derivative of ``eta_dot``). g = 32.17 ft/s^2.
"""
from __future__ import annotations

import math
import os
from pathlib import Path

import numpy as np

from workbench.config import as_number, check_keys, load_yaml, plain, require, where
from workbench.errors import ConfigError, ModelError
from workbench.lti.linear_model import LinearModel
from workbench.lti.model_files import MODEL_SUFFIXES, read_model, state_space_from_document

#: Gravitational acceleration of the LCTR2 model files, ft/s^2.
G_FT_S2 = 32.17

_UNITS = {"v": "ft/s", "w": "ft/s", "p": "rad/s", "r": "rad/s", "phi": "rad", "eta_dot": "1/s",
          "eta": "-", "p_meas": "rad/s", "hdot": "ft/s", "p_dot": "rad/s^2", "r_dot": "rad/s^2",
          "w_dot": "ft/s^2", "a_z_wingtip": "ft/s^2", "strain_root_beam": "-",
          "dlat": "in", "dped": "in", "dcol": "in", "dlon": "in"}

_KEYS = ["name", "description", "source", "structure", "model_structure", "units", "theta0",
         "Y", "L", "N", "Z", "eta", "zeta", "omega", "Phi_p", "controls", "outputs",
         "flex_factors", "static_elastic_check"]


def models_dir() -> Path:
    """Folder of the published model files (``$WORKBENCH_MODELS/published`` if set)."""
    root = os.environ.get("WORKBENCH_MODELS")
    if root:
        return Path(root) / "published"
    return Path(__file__).resolve().parents[2] / "models" / "published"


def list_models() -> list[str]:
    """Names of the published models shipped in ``models/published``."""
    return sorted(p.stem for p in models_dir().glob("*.yaml"))


def load_model(name_or_path: str | os.PathLike) -> LinearModel:
    """Load a linear model by published name or from a model file of any supported format.

    Parameters
    ----------
    name_or_path : str or path-like
        ``"hover_latdir_multibody"``, ``"models/published/heave_multibody.yaml"``, or a
        ``.yaml`` / ``.yml`` (derivative or generic state-space), ``.mat`` or ``.npz`` file
        (:func:`workbench.lti.model_files.read_model`). Matrices are in the file's units (the
        published models: ft, s, rad, inches of stick).

    Returns
    -------
    LinearModel

    Raises
    ------
    ModelError
        Unknown name (the message lists the known ones), unknown file type, or an
        inconsistent ``.mat`` / ``.npz`` file.
    ConfigError
        Malformed model YAML (file, line and field named).
    """
    text = str(name_or_path)
    path = Path(text)
    # any file with a suffix is a file (read_model names the suffixes it knows); a bare word is
    # a published name, unless a file of that name exists
    if path.suffix.lower() in MODEL_SUFFIXES or path.suffix and path.exists():
        return read_model(path)
    if path.is_file():
        return model_from_yaml(path)
    if path.is_dir():
        raise ModelError(f"is a folder, not a model (give a published name or a "
                         f"{', '.join(MODEL_SUFFIXES)} file)", text)
    candidate = models_dir() / f"{text}.yaml"
    if not candidate.exists():
        raise ModelError(f"unknown model {text!r} (known: {', '.join(list_models())}; or give a "
                         f"path to a {', '.join(MODEL_SUFFIXES)} file)", str(models_dir()))
    return model_from_yaml(candidate)


def model_from_yaml(path: str | os.PathLike) -> LinearModel:
    """Build a :class:`LinearModel` from a model file with a ``structure:`` key (see the module
    docstring).

    Parameters
    ----------
    path : path-like
        The YAML file.

    Raises
    ------
    ConfigError
        Malformed file (file, line and field named).
    """
    return model_from_document(load_yaml(path), path)


def model_from_document(doc, path: str | os.PathLike) -> LinearModel:
    """Build a :class:`LinearModel` from a parsed model file with a ``structure:`` key.

    Parameters
    ----------
    doc : mapping
        The document as :func:`workbench.config.load_yaml` returns it.
    path : path-like
        The file it came from (default name, ``metadata["file"]``).

    Raises
    ------
    ConfigError
        Malformed document (file, line and field named).
    """
    if not isinstance(doc, dict):
        raise ConfigError("a model file must be a mapping", str(path))
    structure = require(doc, "structure", str)
    if structure == "state_space":      # the generic format checks its own keys (E, ...)
        model = state_space_from_document(doc, path, extra_keys=("structure", "model_structure"))
    elif structure == "lateral_directional":
        check_keys(doc, _KEYS)
        model = _lateral_directional(doc)
    elif structure == "heave":
        check_keys(doc, _KEYS)
        model = _heave(doc)
    else:
        raise ConfigError(f"unknown structure {structure!r} (lateral_directional, heave or state_space)",
                          where(doc, "structure"))
    meta = {k: plain(doc[k]) for k in ("description", "source", "model_structure", "theta0",
                                          "flex_factors", "static_elastic_check", "Phi_p") if k in doc}
    meta["file"] = str(path)
    meta["elastic_states"] = [s for s in model.states if s in ("eta_dot", "eta")]
    return model.replace(name=str(doc.get("name", Path(path).stem)), metadata=meta)



def _coefficients(doc, key: str, allowed: list[str]) -> dict[str, float]:
    block = require(doc, key, dict)
    check_keys(block, allowed)
    return {k: as_number(block, k) for k in block}


def _lateral_directional(doc) -> LinearModel:
    flexible = "eta" in doc
    states = ["v", "p", "r", "phi"] + (["eta_dot", "eta"] if flexible else [])
    ix = {s: i for i, s in enumerate(states)}
    theta0 = as_number(doc, "theta0") if "theta0" in doc else 0.0
    motion = ["v", "p", "r"] + (["eta_dot", "eta"] if flexible else [])
    n = len(states)
    A = np.zeros((n, n))
    for row, force in (("v", "Y"), ("p", "L"), ("r", "N")):
        for var, val in _coefficients(doc, force, motion).items():
            A[ix[row], ix[var]] = val
    A[ix["v"], ix["phi"]] += G_FT_S2 * math.cos(theta0)
    A[ix["phi"], ix["p"]] = 1.0
    A[ix["phi"], ix["r"]] = math.sin(theta0)
    if flexible:
        for var, val in _coefficients(doc, "eta", ["v", "p", "r"]).items():
            A[ix["eta_dot"], ix[var]] = val
        zeta, omega = as_number(doc, "zeta"), as_number(doc, "omega")
        A[ix["eta_dot"], ix["eta_dot"]] = -2.0 * zeta * omega
        A[ix["eta_dot"], ix["eta"]] = -omega ** 2
        A[ix["eta"], ix["eta_dot"]] = 1.0
    row_of = {"Y": "v", "L": "p", "N": "r", "eta": "eta_dot"}
    inputs, B = _controls(doc, row_of, ix, n, flexible)
    phi_p = as_number(doc, "Phi_p") if "Phi_p" in doc else 0.0
    p_meas = np.zeros(n)
    p_meas[ix["p"]] = 1.0
    if flexible:
        p_meas[ix["eta_dot"]] = phi_p
    model = LinearModel(A, B, np.eye(n), states=states, inputs=inputs, outputs=states, units=_UNITS)
    model = model.add_outputs(["p_meas"], p_meas[None, :])
    model = model.state_derivative_outputs(["p", "r"])
    return _extra_outputs(doc, model)


def _heave(doc) -> LinearModel:
    states = ["w", "eta_dot", "eta"]
    ix = {s: i for i, s in enumerate(states)}
    A = np.zeros((3, 3))
    for var, val in _coefficients(doc, "Z", ["w", "eta_dot", "eta"]).items():
        A[0, ix[var]] = val
    for var, val in _coefficients(doc, "eta", ["w"]).items():
        A[1, ix[var]] = val
    zeta, omega = as_number(doc, "zeta"), as_number(doc, "omega")
    A[1, 1], A[1, 2], A[2, 1] = -2.0 * zeta * omega, -omega ** 2, 1.0
    inputs, B = _controls(doc, {"Z": "w", "eta": "eta_dot"}, ix, 3, True)
    model = LinearModel(A, B, np.eye(3), states=states, inputs=inputs, outputs=states, units=_UNITS)
    model = model.add_outputs(["hdot"], [[-1.0, 0.0, 0.0]])
    model = model.state_derivative_outputs(["w"])
    return _extra_outputs(doc, model)


def _controls(doc, row_of, ix, n, flexible):
    controls = require(doc, "controls", dict)
    inputs = list(controls)
    B = np.zeros((n, len(inputs)))
    for j, name in enumerate(inputs):
        allowed = [k for k in row_of if k != "eta" or flexible]
        for force, val in _coefficients(controls, name, allowed).items():
            B[ix[row_of[force]], j] = val
    return inputs, B


def _extra_outputs(doc, model: LinearModel) -> LinearModel:
    outputs = doc.get("outputs")
    if outputs is None:
        return model
    if not isinstance(outputs, dict):
        raise ConfigError("outputs must be a mapping of output name to coefficients", where(doc, "outputs"))
    names, C_rows, D_rows = [], [], []
    for out_name, terms in outputs.items():
        if not isinstance(terms, dict):
            raise ConfigError("expected a mapping of signal to coefficient", where(outputs, out_name))
        c, d = np.zeros(model.n_states), np.zeros(model.n_inputs)
        for var, _ in terms.items():
            val = as_number(terms, var)
            derivative = var[:-5] + "_dot" if var.endswith("_ddot") else var[:-4] if var.endswith("_dot") else None
            if var in model.states:
                c[model.states.index(var)] += val
            elif var in model.inputs:
                d[model.inputs.index(var)] += val
            elif derivative in model.states:
                k = model.states.index(derivative)
                c += val * model.A[k]
                d += val * model.B[k]
            else:
                raise ConfigError(f"unknown signal {var!r} (states: {', '.join(model.states)}; inputs: "
                                  f"{', '.join(model.inputs)}; or a state name + '_dot')", where(terms, var))
        names.append(str(out_name))
        C_rows.append(c)
        D_rows.append(d)
    return model.add_outputs(names, np.array(C_rows), np.array(D_rows))
