"""A linear system whose actuators saturate: exact piecewise-linear time stepping.

The closed loop of a design is linear except for the actuators' position and rate limits. Each
second-order actuator (:class:`~workbench.control.blocks.Actuator`) has two states, position
``p`` and rate ``r``, with ``p' = r`` and ``r' = w^2 (cmd - p) - 2 zeta w r``. Its limits are
*true saturations* of those states (a limited integrator, the usual servo model):

* **linear** (mode 0): both equations hold;
* **rate saturated** (mode ``+-1``): ``r`` is held at ``+-R``, so ``p`` moves at the limit rate;
  it ends when the linear law would slow the actuator (``s r'_lin < 0``), or the position limit
  is reached;
* **position saturated** (mode ``+-2``): ``p`` is held at ``+-P`` and ``r = 0``; it ends when the
  linear law would move the actuator back inside (``s r'_lin < 0``, i.e. the command is inside).

In every mode the whole system is linear: the held states' rows of ``A`` and ``B`` are zero. So
each mode is discretised *exactly* with the matrix exponential (Van Loan's block form, first-order
hold on the inputs that vary linearly between samples, zero-order hold on the held ones), cached
per mode, and the state is stepped with a fixed step ``h``: without saturation the samples are the
exact response of the linear system to the piecewise-linear input, with no integration error to
tune (the property the tests hold it to, 1e-8 against ``scipy.signal.lsim``).

Why fixed step and not ``solve_ivp``: the plant of the full design has stiff, lightly damped
structural modes; an adaptive integrator takes small steps all the time to follow them, while the
exact discretisation costs one matrix-vector product per step whatever the stiffness. Mode
switches are taken at step boundaries: a saturation that begins inside a step is applied at its
end (the state clipped to the limit). The linear trajectory and the saturated one leave the
switching instant with the same value and rate, so the position error this makes is at most
``|r'| h^2 / 2`` per switch (``|p''| h^2 / 2`` for a position stop); with the default 1 ms step
and the 8 Hz actuator near a 100 in/s limit that is about 1e-3 in.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np
import scipy.linalg as sla

__all__ = ["LimitedActuator", "SaturatingSystem", "LINEAR", "RATE_SATURATED", "POSITION_SATURATED",
           "CHUNK_STEPS"]

#: Mode magnitudes (the sign of a saturated mode is the side of the limit).
LINEAR, RATE_SATURATED, POSITION_SATURATED = 0, 1, 2
#: Steps propagated between checks of the limits (vectorised over the chunk): a switch inside a
#: chunk truncates it there, so this trades the cost of the check against work thrown away.
CHUNK_STEPS = 200


@dataclass(frozen=True)
class LimitedActuator:
    """The two states of one actuator in a system's state vector and their limits.

    Attributes
    ----------
    name : str
        Axis (messages and result keys).
    position, rate : int
        State indices of the position (actuator units) and rate (units/s).
    position_limit, rate_limit : float or None
        ``+-`` limits (units, units/s); None: unlimited.
    """

    name: str
    position: int
    rate: int
    position_limit: float | None = None
    rate_limit: float | None = None

    @property
    def limited(self) -> bool:
        """True when the actuator has a position or a rate limit."""
        return self.position_limit is not None or self.rate_limit is not None


def exact_discretisation(A: np.ndarray, B: np.ndarray, step: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``x(h) = Phi x(0) + G0 u(0) + G1 (u(h) - u(0))`` for an input linear in time over the step.

    Van Loan's block exponential of ``[[A, B, 0], [0, 0, I], [0, 0, 0]] h``: its first block row
    is ``[Phi, G0, h G1]``. ``G0`` alone is the zero-order hold.

    Parameters
    ----------
    A, B : ndarray
        Continuous system, shapes (n, n), (n, m).
    step : float
        s.
    """
    n, m = B.shape
    M = np.zeros((n + 2 * m, n + 2 * m))
    M[:n, :n], M[:n, n:n + m], M[n:n + m, n + m:] = A, B, np.eye(m)
    E = sla.expm(M * step)
    return E[:n, :n], E[:n, n:n + m], E[:n, n + m:] / step


