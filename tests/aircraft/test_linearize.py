"""Exact E, F, G and output Jacobians against central finite differences of the residual."""
from pathlib import Path

import numpy as np
import pytest

from workbench.aircraft.aircraft_data import load_aircraft
from workbench.aircraft.jacobians import central_difference_jacobians
from workbench.aircraft.linearize import OperatingPoint, linearize

MODEL = Path(__file__).parents[2] / "models" / "examples" / "tiltrotor_point_force.yaml"


@pytest.fixture(scope="module")
def tiltrotor():
    return load_aircraft(MODEL)


def test_exact_jacobians_match_central_differences(tiltrotor):
    ac = tiltrotor
    rng = np.random.default_rng(3)
    n, m = len(ac.states), len(ac.inputs)
    x = 0.05 * rng.standard_normal(n)
    x[ac.states.index("u")], x[ac.states.index("w")] = 35.0, 3.0  # airflow on the wings
    xdot = 0.1 * rng.standard_normal(n)
    u = 0.3 * rng.standard_normal(m)
    exact = [np.array(M) for M in ac.jacobians.linearization(xdot, x, u, 0.3)]
    fd = central_difference_jacobians(ac, xdot, x, u, 0.3, step=1e-5)
    checked = 0
    for name, A, B in zip(("E", "F", "G", "C'", "C", "D"), exact, fd):
        big = np.abs(A) > 1e-8
        rel = np.abs(A - B)[big] / np.abs(A)[big]
        # entries that are roundoff-dominated in the differences: scale by the row size
        row = np.abs(A).max(axis=1, keepdims=True) * np.ones_like(A)
        ok = (np.abs(A - B) <= 1e-6 * np.abs(A)) | (np.abs(A - B) <= 1e-9 * row)
        assert ok[big].all(), f"{name}: worst relative error {rel.max():.2e}"
        assert np.abs(B[~big]).max(initial=0.0) <= 1e-6 * max(np.abs(A).max(), 1.0)
        checked += int(big.sum())
    assert checked > 500


def test_quasi_static_reduction_of_a_group(tiltrotor):
    ac = tiltrotor
    n = len(ac.states)
    x = np.zeros(n)
    point = OperatingPoint(np.array([0.0]), x[None], np.zeros((1, n)), np.zeros(len(ac.inputs)), {})
    full = linearize(ac, point)
    reduced = linearize(ac, point, reduce=["_wing"])
    assert not any("_wing" in s for s in reduced.states)
    # quasi-static elimination keeps the steady-state response (python-control dcgain-like)
    keep = [s for s in full.states if s in reduced.states]
    idx = full.state_index(keep)
    elim = [i for i in range(full.n_states) if i not in idx]
    A, B = full.A, full.B
    Ared = A[np.ix_(idx, idx)] - A[np.ix_(idx, elim)] @ np.linalg.solve(A[np.ix_(elim, elim)], A[np.ix_(elim, idx)])
    assert np.allclose(reduced.A, Ared, atol=1e-8 * np.abs(Ared).max())
