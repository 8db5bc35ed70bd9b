"""Flexible beam finite element in CasADi (dissertation Sec. 2.5, 3.2, 3.3).

A :class:`Beam` is an Euler-Bernoulli beam with coupled flap (beamwise, ``w``), lag (chordwise,
``v``) bending and torsion (``phi``), built symbolically once from station data. Its residual

    r(q, qdot, qddot, root_motion, point_loads, line_loads, rotation_speed, pitch) = 0

is the Galerkin weighted residual of Eqn. 2.66 (inertial + structural - external nodal loads),
so that ``dr/dqddot`` is the mass matrix and ``dr/dq`` the stiffness matrix, both taken by
exact CasADi AD rather than by the central differences of Sec. 3.2.1. :class:`ModalBeam` keeps
a few in-vacuo modes (Sec. 3.2) and gives root strains and point accelerations (Sec. 3.3) as
CasADi expressions of the modal state.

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
* Eqn. 2.67 (Hermite cubics, ``eta`` in [0, 1], element length ``l``):
  ``H = [1 - 3 eta^2 + 2 eta^3, l (eta - 2 eta^2 + eta^3), 3 eta^2 - 2 eta^3, l (eta^3 - eta^2)]``
  for ``(u_0, u_0x, u_1, u_1x)``. Eqn. 2.68 (quadratic torsion):
  ``H_phi = [1 - 3 eta + 2 eta^2, 4 eta - 4 eta^2, 2 eta^2 - eta]`` for ``(phi_0, phi_m, phi_1)``.
* Table 2.1: 8-point Gauss-Legendre rule on (-1, 1), mapped to each element (Eqns. 2.74, 2.76).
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
  ``r_I = integral dm (a - g) . dR/dq``. Section and lumped masses are integrated exactly by a
  few sample points reproducing the body's mass, first and second moments (the integrand is
  quadratic in the offsets), which is Eqns. 2.79-2.80 with radii of gyration.
* Eqns. 2.81-2.90 (structural moments, semi-implicit form) are the partial derivatives of the
  strain energy density
  ``U' = 1/2 [EI_flap k_f^2 + EI_lag k_l^2 + GJ tau^2]`` with
  ``k_f = w_xx cos theta - v_xx sin theta``, ``k_l = v_xx cos theta + w_xx sin theta``,
  ``tau = phi_x + v_xx w_x`` (Eqn. 2.84: ``M_t1 = GJ (phi_x + v_xx w_x)``):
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
* Eqns. 3.9-3.14 (strain at a gauge ``(y_0, z_0)`` from the elastic axis): the Hodges-Dowell
  axial strain ``eps = eps_1 + eps_2 y_0 + eps_3 z_0 + eps_4 y_0^2 + eps_5 y_0 z_0 +
  eps_6 z_0^2`` with ``eps_1 = 0`` (inextensible), ``eps_2 = -k_l``, ``eps_3 = -k_f``,
  ``eps_4 = eps_6 = tau^2 / 2``, ``eps_5 = 0``.

Limits of this first version (documented so later issues know): the rates of the pitch input
and the kinematic bending-torsion coupling of a pretwisted beam (``theta_x`` terms) are
neglected; by default the rotary inertia of the distributed section in bending is neglected
(classical Euler-Bernoulli, ``section_rotary_inertia=False``), lumped bodies always keep theirs.
"""
from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path
from typing import Sequence

import casadi as ca
import numpy as np
import scipy.linalg

from workbench.aircraft.beam_data import BeamData, load_beam_data, uniform_beam_data
from workbench.config import note_input
from workbench.errors import ConfigError, ModelError

#: Gauss-Legendre points and weights mapped to (0, 1) (Table 2.1 on (-1, 1)).
_GL_X, _GL_W = np.polynomial.legendre.leggauss(8)
GAUSS_POINTS = 0.5 * (_GL_X + 1.0)
GAUSS_WEIGHTS = 0.5 * _GL_W

#: Root motion vector layout (12 entries, all in the beam undeformed frame).
ROOT_MOTION = ("a_1", "a_2", "a_3", "omega_1", "omega_2", "omega_3",
               "alpha_1", "alpha_2", "alpha_3", "g_1", "g_2", "g_3")
#: Point load layout per load station (beam undeformed frame).
POINT_LOAD = ("F_1", "F_2", "F_3", "M_1", "M_2", "M_3")
#: Line load layout per Gauss point (per unit length).
LINE_LOAD = ("f_1", "f_2", "f_3", "m_1")
#: Names of the five DOFs at a node, in order.
NODE_DOFS = ("v", "v_x", "w", "w_x", "phi")
BOUNDARIES = ("cantilever", "pinned", "free")

