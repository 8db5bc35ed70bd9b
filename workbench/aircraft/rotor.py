"""Isolated rotor in CasADi: blades, quasi-steady blade-element aerodynamics, Pitt-Peters
inflow, hub loads, harmonic-balance trim and MBC linearization (dissertation Ch. 2-3).

A :class:`Rotor` has ``N_b`` identical blades, each either

* **articulated**: a rigid blade flapping about a hinge at offset ``e`` with a hinge spring
  ``K_beta`` (neutral at the precone angle) and optional pitch-flap coupling
  ``theta -= K_P beta``; one coordinate ``beta`` (rad); or
* **hingeless**: a :class:`workbench.aircraft.beam.Beam` cantilevered at the elastic offset,
  reduced to its lowest rotating modes (:class:`~workbench.aircraft.beam.ModalBeam`); the
  rotor passes the beam its root motion and the aerodynamic line loads at the beam's Gauss
  points, the beam returns the modal inertial + structural residual (Sec. 3.2.2).

The model is the implicit residual ``f(xdot, x, u, psi) = 0`` (Sec. 2.5.12, 2.6) with

* states ``x``: blade coordinates ``q_k_b`` (mode k, blade b = 1..N_b), their rates
  ``q_k_dot_b``, and the inflow ``lambda_0, lambda_s, lambda_c`` (with Pitt-Peters);
* inputs ``u``: ``theta_0, theta_1c, theta_1s`` (rad; ``theta = theta_0 + theta_1c cos psi +
  theta_1s sin psi`` at each blade's azimuth), the hub motion of
  :data:`workbench.aircraft.blade_kinematics.HUB_MOTION` (non-rotating shaft axes) and, with
  ``inflow: prescribed``, the inflow coefficients;
* ``psi``: azimuth of blade 1 (blade b at ``psi + 2 pi (b - 1) / N_b``).

Blade-element aerodynamics (Sec. 2.5.8, Eqns. 2.94-2.115), at every Gauss point, from the
absolute velocity of the elastic axis (:mod:`~workbench.aircraft.blade_kinematics`) minus the
inflow velocity ``lambda(r, psi) Omega R`` down the shaft:

* ``U_R, U_T, U_P``: components of the blade's velocity relative to the air along the
  deformed section axes (outboard, lead, and *up*: for a clockwise rotor the frame's third
  axis points down and is negated, Sec. 2.1.6); ``U_P`` is positive for air coming from below.
* Eqn. 2.97 with ``|cos gamma| = |U_T| / sqrt(U_T^2 + U_R^2)`` (Eqn. 2.98):
  ``tan alpha = (U_T sin theta + U_P cos theta)|cos gamma| / (U_T cos theta - U_P sin theta
  cos^2 gamma)``, principal value; ``theta`` the geometric pitch (control + twist + elastic).
* ``L = 1/2 rho V_A^2 c C_L(alpha, M) + 1/2 rho V_A c a (c/2 - x_A) theta_dot`` (quasi-steady
  pitch-rate lift at the 3/4 chord, ``x_A`` the aerodynamic centre ahead of the elastic axis),
  ``D = 1/2 rho V_A^2 c C_D``; lift perpendicular and drag along the relative wind
  (Eqns. 2.107-2.109): ``F_up = (L h sgn(U_T) + D U_P)/V_A``,
  ``F_lead = (L sgn(U_T) U_P U_T / h - D U_T)/V_A``, ``F_out = (L sgn(U_T) U_P U_R / h -
  D U_R)/V_A`` with ``h = sqrt(U_T^2 + U_R^2)``, which for ``U_R = 0`` is the 2-D
  ``F_up = (L U_T + D U_P)/V``, ``F_lead = (L U_P - D U_T)/V``.
* Moment about the elastic axis, nose up (Eqns. 2.110-2.113):
  ``1/2 rho V_A^2 c^2 C_M + x_A (F_up cos theta - F_lead sin theta)
  - (a/32) rho V_A c^3 theta_dot`` (the last is Theodorsen's non-circulatory pitch damping,
  ``-(pi/16) rho V c^3 theta_dot`` for ``a = 2 pi``).
* ``yawed_flow: false`` drops ``U_R`` (``V_A = sqrt(U_T^2 + U_P^2)``, ``cos gamma = 1``): the
  independence principle the classical closed forms assume. Optional Prandtl tip loss
  multiplies the lift by ``(2/pi) acos(exp(-N_b (1 - r) / (2 lambda)))``.

Hub loads (Sec. 2.7, Eqns. 2.134-2.140) by force summation: ``F = sum w (f_A - m (a - g))``,
``M = sum w (R x (f_A - m (a - g)) + m_A)`` about the hub centre (the elastic offset's
``R_e x F`` of Eqn. 2.137 is inside ``R``), rotated to the non-rotating shaft axes and summed
over blades. An articulated blade sums its section mass on the axis; a hingeless blade takes
:meth:`workbench.aircraft.beam.ModalBeam.root_loads` (section CG offsets, radii of gyration,
lumped masses). The inflow is forced
by the aerodynamic thrust only (Sec. 2.6).

Trim (Sec. 3.4.2-3.4.3): in steady flight all blades follow the same periodic motion shifted in
azimuth, so the unknowns are blade 1's harmonics ``y_0, y_kc, y_ks`` (k = 1..N_h) per mode
(Eqns. 3.49-3.53) and the inflow; the equations are the azimuth integrals of the modal
residual times ``1, cos k psi, sin k psi`` (Eqn. 3.54, evaluated by the trapezoidal rule at
``N_psi`` azimuths, exact for trigonometric polynomials below ``N_psi``) and the steady inflow
equation with the rotor's azimuth-averaged forcing (Eqns. 3.64-3.66). Newton's method with
the exact CasADi Jacobian.

Linearization (Sec. 3.6.1, 3.5.2): ``E = df/dxdot``, ``F = df/dx``, ``G = df/du`` by exact AD
at azimuths around the trimmed orbit; ``A_R = -E^-1 F``, ``B_R = -E^-1 G``; multi-blade
coordinates ``x_R = T(psi) x_F`` (Eqns. 3.71-3.80, general ``N_b``: collective, cyclic pairs
and, for even ``N_b``, the differential ``(-1)^b`` coordinate) give ``A_F = T^-1 (A_R T -
T_dot)``, ``B_F = T^-1 B_R``; the LTI model is their azimuth average (Eqns. 3.92-3.96; the
dissertation averages ``A_R`` first -- transforming each azimuth before averaging is the exact
reading, and the periodic content left over is reported).
"""
from __future__ import annotations

import math
import time
import warnings
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, Mapping, Sequence

import casadi as ca
import numpy as np

from workbench.aircraft import inflow as pitt_peters
from workbench.aircraft.airfoil import Airfoil, airfoil_from_mapping, analytic_airfoil
from workbench.aircraft.blade_kinematics import (HUB_MOTION, cross, hub_motion_in_rotating,
                                                 point_kinematics, precone_matrix,
                                                 rotating_from_nonrotating)
from workbench.aircraft.mbc import mbc_coordinate_names, mbc_matrices
from workbench.aircraft.tree import check_name
from workbench.config import as_integer, as_text, check_keys, load_yaml, require, where
from workbench.errors import ConfigError, ModelError, TrimError, WorkbenchWarning
from workbench.lti.linear_model import LinearModel

CONTROLS = ("theta_0", "theta_1c", "theta_1s")
OUTPUTS = ("F_x", "F_y", "F_z", "M_x", "M_y", "M_z", "C_T", "C_sin", "C_cos")
ROOTS = ("articulated", "hingeless")
INFLOW_MODELS = ("pitt_peters", "prescribed")
LB_TO_N = 4.4482216152605
#: Most blades a rotor may have: rotorcraft rotors have 2 to 8; the bound keeps the per-blade
#: states and the trim's 4 N_b azimuth samples small whatever a file says.
MAX_BLADES = 12
#: Most trim harmonics per blade coordinate (Eqn. 3.49): the dissertation uses 2 to 3 (Sec.
#: 3.4.2, 4.1.1); each adds two unknowns per coordinate and four azimuth samples.
MAX_HARMONICS = 10
#: Most azimuth samples of the harmonic-balance integrals: one per degree.
MAX_AZIMUTHS = 360
#: Largest rotor radius (m or ft): the largest rotors flown have 16 m; the bound keeps the
#: rotor's scales (R^2 (Omega R)^2 in every coefficient) far from overflow.
MAX_RADIUS = 1000.0
#: Largest tip speed Omega R (m/s or ft/s): Mach 1.3 at sea level in ft/s, 4.4 in m/s; no rotor
#: tip moves faster (the compressible drag rise stops them below Mach 1).
MAX_TIP_SPEED = 1500.0
#: Largest gravitational acceleration (m/s^2 or ft/s^2): 10 g in m/s^2, 3 g in ft/s^2 (Jupiter's
#: is 24.8 m/s^2); far beyond, the trim's Newton steps never come back to finite residuals.
MAX_GRAVITY = 100.0
#: Most Gauss points along an articulated blade: 12 by default; the blade's symbolic model
#: grows with the count.
MAX_GAUSS_POINTS = 48


