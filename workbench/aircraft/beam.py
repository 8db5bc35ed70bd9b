"""Flexible beam finite element model in CasADi (dissertation Sec. 2.5).

A :class:`Beam` is an Euler-Bernoulli beam with coupled flap (beamwise, ``w``), lag (chordwise,
``v``) bending and torsion (``phi``), built symbolically once from station data. Its residual

    r(q, qdot, qddot, root_motion, point_loads, line_loads, rotation_speed, pitch) = 0

is the Galerkin weighted residual of Eqn. 2.66 (inertial + structural - external nodal loads),
so that ``dr/dqddot`` is the mass matrix and ``dr/dq`` the stiffness matrix, both taken by
exact CasADi AD rather than by the central differences of Sec. 3.2.1.

The beam's pieces: the element's shape functions, quadrature and section mass points are
:mod:`workbench.aircraft.beam_element`; its in-vacuo modes (:meth:`Beam.modes`) are solved in
:mod:`workbench.aircraft.beam_modes`; point accelerations, strains and root loads
(:meth:`Beam.point_acceleration`, :meth:`Beam.strain`, :meth:`Beam.root_load_function`) are built
in :mod:`workbench.aircraft.beam_outputs`; :class:`~workbench.aircraft.modal_beam.ModalBeam`
keeps a few modes (Sec. 3.2) for the aircraft.

Reading of the reference equations
----------------------------------
The dissertation text is an OCR of a scanned PDF; the equations below are rebuilt from context,
dimensions and limiting cases.

* Frames (Sec. 2.1.3.1): beam undeformed frame ``n^b``: axis 1 outboard along the elastic axis,
  axis 2 chordwise forward (lead), axis 3 normal (flap, up). Displacements ``v`` along 2, ``w``
  along 3, elastic twist ``phi`` about 1. The section (deformed) frame is rotated by the total
  pitch ``theta = theta_G + twist(x) + phi``.
* DOFs (Sec. 2.5.5.1, Fig. 2.9): per node ``(v, v_x, w, w_x, phi)``, plus one mid-element torsion
  node per element: ``6 N + 5`` for ``N`` elements. Global index of node ``i`` is ``6 i`` (its
  five DOFs in that order) and of the mid node of element ``e`` is ``6 e + 5``.
* Eqn. 2.37 (position of a point relative to the hub; elastic offset ``e``, precone ``beta_p``):
  ``R = [e cos beta_p + x + S_11 r_1 + S_21 y_0 + S_31 z_0] n_1 + [v + S_12 r_1 + S_22 y_0 +
  S_32 z_0] n_2 + [w - e sin beta_p + S_13 r_1 + S_23 y_0 + S_33 z_0] n_3`` with the section
  offsets ``(r_1, y_0, z_0)`` in the deformed frame and ``S`` the small-angle deformed-to-
  undeformed rotation of Hodges & Dowell (Ref. 83): rows ``e_1 = (1, v_x, w_x)``,
  ``e_2 = (-(v_x cos theta + w_x sin theta), cos theta, sin theta)``,
  ``e_3 = (v_x sin theta - w_x cos theta, -sin theta, cos theta)``. There is no axial DOF
  (Sec. 2.5.10), so the elastic axis is inextensible and ``u = 0``.
* Eqns. 2.52-2.54 and 2.77-2.80 (inertial loads): the absolute acceleration of a point is
  ``a = a_root + alpha x R + W x (W x R) + 2 W x (dR/dt)_b + (d2R/dt2)_b`` with
  ``W = omega + Omega n_shaft`` the total angular velocity of the beam frame and
  ``n_shaft = (sin beta_p, 0, cos beta_p)`` the rotor shaft in the preconed frame. The
  inertial load of a mass element is ``f_I = -dm (a - g)`` (Eqn. 2.78), its moment about the
  elastic axis ``-dm (r x a)`` (Eqn. 2.79); both are projected on the virtual displacements,
  ``r_I = integral dm (a - g) . dR/dq``. Section and lumped masses are integrated exactly by
  the sample points of :func:`~workbench.aircraft.beam_element.sample_points` (Eqns. 2.79-2.80
  with radii of gyration).
* Eqns. 2.81-2.90 (structural moments, semi-implicit form) are the partial derivatives of the
  strain energy density
  ``U' = 1/2 [EI_flap k_f^2 + EI_lag k_l^2 + GJ tau^2]`` with the curvatures ``k_f``, ``k_l``
  and twist rate ``tau`` of :func:`~workbench.aircraft.beam_element.section_curvatures`:
  ``M_flap = dU'/dw_xx``, ``M_lag = dU'/dv_xx``, ``M_t1 = dU'/dphi_x`` and
  ``M_t0 = dU'/dphi = (EI_lag - EI_flap) k_f k_l``
  ``= (EI_lag - EI_flap) [1/2 sin 2 theta (w_xx^2 - v_xx^2) + cos 2 theta v_xx w_xx]``, which
  is Eqn. 2.85 with ``EI_2 = EI_flap``, ``EI_3 = EI_lag``; expanding ``theta = theta_G + phi``
  to first order in ``phi`` gives Eqns. 2.86 and 2.88. Each moment is weighted by the shape
  function derivative its subscript names (``M_flap`` by ``H_w,xx``, ``M_t1`` by ``H_phi,x``,
  ``M_t0`` by ``H_phi``), i.e. integrated by parts that many times.
* Eqns. 2.116-2.118 (point loads at any station): ``F_v,w H_v,w(x_p)`` for forces,
  ``M_3 H_v,x(x_p)`` and ``-M_2 H_w,x(x_p)`` for bending moments (a positive moment about
  axis 2 lowers the slope ``w_x``), ``M_1 H_phi(x_p)`` for torsion.
* Sec. 2.5.10 (tension): ``T(x) = integral_x^L f_1 ds + sum of concentrated axial loads
  outboard`` (from the tip inward) outboard of the connection node, and
  ``T(x) = -integral_0^x f_1 ds - ...`` inboard of it (a nacelle hung at its middle); ``f_1`` is
  the axial inertial plus external load per length. It enters as
  ``integral T (v_x dv_x + w_x dw_x) dx``. For a uniform rotating beam without offset this is
  ``T = m Omega^2 (L^2 - x^2) / 2``.

Limits of this first version (documented so later issues know): the rates of the pitch input
and the kinematic bending-torsion coupling of a pretwisted beam (``theta_x`` terms) are
neglected; by default the rotary inertia of the distributed section in bending is neglected
(classical Euler-Bernoulli, ``section_rotary_inertia=False``), lumped bodies always keep theirs.
"""
from __future__ import annotations

