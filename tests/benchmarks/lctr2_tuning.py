"""Parametric study of the chosen ([C]) LCTR2 mass and stiffness data (models/lctr2.yaml).

Run from the repository root: ``python -m tests.benchmarks.lctr2_tuning [--point k=v ...] [--no-retune] [--modes-only]``
(no overrides: the model file as it is). Deterministic (no random numbers): each point is
evaluated on the real model (trim + linearize of the 59-, 47- and 55-state variants, ~1-3 min).

Each candidate keeps the fixed data of the dissertation and the public sizing:

* gross weight 105,000 lb (3,263.6 slug) [A08]; fuselage-only roll inertia (fuselage body +
  cabin lump) 4.16e5 slug ft^2 (Eqn 5.57); composite CG at the fuselage origin (Sec. 2.1.2);
  wing-tip arm 38.7 ft (Table B.2); hubs 1/3 R above the wing (Sec. 4.2.1);

and varies the free ([C]) values: nacelle mass and CG height, fuselage Iyy/Izz/Ixz, the cabin
lump's depth, wing mass, wing height, nacelle inertia, the blade mass (mass and stiffness scaled
together: the same blade frequencies, another Lock number) and the shaft tilt (which sets
theta0, Eqn 5.33). For each candidate the wing EI_flap and
EI_lag are re-tuned (Newton steps on the coupled modes' squared frequencies, as Sec. 4.2.2 does) so the antisymmetric
beam and chord modes sit at 16.5 and 14.5 rad/s; then the symmetric beam / chord modes, the
rigid-wing lat/dir derivatives (Eqn 5.37), the static-elastic L_p, L_dlat (Eqn 5.38), L_eta
(Eqn 5.34) and theta0 are printed side by side with their targets.

Study record (each line one candidate, EI re-tuned; sym beam / sym chord rad/s, static-elastic
L_p, signs of the multi-body side-force row; targets 9.9 +-5 %, 12 +-10 %, -1.003 +-30 %):

* original file (nacelle 427 slug, CG 3 ft above the elastic axis, wing 6 ft above the CG,
  fuselage Izz 1.89e6): 9.78 / 13.38, -0.55, Y_p Y_r Y_eta Y_eta_dot Y_dlat Y_dped reversed
* nacelle 300 / CG 3 ft below / Izz 1.2e6: 10.88 / 11.87, -0.66, side-force signs right
* nacelle 330 / CG 3 ft above / Izz 1.2e6: 10.23 / 12.12, -0.64, side-force signs reversed
* nacelle 350 / CG 3 ft below / wing 2 ft: 10.49 / 11.63, -0.70
* nacelle 355 / CG 3 ft below / wing 1.5 ft / nacelle Ixx 1.8e4 / wing 2.6 slug/ft:
  10.33 / 11.60, -0.70; with the blades' Prandtl-Glauert lift slope: 10.14 / 11.59, -0.94
* the same with the CG 3.5 ft below (the model of commit 2688df9): 10.16 / 11.58, -0.94, Y_eta +97
  (Eqn 5.34: +102), every side-force sign but Y_r right
* wing aerodynamics with the rotor-wake download (XV-15 section, wake of the own rotor at
  270 deg, velocity factor 1): an earlier note recorded L_p -0.24, L_dlat -0.08 and a positive
  Z_w; on the current model they do not reproduce: the download linearization matches its
  closed forms (tests/aircraft/test_download.py) and the aero went into the model file
  (commit 2688df9):
  EI re-tuned to 4.055e8 / 6.273e8, modes 16.49 / 14.50 / 10.15 / 11.59, rigid L_p -0.951,
  L_dlat -0.220 (Eqn 5.37: -1.02, -0.229), static-elastic L_p -0.945, L_dlat -0.219 (-1.003,
  -0.228), L_eta -172 (-163), Y_eta +96 (+102), theta0 +0.074; without the aero (same EI
  4.10e8 / 6.266e8) static-elastic L_p -0.942, L_dlat -0.229, quasi-static Z_w -0.175 against
  -0.185 with it (the download adds heave damping, momentum theory)

Study of the multi-body cross terms (this file's harness plus the identity of
tests/aircraft/test_lctr2_latdir.py; EI re-tuned for the chosen point only). On the model above
(shafts 4 deg forward, theta0 +0.074) Y_r, N_v, N_p, L_r and L_dlat of Eqn 5.34 had the other
sign. Quasi-static budgets (A_v,z x z_static per rotor state) showed the yaw-rate terms set by
the rotors' lateral flapping and cyclic lag, not by the wing:

* shaft tilt (theta0 follows it one for one): 4 deg forward Y_r,mb -0.09, eta_r -0.09;
  vertical +0.19, -0.26; 2.3 deg aft (theta0 -0.038, Eqn 5.33) +0.36, -0.36; 6 deg aft +0.61,
  -0.52, L_r,mb -0.04 (but theta0 -0.104)
* blade mass x0.6 (Lock number ~12): rigid N_p -0.004 -> +0.048 with the 2.3 deg shaft, Y_p
  -3.44 (Eqn 5.37 -3.21), N_r -0.145, but eta_r -0.17 and Y_r,mb -0.04; x1.6: the reverse
* blade lag frequency 0.81 / 1.25 / 1.69 / 2.33 /rev: the derivatives move by < 10 %; without
  the lag mode (flap only) eta_r -0.58 and L_r,mb -0.10 (Eqn 5.34 signs) but rigid Y_p -0.35
* fuselage Ixz -0.024 Izz: N_eta +4.5 (Eqn 5.34 +3.93; without it +0.3), N_p,mb -0.03;
  +0.024: N_eta -3.8
* nacelle rolling inertia 30,000 / 18,000 / 6,000 / 3,000: eta_dlat / L_dlat,rig -1.17 / -1.29
  / -1.36 / -1.41; wing mass 1.6 slug/ft: no change, 4.5 / 6.5 slug/ft: -1.44 / -1.49 (L_dlat,mb
  -0.014 / -0.006, N_p,mb +0.002 / -0.006); nacelle CG 3.0 ft below: Y_eta 125 -> 110
* chosen: shaft 2.3 deg aft, blade x0.7, Ixz -5.0e4 (-0.019 Izz), nacelle 6,000 slug ft^2 with
  its CG 3.0 ft below, EI 3.757e8 / 5.977e8, gearing re-set: every sign of Eqn 5.37 and all
  of Eqn 5.34 but L_r,mb (+0.077) and L_dlat,mb (-0.021), whose sign needs eta_x / L_x,rig
  below 1 / g_L = -1.55 (ours -1.02 and -1.40); modes 16.51 / 14.51 / 9.83 / 11.67, theta0
  -0.037, static-elastic L_p -0.914, L_dlat -0.228
"""
from __future__ import annotations