@dataclass(frozen=True)
class BladeStations:
    """Aerodynamic (and, for articulated blades, mass) properties along a blade.

    Parameters
    ----------
    r : array_like
        Radial stations from the hub centre, m, strictly increasing; the first is the root
        cut-out (start of the aerodynamic blade), the last the radius R.
    chord : array_like
        Chord, m (> 0).
    twist : array_like
        Built-in twist, rad (positive nose up), linear in between.
    airfoil : sequence of str
        Airfoil name at each station; a segment uses the airfoil of its inboard station.
    mass_per_length : array_like
        kg/m (articulated blades; hingeless blades take the beam's).
    ac_offset : array_like
        Aerodynamic centre ahead of the elastic (pitch) axis, m.
    """

    r: np.ndarray
    chord: np.ndarray
    twist: np.ndarray
    airfoil: tuple[str, ...]
    mass_per_length: np.ndarray
    ac_offset: np.ndarray

    def at(self, name: str, radius: float) -> float:
        """Property ``name`` linearly interpolated at ``radius`` (m)."""
        return float(np.interp(radius, self.r, getattr(self, name)))

    def airfoil_at(self, radius: float) -> str:
        """Airfoil of the segment holding ``radius``."""
        index = int(np.searchsorted(self.r, radius, side="right")) - 1
        return self.airfoil[min(max(index, 0), len(self.airfoil) - 1)]


def uniform_stations(radius: float, chord: float, twist_root: float = 0.0,
                     twist_tip: float = 0.0, mass_per_length: float = 0.0,
                     root_cutout: float = 0.0, airfoil: str = "default") -> BladeStations:
    """Constant-chord blade with linear twist (tests and quick studies).

    Parameters
    ----------
    radius, chord, root_cutout : float
        m.
    twist_root, twist_tip : float
        Twist at the root cut-out and at the tip, rad; linear twist in between. (For the
        classical ``theta = theta_0 + theta_tw r`` use ``root_cutout = 0``, ``twist_tip =
        theta_tw``.)
    mass_per_length : float
        kg/m.
    airfoil : str
        Airfoil name.
    """
    return BladeStations(np.array([root_cutout, radius], float), np.full(2, float(chord)),
                         np.array([twist_root, twist_tip], float), (airfoil, airfoil),
                         np.full(2, float(mass_per_length)), np.zeros(2))


@dataclass(frozen=True)
class RotorData:
    """Everything that defines an isolated rotor (units of one consistent system).

    Parameters
    ----------
    n_blades : int
    radius : float
        R, m.
    rotation_speed : float
        Omega, rad/s (> 0; the direction is ``direction``).
    stations : BladeStations
    airfoils : mapping of str to Airfoil
        Known airfoils; every station's airfoil must be here. Default: one thin airfoil
        ``"default"`` (2 pi, no drag).
    direction : {1, -1}
        +1 counter-clockwise, -1 clockwise seen from above (Sec. 2.1.3).
    root : {"articulated", "hingeless"}
    hinge_offset : float
        Flap hinge offset ``e`` from the hub centre, m (articulated).
    hinge_spring : float
        N m/rad (articulated).
    precone : float
        rad; spring neutral angle (articulated).
    pitch_flap_coupling : float
        ``K_P = tan delta_3`` (articulated).
    beam : Beam, optional
        Hingeless blade structure (its elastic offset and precone are the blade's).
    modes : BeamModes or ndarray, optional
        Modes to keep (default: the beam's ``n_modes`` lowest cantilever modes at Omega).
    n_modes : int
        Number of beam modes (hingeless).
    modal_damping : float
        Artificial modal damping ratio (hingeless, Sec. 3.2.2).
    density, speed_of_sound : float
        Air density (kg/m^3; 0 for in-vacuo studies) and speed of sound (m/s).
    inflow : {"pitt_peters", "prescribed"}
    tip_loss, yawed_flow, quasi_steady : bool
        Aerodynamic options (module docstring).
    n_gauss : int
        Gauss points along an articulated blade.
    name : str
    """

    n_blades: int
    radius: float
    rotation_speed: float
    stations: BladeStations
    airfoils: Mapping[str, Airfoil] = field(default_factory=dict)
    direction: int = 1
    root: str = "articulated"
    hinge_offset: float = 0.0
    hinge_spring: float = 0.0
    precone: float = 0.0
    pitch_flap_coupling: float = 0.0
    beam: Any = None
    modes: Any = None
    n_modes: int = 2
    modal_damping: float = 0.0
    density: float = 1.225
    speed_of_sound: float = 340.0
    inflow: str = "pitt_peters"
    tip_loss: bool = False
    yawed_flow: bool = True
    quasi_steady: bool = True
    n_gauss: int = 12
    name: str = "rotor"
    units: str = "SI"

    @property
    def solidity(self) -> float:
        """Thrust-weighted solidity ``N_b c_e / (pi R)`` (chord weighted by r^2)."""
        r = np.linspace(self.stations.r[0], self.radius, 201)
        c = np.interp(r, self.stations.r, self.stations.chord)
        c_e = np.trapezoid(c * r**2, r) / np.trapezoid(r**2, r)
        return self.n_blades * c_e / (math.pi * self.radius)


# ---------------------------------------------------------------------------------------------
# Blade structural models
# ---------------------------------------------------------------------------------------------

@dataclass
class _Station:
    """One integration point of a blade (symbolic)."""

    radius: float            # nominal radius from the hub, m
    weight: float            # quadrature weight, m
    mass: float              # kg/m at the elastic axis
    aero: bool               # carries airloads
    position: Any            # R_B(q) in the rotating frame
    frame: Any               # rows f1, f2, f3 of the deformed section (rotating frame), 3x3
    twist_elastic: Any       # elastic twist phi(q) (frame sign)
    chord: float = 0.0
    twist: float = 0.0
    ac_offset: float = 0.0
    airfoil: str = ""


class RigidFlapBlade:
    """Articulated rigid blade flapping about an offset hinge (one coordinate ``beta``).

    Position of a point at ``rho`` outboard of the hinge (rotating frame):
    ``R = (e + rho cos beta) n1 + rho sin beta n3``; the section frame is the blade frame
    rotated by ``beta`` (exact). In vacuum with a uniform blade this gives the flap frequency
    ``nu^2 = 1 + e S_beta / I_beta = 1 + 3 e / (2 (R - e))`` per rev.
    """

    coordinates = ("beta",)

    def __init__(self, data: RotorData):
        self.data = data
        self.q = ca.SX.sym("beta", 1)
        beta = self.q[0]
        e, big_r = data.hinge_offset, data.radius
        if not 0.0 <= e < big_r:
            raise ModelError(f"hinge offset {e:g} must lie in [0, R = {big_r:g})",
                             f"{data.name}: field hinge_offset")
        cutout = max(data.stations.r[0], e)
        points = []
        gx, gw = np.polynomial.legendre.leggauss(data.n_gauss)
        spans = [(cutout, big_r, True)] + ([(e, cutout, False)] if cutout > e + 1e-12 else [])
        for lo, hi, aero in spans:
            for x, w in zip(gx, gw):
                radius = lo + (hi - lo) * (x + 1.0) / 2.0
                weight = (hi - lo) * w / 2.0
                rho = radius - e
                position = ca.vertcat(e + rho * ca.cos(beta), 0.0, rho * ca.sin(beta))
                frame = ca.vertcat(ca.horzcat(ca.cos(beta), 0.0, ca.sin(beta)),
                                   ca.horzcat(0.0, 1.0, 0.0),
                                   ca.horzcat(-ca.sin(beta), 0.0, ca.cos(beta)))
                st = data.stations
                points.append(_Station(radius, weight, st.at("mass_per_length", radius), aero,
                                       position, frame, ca.SX(0.0),
                                       st.at("chord", radius), st.at("twist", radius),
                                       st.at("ac_offset", radius), st.airfoil_at(radius)))
        self.stations = points

    def pitch_coupling(self, q):
        """Pitch change from pitch-flap coupling, rad (``-K_P beta``)."""
        return -self.data.pitch_flap_coupling * q[0]

    def structural_residual(self, q, qd, qdd, hub, loads, accelerations, pitch):
        """Inertial + spring - aerodynamic generalised force (N m)."""
        data = self.data
        total = data.hinge_spring * (q[0] - data.precone)
        for st, (f, _), a in zip(self.stations, loads, accelerations):
            jac = ca.jacobian(st.position, q)
            total += st.weight * ca.mtimes(jac.T, st.mass * (a - hub.gravity) - f)
        return total

    @property
    def flap_inertia(self) -> float:
        """``I_beta = int m (r - e)^2 dr`` about the hinge, kg m^2."""
        e = self.data.hinge_offset
        return float(sum(st.weight * st.mass * (st.radius - e) ** 2 for st in self.stations))


