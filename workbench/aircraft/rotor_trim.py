"""Harmonic-balance trim equations of an isolated rotor (dissertation Sec. 3.4.2-3.4.3).

In steady flight all blades follow the same periodic motion shifted in azimuth, so the
unknowns are blade 1's Fourier coefficients ``y_0, y_kc, y_ks`` (k = 1..N_h) per blade
coordinate (Eqns. 3.49-3.53), named ``<coordinate>_1``, ``<coordinate>_1_<k>c``, ... as in the
aircraft trim, the Pitt-Peters inflow states and, for a thrust target, the collective
``theta_0``. The equations are

* blade 1's modal equations balanced harmonic by harmonic (Eqn. 3.54, the
  :class:`~workbench.aircraft.harmonic_balance.FourierBasis` projection), divided by the
  blade's :meth:`~workbench.aircraft.blades.RigidFlapBlade.modal_scale` so that they are O(1);
* the steady Pitt-Peters equations forced by the rotor's azimuth-averaged ``C_T, C_sin,
  C_cos`` (Eqns. 3.64-3.66), in thrust-coefficient units;
* ``C_T - target`` for a thrust target.

All blades are evaluated through one CasADi map of the rotor's
:attr:`~workbench.aircraft.rotor.Rotor.blade_terms` over the ``N_psi`` azimuths, and the
equations are solved by :func:`workbench.aircraft.harmonic_balance.newton` with unit scales
(the equations are scaled already), converging on ``max |R| < tolerance``.
"""
from __future__ import annotations

import time

import casadi as ca
import numpy as np

from workbench.aircraft import inflow as pitt_peters
from workbench.aircraft.blade_kinematics import HUB_MOTION
from workbench.aircraft.harmonic_balance import FourierBasis, TrimResult, newton
from workbench.errors import TrimError

#: Collective that starts a thrust-target trim without a previous solution, rad.
START_COLLECTIVE = np.radians(8.0)
#: Thrust coefficient of the momentum-theory inflow that starts a trim at a given collective.
START_THRUST_COEFFICIENT = 0.008
#: Smallest thrust coefficient magnitude whose momentum inflow starts a trim: zero flow is the
#: singular point of the Pitt-Peters mass flow in hover.
MIN_START_THRUST = 1e-6


def start_inflow(thrust_coefficient: float) -> float:
    """Momentum-theory hover inflow of ``thrust_coefficient`` (either sign, magnitude at least
    that of :data:`MIN_START_THRUST`), a trim's starting ``lambda_0``."""
    return pitt_peters.hover_inflow(thrust_coefficient if abs(thrust_coefficient) >= MIN_START_THRUST
                                    else MIN_START_THRUST)


