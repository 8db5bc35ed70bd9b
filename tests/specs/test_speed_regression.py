"""Pin every spec of the ACAH set (value, level, raw coordinates and exact gradient) on the two
design files and on the 100-state flexible lat/dir plant, at two gain vectors each: the guard of
the evaluation's speed-ups (shared grids, vectorised Newton refinement) against changed results.

The pinned numbers are our own output (``data/speed_regression_values.json``, its commit inside),
so the tolerance is not a fixed number but derived per number from the problem's conditioning,
in the same run. Every case is re-evaluated on plants whose matrix entries are scaled by
``1 + size * xi`` (``xi`` seeded standard normal; structural zeros stay zero):

* ``size = PROBE``: the linear sensitivity. The plant's frequency response has a relative error
  up to ``BACKWARD_ERROR`` (the modal method's ``cond(V) eps`` at ``MODAL_CONDITION_LIMIT``), so
  a number may move by ``BACKWARD_ERROR / PROBE`` times its probed change;
* ``size = ROUNDING`` (a few eps): another rounding of the same plant, which is what another BLAS
  kernel or library release gives; it samples the solvers' own noise (a maximiser located through
  a difference quotient, a fit's stopping point), which the linear probe cannot see.

The tolerance is ``SAFETY`` times the larger of the two, plus a floor (``*_FLOOR``). Checked
across OpenBLAS kernels by ``tests/test_fresh_machine.py``. The argmax coordinates of a flat
Nichols maximum are only defined to the zoom width and keep their own bound (``ARGMAX_RTOL``).
Regenerate only deliberately: ``python -m tests.specs.test_speed_regression --write`` (from the repository root).
"""
from __future__ import annotations

import json
import math
import sys
from pathlib import Path

import numpy as np
import pytest

from workbench.lti.frequency_response import MODAL_CONDITION_LIMIT
from workbench.specs.frequency_function import MAXIMIZE_TOL

ROOT = Path(__file__).resolve().parents[2]
DATA = Path(__file__).resolve().parent / "data" / "speed_regression_values.json"

#: Relative size of the probing perturbation of the plant: far above the solvers' stopping
#: noise (~1e-14) so the probed change is the linear response, far below anything nonlinear.
PROBE = 1e-8
#: Relative size of the re-rounding perturbation (4 eps) ...
ROUNDING = 4.0 * np.finfo(float).eps
#: ... and the seeds of the probes of each size (the largest change of each kind counts).
PROBE_SEEDS = (1, 2)
ROUNDING_SEEDS = (101, 102)
#: Relative error of the plant frequency response that a different BLAS kernel or library
#: release may leave: the modal method's bound ``cond(V) eps`` at its acceptance limit.
BACKWARD_ERROR = MODAL_CONDITION_LIMIT * np.finfo(float).eps
#: Margin for a rounding pattern that excites a number more than the two samples did.
SAFETY = 10.0
#: Stopping tolerances of the numbers' own solvers, relative: roots and stationary points are
#: refined to 1e-14 in ln w (values to that times their slope); gradients come from the
#: implicit-function theorem at those points.
VALUE_FLOOR = 1e-12
GRADIENT_FLOOR = 1e-10
#: A gradient whose largest entry is below this (normalized units per unit gain) is zero to
#: roundoff of its cancelling chain-rule terms: its floor is relative to this instead.
GRADIENT_ZERO = 1e-4
#: The Nichols specs' worst-point coordinates locate the *maximiser* of a flat maximum, placed to
#: the zoom width ``MAXIMIZE_TOL`` (2e-9 in ln w) where the maximum has a kink, so these
#: coordinates are only defined to that level (the maximised value itself, the normalized value
#: and the gauge, is held to the derived tolerance, its Danskin gradient likewise).
ARGMAX_RTOL = 1e-6
#: Their Danskin gradient is taken at that maximiser, so it is defined to its rate of change
#: along ln w times MAXIMIZE_TOL; these loops' sharpest features (notches, structural modes of
#: damping >= ~0.01) change a response by at most ~100 per unit ln w, relative: 2e-7 of the
#: largest entry (4e-9 measured between OpenBLAS kernels).
ARGMAX_GRADIENT_RTOL = 100.0 * MAXIMIZE_TOL
ARGMAX_KEYS = {"NicMgG1": ("frequency", "phase_deg", "gain_db"), "NicMgSt": ("frequency", "phase_deg", "gain_db")}