class ElasticBlade:
    """Hingeless blade: a rotating beam reduced to its lowest modes (modal interface).

    Parameters
    ----------
    data : RotorData
        With ``beam`` (a :class:`~workbench.aircraft.beam.Beam` whose ``elastic_offset`` and
        ``precone`` place it on the hub) and optionally ``modes``.

    Notes
    -----
    The modal interface is the mode-shape matrix over the beam's nodal DOFs plus one frequency
    per mode (for the artificial damping); the shapes are interpolated to the Gauss points
    with the beam's own Hermite / quadratic shape functions. The beam's residual carries the
    blade inertia (with section offsets), structure and the aerodynamic line loads; the
    rotor adds kinematics, aerodynamics and hub loads. For a clockwise rotor the structural
    pitch is negated (non-standard frame, Sec. 2.1.6); the beam data's own pretwist keeps its
    sign (the beam has no mirror option yet).
    """

    def __init__(self, data: RotorData):
        from workbench.aircraft.beam_element import hermite, torsion_shape
        from workbench.aircraft.beam_modes import BeamModes
        from workbench.aircraft.modal_beam import ModalBeam

        beam = data.beam
        self.data = data
        if data.modes is None:
            modes = beam.modes(rotation_speed=data.rotation_speed, n_modes=data.n_modes)
        else:
            modes = data.modes
        if isinstance(modes, BeamModes):
            self.labels = modes.labels
            frequencies = modes.frequencies
        else:
            self.labels = tuple(f"mode{k + 1}" for k in range(np.shape(modes)[1]))
            frequencies = None
        self.modal = ModalBeam(beam, modes, damping_ratio=data.modal_damping,
                               frequencies=frequencies, rotation_speed=data.rotation_speed)
        self.frequencies = self.modal.frequencies
        n = self.modal.n_modes
        self.coordinates = tuple(f"xi{k + 1}" for k in range(n))
        self.q = ca.SX.sym("xi", n)
        shapes = self.modal.shapes
        e, bp = beam.elastic_offset, beam.precone
        p_t = precone_matrix(bp).T          # b -> R
        st = data.stations
        points = []
        l = beam.element_length
        gauss_w = np.polynomial.legendre.leggauss(8)[1] / 2.0
        for k, x in enumerate(beam.gauss_stations):
            element, eta = beam.element_of(x)
            dofs = beam.element_dofs(element)
            h, h1, _ = hermite(eta, l)
            t, _ = torsion_shape(eta, l)
            rows = np.zeros((5, beam.n_dof))
            rows[0, dofs[[0, 1, 6, 7]]], rows[1, dofs[[0, 1, 6, 7]]] = h, h1
            rows[2, dofs[[2, 3, 8, 9]]], rows[3, dofs[[2, 3, 8, 9]]] = h, h1
            rows[4, dofs[[4, 5, 10]]] = t
            s = ca.mtimes(ca.DM(rows @ shapes), self.q)
            v, v_x, w, w_x, phi = (s[i] for i in range(5))
            pos_b = ca.vertcat(e * np.cos(bp) + x, v, w - e * np.sin(bp))
            frame_b = ca.vertcat(ca.horzcat(1.0, v_x, w_x), ca.horzcat(-v_x, 1.0, 0.0),
                                 ca.horzcat(-w_x, 0.0, 1.0))
            radius = e + x * np.cos(bp)
            points.append(_Station(
                radius, l * gauss_w[k % 8], float(beam.data.at("mass_per_length", x)),
                radius >= st.r[0] - 1e-12, ca.mtimes(ca.DM(p_t), pos_b),
                ca.mtimes(frame_b, ca.DM(p_t.T)), phi, st.at("chord", radius),
                st.at("twist", radius), float(beam.data.at("ac_offset", x)),
                st.airfoil_at(radius)))
        self.stations = points
        self._precone = precone_matrix(bp)

    def pitch_coupling(self, q):
        return 0.0

    def _beam_inputs(self, hub, loads):
        """Root motion and line loads in the preconed beam frame."""
        p = ca.DM(self._precone)
        root = ca.vertcat(ca.mtimes(p, hub.acceleration), ca.mtimes(p, hub.omega),
                          ca.mtimes(p, hub.spin_rate), ca.mtimes(p, hub.gravity))
        line = ca.horzcat(*[ca.vertcat(ca.mtimes(p, f), m1) for f, m1 in loads])
        return root, line, ca.DM.zeros(6, self.data.beam.load_stations.size)

    def structural_residual(self, q, qd, qdd, hub, loads, accelerations, pitch):
        """Modal residual of the beam with the rotor's root motion and airloads (N m)."""
        root, line, points = self._beam_inputs(hub, loads)
        return self.modal.residual(q, qd, qdd, root, points, line, self.data.rotation_speed,
                                   self.data.direction * pitch)

    def root_loads(self, q, qd, qdd, hub, loads, pitch):
        """Force and moment of the blade on the hub centre, rotating frame (N, N m), by
        :meth:`~workbench.aircraft.beam.ModalBeam.root_loads` (section CG offsets, radii of
        gyration and lumped masses included)."""
        root, line, points = self._beam_inputs(hub, loads)
        force, moment = self.modal.root_loads(q, qd, qdd, root, points, line,
                                              self.data.rotation_speed,
                                              self.data.direction * pitch)
        p_t = ca.DM(self._precone.T)
        return ca.mtimes(p_t, force), ca.mtimes(p_t, moment)


# ---------------------------------------------------------------------------------------------
# Aerodynamics of one section
# ---------------------------------------------------------------------------------------------

def section_airloads(velocity, air_velocity, frame, theta, theta_rate, chord, ac_offset,
                     airfoil: Airfoil, data: RotorData, tip_factor=1.0):
    """Quasi-steady airloads per unit span at one blade section (Eqns. 2.94-2.115).

    Parameters
    ----------
    velocity : casadi.SX, shape (3,)
        Absolute velocity of the elastic axis, rotating frame (m/s).
    air_velocity : casadi.SX, shape (3,)
        Velocity of the air (inflow), rotating frame (m/s).
    frame : casadi.SX, shape (3, 3)
        Rows: deformed section axes (outboard, lead, normal) in the rotating frame.
    theta, theta_rate : casadi.SX
        Physical geometric pitch (rad, nose up) and its rate (rad/s).
    chord, ac_offset : float
        m.
    airfoil : Airfoil
    data : RotorData
    tip_factor : casadi.SX or float
        Prandtl tip-loss factor on the lift.

    Returns
    -------
    force : casadi.SX, shape (3,)
        Airload per unit span, rotating frame (N/m).
    moment : casadi.SX
        Torsional moment per span about the section's first axis (frame sign), N m/m.
    """
    s = float(data.direction)
    rel = velocity - air_velocity
    u_r = ca.dot(rel, frame[0, :].T)
    u_t = ca.dot(rel, frame[1, :].T)
    u_p = -s * ca.dot(rel, frame[2, :].T)
    eps = (1e-9 * data.rotation_speed * data.radius) ** 2
    radial = u_r if data.yawed_flow else 0.0
    h = ca.sqrt(u_t**2 + radial**2 + eps)
    v_a = ca.sqrt(h**2 + u_p**2)
    abs_t = ca.sqrt(u_t**2 + eps)
    cos_g = abs_t / h
    sgn = u_t / abs_t
    c_th, s_th = ca.cos(theta), ca.sin(theta)
    num = (u_t * s_th + u_p * c_th) * cos_g
    den = u_t * c_th - u_p * s_th * cos_g**2
    alpha = ca.atan2(num * den, den**2 + eps**2)
    mach = v_a / data.speed_of_sound
    cl, cd, cm = airfoil.coefficients(alpha, mach)
    q_dyn = 0.5 * data.density * v_a**2 * chord
    a = airfoil.lift_slope
    lift = q_dyn * cl
    pitch_damping = 0.0
    if data.quasi_steady:
        lift += 0.5 * data.density * v_a * chord * a * (chord / 2.0 - ac_offset) * theta_rate
        pitch_damping = -(a / 32.0) * data.density * v_a * chord**3 * theta_rate
    lift = lift * tip_factor
    drag = q_dyn * cd
    f_up = (lift * h * sgn + drag * u_p) / v_a
    f_lead = (lift * sgn * u_p * u_t / h - drag * u_t) / v_a
    f_out = (lift * sgn * u_p * radial / h - drag * radial) / v_a
    moment = (q_dyn * chord * cm + ac_offset * (f_up * c_th - f_lead * s_th) + pitch_damping)
    force = (f_out * frame[0, :].T + f_lead * frame[1, :].T + s * f_up * frame[2, :].T)
    return force, s * moment


