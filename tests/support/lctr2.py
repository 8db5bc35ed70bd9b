"""Shared helpers of the LCTR2 tests: the model variants of Ch. 4.2-4.5 built from
models/lctr2.yaml, cached trims and linear models, mode identification, the lat/dir reduction.

Variants are built from the one model file by editing its mapping before assembly:

* ``wing_modes=None``: rigid wings (the wing beams with their modes frozen: mass, section
  aerodynamics and rotor-wake download kept), the "Rigid Wing" model of Table 4.1;
* ``wing_modes=k``: flexible wings keeping ``k`` beam modes each;
* ``nacelles=False``: nacelles fixed to the wing tip (a rigid mass, Sec. 4.2), ``True``: pinned
  and torque driven (Sec. 4.3.1);
* ``n_elements``: finite elements of the wings and blades (Sec. 4.4).

State counts of the dissertation (Sec. 4.2.1, 4.2.3, 4.3.1): 9 rigid-body + 2 x 3 inflow +
2 rotors x 4 blades x 2 modes (flap, lag) x 2 (displacement, rate) = 47 with rigid wings;
+ 2 wings x 2 modes x 2 = 55; + 2 x 3 x 2 = 59 with three modes; + 2 nacelles x 2 = 63.

Trim unknowns (Sec. 4.2.1: 48, Sec. 4.3.1: +2 nacelle torques): 8 rigid-body (four sticks,
alpha, beta, phi, theta) + 2 rotors x 3 inflow + 2 rotors x 2 blade modes x 7 harmonics of blade
1 (constant and three cosine/sine pairs; the other blades follow blade 1 shifted by
2 pi (b - 1)/4, Sec. 3.4.2, exact in a harmonic-balance trim and checked on the residual by
workbench.aircraft.trim) + 2 wings x 3 modal constants = 48, and the two nacelle torques with
pinned nacelles. Our trim problem has exactly these unknowns in forward flight. In hover it drops
alpha and beta with the two equations they pair with (they do not exist at zero speed), so
46 (+2). The trim that carries every blade's harmonics (``trim(..., blades="all")``, 130 (+2)
unknowns in hover) gives the same operating point; test_lctr2_model compares the two.
"""
from __future__ import annotations

import copy
from functools import lru_cache
from pathlib import Path

import numpy as np

from workbench.aircraft.aircraft_data import aircraft_from_mapping
from workbench.aircraft.linearize import linearize
from workbench.aircraft.trim import TrimCondition, TrimProblem, trim
from workbench.config import load_yaml

MODEL = Path(__file__).parents[2] / "models" / "lctr2.yaml"
RADIUS = 32.5          # ft, Sec. 4.2.2
TIP_ARM = 38.7         # ft, Table B.2 (azp)
KNOT = 1.6878098571011957


def _rigid_wing(entry: dict) -> None:
    """Freeze a wing's modes (``n_modes: 0``): no states; the undeformed beam's mass, section
    aerodynamics and rotor-wake download summed to the root (workbench.aircraft.wing), so the
    rigid and flexible variants differ by the elastic motion only. Strain gauges need modes."""
    entry["n_modes"] = 0
    entry.pop("strain_gauges", None)


def _fixed_nacelle(entry: dict) -> None:
    """Replace a pinned nacelle by a rigid mass fixed to the wing tip (Sec. 4.2)."""
    keep = {k: entry[k] for k in ("name", "parent", "rotations", "mass", "cg", "inertia",
                                  "station")}
    entry.clear()
    entry.update(keep)
    entry["kind"] = "rigid"


def lctr2_document(wing_modes: int | None = 3, nacelles: bool = True,
                   n_elements: int | None = None, blade_elements: int | None = None) -> dict:
    """The LCTR2 model mapping edited into one of the variants (module docstring)."""
    doc = copy.deepcopy(load_yaml(MODEL))
    bodies = {b["name"]: b for b in doc["bodies"]}
    for side in ("right", "left"):
        wing, nacelle = bodies[f"wing_{side}"], bodies[f"nacelle_{side}"]
        if wing_modes is None:
            _rigid_wing(wing)
        else:
            wing["n_modes"] = int(wing_modes)
            if n_elements is not None:
                wing["beam"] = dict(wing["beam"], n_elements=int(n_elements))
        if not nacelles:
            _fixed_nacelle(nacelle)
    if blade_elements is not None:
        for side in ("right", "left"):
            model = bodies[f"rotor_{side}"]["model"]
            rotor = copy.deepcopy(model["rotor"])
            rotor["structure"]["beam"]["n_elements"] = int(blade_elements)
            model["rotor"] = rotor
    doc["sensors"] = [] if wing_modes is None else doc.get("sensors", [])
    return doc


@lru_cache(maxsize=None)
def lctr2(wing_modes: int | None = 3, nacelles: bool = True, n_elements: int | None = None,
          blade_elements: int | None = None):
    """The assembled aircraft of a variant (cached per session)."""
    return aircraft_from_mapping(lctr2_document(wing_modes, nacelles, n_elements,
                                                blade_elements), source=str(MODEL))


