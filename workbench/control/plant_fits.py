"""What the architecture fits to the bare airframe: the LOES inverse plant and the crossfeed gains.

* Sec. 6.1.4 (inverse plant): the on-axis short-term response ``output/input`` is fitted by
  ``K/(T s + 1)`` between two frequencies (a LOES fit, CONDUIT-style cost :func:`loes_cost`);
  the architecture's feedforward is its inverse, an :class:`~workbench.control.blocks.InversePlant`
  (:func:`fit_inverse_plant`).
* Eqn 6.5 (crossfeed): gain = - (off-axis response to the "from" control) / (off-axis response
  to the "to" control), flat at low-to-mid frequency; applying it cancels the off-axis response
  (:func:`crossfeed_gain`).

Both read only the plant's frequency response; the architecture calls them while it realises a
definition whose inverse or crossfeed says ``fit``.
"""
from __future__ import annotations

import math

import numpy as np

from workbench.control.blocks import InversePlant
from workbench.errors import ArchitectureError
from workbench.lti.linear_model import LinearModel


def loes_cost(fit: np.ndarray, data: np.ndarray) -> float:
    """CONDUIT-style mismatch ``20/n sum[(dB error)^2 + 0.01745 (deg error)^2]``.

    Parameters
    ----------
    fit, data : ndarray, complex
        Frequency responses on the same grid.
    """
    ratio = np.log(np.asarray(fit) / np.asarray(data))
    db = 20.0 / math.log(10.0) * ratio.real
    deg = np.degrees(ratio.imag)
    return float(20.0 / len(db) * np.sum(db ** 2 + 0.01745 * deg ** 2))


#: Gauss-Newton steps after the trust-region fit of :func:`fit_inverse_plant` (2 parameters,
#: linear convergence at the rate of the residual's curvature: 5-15 on the LCTR2 fits) and the
#: relative cost increase a step may show and still be taken (the roundoff of the cost).
INVERSE_FIT_POLISH_STEPS = 60
INVERSE_FIT_COST_NOISE = 1e-12


