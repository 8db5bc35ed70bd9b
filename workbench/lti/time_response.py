"""Time responses of a linear model, exact on a uniform grid.

:func:`step_response` is the step from rest used by the report's step-response figures
(Fig. 6.20): zero-order-hold discretisation, which is exact for a step input, so there is no
integration-step error to tune and the samples agree with python-control's
``forced_response`` to roundoff.
"""
from __future__ import annotations

from typing import Sequence

import numpy as np
import scipy.linalg as sla

__all__ = ["step_response"]


def step_response(model, t, input: str | int = 0, outputs: Sequence[str | int] | None = None,
                  amplitude: float = 1.0, delay: float = 0.0) -> np.ndarray:
    """Response of a linear model to a step of ``amplitude`` on one input, from rest.

    Zero-order-hold exact discretisation on the (uniform) time grid: the step is constant
    between samples, so the sampled response is exact (no integration error): with
    ``[[Ad, Bd], [0, I]] = expm([[A, B], [0, 0]] dt)``, ``x[k+1] = Ad x[k] + Bd u``. A pure
    input ``delay`` (s) shifts the step (``y(t) = y0(t - delay)``), which is how the command
    model's equivalent delay enters without a Pade approximation.

    Parameters
    ----------
    model : LinearModel
        The system.
    t : ndarray
        Uniform time grid starting at 0, s.
    input : str or int
        Input name or index.
    outputs : sequence of str or int, optional
        Outputs (default all).
    amplitude : float
        Step size, input units.
    delay : float
        Input delay, s.

    Returns
    -------
    ndarray (nt, n_outputs)
    """
    t = np.asarray(t, dtype=float)
    if t.ndim != 1 or t.size < 2 or t[0] != 0.0 or np.any(np.diff(t) <= 0):
        raise ValueError("t must be an increasing 1-D grid starting at 0 s")
    dt = np.diff(t)
    if not np.allclose(dt, dt[0], rtol=1e-9, atol=0):
        raise ValueError("t must be uniformly spaced")
    iu = model.input_index(input)[0] if isinstance(input, str) else int(input)
    if outputs is None:
        iy = list(range(model.n_outputs))
    else:
        iy = [model.output_index(o)[0] if isinstance(o, str) else int(o) for o in outputs]
    A, B, C, D = model.A, model.B[:, [iu]], model.C[iy], model.D[np.ix_(iy, [iu])]
    n = A.shape[0]
    M = np.zeros((n + 1, n + 1))
    M[:n, :n], M[:n, n:] = A, B
    E = sla.expm(M * dt[0])
    Ad, Bd = E[:n, :n], E[:n, n:]
    x = np.zeros((n, 1))
    y = np.zeros((t.size, len(iy)))
    k0 = int(round(delay / dt[0])) if delay > 0 else 0
    for k in range(t.size):
        u = amplitude if k >= k0 else 0.0
        y[k] = (C @ x + D * u).ravel()
        x = Ad @ x + Bd * u
    if delay > 0 and abs(k0 * dt[0] - delay) > 1e-12:
        # a delay that is not a whole number of steps: interpolate the shifted response
        y0 = step_response(model, t, iu, iy, amplitude, 0.0)
        y = np.stack([np.interp(t - delay, t, y0[:, j], left=0.0) for j in range(len(iy))], axis=1)
    return y