# Element DOF order: (v0, v0x, w0, w0x, phi0, phim, v1, v1x, w1, w1x, phi1).
_V = (0, 1, 6, 7)
_W = (2, 3, 8, 9)
_PHI = (4, 5, 10)


def hermite(eta: float, length: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Hermite cubic shape functions of Eqn. 2.67 and their x-derivatives.

    Parameters
    ----------
    eta : float
        Position in the element, 0 at the inboard and 1 at the outboard node.
    length : float
        Element length, m.

    Returns
    -------
    H, H_x, H_xx : ndarray, shape (4,)
        Values, first (1/m) and second (1/m^2) derivatives for ``(u_0, u_0x, u_1, u_1x)``.
    """
    e, l = eta, length
    h = np.array([1 - 3 * e**2 + 2 * e**3, l * (e - 2 * e**2 + e**3), 3 * e**2 - 2 * e**3,
                  l * (e**3 - e**2)])
    h1 = np.array([-6 * e + 6 * e**2, l * (1 - 4 * e + 3 * e**2), 6 * e - 6 * e**2,
                   l * (3 * e**2 - 2 * e)]) / l
    h2 = np.array([-6 + 12 * e, l * (-4 + 6 * e), 6 - 12 * e, l * (6 * e - 2)]) / l**2
    return h, h1, h2


def torsion_shape(eta: float, length: float) -> tuple[np.ndarray, np.ndarray]:
    """Quadratic torsion shape functions of Eqn. 2.68 and their x-derivative (1/m)."""
    e = eta
    h = np.array([1 - 3 * e + 2 * e**2, 4 * e - 4 * e**2, 2 * e**2 - e])
    h1 = np.array([-3 + 4 * e, 4 - 8 * e, 4 * e - 1]) / length
    return h, h1


def _local_matrices(eta: float, length: float) -> tuple[np.ndarray, np.ndarray]:
    """Maps of the 11 element DOFs to ``(v, v_x, w, w_x, phi)`` and ``(v_xx, w_xx, phi_x)``."""
    h, h1, h2 = hermite(eta, length)
    t, t1 = torsion_shape(eta, length)
    kin = np.zeros((5, 11))
    curv = np.zeros((3, 11))
    kin[0, _V], kin[1, _V], kin[2, _W], kin[3, _W] = h, h1, h, h1
    kin[4, _PHI] = t
    curv[0, _V], curv[1, _W], curv[2, _PHI] = h2, h2, t1
    return kin, curv


def _partial_integrals() -> tuple[np.ndarray, np.ndarray]:
    """Weights giving ``integral_{eta_g}^1 f`` and ``integral_0^{eta_g} f`` from f at the points.

    The axial load is interpolated by the degree-7 polynomial through the 8 Gauss points of the
    element (exact for the polynomial loads of linear properties and cubic deflections), then
    integrated exactly.
    """
    n = GAUSS_POINTS.size
    vander = np.vander(GAUSS_POINTS, n, increasing=True)
    coeffs = np.linalg.inv(vander)  # l_j(eta) = sum_k coeffs[k, j] eta^k
    powers = np.arange(1, n + 1)
    antideriv = GAUSS_POINTS[:, None] ** powers[None, :] / powers[None, :]  # (g, k)
    inboard = antideriv @ coeffs
    outboard = (1.0 / powers)[None, :] @ coeffs - inboard
    return outboard, inboard


_OUTBOARD, _INBOARD = _partial_integrals()


def _sample_points(centre: np.ndarray, second_moments: np.ndarray) -> list[tuple[np.ndarray, float]]:
    """Points and mass fractions with the body's first and (diagonal) second moments.

    With ``k`` non-zero central second moments ``J_i`` (per unit mass, m^2), each is
    represented by two points at ``centre +- sqrt(k J_i)`` on axis ``i`` carrying
    ``1 / (2 k)`` of the mass; with none, the whole mass sits at the centre. Mass, first
    moments and the diagonal second moments are reproduced, so any integrand quadratic in the
    offset (the inertial virtual work, Eqns. 2.78-2.80) is integrated exactly.
    """
    active = [i for i in range(3) if second_moments[i] > 0.0]
    if not active:
        return [(np.asarray(centre, float), 1.0)]
    share = 1.0 / (2 * len(active))
    points = []
    for i in active:
        step = np.zeros(3)
        step[i] = np.sqrt(len(active) * second_moments[i])
        points += [(centre + step, share), (centre - step, share)]
    return points


def _section_mass_points(data, station: float) -> tuple[float, list[tuple[np.ndarray, float]]]:
    """Mass per length (kg/m) of the section at ``station`` (m) and its sample points (offsets
    in the section frame, m, and mass fractions) with the section's chordwise CG offset, flap
    inertia and the rest of its polar inertia (chordwise), for the inertial virtual work."""
    mass = data.at("mass_per_length", station)
    cg = data.at("cg_offset", station)
    flap_moment = data.at("flap_inertia_per_length", station) / mass
    chord_moment = data.at("polar_inertia_per_length", station) / mass - flap_moment - cg**2
    return mass, _sample_points(np.array([0.0, cg, 0.0]),
                                np.array([0.0, max(chord_moment, 0.0), flap_moment]))


def _cross(a, b):
    return ca.vertcat(a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                      a[0] * b[1] - a[1] * b[0])


@dataclass(frozen=True)
class BeamModes:
    """In-vacuo modes of a beam.

    Attributes
    ----------
    frequencies : ndarray
        Natural frequencies, rad/s, ascending (a negative value marks a divergent mode,
        ``-sqrt(|lambda|)``).
    shapes : ndarray, shape (n_dof, n_modes)
        Mass-normalised mode shapes over all ``6 N + 5`` nodal DOFs (zero at constrained DOFs).
    labels : tuple of str
        Dominant motion of each mode: ``"flap"``, ``"lag"`` or ``"torsion"`` (or ``"rigid"``
        for a zero-frequency mode of a pinned or free beam, with its motion in brackets).
    fractions : ndarray, shape (n_modes, 3)
        Share of each mode's kinetic energy in flap, lag and torsion DOFs.
    rotation_speed : float
        Rotation speed the modes were computed at, rad/s.
    boundary : str
        Boundary condition used.
    node : int
        Node the boundary condition was applied at.
    """

    frequencies: np.ndarray
    shapes: np.ndarray
    labels: tuple[str, ...]
    fractions: np.ndarray
    rotation_speed: float
    boundary: str
    node: int

    def __len__(self) -> int:
        return len(self.frequencies)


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
        self.connection_node = self._check_node(connection_node, "connection_node")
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

    def _check_node(self, node, field: str) -> int:
        if isinstance(node, bool) or not isinstance(node, (int, np.integer)) \
                or not 0 <= node <= self.n_elements:
            raise ModelError(f"{field} {node!r} does not exist (nodes 0..{self.n_elements} for "
                             f"{self.n_elements} elements)", f"{self.name}: field {field}")
        return int(node)

    def _lump_motion(self, lump, q, qd, qdd, pitch):
        """The element holding a lumped mass and its shape matrix there, the interpolated
        section DOFs and their rates (``s, sd, sdd``), the section pitch (rad) and the lump's
        mass sample points (offsets m, fractions)."""
        element, eta = self.element_of(lump.station)
        dofs = self.element_dofs(element)
        kin, _ = _local_matrices(eta, self.element_length)
        s, sd, sdd = (ca.mtimes(kin, z[dofs]) for z in (q, qd, qdd))
        theta0 = pitch + self.data.at("twist", lump.station)
        points = _sample_points(np.asarray(lump.offset, float),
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
        acceleration = (a_root + _cross(alpha, position) + _cross(spin, _cross(spin, position))
                        + 2 * _cross(spin, velocity) + acceleration_rel)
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
        self._unit_mass = self._point_function(slope_terms=True)
        section_mass = self._point_function(slope_terms=self.section_rotary_inertia)
        residual = [ca.SX.zeros(11, 1) for _ in range(self.n_elements)]
        axial = []          # axial load per length at each Gauss point, per element
        slopes = []         # (kin rows for v_x and w_x, element) for the tension pass
        for element in range(self.n_elements):
            dofs = self.element_dofs(element)
            y, yd, ydd = q[dofs], qd[dofs], qdd[dofs]
            element_axial = []
            for g, eta in enumerate(GAUSS_POINTS):
                station = self.gauss_stations[element * 8 + g]
                weight = l * GAUSS_WEIGHTS[g]
                kin, curv = _local_matrices(eta, l)
                s, sd, sdd = ca.mtimes(kin, y), ca.mtimes(kin, yd), ca.mtimes(kin, ydd)
                theta0 = pitch + data.at("twist", station)
                mass, points = _section_mass_points(data, station)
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
            element, kin, s, sd, sdd, theta0, points = self._lump_motion(lump, q, qd, qdd,
                                                                        pitch)
            force, f_axial = ca.SX.zeros(5, 1), 0.0
            for offset, share in points:
                f, a, _ = self._unit_mass(s, sd, sdd, offset, lump.station, theta0, root, rotor)
                force += share * lump.mass * f
                f_axial -= share * lump.mass * (a[0] - root[9])
            residual[element] += ca.mtimes(kin.T, force)
            concentrated.append((lump.station, f_axial))
        for k, station in enumerate(self.load_stations):
            element, eta = self.element_of(station)
            kin, _ = _local_matrices(eta, l)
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
        self._symbols = dict(q=q, qdot=qd, qddot=qdd, root_motion=root, point_loads=point_loads,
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
        v_xx, w_xx, phi_x = curvatures[0], curvatures[1], curvatures[2]
        w_x, phi = s[3], s[4]
        theta = theta0 + phi
        c, sn = ca.cos(theta), ca.sin(theta)
        k_flap = w_xx * c - v_xx * sn
        k_lag = v_xx * c + w_xx * sn
        tau = phi_x + v_xx * w_x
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
                        _OUTBOARD[g, j] * axial[element][j] for j in range(8))
                    tension += sum((f for x, f in concentrated if x > station), ca.SX(0))
                else:              # inboard of it: from the free root end outward
                    tension = -(sum(totals[:element], ca.SX(0)) + l * sum(
                        _INBOARD[g, j] * axial[element][j] for j in range(8)))
                    tension -= sum((f for x, f in concentrated if x < station), ca.SX(0))
                kin, _ = _local_matrices(eta, l)
                slope_v, slope_w = ca.mtimes(kin[1:2], y), ca.mtimes(kin[3:4], y)
                residual[element] += l * GAUSS_WEIGHTS[g] * tension * (
                    ca.DM(kin[1]) * slope_v + ca.DM(kin[3]) * slope_w)

    # -- linear matrices -----------------------------------------------------------------------

    def _matrices(self) -> ca.Function:
        if self._matrix_function is None:
            sym = self._symbols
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
        """Global DOFs removed by a boundary condition.

        ``"cantilever"`` clamps all five DOFs of ``node``; ``"pinned"`` fixes its displacements
        ``v, w`` and twist ``phi`` but leaves both slopes free (the nacelle's rigid rotation,
        Sec. 2.5.11.2, 3.2.1); ``"free"`` constrains nothing.
        """
        if boundary not in BOUNDARIES:
            raise ModelError(f"unknown boundary {boundary!r} (known: {', '.join(BOUNDARIES)})",
                             f"{self.name}: boundary")
        node = self.connection_node if node is None else self._check_node(node, "node")
        base = 6 * node
        if boundary == "cantilever":
            return base + np.arange(5)
        if boundary == "pinned":
            return base + np.array([0, 2, 4])
        return np.array([], dtype=int)

    def modes(self, rotation_speed: float = 0.0, boundary: str = "cantilever",
              n_modes: int = 6, node: int | None = None, pitch: float = 0.0) -> BeamModes:
        """In-vacuo modes: ``(K - omega^2 M) v = 0`` on the unconstrained DOFs (Eqn. 3.2).

        Parameters
        ----------
        rotation_speed : float
            Rotation speed, rad/s (centrifugal stiffening and softening enter ``K``).
        boundary : {"cantilever", "pinned", "free"}
            Boundary condition at ``node`` (see :meth:`constrained_dofs`).
        n_modes : int
            Number of lowest modes returned.
        node : int, optional
            Node of the boundary condition; default the connection node.
        pitch : float
            Pitch angle theta_G, rad.

        Returns
        -------
        BeamModes
            Frequencies in rad/s, mass-normalised shapes and dominant-motion labels.
        """
        mass, _, stiffness = self.linear_matrices(rotation_speed=rotation_speed, pitch=pitch)
        if not (np.all(np.isfinite(mass)) and np.all(np.isfinite(stiffness))):
            # section properties far beyond any real beam (1e308 N m^2) overflow the matrices
            raise ConfigError("the beam's mass or stiffness matrix overflows: section properties "
                              "or station spacing are outside any physical range",
                              self.data.locate("stations", None) if self.data.locate else
                              f"{self.data.source}: field stations")
        fixed = self.constrained_dofs(boundary, node)
        free = np.setdiff1d(np.arange(self.n_dof), fixed)
        if not 1 <= n_modes <= free.size:
            raise ModelError(f"n_modes must be 1..{free.size}, got {n_modes}",
                             f"{self.name}: n_modes")
        m_ff, k_ff = mass[np.ix_(free, free)], stiffness[np.ix_(free, free)]
        asym = np.abs(k_ff - k_ff.T).max() / max(np.abs(k_ff).max(), 1e-300)
        if asym < 1e-9:
            eigenvalues, vectors = scipy.linalg.eigh(0.5 * (k_ff + k_ff.T), m_ff,
                                                     subset_by_index=(0, n_modes - 1))
        else:
            eigenvalues, vectors = scipy.linalg.eig(k_ff, m_ff)
            order = np.argsort(eigenvalues.real)[:n_modes]
            eigenvalues, vectors = eigenvalues.real[order], vectors.real[:, order]
            vectors /= np.sqrt(np.einsum("ij,ik,kj->j", vectors, m_ff, vectors))
        shapes = np.zeros((self.n_dof, n_modes))
        shapes[free] = vectors
        frequencies = np.sign(eigenvalues) * np.sqrt(np.abs(eigenvalues))
        fractions = self._motion_fractions(mass, shapes)
        scale = np.sqrt(max(eigenvalues.max(), 0.0)) if eigenvalues.size else 0.0
        labels = []
        for freq, frac in zip(frequencies, fractions):
            motion = ("flap", "lag", "torsion")[int(np.argmax(frac))]
            labels.append(f"rigid ({motion})" if abs(freq) <= 1e-6 * max(scale, 1.0) else motion)
        return BeamModes(frequencies, shapes, tuple(labels), fractions, float(rotation_speed),
                         boundary, self.connection_node if node is None else int(node))

    def _motion_fractions(self, mass: np.ndarray, shapes: np.ndarray) -> np.ndarray:
        """Kinetic-energy share of flap (w, w_x), lag (v, v_x) and torsion DOFs of each mode."""
        kind = np.empty(self.n_dof, dtype=int)
        for i in range(self.n_dof):
            local = i % 6
            kind[i] = 2 if local in (4, 5) else (0 if local in (2, 3) else 1)
        fractions = np.zeros((shapes.shape[1], 3))
        for k in range(3):
            sel = kind == k
            block = mass[np.ix_(sel, sel)]
            fractions[:, k] = np.einsum("ij,ik,kj->j", shapes[sel], block, shapes[sel])
        fractions = np.abs(fractions)
        return fractions / np.maximum(fractions.sum(axis=1, keepdims=True), 1e-300)

    def dof_names(self) -> tuple[str, ...]:
        """Names of the nodal DOFs, e.g. ``"w_x@2"`` (slope at node 2), ``"phi@m1"`` (mid 1)."""
        names = []
        for node in range(self.n_elements + 1):
            names += [f"{dof}@{node}" for dof in NODE_DOFS]
            if node < self.n_elements:
                names.append(f"phi@m{node}")
        return tuple(names)

    # -- outputs -------------------------------------------------------------------------------

    def _local_state(self, station: float, q, qd=None, qdd=None):
        if not 0.0 <= station <= self.length:
            raise ModelError(f"station {station:g} is off the beam (0 to {self.length:g})",
                             f"{self.name}: station")
        element, eta = self.element_of(station)
        dofs = self.element_dofs(element)
        kin, curv = _local_matrices(eta, self.element_length)
        states = [ca.mtimes(kin, z[dofs]) if z is not None else None for z in (q, qd, qdd)]
        return states, ca.mtimes(curv, q[dofs])

    def point_acceleration(self, station: float, offset: Sequence[float] = (0.0, 0.0, 0.0)
                           ) -> ca.Function:
        """Absolute acceleration of a point on the beam (Sec. 3.3, Eqn. 2.77).

        Parameters
        ----------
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
        """
        sym = self._symbols
        (s, sd, sdd), _ = self._local_state(station, sym["q"], sym["qdot"], sym["qddot"])
        theta0 = sym["pitch"] + self.data.at("twist", station)
        _, acceleration, _ = self._unit_mass(s, sd, sdd, np.asarray(offset, float), station,
                                             theta0, sym["root_motion"], sym["rotation_speed"])
        return ca.Function(f"{self.name}_acceleration",
                           [sym["q"], sym["qdot"], sym["qddot"], sym["root_motion"],
                            sym["rotation_speed"], sym["pitch"]], [acceleration],
                           ["q", "qdot", "qddot", "root_motion", "rotation_speed", "pitch"],
                           ["acceleration"])

    def strain(self, station: float = 0.0, gauge_offset: Sequence[float] = (0.0, 0.0)
               ) -> ca.Function:
        """Axial strain at a gauge (Eqns. 3.9-3.14), by default at the root.

        Parameters
        ----------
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
        """
        sym = self._symbols
        (s, _, _), curvatures = self._local_state(station, sym["q"])
        y0, z0 = (float(v) for v in gauge_offset)
        theta = sym["pitch"] + self.data.at("twist", station) + s[4]
        c, sn = ca.cos(theta), ca.sin(theta)
        v_xx, w_xx, phi_x = curvatures[0], curvatures[1], curvatures[2]
        k_flap = w_xx * c - v_xx * sn
        k_lag = v_xx * c + w_xx * sn
        tau = phi_x + v_xx * s[3]
        strain = -y0 * k_lag - z0 * k_flap + 0.5 * (y0**2 + z0**2) * tau**2
        return ca.Function(f"{self.name}_strain", [sym["q"], sym["pitch"]], [strain],
                           ["q", "pitch"], ["strain"])

    def root_load_function(self) -> ca.Function:
        """Force and moment the beam puts on its root by force summation (Eqns. 2.134-2.135),
        as a function of the nodal state; built on the first call and kept.

        ``F = sum (f_A + f_I)`` and ``M = sum R x (f_A + f_I) + m_A`` about the origin of the
        beam frame (the hub centre for a blade with elastic offset and precone, the root for
        a wing), where ``f_I = -dm (a - g)`` is the d'Alembert load of every mass sample
        point (the section mass with its CG offset and radii of gyration, and the lumped
        masses with theirs: the same points the residual integrates, so mass, first and
        second moments are exact), ``a`` its absolute acceleration from the exact deformed
        kinematics (slope terms included), ``f_A`` the line loads (``f_1..f_3`` at the
        elastic axis, ``m_1`` about the deformed axis ``(1, v_x, w_x)``) weighted by the
        Gauss rule, and the point loads at :attr:`load_stations` (forces at the elastic
        axis, moments as given). At ``q = qdot = qddot = 0`` it is the rigid (undeformed)
        beam's root load, which a rigid wing uses; :meth:`ModalBeam.root_loads` evaluates it
        at ``q = V xi``.

        Returns
        -------
        casadi.Function
            ``(q, qdot, qddot, root_motion, point_loads, line_loads, rotation_speed, pitch)
            -> (force, moment)`` with the inputs of :attr:`residual` (``q`` nodal DOFs, m and
            rad, and their time derivatives; ``root_motion`` the 12-vector
            :data:`ROOT_MOTION`, m/s^2, rad/s, rad/s^2, m/s^2; ``point_loads`` 6 x P, N and
            N m; ``line_loads`` 4 x G, N/m and N m/m at :attr:`gauss_stations`;
            ``rotation_speed`` rad/s; ``pitch`` rad) and ``force`` (N), ``moment`` (N m
            about the beam-frame origin), both shape (3,) in the beam undeformed frame.
        """
        if self._root_load_function is not None:
            return self._root_load_function
        sym = self._symbols
        q, qd, qdd = sym["q"], sym["qdot"], sym["qddot"]
        root, rotor, pitch = sym["root_motion"], sym["rotation_speed"], sym["pitch"]
        point_loads, line_loads = sym["point_loads"], sym["line_loads"]
        data, l = self.data, self.element_length
        force, moment = ca.SX.zeros(3), ca.SX.zeros(3)
        gravity = root[9:12]

        def add_mass(s, sd, sdd, offset, station, theta0, mass):
            nonlocal force, moment
            _, a, r = self._unit_mass(s, sd, sdd, offset, station, theta0, root, rotor)
            f = -mass * (a - gravity)
            force += f
            moment += _cross(r, f)

        def add_load(s, station, theta0, f, m):
            nonlocal force, moment
            zero = ca.DM.zeros(5)
            _, _, r = self._unit_mass(s, zero, zero, ca.DM.zeros(3), station, theta0, root, rotor)
            force += f
            moment += _cross(r, f) + m

        for element in range(self.n_elements):
            dofs = self.element_dofs(element)
            for g, eta in enumerate(GAUSS_POINTS):
                station = float(self.gauss_stations[element * 8 + g])
                weight = l * GAUSS_WEIGHTS[g]
                kin, _ = _local_matrices(eta, l)
                s, sd, sdd = (ca.mtimes(kin, z[dofs]) for z in (q, qd, qdd))
                theta0 = pitch + data.at("twist", station)
                mass, points = _section_mass_points(data, station)
                for offset, share in points:
                    add_mass(s, sd, sdd, offset, station, theta0, share * mass * weight)
                load = line_loads[:, element * 8 + g]
                axis = ca.vertcat(1.0, s[1], s[3])
                add_load(s, station, theta0, weight * load[0:3], weight * load[3] * axis)
        for lump in data.lumped_masses:
            _, _, s, sd, sdd, theta0, points = self._lump_motion(lump, q, qd, qdd, pitch)
            for offset, share in points:
                add_mass(s, sd, sdd, offset, lump.station, theta0, share * lump.mass)
        for k, station in enumerate(self.load_stations):
            element, eta = self.element_of(station)
            kin, _ = _local_matrices(eta, l)
            s = ca.mtimes(kin, q[self.element_dofs(element)])
            add_load(s, float(station), pitch + data.at("twist", station),
                     point_loads[0:3, k], point_loads[3:6, k])
        self._root_load_function = ca.Function(
            f"{self.name}_root_loads",
            [q, qd, qdd, root, point_loads, line_loads, rotor, pitch], [force, moment],
            ["q", "qdot", "qddot", "root_motion", "point_loads", "line_loads",
             "rotation_speed", "pitch"], ["force", "moment"])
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


class ModalBeam:
    """A beam reduced to a few modes (Sec. 3.2): ``q = V xi`` (Eqn. 3.3).

    Parameters
    ----------
    beam : Beam
        The nodal model.
    modes : BeamModes or ndarray
        Modes from :meth:`Beam.modes`, or a mode-shape matrix ``(n_dof, n_modes)`` (e.g. read
        from a file with :meth:`from_file`, Sec. 3.2.1).
    damping_ratio : float or sequence of float
        Artificial modal damping ratio per mode (Sec. 3.2.2 uses about 0.06 on the wings).
    frequencies : sequence of float, optional
        Modal frequencies (rad/s) for the damping when ``modes`` is a bare matrix; default from
        the modal mass and stiffness at ``rotation_speed``.
    rotation_speed : float
        Rotation speed for those default frequencies, rad/s.

    Attributes
    ----------
    shapes : ndarray, shape (n_dof, n_modes)
    frequencies : ndarray
        rad/s, used for the artificial damping.
    residual : casadi.Function
        ``(xi, xi_dot, xi_ddot, root_motion, point_loads, line_loads, rotation_speed, pitch) ->
        r`` = ``V^T r_nodal(V xi, ...) + 2 zeta omega m xi_dot``: the modal inertial,
        structural and external forcing of Sec. 3.2.2 (Eqns. 3.5-3.6) plus the damping.
    """

    def __init__(self, beam: Beam, modes: BeamModes | np.ndarray, damping_ratio=0.0,
                 frequencies: Sequence[float] | None = None, rotation_speed: float = 0.0):
        self.beam = beam
        if isinstance(modes, BeamModes):
            shapes = modes.shapes
            frequencies = modes.frequencies if frequencies is None else frequencies
            rotation_speed = modes.rotation_speed
        else:
            shapes = np.asarray(modes, dtype=float)
        if shapes.ndim != 2 or shapes.shape[0] != beam.n_dof or shapes.shape[1] < 1:
            raise ModelError(f"mode shapes must be a ({beam.n_dof}, n_modes) matrix for "
                             f"{beam.n_elements} elements, got shape {shapes.shape}",
                             f"{beam.name}: mode shapes")
        self.shapes = shapes
        self.n_modes = shapes.shape[1]
        mass, _, stiffness = beam.linear_matrices(rotation_speed=rotation_speed)
        modal_mass = np.einsum("ij,ik,kj->j", shapes, mass, shapes)
        if frequencies is None:
            modal_stiffness = np.einsum("ij,ik,kj->j", shapes, stiffness, shapes)
            frequencies = np.sqrt(np.maximum(modal_stiffness, 0.0) / modal_mass)
        self.frequencies = np.asarray(frequencies, dtype=float)
        self.damping_ratio = np.broadcast_to(np.asarray(damping_ratio, float), (self.n_modes,))
        if self.frequencies.shape != (self.n_modes,):
            raise ModelError(f"need {self.n_modes} frequencies, got {self.frequencies.size}",
                             f"{beam.name}: frequencies")
        self._build(modal_mass)

    @classmethod
    def from_file(cls, beam: Beam, path: str | Path, damping_ratio=0.0,
                  rotation_speed: float = 0.0) -> "ModalBeam":
        """Mode shapes read from a file (Sec. 3.2.1): ``.npz`` with ``shapes`` (and optionally
        ``frequencies``, rad/s) or a text/CSV matrix of shape ``(n_dof, n_modes)``."""
        path = Path(path)
        try:
            if path.suffix == ".npz":
                with np.load(path) as archive:
                    if "shapes" not in archive:
                        raise ConfigError("missing array 'shapes'", str(path))
                    shapes = archive["shapes"]
                    freqs = archive["frequencies"] if "frequencies" in archive else None
            else:
                shapes, freqs = np.loadtxt(path, delimiter="," if path.suffix == ".csv"
                                           else None, ndmin=2), None
        except (OSError, ValueError) as exc:
            raise ConfigError(f"cannot read mode shapes ({exc})", str(path)) from None
        note_input(path)
        try:
            return cls(beam, shapes, damping_ratio, freqs, rotation_speed)
        except ModelError as exc:
            raise ConfigError(exc.message, str(path)) from None

    def _build(self, modal_mass: np.ndarray) -> None:
        beam, k = self.beam, self.n_modes
        xi, xi_d, xi_dd = ca.SX.sym("xi", k), ca.SX.sym("xi_dot", k), ca.SX.sym("xi_ddot", k)
        sym = beam._symbols
        others = [sym[name] for name in ("root_motion", "point_loads", "line_loads",
                                         "rotation_speed", "pitch")]
        shapes = ca.DM(self.shapes)
        self._q = (ca.mtimes(shapes, xi), ca.mtimes(shapes, xi_d), ca.mtimes(shapes, xi_dd))
        nodal = beam.residual(*self._q, *others)
        damping = 2.0 * self.damping_ratio * np.abs(self.frequencies) * modal_mass
        modal = ca.mtimes(shapes.T, nodal) + ca.DM(damping) * xi_d
        self._xi = (xi, xi_d, xi_dd)
        self._others = dict(zip(("root_motion", "point_loads", "line_loads", "rotation_speed",
                                 "pitch"), others))
        self.residual = ca.Function(
            f"{beam.name}_modal_residual", [xi, xi_d, xi_dd, *others], [modal],
            ["xi", "xi_dot", "xi_ddot", "root_motion", "point_loads", "line_loads",
             "rotation_speed", "pitch"], ["residual"])

    def root_loads(self, xi, xi_dot, xi_ddot, root_motion, point_loads, line_loads,
                   rotation_speed=0.0, pitch=0.0):
        """Force and moment the beam puts on its root by force summation (Eqns. 2.134-2.135).

        :meth:`Beam.root_load_function` (which states the summation) evaluated at the nodal
        state ``q = V xi`` and its rates.

        Parameters
        ----------
        xi, xi_dot, xi_ddot : array_like or casadi.SX, shape (n_modes,)
            Modal displacements and their first and second time derivatives.
        root_motion : shape (12,)
            :data:`ROOT_MOTION` (m/s^2, rad/s, rad/s^2, m/s^2; beam undeformed frame).
        point_loads : shape (6, n_load_stations)
            N and N m, beam undeformed frame.
        line_loads : shape (4, n_gauss)
            N/m and N m/m at :attr:`Beam.gauss_stations`.
        rotation_speed : float
            rad/s about the shaft.
        pitch : float or casadi.SX
            rad.

        Returns
        -------
        force, moment : casadi.DM or casadi.SX, shape (3,)
            On the root, beam undeformed frame, N and N m about the beam-frame origin.
        """
        function = self.beam.root_load_function()
        shapes = ca.DM(self.shapes)
        return function(ca.mtimes(shapes, xi), ca.mtimes(shapes, xi_dot),
                        ca.mtimes(shapes, xi_ddot), root_motion, point_loads, line_loads,
                        rotation_speed, pitch)

    def linear_matrices(self, rotation_speed: float = 0.0
                        ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Modal mass, damping and stiffness ``(V^T M V, V^T C V + D, V^T K V)`` by AD."""
        xi, xi_d, xi_dd = self._xi
        r = self.residual(xi, xi_d, xi_dd, *self._others.values())
        function = ca.Function("modal_matrices", [xi, xi_d, xi_dd, *self._others.values()],
                               [ca.jacobian(r, xi_dd), ca.jacobian(r, xi_d), ca.jacobian(r, xi)])
        k, beam = self.n_modes, self.beam
        out = function(np.zeros(k), np.zeros(k), np.zeros(k), np.zeros(12),
                       np.zeros((6, beam.load_stations.size)),
                       np.zeros((4, beam.gauss_stations.size)), rotation_speed, 0.0)
        return tuple(np.array(m) for m in out)

    def nodal(self, xi: np.ndarray) -> np.ndarray:
        """Nodal displacements ``V xi`` (Eqn. 3.3)."""
        return self.shapes @ np.asarray(xi, dtype=float)

    def point_acceleration(self, station: float, offset: Sequence[float] = (0.0, 0.0, 0.0)
                           ) -> ca.Function:
        """Absolute acceleration of a point (Sec. 3.3) as a function of the modal state.

        Returns
        -------
        casadi.Function
            ``(xi, xi_dot, xi_ddot, root_motion, rotation_speed, pitch) -> a`` in m/s^2
            (beam undeformed frame); see :meth:`Beam.point_acceleration`.
        """
        nodal = self.beam.point_acceleration(station, offset)
        xi, xi_d, xi_dd = self._xi
        o = self._others
        a = nodal(*self._q, o["root_motion"], o["rotation_speed"], o["pitch"])
        return ca.Function(f"{self.beam.name}_modal_acceleration",
                           [xi, xi_d, xi_dd, o["root_motion"], o["rotation_speed"], o["pitch"]],
                           [a], ["xi", "xi_dot", "xi_ddot", "root_motion", "rotation_speed",
                                 "pitch"], ["acceleration"])

    def root_strain(self, gauge_offset: Sequence[float] = (0.0, 0.0), station: float = 0.0
                    ) -> ca.Function:
        """Strain at a gauge (Eqns. 3.9-3.14) as a function of the modal state.

        Returns
        -------
        casadi.Function
            ``(xi, pitch) -> strain``; see :meth:`Beam.strain`.
        """
        nodal = self.beam.strain(station, gauge_offset)
        xi = self._xi[0]
        pitch = self._others["pitch"]
        return ca.Function(f"{self.beam.name}_modal_strain", [xi, pitch],
                           [nodal(self._q[0], pitch)], ["xi", "pitch"], ["strain"])