def fit_inverse_plant(plant: LinearModel, input: str, output: str, order: int = 0,
                      w_range: tuple[float, float] = (1.0, 10.0), n_points: int = 40,
                      name: str = "inverse") -> InversePlant:
    """Fit ``K/(T s + 1)`` to the bare-airframe ``output/input`` between ``w_range`` (a LOES fit,
    Sec. 6.1.4) and return its inverse.

    The fit minimises the dB and phase mismatch of :func:`loes_cost` on ``n_points`` log-spaced
    frequencies (scipy ``least_squares``, started from several time constants and both signs of
    K so the result does not depend on a lucky start).

    Parameters
    ----------
    plant : LinearModel
        Bare airframe.
    input, output : str
        Actuator input (in) and on-axis response (rad/s, ft/s, ...).
    order : int
        See :class:`InversePlant`.
    w_range : (float, float)
        Fit range, rad/s.
    n_points : int
        Fit frequencies.

    Returns
    -------
    InversePlant
    """
    from scipy.optimize import least_squares

    w = np.logspace(math.log10(w_range[0]), math.log10(w_range[1]), n_points)
    data = plant.freqresp(w, inputs=[input], outputs=[output])[:, 0, 0]
    if np.any(data == 0):
        raise ArchitectureError(f"bare-airframe response {output}/{input} is zero in the fit range; "
                                "give the inverse gain and time constant", f"model {plant.name!r}")

    db, ph = 20.0 / math.log(10.0), math.sqrt(0.01745) * 180.0 / math.pi

    def residual(x, sign):
        fit = sign * math.exp(x[0]) / (1j * w * math.exp(x[1]) + 1.0)
        r = np.log(fit / data)
        # unwrap the phase error into (-pi, pi] so a sign flip is not a 360 deg error
        return np.concatenate([db * r.real, ph * np.angle(np.exp(1j * r.imag))])

    def jacobian(x, sign):
        # d log(fit)/d(ln K) = 1, d log(fit)/d(ln T) = -j w T / (1 + j w T)
        jwT = 1j * w * math.exp(x[1])
        d = np.stack([np.ones_like(jwT), -jwT / (1.0 + jwT)], axis=1)
        return np.concatenate([db * d.real, ph * d.imag])

    best = None
    for sign in (1.0, -1.0):
        for T0 in (0.05, 0.3, 1.0, 3.0, 10.0):
            K0 = float(np.median(np.abs(data) * np.abs(1j * w * T0 + 1.0)))
            sol = least_squares(residual, [math.log(K0), math.log(T0)], jac=jacobian, args=(sign,),
                                bounds=([-30.0, math.log(1e-4)], [30.0, math.log(1e3)]),
                                xtol=1e-15, ftol=1e-15, gtol=1e-15, max_nfev=400)
            if best is None or sol.cost < best[0].cost - 1e-12:
                best = (sol, sign)
    sol, sign = best
    # polish with Gauss-Newton steps until the optimality condition J^T r = 0 holds to
    # roundoff: the fitted K, T are then a function of the plant alone, not of the solver's
    # stopping point (its default tolerances left them ~1e-8 apart across BLAS builds)
    x = sol.x.copy()
    for _ in range(INVERSE_FIT_POLISH_STEPS):
        r, J = residual(x, sign), jacobian(x, sign)
        step = np.linalg.lstsq(J, -r, rcond=None)[0]
        trial = np.clip(x + step, [-30.0, math.log(1e-4)], [30.0, math.log(1e3)])
        rt = residual(trial, sign)
        # near the optimum the cost changes by less than its own roundoff (~n eps): compare
        # with a margin, or a correct step is refused on noise
        if rt @ rt > r @ r * (1 + INVERSE_FIT_COST_NOISE):
            break
        x = trial
        if np.max(np.abs(step)) <= 4 * np.finfo(float).eps * (1.0 + np.max(np.abs(x))):
            break
    sol.x = x
    sol, sign = best
    K, T = sign * math.exp(sol.x[0]), math.exp(sol.x[1])
    fit = K / (1j * w * T + 1.0)
    return InversePlant(K, T, order=order, fit_cost=loes_cost(fit, data), name=name)


def crossfeed_gain(plant: LinearModel, from_input: str, to_input: str, output: str,
                   w_range: tuple[float, float] = (0.5, 5.0), n_points: int = 30) -> float:
    """Mixer crossfeed gain from the bare-airframe coupling ratio, Eqn 6.5.

    The off-axis response ``output`` to ``from_input`` is cancelled by adding
    ``g * from_input`` to ``to_input`` with ``g = -(output/from_input)/(output/to_input)``.
    The ratio is "generally flat for low to mid frequencies" (Sec. 6.1.6): its magnitude is the
    geometric mean over ``w_range`` and its sign that of the mean real part (the phase curve).

    Parameters
    ----------
    plant : LinearModel
        Bare airframe.
    from_input, to_input : str
        Actuators (in).
    output : str
        Off-axis response to remove.
    w_range : (float, float)
        rad/s.

    Returns
    -------
    float
        Crossfeed gain, in of ``to_input`` per in of ``from_input``.
    """
    w = np.logspace(math.log10(w_range[0]), math.log10(w_range[1]), n_points)
    G = plant.freqresp(w, inputs=[from_input, to_input], outputs=[output])[:, 0, :]
    if np.any(G[:, 1] == 0):
        raise ArchitectureError(f"{output} does not respond to {to_input}; the crossfeed is undefined",
                                f"model {plant.name!r}")
    ratio = G[:, 0] / G[:, 1]
    magnitude = float(np.exp(np.mean(np.log(np.abs(ratio)))))
    sign = 1.0 if np.mean(ratio.real / np.abs(ratio)) >= 0 else -1.0
    return -sign * magnitude


__all__ = ["loes_cost", "INVERSE_FIT_POLISH_STEPS", "INVERSE_FIT_COST_NOISE", "fit_inverse_plant", "crossfeed_gain"]