def _perturbed(plant, seed):
    """``plant`` with every matrix entry scaled by ``1 + size * xi``: ``PROBE`` for the seeds of
    ``PROBE_SEEDS``, ``ROUNDING`` for those of ``ROUNDING_SEEDS``; seed 0 leaves it unchanged."""
    if seed == 0:
        return plant
    size = PROBE if seed in PROBE_SEEDS else ROUNDING
    rng = np.random.default_rng(seed)
    return plant.replace(**{m: getattr(plant, m) * (1.0 + size * rng.standard_normal(getattr(plant, m).shape))
                            for m in ("A", "B", "C", "D")})


def _cases(seed=0):
    """``{case name: (specs, architecture, [gain vectors])}`` on the plants probed by ``seed``."""
    from tests.support.toy_analysis import latdir_toy
    from workbench.config import load_yaml
    from workbench.control.architecture import Architecture
    from workbench.control.gains import gain_table
    from workbench.design import architecture_from_sections, load_design
    from workbench.design.spec_sets import load_spec_set

    out = {}
    for name in ("lctr_hover_latdir", "lctr_hover_heave"):
        d = load_design(ROOT / "designs" / f"{name}.yaml")
        x0 = d.initial_gains
        x1 = np.clip(1.1 * x0 + 0.02 * (d.upper - d.lower), d.lower, d.upper)
        arch = Architecture(_perturbed(d.plant, seed), d.file.architecture, gain_table(d.file.gains), name=name)
        out[name] = (d.specs, arch, [x0, x1])
    plant = latdir_toy(flexible_modes=47, seed=3, first_mode=5.3).plant
    doc = load_yaml(ROOT / "designs" / "lctr_hover_latdir.yaml")
    arch = architecture_from_sections(_perturbed(plant, seed), doc["architecture"], doc["gains"], name="latdir_flex100")
    specs = load_spec_set(ROOT / "specs" / "acah_hover.yaml", axes=arch.axes())
    x0 = arch.initial_gains
    out["latdir_flex100"] = (specs, arch, [x0, 0.9 * x0])
    return out


def _numbers(raw, prefix=""):
    """Flatten the numeric leaves of a raw value to ``{path: float}``."""
    if isinstance(raw, dict):
        out = {}
        for k, v in raw.items():
            out.update(_numbers(v, f"{prefix}{k}."))
        return out
    if isinstance(raw, (list, tuple, np.ndarray)):
        out = {}
        for i, v in enumerate(list(raw)):
            out.update(_numbers(v, f"{prefix}{i}."))
        return out
    if isinstance(raw, (bool, np.bool_)):
        return {prefix.rstrip("."): float(raw)}
    if isinstance(raw, (int, float, np.floating, np.integer)):
        return {prefix.rstrip("."): float(raw)}
    return {}


def _enc(x):
    x = float(x)
    return x if math.isfinite(x) else repr(x)


def _dec(x):
    return float(x)


def compute(seed=0) -> dict:
    """Evaluate every case (values, then values with exact gradients) with the current code, on
    the plants probed by ``seed`` (0: the nominal plants)."""
    out = {}
    for case, (specs, arch, gains) in _cases(seed).items():
        rows = []
        for x in gains:
            an_v = arch.evaluate(x)
            an_g = arch.evaluate(x)
            for s in specs:
                rv = s.evaluate(an_v)
                rg = s.evaluate(an_g, gradient=True)
                rows.append({"x": [float(v) for v in x], "id": s.id, "normalized": _enc(rv.normalized),
                             "normalized_with_gradient": _enc(rg.normalized), "level": rv.level,
                             "raw": {k: _enc(v) for k, v in _numbers(rv.raw).items()},
                             "gradient": [_enc(v) for v in rg.gradient]})
        out[case] = rows
    return out


@pytest.fixture(scope="module")
def current():
    return compute()


@pytest.fixture(scope="module")
def probed():
    return ([compute(seed) for seed in PROBE_SEEDS], [compute(seed) for seed in ROUNDING_SEEDS])


@pytest.fixture(scope="module")
def reference():
    return json.loads(DATA.read_text())


def _finite(x):
    return x if math.isfinite(x) else math.nan


def _moved(nominal, others):
    """Largest change from ``nominal`` (arrays elementwise; non-finite changes count 0)."""
    d = np.max([np.abs(np.asarray(o, dtype=float) - nominal) for o in others], axis=0)
    return np.where(np.isfinite(d), d, 0.0)