# ---------------------------------------------------------------------------------------------
# Rotor
# ---------------------------------------------------------------------------------------------

@dataclass
class TrimResult:
    """Harmonic-balance trim of an isolated rotor.

    Attributes
    ----------
    harmonics : ndarray, shape (n_modes, 2 N_h + 1)
        Blade 1 coordinates ``[y_0, y_1c, y_1s, ..., y_Nc, y_Ns]`` per mode (rad or modal).
    inflow : ndarray, shape (3,)
        ``lambda_0, lambda_s, lambda_c`` (prescribed or trimmed).
    controls : ndarray, shape (3,)
        ``theta_0, theta_1c, theta_1s``, rad.
    hub : ndarray, shape (15,)
        Hub motion used.
    thrust_coefficient : float
        Azimuth-averaged aerodynamic C_T.
    forcing : ndarray, shape (3,)
        Averaged ``(C_T, C_sin, C_cos)``.
    hub_loads : ndarray, shape (6,)
        Averaged hub forces (N) and moments (N m), non-rotating shaft axes.
    residual_norm : float
        Max-norm of the trim equations at the solution.
    iterations : int
    seconds : float
    """

    harmonics: np.ndarray
    inflow: np.ndarray
    controls: np.ndarray
    hub: np.ndarray
    thrust_coefficient: float
    forcing: np.ndarray
    hub_loads: np.ndarray
    residual_norm: float
    iterations: int
    seconds: float

    @property
    def n_harmonics(self) -> int:
        """Number of harmonics kept."""
        return (self.harmonics.shape[1] - 1) // 2


@dataclass
class RotorLinearization:
    """Linear model of an isolated rotor in multi-blade coordinates.

    Attributes
    ----------
    model : LinearModel
        Azimuth-averaged fixed-frame model (states: MBC coordinates, their rates, inflow).
    periodic_content : float
        ``max_psi |A_F(psi) - A_F_avg| / max |A_F_avg|`` (0 for an axisymmetric condition).
    A_fixed : ndarray, shape (n_psi, n, n)
        ``A_F`` at every azimuth.
    A_rotating : ndarray, shape (n_psi, n, n)
        ``A_R`` at every azimuth.
    azimuths : ndarray
        rad.
    seconds : float
        Wall time of the Jacobian evaluations.
    """

    model: LinearModel
    periodic_content: float
    A_fixed: np.ndarray
    A_rotating: np.ndarray
    azimuths: np.ndarray
    seconds: float


