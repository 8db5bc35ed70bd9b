"""Trim: steady coordinated helical turn by harmonic balance (Sec. 3.4, Eqns. 3.15-3.69).

Unknowns (Eqn. 3.15): the pilot trim inputs and ``alpha, beta, phi, theta`` (Eqn. 3.32;
``alpha`` and ``beta`` are dropped in hover, where they do not exist, together with the two
equations they pair with); for every modal displacement the constant and the cosine/sine
harmonics of Eqn. 3.49 (``trim_harmonics`` per body, 0 for wings: modal constants), for a
rotor's blades those of blade 1 only (below); every other non-rigid state (inflow) as a
constant (Sec. 3.4.3); and each nacelle torque (Eqn. 3.58), whose nacelle angle is a trim
*condition* (Eqns. 3.59-3.62). The LCTR2 has 8 + 6 + 2 x 2 x 7 + 6 = 48 (Sec. 4.2.1), +2
torques with pinned nacelles (Sec. 4.3.1), two fewer in hover; the XV-15 28 (Sec. 4.1.1).

Equations: the six force and moment equations averaged over the azimuth (Eqns. 3.39-3.44),
turn coordination and flight path (Eqns. 3.45-3.47), the harmonic balance of each modal
equation (Eqn. 3.54; blade 1's for a rotor), the averaged nacelle hinge equation (Eqn. 3.62)
and the averaged inflow equations. Azimuth integrals are means over ``N_psi`` equally spaced
azimuths (exact for harmonics below ``N_psi``).

Blade 1 only (Sec. 3.4.2): a rotor whose blades are identical is trimmed on blade 1's
harmonics, the other blades following it shifted in azimuth, and the aircraft residual is
evaluated at only ``N_psi / G`` azimuths when the whole aircraft has the blade symmetry; both
premises are checked on the residual (:mod:`workbench.aircraft.blade_symmetry`).

Reading of the reference equations
----------------------------------
* Eqns. 3.25-3.27: ``p0 = -psi_dot sin(theta0)``, ``q0 = psi_dot sin(phi0) cos(theta0)``,
  ``r0 = psi_dot cos(phi0) cos(theta0)``; Eqns. 3.29-3.31: ``u0 = V cos(a) cos(b)``,
  ``v0 = V sin(b)``, ``w0 = V sin(a) cos(b)``.
* Eqn. 3.45 (turn coordination, zero lateral specific force, i.e. ``r0 u0 - p0 w0 =
  g sin(phi0) cos(theta0)`` from Eqn. 3.17 with ``Y = 0``, divided by ``g cos(theta0)``):
  ``(psi_dot V / g)(cos(phi0) cos(a0) + tan(theta0) sin(a0)) cos(b0) - sin(phi0) = 0``;
  the OCR's ``cos(theta0)`` in the first product is ``cos(alpha0)`` by this derivation.
  Straight flight: ``sin(phi0) = 0`` (Eqn. 3.46).
* Eqn. 3.47 (flight path; inertial z down, climb positive): the inertial climb rate is
  ``u sin(theta) - v sin(phi) cos(theta) - w cos(phi) cos(theta)``, so
  ``sin(gamma) - [cos(a) cos(b) sin(theta) - cos(theta)(sin(b) sin(phi) + sin(a) cos(b)
  cos(phi))] = 0``; the OCR's ``+`` before the bracket must be ``-`` (zero alpha and beta
  in a climb need ``theta = gamma``).
* Eqns. 3.49-3.51 with ``psi = Omega t``: ``xi = y0 + sum (y_kc cos k psi + y_ks sin k psi)``,
  ``xi' = Omega dxi/dpsi``, ``xi'' = Omega^2 d2xi/dpsi2``; a blade state's ``psi`` and
  ``Omega`` are its own rotor's (one clock per rotor speed, all sampled at the same
  ``N_psi`` azimuths of their own revolution), so a tail rotor trims on its own azimuth.
  The series and the projections of Eqn. 3.54 are those of
  :class:`~workbench.aircraft.harmonic_balance.FourierBasis`, the isolated rotor's too.

Scaling: force equations are divided by the weight, moment equations by the weight times
``reference_length`` (the largest body offset, at least one length unit), all others by
their own Jacobian row norm at the first iterate; convergence is ``max |scaled| < tol``.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import Callable

import casadi as ca
import numpy as np
import scipy.optimize
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import maximum_bipartite_matching

from workbench.aircraft.blade_symmetry import azimuth_symmetry, blade_one_followers
from workbench.aircraft.harmonic_balance import FourierBasis, TrimResult, fourier_basis_at, newton
from workbench.aircraft.linearize import OperatingPoint
from workbench.aircraft.rigid_body import RIGID_STATES
from workbench.errors import ConfigError, TrimError


@dataclass(frozen=True)
class TrimCondition:
    """A steady coordinated helical turn (Sec. 3.4).

    Parameters
    ----------
    speed : float
        Flight speed V0 in the model's velocity unit (m/s or ft/s).
    climb : float
        Flight-path angle gamma0, rad.
    turn_rate : float
        Turn rate psi_dot0, rad/s.
    nacelle_angles : dict
        Hinge angle of each nacelle body, rad (default: the body's ``trim_angle_deg``).
    n_psi : int or None
        Azimuths for the harmonic balance (default 4 * n_blades of the first rotor, or 1
        without periodic terms).
    """

    speed: float = 0.0
    climb: float = 0.0
    turn_rate: float = 0.0
    nacelle_angles: dict = field(default_factory=dict)
    n_psi: int | None = None

    def describe(self) -> dict:
        """JSON-ready description (speed in the model unit, angles in deg)."""
        return {"speed": self.speed, "climb_deg": float(np.rad2deg(self.climb)),
                "turn_rate_deg_s": float(np.rad2deg(self.turn_rate)),
                "nacelle_angles_deg": {k: float(np.rad2deg(v))
                                       for k, v in self.nacelle_angles.items()}}


BLADE_MODES = ("auto", "one", "all")


class TrimProblem:
    """The algebraic trim equations ``R(y) = 0`` of an aircraft at a condition, in CasADi.

    Parameters
    ----------
    aircraft : Aircraft
    condition : TrimCondition
    blades : {"auto", "one", "all"}
        ``"one"``: blade 1's harmonics and harmonic balance per rotor (the dissertation's
        unknowns, Sec. 3.4.2), the other blades following blade 1 shifted in azimuth;
        ``"all"``: every blade's harmonics and every blade's harmonic balance; ``"auto"``
        (default): blade 1 for every rotor whose blades are identical (checked on the residual,
        see the module docstring), every blade for the others.

    Attributes
    ----------
    names : tuple of str
        Trim unknowns (angles rad, stick in, torques in the model's moment unit).
    labels : tuple of str
        Trim equations, one per unknown.
    psi : ndarray
        The ``N_psi`` azimuths of the harmonic balance, rad.
    blade_one : tuple of str
        Rotor bodies trimmed on blade 1 (the others carry every blade).
    followers : dict
        Displacement state of blade ``b > 1`` -> ``(blade 1's state, 2 pi (b - 1) / N_b)``.
    evaluated_azimuths : int
        Azimuths at which the aircraft residual is evaluated per iteration (``N_psi``, or
        ``N_psi / G`` when the blade symmetry gives the rest by permutation).

    Raises
    ------
    TrimError
        Unknown ``blades`` option, or ``blades="one"`` for a rotor whose blades differ.
    """

    def __init__(self, aircraft, condition: TrimCondition, blades: str = "auto"):
        if blades not in BLADE_MODES:
            raise TrimError(f"blades must be one of {', '.join(BLADE_MODES)}, got {blades!r}",
                            aircraft.source)
        self.aircraft, self.condition, self.blades = aircraft, condition, blades
        ac = aircraft
        states = ac.states
        omega = ac.rotation_speed
        hover = condition.speed == 0.0
        pilot = list(ac.mixing.trim_inputs or ac.mixing.pilot_inputs)
        fixed: dict[str, float] = {}
        trim_inputs: list[str] = []
        for body in (ac.bodies[n] for n in ac.tree.order):
            fixed.update(body_fixed(body, condition))
            trim_inputs += list(body.trim_inputs)
        velocities = set(ac.velocity_of.values())
        harmonics: dict[str, int] = {}
        constants: list[str] = []
        for s in states[len(RIGID_STATES):]:
            if s in velocities or s in fixed:
                continue
            if s in ac.velocity_of:
                nh = int(ac.bodies[_owner(ac, s)].trim_harmonics)
                harmonics[s] = nh if omega > 0.0 else 0
            else:
                constants.append(s)
        max_h = max(list(harmonics.values()) + [0])
        periodic = omega > 0.0 and any(r.model.state_names or not _constant_in_psi(ac)
                                       for r in ac.rotors())
        n_psi = condition.n_psi or (max(4 * max([r.model.n_blades for r in ac.rotors()] + [1]),
                                        2 * max_h + 2) if periodic else max(1, 2 * max_h + 1))
        self.psi = 2 * np.pi * np.arange(n_psi) / n_psi
        if blades == "all":
            self.followers, self.blade_one = {}, ()
        else:
            self.followers, self.blade_one = blade_one_followers(aircraft, harmonics, n_psi,
                                                                 blades == "one")
        for s in self.followers:
            del harmonics[s]
        names: list[str] = list(pilot) + ([] if hover else ["alpha", "beta"]) + ["phi", "theta"]
        for s in states[len(RIGID_STATES):]:
            if s in harmonics:
                names.append(s)
                for k in range(1, harmonics[s] + 1):
                    names += [f"{s}_{k}c", f"{s}_{k}s"]
            elif s in constants:
                names.append(s)
        names += trim_inputs
        self.names, self.harmonics, self.fixed = tuple(names), harmonics, fixed
        self.constants = tuple(constants)
        self.pilot, self.trim_inputs, self.hover = pilot, trim_inputs, hover
        self._symmetry_steps = azimuth_symmetry(aircraft, self.blade_one, n_psi)
        self.evaluated_azimuths = n_psi // len(self._symmetry_steps)
        self._build()

    # ------------------------------------------------------------------ equations
    def _build(self) -> None:
        ac, cond = self.aircraft, self.condition
        y = ca.SX.sym("y", len(self.names))
        at = {n: y[i] for i, n in enumerate(self.names)}
        V, gam, tr = cond.speed, cond.climb, cond.turn_rate
        phi, theta = at["phi"], at["theta"]
        alpha, beta = (at["alpha"], at["beta"]) if not self.hover else (0.0, 0.0)
        rigid = {"u": V * ca.cos(alpha) * ca.cos(beta), "v": V * ca.sin(beta),
                 "w": V * ca.sin(alpha) * ca.cos(beta), "p": -tr * ca.sin(theta),
                 "q": tr * ca.sin(phi) * ca.cos(theta), "r": tr * ca.cos(phi) * ca.cos(theta),
                 "phi": phi, "theta": theta, "psi": 0.0}
        u = ca.vertcat(*[at.get(name, 0.0) for name in ac.inputs])
        n = len(ac.states)
        periodic = dict(self.harmonics)
        periodic.update({s: self.harmonics[lead] for s, (lead, _) in self.followers.items()})
        speeds = {s: ac.state_rotation_speed(s) for s in periodic}
        self._bases = bases = {nh: FourierBasis(nh, len(self.psi))
                               for nh in {0, *periodic.values()}}
        # The residual at each azimuth enters the equations as a placeholder f_j; its value
        # and exact Jacobian come from one compiled residual Jacobian (chain rule in
        # evaluate), so the trim problem is not a copy of the aircraft per azimuth.
        placeholders = ca.SX.sym("f", n, len(self.psi))
        xs, xds, fs = [], [], []
        for psi in self.psi:
            x = [0.0] * n
            xd = [0.0] * n
            for s, value in rigid.items():
                x[ac.state_index[s]] = value
            xd[ac.state_index["psi"]] = tr
            for s, value in self.fixed.items():
                x[ac.state_index[s]] = value
            for s, nh in periodic.items():
                # Eqns. 3.49-3.51 on the state's own clock; a follower is its lead blade's
                # series evaluated at the lead's azimuth plus the blade spacing.
                lead, shift = self.followers.get(s, (s, 0.0))
                coefficients = [at[name] for name in bases[nh].names(lead)]
                series = [sum(c * b for c, b in zip(coefficients, column))
                          for column in fourier_basis_at(nh, psi + shift)]
                omega = speeds[s]
                val, d1, d2 = series[0], omega * series[1], omega**2 * series[2]
                i, iv = ac.state_index[s], ac.state_index[ac.velocity_of[s]]
                x[i], x[iv], xd[i], xd[iv] = val, d1, d1, d2
            for s in self.constants:
                x[ac.state_index[s]] = at[s]
            xs.append(ca.vertcat(*x))
            xds.append(ca.vertcat(*xd))
            fs.append(placeholders[:, len(fs)])
        weight = _mass(ac) * ac.environment["gravity"]
        origins = ca.Function("origins", [ac.x], [ca.horzcat(*[m.position for m in
                                                                ac.motions.values()])])
        length = max(1.0, float(np.max(np.linalg.norm(np.array(origins(np.zeros(ac.x.numel()))),
                                                      axis=0))))
        eqs, labels, scales = [], [], []
        # Harmonic balance (Eqn. 3.54): residual row k projected on a column of the basis.
        project = lambda k, weights: sum(fs[j][k] * w for j, w in enumerate(weights))
        mean = lambda k: project(k, bases[0].projection[:, 0])
        for k, s in enumerate(RIGID_STATES[:6]):
            eqs.append(mean(k))
            labels.append(f"{s} ({'force' if k < 3 else 'moment'})")
            scales.append(weight if k < 3 else weight * length)
        if not self.hover:
            g = ac.environment["gravity"]
            eqs.append((tr * V / g) * (ca.cos(phi) * ca.cos(alpha) + ca.tan(theta) * ca.sin(alpha))
                       * ca.cos(beta) - ca.sin(phi))
            labels.append("turn coordination")
            eqs.append(np.sin(gam) - (ca.cos(alpha) * ca.cos(beta) * ca.sin(theta)
                                      - ca.cos(theta) * (ca.sin(beta) * ca.sin(phi)
                                                         + ca.sin(alpha) * ca.cos(beta)
                                                         * ca.cos(phi))))
            labels.append("flight path")
            scales += [1.0, 1.0]
        for s, nh in self.harmonics.items():
            row = ac.state_index[ac.velocity_of[s]]
            basis = bases[nh]
            for column, label in enumerate(basis.labels()):
                eqs.append(project(row, basis.projection[:, column]))
                labels.append(f"{ac.velocity_of[s]} ({'mean' if column == 0 else label})")
                scales.append(None)
        for s in self.fixed:
            row = ac.state_index[ac.velocity_of[s]]
            eqs.append(mean(row))
            labels.append(f"{ac.velocity_of[s]} (mean)")
            scales.append(None)
        for s in self.constants:
            eqs.append(mean(ac.state_index[s]))
            labels.append(f"{s} (mean)")
            scales.append(None)
        R = ca.vertcat(*eqs)
        self.labels = tuple(labels)
        self.y = y
        f = ca.vec(placeholders)
        self._equations = ca.Function("trim_equations", [y, f],
                                      [R, ca.jacobian(R, y), ca.jacobian(R, f)])
        X, XD = ca.horzcat(*xs), ca.horzcat(*xds)
        self._maps = ca.Function("trim_maps", [y], [X, XD, u, ca.jacobian(ca.vec(X), y),
                                                    ca.jacobian(ca.vec(XD), y),
                                                    ca.jacobian(u, y)])
        self._jacobian_maps = {}
        self._last = None
        self.sparsity = self._structure()
        self._scales = scales
        self._weight = weight
        self._points = ca.Function("trim_points", [y], [X.T, XD.T, u])

    def _residual_at(self, n_azimuths: int) -> ca.Function:
        if n_azimuths not in self._jacobian_maps:
            self._jacobian_maps[n_azimuths] = self.aircraft.jacobians.residual_derivatives.map(n_azimuths)
        return self._jacobian_maps[n_azimuths]

    def _structure(self) -> np.ndarray:
        """Boolean pattern of the trim Jacobian (chain rule of the patterns)."""
        n_psi, n = len(self.psi), len(self.aircraft.states)
        pattern = lambda sp: np.array(ca.DM(sp, 1.0)) != 0.0
        eq = self._equations
        dRdy, dRdf = pattern(eq.sparsity_out(1)), pattern(eq.sparsity_out(2))
        maps = self._maps
        dX, dXD, du = (pattern(maps.sparsity_out(k)) for k in (3, 4, 5))
        jac = self.aircraft.jacobians.residual_derivatives
        f_xd, f_x, f_u = (pattern(jac.sparsity_out(k)) for k in (1, 2, 3))
        total = dRdy.copy()
        for j in range(n_psi):
            rows = slice(j * n, (j + 1) * n)
            dfj = (f_xd.astype(int) @ dXD[rows] + f_x.astype(int) @ dX[rows]
                   + f_u.astype(int) @ du) > 0
            total |= (dRdf[:, rows].astype(int) @ dfj) > 0
        return total

    def _evaluate(self, y, every_azimuth: bool = False):
        # Newton evaluates its accepted trial point again as the next iterate, and the trim
        # its solution once more: one remembered evaluation serves them.
        key = (np.asarray(y, float).tobytes(), every_azimuth)
        if self._last is not None and self._last[0] == key:
            return self._last[1][0].copy(), self._last[1][1].copy()
        R, J = self._evaluate_now(np.asarray(y, float), every_azimuth)
        self._last = (key, (R, J))
        return R.copy(), J.copy()

    def _evaluate_now(self, y, every_azimuth: bool):
        n_psi, n = len(self.psi), len(self.aircraft.states)
        X, XD, u, dX, dXD, du = (np.array(m) for m in self._maps(y))
        steps = [np.arange(n)] if every_azimuth else self._symmetry_steps
        n_eval = n_psi // len(steps)
        f, f_xd, f_x, f_u = (np.array(m) for m in self._residual_at(n_eval)(
            XD[:, :n_eval], X[:, :n_eval], np.repeat(u, n_eval, axis=1),
            np.repeat(self.psi[None, :n_eval], self.aircraft.psi.numel(), axis=0)))
        m = u.shape[0]
        dF = np.zeros((n * n_psi, len(self.names)))
        values = np.zeros((n, n_psi))
        for j in range(n_psi):
            # x(psi_j) = x(psi_j0)[p] (blade symmetry), so f, its rows and columns follow p.
            step, j0 = divmod(j, n_eval)
            p = steps[step]
            cols = slice(j0 * n, (j0 + 1) * n)
            rows = slice(j * n, (j + 1) * n)
            values[:, j] = f[p, j0]
            dF[rows] = (f_xd[:, cols][np.ix_(p, p)] @ dXD[rows]
                        + f_x[:, cols][np.ix_(p, p)] @ dX[rows]
                        + f_u[p, j0 * m:(j0 + 1) * m] @ du)
        R, dRdy, dRdf = (np.array(v) for v in self._equations(y, values.ravel(order="F")))
        return R.ravel(), dRdy + dRdf @ dF

    def scale_vector(self, y0: np.ndarray) -> np.ndarray:
        """Equation scales (see module docstring); ``None`` entries from Jacobian row norms."""
        _, J = self._evaluate(y0)
        out = []
        for k, s in enumerate(self._scales):
            out.append(s if s is not None else max(float(np.linalg.norm(J[k])), 1e-12))
        return np.array(out)

    def structural_check(self) -> None:
        """Structural rank of the trim Jacobian; names the unknowns no equation can fix.

        Raises
        ------
        TrimError
            When the sparsity pattern has no perfect matching (a structurally singular
            problem), naming the unmatched unknowns and equations.
        """
        # The chain-rule pattern keeps entries that vanish identically at this condition
        # (e.g. a sideslip that only enters through a zero turn rate); keep the entries that
        # are nonzero at two generic points.
        rng = np.random.default_rng(0)
        generic = np.zeros_like(self.sparsity)
        for _ in range(2):
            y = 0.05 + 0.02 * rng.standard_normal(len(self.names))
            _, J = self._evaluate(y)
            generic |= np.isfinite(J) & (J != 0.0)
        rows, cols = np.nonzero(self.sparsity & generic)
        n_eq, n_un = len(self.labels), len(self.names)
        if n_eq != n_un:
            raise TrimError(f"{n_eq} trim equations for {n_un} unknowns",
                            self.aircraft.source)
        graph = csr_matrix((np.ones(len(rows)), (rows, cols)), shape=(n_eq, n_un))
        match = maximum_bipartite_matching(graph, perm_type="row")  # row matched to each column
        unmatched = [self.names[j] for j in range(n_un) if match[j] < 0]
        if unmatched:
            matched_rows = set(int(r) for r in match if r >= 0)
            free_eqs = [self.labels[i] for i in range(n_eq) if i not in matched_rows]
            raise TrimError(f"the trim Jacobian is structurally singular: no equation "
                            f"determines {', '.join(unmatched)} (equations left without an "
                            f"unknown: {', '.join(free_eqs)}); check the mixing and controls",
                            self.aircraft.source)

    def evaluate(self, y, every_azimuth: bool = False) -> tuple[np.ndarray, np.ndarray]:
        """Residual and Jacobian at ``y``.

        Parameters
        ----------
        y : array_like
            Unknowns in the order of :attr:`names`.
        every_azimuth : bool
            Evaluate the aircraft residual at all ``N_psi`` azimuths even where the blade
            symmetry gives it by permutation (a check of :attr:`evaluated_azimuths`).
        """
        return self._evaluate(np.asarray(y, float), every_azimuth)

    def blade_harmonics(self, y) -> dict:
        """Every blade's trim harmonics (name -> value), blade 1's shifted for the followers.

        Names are those of the all-blades problem: ``<state>``, ``<state>_<k>c``,
        ``<state>_<k>s`` for every blade displacement state. With ``x_b(psi) = x_1(psi +
        delta)``, ``delta = 2 pi (b - 1) / N_b``: ``c_b = c_1 cos(k delta) + s_1 sin(k delta)``,
        ``s_b = -c_1 sin(k delta) + s_1 cos(k delta)``.
        """
        value = dict(zip(self.names, map(float, np.asarray(y, float))))
        out = {}
        for s in self.aircraft.states:
            if s in self.harmonics:
                lead, shift, nh = s, 0.0, self.harmonics[s]
            elif s in self.followers:
                (lead, shift), nh = self.followers[s], self.harmonics[self.followers[s][0]]
            else:
                continue
            basis = self._bases[nh]
            shifted = basis.shifted([value[name] for name in basis.names(lead)], shift)
            out.update(zip(basis.names(s), map(float, shifted)))
        return out

    def operating_point(self, y) -> OperatingPoint:
        """States and rates at the azimuths and the inputs for unknowns ``y``."""
        X, XD, u = (np.array(m) for m in self._points(y))
        return OperatingPoint(self.psi.copy(), np.atleast_2d(X), np.atleast_2d(XD),
                              u.ravel(), self.condition.describe())


def _mass(aircraft) -> float:
    """Total mass (kg) from the trim's residual Jacobian at rest (``df/dxdot``, row and column
    u), the formula of :meth:`Aircraft.mass_properties` without a second Jacobian."""
    n, m = len(aircraft.states), len(aircraft.inputs)
    E = aircraft.jacobians.residual_derivatives(np.zeros(n), np.zeros(n), np.zeros(m),
                                     np.zeros(aircraft.psi.numel()))[1]
    return float(E[0, 0])


def body_fixed(body, condition: TrimCondition) -> dict:
    """Displacement states a body holds at a trim condition (nacelle angles), rad."""
    if body.hinge_state is None:
        return {}
    return {body.hinge_state: float(condition.nacelle_angles.get(body.name, body.trim_angle))}


def _owner(ac, state: str) -> str:
    for n in ac.tree.order:
        if state in ac.bodies[n].state_names:
            return n
    raise KeyError(state)


def _constant_in_psi(ac) -> bool:
    return not ca.depends_on(ac.residual_expr, ac.psi)


def trim(aircraft, condition: TrimCondition | None = None, initial: dict | None = None,
         tol: float = 1e-9, max_iterations: int = 50,
         progress: Callable[[int, float], None] | None = None,
         continuation: bool = True, blades: str = "auto") -> TrimResult:
    """Trim the aircraft at a flight condition (Sec. 3.4).

    Newton's method with the exact Jacobian (:func:`~workbench.aircraft.harmonic_balance.newton`,
    its Armijo safeguard on the scaled residual); if it stalls in
    forward flight without a given start, a speed continuation (trims at 0 and half the speed,
    each from the previous); then a globalized fallback (``scipy.optimize.least_squares``
    with the exact Jacobian, trust region) followed by Newton polishing.

    Parameters
    ----------
    aircraft : Aircraft
    condition : TrimCondition
    initial : dict, optional
        Starting values of unknowns by name (default zeros, and each body's
        ``trim_initial()``: e.g. a rotor's momentum-theory inflow).
    tol : float
        Convergence on the largest scaled residual.
    max_iterations : int
    progress : callable, optional
        ``progress(iteration, max scaled residual)`` after each Newton step.
    continuation : bool
        Allow the speed continuation.
    blades : {"auto", "one", "all"}
        Blade 1's harmonics only (``"one"``, the dissertation's unknowns), every blade's
        (``"all"``), or blade 1 wherever the blades are identical (``"auto"``); see
        :class:`TrimProblem`. All give the same trim where the blades are identical.

    Returns
    -------
    TrimResult

    Raises
    ------
    TrimError
        Structurally singular problem (names the unmatched unknowns), no convergence (names
        the largest residuals), or a pilot input beyond its range (``controls.limits``).
    """
    started = time.perf_counter()
    condition = condition or TrimCondition()
    problem = TrimProblem(aircraft, condition, blades)
    problem.structural_check()
    y = np.zeros(len(problem.names))
    start = {}
    for body in aircraft.bodies.values():
        start.update(body.trim_initial())
    start.update(initial or {})
    for k, v in start.items():
        if k in problem.names:
            y[problem.names.index(k)] = v
    scale = problem.scale_vector(y)
    y0 = y.copy()
    y, it, ok = newton(problem.evaluate, y, scale, tol, max_iterations, progress)
    method = "newton"
    if not ok and condition.speed != 0.0 and initial is None and continuation:
        # Speed continuation from hover: each trim starts from the previous one.
        try:
            previous = None
            for fraction in (0.0, 0.5):
                step = TrimCondition(condition.speed * fraction, condition.climb,
                                     condition.turn_rate, condition.nacelle_angles,
                                     condition.n_psi)
                previous = trim(aircraft, step, previous.unknowns if previous else None, tol,
                                max_iterations, progress, continuation=False, blades=blades)
            guess = y0.copy()
            for k, v in previous.unknowns.items():
                if k in problem.names:
                    guess[problem.names.index(k)] = v
            y2, it2, ok = newton(problem.evaluate, guess, scale, tol, max_iterations, progress)
            it += it2
            if ok:
                y, method = y2, "continuation+newton"
        except TrimError:
            ok = False
    if not ok:
        fun = lambda z: problem.evaluate(z)[0] / scale
        jac = lambda z: problem.evaluate(z)[1] / scale[:, None]
        sol = scipy.optimize.least_squares(fun, y, jac=jac, method="trf", xtol=1e-15,
                                           ftol=1e-15, gtol=1e-15, max_nfev=500)
        y, it2, ok = newton(problem.evaluate, sol.x, scale, tol, max_iterations, progress)
        it += it2 + int(sol.nfev)
        method = "least_squares+newton"
    R, _ = problem.evaluate(y)
    scaled = R / scale
    residuals = dict(zip(problem.labels, map(float, scaled)))
    worst = float(np.max(np.abs(scaled))) if scaled.size else 0.0
    if not ok or not np.all(np.isfinite(y)):
        order = np.argsort(-np.abs(scaled))[:3]
        listing = ", ".join(f"{problem.labels[i]} = {scaled[i]:.3g}" for i in order)
        raise TrimError(f"trim did not converge at {_condition_text(condition)}; largest "
                        f"scaled residuals: {listing}", aircraft.source)
    unknowns = dict(zip(problem.names, map(float, y)))
    _check_limits(aircraft, unknowns, condition)
    point = problem.operating_point(y)
    return TrimResult(unknowns, residuals, worst, point, it, method,
                      time.perf_counter() - started, problem.blade_harmonics(y),
                      dict(zip(aircraft.inputs, map(float, point.u))))


#: Knot in the model's velocity unit, by ``units.length``.
KNOT_IN = {"m": 0.5144444444444445, "ft": 1.6878098571011957}


def trim_condition(aircraft, speed_kt: float = 0.0, climb_deg: float = 0.0,
                   turn_rate_deg_s: float = 0.0, nacelle_deg: dict | None = None) -> TrimCondition:
    """A trim condition from the units of the command line and design files, checked.

    Parameters
    ----------
    aircraft : Aircraft
        Gives the velocity unit (``units.length``: m or ft) and the nacelles.
    speed_kt : float
        Flight speed, kt (>= 0).
    climb_deg : float
        Flight-path angle, deg (strictly between -90 and 90).
    turn_rate_deg_s : float
        Turn rate, deg/s.
    nacelle_deg : dict, optional
        Nacelle body name -> hinge angle, deg (default each nacelle's ``trim_angle_deg``).

    Raises
    ------
    ConfigError
        A nacelle the aircraft does not have, a value that is not a finite number in its
        range, or a length unit that is not m or ft.
    """
    known = [n for n, b in aircraft.bodies.items() if b.hinge_state is not None]
    for name in nacelle_deg or {}:
        if name not in known:
            raise ConfigError(f"no nacelle {name!r} to set (nacelles: "
                              f"{', '.join(known) or 'none'})", aircraft.source)
    for label, value, low, high in (("speed_kt (--speed)", speed_kt, 0.0, math.inf),
                                    ("climb_deg (--climb)", climb_deg, -90.0, 90.0),
                                    ("turn_rate_deg_s (--turn-rate)", turn_rate_deg_s, -math.inf, math.inf),
                                    *((f"nacelle angle {k} (--nacelle)", v, -math.inf, math.inf)
                                      for k, v in (nacelle_deg or {}).items())):
        if not (isinstance(value, (int, float)) and math.isfinite(value) and low <= value <= high
                and not (high == 90.0 and abs(value) == 90.0)):
            bounds = {0.0: ">= 0", -90.0: "strictly between -90 and 90"}.get(low, "finite")
            raise ConfigError(f"{label} must be a number {bounds}, got {value!r}", "trim condition")
    unit = aircraft.units.get("length", "m")
    if unit not in KNOT_IN:
        raise ConfigError(f"units.length must be m or ft to convert knots, got {unit!r}",
                          f"{aircraft.source}: field units.length")
    return TrimCondition(speed=float(speed_kt) * KNOT_IN[unit], climb=np.deg2rad(climb_deg),
                         turn_rate=np.deg2rad(turn_rate_deg_s),
                         nacelle_angles={k: np.deg2rad(v) for k, v in (nacelle_deg or {}).items()})


def _condition_text(condition: TrimCondition) -> str:
    return (f"V = {condition.speed:g}, gamma = {np.rad2deg(condition.climb):g} deg, "
            f"turn rate = {np.rad2deg(condition.turn_rate):g} deg/s")


#: Largest blade pitch any trim may need, rad: beyond 90 deg a blade is feathered past edgewise
#: and the blade-element model (small inflow angles, no reverse-pitch aerodynamics) has no meaning.
MAX_BLADE_PITCH = np.pi / 2
#: Largest pilot input a trim may need where the file declares no ``controls.limits`` for it,
#: inches of stick (models whose ``units.stick`` is ``in``): no cockpit control travels a metre.
MAX_STICK_TRAVEL_IN = 40.0
#: The rotor actuators that are blade pitch angles (rad), by their last name component.
_PITCH_ACTUATORS = ("theta_0", "theta_1c", "theta_1s")


def _check_limits(aircraft, unknowns: dict, condition: TrimCondition) -> None:
    """A trim is refused when it needs a pilot input beyond the file's ``controls.limits`` (or,
    for an input without limits, beyond :data:`MAX_STICK_TRAVEL_IN`), or a blade pitch beyond
    :data:`MAX_BLADE_PITCH` (a 1e12 kg fuselage "trims" at 9e9 in of collective otherwise)."""
    mixing = aircraft.mixing
    for actuator, gearing in (mixing.gains or {}).items():
        if actuator.rsplit(".", 1)[-1] not in _PITCH_ACTUATORS:
            continue
        pitch = float(mixing.offsets.get(actuator, 0.0)) + sum(
            float(k) * unknowns.get(u, 0.0) for u, k in gearing.items())
        if not abs(pitch) <= MAX_BLADE_PITCH:
            sticks = ", ".join(f"{u} = {unknowns[u]:.4g}" for u in gearing if u in unknowns)
            raise TrimError(f"trim needs blade pitch {actuator} = {np.rad2deg(pitch):.4g} deg ({sticks}) "
                            f"at {_condition_text(condition)}: beyond +-90 deg no rotor trims; check the "
                            f"masses, the rotor data and the gearing", f"{aircraft.source}: field controls.mixing")
    limits = aircraft.control_limits
    if aircraft.units.get("stick", "in") == "in":
        for name in mixing.pilot_inputs:
            if name in unknowns and name not in limits and not abs(unknowns[name]) <= MAX_STICK_TRAVEL_IN:
                raise TrimError(f"trim needs {name} = {unknowns[name]:.4g} in at {_condition_text(condition)}: "
                                f"beyond any stick's travel (+-{MAX_STICK_TRAVEL_IN:g} in; the file declares no "
                                f"controls.limits.{name}); check the masses, the gearing and the condition",
                                f"{aircraft.source}: field controls")
    for name, (low, high) in limits.items():
        if name in unknowns and not low <= unknowns[name] <= high:
            raise TrimError(f"trim needs {name} = {unknowns[name]:.4g}, beyond its range "
                            f"[{low:g}, {high:g}] at {_condition_text(condition)}: the "
                            f"condition is out of the controls' reach",
                            f"{aircraft.source}: field controls.limits.{name}")
