"""Rigid fuselage 6-DOF with Euler kinematics (Eqns. 2.22-2.30) and rigid masses.

Reading of the reference equations
----------------------------------
* Eqns. 2.22-2.24 (body axes x forward, y right, z down; gravity ``g`` down):
  ``X = m (u' + q w - r v) + m g sin(theta)``,
  ``Y = m (v' + r u - p w) - m g sin(phi) cos(theta)``,
  ``Z = m (w' + p v - q u) - m g cos(phi) cos(theta)``; i.e. ``m (v' + w x v - g_b) = F``
  with ``g_b = g (-sin theta, sin phi cos theta, cos phi cos theta)``.
* Eqns. 2.25-2.27 are the components of ``J w' + w x (J w) = M`` with the full inertia
  tensor ``J = [[Ixx, -Ixy, -Ixz], [-Ixy, Iyy, -Iyz], [-Ixz, -Iyz, Izz]]`` (the OCR drops
  primes and squares; e.g. Eqn. 2.25 reads ``L = Ixx p' - (Iyy - Izz) q r - Ixz (p q + r')
  + Ixy (p r - q') - Iyz (q^2 - r^2)``, which is the first row of that vector equation).
* Eqns. 2.28-2.30: ``phi' = p + q tan(theta) sin(phi) + r tan(theta) cos(phi)``,
  ``theta' = q cos(phi) - r sin(phi)``, ``psi' = (q sin(phi) + r cos(phi)) / cos(theta)``.
* Sec. 2.4: the mass and inertia on the left are the rigid fuselage's only; every other body
  (wings, nacelles, rotors, masses) brings its inertia through the loads it passes to the CG
  (Eqn. 2.31). The equations are written at the fuselage origin; it is the aircraft CG when
  the file places the bodies so (the dissertation's choice), otherwise the rigid-body states
  are those of that reference point, still exact. ``Aircraft.mass_properties`` reports the
  composite CG.
* Climb rate (Eqn. 3.47 and the Euler transform, body to earth axes with z down):
  ``z_e' = -u sin(theta) + v sin(phi) cos(theta) + w cos(phi) cos(theta)``, so the output
  ``hdot = -z_e' = u sin(theta) - v sin(phi) cos(theta) - w cos(phi) cos(theta)`` (up
  positive, the model's length unit per s). Limiting cases: level attitude gives ``-w``; at
  ``phi = 0`` its linearization is ``sin(theta0) du - cos(theta0) dw + (u0 cos(theta0) +
  w0 sin(theta0)) dtheta`` (the last term vanishes in hover).
* Residual form of Sec. 2.8 (Eqn. 2.141): ``f = m (v' + w x v - g_b) - F = 0`` and
  ``f = J w' + w x J w - M = 0``; kinematic rows ``f = phi' - (...) = 0``.
"""
from __future__ import annotations

import casadi as ca
import numpy as np

from workbench.aircraft.tree import Body, BodySpec, FrameMotion, child_sum, cross
from workbench.config import as_mapping, as_number, as_vector, check_keys, where
from workbench.errors import ConfigError

#: Rigid-body states of Eqn. 2.32, in order.
RIGID_STATES = ("u", "v", "w", "p", "q", "r", "phi", "theta", "psi")


def inertia_tensor(Ixx: float, Iyy: float, Izz: float, Ixy: float = 0.0, Ixz: float = 0.0,
                   Iyz: float = 0.0) -> np.ndarray:
    """Inertia tensor (kg m^2) from moments and products (products with the minus sign)."""
    return np.array([[Ixx, -Ixy, -Ixz], [-Ixy, Iyy, -Iyz], [-Ixz, -Iyz, Izz]], dtype=float)


def gravity_body(phi, theta, g: float):
    """Gravity in body axes, m/s^2 (Eqns. 2.22-2.24)."""
    return g * ca.vertcat(-ca.sin(theta), ca.sin(phi) * ca.cos(theta),
                          ca.cos(phi) * ca.cos(theta))


def euler_rates(p, q, r, phi, theta):
    """Euler angle rates of Eqns. 2.28-2.30, rad/s."""
    return ca.vertcat(p + q * ca.tan(theta) * ca.sin(phi) + r * ca.tan(theta) * ca.cos(phi),
                      q * ca.cos(phi) - r * ca.sin(phi),
                      (q * ca.sin(phi) + r * ca.cos(phi)) / ca.cos(theta))


def climb_rate(u, v, w, phi, theta):
    """Inertial climb rate (up positive) from body velocities and Euler angles.

    ``hdot = u sin(theta) - v sin(phi) cos(theta) - w cos(phi) cos(theta)``: minus the earth
    z (down) component of the body velocity (Euler 3-2-1 transform, Eqns. 2.28-2.30 frame).

    Parameters
    ----------
    u, v, w : velocity components, body axes (length unit / s)
    phi, theta : roll and pitch attitude (rad)
    """
    return (u * ca.sin(theta) - v * ca.sin(phi) * ca.cos(theta)
            - w * ca.cos(phi) * ca.cos(theta))


_INERTIA = ("Ixx", "Iyy", "Izz", "Ixy", "Ixz", "Iyz")


