"""The isolated-rotor command: ``design rotor ROTOR.yaml [--thrust LB | --collective DEG] [--mu MU]``."""
from __future__ import annotations

import math
import warnings
from pathlib import Path

import numpy as np

from workbench.aircraft.inflow import INFLOW_STATES
from workbench.aircraft.rotor import load_rotor
from workbench.errors import ConfigError, WorkbenchWarning

#: Newtons per pound-force (a thrust given in lb for a rotor file in SI units).
LB_TO_N = 4.4482216152605
#: Largest advance ratio an isolated-rotor trim accepts (``design rotor --mu``).
MAX_ADVANCE_RATIO = 1.0
#: Advance ratio above which the trim warns (reverse flow covers r/R < mu of the retreating blade;
#: the model keeps sgn(U_T) in its blade forces, Eqns 2.107-2.109, but its quasi-steady airfoil
#: data and Pitt-Peters inflow lose accuracy there).
ADVANCE_RATIO_WARNING = 0.5


def rotor_command(path: str | Path, thrust_lb: float | None = None,
                  collective_deg: float | None = None, mu: float = 0.0) -> dict:
    """Trim an isolated rotor from its YAML file (``design rotor ROTOR.yaml ...``).

    Parameters
    ----------
    path : path-like
        Rotor YAML file.
    thrust_lb : float, optional
        Thrust target, lb (converted to N for ``units: SI`` files; US files are in lbf).
    collective_deg : float, optional
        Collective pitch, deg (default 8 deg when no thrust is given).
    mu : float
        Advance ratio (hub moving forward along the shaft x axis, shaft normal to the flight
        path).

    Returns
    -------
    dict
        Printable trim summary: collective (deg), aerodynamic thrust (file force unit; the hub
        force also carries the blade weight), C_T, C_T/sigma,
        inflow, flapping harmonics of blade 1 (deg for articulated blades), mean hub forces
        and moments, power, residual, iterations.

    Raises
    ------
    ConfigError, TrimError
        Bad file (located), an advance ratio outside [0, :data:`MAX_ADVANCE_RATIO`], or a trim
        that does not converge (a :class:`WorkbenchWarning` above :data:`ADVANCE_RATIO_WARNING`).
    """
    if not (isinstance(mu, (int, float)) and math.isfinite(mu) and 0.0 <= mu <= MAX_ADVANCE_RATIO):
        raise ConfigError(f"advance ratio (--mu) must be a number in [0, {MAX_ADVANCE_RATIO:g}], got {mu!r}: "
                          f"beyond mu = 1 the whole retreating blade is in reverse flow (a slowed-rotor "
                          f"regime) for which this model's quasi-steady airfoil aerodynamics and "
                          f"Pitt-Peters inflow are not meant", "command line")
    for label, value, bound in (("--collective", collective_deg, 90.0), ("--thrust", thrust_lb, math.inf)):
        if value is not None and not (math.isfinite(value) and abs(value) < bound):
            raise ConfigError(f"{label} must be a finite number{' of magnitude below 90 deg' if bound < 1e9 else ''}, "
                              f"got {value!r}", "command line")
    rotor, analysis = load_rotor(path)
    data = rotor.data
    if thrust_lb is not None and collective_deg is not None:
        raise ConfigError("give either --thrust or --collective, not both", str(path))
    if mu > ADVANCE_RATIO_WARNING:
        warnings.warn(WorkbenchWarning(f"{path}: advance ratio {mu:g} > {ADVANCE_RATIO_WARNING:g}: the reverse-flow "
                                       f"region (r/R < mu on the retreating blade) is large; the quasi-steady airfoil "
                                       f"aerodynamics and Pitt-Peters inflow are less accurate there: treat "
                                       f"the trim as indicative"))
    hub = rotor.hub_motion(mu=mu, gravity=analysis["gravity"])
    norm = data.density * math.pi * data.radius**2 * (data.rotation_speed * data.radius) ** 2
    kwargs = dict(hub=hub, n_harmonics=analysis["n_harmonics"], n_azimuth=analysis["n_azimuth"])
    if data.inflow == "prescribed":
        kwargs["inflow"] = np.zeros(3)
    if thrust_lb is not None:
        thrust = thrust_lb * (LB_TO_N if data.units.upper() == "SI" else 1.0)
        if norm <= 0.0:
            raise ConfigError("a thrust target needs a positive air density", str(path))
        # Start Newton from the blade motion of a moderate collective.
        first = rotor.trim(collective=math.radians(10.0), **kwargs)
        result = rotor.trim(thrust_coefficient=thrust / norm, initial=first, **kwargs)
    else:
        result = rotor.trim(collective=math.radians(8.0 if collective_deg is None
                                                    else collective_deg), **kwargs)
    angle = (lambda v: float(np.degrees(v))) if data.root == "articulated" else float
    harmonics = {}
    for c in rotor.blade.coordinates:
        coefficients = result.harmonics(f"{c}_1")
        labels = ["0"] + [f"{k}{t}" for k in range(1, coefficients.size // 2 + 1) for t in "cs"]
        harmonics.update({f"{c}_{label}": angle(v) for label, v in zip(labels, coefficients)})
    out = result.outputs
    return {
        "rotor": data.name, "root": data.root, "n_blades": data.n_blades, "mu": mu,
        "collective_deg": float(np.degrees(result.inputs["theta_0"])),
        "thrust": float(out["C_T"] * norm), "thrust_unit": "N" if data.units.upper() == "SI" else "lbf",
        "C_T": out["C_T"],
        "C_T_over_sigma": float(out["C_T"] / data.solidity),
        "inflow": {s: float(result.unknowns.get(s, result.inputs.get(s))) for s in INFLOW_STATES},
        "blade_harmonics": harmonics,
        "hub_forces": {k: out[k] for k in ("F_x", "F_y", "F_z")},
        "hub_moments": {k: out[k] for k in ("M_x", "M_y", "M_z")},
        "power": float(data.direction * out["M_z"] * data.rotation_speed),
        "residual": result.max_residual, "iterations": result.iterations,
    }