import time
from pathlib import Path
from typing import Sequence

import casadi as ca
import numpy as np

from workbench.aircraft import beam_modes, beam_outputs
from workbench.aircraft.beam_data import BeamData, load_beam_data, uniform_beam_data
from workbench.aircraft.beam_element import (GAUSS_POINTS, GAUSS_WEIGHTS, INBOARD_INTEGRAL,
                                             OUTBOARD_INTEGRAL, local_matrices, sample_points,
                                             section_curvatures, section_mass_points)
from workbench.aircraft.beam_modes import BeamModes
from workbench.aircraft.tree import cross
from workbench.errors import ModelError

#: Root motion vector layout (12 entries, all in the beam undeformed frame).
ROOT_MOTION = ("a_1", "a_2", "a_3", "omega_1", "omega_2", "omega_3",
               "alpha_1", "alpha_2", "alpha_3", "g_1", "g_2", "g_3")
#: Point load layout per load station (beam undeformed frame).
POINT_LOAD = ("F_1", "F_2", "F_3", "M_1", "M_2", "M_3")
#: Line load layout per Gauss point (per unit length).
LINE_LOAD = ("f_1", "f_2", "f_3", "m_1")
#: Names of the five DOFs at a node, in order.
NODE_DOFS = ("v", "v_x", "w", "w_x", "phi")


