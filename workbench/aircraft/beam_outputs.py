"""What a :class:`~workbench.aircraft.beam.Beam` gives besides its residual: the acceleration
of a point (an accelerometer, Sec. 3.3), the strain at a gauge (Eqns. 3.9-3.14) and the force
and moment on its root (Eqns. 2.134-2.135), each a CasADi function of the nodal state.

Reading of the reference equations
----------------------------------
* Eqn. 2.77 (acceleration of a point): as in the residual, the absolute acceleration of a
  point at a section offset from the exact deformed kinematics (slope terms included),
  ``a = a_root + alpha x R + W x (W x R) + 2 W x (dR/dt)_b + (d2R/dt2)_b``.
* Eqns. 3.9-3.14 (strain at a gauge ``(y_0, z_0)`` from the elastic axis): the Hodges-Dowell
  axial strain ``eps = eps_1 + eps_2 y_0 + eps_3 z_0 + eps_4 y_0^2 + eps_5 y_0 z_0 +
  eps_6 z_0^2`` with ``eps_1 = 0`` (inextensible), ``eps_2 = -k_l``, ``eps_3 = -k_f``,
  ``eps_4 = eps_6 = tau^2 / 2``, ``eps_5 = 0`` (curvatures of
  :func:`~workbench.aircraft.beam_element.section_curvatures`).
* Eqns. 2.134-2.135 (root loads by force summation), stated at :func:`root_load_function`.
"""
from __future__ import annotations

from typing import TYPE_CHECKING, Sequence

import casadi as ca
import numpy as np

from workbench.aircraft.beam_element import (GAUSS_POINTS, GAUSS_WEIGHTS, local_matrices,
                                             section_curvatures, section_mass_points)
from workbench.aircraft.tree import cross

if TYPE_CHECKING:
    from workbench.aircraft.beam import Beam


def point_acceleration(beam: "Beam", station: float, offset: Sequence[float] = (0.0, 0.0, 0.0)
                       ) -> ca.Function:
    """Absolute acceleration of a point on the beam (Sec. 3.3, Eqn. 2.77).

    Parameters
    ----------
    beam : Beam
    station : float
        Spanwise station of the point, m.
    offset : sequence of 3 floats
        Offset of the point (sensor) from the elastic axis in the deformed section frame, m.

    Returns
    -------
    casadi.Function
        ``(q, qdot, qddot, root_motion, rotation_speed, pitch) -> a`` with ``a`` the
        absolute acceleration (m/s^2, beam undeformed frame; an accelerometer reads
        ``a - g``).

    Raises
    ------
    ModelError
        The station is off the beam.
    """
    sym = beam.symbols
    (s, sd, sdd), _ = beam.section_state(station, sym["q"], sym["qdot"], sym["qddot"])
    theta0 = sym["pitch"] + beam.data.at("twist", station)
    _, acceleration, _ = beam.unit_mass(s, sd, sdd, np.asarray(offset, float), station,
                                        theta0, sym["root_motion"], sym["rotation_speed"])
    return ca.Function(f"{beam.name}_acceleration",
                       [sym["q"], sym["qdot"], sym["qddot"], sym["root_motion"],
                        sym["rotation_speed"], sym["pitch"]], [acceleration],
                       ["q", "qdot", "qddot", "root_motion", "rotation_speed", "pitch"],
                       ["acceleration"])


def strain(beam: "Beam", station: float = 0.0, gauge_offset: Sequence[float] = (0.0, 0.0)
           ) -> ca.Function:
    """Axial strain at a gauge (Eqns. 3.9-3.14), by default at the root.

    Parameters
    ----------
    beam : Beam
    station : float
        Spanwise station of the gauge, m (0 = root).
    gauge_offset : sequence of 2 floats
        Chordwise (forward) and normal offsets ``(y_0, z_0)`` of the gauge from the elastic
        axis in the section frame, m.

    Returns
    -------
    casadi.Function
        ``(q, pitch) -> strain`` (dimensionless), ``eps = -y_0 k_lag - z_0 k_flap +
        (y_0^2 + z_0^2) tau^2 / 2``.

    Raises
    ------
    ModelError
        The station is off the beam.
    """
    sym = beam.symbols
    (s, _, _), curvatures = beam.section_state(station, sym["q"])
    y0, z0 = (float(v) for v in gauge_offset)
    theta = sym["pitch"] + beam.data.at("twist", station) + s[4]
    k_flap, k_lag, tau = section_curvatures(curvatures, s[3], ca.cos(theta), ca.sin(theta))
    value = -y0 * k_lag - z0 * k_flap + 0.5 * (y0**2 + z0**2) * tau**2
    return ca.Function(f"{beam.name}_strain", [sym["q"], sym["pitch"]], [value],
                       ["q", "pitch"], ["strain"])


