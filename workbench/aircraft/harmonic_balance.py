"""Harmonic balance: periodic motion as Fourier series over azimuth, solved by Newton's method.

In steady flight a rotor's blade coordinate repeats every revolution (Sec. 3.4.2), so it is a
truncated Fourier series of the azimuth ``psi = Omega t`` (Eqns. 3.49-3.51)::

    xi   = y_0 + sum_k (y_kc cos k psi + y_ks sin k psi),   k = 1 .. N_h
    xi'  = Omega dxi/dpsi,    xi'' = Omega^2 d2xi/dpsi2

and its equation ``E(psi)`` is balanced harmonic by harmonic (Eqn. 3.54): its mean and
``2/N sum_j E(psi_j) (cos k psi_j, sin k psi_j)`` at ``N_psi`` equally spaced azimuths, the
trapezoidal rule, exact for trigonometric polynomials of degree below ``N_psi`` (the
``2 N_h + 1`` coefficients are independent only for ``N_psi > 2 N_h``). Constant states
(inflow, Sec. 3.4.3) are the ``N_h = 0`` case. :class:`FourierBasis` holds those samples.

The isolated rotor (:mod:`workbench.aircraft.rotor_trim`) and the aircraft
(:mod:`workbench.aircraft.trim`) write their trim equations ``R(y) = 0`` with it, solve them
with the one :func:`newton` and return the one :class:`TrimResult`.

Newton's safeguard
------------------
Full Newton steps with the exact Jacobian, each *accepted only if it decreases the merit*
``||R / s||_2`` (``s`` the caller's equation scales) by the Armijo fraction: a trial
``y + t dy`` passes when its residual is finite and ``||R(y + t dy)/s|| < (1 - c t) ||R(y)/s||``
with ``c =`` :data:`SUFFICIENT_DECREASE`; otherwise ``t`` is halved, down to
:data:`MIN_STEP_FRACTION`.

What it guarantees: the merit falls strictly at every accepted step (no cycling, no growth),
no iterate has a non-finite residual (e.g. the Pitt-Peters mass flow at exactly zero inflow in
hover), and near a regular solution the full step passes the test, so the quadratic
convergence of Newton's method is kept. The Newton direction is a descent direction of the
squared merit wherever the Jacobian is regular, so halving always ends in an accepted step
unless the direction is useless -- then the solver stops and says so (``converged`` false),
which lets the aircraft trim fall back to its speed continuation and least-squares start.

Why these constants: ``c = 1e-4`` is the customary Armijo fraction (Dennis & Schnabel, 1983,
Sec. 6.3; Nocedal & Wright, 2006, Sec. 3.1): it asks for a decrease, not an optimal one, so it
rejects only steps that overshoot. Halving down to ``1e-4`` is at most 14 trials: a direction
that gains nothing over ``1e-4`` of its length is not worth following. A singular Jacobian
gives the least-squares step.

Why this safeguard and not the isolated rotor's former one (accept a step whose max-norm grows
up to 1000-fold, three times in a row): the monotone test keeps Newton on the branch it starts
from. Measured on the model and rotor files, both reach the same trims where both converge
near the start, but the growth limit let the UH-60A tail rotor at ``mu = 0.2`` jump to a root
with 95 deg of coning and no thrust, and the example tiltrotor at 60 kt to one with 25 deg of
cyclic flapping and -17 in of stick, where this one finds the trims that continue from hover.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from workbench.aircraft.linearize import OperatingPoint

#: Armijo fraction ``c``: a step ``t dy`` must reduce the merit by at least ``c t`` of it.
SUFFICIENT_DECREASE = 1e-4
#: Smallest step fraction ``t`` tried before Newton's method reports a stall.
MIN_STEP_FRACTION = 1e-4


def fourier_basis_at(n_harmonics: int, psi) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``[1, cos psi, sin psi, ..., cos N_h psi, sin N_h psi]`` and its first and second
    ``psi``-derivatives at azimuth(s) ``psi`` (rad): arrays of shape ``(2 N_h + 1,) +
    shape(psi)``."""
    psi = np.asarray(psi, float)
    cols, d1, d2 = [np.ones_like(psi)], [np.zeros_like(psi)], [np.zeros_like(psi)]
    for k in range(1, n_harmonics + 1):
        c, s = np.cos(k * psi), np.sin(k * psi)
        cols += [c, s]
        d1 += [-k * s, k * c]
        d2 += [-k * k * c, -k * k * s]
    return np.array(cols), np.array(d1), np.array(d2)


