"""Benchmark: the spec set of the full-order (63-state) LCTR2 ACAH design
(``designs/lctr_acah_full.yaml``, 65 specs, 10 free gains) and of the lat/dir Quick start design,
evaluated as the optimiser evaluates them, side by side with a baseline revision in one run.

Measured per design: time of one ``Design.evaluate(x)`` (values only) and of
``Design.evaluate(x, gradient=True)`` (values and exact gradients), each at a gain vector not
seen before (``x0 (1 + 1e-3 k)``) after one warm-up evaluation (the gain-independent caches, the
plant and controller responses on the scan grids, are then warm, as during an optimisation);
best of ``--repeat``, wall-clock and CPU time of the process. With ``--optimize`` also the time of the whole three-stage optimisation
(``optimize_design``, no report), the gist of ``design run`` with the plant cached.

Yardstick: python-control's frequency response (``control.StateSpace.frequency_response``) of
the same closed loop (every external input to every output of :meth:`Architecture.closed_loop`)
on a 400-point grid, 0.01-100 rad/s, the work of one closed-loop scan done the general way;
printed as the ratio of one spec-set evaluation to it.

``--baseline REV`` (default ``b1cbcea``, the code before the batched evaluation) extracts
``workbench/``, ``specs/``, ``designs/``, ``models/`` of that revision with ``git archive`` into a
temporary folder (with this checkout's ``reports/.cache`` plant cache, which is keyed by file
content), runs this script there in a subprocess and prints both timings and their ratio,
measured in the same run on the same machine load. ``--baseline none`` skips it.

Run: ``OPENBLAS_NUM_THREADS=1 python tests/benchmarks/bench_full_order.py [--repeat N]
[--baseline REV] [--optimize]`` (single-threaded BLAS keeps the timings of a loaded 2-core
machine comparable).
"""
from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve()
ROOT = Path(os.environ.get("BENCH_FULL_ORDER_ROOT", HERE.parents[2]))
DESIGNS = ("lctr_acah_full.yaml", "lctr_hover_latdir.yaml")


def timed_fresh(design, gradient, repeat, offset):
    """Best wall and CPU times (s) of one evaluation of every spec at an unseen gain vector (the
    CPU time of this process is the steadier measure on a machine shared with other jobs)."""
    x0 = np.asarray(design.initial_gains, dtype=float)
    best, best_cpu = np.inf, np.inf
    for k in range(repeat):
        x = x0 * (1.0 + 1e-3 * (offset + k + 1))
        t, c = time.perf_counter(), time.process_time()
        design.evaluate(x, gradient=gradient)
        best, best_cpu = min(best, time.perf_counter() - t), min(best_cpu, time.process_time() - c)
    return best, best_cpu


def yardstick(design, repeat):
    """Best time (s) of python-control's frequency response of the closed loop on 400 points."""
    import control

    cl = design.architecture.closed_loop(design.initial_gains)
    sys_ = control.ss(cl.A, cl.B, cl.C, cl.D)
    w = np.geomspace(0.01, 100.0, 400)
    best = np.inf
    for _ in range(repeat):
        t = time.perf_counter()
        sys_.frequency_response(w)
        best = min(best, time.perf_counter() - t)
    return best, cl.n_states, cl.n_inputs, cl.n_outputs


def measure(name, repeat, optimize):
    import workbench
    from workbench.design import load_design

    design = load_design(ROOT / "designs" / name)
    design.evaluate(design.initial_gains, gradient=True)             # warm-up
    out = {"label": name, "n_specs": len(design.specs), "n_gains": len(design.gain_names),
           "module": workbench.__file__}
    out["value"], out["value_cpu"] = timed_fresh(design, False, repeat, 0)
    out["gradient"], out["gradient_cpu"] = timed_fresh(design, True, repeat, 100)
    out["control"], out["n_states"], out["n_inputs"], out["n_outputs"] = yardstick(design, repeat)
    if optimize:
        from workbench.optimize.run import optimize_design

        fresh = load_design(ROOT / "designs" / name)
        t, c = time.perf_counter(), time.process_time()
        optimize_design(fresh)
        out["optimize"], out["optimize_cpu"] = time.perf_counter() - t, time.process_time() - c
    return out


def cases(repeat, optimize):
    return [measure(name, repeat, optimize) for name in DESIGNS]


def baseline(rev, repeat, optimize):
    """Run this script on the files of revision ``rev`` in a subprocess; its measurements."""
    with tempfile.TemporaryDirectory(prefix="bench_full_order_") as tmp:
        paths = ["workbench", "specs", "designs", "models"]
        archive = subprocess.run(["git", "-C", str(HERE.parents[2]), "archive", rev, *paths],
                                 check=True, capture_output=True).stdout
        subprocess.run(["tar", "-x", "-C", tmp], input=archive, check=True)
        cache = HERE.parents[2] / "reports" / ".cache"
        if cache.is_dir():
            shutil.copytree(cache, Path(tmp) / "reports" / ".cache")
        env = dict(os.environ, PYTHONPATH=tmp, BENCH_FULL_ORDER_ROOT=tmp)
        args = [sys.executable, str(HERE), "--json", "--repeat", str(repeat)] + (["--optimize"] if optimize else [])
        proc = subprocess.run(args, env=env, capture_output=True, text=True, check=True, cwd=tmp)
        return json.loads(proc.stdout.strip().splitlines()[-1])


def report(cur, base=None, rev=""):
    print(f"\n{cur['label']}: {cur['n_specs']} specs, {cur['n_gains']} free gains")
    rows = [("evaluation of the set", "value"), ("evaluation + exact gradient", "gradient")]
    if "optimize" in cur:
        rows.append(("optimisation (three stages)", "optimize"))
    for text, key in rows:
        unit, scale = ("s", 1.0) if key == "optimize" else ("ms", 1e3)
        for clock, suffix in (("wall", ""), ("CPU ", "_cpu")):
            k = key + suffix
            line = f"  {text:31s} {clock} {cur[k] * scale:9.1f} {unit}"
            if base is not None:
                line += f"   (at {rev}: {base[k] * scale:8.1f} {unit}, speed-up {base[k] / cur[k]:5.1f} x)"
            print(line)
    print(f"  python-control freqresp of the closed loop ({cur['n_states']} states, {cur['n_outputs']} x "
          f"{cur['n_inputs']}, 400 points): {cur['control'] * 1e3:.1f} ms; evaluation + gradient / it = "
          f"{cur['gradient'] / cur['control']:.2f}" +
          ("" if base is None else f" (at {rev}: {base['gradient'] / base['control']:.2f})"))


def main(argv=None):
    parser = argparse.ArgumentParser()
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--baseline", default="b1cbcea", help="git revision to time side by side ('none': skip)")
    parser.add_argument("--optimize", action="store_true", help="also time the three-stage optimisation")
    parser.add_argument("--json", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.json:
        print(json.dumps(cases(args.repeat, args.optimize)))
        return
    rev = None if args.baseline in (None, "", "none") else args.baseline
    base = baseline(rev, args.repeat, args.optimize) if rev else None
    if base is not None:
        print(f"baseline {rev}: workbench imported from {base[0]['module']}")
    for k, cur in enumerate(cases(args.repeat, args.optimize)):
        report(cur, None if base is None else base[k], rev)


if __name__ == "__main__":
    main()
