"""Pitt-Peters three-state dynamic inflow (dissertation Sec. 2.6, Eqn. 2.133; Sec. 3.4.3).

Reading of Eqn. 2.133 (garbled in the OCR), following Peters & HaQuang (1988), "Dynamic inflow
for practical applications", J. American Helicopter Society 33(4):

    M lambda' + L^-1 lambda = F,          ' = d/d(Omega t)

with states ``lambda = (lambda_0, lambda_s, lambda_c)`` and the inflow distribution over the disk
``lambda(r, psi) = lambda_0 + r (lambda_s sin psi + lambda_c cos psi)`` (Eqn. 2.132; ``r``
radius over R, ``psi`` the blade azimuth from the tail in the direction of rotation).

* Apparent mass ``M = diag(8/(3 pi), 16/(45 pi), 16/(45 pi))``.
* ``L^-1 = V Lt^-1`` with the mass-flow matrix ``V = diag(V_T, V_m, V_m)``,
  ``V_T = sqrt(mu^2 + lambda^2)``, ``V_m = (mu^2 + lambda (lambda + lambda_0)) / V_T``, where
  ``lambda = lambda_f + lambda_0`` is the total flow through the disk (``lambda_f`` the
  freestream part) and ``mu`` the in-plane advance ratio.
* Wake-skew gain matrix (wake skew ``chi`` from the shaft axis, ``tan chi = mu / lambda``,
  chi = 0 in hover), in wind axes (wind from ahead)::

      Lt = [[1/2,                  0,              15 pi/64 tan(chi/2)],
            [0,                    4/(1+cos chi),  0                  ],
            [15 pi/64 tan(chi/2),  0,              4 cos chi/(1+cos chi)]]

  For a wind from any in-plane direction the along-wind gradient gets ``4 cos chi/(1+cos chi)``
  and the cross-wind one ``4/(1+cos chi)``: with ``t = tan(chi/2) d`` (``d`` the unit vector of
  the wake's in-plane direction in the ``(lambda_s, lambda_c)`` plane) the gradient block is
  ``4/(1+cos chi) I - 4 t t^T`` and the coupling to lambda_0 is ``15 pi/64 t``. Writing
  ``t = mu_vec / (V_T + lambda)`` keeps every entry smooth through hover.
* Forcing ``F = (C_T, C_sin, C_cos)``: the aerodynamic thrust coefficient and the first
  azimuthal moments of the blade thrust, ``C_sin = sum int r sin(psi) dT / (rho A (Omega R)^2 R)``
  and likewise ``C_cos``. For a counter-clockwise rotor (seen from above) with the non-rotating
  shaft axes of Sec. 2.1.4.1 (x forward, y starboard, z down) ``C_sin = -C_L`` (roll moment,
  right side down positive) and ``C_cos = -C_M`` (pitch moment, nose up positive), so
  ``F = (C_T, -C_L, -C_M)`` as in Eqn. 2.133; for a clockwise rotor ``C_sin = +C_L``.

Signs: ``lambda`` is positive **down** through the disk (along the non-rotating shaft z axis);
``C_T`` positive up (opposite to z). In hover ``Lt = diag(1/2, 2, 2)``, ``V_T = |lambda_0|`` and
the steady solution is ``lambda_0 = sqrt(C_T / 2)`` (momentum theory); at fixed thrust the
lambda_0 equation ``M_11 lambda_0' + 2 lambda_0^2 = C_T`` has the time constant
``M_11 / (4 lambda_0)`` (in units of 1/Omega).

Negative thrust (``C_T < 0``: a rotor pushing the air up, e.g. little collective on a twisted
blade): the flow through the disk is up, ``lambda < 0``, and the rotor is the mirror image in
the disk plane of one with thrust ``-C_T``. The wake skew is measured from the direction the
wake leaves, ``tan chi = mu / |lambda|``, so ``Lt(mu, lambda) = Lt(mu, -lambda)``, and with
``V_T`` and ``V_m`` even in ``(lambda_f, lambda_0)`` the equations are odd: the steady hover
solution is momentum theory's ``2 |lambda_0| lambda_0 = C_T``, ``lambda_0 = -sqrt(-C_T / 2)``
(:func:`hover_inflow`). Exactly zero flow in hover (``C_T = 0``) is the one singular point of
the mass flow.

Wake-skew direction: with ``s = +1`` for counter-clockwise and ``-1`` for clockwise rotation and
the hub's air-relative in-plane velocity ``(mu_x, mu_y)`` (flight velocity over Omega R, shaft
axes), the skewed wake gives more downwash at the rear of the disk, ``psi = 0``, i.e. positive
``lambda_c`` in forward flight: ``d ~ (lambda_s, lambda_c) = (-s mu_y, mu_x) / mu``.

The equations are written in the non-rotating shaft (hub) plane rather than the tip-path plane
of Sec. 2.1.7: the tip-path plane needs the blades' first flap harmonics, which are not states
of an instantaneous residual. For hingeless rotors with small cyclic flapping the difference
is second order.
"""
from __future__ import annotations

import math

import casadi as ca
import numpy as np

#: Apparent-mass matrix of Pitt-Peters, Eqn. 2.133.
APPARENT_MASS = np.diag([8.0 / (3.0 * math.pi), 16.0 / (45.0 * math.pi), 16.0 / (45.0 * math.pi)])
#: State names, in order.
INFLOW_STATES = ("lambda_0", "lambda_s", "lambda_c")