import argparse
import copy
import math
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).parents[2]
import tests.support.lctr2 as support  # noqa: E402
from workbench.aircraft.aircraft_data import aircraft_from_mapping  # noqa: E402
from workbench.aircraft.linearize import linearize  # noqa: E402
from workbench.aircraft.trim import TrimCondition, trim  # noqa: E402

GROSS_MASS = 105000.0 / 32.174      # slug [A08]
IXX_FUSELAGE = 4.16e5               # slug ft^2, Eqn 5.57
TARGETS = {"beam1_antisym_wing": 16.5, "chord1_antisym_wing": 14.5, "beam1_sym_wing": 9.9,
           "chord1_sym_wing": 12.0}
RIGID_537 = {"Y_v": -0.0799, "Y_p": -3.21, "Y_r": -1.28, "L_v": -0.00824, "L_p": -1.02,
             "L_r": 0.255, "N_v": 0.0010, "N_p": 0.0628, "N_r": -0.194, "Y_dlat": 0.045,
             "Y_dped": -0.382, "L_dlat": -0.229, "L_dped": -0.0504, "N_dlat": 0.0281,
             "N_dped": 0.0357}
MB_534 = {"Y_v": -0.0778, "Y_p": -4.75, "Y_r": 0.853, "Y_eta_dot": 2.04, "Y_eta": 102.0,
          "Y_dlat": -0.375, "Y_dped": -0.528, "L_v": 0.0170, "L_p": 0.785, "L_r": -0.061,
          "L_eta_dot": -1.73, "L_eta": -163.0, "N_v": 0.00013, "N_p": 0.0254, "N_r": -0.179,
          "N_eta_dot": 0.0385, "N_eta": 3.93, "L_dlat": 0.0175, "L_dped": 0.120,
          "N_dlat": 0.0205, "N_dped": 0.030}