def mass_data(spec: BodySpec, where_default: str) -> tuple[float, np.ndarray, np.ndarray]:
    """Mass, inertia tensor and CG of a rigid body from its ``mass``, ``inertia`` and ``cg`` fields.

    Parameters
    ----------
    spec : BodySpec
        The body; ``data`` holds ``mass`` (kg, >= 0), ``inertia`` ({Ixx, Iyy, Izz} >= 0 and
        products, kg m^2, about the CG) and ``cg`` (m, own frame).
    where_default : str
        Location for messages about missing fields.

    Returns
    -------
    mass : float
    inertia : ndarray, shape (3, 3)
        Positive semi-definite (checked).
    cg : ndarray, shape (3,)

    Raises
    ------
    ConfigError
        A negative mass or moment, an unknown inertia field, an indefinite tensor (located).
    """
    data = spec.data
    mass = as_number(data, "mass", where_default, default=0.0, low=0.0)
    at = where(data, "inertia", where_default)
    moments = as_mapping(data, "inertia", where_default, default={})
    check_keys(moments, _INERTIA, at)
    J = inertia_tensor(**{k: as_number(moments, k, at, default=0.0, low=0.0 if k in _INERTIA[:3] else -np.inf)
                          for k in _INERTIA})
    if np.any(np.linalg.eigvalsh(J) < -1e-9 * max(1.0, np.abs(J).max())):
        raise ConfigError("inertia tensor is not positive semi-definite", at)
    cg = np.array(as_vector(data, "cg", 3, where_default, default=(0.0, 0.0, 0.0)))
    return mass, J, cg


class Fuselage(Body):
    """The root body: rigid fuselage with 6-DOF equations and Euler kinematics.

    Parameters
    ----------
    spec : BodySpec
        ``data``: ``mass`` (kg), ``inertia`` {Ixx, Iyy, Izz, Ixy, Ixz, Iyz} (kg m^2) about
        the CG in body axes, optional ``aero`` (:class:`workbench.aircraft.airframe.
        FuselageAero` data).
    aero : FuselageAero or None
        Lumped fuselage aerodynamics (Sec. 2.2 assumption 4).
    """

    group = "rigid"
    state_names = RIGID_STATES

    def __init__(self, spec: BodySpec, aero=None):
        super().__init__(spec)
        self.mass, self.inertia, cg = mass_data(spec, spec.location)
        if np.any(cg != 0.0):
            raise ConfigError("the fuselage origin is the aircraft CG (Sec. 2.1.2); give "
                              "cg: [0, 0, 0] and place the other bodies relative to it",
                              where(spec.data, "cg", spec.location))
        if self.mass <= 0.0:
            raise ConfigError("fuselage mass must be positive", where(spec.data, "mass", spec.location))
        self.aero = aero
        self.actuators = tuple(aero.actuators) if aero is not None else ()

    def root_motion(self, ctx) -> FrameMotion:
        """Motion of the body axes from the rigid-body states and rates."""
        s, d = ctx.state, ctx.rate
        v = ca.vertcat(s("u"), s("v"), s("w"))
        w = ca.vertcat(s("p"), s("q"), s("r"))
        v_dot = ca.vertcat(d("u"), d("v"), d("w"))
        w_dot = ca.vertcat(d("p"), d("q"), d("r"))
        return FrameMotion(S=ca.SX.eye(3), position=ca.SX.zeros(3), velocity=v,
                           acceleration=v_dot + cross(w, v), omega=w, alpha=w_dot,
                           gravity=gravity_body(s("phi"), s("theta"), ctx.gravity))

    def outputs(self, ctx, motion):
        """The inertial climb rate ``hdot`` (up positive, length unit / s): see the module
        docstring for the expression."""
        return [("hdot", climb_rate(*(ctx.state(s) for s in ("u", "v", "w", "phi", "theta"))))]

    def loads(self, ctx, motion, child_loads):
        F, M = child_sum(child_loads)
        if self.aero is not None:
            Fa, Ma = self.aero.loads(ctx, motion)
            F, M = F + Fa, M + Ma
        J = ca.DM(self.inertia)
        force_eq = self.mass * (motion.acceleration - motion.gravity) - F
        moment_eq = ca.mtimes(J, motion.alpha) + cross(motion.omega,
                                                       ca.mtimes(J, motion.omega)) - M
        s, d = ctx.state, ctx.rate
        kin = ca.vertcat(d("phi"), d("theta"), d("psi")) - euler_rates(
            s("p"), s("q"), s("r"), s("phi"), s("theta"))
        eqs = list(zip(RIGID_STATES, ca.vertsplit(ca.vertcat(force_eq, moment_eq, kin))))
        return ca.SX.zeros(3), ca.SX.zeros(3), eqs


class RigidMass(Body):
    """A rigid body fixed to its parent (store, engine, tip weight): inertial loads only.

    ``data``: ``mass`` (kg), ``cg`` (m, own frame, from the body origin), ``inertia`` about its
    CG in its own axes (kg m^2). Loads on the parent: ``F = -m (a_cg - g)``,
    ``M = cg x F - (J alpha + w x J w)`` plus its children (Sec. 2.7).
    """

    def __init__(self, spec: BodySpec):
        super().__init__(spec)
        self.mass, self.inertia, self.cg = mass_data(spec, spec.location)

    def loads(self, ctx, motion, child_loads):
        F, M = child_sum(child_loads)
        Fi, Mi = rigid_inertial_loads(self.mass, self.inertia, self.cg, motion)
        return F + Fi, M + Mi, []


def rigid_inertial_loads(mass: float, inertia: np.ndarray, cg, motion: FrameMotion,
                         cg_rate=None, cg_accel=None):
    """D'Alembert loads of a rigid body at the frame origin (own components), N and N m."""
    cg = ca.DM(np.asarray(cg, float)) if not isinstance(cg, ca.SX) else cg
    _, a = motion.point(cg, cg_rate, cg_accel)
    F = -mass * (a - motion.gravity)
    J = ca.DM(inertia)
    M = cross(cg, F) - (ca.mtimes(J, motion.alpha) + cross(motion.omega,
                                                           ca.mtimes(J, motion.omega)))
    return F, M
