"""Benchmark: the full ACAH spec set (specs/acah_hover.yaml) on the LCTR2 hover lat/dir design and
on the same architecture around a 100-state flexible plant (the lat/dir model plus 47 lightly
damped modes on the roll-rate and strain outputs).

Measures, side by side in one run: time per evaluation of the whole set, time per evaluation
with the exact gradient, and time of the explicit central finite-difference gradient
(``Spec.finite_difference_gradient``), with the ratio FD / exact and the largest relative
disagreement of the two gradients. Per-spec times are listed for the slowest specs.

Every timed evaluation is made, as ``Design.evaluate`` makes it in the optimiser, on a *fresh*
analysis at a gain vector not seen before (``x0 (1 + 1e-3 k)``), after one warm-up evaluation
(the architecture's gain-independent caches, the plant response on the scan grids, are then
warm, as they are during an optimisation): nothing computed at one gain vector is reused at the
next. The best of ``--repeat`` is reported.

``--baseline REV`` (e.g. ``6139412``, the code before the shared-grid / vectorised-root speed-up)
extracts ``workbench/``, ``specs/``, ``designs/``, ``models/`` of that revision with ``git
archive`` into a temporary folder, runs this same script there in a subprocess and prints both
timings and their ratio, measured in the same run on the same machine load.

Measured on the development machine (2 cores, shared with other jobs, load ~2-4; run with
``OPENBLAS_NUM_THREADS=1``, otherwise the eigen-decompositions of EigLcG1 swing 7 -> 700 ms with
the load), whole set with exact gradients, this protocol, side by side: lat/dir design 6139412
297 ms -> 124 ms (2.4 x); 100-state plant 369 ms -> 133 ms (2.8 x); without gradients 267 -> 136
and 275 -> 112 ms. (The script before this change reused one analysis for every repetition and
timed 500-750 ms for 6139412 on the lat/dir design.)

Run from the repository root: ``python -m tests.benchmarks.bench_specs [--repeat N] [--baseline REV] [--no-fd]``.
"""
from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve()
ROOT = Path(os.environ.get("BENCH_SPECS_ROOT", HERE.parents[2]))


def flexible_latdir_architecture(n_extra_modes=47):
    from tests.support.toy_analysis import latdir_toy
    from workbench.config import load_yaml
    from workbench.design import architecture_from_sections

    plant = latdir_toy(flexible_modes=n_extra_modes, seed=3, first_mode=5.3).plant
    doc = load_yaml(ROOT / "designs" / "lctr_hover_latdir.yaml")
    return architecture_from_sections(plant, doc["architecture"], doc["gains"], name="latdir_flex100"), plant.n_states


def timed_fresh(arch, specs, gradient, repeat, offset):
    """Best time of one evaluation of every spec on a fresh analysis at an unseen gain vector."""
    x0 = np.asarray(arch.initial_gains, dtype=float)
    best = np.inf
    for k in range(repeat):
        x = x0 * (1.0 + 1e-3 * (offset + k + 1))
        t = time.perf_counter()
        analysis = arch.evaluate(x)
        for s in specs:
            s.evaluate(analysis, gradient=gradient)
        best = min(best, time.perf_counter() - t)
    return best


def measure(label, arch, repeat, fd=True):
    from workbench.design.spec_sets import load_spec_set

    specs = load_spec_set(ROOT / "specs" / "acah_hover.yaml", axes=arch.axes())
    analysis = arch.evaluate()
    res = [s.evaluate(analysis, gradient=True) for s in specs]           # warm-up
    import workbench

    out = {"label": label, "n_specs": len(specs), "n_gains": len(arch.gain_names), "module": workbench.__file__,
           "value": timed_fresh(arch, specs, False, repeat, 0),
           "gradient": timed_fresh(arch, specs, True, repeat, 100)}
    if fd:
        t = time.perf_counter()
        fds = [s.finite_difference_gradient(analysis) for s in specs]
        out["fd"] = time.perf_counter() - t
        worst = 0.0
        for r, g in zip(res, fds):
            # derivatives below 1e-6 of a normalized value are zero for the optimiser (and FD noise)
            scale = max(np.max(np.abs(g)), np.max(np.abs(r.gradient)), 1e-6)
            worst = max(worst, float(np.max(np.abs(r.gradient - g)) / scale))
        out["fd_disagreement"] = worst
    per = []
    x = np.asarray(arch.initial_gains, dtype=float) * 1.0537
    analysis = arch.evaluate(x)
    for s in specs:
        t = time.perf_counter()
        s.evaluate(analysis, gradient=True)
        per.append((time.perf_counter() - t, s.id))
    per.sort(reverse=True)
    out["slowest"] = per[:5]
    return out


