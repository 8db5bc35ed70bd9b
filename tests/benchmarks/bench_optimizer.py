"""Benchmark: the exact-gradient feasible-SQP optimiser against (a) the same algorithm with
central finite-difference gradients and (b) scipy SLSQP on the epigraph form of each stage.

Run: ``python tests/benchmarks/bench_optimizer.py [DESIGN.yaml ...]`` (default: the lat/dir and
heave designs). Prints, side by side in one run, the wall time, evaluations and final worst value
of every stage for the three, and the time ratios.
"""
from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np
from scipy.optimize import minimize

ROOT = Path(__file__).resolve().parents[2]


def slsqp_stages(design, x0, max_iterations=100):
    """The three stages solved by SLSQP on ``min t s.t. f_i(x) <= t, c_j(x) <= 0`` (exact
    gradients), the same stage logic as ``optimize.stages`` but no feasibility guarantees."""
    types = np.array(design.spec_types)
    gates = [k for k, s in enumerate(design.specs) if getattr(s, "gate", False)]
    evaluate = design.objective_function()
    x = np.asarray(x0, float)
    bounds = list(zip(design.lower, design.upper))
    history = []
    stages = []
    if np.any(evaluate(x)[0][gates] > 0):
        stages.append(("stability", np.array(gates), np.array([], int), False))
    stages += [("hard", np.flatnonzero(types == "hard"), np.array(gates, int), False),
               ("soft", np.flatnonzero(types == "soft"), np.flatnonzero(types == "hard"), False),
               ("summed", np.flatnonzero(types == "summed"),
                np.flatnonzero((types == "hard") | (types == "soft")), True)]
    n_eval = 0
    for name, obj, con, summed in stages:
        if len(obj) == 0:
            continue
        t0 = time.perf_counter()
        start_vals = evaluate(x)[0]
        if not summed and np.all(start_vals[obj] <= 0):
            history.append((name, 0.0, 0, float(start_vals[obj].max())))
            continue
        cbound = np.maximum(start_vals[con], 0.0) if len(con) else np.zeros(0)

        def ev(z):
            nonlocal n_eval
            n_eval += 1
            return evaluate(z[:-1]) if not summed else evaluate(z)

        if summed:
            fun = lambda z: float(ev(z)[0][obj].sum())
            jac = lambda z: ev(z)[1][obj].sum(axis=0)
            cons = [{"type": "ineq", "fun": lambda z: cbound - ev(z)[0][con],
                     "jac": lambda z: -ev(z)[1][con]}] if len(con) else []
            res = minimize(fun, x, jac=jac, bounds=bounds, constraints=cons, method="SLSQP",
                           options={"maxiter": max_iterations})
            x = res.x
            final = float(evaluate(x)[0][obj].sum())
        else:
            z0 = np.append(x, start_vals[obj].max())
            fun = lambda z: z[-1]
            jac = lambda z: np.append(np.zeros(len(x)), 1.0)
            cons = [{"type": "ineq", "fun": lambda z: z[-1] - ev(z)[0][obj],
                     "jac": lambda z: np.hstack([-ev(z)[1][obj], np.ones((len(obj), 1))])}]
            if len(con):
                cons.append({"type": "ineq", "fun": lambda z: cbound - ev(z)[0][con],
                             "jac": lambda z: np.hstack([-ev(z)[1][con], np.zeros((len(con), 1))])})
            res = minimize(fun, z0, jac=jac, bounds=bounds + [(None, None)], constraints=cons,
                           method="SLSQP", options={"maxiter": max_iterations})
            x = np.clip(res.z if hasattr(res, "z") else res.x[:-1], design.lower, design.upper)
            final = float(evaluate(x)[0][obj].max())
        history.append((name, time.perf_counter() - t0, res.nit, final))
    return x, history, n_eval


def run(design_path):
    from workbench.design import load_design
    from workbench.optimize.run import optimize_design

    print(f"\n=== {design_path}")
    rows = []
    for label, fd in (("exact gradients", False), ("finite differences", True)):
        design = load_design(design_path)
        t0 = time.perf_counter()
        res = optimize_design(design, finite_difference=fd)
        wall = time.perf_counter() - t0
        rows.append((label, wall, res))
        detail = "; ".join(f"{s.stage} {s.iterations} it, worst {s.merit_history[-1]:+.4f}" for s in res.stages)
        print(f"{label:20s} {wall:7.2f} s  {sum(s.evaluations for s in res.stages):4d} evaluations  "
              f"success={res.success}  [{detail}]")
    design = load_design(design_path)
    t0 = time.perf_counter()
    x, hist, n_eval = slsqp_stages(design, design.initial_gains)
    wall_slsqp = time.perf_counter() - t0
    vals = design.evaluate(x).values
    types = np.array(design.spec_types)
    ok = bool(np.all(vals[(types == "hard") | (types == "soft")] <= 0))
    detail = "; ".join(f"{n} {it} it, worst {v:+.4f}" for n, _, it, v in hist)
    print(f"{'scipy SLSQP epigraph':20s} {wall_slsqp:7.2f} s  {n_eval:4d} calls        success={ok}  [{detail}]")
    exact, fd = rows[0][1], rows[1][1]
    print(f"ratio finite-difference / exact wall time: {fd / exact:.1f}x;  SLSQP / exact: {wall_slsqp / exact:.1f}x")


def main():
    paths = sys.argv[1:] or [str(ROOT / "designs" / "lctr_hover_latdir.yaml"),
                             str(ROOT / "designs" / "lctr_hover_heave.yaml")]
    for p in paths:
        run(p)


if __name__ == "__main__":
    main()