class Rotor:
    """Isolated rotor model (see the module docstring).

    Parameters
    ----------
    data : RotorData

    Attributes
    ----------
    residual : casadi.Function
        ``(xdot, x, u, psi) -> r``; rows: kinematic ``q_dot - v`` (m/s or 1/s), modal
        equations (N m), inflow (thrust-coefficient units).
    outputs : casadi.Function
        ``(xdot, x, u, psi) -> y`` with :data:`OUTPUTS` (hub loads N, N m, non-rotating shaft
        axes; coefficients).
    blade_terms : casadi.Function
        ``(q, qdot, qddot, psi_b, controls, hub, lambda) -> (residual, F, M, forcing)`` of one
        blade at azimuth ``psi_b``.
    states, inputs : tuple of str
    """

    def __init__(self, data: RotorData):
        if data.root not in ROOTS:
            raise ModelError(f"unknown root {data.root!r} (known: {', '.join(ROOTS)})",
                             f"{data.name}: field root")
        if data.inflow not in INFLOW_MODELS:
            raise ModelError(f"unknown inflow model {data.inflow!r} (known: "
                             f"{', '.join(INFLOW_MODELS)})", f"{data.name}: field inflow")
        if data.direction not in (1, -1):
            raise ModelError("direction must be +1 (counter-clockwise) or -1 (clockwise)",
                             f"{data.name}: field direction")
        airfoils = dict(data.airfoils) or {"default": analytic_airfoil("default")}
        for name in set(data.stations.airfoil):
            if name not in airfoils:
                raise ModelError(f"unknown airfoil {name!r} (known: {', '.join(airfoils)})",
                                 f"{data.name}: field blade.stations.airfoil")
        self.data = replace(data, airfoils=airfoils)
        started = time.perf_counter()
        if data.root == "articulated":
            self.blade = RigidFlapBlade(self.data)
        else:
            if data.beam is None:
                raise ModelError("a hingeless rotor needs a beam", f"{data.name}: field structure")
            self.blade = ElasticBlade(self.data)
        self.n_modes = len(self.blade.coordinates)
        self._build_blade()
        self._build_rotor()
        self.build_seconds = time.perf_counter() - started
        self._trim_functions: dict = {}
        self._jacobians: ca.Function | None = None

    # -- construction --------------------------------------------------------------------------

    @property
    def n_inflow(self) -> int:
        """Number of inflow states (3 with Pitt-Peters, 0 when prescribed)."""
        return 3 if self.data.inflow == "pitt_peters" else 0

    def _build_blade(self) -> None:
        data, blade = self.data, self.blade
        n = self.n_modes
        q = blade.q
        qd, qdd = ca.SX.sym("qd", n), ca.SX.sym("qdd", n)
        psi, controls = ca.SX.sym("psi"), ca.SX.sym("controls", 3)
        hub_in, lam = ca.SX.sym("hub", len(HUB_MOTION)), ca.SX.sym("lambda", 3)
        omega, big_r, s = data.rotation_speed, data.radius, data.direction
        hub = hub_motion_in_rotating(hub_in, psi, omega, s)
        t_rn = rotating_from_nonrotating(psi, s)
        theta_c = controls[0] + controls[1] * ca.cos(psi) + controls[2] * ca.sin(psi)
        theta_c_rate = omega * (-controls[1] * ca.sin(psi) + controls[2] * ca.cos(psi))
        coupling = blade.pitch_coupling(q)
        coupling_rate = ca.jtimes(ca.SX(coupling), q, qd) if not isinstance(coupling, float) \
            else 0.0
        # Freestream and momentum inflow for tip loss (dimensionless, positive down).
        lambda_f = -hub_in[2] / (omega * big_r)
        loads, accelerations = [], []
        force_total, moment_total = ca.SX.zeros(3), ca.SX.zeros(3)
        thrust = c_sin = c_cos = 0.0
        norm = data.density * math.pi * big_r**2 * (omega * big_r) ** 2
        down = t_rn[:, 2]                       # NR z (down) in rotating components
        for st in blade.stations:
            velocity, acceleration, _ = point_kinematics(st.position, q, qd, qdd, hub)
            accelerations.append(acceleration)
            r_nd = st.radius / big_r
            if st.aero and data.density > 0.0:
                lam_local = pitt_peters.inflow_at(lam, r_nd, psi)
                air = lam_local * omega * big_r * down
                theta = theta_c + st.twist + s * st.twist_elastic + coupling
                theta_rate = (theta_c_rate + s * ca.jtimes(st.twist_elastic, q, qd)
                              + coupling_rate)
                tip = 1.0
                if data.tip_loss:
                    lam_tot = ca.sqrt((lambda_f + lam[0]) ** 2 + 1e-8)
                    f = data.n_blades * (1.0 - r_nd) / (2.0 * lam_tot)
                    tip = (2.0 / math.pi) * ca.acos(ca.exp(-f))
                f, m1 = section_airloads(velocity, air, st.frame, theta, theta_rate, st.chord,
                                         st.ac_offset, data.airfoils[st.airfoil], data, tip)
            else:
                f, m1 = ca.SX.zeros(3), ca.SX(0.0)
            loads.append((f, m1))
            net = f - st.mass * (acceleration - hub.gravity)
            force_total += st.weight * net
            moment_total += st.weight * (cross(st.position, net) + m1 * st.frame[0, :].T)
            d_thrust = -st.weight * ca.dot(f, down)
            thrust += d_thrust
            c_sin += d_thrust * r_nd * ca.sin(psi)
            c_cos += d_thrust * r_nd * ca.cos(psi)
        residual = blade.structural_residual(q, qd, qdd, hub, loads, accelerations, theta_c)
        if hasattr(blade, "root_loads"):
            force_total, moment_total = blade.root_loads(q, qd, qdd, hub, loads, theta_c)
        forcing = ca.vertcat(thrust, c_sin, c_cos) / (norm if norm > 0 else 1.0)
        self.blade_terms = ca.Function(
            f"{data.name}_blade", [q, qd, qdd, psi, controls, hub_in, lam],
            [residual, ca.mtimes(t_rn.T, force_total), ca.mtimes(t_rn.T, moment_total),
             forcing],
            ["q", "qdot", "qddot", "psi", "controls", "hub", "lambda"],
            ["residual", "force", "moment", "forcing"])

    def _build_rotor(self) -> None:
        data = self.data
        nb, n, ni = data.n_blades, self.n_modes, self.n_inflow
        names = self.blade.coordinates
        self.states = tuple(
            [f"{c}_{b}" for b in range(1, nb + 1) for c in names]
            + [f"{c}_dot_{b}" for b in range(1, nb + 1) for c in names]
            + list(pitt_peters.INFLOW_STATES[:ni]))
        self.inputs = CONTROLS + HUB_MOTION + (pitt_peters.INFLOW_STATES if ni == 0 else ())
        nx, nu = len(self.states), len(self.inputs)
        xd, x, u, psi = ca.SX.sym("xdot", nx), ca.SX.sym("x", nx), ca.SX.sym("u", nu), \
            ca.SX.sym("psi")
        pos, vel = x[:nb * n], x[nb * n:2 * nb * n]
        acc = xd[nb * n:2 * nb * n]
        controls, hub = u[:3], u[3:3 + len(HUB_MOTION)]
        lam = x[2 * nb * n:] if ni else u[3 + len(HUB_MOTION):]
        blade_res, forcing = [], ca.SX.zeros(3)
        force, moment = ca.SX.zeros(3), ca.SX.zeros(3)
        for b in range(nb):
            sl = slice(b * n, (b + 1) * n)
            psi_b = psi + 2.0 * math.pi * b / nb
            r_b, f_b, m_b, c_b = self.blade_terms(pos[sl], vel[sl], acc[sl], psi_b, controls,
                                                  hub, lam)
            blade_res.append(r_b)
            force += f_b
            moment += m_b
            forcing += c_b
        rows = [xd[:nb * n] - vel, ca.vertcat(*blade_res)]
        if ni:
            omega_r = data.rotation_speed * data.radius
            rows.append(pitt_peters.pitt_peters_residual(
                xd[2 * nb * n:] / data.rotation_speed, lam, forcing, hub[0] / omega_r,
                hub[1] / omega_r, -hub[2] / omega_r, data.direction))
        self.residual = ca.Function(f"{data.name}_residual", [xd, x, u, psi],
                                    [ca.vertcat(*rows)], ["xdot", "x", "u", "psi"], ["r"])
        self.outputs = ca.Function(f"{data.name}_outputs", [xd, x, u, psi],
                                   [ca.vertcat(force, moment, forcing)],
                                   ["xdot", "x", "u", "psi"], ["y"])
        self._symbols = (xd, x, u, psi)

    # -- helpers -------------------------------------------------------------------------------

    def input_vector(self, controls=(0.0, 0.0, 0.0), hub=None, inflow=None) -> np.ndarray:
        """Assemble ``u`` from controls (rad), hub motion (15-vector) and prescribed inflow."""
        hub = np.zeros(len(HUB_MOTION)) if hub is None else np.asarray(hub, float)
        parts = [np.asarray(controls, float), hub]
        if self.n_inflow == 0:
            parts.append(np.zeros(3) if inflow is None else np.asarray(inflow, float))
        return np.concatenate(parts)

    def hub_motion(self, mu: float = 0.0, climb_ratio: float = 0.0,
                   gravity: float = 0.0) -> np.ndarray:
        """Hub moving forward at ``mu Omega R`` (and climbing at ``climb_ratio Omega R``) with
        gravity ``gravity`` (m/s^2) down the shaft; the 15-vector of :data:`HUB_MOTION`."""
        v_tip = self.data.rotation_speed * self.data.radius
        hub = np.zeros(len(HUB_MOTION))
        hub[0], hub[2], hub[14] = mu * v_tip, -climb_ratio * v_tip, gravity
        return hub

    # -- trim ----------------------------------------------------------------------------------

    def _fourier(self, n_harmonics: int, n_azimuth: int):
        psi = 2.0 * math.pi * np.arange(n_azimuth) / n_azimuth
        cols, d1, d2 = [np.ones_like(psi)], [np.zeros_like(psi)], [np.zeros_like(psi)]
        for k in range(1, n_harmonics + 1):
            c, s = np.cos(k * psi), np.sin(k * psi)
            cols += [c, s]
            d1 += [-k * s, k * c]
            d2 += [-k * k * c, -k * k * s]
        basis = np.array(cols)                # (2Nh+1, Npsi)
        weights = basis.T * (2.0 / n_azimuth)
        weights[:, 0] = 1.0 / n_azimuth       # (Npsi, 2Nh+1): mean, 2/N cos, 2/N sin
        return psi, basis, np.array(d1), np.array(d2), weights

    def _trim_function(self, n_harmonics: int, n_azimuth: int, thrust_target: bool):
        key = (n_harmonics, n_azimuth, thrust_target)
        if key in self._trim_functions:
            return self._trim_functions[key]
        n, ni, nh = self.n_modes, self.n_inflow, 2 * n_harmonics + 1
        psi, basis, d1, d2, weights = self._fourier(n_harmonics, n_azimuth)
        omega = self.data.rotation_speed
        z = ca.MX.sym("z", n * nh + ni + (1 if thrust_target else 0))
        p = ca.MX.sym("p", 3 + len(HUB_MOTION) + 3 + 1)   # controls, hub, lambda, C_T target
        y = ca.reshape(z[:n * nh], n, nh)
        lam = z[n * nh:n * nh + ni] if ni else p[3 + len(HUB_MOTION):3 + len(HUB_MOTION) + 3]
        controls = p[:3]
        if thrust_target:
            controls = ca.vertcat(z[-1], p[1:3])
        hub = p[3:3 + len(HUB_MOTION)]
        q = ca.mtimes(y, ca.DM(basis))
        qd = omega * ca.mtimes(y, ca.DM(d1))
        qdd = omega**2 * ca.mtimes(y, ca.DM(d2))
        mapped = self.blade_terms.map(n_azimuth)
        res, force, moment, forcing = mapped(q, qd, qdd, ca.DM(psi).T, controls, hub, lam)
        nb = self.data.n_blades
        mean_forcing = nb * ca.mtimes(forcing, ca.DM(np.full((n_azimuth, 1), 1.0 / n_azimuth)))
        # Scale the modal equations by the blade's inertia so all rows are O(1).
        scale = 1.0 / self._modal_scale()
        eqs = [ca.vec(scale * ca.mtimes(res, ca.DM(weights)))]
        if ni:
            omega_r = omega * self.data.radius
            eqs.append(pitt_peters.pitt_peters_residual(
                ca.DM.zeros(3), lam, mean_forcing, hub[0] / omega_r, hub[1] / omega_r,
                -hub[2] / omega_r, self.data.direction))
        if thrust_target:
            eqs.append(mean_forcing[0] - p[-1])
        g = ca.vertcat(*eqs)
        mean = ca.DM(np.full((n_azimuth, 1), 1.0 / n_azimuth))
        loads = nb * ca.vertcat(ca.mtimes(force, mean), ca.mtimes(moment, mean))
        function = ca.Function("trim", [z, p], [g, ca.jacobian(g, z), mean_forcing, loads])
        self._trim_functions[key] = function
        return function

    def _modal_scale(self) -> float:
        omega = self.data.rotation_speed
        if isinstance(self.blade, RigidFlapBlade):
            return max(self.blade.flap_inertia * omega**2, 1e-12)
        mass, _, _ = self.blade.modal.linear_matrices(rotation_speed=omega)
        return max(float(np.max(np.abs(np.diag(mass)))) * omega**2, 1e-12)

    def trim(self, collective: float | None = None, thrust_coefficient: float | None = None,
             cyclic: Sequence[float] = (0.0, 0.0), hub=None, inflow=None,
             n_harmonics: int = 2, n_azimuth: int | None = None, tolerance: float = 1e-11,
             max_iterations: int = 50, initial=None) -> TrimResult:
        """Harmonic-balance trim of blade motion and inflow (Sec. 3.4.2-3.4.3).

        Parameters
        ----------
        collective : float, optional
            ``theta_0``, rad (give this or ``thrust_coefficient``).
        thrust_coefficient : float, optional
            Target aerodynamic ``C_T``; ``theta_0`` becomes an unknown.
        cyclic : (float, float)
            ``theta_1c, theta_1s``, rad.
        hub : array_like, optional
            15-vector :data:`HUB_MOTION` (default hover, no gravity); see :meth:`hub_motion`.
        inflow : array_like, optional
            Prescribed ``(lambda_0, lambda_s, lambda_c)`` (``inflow: prescribed`` only).
        n_harmonics : int
            Harmonics per blade mode, N_h.
        n_azimuth : int, optional
            Azimuth samples of the residual integrals (default ``max(24, 4 N_h + 4)``).
        tolerance : float
            Max-norm of the (scaled) trim equations.
        max_iterations : int
        initial : TrimResult, optional
            Start from a previous solution.

        Returns
        -------
        TrimResult

        Raises
        ------
        TrimError
            Newton's method did not converge (the message gives the residual reached).
        """
        if (collective is None) == (thrust_coefficient is None):
            raise TrimError("give exactly one of collective or thrust_coefficient",
                            f"{self.data.name}: trim")
        n_azimuth = n_azimuth or max(24, 4 * n_harmonics + 4)
        target = thrust_coefficient is not None
        function = self._trim_function(n_harmonics, n_azimuth, target)
        n, ni, nh = self.n_modes, self.n_inflow, 2 * n_harmonics + 1
        hub = np.zeros(len(HUB_MOTION)) if hub is None else np.asarray(hub, float)
        if ni == 0 and inflow is None:
            inflow = np.zeros(3)
        p = np.concatenate([[collective or 0.0, cyclic[0], cyclic[1]], hub,
                            np.zeros(3) if inflow is None else np.asarray(inflow, float),
                            [thrust_coefficient or 0.0]])
        z = np.zeros(n * nh + ni + (1 if target else 0))
        if initial is not None and initial.harmonics.shape == (n, nh):
            z[:n * nh] = initial.harmonics.ravel(order="F")
            if ni:
                z[n * nh:n * nh + 3] = initial.inflow
            if target:
                z[-1] = initial.controls[0]
                if ni:
                    z[n * nh] = max(z[n * nh], math.sqrt(max(thrust_coefficient, 1e-6) / 2.0))
        else:
            if ni:
                ct_guess = thrust_coefficient if target else 0.008
                z[n * nh] = math.sqrt(max(ct_guess, 1e-6) / 2.0)
            if target:
                z[-1] = math.radians(8.0)
        started = time.perf_counter()
        norm = np.inf
        increases = 0
        for iteration in range(1, max_iterations + 1):
            g, jac, _, _ = function(z, p)
            g, jac = np.array(g).ravel(), np.array(jac)
            norm = float(np.max(np.abs(g)))
            if norm < tolerance:
                break
            try:
                step = np.linalg.solve(jac, -g)
            except np.linalg.LinAlgError:
                raise TrimError("singular trim Jacobian (check the rotor data and flight "
                                "condition)", f"{self.data.name}: trim") from None
            # Non-monotone Newton: the trim equations mix units, so a full step may raise the
            # max-norm once before converging quadratically; backtrack only on non-finite
            # residuals, on a negative hover inflow, or on repeated large growth.
            scale = 1.0
            for _ in range(30):
                trial = z + scale * step
                hovering = abs(hub[0]) + abs(hub[1]) == 0.0 and hub[2] >= 0.0
                if ni and hovering and trial[n * nh] <= 0.0:
                    scale *= 0.5
                    continue
                g_trial = np.array(function(trial, p)[0]).ravel()
                trial_norm = float(np.max(np.abs(g_trial))) if np.all(np.isfinite(g_trial)) \
                    else np.inf
                if trial_norm < norm or (trial_norm < 1e3 * norm and increases < 3):
                    increases = increases + 1 if trial_norm >= norm else 0
                    break
                scale *= 0.5
            z = trial
        else:
            g = np.array(function(z, p)[0]).ravel()
            norm = float(np.max(np.abs(g)))
            if not norm < tolerance * 1e3:
                raise TrimError(f"harmonic-balance trim did not converge in {max_iterations} "
                                f"iterations (residual {norm:.3g}); try a smaller thrust, a "
                                f"different collective or more iterations",
                                f"{self.data.name}: trim")
        _, _, forcing, loads = function(z, p)
        harmonics = z[:n * nh].reshape((n, nh), order="F")
        lam = z[n * nh:n * nh + ni] if ni else p[3 + len(HUB_MOTION):3 + len(HUB_MOTION) + 3]
        controls = np.array([z[-1] if target else collective, cyclic[0], cyclic[1]], float)
        forcing = np.array(forcing).ravel()
        return TrimResult(harmonics, np.array(lam, float), controls, hub, float(forcing[0]),
                          forcing, np.array(loads).ravel(), norm, iteration,
                          time.perf_counter() - started)

    # -- linearization -------------------------------------------------------------------------

    def operating_point(self, trim: TrimResult, psi: float):
        """``(xdot, x, u)`` on the trimmed orbit with blade 1 at azimuth ``psi`` (rad)."""
        nb, n = self.data.n_blades, self.n_modes
        omega = self.data.rotation_speed
        pos, vel, acc = [], [], []
        for b in range(nb):
            psi_b = psi + 2.0 * math.pi * b / nb
            y = trim.harmonics
            c0, c1, c2 = _basis_at(psi_b, trim.n_harmonics)
            pos.append(y @ c0)
            vel.append(omega * (y @ c1))
            acc.append(omega**2 * (y @ c2))
        x = np.concatenate(pos + vel + ([trim.inflow] if self.n_inflow else []))
        xd = np.concatenate(vel + acc + ([np.zeros(3)] if self.n_inflow else []))
        u = self.input_vector(trim.controls, trim.hub, None if self.n_inflow else trim.inflow)
        return xd, x, u

    def jacobian_function(self) -> ca.Function:
        """``(xdot, x, u, psi) -> (E, F, G, C', C, D)``: exact Jacobians of the residual and of
        the outputs (Eqns. 3.87-3.89)."""
        if self._jacobians is None:
            xd, x, u, psi = self._symbols
            r = self.residual(xd, x, u, psi)
            y = self.outputs(xd, x, u, psi)
            # One Jacobian of (r, y) with respect to (xdot, x, u), so CasADi colours and
            # shares the whole graph once; common subexpressions are merged.
            jac = ca.jacobian(ca.vertcat(r, y), ca.vertcat(xd, x, u))
            nr, nx = r.shape[0], xd.shape[0]
            cuts = (slice(0, nx), slice(nx, 2 * nx), slice(2 * nx, jac.shape[1]))
            blocks = [jac[:nr, c] for c in cuts] + [jac[nr:, c] for c in cuts]
            self._jacobians = ca.Function(
                f"{self.data.name}_jacobians", [xd, x, u, psi], blocks,
                ["xdot", "x", "u", "psi"], ["E", "F", "G", "C_prime", "C", "D"],
                {"cse": True})
        return self._jacobians

    def linearize(self, trim: TrimResult, n_azimuth: int | None = None) -> RotorLinearization:
        """Exact linearization over azimuth, MBC transform and azimuth average (Sec. 3.5-3.6).

        Parameters
        ----------
        trim : TrimResult
            Operating point.
        n_azimuth : int, optional
            Azimuths per revolution (default ``max(4 N_b, 4 N_h + 4)``).

        Returns
        -------
        RotorLinearization
            With ``model`` in multi-blade coordinates (states ``<coord>_0``, ``_1c``, ``_1s``,
            ..., ``_d``, their ``_dot`` rates, then inflow); inputs as :attr:`inputs`,
            outputs :data:`OUTPUTS`.
        """
        nb, n = self.data.n_blades, self.n_modes
        n_azimuth = n_azimuth or max(4 * nb, 4 * trim.n_harmonics + 4)
        jac = self.jacobian_function()
        omega = self.data.rotation_speed
        azimuths = 2.0 * math.pi * np.arange(n_azimuth) / n_azimuth
        nx = len(self.states)
        a_f, a_r, b_f, c_f, d_f = [], [], [], [], []
        seconds = 0.0
        for psi in azimuths:
            xd, x, u = self.operating_point(trim, psi)
            started = time.perf_counter()
            e, f, g, cp, c, d = (np.array(m) for m in jac(xd, x, u, psi))
            seconds += time.perf_counter() - started
            a = -np.linalg.solve(e, f)
            b = -np.linalg.solve(e, g)
            t, t_dot = self.mbc_transform(psi)
            t_inv = np.linalg.inv(t)
            a_r.append(a)
            a_f.append(t_inv @ (a @ t - omega * t_dot))
            b_f.append(t_inv @ b)
            c_f.append((cp @ a + c) @ t)
            d_f.append(cp @ b + d)
        a_f, a_r = np.array(a_f), np.array(a_r)
        mean = a_f.mean(axis=0)
        content = float(np.max(np.abs(a_f - mean)) / max(np.max(np.abs(mean)), 1e-300))
        coords = mbc_coordinate_names(self.blade.coordinates, nb)
        states = tuple(coords + [f"{c}_dot" for c in coords]
                       + list(pitt_peters.INFLOW_STATES[:self.n_inflow]))
        assert len(states) == nx
        model = LinearModel(mean, np.mean(b_f, axis=0), np.mean(c_f, axis=0),
                            np.mean(d_f, axis=0), states=states, inputs=self.inputs,
                            outputs=OUTPUTS, name=f"{self.data.name}_mbc",
                            metadata={"source": "workbench.aircraft.rotor.linearize",
                                      "n_blades": nb, "n_azimuth": int(n_azimuth),
                                      "rotation_speed": omega,
                                      "periodic_content": content})
        return RotorLinearization(model, content, a_f, a_r, azimuths, seconds)

    def mbc_transform(self, psi: float) -> tuple[np.ndarray, np.ndarray]:
        """Full-state MBC matrices ``T`` and ``dT/dpsi`` at blade-1 azimuth ``psi``
        (Eqns. 3.76-3.77; multiply ``dT/dpsi`` by Omega for ``T_dot``)."""
        nb, n = self.data.n_blades, self.n_modes
        td, td1, td2 = mbc_matrices(psi, nb, n)
        size = nb * n
        t = np.eye(len(self.states))
        t_dot = np.zeros_like(t)
        omega = self.data.rotation_speed
        t[:size, :size] = td
        t[size:2 * size, size:2 * size] = td
        t[size:2 * size, :size] = omega * td1
        t_dot[:size, :size] = td1
        t_dot[size:2 * size, size:2 * size] = td1
        t_dot[size:2 * size, :size] = omega * td2
        return t, t_dot