class FourierBasis:
    """Fourier series of ``N_h`` harmonics sampled at ``N_psi`` equally spaced azimuths.

    Parameters
    ----------
    n_harmonics : int
        ``N_h`` (0: a constant).
    n_azimuth : int
        ``N_psi``.

    Attributes
    ----------
    azimuths : ndarray, shape (N_psi,)
        ``psi_j = 2 pi j / N_psi``, rad.
    values, first, second : ndarray, shape (2 N_h + 1, N_psi)
        The basis ``[1, cos psi, sin psi, ..., cos N_h psi, sin N_h psi]`` and its first and
        second derivatives with respect to ``psi`` at the azimuths (multiply by ``Omega`` and
        ``Omega^2`` for time derivatives).
    projection : ndarray, shape (N_psi, 2 N_h + 1)
        Harmonic balance weights of Eqn. 3.54: ``E(psi_j) @ projection`` is the mean and the
        ``2/N_psi``-weighted cosine and sine sums, coefficient by coefficient.
    """

    def __init__(self, n_harmonics: int, n_azimuth: int):
        self.n_harmonics, self.n_azimuth = int(n_harmonics), int(n_azimuth)
        self.azimuths = 2.0 * math.pi * np.arange(n_azimuth) / n_azimuth
        self.values, self.first, self.second = fourier_basis_at(n_harmonics, self.azimuths)
        weights = self.values.T * (2.0 / n_azimuth)
        weights[:, 0] = 1.0 / n_azimuth
        self.projection = weights

    @property
    def size(self) -> int:
        """Number of coefficients, ``2 N_h + 1``."""
        return 2 * self.n_harmonics + 1

    def labels(self) -> list[str]:
        """Coefficient suffixes ``["0", "1c", "1s", ..., "<N_h>s"]``."""
        out = ["0"]
        for k in range(1, self.n_harmonics + 1):
            out += [f"{k}c", f"{k}s"]
        return out

    def names(self, state: str) -> list[str]:
        """Names of a state's coefficients as trim unknowns: ``state``, ``state_1c``,
        ``state_1s``, ... (the mean keeps the state's name)."""
        return [state] + [f"{state}_{label}" for label in self.labels()[1:]]

    def shifted(self, coefficients, delta: float) -> np.ndarray:
        """Coefficients of ``x(psi + delta)`` from those of ``x(psi)``: ``c_k cos k delta +
        s_k sin k delta`` and ``-c_k sin k delta + s_k cos k delta`` (a blade ``delta`` ahead)."""
        y = np.array(coefficients, float)
        out = y.copy()
        for k in range(1, self.n_harmonics + 1):
            c, s = y[2 * k - 1], y[2 * k]
            out[2 * k - 1] = c * np.cos(k * delta) + s * np.sin(k * delta)
            out[2 * k] = -c * np.sin(k * delta) + s * np.cos(k * delta)
        return out


@dataclass
class TrimResult:
    """A converged harmonic-balance trim (isolated rotor or aircraft).

    Attributes
    ----------
    unknowns : dict
        Name -> value of every trim unknown (angles rad, stick in, torques N m, modal units;
        harmonics named as :meth:`FourierBasis.names`).
    residuals : dict
        Equation label -> scaled residual at the solution.
    max_residual : float
        Largest scaled residual (below the trim's tolerance).
    point : OperatingPoint
        States and rates at the azimuths of the harmonic balance and the inputs, for
        linearization.
    iterations : int
        Newton iterations (plus fallback evaluations, see ``method``).
    method : str
        ``newton``, ``continuation+newton`` or ``least_squares+newton``.
    seconds : float
    blade_harmonics : dict
        Every blade's (and every periodic state's) harmonics by state name, blade 1's shifted
        in azimuth for blades that follow it.
    inputs : dict
        Model input -> value at the solution (controls rad, stick in, hub motion).
    outputs : dict
        Model output -> azimuth mean at the solution, where the trim computes it (the
        isolated rotor: hub loads N, N m and the inflow forcing ``C_T, C_sin, C_cos``).
    """

    unknowns: dict
    residuals: dict
    max_residual: float
    point: OperatingPoint
    iterations: int
    method: str
    seconds: float
    blade_harmonics: dict = field(default_factory=dict)
    inputs: dict = field(default_factory=dict)
    outputs: dict = field(default_factory=dict)

    def harmonics(self, state: str) -> np.ndarray:
        """Coefficients ``[y_0, y_1c, y_1s, ...]`` of a periodic state (rad or modal units)."""
        values = self.blade_harmonics or self.unknowns
        out, k = [values[state]], 1
        while f"{state}_{k}c" in values:
            out += [values[f"{state}_{k}c"], values[f"{state}_{k}s"]]
            k += 1
        return np.array(out, float)


def newton(evaluate: Callable[[np.ndarray], tuple[np.ndarray, np.ndarray]], y, scale,
           tolerance: float, max_iterations: int,
           progress: Callable[[int, float], None] | None = None) -> tuple[np.ndarray, int, bool]:
    """Newton's method on ``R(y) = 0`` with the safeguard of the module docstring.

    Parameters
    ----------
    evaluate : callable
        ``y -> (R, dR/dy)``.
    y : array_like
        Start.
    scale : array_like
        Equation scales ``s``: convergence is ``max |R / s| < tolerance``, the merit
        ``||R / s||_2``.
    tolerance : float
    max_iterations : int
    progress : callable, optional
        ``progress(iteration, max |R / s|)`` at every iterate.

    Returns
    -------
    y : ndarray
        Last iterate (the solution when converged).
    iterations : int
        Newton steps taken.
    converged : bool
        False after ``max_iterations`` steps, on a non-finite Jacobian, or when no step
        fraction down to :data:`MIN_STEP_FRACTION` decreases the merit.
    """
    y = np.array(y, dtype=float)
    for it in range(max_iterations + 1):
        R, J = evaluate(y)
        norm = float(np.max(np.abs(R / scale))) if R.size else 0.0
        if progress is not None:
            progress(it, norm)
        if norm < tolerance:
            return y, it, True
        if it == max_iterations or not np.all(np.isfinite(J)):
            break
        try:
            step = np.linalg.solve(J, -R)
        except np.linalg.LinAlgError:
            step = np.linalg.lstsq(J, -R, rcond=None)[0]
        merit = np.linalg.norm(R / scale)
        fraction = 1.0
        while fraction > MIN_STEP_FRACTION:
            trial = y + fraction * step
            Rt = evaluate(trial)[0]
            if np.all(np.isfinite(Rt)) and \
                    np.linalg.norm(Rt / scale) < (1 - SUFFICIENT_DECREASE * fraction) * merit:
                break
            fraction *= 0.5
        else:
            return y, it, False
        y = trial
    return y, max_iterations, False