def flow_parameters(mu_x, mu_y, lambda_f, lambda_0):
    """Advance ratio, total inflow and the Peters-HaQuang mass-flow parameters.

    Parameters
    ----------
    mu_x, mu_y : float or casadi.SX
        In-plane components of the hub's velocity relative to the air (flight velocity) over
        the tip speed Omega R, non-rotating shaft axes (x forward, y starboard).
    lambda_f : float or casadi.SX
        Freestream flow down through the disk over Omega R (positive in climb).
    lambda_0 : float or casadi.SX
        Uniform induced inflow state (positive down).

    Returns
    -------
    mu2, lam, V_T, V_m
        ``mu^2``, total inflow ``lambda_f + lambda_0``, total and mass-flow parameters (all
        dimensionless).
    """
    mu2 = mu_x**2 + mu_y**2
    lam = lambda_f + lambda_0
    v_t = ca.sqrt(mu2 + lam**2)
    v_m = (mu2 + lam * (lam + lambda_0)) / v_t
    return mu2, lam, v_t, v_m


def gain_matrix(mu_x, mu_y, lam, v_t, direction: int = 1):
    """Wake-skew gain matrix ``Lt`` (order lambda_0, lambda_s, lambda_c), see module docstring
    (``chi`` from the flow's magnitude ``|lam|``, so either sign of the flow through the disk).

    Parameters
    ----------
    mu_x, mu_y, lam, v_t : float or casadi.SX
        In-plane advance ratios, total inflow and ``V_T`` (dimensionless).
    direction : {1, -1}
        +1 counter-clockwise, -1 clockwise rotation (seen from above).

    Returns
    -------
    casadi.SX, shape (3, 3)
    """
    # (1 + cos chi) V_T with cos chi = |lambda| / V_T: the wake leaves the disk along the
    # flow through it, downward for lambda > 0 and upward for lambda < 0 (negative thrust,
    # the rotor's mirror image in the disk plane); lambda + V_T would vanish in a hover with
    # upward flow and make every gain 0/0.
    skew = v_t + ca.fabs(lam)
    t_s = -direction * mu_y / skew      # tan(chi/2) times the wake direction
    t_c = mu_x / skew
    k = 15.0 * math.pi / 64.0
    gradient = 4.0 * v_t / skew
    return ca.vertcat(
        ca.horzcat(0.5, k * t_s, k * t_c),
        ca.horzcat(k * t_s, gradient - 4.0 * t_s**2, -4.0 * t_s * t_c),
        ca.horzcat(k * t_c, -4.0 * t_s * t_c, gradient - 4.0 * t_c**2))


def pitt_peters_residual(lambda_rate, lambdas, forcing, mu_x, mu_y, lambda_f,
                         direction: int = 1):
    """Residual ``M lambda' + V Lt^-1 lambda - F`` of Eqn. 2.133 (zero on a solution).

    Parameters
    ----------
    lambda_rate : casadi.SX, shape (3,)
        ``d lambda / d(Omega t)``, i.e. the time derivative in 1/s divided by Omega.
    lambdas : casadi.SX, shape (3,)
        States ``(lambda_0, lambda_s, lambda_c)``.
    forcing : casadi.SX, shape (3,)
        ``(C_T, C_sin, C_cos)`` of the rotor's aerodynamic loads (module docstring).
    mu_x, mu_y, lambda_f : float or casadi.SX
        Flight condition (see :func:`flow_parameters`).
    direction : {1, -1}
        Rotation direction.

    Returns
    -------
    casadi.SX, shape (3,)
        Dimensionless residual (thrust-coefficient units).
    """
    lambdas = ca.vec(lambdas)
    _, lam, v_t, v_m = flow_parameters(mu_x, mu_y, lambda_f, lambdas[0])
    gains = gain_matrix(mu_x, mu_y, lam, v_t, direction)
    mass_flow = ca.vertcat(v_t, v_m, v_m)
    return (ca.mtimes(ca.DM(APPARENT_MASS), ca.vec(lambda_rate))
            + mass_flow * ca.solve(gains, lambdas) - ca.vec(forcing))


def hover_inflow(thrust_coefficient: float) -> float:
    """Momentum-theory hover inflow (dimensionless, positive down): ``2 |lambda| lambda = C_T``.

    ``sqrt(C_T / 2)`` for an upward thrust; a downward thrust is the same rotor upside down,
    pushing the air up through the disk: ``-sqrt(-C_T / 2)``.
    """
    return math.copysign(math.sqrt(abs(thrust_coefficient) / 2.0), thrust_coefficient)


def hover_time_constant(lambda_0: float) -> float:
    """Time constant of the lambda_0 equation at fixed thrust in hover, ``M_11/(4 lambda_0)``.

    Returns
    -------
    float
        In units of 1/Omega (multiply by 1/Omega for seconds).
    """
    return APPARENT_MASS[0, 0] / (4.0 * lambda_0)


def inflow_at(lambdas, r, psi):
    """Inflow ``lambda_0 + r (lambda_s sin psi + lambda_c cos psi)`` at radius ``r`` (over R)
    and azimuth ``psi`` (rad); works on numbers and CasADi symbols."""
    return lambdas[0] + r * (lambdas[1] * ca.sin(psi) + lambdas[2] * ca.cos(psi))