DEFAULTS = {
    "nacelle_mass": None,        # slug; None: the model file's value
    "nacelle_cg": None,          # ft up the shaft
    "fuselage_Iyy": None,
    "fuselage_Izz": None,
    "cabin_depth": None,         # ft below the fuselage origin
    "wing_mass": None,           # slug/ft
    "wing_height": None,         # ft above the fuselage origin
    "EI_flap": None,
    "EI_lag": None,
    "nacelle_Izz": None,         # nacelle pitch/yaw inertias about its own CG (Ixx = Iyy)
    "nacelle_Ixx": None,
    "fuselage_Ixz": None,        # slug ft^2 (the body tensor holds -Ixz off the diagonal)
    "shaft_tilt_deg": None,      # shaft tilt aft of the body z axis (the nacelle's last rotation)
    "blade_mass_factor": None,   # blade mass and stiffness scaled together (Lock number)
}


def _bodies(doc):
    return {b["name"]: b for b in doc["bodies"]}


def candidate_document(**params) -> dict:
    """The model mapping with the given [C] values, the cabin lump re-solved so that the gross
    weight, the composite CG at the origin and the fuselage-only roll inertia are kept."""
    doc = copy.deepcopy(support.load_yaml(support.MODEL))
    doc = copy.deepcopy(dict(doc))
    bodies = _bodies(doc)
    p = {k: v for k, v in params.items() if v is not None}
    for side in ("right", "left"):
        nac, wing = bodies[f"nacelle_{side}"], bodies[f"wing_{side}"]
        if "nacelle_mass" in p:
            nac["mass"] = float(p["nacelle_mass"])
        if "nacelle_cg" in p:
            nac["cg"] = [0.0, 0.0, -float(p["nacelle_cg"])]
        if "nacelle_Ixx" in p or "nacelle_Izz" in p:
            inertia = dict(nac["inertia"])
            if "nacelle_Ixx" in p:
                inertia["Ixx"] = inertia["Iyy"] = float(p["nacelle_Ixx"])
            if "nacelle_Izz" in p:
                inertia["Izz"] = float(p["nacelle_Izz"])
            nac["inertia"] = inertia
        if "shaft_tilt_deg" in p:
            nac["rotations"] = [dict(r, angle_deg=float(p["shaft_tilt_deg"]))
                                if r.get("axis") == 2 else r for r in nac["rotations"]]
        if "blade_mass_factor" in p:
            model = bodies[f"rotor_{side}"]["model"]
            rotor = copy.deepcopy(model["rotor"])
            for st in rotor["structure"]["beam"]["stations"]:
                for key in ("mass_per_length", "EI_flap", "EI_lag", "GJ",
                            "polar_inertia_per_length"):
                    st[key] = float(st[key]) * float(p["blade_mass_factor"])
            model["rotor"] = rotor
        if "wing_height" in p:
            off = list(wing["offset"])
            off[2] = -float(p["wing_height"])
            wing["offset"] = off
    beam = copy.deepcopy(bodies["wing_right"]["beam"])
    for st in beam["stations"]:
        for key, name in (("EI_flap", "EI_flap"), ("EI_lag", "EI_lag"),
                          ("wing_mass", "mass_per_length")):
            if key in p:
                st[name] = float(p[key])
        if "wing_mass" in p:
            st["polar_inertia_per_length"] = float(p["wing_mass"]) * (st["chord"] / 4.0) ** 2
    bodies["wing_right"]["beam"] = beam
    bodies["wing_left"]["beam"] = beam
    fus, cab = bodies["fuselage"], bodies["cabin"]
    inertia = dict(fus["inertia"])
    if "fuselage_Iyy" in p:
        inertia["Iyy"] = float(p["fuselage_Iyy"])
    if "fuselage_Izz" in p:
        inertia["Izz"] = float(p["fuselage_Izz"])
    if "fuselage_Ixz" in p:
        inertia["Ixz"] = float(p["fuselage_Ixz"])
    fus["inertia"] = inertia
    if "cabin_depth" in p:
        cab["offset"] = [cab["offset"][0], 0.0, float(p["cabin_depth"])]
    balance(doc)
    return doc