def _basis_at(psi: float, n_harmonics: int):
    c0, c1, c2 = [1.0], [0.0], [0.0]
    for k in range(1, n_harmonics + 1):
        c, s = math.cos(k * psi), math.sin(k * psi)
        c0 += [c, s]
        c1 += [-k * s, k * c]
        c2 += [-k * k * c, -k * k * s]
    return np.array(c0), np.array(c1), np.array(c2)


# ---------------------------------------------------------------------------------------------
# YAML
# ---------------------------------------------------------------------------------------------

ROTOR_FIELDS = ("name", "units", "n_blades", "radius", "rotation_speed", "direction", "density",
                "speed_of_sound", "gravity", "root", "hinge_offset", "hinge_spring", "precone",
                "pitch_flap_coupling", "inflow", "tip_loss", "yawed_flow", "quasi_steady",
                "n_gauss", "n_harmonics", "n_azimuth", "blade", "structure", "airfoils")
STATION_FIELDS = ("r", "chord", "twist", "airfoil", "mass_per_length", "ac_offset")


def _number(mapping, key, default=None, positive=False, minimum=None, maximum=None):
    if key not in mapping:
        if default is None:
            raise ConfigError(f"missing required field {key!r}", where(mapping))
        return default
    value = mapping[key]
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise ConfigError(f"expected a finite number, got {value!r}", where(mapping, key))
    if positive and not value > 0:
        raise ConfigError(f"must be positive, got {value!r}", where(mapping, key))
    if minimum is not None and value < minimum:
        raise ConfigError(f"must be >= {minimum:g}, got {value!r}", where(mapping, key))
    if maximum is not None and value > maximum:
        raise ConfigError(f"must be <= {maximum:g}, got {value!r}", where(mapping, key))
    return float(value)


