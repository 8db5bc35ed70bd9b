"""Exact (CasADi AD) vs central-difference linearization of the flexible tiltrotor.

Run: ``python tests/benchmarks/bench_linearize.py``. Both methods evaluate the same residual
and outputs at the same points (E, F, G, C', C, D); the ratio is measured side by side.
"""
import time
from pathlib import Path

import numpy as np

from workbench.aircraft.aircraft_data import load_aircraft
from workbench.aircraft.jacobians import central_difference_jacobians

MODEL = Path(__file__).parents[2] / "models" / "examples" / "tiltrotor_point_force.yaml"


def main(repeats: int = 5) -> None:
    ac = load_aircraft(MODEL)
    n, m = len(ac.states), len(ac.inputs)
    rng = np.random.default_rng(0)
    x = 0.05 * rng.standard_normal(n)
    x[0] = 35.0
    xdot, u = np.zeros(n), np.zeros(m)
    jac = ac.jacobians.linearization
    jac(xdot, x, u, 0.0)  # build once, outside the timing
    t0 = time.perf_counter()
    for _ in range(repeats):
        jac(xdot, x, u, 0.0)
    exact = (time.perf_counter() - t0) / repeats
    t0 = time.perf_counter()
    for _ in range(repeats):
        central_difference_jacobians(ac, xdot, x, u, 0.0)
    fd = (time.perf_counter() - t0) / repeats
    print(f"states {n}, inputs {m}, outputs {len(ac.outputs)}")
    print(f"exact AD jacobians : {exact * 1e3:8.2f} ms per azimuth")
    print(f"central differences: {fd * 1e3:8.2f} ms per azimuth")
    print(f"speed-up           : {fd / exact:8.1f} x")


if __name__ == "__main__":
    main()