def _allowed(nominal, linear, rounding, floor_scale, floor):
    """Derived tolerance of one number (or array): ``SAFETY`` times the larger of the linear
    probes' change scaled to the backward error and the re-roundings' change, plus the floor."""
    nominal = np.asarray(nominal, dtype=float)
    moved = np.maximum(BACKWARD_ERROR / PROBE * _moved(nominal, linear), _moved(nominal, rounding))
    return SAFETY * moved + floor * floor_scale


def _mismatch(a, b, tol):
    if math.isnan(b):
        return not math.isnan(a)
    if math.isinf(b):
        return a != b
    return not abs(a - b) <= tol


@pytest.mark.parametrize("case", ["lctr_hover_latdir", "lctr_hover_heave", "latdir_flex100"])
def test_every_spec_value_and_gradient_unchanged(case, current, probed, reference):
    """Every spec number equals the pinned one within what rounding-level changes of the plant
    can move it (tolerance derived per number from the probes, see the module docstring)."""
    ref, cur = reference["cases"][case], current[case]
    linear, rounding = ([p[case] for p in kind] for kind in probed)
    assert [r["id"] for r in cur] == [r["id"] for r in ref]
    bad, widest = [], 0.0
    for i, (r, c) in enumerate(zip(ref, cur)):
        where = f"{r['id']} at x={r['x']}"
        lin, rnd = [p[i] for p in linear], [p[i] for p in rounding]
        assert c["x"] == pytest.approx(r["x"], rel=1e-15)
        for key in ("normalized", "normalized_with_gradient"):
            b, a = _dec(r[key]), _dec(c[key])
            scale = max(abs(a), 1.0) if math.isfinite(a) else 1.0
            tol = float(_allowed(_finite(a), [_dec(p[key]) for p in lin], [_dec(p[key]) for p in rnd],
                                 scale, VALUE_FLOOR))
            if _mismatch(a, b, tol):
                bad.append(f"{where}: {key} {a!r} != {b!r} (allowed {tol:.1e})")
            widest = max(widest, tol / scale)
        if c["level"] != r["level"]:
            bad.append(f"{where}: level {c['level']} != {r['level']}")
        if set(c["raw"]) != set(r["raw"]):
            bad.append(f"{where}: raw keys {sorted(c['raw'])} != {sorted(r['raw'])}")
        loose = ARGMAX_KEYS.get(r["id"].split(".")[0], ())
        for k in set(c["raw"]) & set(r["raw"]):
            b, a = _dec(r["raw"][k]), _dec(c["raw"][k])
            scale = abs(a) if math.isfinite(a) and a != 0 else 1e-12
            tol = float(_allowed(_finite(a), [_dec(p["raw"].get(k, "nan")) for p in lin],
                                 [_dec(p["raw"].get(k, "nan")) for p in rnd], scale, VALUE_FLOOR))
            if k in loose:
                tol = max(tol, ARGMAX_RTOL * scale)
            if _mismatch(a, b, tol):
                bad.append(f"{where}: raw {k} {a!r} != {b!r} (allowed {tol:.1e})")
        gb = np.array([_dec(v) for v in r["gradient"]])
        ga = np.array([_dec(v) for v in c["gradient"]])
        scale = max(float(np.max(np.abs(ga), initial=0.0)), GRADIENT_ZERO)
        tol = _allowed(ga, [[_dec(v) for v in p["gradient"]] for p in lin],
                       [[_dec(v) for v in p["gradient"]] for p in rnd], scale,
                       ARGMAX_GRADIENT_RTOL if loose else GRADIENT_FLOOR)
        if not np.all((np.abs(ga - gb) <= tol) | (np.isnan(ga) & np.isnan(gb)) | (ga == gb)):
            bad.append(f"{where}: gradient {ga.tolist()} != {gb.tolist()} "
                       f"(max excess {float(np.max(np.abs(ga - gb) - tol)):.2e})")
    print(f"{case}: widest derived value tolerance {widest:.1e} (relative)")
    assert not bad, "\n".join(bad)


if __name__ == "__main__":
    import subprocess

    if "--write" not in sys.argv:
        sys.exit("usage: python -m tests.specs.test_speed_regression --write")
    commit = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"], capture_output=True,
                            text=True).stdout.strip()
    DATA.write_text(json.dumps({"commit": commit, "cases": compute()}, indent=1) + "\n")
    print(f"wrote {DATA}")