def cases(repeat, fd):
    from workbench.design import load_design

    latdir = load_design(ROOT / "designs" / "lctr_hover_latdir.yaml").architecture
    yield measure("LCTR2 hover lat/dir design (designs/lctr_hover_latdir.yaml)", latdir, repeat, fd)
    flex, n = flexible_latdir_architecture()
    yield measure(f"same architecture, {n}-state flexible plant", flex, repeat, fd)


def baseline(rev, repeat, fd):
    """Run this script on the files of revision ``rev`` in a subprocess; its measurements."""
    with tempfile.TemporaryDirectory(prefix="bench_specs_") as tmp:
        paths = ["workbench", "specs", "designs", "models"]
        archive = subprocess.run(["git", "-C", str(HERE.parents[2]), "archive", rev, *paths],
                                 check=True, capture_output=True).stdout
        subprocess.run(["tar", "-x", "-C", tmp], input=archive, check=True)
        # run in the extracted tree (its workbench first on the path); this checkout's tests
        # package (the toy plant and this script) comes after it
        env = dict(os.environ, PYTHONPATH=str(HERE.parents[2]), BENCH_SPECS_ROOT=tmp)
        args = [sys.executable, "-m", "tests.benchmarks.bench_specs", "--json", "--repeat", str(repeat)]
        proc = subprocess.run(args + ([] if fd else ["--no-fd"]), env=env, cwd=tmp, capture_output=True,
                              text=True, check=True)
        return json.loads(proc.stdout.strip().splitlines()[-1])


def report(cur, base=None, rev=""):
    print(f"\n{cur['label']}: {cur['n_specs']} specs, {cur['n_gains']} free gains")
    rows = [("evaluation of the set", "value"), ("evaluation + exact gradient", "gradient")]
    for text, key in rows:
        line = f"  {text:31s} {cur[key] * 1e3:9.1f} ms"
        if base is not None:
            line += f"   (at {rev}: {base[key] * 1e3:8.1f} ms, speed-up {base[key] / cur[key]:5.1f} x)"
        print(line)
    print(f"  gradient / value                {cur['gradient'] / cur['value']:9.2f}")
    if "fd" in cur:
        print(f"  central finite differences      {cur['fd'] * 1e3:9.1f} ms   "
              f"(FD / exact gradient = {cur['fd'] / cur['gradient']:.1f})")
        print(f"  max relative |exact - FD|       {cur['fd_disagreement']:9.2e}")
    print("  slowest specs (value + gradient): " + ", ".join(f"{i} {t * 1e3:.1f} ms" for t, i in cur["slowest"]))


def main(argv=None):
    parser = argparse.ArgumentParser()
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--baseline", default=None, help="git revision to time side by side")
    parser.add_argument("--no-fd", action="store_true", help="skip the finite-difference comparison")
    parser.add_argument("--json", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.json:
        print(json.dumps(list(cases(args.repeat, not args.no_fd))))
        return
    base = baseline(args.baseline, args.repeat, False) if args.baseline else None
    if base is not None:
        print(f"baseline {args.baseline}: workbench imported from {base[0]['module']}")
    for k, cur in enumerate(cases(args.repeat, not args.no_fd)):
        report(cur, None if base is None else base[k], args.baseline)


if __name__ == "__main__":
    main()