class RotorTrimProblem:
    """The trim equations of a rotor for one harmonic count, azimuth grid and target kind.

    Parameters
    ----------
    rotor : Rotor
    n_harmonics : int
        ``N_h`` per blade coordinate.
    n_azimuth : int
        ``N_psi`` azimuth samples (``> 2 N_h``).
    thrust_target : bool
        Whether ``theta_0`` is an unknown fixed by a ``C_T`` target.

    Attributes
    ----------
    basis : FourierBasis
    names : tuple of str
        Unknowns, in the order of the solution vector.
    labels : tuple of str
        Equations, one per unknown.
    """

    def __init__(self, rotor, n_harmonics: int, n_azimuth: int, thrust_target: bool):
        self.rotor = rotor
        self.basis = basis = FourierBasis(n_harmonics, n_azimuth)
        self.thrust_target = thrust_target
        data = rotor.data
        n, ni, nh = rotor.n_modes, rotor.n_inflow, basis.size
        omega = data.rotation_speed
        self.n_hub = len(HUB_MOTION)
        z = ca.MX.sym("z", n * nh + ni + (1 if thrust_target else 0))
        p = ca.MX.sym("p", 3 + self.n_hub + 3 + 1)   # controls, hub, lambda, C_T target
        y = ca.reshape(z[:n * nh], n, nh)
        lam = z[n * nh:n * nh + ni] if ni else p[3 + self.n_hub:3 + self.n_hub + 3]
        controls = ca.vertcat(z[-1], p[1:3]) if thrust_target else p[:3]
        hub = p[3:3 + self.n_hub]
        q = ca.mtimes(y, ca.DM(basis.values))
        qd = omega * ca.mtimes(y, ca.DM(basis.first))
        qdd = omega**2 * ca.mtimes(y, ca.DM(basis.second))
        mapped = rotor.blade_terms.map(n_azimuth)
        res, force, moment, forcing = mapped(q, qd, qdd, ca.DM(basis.azimuths).T, controls,
                                             hub, lam)
        nb = data.n_blades
        mean = ca.DM(np.full((n_azimuth, 1), 1.0 / n_azimuth))
        mean_forcing = nb * ca.mtimes(forcing, mean)
        eqs = [ca.vec(1.0 / rotor.blade.modal_scale() * ca.mtimes(res, ca.DM(basis.projection)))]
        if ni:
            omega_r = omega * data.radius
            eqs.append(pitt_peters.pitt_peters_residual(
                ca.DM.zeros(3), lam, mean_forcing, hub[0] / omega_r, hub[1] / omega_r,
                -hub[2] / omega_r, data.direction))
        if thrust_target:
            eqs.append(mean_forcing[0] - p[-1])
        g = ca.vertcat(*eqs)
        loads = nb * ca.vertcat(ca.mtimes(force, mean), ca.mtimes(moment, mean))
        self._equations = ca.Function("rotor_trim", [z, p], [g, ca.jacobian(g, z)])
        self._means = ca.Function("rotor_trim_means", [z, p], [loads, mean_forcing])
        coordinates = rotor.blade.coordinates
        rates = rotor.states[nb * n:nb * n + n]
        suffixes = [""] + [f"_{label}" for label in basis.labels()[1:]]
        # z holds y column by column: coefficient j of every coordinate, then the next.
        names = [f"{c}_1{sfx}" for sfx in suffixes for c in coordinates]
        labels = [f"{r} ({'mean' if j == 0 else basis.labels()[j]})"
                  for j in range(nh) for r in rates]
        names += list(pitt_peters.INFLOW_STATES[:ni])
        labels += [f"{s} (mean)" for s in pitt_peters.INFLOW_STATES[:ni]]
        if thrust_target:
            names.append("theta_0")
            labels.append("C_T (target)")
        self.names, self.labels = tuple(names), tuple(labels)

    def _start(self, thrust_coefficient, initial: TrimResult | None) -> np.ndarray:
        """First iterate: a previous trim's unknowns where given, else rest; the inflow of
        momentum theory (:func:`start_inflow`) for the target (at least as large, in the
        target's direction, as the previous trim's) or for :data:`START_THRUST_COEFFICIENT`."""
        rotor, z = self.rotor, np.zeros(len(self.names))
        index = {name: k for k, name in enumerate(self.names)}
        ni, target = rotor.n_inflow, self.thrust_target
        if initial is not None:
            for name, value in initial.unknowns.items():
                if name in index:
                    z[index[name]] = value
            if target:
                z[index["theta_0"]] = initial.inputs["theta_0"]
                if ni:
                    momentum = start_inflow(thrust_coefficient)
                    z[index["lambda_0"]] = (max if momentum > 0 else min)(z[index["lambda_0"]],
                                                                          momentum)
        else:
            if ni:
                z[index["lambda_0"]] = start_inflow(
                    thrust_coefficient if target else START_THRUST_COEFFICIENT)
            if target:
                z[index["theta_0"]] = START_COLLECTIVE
        return z

    def solve(self, collective, thrust_coefficient, cyclic, hub, inflow, tolerance: float,
              max_iterations: int, initial: TrimResult | None) -> TrimResult:
        """Trim at the given controls and hub motion (see :meth:`Rotor.trim`)."""
        rotor = self.rotor
        data = rotor.data
        n, ni, nb = rotor.n_modes, rotor.n_inflow, data.n_blades
        hub = np.zeros(self.n_hub) if hub is None else np.asarray(hub, float)
        if ni == 0 and inflow is None:
            inflow = np.zeros(3)
        p = np.concatenate([[collective or 0.0, cyclic[0], cyclic[1]], hub,
                            np.zeros(3) if inflow is None else np.asarray(inflow, float),
                            [thrust_coefficient or 0.0]])
        started = time.perf_counter()

        def evaluate(z):
            g, jac = self._equations(z, p)
            return np.array(g).ravel(), np.array(jac)

        z, iterations, converged = newton(evaluate, self._start(thrust_coefficient, initial),
                                          np.ones(len(self.names)), tolerance, max_iterations)
        g = evaluate(z)[0]
        norm = float(np.max(np.abs(g)))
        if not converged:
            raise TrimError(f"harmonic-balance trim did not converge in {iterations} "
                            f"iterations (residual {norm:.3g}); try a smaller thrust, a "
                            f"different collective or more iterations",
                            f"{data.name}: trim")
        loads, forcing = (np.array(v).ravel() for v in self._means(z, p))
        unknowns = dict(zip(self.names, map(float, z)))
        controls = [z[-1] if self.thrust_target else collective, cyclic[0], cyclic[1]]
        u = rotor.input_vector(controls, hub, None if ni else inflow)
        # Blade b is blade 1 an azimuth 2 pi (b - 1) / N_b ahead (Sec. 3.4.2).
        lead = z[:n * self.basis.size].reshape((n, self.basis.size), order="F")
        harmonics, coefficients = {}, {}
        for b in range(1, nb + 1):
            for k, c in enumerate(rotor.blade.coordinates):
                y = self.basis.shifted(lead[k], 2 * np.pi * (b - 1) / nb)
                coefficients[f"{c}_{b}"] = y
                harmonics.update(zip(self.basis.names(f"{c}_{b}"), map(float, y)))
        coefficients.update({s: [unknowns[s]] for s in pitt_peters.INFLOW_STATES[:ni]})
        condition = {"hub_motion": dict(zip(HUB_MOTION, map(float, hub)))}
        return TrimResult(
            unknowns, dict(zip(self.labels, map(float, g))), norm,
            rotor.orbit(coefficients, u, self.basis.azimuths, condition), iterations,
            "newton", time.perf_counter() - started, harmonics,
            dict(zip(rotor.inputs, map(float, u))),
            dict(zip(rotor.output_names, map(float, np.concatenate([loads, forcing])))))