def rotor_from_mapping(mapping: Any, base: Path | None = None) -> tuple[RotorData, dict]:
    """Validate a (located) rotor mapping; see :func:`load_rotor`.

    Returns
    -------
    RotorData
    dict
        Analysis options ``n_harmonics``, ``n_azimuth``, ``gravity`` (m/s^2).
    """
    if not isinstance(mapping, dict):
        raise ConfigError("expected a rotor mapping", where(mapping))
    check_keys(mapping, ROTOR_FIELDS)
    blade = require(mapping, "blade", dict)
    check_keys(blade, ("stations",))
    stations = require(blade, "stations", list)
    if len(stations) < 2:
        raise ConfigError("need at least two blade stations (root cut-out and tip)",
                          where(blade, "stations"))
    columns = {k: [] for k in STATION_FIELDS}
    for i, st in enumerate(stations):
        if not isinstance(st, dict):
            raise ConfigError("each station must be a mapping", where(stations, i))
        check_keys(st, STATION_FIELDS)
        columns["r"].append(_number(st, "r", minimum=0.0))
        if i and columns["r"][-1] <= columns["r"][-2]:
            raise ConfigError(f"blade stations must be in increasing r: r = "
                              f"{columns['r'][-1]:g} follows r = {columns['r'][-2]:g}",
                              where(st, "r"))
        columns["chord"].append(_number(st, "chord", positive=True))
        columns["twist"].append(_number(st, "twist", 0.0))
        columns["mass_per_length"].append(_number(st, "mass_per_length", 0.0, minimum=0.0))
        columns["ac_offset"].append(_number(st, "ac_offset", 0.0))
        columns["airfoil"].append(as_text(st, "airfoil", default="default"))
    airfoils = {}
    airfoil_block = mapping.get("airfoils") or {}
    if not isinstance(airfoil_block, dict):
        raise ConfigError("airfoils must be a mapping of name -> airfoil",
                          where(mapping, "airfoils"))
    for name, entry in airfoil_block.items():
        airfoils[name] = airfoil_from_mapping(check_name(name, where(airfoil_block, name)), entry, base)
    if not airfoils:
        airfoils["default"] = analytic_airfoil("default")
    for i, name in enumerate(columns["airfoil"]):
        if name not in airfoils:
            raise ConfigError(f"unknown airfoil {name!r} (known: {', '.join(airfoils)})",
                              where(stations[i], "airfoil") if "airfoil" in stations[i]
                              else where(stations, i))
    radius = _number(mapping, "radius", positive=True, maximum=MAX_RADIUS)
    for i, chord in enumerate(columns["chord"]):
        if chord > radius:
            raise ConfigError(f"chord {chord:g} is longer than the radius {radius:g}: not a blade",
                              where(stations[i], "chord"))
    if abs(columns["r"][-1] - radius) > 1e-9 * radius:
        raise ConfigError(f"last blade station r = {columns['r'][-1]:g} must equal the radius "
                          f"{radius:g}", where(stations[-1], "r"))
    station_data = BladeStations(
        np.array(columns["r"]), np.array(columns["chord"]), np.array(columns["twist"]),
        tuple(columns["airfoil"]), np.array(columns["mass_per_length"]),
        np.array(columns["ac_offset"]))
    direction = mapping.get("direction", "counterclockwise")
    if direction not in ("counterclockwise", "clockwise"):
        raise ConfigError(f"direction must be counterclockwise or clockwise, got {direction!r}",
                          where(mapping, "direction"))
    root = mapping.get("root", "articulated")
    if root not in ROOTS:
        raise ConfigError(f"unknown root {root!r} (known: {', '.join(ROOTS)})",
                          where(mapping, "root"))
    inflow = mapping.get("inflow", "pitt_peters")
    if inflow not in INFLOW_MODELS:
        raise ConfigError(f"unknown inflow {inflow!r} (known: {', '.join(INFLOW_MODELS)})",
                          where(mapping, "inflow"))
    n_blades = as_integer(mapping, "n_blades", low=1, high=MAX_BLADES)
    rotation_speed = _number(mapping, "rotation_speed", positive=True)
    if rotation_speed * radius > MAX_TIP_SPEED:
        raise ConfigError(f"tip speed Omega R = {rotation_speed * radius:g} is above "
                          f"{MAX_TIP_SPEED:g} (m/s or ft/s): no rotor tip moves that fast",
                          where(mapping, "rotation_speed"))
    units = as_text(mapping, "units", default="SI")
    if units.upper() not in ("SI", "US"):
        raise ConfigError(f"units must be SI or US, got {units!r}", where(mapping, "units"))
    options = dict(
        n_blades=n_blades, radius=radius,
        rotation_speed=rotation_speed,
        stations=station_data, airfoils=airfoils,
        direction=1 if direction == "counterclockwise" else -1, root=root,
        hinge_offset=_number(mapping, "hinge_offset", 0.0, minimum=0.0),
        hinge_spring=_number(mapping, "hinge_spring", 0.0, minimum=0.0),
        precone=_number(mapping, "precone", 0.0, minimum=-math.pi / 2, maximum=math.pi / 2),
        pitch_flap_coupling=_number(mapping, "pitch_flap_coupling", 0.0),
        density=_number(mapping, "density", 1.225, minimum=0.0),
        speed_of_sound=_number(mapping, "speed_of_sound", 340.0, positive=True),
        inflow=inflow, name=check_name(as_text(mapping, "name", default="rotor"), where(mapping, "name")),
        units=units)
    for flag in ("tip_loss", "yawed_flow", "quasi_steady"):
        if flag in mapping:
            if not isinstance(mapping[flag], bool):
                raise ConfigError("expected true or false", where(mapping, flag))
            options[flag] = mapping[flag]
    options["n_gauss"] = as_integer(mapping, "n_gauss", default=12, low=2, high=MAX_GAUSS_POINTS)
    if options["hinge_offset"] >= radius:
        raise ConfigError("hinge_offset must be smaller than the radius",
                          where(mapping, "hinge_offset"))
    if root == "hingeless":
        from workbench.aircraft.beam import Beam
        from workbench.aircraft.beam_data import beam_data_from_mapping

        structure = require(mapping, "structure", dict)
        check_keys(structure, ("beam", "n_modes", "modal_damping"))
        beam_data, beam_options = beam_data_from_mapping(require(structure, "beam", dict))
        # a cantilevered beam of n elements has 6 n free DOFs, so at most that many modes
        options["n_modes"] = as_integer(structure, "n_modes", default=2, low=1,
                                        high=6 * beam_options["n_elements"])
        options["modal_damping"] = _number(structure, "modal_damping", 0.0, minimum=0.0, maximum=1.0)
        tip = beam_options["elastic_offset"] + beam_data.length * math.cos(beam_options["precone"])
        if abs(tip - radius) > 1e-6 * radius:
            raise ConfigError(f"beam ends at r = {tip:g}, not at the radius {radius:g}",
                              where(structure, "beam"))
        options["beam"] = Beam(beam_data, name=options["name"] + "_blade", **beam_options)
    elif "structure" in mapping:
        raise ConfigError("structure is for hingeless rotors; set root: hingeless",
                          where(mapping, "structure"))
    n_harmonics = as_integer(mapping, "n_harmonics", default=2, low=1, high=MAX_HARMONICS)
    # the 2 N_h + 1 harmonics of a blade coordinate are independent on N_psi azimuth samples
    # only when N_psi > 2 N_h (otherwise the trim Jacobian is singular)
    n_azimuth = as_integer(mapping, "n_azimuth", default=0, low=0, high=MAX_AZIMUTHS)
    if 0 < n_azimuth <= 2 * n_harmonics:
        raise ConfigError(f"n_azimuth must exceed 2 n_harmonics = {2 * n_harmonics} (or be 0 for "
                          f"the default)", where(mapping, "n_azimuth"))
    analysis = {"n_harmonics": n_harmonics, "n_azimuth": n_azimuth or None,
                "gravity": _number(mapping, "gravity", 0.0, minimum=-MAX_GRAVITY, maximum=MAX_GRAVITY)}
    return RotorData(**options), analysis


