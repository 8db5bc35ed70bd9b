"""The structural feedback of Sec. 6.1.7.2 and App. C.3: what it feeds back and what it does.

* Eqn 6.6 (modal acceleration): ``a_mode = (a_left -+ a_right)/2 - (CG response) * arm``, the
  wing-tip accelerations with the rigid-body (CG) part removed (:func:`modal_acceleration_weights`).
* Eqns C.30-C.34 (structural PI ``K(s) = P (1 + R/s)``, Eqn 6.7, on an isolated mode
  ``eta_ddot/delta = n s^2/(s^2 + 2 zeta w s + w^2)``, negative feedback ``delta = -K(s) eta_ddot``):
  the closed-loop characteristic polynomial is ``(1 + P n) s^2 + (2 zeta w + P n R) s + w^2``, so
  ``w_cl = w / sqrt(1 + P n)`` (C.33) and ``zeta_cl = (zeta + P n R / (2 w)) / sqrt(1 + P n)``
  (C.34). Limiting case P = 0 returns the open-loop mode (:func:`pi_closed_loop_mode`).

The structural PI itself is a :class:`~workbench.control.blocks.PIDFeedback`.
"""
from __future__ import annotations

import math

from workbench.errors import ArchitectureError


def modal_acceleration_weights(left: str, right: str | None, cg: str, arm: float,
                               symmetric: bool = False) -> dict[str, float]:
    """Weights of the isolated modal acceleration, Eqn 6.6.

    ``a_mode = (a_left - a_right)/2 - cg * arm`` (antisymmetric) or ``(a_left + a_right)/2 -
    cg * arm`` (symmetric), with ``cg`` the CG response the wing-tip sensors also see (roll
    acceleration times the lateral arm for the antisymmetric mode; CG vertical acceleration with
    ``arm = 1`` for the symmetric one). With ``right=None`` the plant already gives the combined
    tip acceleration and ``a_mode = a_left - cg * arm``.

    Returns
    -------
    dict
        ``{plant output: weight}``.
    """
    if right is None:
        weights = {left: 1.0}
    else:
        weights = {left: 0.5, right: 0.5 if symmetric else -0.5}
    weights[cg] = weights.get(cg, 0.0) - arm
    return weights


def pi_closed_loop_mode(natural_frequency: float, damping: float, control_gain: float,
                        proportional: float, pi_ratio: float) -> tuple[float, float]:
    """Closed-loop frequency and damping of an isolated structural mode under structural PI,
    Eqns C.33-C.34.

    Mode ``eta_ddot/delta = n s^2/(s^2 + 2 zeta w s + w^2)`` with negative feedback
    ``delta = -P (1 + R/s) eta_ddot``.

    Parameters
    ----------
    natural_frequency : float
        w, rad/s.
    damping : float
        zeta.
    control_gain : float
        n (modal acceleration per unit control).
    proportional, pi_ratio : float
        P and R.

    Returns
    -------
    (float, float)
        ``w_cl = w/sqrt(1 + P n)`` (rad/s) and ``zeta_cl = (zeta + P n R/(2 w))/sqrt(1 + P n)``.
    """
    k = 1.0 + proportional * control_gain
    if k <= 0:
        raise ArchitectureError("1 + P n must be positive for a closed-loop oscillatory mode")
    w, z = natural_frequency, damping
    return w / math.sqrt(k), (z + proportional * control_gain * pi_ratio / (2 * w)) / math.sqrt(k)


__all__ = ["modal_acceleration_weights", "pi_closed_loop_mode"]