def balance(doc) -> None:
    """Re-solve fuselage mass, cabin mass, cabin station and fuselage Ixx in ``doc`` (in
    place) for the fixed gross weight, CG at the origin, fuselage-only Ixx of Eqn 5.57: the
    cabin depth is kept, the cabin mass set by the vertical CG, the cabin x by the
    longitudinal CG, the fuselage mass takes the rest."""
    bodies = _bodies(doc)
    ac = aircraft_from_mapping(doc, source="tuning")
    mass, cg, _ = ac.mass_properties()
    fus, cab = bodies["fuselage"], bodies["cabin"]
    m_f, m_c = float(fus["mass"]), float(cab["mass"])
    x_c, _, z_c = (float(v) for v in cab["offset"])
    others = mass - m_f - m_c
    first_x = mass * cg[0] - m_c * x_c          # first moments of everything but the lumps
    first_z = mass * cg[2] - m_c * z_c
    m_c = -first_z / z_c
    x_c = -first_x / m_c
    m_f = GROSS_MASS - others - m_c
    if m_f <= 0 or m_c <= 0:
        raise ValueError(f"infeasible split: fuselage {m_f:.0f}, cabin {m_c:.0f} slug")
    cab["mass"] = round(m_c, 1)
    cab["offset"] = [round(x_c, 3), 0.0, z_c]
    fus["mass"] = round(m_f, 1)
    inertia = dict(fus["inertia"])
    inertia["Ixx"] = float(f"{IXX_FUSELAGE - cab['mass'] * z_c**2:.4g}")
    fus["inertia"] = inertia


def evaluate_document(doc, wing_modes=3, nacelles=False):
    """Trim and linearize the variant of ``doc`` (the support module's variant rules)."""
    original = support.load_yaml
    try:
        support.load_yaml = lambda _path: doc
        variant = support.lctr2_document(wing_modes, nacelles)
    finally:
        support.load_yaml = original
    ac = aircraft_from_mapping(variant, source="tuning")
    result = trim(ac, TrimCondition())
    return ac, result, linearize(ac, result.point)


def modes_of(doc):
    _, _, model = evaluate_document(doc, 3, False)
    return {k: v[0] for k, v in support.structural_modes(model).items() if k in TARGETS}


def retune(params, tol=0.004, max_iter=6, verbose=True):
    """Secant iteration of EI_flap / EI_lag (frequency ~ sqrt(EI) near the target) until the
    antisymmetric beam and chord modes are within ``tol`` (relative) of 16.5 and 14.5."""
    params = dict(params)
    base = support.load_yaml(support.MODEL)
    st = _bodies(base)["wing_right"]["beam"]["stations"][0]
    params.setdefault("EI_flap", st["EI_flap"])
    params.setdefault("EI_lag", st["EI_lag"])
    if params["EI_flap"] is None:
        params["EI_flap"] = st["EI_flap"]
    if params["EI_lag"] is None:
        params["EI_lag"] = st["EI_lag"]
    for _ in range(max_iter):
        doc = candidate_document(**params)
        modes = modes_of(doc)
        ea = modes["beam1_antisym_wing"] / 16.5 - 1
        ec = modes["chord1_antisym_wing"] / 14.5 - 1
        if verbose:
            print(f"   EI_flap {params['EI_flap']:.4g} EI_lag {params['EI_lag']:.4g}: "
                  + ", ".join(f"{k.split('_wing')[0]} {v:.2f}" for k, v in modes.items()),
                  flush=True)
        if abs(ea) < tol and abs(ec) < tol:
            break
        # the coupled frequency is stiffness-limited: w^2 ~ a + b EI; a Newton step on w^2
        # with the bare-wing share of the stiffness taken as ~85 % keeps it from overshooting
        params["EI_flap"] *= 1 + ((1 / (1 + ea)) ** 2 - 1) / 0.85
        params["EI_lag"] *= 1 + ((1 / (1 + ec)) ** 2 - 1) / 0.85
    return params, doc, modes