def load_rotor(path: str | Path) -> tuple[Rotor, dict]:
    """Read a rotor YAML file (root key ``rotor:``, see ``models/rotors/*.yaml``).

    Returns
    -------
    Rotor
    dict
        Analysis options (``n_harmonics``, ``n_azimuth``, ``gravity``).

    Raises
    ------
    ConfigError
        ``file:line: field ...: what is wrong`` for any bad entry.
    """
    path = Path(path)
    document = load_yaml(path)
    mapping = document.get("rotor", document) if isinstance(document, dict) else document
    data, analysis = rotor_from_mapping(mapping, base=path.parent)
    try:
        return Rotor(data), analysis
    except ModelError as exc:
        raise ConfigError(exc.message, str(path)) from None


#: Largest advance ratio an isolated-rotor trim accepts (``design rotor --mu``).
MAX_ADVANCE_RATIO = 1.0
#: Advance ratio above which the trim warns (reverse flow covers r/R < mu of the retreating blade;
#: the model keeps sgn(U_T) in its blade forces, Eqns 2.107-2.109, but its quasi-steady airfoil
#: data and Pitt-Peters inflow lose accuracy there).
ADVANCE_RATIO_WARNING = 0.5


def rotor_command(path: str | Path, thrust_lb: float | None = None,
                  collective_deg: float | None = None, mu: float = 0.0) -> dict:
    """Trim an isolated rotor from its YAML file (``design rotor ROTOR.yaml ...``).

    Parameters
    ----------
    path : path-like
        Rotor YAML file.
    thrust_lb : float, optional
        Thrust target, lb (converted to N for ``units: SI`` files; US files are in lbf).
    collective_deg : float, optional
        Collective pitch, deg (default 8 deg when no thrust is given).
    mu : float
        Advance ratio (hub moving forward along the shaft x axis, shaft normal to the flight
        path).

    Returns
    -------
    dict
        Printable trim summary: collective (deg), aerodynamic thrust (file force unit; the hub
        force also carries the blade weight), C_T, C_T/sigma,
        inflow, flapping harmonics of blade 1 (deg for articulated blades), mean hub forces
        and moments, power, residual, iterations.

    Raises
    ------
    ConfigError, TrimError
        Bad file (located), an advance ratio outside [0, :data:`MAX_ADVANCE_RATIO`], or a trim
        that does not converge (a :class:`WorkbenchWarning` above :data:`ADVANCE_RATIO_WARNING`).
    """
    if not (isinstance(mu, (int, float)) and math.isfinite(mu) and 0.0 <= mu <= MAX_ADVANCE_RATIO):
        raise ConfigError(f"advance ratio (--mu) must be a number in [0, {MAX_ADVANCE_RATIO:g}], got {mu!r}: "
                          f"beyond mu = 1 the whole retreating blade is in reverse flow (a slowed-rotor "
                          f"regime) for which this model's quasi-steady airfoil aerodynamics and "
                          f"Pitt-Peters inflow are not meant", "command line")
    for label, value, bound in (("--collective", collective_deg, 90.0), ("--thrust", thrust_lb, math.inf)):
        if value is not None and not (math.isfinite(value) and abs(value) < bound):
            raise ConfigError(f"{label} must be a finite number{' of magnitude below 90 deg' if bound < 1e9 else ''}, "
                              f"got {value!r}", "command line")
    rotor, analysis = load_rotor(path)
    data = rotor.data
    if thrust_lb is not None and collective_deg is not None:
        raise ConfigError("give either --thrust or --collective, not both", str(path))
    if mu > ADVANCE_RATIO_WARNING:
        warnings.warn(WorkbenchWarning(f"{path}: advance ratio {mu:g} > {ADVANCE_RATIO_WARNING:g}: the reverse-flow "
                                       f"region (r/R < mu on the retreating blade) is large; the quasi-steady airfoil "
                                       f"aerodynamics and Pitt-Peters inflow are less accurate there: treat "
                                       f"the trim as indicative"))
    hub = rotor.hub_motion(mu=mu, gravity=analysis["gravity"])
    norm = data.density * math.pi * data.radius**2 * (data.rotation_speed * data.radius) ** 2
    kwargs = dict(hub=hub, n_harmonics=analysis["n_harmonics"], n_azimuth=analysis["n_azimuth"])
    if data.inflow == "prescribed":
        kwargs["inflow"] = np.zeros(3)
    if thrust_lb is not None:
        thrust = thrust_lb * (LB_TO_N if data.units.upper() == "SI" else 1.0)
        if norm <= 0.0:
            raise ConfigError("a thrust target needs a positive air density", str(path))
        # Start Newton from the blade motion of a moderate collective.
        first = rotor.trim(collective=math.radians(10.0), **kwargs)
        result = rotor.trim(thrust_coefficient=thrust / norm, initial=first, **kwargs)
    else:
        result = rotor.trim(collective=math.radians(8.0 if collective_deg is None
                                                    else collective_deg), **kwargs)
    loads = result.hub_loads
    angle = (lambda v: float(np.degrees(v))) if data.root == "articulated" else float
    harmonics = {f"{c}_{lbl}": angle(result.harmonics[k, j])
                 for k, c in enumerate(rotor.blade.coordinates)
                 for j, lbl in enumerate(_harmonic_labels(result.n_harmonics))}
    return {
        "rotor": data.name, "root": data.root, "n_blades": data.n_blades, "mu": mu,
        "collective_deg": float(np.degrees(result.controls[0])),
        "thrust": float(result.thrust_coefficient * norm), "thrust_unit": "N" if data.units.upper() == "SI" else "lbf",
        "C_T": result.thrust_coefficient,
        "C_T_over_sigma": float(result.thrust_coefficient / data.solidity),
        "inflow": dict(zip(pitt_peters.INFLOW_STATES, map(float, result.inflow))),
        "blade_harmonics": harmonics,
        "hub_forces": dict(zip(("F_x", "F_y", "F_z"), map(float, loads[:3]))),
        "hub_moments": dict(zip(("M_x", "M_y", "M_z"), map(float, loads[3:]))),
        "power": float(data.direction * loads[5] * data.rotation_speed),
        "residual": result.residual_norm, "iterations": result.iterations,
    }


def _harmonic_labels(n_harmonics: int) -> list[str]:
    labels = ["0"]
    for k in range(1, n_harmonics + 1):
        labels += [f"{k}c", f"{k}s"]
    return labels
