"""Benchmark: rotor linearization over azimuth by exact AD versus central differences.

Run with ``python tests/benchmarks/bench_rotor.py``. For a 4-blade articulated rotor in
forward flight and a 4-blade hingeless rotor (2 beam modes per blade), trims once, then forms
E = df/dxdot, F = df/dx, G = df/du at every azimuth of one revolution (a) by one call of the
CasADi Jacobian function per azimuth and (b) by central differences of the same residual
function (2 (n_xdot + n_x + n_u) residual calls per azimuth), side by side in one run, and
prints the times, their ratio and the largest relative difference of the matrices.
"""
import math
import time

import numpy as np

from workbench.aircraft.airfoil import analytic_airfoil
from workbench.aircraft.beam import uniform_beam
from workbench.aircraft.rotor import Rotor
from workbench.aircraft.rotor_data import RotorData, uniform_stations


def articulated():
    stations = uniform_stations(8.0, 0.5, 0.0, -0.14, mass_per_length=10.0, root_cutout=1.0)
    return Rotor(RotorData(n_blades=4, radius=8.0, rotation_speed=27.0, stations=stations,
                           airfoils={"default": analytic_airfoil("default", 5.73, 0.008, 0.3)},
                           hinge_offset=0.3, name="articulated"))


def hingeless():
    beam = uniform_beam(7.6, 10.0, 1.6e6, 3.2e7, 1e5, 0.02, n_elements=4, elastic_offset=0.4,
                        name="blade")
    stations = uniform_stations(8.0, 0.5, 0.0, -0.14, root_cutout=1.0)
    return Rotor(RotorData(n_blades=4, radius=8.0, rotation_speed=27.0, stations=stations,
                           airfoils={"default": analytic_airfoil("default", 5.73, 0.008, 0.3)},
                           root="hingeless", beam=beam, n_modes=2, name="hingeless"))


def central(rotor, xd, x, u, psi, step=1e-6):
    args = [xd, x, u]
    blocks = []
    for index in range(3):
        cols = []
        for j in range(args[index].size):
            plus = [a.copy() for a in args]
            minus = [a.copy() for a in args]
            plus[index][j] += step
            minus[index][j] -= step
            cols.append((np.array(rotor.residual(*plus, psi)).ravel()
                         - np.array(rotor.residual(*minus, psi)).ravel()) / (2 * step))
        blocks.append(np.array(cols).T)
    return blocks


def main():
    for rotor in (articulated(), hingeless()):
        trim = rotor.trim(collective=math.radians(9.0), hub=rotor.hub_motion(mu=0.2))
        jac = rotor.jacobians.linearization
        azimuths = 2 * math.pi * np.arange(16) / 16
        orbit = rotor.operating_point(trim, azimuths)
        points = [(orbit.xdot[j], orbit.x[j], orbit.u) for j in range(len(azimuths))]
        jac(*points[0], 0.0)      # warm up (not counted)
        started = time.perf_counter()
        # E = df/dxdot, F = -df/dx, G = -df/du: signed back to the residual's derivatives
        exact = [[sign * np.array(m) for sign, m in zip((1, -1, -1), jac(xd, x, u, psi)[:3])]
                 for (xd, x, u), psi in zip(points, azimuths)]
        t_exact = time.perf_counter() - started
        started = time.perf_counter()
        fd = [central(rotor, xd, x, u, psi) for (xd, x, u), psi in zip(points, azimuths)]
        t_fd = time.perf_counter() - started
        diff = max(np.max(np.abs(a - b)) / max(np.max(np.abs(a)), 1e-300)
                   for ex, cd in zip(exact, fd) for a, b in zip(ex, cd))
        print(f"{rotor.data.name:12s} states {len(rotor.states):3d} inputs "
              f"{len(rotor.inputs):3d}: exact {t_exact * 1e3:8.2f} ms, central differences "
              f"{t_fd * 1e3:9.2f} ms, ratio {t_fd / t_exact:6.1f}x, max rel diff {diff:.1e}")


if __name__ == "__main__":
    main()
