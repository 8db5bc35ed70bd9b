"""Rotor frames and the kinematics of a blade point given the hub's motion (Eqns. 2.8-2.11,
2.33-2.54).

Frames (Sec. 2.1.4):

* non-rotating shaft ``NR``: x forward, y starboard, z **down** along the shaft;
* rotating shaft ``R`` of a blade at azimuth ``psi`` (from the tail, in the direction of
  rotation): ``n1`` outboard along the blade, ``n2`` in the direction the blade moves (lead),
  ``n3 = n1 x n2``. For a counter-clockwise rotor (standard frame, Sec. 2.1.3.1) ``n3`` points
  up and Eqn. 2.9 reads ``n1 = -cos psi x + sin psi y``, ``n2 = sin psi x + cos psi y``,
  ``n3 = -z``. For a clockwise rotor (non-standard frame, Fig. 2.3) ``n3`` points down:
  ``n1 = -cos psi x - sin psi y``, ``n2 = sin psi x - cos psi y``, ``n3 = z``. In both, the
  blade spins at ``+Omega`` about ``n3``, so one set of blade properties serves both rotors.
* preconed blade frame ``b`` (Eqn. 2.10): ``R`` rotated by the precone ``beta_p`` about
  ``-n2`` (tip up for ``n3`` up): ``n1_b = cos beta_p n1 + sin beta_p n3``,
  ``n3_b = -sin beta_p n1 + cos beta_p n3``.

Kinematics (Eqns. 2.39-2.54), written in the rotating frame ``R`` with the hub motion
(velocity ``v_h``, angular velocity ``omega_h``, acceleration ``a_h``, angular acceleration
``alpha_h``, all given in ``NR`` and rotated into ``R``):

    W     = omega_h + Omega n3                      (total angular velocity of R)
    W_dot = alpha_h + Omega omega_h x n3            (n3 is fixed in NR, which turns at omega_h)
    V_P   = v_h + W x R_B + (dR_B/dt)_R                                         (2.43-2.46)
    a_P   = a_h + W_dot x R_B + W x (W x R_B) + 2 W x (dR_B/dt)_R + (d2R_B/dt2)_R  (2.52-2.54)

``R_B(q)`` is the position of the point from the hub (Eqn. 2.37); its rates in ``R`` follow
from the generalised coordinates by exact differentiation: ``(dR/dt)_R = (dR/dq) q_dot``,
``(d2R/dt2)_R = (dR/dq) q_ddot + d/dq((dR/dq) q_dot) q_dot``. The hub position does not enter
an isolated rotor (no ground effect); the assembly passes it to other bodies.
"""
from __future__ import annotations

from dataclasses import dataclass

import casadi as ca
import numpy as np

from workbench.aircraft.tree import cross

#: Hub-motion input layout (non-rotating shaft axes): velocity (m/s), angular velocity (rad/s),
#: acceleration (m/s^2), angular acceleration (rad/s^2), gravity (m/s^2).
HUB_MOTION = ("u_h", "v_h", "w_h", "p_h", "q_h", "r_h", "ax_h", "ay_h", "az_h",
              "pdot_h", "qdot_h", "rdot_h", "g_x", "g_y", "g_z")


def rotating_from_nonrotating(psi, direction: int = 1):
    """Rows ``n1, n2, n3`` of the rotating frame in non-rotating shaft components (Eqn. 2.9).

    Parameters
    ----------
    psi : float or casadi.SX
        Blade azimuth, rad.
    direction : {1, -1}
        +1 counter-clockwise (standard frame), -1 clockwise (non-standard frame).

    Returns
    -------
    casadi.SX, shape (3, 3)
        ``T`` with ``v_R = T v_NR`` (and ``v_NR = T^T v_R``).
    """
    c, s, d = ca.cos(psi), ca.sin(psi), float(direction)
    return ca.vertcat(ca.horzcat(-c, d * s, 0.0), ca.horzcat(s, d * c, 0.0),
                      ca.horzcat(0.0, 0.0, -d))


def precone_matrix(precone: float) -> np.ndarray:
    """Rows of the preconed blade frame in rotating-frame components (Eqn. 2.10), ``v_b = P v_R``."""
    c, s = np.cos(precone), np.sin(precone)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


@dataclass(frozen=True)
class HubMotion:
    """Hub motion rotated into a blade's rotating frame.

    Attributes
    ----------
    velocity, omega, acceleration, alpha, gravity : casadi.SX, shape (3,)
        In the rotating frame ``R`` (m/s, rad/s, m/s^2, rad/s^2, m/s^2); ``omega`` is the hub
        (shaft) rate without the rotor speed.
    spin : casadi.SX
        Total angular velocity ``W = omega + Omega n3``.
    spin_rate : casadi.SX
        Its inertial derivative ``alpha + Omega omega x n3``.
    """

    velocity: object
    omega: object
    acceleration: object
    alpha: object
    gravity: object
    spin: object
    spin_rate: object


def hub_motion_in_rotating(hub, psi, rotation_speed: float, direction: int = 1) -> HubMotion:
    """Rotate the 15-vector :data:`HUB_MOTION` (NR axes) into the rotating frame at ``psi``."""
    t = rotating_from_nonrotating(psi, direction)
    hub = ca.vec(hub)
    v, w, a, al, g = (ca.mtimes(t, hub[3 * i:3 * i + 3]) for i in range(5))
    axis = ca.DM([0.0, 0.0, 1.0])
    spin = w + rotation_speed * axis
    spin_rate = al + rotation_speed * cross(w, axis)
    return HubMotion(v, w, a, al, g, spin, spin_rate)


def point_kinematics(position, q, qdot, qddot, hub: HubMotion):
    """Absolute velocity and acceleration of a point from its position ``R_B(q)`` (Eqns. 2.43,
    2.52).

    Parameters
    ----------
    position : casadi.SX, shape (3,)
        Position from the hub in the rotating frame, an expression of ``q`` (m).
    q, qdot, qddot : casadi.SX
        Generalised coordinates and their rates.
    hub : HubMotion
        Hub motion in the rotating frame.

    Returns
    -------
    velocity, acceleration, relative_velocity : casadi.SX, shape (3,)
        Absolute velocity (m/s) and acceleration (m/s^2) in rotating-frame components, and the
        velocity relative to the rotating frame.
    """
    jac = ca.jacobian(position, q)
    rel_v = ca.mtimes(jac, qdot)
    rel_a = ca.mtimes(jac, qddot) + ca.mtimes(ca.jacobian(rel_v, q), qdot)
    w = hub.spin
    velocity = hub.velocity + cross(w, position) + rel_v
    acceleration = (hub.acceleration + cross(hub.spin_rate, position)
                    + cross(w, cross(w, position)) + 2.0 * cross(w, rel_v) + rel_a)
    return velocity, acceleration, rel_v
