"""Nonlinear time integration of the implicit model from trim with CasADi IDAS (Sec. 3.8).

The residual ``f(xdot, x, u, psi) = 0`` is an implicit ODE. IDAS (variable-order BDF) takes it
in semi-explicit DAE form by making the rates algebraic unknowns: differential states ``x``
with ``x' = z`` and algebraic states ``z`` with ``f(z, x, u, Omega t) = 0``; the mass matrix
``df/dxdot`` is non-singular, so the DAE has index 1. Controls are piecewise constant between
the output times (a time history sampled on the output grid).

Speed (measured on the 63-state LCTR2 from its hover trim, rtol = atol = 1e-6, one 0.01 s
interval): with the algebraic unknowns in IDAS's local error test the step size collapses to
5e-5 s at order 1 (294 steps, 272 error-test failures, 556 Jacobians: 14 s); the rates ``z``
are fixed by ``x`` through ``f = 0`` (index 1), so their error follows from that of ``x`` and
the test is left to the differential states (:data:`IDAS_OPTIONS`, ``suppress_algebraic``):
23 steps, 0.5 s, and 1 s of flight in 351 steps, 3.3 s. Building an integrator (CasADi's
symbolic Jacobian of the 3e5-instruction residual) costs ~10 s, so it is built once: with
constant controls over the whole output grid (one IDAS run, no restart), else once per distinct
interval length with the interval's start time as a parameter.
"""
from __future__ import annotations

from dataclasses import dataclass

import casadi as ca
import numpy as np

from workbench.errors import ModelError

#: IDAS options every integration of an aircraft uses (module docstring: why the algebraic
#: unknowns, the state rates, are left out of the error test).
IDAS_OPTIONS = {"calc_ic": True, "suppress_algebraic": True}


@dataclass(frozen=True)
class SimulationResult:
    """Time history of a simulation.

    Attributes
    ----------
    time : ndarray (nt,)
        s.
    states : ndarray (nt, n)
    outputs : ndarray (nt, p)
    state_names, output_names : tuple of str
    """

    time: np.ndarray
    states: np.ndarray
    outputs: np.ndarray
    state_names: tuple
    output_names: tuple

    def state(self, name: str) -> np.ndarray:
        """History of one state."""
        return self.states[:, self.state_names.index(name)]


def simulate(aircraft, x0, xdot0, times, controls, rtol: float = 1e-10, atol: float = 1e-10
             ) -> SimulationResult:
    """Integrate the nonlinear model with IDAS.

    Parameters
    ----------
    aircraft : Aircraft
    x0, xdot0 : array_like (n,)
        Initial state and rates (e.g. a trim point at azimuth 0).
    times : array_like (nt,)
        Output times, s, starting at 0.
    controls : array_like (m,) or (nt, m)
        Inputs (constant, or held over each interval starting at each output time).
    rtol, atol : float
        IDAS tolerances.

    Returns
    -------
    SimulationResult

    Raises
    ------
    ModelError
        IDAS failure (with the time reached).
    """
    times = np.asarray(times, dtype=float)
    n, m = len(aircraft.states), len(aircraft.inputs)
    constant = np.ndim(controls) == 1
    U = np.broadcast_to(np.asarray(controls, float), (times.size, m)) if constant \
        else np.asarray(controls, float)
    x, z, u, t, t0 = (ca.SX.sym("x", n), ca.SX.sym("z", n), ca.SX.sym("u", m), ca.SX.sym("t"),
                      ca.SX.sym("t0"))
    # one azimuth per rotor speed: psi_k = Omega_k (t0 + t), t0 the interval's start
    residual = aircraft.residual(z, x, u, ca.DM(aircraft.azimuths(1.0)) * (t0 + t))
    dae = {"x": x, "z": z, "p": ca.vertcat(u, t0), "t": t, "ode": z, "alg": residual}
    opts = {**IDAS_OPTIONS, "abstol": atol, "reltol": rtol}
    X, Z = np.empty((times.size, n)), np.empty((times.size, n))
    X[0], Z[0] = np.asarray(x0, float), np.asarray(xdot0, float)
    if constant and times.size > 1:
        integrator = ca.integrator("sim", "idas", dae, 0.0, times[1:] - times[0], opts)
        X[1:], Z[1:] = _run(integrator, X[0], Z[0], np.append(U[0], times[0]), times[0], aircraft)
    else:
        built: dict[float, ca.Function] = {}
        for k in range(times.size - 1):
            # one integrator per interval length (to 1e-12 s): the start time is its parameter
            dt = round(float(times[k + 1] - times[k]), 12)
            if dt not in built:
                built[dt] = ca.integrator("sim", "idas", dae, 0.0, dt, opts)
            X[k + 1], Z[k + 1] = (v[0] for v in _run(built[dt], X[k], Z[k], np.append(U[k], times[k]),
                                                      times[k], aircraft))
    outputs = np.array([np.array(aircraft.output(Z[k], X[k], U[k], aircraft.azimuths(times[k]))).ravel()
                        for k in range(times.size)])
    return SimulationResult(times, X, outputs, aircraft.states, aircraft.outputs)


def _run(integrator, x0, z0, p, start: float, aircraft) -> tuple[np.ndarray, np.ndarray]:
    """One IDAS call: states and rates at its grid, rows by time."""
    try:
        sol = integrator(x0=x0, z0=z0, p=p)
    except RuntimeError as exc:
        raise ModelError(f"IDAS failed after t = {start:g} s ({exc})", aircraft.source) from None
    return np.array(sol["xf"]).T, np.array(sol["zf"]).T