def root_load_function(beam: "Beam") -> ca.Function:
    """Force and moment the beam puts on its root by force summation (Eqns. 2.134-2.135),
    as a function of the nodal state.

    ``F = sum (f_A + f_I)`` and ``M = sum R x (f_A + f_I) + m_A`` about the origin of the
    beam frame (the hub centre for a blade with elastic offset and precone, the root for
    a wing), where ``f_I = -dm (a - g)`` is the d'Alembert load of every mass sample
    point (the section mass with its CG offset and radii of gyration, and the lumped
    masses with theirs: the same points the residual integrates, so mass, first and
    second moments are exact), ``a`` its absolute acceleration from the exact deformed
    kinematics (slope terms included), ``f_A`` the line loads (``f_1..f_3`` at the
    elastic axis, ``m_1`` about the deformed axis ``(1, v_x, w_x)``) weighted by the
    Gauss rule, and the point loads at the beam's load stations (forces at the elastic
    axis, moments as given). At ``q = qdot = qddot = 0`` it is the rigid (undeformed)
    beam's root load, which a rigid wing uses; :meth:`ModalBeam.root_loads
    <workbench.aircraft.modal_beam.ModalBeam.root_loads>` evaluates it at ``q = V xi``.

    Parameters
    ----------
    beam : Beam

    Returns
    -------
    casadi.Function
        ``(q, qdot, qddot, root_motion, point_loads, line_loads, rotation_speed, pitch)
        -> (force, moment)`` with the inputs of the beam's residual (``q`` nodal DOFs, m and
        rad, and their time derivatives; ``root_motion`` the 12-vector
        :data:`~workbench.aircraft.beam.ROOT_MOTION`, m/s^2, rad/s, rad/s^2, m/s^2;
        ``point_loads`` 6 x P, N and N m; ``line_loads`` 4 x G, N/m and N m/m at the beam's
        Gauss stations; ``rotation_speed`` rad/s; ``pitch`` rad) and ``force`` (N),
        ``moment`` (N m about the beam-frame origin), both shape (3,) in the beam
        undeformed frame.
    """
    sym = beam.symbols
    q, qd, qdd = sym["q"], sym["qdot"], sym["qddot"]
    root, rotor, pitch = sym["root_motion"], sym["rotation_speed"], sym["pitch"]
    point_loads, line_loads = sym["point_loads"], sym["line_loads"]
    data, l = beam.data, beam.element_length
    force, moment = ca.SX.zeros(3), ca.SX.zeros(3)
    gravity = root[9:12]

    def add_mass(s, sd, sdd, offset, station, theta0, mass):
        nonlocal force, moment
        _, a, r = beam.unit_mass(s, sd, sdd, offset, station, theta0, root, rotor)
        f = -mass * (a - gravity)
        force += f
        moment += cross(r, f)

    def add_load(s, station, theta0, f, m):
        nonlocal force, moment
        zero = ca.DM.zeros(5)
        _, _, r = beam.unit_mass(s, zero, zero, ca.DM.zeros(3), station, theta0, root, rotor)
        force += f
        moment += cross(r, f) + m

    for element in range(beam.n_elements):
        dofs = beam.element_dofs(element)
        for g, eta in enumerate(GAUSS_POINTS):
            station = float(beam.gauss_stations[element * 8 + g])
            weight = l * GAUSS_WEIGHTS[g]
            kin, _ = local_matrices(eta, l)
            s, sd, sdd = (ca.mtimes(kin, z[dofs]) for z in (q, qd, qdd))
            theta0 = pitch + data.at("twist", station)
            mass, points = section_mass_points(data, station)
            for offset, share in points:
                add_mass(s, sd, sdd, offset, station, theta0, share * mass * weight)
            load = line_loads[:, element * 8 + g]
            axis = ca.vertcat(1.0, s[1], s[3])
            add_load(s, station, theta0, weight * load[0:3], weight * load[3] * axis)
    for lump in data.lumped_masses:
        _, _, s, sd, sdd, theta0, points = beam.lump_motion(lump, q, qd, qdd, pitch)
        for offset, share in points:
            add_mass(s, sd, sdd, offset, lump.station, theta0, share * lump.mass)
    for k, station in enumerate(beam.load_stations):
        element, eta = beam.element_of(station)
        kin, _ = local_matrices(eta, l)
        s = ca.mtimes(kin, q[beam.element_dofs(element)])
        add_load(s, float(station), pitch + data.at("twist", station),
                 point_loads[0:3, k], point_loads[3:6, k])
    return ca.Function(
        f"{beam.name}_root_loads",
        [q, qd, qdd, root, point_loads, line_loads, rotor, pitch], [force, moment],
        ["q", "qdot", "qddot", "root_motion", "point_loads", "line_loads",
         "rotation_speed", "pitch"], ["force", "moment"])