class Beam:
    """Coupled flap/lag/torsion Euler-Bernoulli beam finite element model (Sec. 2.5).

    Parameters
    ----------
    data : BeamData
        Section properties at stations and lumped masses.
    n_elements : int
        Number of equal finite elements (>= 1); the model has ``6 n_elements + 5`` DOFs.
    elastic_offset : float
        Distance from the rotation axis (hub) to the start of the elastic beam, m (Sec. 2.5.1).
    precone : float
        Precone angle, rad (Sec. 2.5.1).
    connection_node : int
        Node at which the beam is connected to its parent body (0 = root). Tension is
        integrated from both free ends towards it (Sec. 2.5.10); it is also the default node
        of the boundary condition in :meth:`modes`.
    load_stations : sequence of float
        Stations, m, at which point forces and moments can be applied (the ``point_loads``
        input has one column per station, Eqns. 2.116-2.118).
    section_rotary_inertia : bool
        Keep the rotary inertia of the distributed section in bending (Rayleigh beam). Off by
        default: classical Euler-Bernoulli.
    name : str
        Name used in messages and CasADi function names.

    Attributes
    ----------
    residual : casadi.Function
        ``(q, qdot, qddot, root_motion, point_loads, line_loads, rotation_speed, pitch) -> r``
        with ``q`` the nodal DOFs (m, rad), ``root_motion`` the 12-vector :data:`ROOT_MOTION`
        (root acceleration m/s^2, angular velocity rad/s without the rotation speed, angular
        acceleration rad/s^2, gravity m/s^2; beam undeformed frame), ``point_loads`` 6 x P
        (N, N m), ``line_loads`` 4 x G per unit length at :attr:`gauss_stations` (N/m, N m/m),
        ``rotation_speed`` rad/s about the shaft and ``pitch`` rad; ``r`` in N, N m.
    n_dof : int
        Number of nodal DOFs.
    nodes : ndarray
        Node stations, m.
    gauss_stations : ndarray
        Quadrature stations (8 per element), m, the columns of ``line_loads``.
    symbols : dict of str to casadi.SX
        The symbolic inputs of :attr:`residual` by name (``q``, ``qdot``, ``qddot``,
        ``root_motion``, ``point_loads``, ``line_loads``, ``rotation_speed``, ``pitch``), for
        building other functions of the same state (outputs, the modal residual).
    unit_mass : casadi.Function
        ``(s, sd, sdd, offset, x, theta0, root_motion, Omega) -> (f, a, R)``: for a unit mass
        at section ``offset`` (m, deformed section frame) of station ``x`` (m) with section
        state ``s = (v, v_x, w, w_x, phi)`` and its rates, section pitch ``theta0`` (rad) and
        rotation speed ``Omega`` (rad/s): the generalised inertial force on ``s`` (Eqn. 2.78
        projected, N per kg), the absolute acceleration ``a`` (m/s^2, Eqn. 2.77) and the
        position ``R`` (m, Eqn. 2.37), with the exact deformed kinematics.

    Raises
    ------
    ModelError
        A connection node that does not exist, a load station off the beam, a bad element count.
    """

    def __init__(self, data: BeamData, n_elements: int = 4, elastic_offset: float = 0.0,
                 precone: float = 0.0, connection_node: int = 0,
                 load_stations: Sequence[float] = (), section_rotary_inertia: bool = False,
                 name: str = "beam"):
        if isinstance(n_elements, bool) or not isinstance(n_elements, (int, np.integer)) \
                or n_elements < 1:
            raise ModelError(f"n_elements must be an integer >= 1, got {n_elements!r}",
                             f"{name}: field n_elements")
        self.name = name
        self.data = data
        self.n_elements = int(n_elements)
        self.n_dof = 6 * self.n_elements + 5
        self.elastic_offset = float(elastic_offset)
        self.precone = float(precone)
        self.connection_node = self.check_node(connection_node, "connection_node")
        self.section_rotary_inertia = bool(section_rotary_inertia)
        self.length = data.length
        self.element_length = self.length / self.n_elements
        self.nodes = np.linspace(0.0, self.length, self.n_elements + 1)
        self.gauss_stations = (self.nodes[:-1, None]
                               + self.element_length * GAUSS_POINTS[None, :]).ravel()
        self.load_stations = np.asarray(load_stations, dtype=float).reshape(-1)
        for k, station in enumerate(self.load_stations):
            if not (0.0 <= station <= self.length):
                raise ModelError(f"load station {station:g} is off the beam (0 to "
                                 f"{self.length:g})", f"{name}: field load_stations[{k}]")
        started = time.perf_counter()
        self._build()
        self.build_seconds = time.perf_counter() - started
        self._matrix_function: ca.Function | None = None
        self._root_load_function: ca.Function | None = None

    # -- construction --------------------------------------------------------------------------

    @classmethod
    def from_yaml(cls, path: str | Path, **overrides) -> "Beam":
        """Build a beam from a YAML file (see :mod:`workbench.aircraft.beam_data`).

        Keyword arguments override the file's beam options (``n_elements``, ...).
        """
        data, options = load_beam_data(path)
        options.update(overrides)
        return cls(data, name=Path(path).stem, **options)

    def check_node(self, node, field: str) -> int:
        """``node`` as an int if it is a node of this beam (0..n_elements).

        Raises
        ------
        ModelError
            Not an integer node of the beam; the message names ``field``.
        """
        if isinstance(node, bool) or not isinstance(node, (int, np.integer)) \
                or not 0 <= node <= self.n_elements:
            raise ModelError(f"{field} {node!r} does not exist (nodes 0..{self.n_elements} for "
                             f"{self.n_elements} elements)", f"{self.name}: field {field}")
        return int(node)

    def lump_motion(self, lump, q, qd, qdd, pitch):
        """Where a lumped mass sits and how its section moves.

        Parameters
        ----------
        lump : LumpedMass
        q, qd, qdd : casadi.SX, shape (n_dof,)
            Nodal DOFs (m, rad) and their first and second time derivatives.
        pitch : casadi.SX
            Pitch angle theta_G, rad.

        Returns
        -------
        tuple
            ``(element, kin, s, sd, sdd, theta0, points)``: the element holding the lump and
            its shape matrix there (:func:`~workbench.aircraft.beam_element.local_matrices`),
            the interpolated section DOFs and their rates, the section pitch (rad) and the
            lump's mass sample points (offsets m, fractions;
            :func:`~workbench.aircraft.beam_element.sample_points`).
        """
        element, eta = self.element_of(lump.station)
        dofs = self.element_dofs(element)
        kin, _ = local_matrices(eta, self.element_length)
        s, sd, sdd = (ca.mtimes(kin, z[dofs]) for z in (q, qd, qdd))
        theta0 = pitch + self.data.at("twist", lump.station)
        points = sample_points(np.asarray(lump.offset, float),
                               np.maximum(lump.second_moments(), 0.0))
        return element, kin, s, sd, sdd, theta0, points

    def element_of(self, station: float) -> tuple[int, float]:
        """Element index and local coordinate ``eta`` (0..1) of a station (m)."""
        element = min(int(station / self.element_length), self.n_elements - 1)
        return element, station / self.element_length - element

    def element_dofs(self, element: int) -> np.ndarray:
        """Global indices of the 11 DOFs of ``element`` (order of Eqn. 2.72)."""
        return 6 * element + np.arange(11)

    def _point_function(self, slope_terms: bool) -> ca.Function:
        """Kinematics and generalised inertial force of a unit mass at a section offset."""
        s, sd, sdd = ca.SX.sym("s", 5), ca.SX.sym("sd", 5), ca.SX.sym("sdd", 5)
        offset = ca.SX.sym("offset", 3)
        x, theta0 = ca.SX.sym("x"), ca.SX.sym("theta0")
        root, omega_rotor = ca.SX.sym("root", 12), ca.SX.sym("Omega")
        v, v_x, w, w_x, phi = (s[i] for i in range(5))
        theta = theta0 + phi
        c, sn = ca.cos(theta), ca.sin(theta)
        if slope_terms:
            e1 = ca.vertcat(1.0, v_x, w_x)
            e2 = ca.vertcat(-(v_x * c + w_x * sn), c, sn)
            e3 = ca.vertcat(v_x * sn - w_x * c, -sn, c)
        else:
            e1, e2, e3 = ca.vertcat(1.0, 0.0, 0.0), ca.vertcat(0.0, c, sn), ca.vertcat(0.0, -sn, c)
        e, bp = self.elastic_offset, self.precone
        position = (ca.vertcat(e * np.cos(bp) + x, v, w - e * np.sin(bp))
                    + offset[0] * e1 + offset[1] * e2 + offset[2] * e3)
        jac = ca.jacobian(position, s)
        velocity = ca.mtimes(jac, sd)
        acceleration_rel = ca.mtimes(jac, sdd) + ca.mtimes(ca.jacobian(velocity, s), sd)
        a_root, omega, alpha, gravity = root[0:3], root[3:6], root[6:9], root[9:12]
        spin = omega + omega_rotor * ca.DM([np.sin(bp), 0.0, np.cos(bp)])
        acceleration = (a_root + cross(alpha, position) + cross(spin, cross(spin, position))
                        + 2 * cross(spin, velocity) + acceleration_rel)
        force = ca.mtimes(jac.T, acceleration - gravity)
        return ca.Function("unit_mass", [s, sd, sdd, offset, x, theta0, root, omega_rotor],
                           [force, acceleration, position])

    def _build(self) -> None:
        data, n, l = self.data, self.n_dof, self.element_length
        q, qd, qdd = ca.SX.sym("q", n), ca.SX.sym("qdot", n), ca.SX.sym("qddot", n)
        root = ca.SX.sym("root_motion", 12)
        n_points, n_gauss = self.load_stations.size, self.gauss_stations.size
        point_loads = ca.SX.sym("point_loads", 6, n_points)
        line_loads = ca.SX.sym("line_loads", 4, n_gauss)
        rotor, pitch = ca.SX.sym("rotation_speed"), ca.SX.sym("pitch")
        self.unit_mass = self._point_function(slope_terms=True)
        section_mass = self._point_function(slope_terms=self.section_rotary_inertia)
        residual = [ca.SX.zeros(11, 1) for _ in range(self.n_elements)]
        axial = []          # axial load per length at each Gauss point, per element
        for element in range(self.n_elements):
            dofs = self.element_dofs(element)
            y, yd, ydd = q[dofs], qd[dofs], qdd[dofs]
            element_axial = []
            for g, eta in enumerate(GAUSS_POINTS):
                station = self.gauss_stations[element * 8 + g]
                weight = l * GAUSS_WEIGHTS[g]
                kin, curv = local_matrices(eta, l)
                s, sd, sdd = ca.mtimes(kin, y), ca.mtimes(kin, yd), ca.mtimes(kin, ydd)
                theta0 = pitch + data.at("twist", station)
                mass, points = section_mass_points(data, station)
                force = ca.SX.zeros(5, 1)
                f_axial = line_loads[0, element * 8 + g]
                for offset, share in points:
                    f, a, _ = section_mass(s, sd, sdd, offset, station, theta0, root, rotor)
                    force += share * mass * f
                    f_axial -= share * mass * (a[0] - root[9])
                element_axial.append(f_axial)
                # Line loads are external: subtract their virtual work (Eqns. 2.73-2.76).
                load = line_loads[:, element * 8 + g]
                force -= ca.vertcat(load[1], 0.0, load[2], 0.0, load[3])
                bending, torsion = self._structural(s, ca.mtimes(curv, y), theta0, station)
                residual[element] += weight * (ca.mtimes(kin.T, force + torsion)
                                               + ca.mtimes(curv.T, bending))
            axial.append(element_axial)
        concentrated = []   # (station, axial force) of lumped masses and point loads
        for lump in data.lumped_masses:
            element, kin, s, sd, sdd, theta0, points = self.lump_motion(lump, q, qd, qdd,
                                                                        pitch)
            force, f_axial = ca.SX.zeros(5, 1), 0.0
            for offset, share in points:
                f, a, _ = self.unit_mass(s, sd, sdd, offset, lump.station, theta0, root, rotor)
                force += share * lump.mass * f
                f_axial -= share * lump.mass * (a[0] - root[9])
            residual[element] += ca.mtimes(kin.T, force)
            concentrated.append((lump.station, f_axial))
        for k, station in enumerate(self.load_stations):
            element, eta = self.element_of(station)
            kin, _ = local_matrices(eta, l)
            load = point_loads[:, k]
            generalized = ca.vertcat(load[1], load[5], load[2], -load[4], load[3])
            residual[element] -= ca.mtimes(kin.T, generalized)
            concentrated.append((station, load[0]))
        self._add_tension(residual, axial, concentrated, q)
        total = ca.SX.zeros(n, 1)
        for element in range(self.n_elements):
            dofs = self.element_dofs(element)
            total[dofs] += residual[element]
        self.residual = ca.Function(
            f"{self.name}_residual",
            [q, qd, qdd, root, point_loads, line_loads, rotor, pitch], [total],
            ["q", "qdot", "qddot", "root_motion", "point_loads", "line_loads",
             "rotation_speed", "pitch"], ["residual"])
        self.symbols = dict(q=q, qdot=qd, qddot=qdd, root_motion=root, point_loads=point_loads,
                             line_loads=line_loads, rotation_speed=rotor, pitch=pitch)
        self._residual_expr = total

    def _structural(self, s, curvatures, theta0, station):
        """Semi-implicit structural moments (Eqns. 2.84-2.89) at one station.

        Returns the moments weighted by ``(H_v,xx, H_w,xx, H_phi,x)`` and by the
        ``(v, v_x, w, w_x, phi)`` shape functions.
        """
        data = self.data
        ei_flap, ei_lag = data.at("EI_flap", station), data.at("EI_lag", station)
        gj = data.at("GJ", station)
        v_xx = curvatures[0]
        w_x, phi = s[3], s[4]
        theta = theta0 + phi
        c, sn = ca.cos(theta), ca.sin(theta)
        k_flap, k_lag, tau = section_curvatures(curvatures, w_x, c, sn)
        m_flap = ei_flap * k_flap * c + ei_lag * k_lag * sn
        m_lag = -ei_flap * k_flap * sn + ei_lag * k_lag * c + gj * tau * w_x
        m_t1 = gj * tau
        m_t0 = (ei_lag - ei_flap) * k_flap * k_lag
        return (ca.vertcat(m_lag, m_flap, m_t1),
                ca.vertcat(0.0, 0.0, 0.0, gj * tau * v_xx, m_t0))

    def _add_tension(self, residual, axial, concentrated, q) -> None:
        """Centrifugal/axial tension integrated towards the connection node (Sec. 2.5.10)."""
        l, c = self.element_length, self.connection_node
        totals = [l * sum(GAUSS_WEIGHTS[j] * axial[e][j] for j in range(8))
                  for e in range(self.n_elements)]
        for element in range(self.n_elements):
            dofs = self.element_dofs(element)
            y = q[dofs]
            for g, eta in enumerate(GAUSS_POINTS):
                station = self.gauss_stations[element * 8 + g]
                if element >= c:   # outboard of the connection: from the tip inward
                    tension = sum(totals[element + 1:], ca.SX(0)) + l * sum(
                        OUTBOARD_INTEGRAL[g, j] * axial[element][j] for j in range(8))
                    tension += sum((f for x, f in concentrated if x > station), ca.SX(0))
                else:              # inboard of it: from the free root end outward
                    tension = -(sum(totals[:element], ca.SX(0)) + l * sum(
                        INBOARD_INTEGRAL[g, j] * axial[element][j] for j in range(8)))
                    tension -= sum((f for x, f in concentrated if x < station), ca.SX(0))
                kin, _ = local_matrices(eta, l)
                slope_v, slope_w = ca.mtimes(kin[1:2], y), ca.mtimes(kin[3:4], y)
                residual[element] += l * GAUSS_WEIGHTS[g] * tension * (
                    ca.DM(kin[1]) * slope_v + ca.DM(kin[3]) * slope_w)

    # -- linear matrices -----------------------------------------------------------------------

    def _matrices(self) -> ca.Function:
        if self._matrix_function is None:
            sym = self.symbols
            r = self._residual_expr
            self._matrix_function = ca.Function(
                f"{self.name}_matrices",
                [sym["q"], sym["qdot"], sym["qddot"], sym["root_motion"], sym["point_loads"],
                 sym["line_loads"], sym["rotation_speed"], sym["pitch"]],
                [ca.jacobian(r, sym["qddot"]), ca.jacobian(r, sym["qdot"]),
                 ca.jacobian(r, sym["q"])])
        return self._matrix_function

    def linear_matrices(self, rotation_speed: float = 0.0, q: np.ndarray | None = None,
                        pitch: float = 0.0, root_motion: np.ndarray | None = None
                        ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Mass, damping (gyroscopic) and stiffness matrices by exact AD of the residual.

        Parameters
        ----------
        rotation_speed : float
            Rotation speed, rad/s.
        q : ndarray, optional
            Nodal displacements to linearise about (default: undeformed), m and rad.
        pitch : float
            Pitch angle theta_G, rad.
        root_motion : ndarray, optional
            12-vector :data:`ROOT_MOTION` (default: at rest, no gravity).

        Returns
        -------
        M, C, K : ndarray, shape (n_dof, n_dof)
            ``dr/dqddot`` (kg, kg m, kg m^2), ``dr/dqdot`` and ``dr/dq`` (N/m, N, N m).
        """
        n = self.n_dof
        zeros = np.zeros(n)
        out = self._matrices()(zeros if q is None else np.asarray(q, float), zeros, zeros,
                               np.zeros(12) if root_motion is None else root_motion,
                               np.zeros((6, self.load_stations.size)),
                               np.zeros((4, self.gauss_stations.size)), rotation_speed, pitch)
        return tuple(np.array(m) for m in out)

    def mass_matrix(self, **kwargs) -> np.ndarray:
        """Mass matrix ``dr/dqddot`` by exact AD (kg, kg m, kg m^2); see :meth:`linear_matrices`."""
        return self.linear_matrices(**kwargs)[0]

    def stiffness_matrix(self, rotation_speed: float = 0.0, **kwargs) -> np.ndarray:
        """Stiffness matrix ``dr/dq`` at ``rotation_speed`` (rad/s) by exact AD (N/m, N, N m)."""
        return self.linear_matrices(rotation_speed=rotation_speed, **kwargs)[2]

    # -- modes ---------------------------------------------------------------------------------

    def constrained_dofs(self, boundary: str = "cantilever", node: int | None = None) -> np.ndarray:
        """Global DOFs removed by a boundary condition (``"cantilever"``, ``"pinned"``,
        ``"free"`` at ``node``, default the connection node); see
        :func:`workbench.aircraft.beam_modes.constrained_dofs`."""
        return beam_modes.constrained_dofs(self, boundary, node)

    def modes(self, rotation_speed: float = 0.0, boundary: str = "cantilever",
              n_modes: int = 6, node: int | None = None, pitch: float = 0.0) -> BeamModes:
        """In-vacuo modes: ``(K - omega^2 M) v = 0`` on the unconstrained DOFs (Eqn. 3.2).

        Rotation speed in rad/s, pitch in rad; ``boundary`` at ``node`` (default the
        connection node); the ``n_modes`` lowest. See
        :func:`workbench.aircraft.beam_modes.beam_modes` for the parameters and errors.

        Returns
        -------
        BeamModes
            Frequencies in rad/s, mass-normalised shapes and dominant-motion labels.
        """
        return beam_modes.beam_modes(self, rotation_speed, boundary, n_modes, node, pitch)

    def dof_names(self) -> tuple[str, ...]:
        """Names of the nodal DOFs, e.g. ``"w_x@2"`` (slope at node 2), ``"phi@m1"`` (mid 1)."""
        names = []
        for node in range(self.n_elements + 1):
            names += [f"{dof}@{node}" for dof in NODE_DOFS]
            if node < self.n_elements:
                names.append(f"phi@m{node}")
        return tuple(names)

    # -- outputs -------------------------------------------------------------------------------

    def section_state(self, station: float, q, qd=None, qdd=None):
        """The section state at a station, interpolated from nodal states.

        Parameters
        ----------
        station : float
            Spanwise station, m.
        q, qd, qdd : casadi.SX, shape (n_dof,)
            Nodal DOFs (m, rad) and, optionally, their first and second time derivatives.

        Returns
        -------
        states : list of casadi.SX or None
            ``(v, v_x, w, w_x, phi)`` from each of ``q, qd, qdd`` (None where not given).
        curvatures : casadi.SX, shape (3,)
            ``(v_xx, w_xx, phi_x)`` from ``q``, 1/m.

        Raises
        ------
        ModelError
            The station is off the beam.
        """
        if not 0.0 <= station <= self.length:
            raise ModelError(f"station {station:g} is off the beam (0 to {self.length:g})",
                             f"{self.name}: station")
        element, eta = self.element_of(station)
        dofs = self.element_dofs(element)
        kin, curv = local_matrices(eta, self.element_length)
        states = [ca.mtimes(kin, z[dofs]) if z is not None else None for z in (q, qd, qdd)]
        return states, ca.mtimes(curv, q[dofs])

    def point_acceleration(self, station: float, offset: Sequence[float] = (0.0, 0.0, 0.0)
                           ) -> ca.Function:
        """Absolute acceleration of a point at ``station`` (m) and section ``offset`` (m)
        (Sec. 3.3, Eqn. 2.77): ``(q, qdot, qddot, root_motion, rotation_speed, pitch) -> a``
        (m/s^2, beam undeformed frame); see
        :func:`workbench.aircraft.beam_outputs.point_acceleration`."""
        return beam_outputs.point_acceleration(self, station, offset)

    def strain(self, station: float = 0.0, gauge_offset: Sequence[float] = (0.0, 0.0)
               ) -> ca.Function:
        """Axial strain at a gauge at ``station`` (m) and offset ``(y_0, z_0)`` (m) (Eqns.
        3.9-3.14): ``(q, pitch) -> strain``; see :func:`workbench.aircraft.beam_outputs.strain`."""
        return beam_outputs.strain(self, station, gauge_offset)

    def root_load_function(self) -> ca.Function:
        """Force (N) and moment (N m) on the root by force summation (Eqns. 2.134-2.135) as a
        function of the nodal state and the residual's other inputs; built on the first call
        and kept. See :func:`workbench.aircraft.beam_outputs.root_load_function`."""
        if self._root_load_function is None:
            self._root_load_function = beam_outputs.root_load_function(self)
        return self._root_load_function


def uniform_beam(length: float, mass_per_length: float, EI_flap: float, EI_lag: float,
                 GJ: float, polar_inertia_per_length: float, n_elements: int = 4,
                 **options) -> Beam:
    """A uniform beam (convenience for tests and data checks).

    Parameters
    ----------
    length : float
        Length, m.
    mass_per_length : float
        kg/m.
    EI_flap, EI_lag, GJ : float
        Flap and lag bending and torsional stiffness, N m^2.
    polar_inertia_per_length : float
        Section polar mass moment of inertia about the elastic axis, kg m.
    n_elements : int
        Number of finite elements.
    **options
        Section options of :class:`BeamData` (``cg_offset``, ``flap_inertia_per_length``,
        ``twist``, ``chord``, ``ac_offset``, ``lumped_masses``) and beam options of
        :class:`Beam` (``elastic_offset``, ``precone``, ``connection_node``,
        ``load_stations``, ``section_rotary_inertia``, ``name``).

    Returns
    -------
    Beam
    """
    beam_keys = ("elastic_offset", "precone", "connection_node", "load_stations",
                 "section_rotary_inertia", "name")
    beam_options = {k: options.pop(k) for k in beam_keys if k in options}
    data = uniform_beam_data(length, mass_per_length, EI_flap, EI_lag, GJ,
                             polar_inertia_per_length, **options)
    return Beam(data, n_elements=n_elements, **beam_options)