@lru_cache(maxsize=None)
def hover_trim(wing_modes: int | None = 3, nacelles: bool = True, n_elements: int | None = None,
               blade_elements: int | None = None):
    """Hover trim of a variant (cached)."""
    aircraft = lctr2(wing_modes, nacelles, n_elements, blade_elements)
    return trim(aircraft, TrimCondition())


@lru_cache(maxsize=None)
def hover_model(wing_modes: int | None = 3, nacelles: bool = True,
                n_elements: int | None = None, blade_elements: int | None = None):
    """Linear hover model of a variant (MBC and symmetric/antisymmetric states, cached)."""
    aircraft = lctr2(wing_modes, nacelles, n_elements, blade_elements)
    return linearize(aircraft, hover_trim(wing_modes, nacelles, n_elements, blade_elements).point)


def structural_modes(model, coordinates=None) -> dict:
    """Coupled aircraft mode dominated by each wing modal coordinate.

    For each wing displacement state (``beam1_antisym_wing`` ...) the oscillatory eigenvalue
    whose eigenvector has that coordinate as its largest component among all structural
    displacement states (wing, blade and nacelle coordinates, all mass-normalised) is
    returned as ``(frequency rad/s, damping ratio, share)`` where ``share`` is the ratio of that
    component to the largest one (1.0: the coordinate dominates the mode).
    """
    values, vectors = np.linalg.eig(model.A)
    states = list(model.states)
    structural = [i for i, s in enumerate(states)
                  if ("wing" in s or ".xi" in s or "xi" in s.split("_")[0] or "angle" in s)
                  and "_dot" not in s]
    wanted = coordinates or [s for s in states if "_wing" in s and "_dot" not in s]
    out = {}
    for name in wanted:
        i = states.index(name)
        best = (-1.0, None)
        for k, lam in enumerate(values):
            if lam.imag <= 0.5:
                continue
            share = abs(vectors[i, k]) / np.abs(vectors[structural, k]).max()
            if share > best[0]:
                best = (share, k)
        lam = values[best[1]]
        out[name] = (float(abs(lam)), float(-lam.real / abs(lam)), float(best[0]))
    return out


def wing_tip_deflection(aircraft, mode: str = "beam1") -> float:
    """Upward deflection of the right wing tip (ft) per unit right-wing modal coordinate ``mode``
    (the wing's mass-normalised shape at the tip node's ``w`` DOF)."""
    wing = aircraft.bodies["wing_right"]
    k = wing.mode_labels.index(mode)
    node = wing.beam.n_elements                   # the tip node
    index = wing.beam.dof_names().index(f"w@{node}")
    return float(wing.modal.shapes[index, k])


LATDIR = ("v", "p", "r", "phi", "eta_dot", "eta")


def latdir_reduced(model, aircraft):
    """The lat/dir multi-body model of Sec. 4.2.3 / 5.10.1: states ``[v, p, r, phi, eta_dot,
    eta]`` with the antisymmetric beam mode, every other antisymmetric state (rotor, inflow,
    other wing modes) reduced quasi-statically, the symmetric (longitudinal) states and psi
    dropped (they are decoupled from the antisymmetric set in hover, Eqn. 3.70).

    ``eta`` follows the dissertation's convention (Sec. 5.11.1, text after Eqn 5.56): positive
    with the right wing up, non-dimensional, so that the right-wing tip deflection is
    ``32.5 ft * eta``. With Eqn. 3.70 (``x_right = x_sym - x_antisym``) the right wing's modal
    coordinate in a pure antisymmetric motion is ``-z_a``, so ``eta = -phi_tip z_a / R``.
    """
    lat = [s for s in model.states if s in ("v", "p", "r", "phi") or "_antisym_" in s]
    reduced = model.truncate(lat)
    keep = ["v", "p", "r", "phi", "beam1_dot_antisym_wing", "beam1_antisym_wing"]
    reduced = reduced.quasi_static([s for s in reduced.states if s not in keep])
    reduced = reduced.truncate(keep)
    scale = -wing_tip_deflection(aircraft) / RADIUS
    T = np.diag([1.0, 1.0, 1.0, 1.0, scale, scale])
    Ti = np.linalg.inv(T)
    return reduced.replace(A=T @ reduced.A @ Ti, B=T @ reduced.B, C=reduced.C @ Ti,
                           states=list(LATDIR))


def latdir_rigid(model):
    """The Lat/Dir Rigid Wing model of Sec. 4.2.3 / 5.10.2 (Eqn 5.35): states ``[v, p, r, phi]``,
    every other antisymmetric state reduced quasi-statically, the symmetric states and psi
    dropped (decoupled in hover)."""
    lat = [s for s in model.states if s in ("v", "p", "r", "phi") or "_antisym_" in s]
    reduced = model.truncate(lat)
    keep = ["v", "p", "r", "phi"]
    return reduced.quasi_static([s for s in reduced.states if s not in keep]).truncate(keep)