class SaturatingSystem:
    """``x' = A x + B u`` with saturating actuator states, stepped exactly per mode.

    Parameters
    ----------
    A, B : ndarray
        The linear system (every actuator linear), shapes (n, n), (n, m).
    actuators : sequence of LimitedActuator
    step : float
        Fixed step h, s.
    held_inputs : sequence of int, optional
        Input columns held constant over each step (zero-order hold: white-noise samples, a
        sampled controller's output); the others vary linearly between samples (first-order hold,
        as ``scipy.signal.lsim`` interpolates).
    """

    def __init__(self, A, B, actuators: Sequence[LimitedActuator], step: float, held_inputs: Sequence[int] = ()):
        self.A = np.asarray(A, dtype=float)
        self.B = np.asarray(B, dtype=float)
        self.actuators = tuple(a for a in actuators if a.limited)
        self.step = float(step)
        self.ramped = np.ones(self.B.shape[1], dtype=bool)
        self.ramped[list(held_inputs)] = False
        self._modes: dict[tuple, tuple] = {}

    @property
    def linear_mode(self) -> tuple[int, ...]:
        """Every actuator in its linear range."""
        return (LINEAR,) * len(self.actuators)

    def discrete(self, mode: Sequence[int]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``(Phi, G0, G1)`` of one mode (:func:`exact_discretisation`), cached."""
        key = tuple(mode)
        hit = self._modes.get(key)
        if hit is None:
            A, B = self.A.copy(), self.B.copy()
            for act, m in zip(self.actuators, key):
                held = {LINEAR: [], RATE_SATURATED: [act.rate], POSITION_SATURATED: [act.position, act.rate]}[abs(m)]
                A[held], B[held] = 0.0, 0.0
            hit = exact_discretisation(A, B, self.step)
            self._modes[key] = hit
        return hit

    def linear_acceleration(self, act: LimitedActuator, X: np.ndarray, U: np.ndarray) -> np.ndarray:
        """``r'`` of actuator ``act`` by its linear law at states ``X`` and inputs ``U`` (rows)."""
        return X @ self.A[act.rate] + U @ self.B[act.rate]

    def advance(self, x0, U: np.ndarray, mode: Sequence[int] | None = None):
        """Step from ``x0`` through the input samples ``U``.

        Parameters
        ----------
        x0 : array_like, shape (n,)
            State at the first sample.
        U : ndarray, shape (K + 1, m)
            Inputs at the K + 1 step points ``0, h, ..., K h`` (a held input uses ``U[k]`` over
            step k).
        mode : sequence of int, optional
            Mode of each limited actuator at the start (default linear).

        Returns
        -------
        X : ndarray, shape (K + 1, n)
            States at the step points.
        modes : ndarray of int8, shape (K + 1, n_limited)
            Mode of each limited actuator over the step that starts at each point.
        """
        U = np.asarray(U, dtype=float)
        K = U.shape[0] - 1
        X = np.empty((K + 1, self.A.shape[0]))
        X[0] = x0
        modes = np.empty((K + 1, len(self.actuators)), dtype=np.int8)
        mode = list(self.linear_mode if mode is None else mode)
        modes[0] = mode
        k = 0
        while k < K:
            c = min(CHUNK_STEPS, K - k)
            Phi, G0, G1 = self.discrete(mode)
            dU = (U[k + 1:k + c + 1] - U[k:k + c]) * self.ramped
            W = U[k:k + c] @ G0.T + dU @ G1.T
            x = X[k]
            for i in range(c):
                x = Phi @ x + W[i]
                X[k + 1 + i] = x
            j = self._first_switch(mode, X[k + 1:k + c + 1], U[k + 1:k + c + 1])
            end = k + c if j is None else k + 1 + j
            modes[k + 1:end + 1] = mode
            if j is not None:
                mode = self._switch(mode, X[end], U[end])
                modes[end] = mode
            k = end
        return X, modes

    # ------------------------------------------------------------------ mode logic
    def _conditions(self, act: LimitedActuator, m: int, X: np.ndarray, U: np.ndarray) -> np.ndarray:
        """Where actuator ``act`` in mode ``m`` leaves it, over the rows of ``X``."""
        P, R = act.position_limit, act.rate_limit
        p, r = X[:, act.position], X[:, act.rate]
        if m == LINEAR:
            hit = np.zeros(len(X), dtype=bool)
            if P is not None:
                hit |= np.abs(p) > P
            if R is not None:
                hit |= np.abs(r) > R
            return hit
        s = np.sign(m)
        leave = s * self.linear_acceleration(act, X, U) < 0
        if abs(m) == RATE_SATURATED and P is not None:
            leave |= s * p >= P
        return leave

    def _first_switch(self, mode, X, U) -> int | None:
        first = None
        for act, m in zip(self.actuators, mode):
            hit = np.flatnonzero(self._conditions(act, m, X, U))
            if hit.size and (first is None or hit[0] < first):
                first = int(hit[0])
        return first

    def _switch(self, mode, x: np.ndarray, u: np.ndarray) -> list[int]:
        """The modes after the switch found at state ``x`` (clipped in place to the limits)."""
        new = list(mode)
        for i, (act, m) in enumerate(zip(self.actuators, mode)):
            if not self._conditions(act, m, x[None], u[None])[0]:
                continue
            P, R = act.position_limit, act.rate_limit
            p, r = x[act.position], x[act.rate]
            if m == LINEAR:
                if P is not None and abs(p) > P:
                    s = np.sign(p)
                    x[act.position], x[act.rate], new[i] = s * P, 0.0, int(s) * POSITION_SATURATED
                else:
                    s = np.sign(r)
                    x[act.rate], new[i] = s * R, int(s) * RATE_SATURATED
            elif abs(m) == RATE_SATURATED and P is not None and np.sign(m) * p >= P:
                x[act.position], x[act.rate], new[i] = np.sign(m) * P, 0.0, int(np.sign(m)) * POSITION_SATURATED
            else:
                new[i] = LINEAR
        return new