def latdir_numbers(doc):
    """Rigid-wing derivatives (quasi-static reduction), the multi-body reduced model of the
    55-state variant, its static-elastic reduction and theta0."""
    out = {}
    ac, res, rigid = evaluate_document(doc, None, False)
    lat = [s for s in rigid.states if s in ("v", "p", "r", "phi") or "_antisym_" in s]
    r = rigid.truncate(lat)
    r = r.quasi_static([s for s in r.states if s not in ("v", "p", "r", "phi")])
    out["rigid"] = _derivs(r)
    out["theta0"] = float(res.unknowns["theta"])
    _, inertia_rigid = None, ac.mass_properties()[2]
    out["Ixx"], out["Izz"] = float(inertia_rigid[0, 0]), float(inertia_rigid[2, 2])
    ac2, _, flex = evaluate_document(doc, 2, False)
    mb = support.latdir_reduced(flex, ac2)
    out["mb"] = _derivs(mb, eta=True)
    se = mb.quasi_static(["eta_dot", "eta"])
    out["se"] = _derivs(se)
    return out


def _derivs(model, eta=False):
    names = {"v": "Y", "p": "L", "r": "N"}
    cols = ["v", "p", "r"] + (["eta_dot", "eta"] if eta else [])
    d = {}
    for row, letter in names.items():
        i = model.states.index(row)
        for c in cols:
            d[f"{letter}_{c}"] = float(model.A[i, model.states.index(c)])
        for stick in ("dlat", "dped"):
            d[f"{letter}_{stick}"] = float(model.B[i, model.inputs.index(stick)])
    return d


def report(params, doc, modes, numbers):
    bodies = _bodies(doc)
    print("  params:", {k: v for k, v in params.items() if v is not None})
    print(f"  fuselage {bodies['fuselage']['mass']} slug, cabin {bodies['cabin']['mass']} slug "
          f"at {bodies['cabin']['offset']}, Ixx_fus {bodies['fuselage']['inertia']['Ixx']}")
    print("  modes: " + ", ".join(f"{k.split('_wing')[0]} {v:.2f} ({TARGETS[k]})"
                                  for k, v in modes.items()))
    print(f"  theta0 {numbers['theta0']:+.4f} (-0.039); Ixx {numbers['Ixx']:.3g} "
          f"Izz {numbers['Izz']:.3g}")
    print("  rigid vs 5.37: " + ", ".join(f"{k} {numbers['rigid'][k]:+.3g} ({v:+.3g})"
                                          for k, v in RIGID_537.items()))
    se = numbers["se"]
    print(f"  static-elastic L_p {se['L_p']:+.3f} (-1.003), L_dlat {se['L_dlat']:+.3f} (-0.228)")
    print("  multibody vs 5.34: " + ", ".join(f"{k} {numbers['mb'][k]:+.3g} ({v:+.3g})"
                                              for k, v in MB_534.items()
                                              if k in numbers["mb"]))
    print(f"  multibody Y_dlat {numbers['mb']['Y_dlat']:+.3g} (-0.375) Y_dped "
          f"{numbers['mb']['Y_dped']:+.3g} (-0.528)", flush=True)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--point", nargs="*", default=[], help="k=v overrides of DEFAULTS")
    ap.add_argument("--no-retune", action="store_true")
    ap.add_argument("--modes-only", action="store_true")
    args = ap.parse_args(argv)
    params = dict(DEFAULTS)
    for item in args.point:
        k, v = item.split("=")
        if k not in params:
            raise SystemExit(f"unknown parameter {k}")
        params[k] = float(v)
    t0 = time.perf_counter()
    if args.no_retune:
        doc = candidate_document(**params)
        modes = modes_of(doc)
    else:
        params, doc, modes = retune(params)
    if args.modes_only:
        print("  modes:", {k: round(v, 2) for k, v in modes.items()})
    else:
        report(params, doc, modes, latdir_numbers(doc))
    print(f"  ({time.perf_counter() - t0:.0f} s)")


if __name__ == "__main__":
    main()
