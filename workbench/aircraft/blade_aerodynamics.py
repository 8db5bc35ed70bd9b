"""Quasi-steady blade-element aerodynamics of one blade section (Sec. 2.5.8, Eqns. 2.94-2.115).

At every Gauss point, from the absolute velocity of the elastic axis
(:mod:`~workbench.aircraft.blade_kinematics`) minus the inflow velocity
``lambda(r, psi) Omega R`` down the shaft:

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
"""
from __future__ import annotations

import math

import casadi as ca

from workbench.aircraft.airfoil import Airfoil
from workbench.aircraft.rotor_data import RotorData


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


def tip_loss_factor(n_blades: int, radius_ratio: float, inflow_ratio):
    """Prandtl's tip-loss factor ``(2/pi) acos(exp(-N_b (1 - r) / (2 |lambda|)))`` on the lift.

    Parameters
    ----------
    n_blades : int
    radius_ratio : float
        ``r/R`` of the section.
    inflow_ratio : casadi.SX
        Total flow through the disk over the tip speed, ``lambda_f + lambda_0`` (either sign:
        its magnitude sets the helix of the tip vortices; ``1e-8`` under the square root keeps
        the factor smooth through zero flow).
    """
    magnitude = ca.sqrt(inflow_ratio ** 2 + 1e-8)
    f = n_blades * (1.0 - radius_ratio) / (2.0 * magnitude)
    return (2.0 / math.pi) * ca.acos(ca.exp(-f))
