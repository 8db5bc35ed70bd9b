"""Exact derivatives of a model's implicit residual and outputs, compiled once per model.

A model written as ``f(xdot, x, u, psi) = 0`` with outputs ``y(xdot, x, u, psi)`` -- the
:class:`~workbench.aircraft.assembly.Aircraft` and the isolated
:class:`~workbench.aircraft.rotor.Rotor` -- owns one :class:`Jacobians` as its ``jacobians``
attribute. The trims and linearizations of that model ask it for the compiled derivative
functions, so each is built by CasADi's AD once per model, on first use, and lives as long as
the model it differentiates.

Sign convention (Eqns. 3.87-3.91, Sec. 3.6.2): ``E = df/dxdot``, ``F = -df/dx``,
``G = -df/du``, so ``E dxdot = F dx + G du`` and ``A = E^-1 F``, ``B = E^-1 G``;
``C' = dy/dxdot``, ``C = dy/dx``, ``D = dy/du``. The dissertation takes them by central
differences (:func:`central_difference_jacobians`, kept to check the exact ones).
"""
from __future__ import annotations

import casadi as ca
import numpy as np


class Jacobians:
    """The compiled derivatives of one model's residual and outputs.

    Parameters
    ----------
    xdot, x, u, psi : casadi.SX
        The model's symbols (state rates, states, inputs, azimuth or azimuths, rad).
    residual, outputs : casadi.SX
        ``f`` and ``y`` as expressions of those symbols.
    residual_function : casadi.Function
        ``(xdot, x, u, psi) -> f``, the model's own compiled residual.
    """

    def __init__(self, xdot, x, u, psi, residual, outputs, residual_function: ca.Function):
        self._symbols = (xdot, x, u, psi)
        self._expressions = (residual, outputs)
        self._residual_function = residual_function
        self._linearization: ca.Function | None = None
        self._residual_derivatives: ca.Function | None = None

    @property
    def linearization(self) -> ca.Function:
        """``(xdot, x, u, psi) -> (E, F, G, Cp, C, D)`` (module docstring for the signs)."""
        if self._linearization is None:
            xd, x, u, psi = self._symbols
            f, y = self._expressions
            self._linearization = ca.Function(
                "linearization", [xd, x, u, psi],
                [ca.jacobian(f, xd), -ca.jacobian(f, x), -ca.jacobian(f, u),
                 ca.jacobian(y, xd), ca.jacobian(y, x), ca.jacobian(y, u)],
                ["xdot", "x", "u", "psi"], ["E", "F", "G", "Cp", "C", "D"])
        return self._linearization

    @property
    def residual_derivatives(self) -> ca.Function:
        """``(xdot, x, u, psi) -> (f, df/dxdot, df/dx, df/du)``: the residual with its own
        derivatives, for Newton's method on the harmonic balance.

        The derivatives are those of :attr:`linearization` (one AD graph), so a trim followed
        by a linearization differentiates the residual once.
        """
        if self._residual_derivatives is None:
            lin = self.linearization
            args = [ca.MX.sym(name, lin.size1_in(k), lin.size2_in(k))
                    for k, name in enumerate(("xdot", "x", "u", "psi"))]
            E, F, G = lin(*args)[:3]
            self._residual_derivatives = ca.Function(
                "residual_derivatives", args, [self._residual_function(*args), E, -F, -G])
        return self._residual_derivatives


def central_difference_jacobians(model, xdot, x, u, psi, step: float = 1e-6):
    """``(E, F, G, Cp, C, D)`` of :attr:`Jacobians.linearization` by central differences of
    the residual and outputs (Sec. 3.6's method).

    Parameters
    ----------
    model : Aircraft
        With ``residual`` and ``output`` functions and ``states``, ``outputs`` names.
    xdot, x, u : array_like
        Point of the derivatives.
    psi : float or array_like
        Azimuth(s), rad.
    step : float
        Relative step (times ``max(1, |value|)``) in each variable.

    Used to verify the exact Jacobians and, in the benchmark, as the reference cost.
    """
    f, y = model.residual, model.output

    def central(vector_index):
        base = [np.asarray(xdot, float), np.asarray(x, float), np.asarray(u, float)]
        n = base[vector_index].size
        Jf = np.zeros((len(model.states), n))
        Jy = np.zeros((len(model.outputs), n))
        for j in range(n):
            h = step * max(1.0, abs(base[vector_index][j]))
            plus = [b.copy() for b in base]
            minus = [b.copy() for b in base]
            plus[vector_index][j] += h
            minus[vector_index][j] -= h
            Jf[:, j] = (np.array(f(*plus, psi)).ravel() - np.array(f(*minus, psi)).ravel()) / (2 * h)
            Jy[:, j] = (np.array(y(*plus, psi)).ravel() - np.array(y(*minus, psi)).ravel()) / (2 * h)
        return Jf, Jy

    (Ef, Cp), (Fx, Cx), (Gu, Du) = central(0), central(1), central(2)
    return Ef, -Fx, -Gu, Cp, Cx, Du
