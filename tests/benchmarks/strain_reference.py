"""Strain-RMS reference of a design *without* structural feedback (Sec. 6.2.2-6.2.3).

The dissertation sets the Level 1/2 boundary of ``RmsAcG1`` (wing-root strain RMS to CETI
turbulence) to "the structural RMS values obtained with the structural gains turned off ... the
'best' that the control system can do without structural feedback" (Sec. 6.2.3), each design being
"allowed to minimize this specification to provide a best case solution" (Sec. 6.2.2). This script
recomputes that number for a design file:

1. a copy of the design with every structural gain (the ``proportional``/``integral`` gains of the
   ``structural:`` entries) fixed at 0 (``{value: 0}`` in ``gains:``);
2. in the copy ``RmsAcG1.strain_beam`` becomes the stage-3 objective (type ``summed``) and the
   design's other summed objectives (crossover, actuator RMS) become check-only, so stage 3 of the
   workbench optimiser minimises the strain RMS while every hard and soft spec stays Level 1;
3. soft specs that no design without structural feedback can bring into Level 1 -- their own
   minimum over the remaining gains' box (bounds only, no other constraint, so a relaxation) is
   still above 0 -- are made check-only in the copy and listed in the output (the beam-mode
   damping ``EigDpG1.band_5_10`` of the heave design: with the rigid-body feedback notched at the
   mode the remaining gain hardly acts on it).

Run: ``python tests/benchmarks/strain_reference.py [DESIGN.yaml ...]`` (default: both LCTR hover
designs). Prints, per design, the reference strain RMS (the value to put in the design's
``RmsAcG1.strain_beam: {level12: ...}``), the gains it was reached with and the wall time.
"""
from __future__ import annotations

import copy
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import yaml

ROOT = Path(__file__).resolve().parents[2]
STRAIN_SPEC = "RmsAcG1.strain_beam"


def structural_gains(doc: dict) -> list[str]:
    """Names of the gains used by the ``structural:`` entries of every axis."""
    names = []
    for axis in (doc["architecture"].get("axes") or {}).values():
        for entry in axis.get("structural") or []:
            for key in ("proportional", "integral", "derivative"):
                if isinstance(entry.get(key), str) and entry[key] not in names:
                    names.append(entry[key])
    return names


def _plain(obj):
    """YamlMap/YamlList (dict/list subclasses with locations) -> plain containers for dumping."""
    if isinstance(obj, dict):
        return {str(k): _plain(v) for k, v in obj.items()}
    if isinstance(obj, list):
        return [_plain(v) for v in obj]
    return obj


def no_structural_copy(path: Path, overrides: dict, folder: Path) -> Path:
    """Write the design copy with the structural gains fixed at 0 and ``overrides`` (spec id ->
    parameters) merged into its ``specs.override``."""
    from workbench.config import load_yaml

    doc = copy.deepcopy(_plain(load_yaml(path)))
    for name in structural_gains(doc):
        doc["gains"][name] = {"value": 0.0}
    spec_set = doc["specs"]["set"]
    resolved = (path.parent / spec_set) if (path.parent / spec_set).exists() else ROOT / spec_set
    doc["specs"]["set"] = str(resolved.resolve())
    merged = dict(doc["specs"].get("override") or {})
    for key, value in overrides.items():
        merged[key] = {**(merged.get(key) or {}), **value}
    doc["specs"]["override"] = merged
    doc["name"] = f"{doc.get('name', path.stem)}_nostruct_reference"
    out = folder / f"{path.stem}_nostruct.yaml"
    out.write_text(yaml.safe_dump(doc, sort_keys=False))
    return out


def unattainable_soft_specs(design) -> list[str]:
    """Soft specs whose own minimum over the free-gain box is above 0 (L-BFGS-B, exact gradients,
    from the initial gains): no gain choice can put them in Level 1."""
    from scipy.optimize import minimize

    x0 = design.initial_gains
    ev = design.evaluate(x0)
    out = []
    for k, (sid, st) in enumerate(zip(design.spec_ids, design.spec_types)):
        if st != "soft" or ev.values[k] <= 0:
            continue

        def f(x, k=k):
            r = design.specs[k].evaluate(design.analysis(x), gradient=True)
            return float(r.normalized), np.asarray(r.gradient, dtype=float)
        best = minimize(f, x0, jac=True, method="L-BFGS-B", bounds=list(zip(design.lower, design.upper)),
                        options={"maxiter": 100})
        if best.fun > 0:
            out.append(sid)
    return out


def strain_reference(path, quiet: bool = True) -> dict:
    """Best strain RMS of ``path`` without structural feedback.

    Parameters
    ----------
    path : path-like
        A design YAML with an ``RmsAcG1.strain_beam`` spec and ``structural:`` feedback.

    Returns
    -------
    dict
        ``strain_rms`` (strain units of the plant output), ``gains`` (free gains of the copy),
        ``check_only`` (soft specs made check-only because no remaining gain acts on them),
        ``failing`` (hard/soft specs of the copy not Level 1 at the end; should be empty),
        ``seconds``.
    """
    from workbench.design import load_design
    from workbench.optimize.run import optimize_design

    path = Path(path).resolve()
    t0 = time.perf_counter()
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        base = load_design(path)
        overrides = {STRAIN_SPEC: {"type": "summed"}}
        for sid, stype in zip(base.spec_ids, base.spec_types):
            if stype == "summed":
                overrides[sid] = {"type": "check"}
        probe = load_design(no_structural_copy(path, overrides, folder))
        frozen = unattainable_soft_specs(probe)
        for sid in frozen:
            overrides[sid] = {"type": "check"}
        design = load_design(no_structural_copy(path, overrides, folder))
        result = optimize_design(design, quiet=quiet)
        x = np.asarray(result.x)
        final = design.evaluate(x)
        k = design.spec_index(STRAIN_SPEC)
        failing = {sid: float(v) for sid, st, v in zip(design.spec_ids, design.spec_types, final.values)
                   if st in ("hard", "soft") and v > 0}
        return {"strain_rms": float(final.results[k].raw), "gains": design.gains_dict(x),
                "check_only": frozen, "failing": failing, "seconds": time.perf_counter() - t0}


def main(argv=None) -> int:
    paths = (argv if argv else None) or [ROOT / "designs" / "lctr_hover_heave.yaml",
                                          ROOT / "designs" / "lctr_hover_latdir.yaml"]
    for p in paths:
        r = strain_reference(p)
        gains = ", ".join(f"{k}={v:.6g}" for k, v in r["gains"].items())
        print(f"{Path(p).name}: strain RMS without structural feedback = {r['strain_rms']:.6g} "
              f"({r['seconds']:.1f} s)\n  gains: {gains}\n  made check-only (no gain acts on them): "
              f"{', '.join(r['check_only']) or 'none'}\n  not Level 1 in the copy: "
              f"{', '.join(f'{k} {v:+.3f}' for k, v in r['failing'].items()) or 'none'}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
