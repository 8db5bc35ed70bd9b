"""Isolated rotor in CasADi: blades, Pitt-Peters inflow and hub loads as one implicit residual,
with its harmonic-balance trim and MBC linearization (dissertation Ch. 2-3).

A :class:`Rotor` has ``N_b`` identical blades (:mod:`~workbench.aircraft.blades`: articulated
rigid blades on a flap hinge, or hingeless beams reduced to their rotating modes) defined by a
:class:`~workbench.aircraft.rotor_data.RotorData`. The model is the implicit residual
``f(xdot, x, u, psi) = 0`` (Sec. 2.5.12, 2.6) with

* states ``x``: blade coordinates ``q_k_b`` (mode k, blade b = 1..N_b), their rates
  ``q_k_dot_b``, and the inflow ``lambda_0, lambda_s, lambda_c`` (with Pitt-Peters);
* inputs ``u``: ``theta_0, theta_1c, theta_1s`` (rad; ``theta = theta_0 + theta_1c cos psi +
  theta_1s sin psi`` at each blade's azimuth), the hub motion of
  :data:`workbench.aircraft.blade_kinematics.HUB_MOTION` (non-rotating shaft axes) and, with
  ``inflow: prescribed``, the inflow coefficients;
* ``psi``: azimuth of blade 1 (blade b at ``psi + 2 pi (b - 1) / N_b``).

The airloads at every blade point are the quasi-steady blade-element ones of
:mod:`~workbench.aircraft.blade_aerodynamics`, from the absolute velocity of the elastic axis
(:mod:`~workbench.aircraft.blade_kinematics`) minus the inflow velocity ``lambda(r, psi) Omega
R`` down the shaft.

Hub loads (Sec. 2.7, Eqns. 2.134-2.140) by force summation: ``F = sum w (f_A - m (a - g))``,
``M = sum w (R x (f_A - m (a - g)) + m_A)`` about the hub centre (the elastic offset's
``R_e x F`` of Eqn. 2.137 is inside ``R``), rotated to the non-rotating shaft axes and summed
over blades. An articulated blade sums its section mass on the axis; a hingeless blade takes
:meth:`workbench.aircraft.modal_beam.ModalBeam.root_loads` (section CG offsets, radii of gyration,
lumped masses). The inflow is forced by the aerodynamic thrust only (Sec. 2.6).

Trim: :class:`~workbench.aircraft.rotor_trim.RotorTrimProblem`, the harmonic balance of blade
1 and the steady inflow (Sec. 3.4.2-3.4.3) solved by :mod:`workbench.aircraft.harmonic_balance`.

Linearization (Sec. 3.6.1, 3.5.2): the aircraft's path,
:func:`workbench.aircraft.linearize.azimuth_models`: ``E, F, G`` by exact AD (the rotor's
:attr:`Rotor.jacobians`) at azimuths around the trimmed orbit, multi-blade coordinates ``x_R =
T(psi) x_F`` (:mod:`workbench.aircraft.mbc`, general ``N_b``: collective, cyclic pairs and, for
even ``N_b``, the differential ``(-1)^b`` coordinate), ``A_F = (E T)^-1 (F T - E T_dot)``,
``B_F = (E T)^-1 G``; the LTI model is their azimuth average (Eqns. 3.92-3.96; the
dissertation averages ``A_R`` first -- transforming each azimuth before averaging is the exact
reading, and the periodic content left over is reported).
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Sequence

import casadi as ca
import numpy as np

from workbench.aircraft import inflow as pitt_peters
from workbench.aircraft.airfoil import analytic_airfoil
from workbench.aircraft.blade_aerodynamics import section_airloads, tip_loss_factor
from workbench.aircraft.blade_kinematics import (HUB_MOTION, hub_motion_in_rotating, point_kinematics,
                                                 rotating_from_nonrotating)
from workbench.aircraft.blades import ElasticBlade, RigidFlapBlade
from workbench.aircraft.harmonic_balance import TrimResult, fourier_basis_at
from workbench.aircraft.jacobians import Jacobians
from workbench.aircraft.linearize import OperatingPoint, azimuth_models
from workbench.aircraft.mbc import mbc_coordinate_names, place_blade_transform
from workbench.aircraft.rotor_data import INFLOW_MODELS, ROOTS, RotorData, rotor_from_mapping
from workbench.aircraft.rotor_trim import RotorTrimProblem
from workbench.aircraft.tree import cross
from workbench.config import load_yaml
from workbench.errors import ConfigError, ModelError, TrimError
from workbench.lti.linear_model import LinearModel

CONTROLS = ("theta_0", "theta_1c", "theta_1s")
OUTPUTS = ("F_x", "F_y", "F_z", "M_x", "M_y", "M_z", "C_T", "C_sin", "C_cos")


@dataclass
class RotorLinearization:
    """Linear model of an isolated rotor in multi-blade coordinates.

    Attributes
    ----------
    model : LinearModel
        Azimuth-averaged fixed-frame model (states: MBC coordinates, their rates, inflow).
    periodic_content : float
        ``max_psi |A_F(psi) - A_F_avg| / max |A_F_avg|`` (0 for an axisymmetric condition).
    A_fixed : ndarray, shape (n_psi, n, n)
        ``A_F`` at every azimuth.
    A_rotating : ndarray, shape (n_psi, n, n)
        ``A_R`` at every azimuth.
    azimuths : ndarray
        rad.
    seconds : float
        Wall time of the linearization.
    """

    model: LinearModel
    periodic_content: float
    A_fixed: np.ndarray
    A_rotating: np.ndarray
    azimuths: np.ndarray
    seconds: float


class Rotor:
    """Isolated rotor model (see the module docstring).

    Parameters
    ----------
    data : RotorData

    Attributes
    ----------
    residual : casadi.Function
        ``(xdot, x, u, psi) -> r``; rows: kinematic ``q_dot - v`` (m/s or 1/s), modal
        equations (N m), inflow (thrust-coefficient units).
    outputs : casadi.Function
        ``(xdot, x, u, psi) -> y`` with :data:`OUTPUTS` (hub loads N, N m, non-rotating shaft
        axes; coefficients).
    blade_terms : casadi.Function
        ``(q, qdot, qddot, psi_b, controls, hub, lambda) -> (residual, F, M, forcing)`` of one
        blade at azimuth ``psi_b``.
    jacobians : Jacobians
        Exact derivatives of :attr:`residual` and :attr:`outputs`, compiled on first use.
    states, inputs : tuple of str
    output_names : tuple of str
        :data:`OUTPUTS`, the rows of :attr:`outputs`.
    """

    output_names = OUTPUTS

    def __init__(self, data: RotorData):
        if data.root not in ROOTS:
            raise ModelError(f"unknown root {data.root!r} (known: {', '.join(ROOTS)})",
                             f"{data.name}: field root")
        if data.inflow not in INFLOW_MODELS:
            raise ModelError(f"unknown inflow model {data.inflow!r} (known: "
                             f"{', '.join(INFLOW_MODELS)})", f"{data.name}: field inflow")
        if data.direction not in (1, -1):
            raise ModelError("direction must be +1 (counter-clockwise) or -1 (clockwise)",
                             f"{data.name}: field direction")
        airfoils = dict(data.airfoils) or {"default": analytic_airfoil("default")}
        for name in set(data.stations.airfoil):
            if name not in airfoils:
                raise ModelError(f"unknown airfoil {name!r} (known: {', '.join(airfoils)})",
                                 f"{data.name}: field blade.stations.airfoil")
        self.data = replace(data, airfoils=airfoils)
        started = time.perf_counter()
        if data.root == "articulated":
            self.blade = RigidFlapBlade(self.data)
        else:
            if data.beam is None:
                raise ModelError("a hingeless rotor needs a beam", f"{data.name}: field structure")
            self.blade = ElasticBlade(self.data)
        self.n_modes = len(self.blade.coordinates)
        self._build_blade()
        self._build_rotor()
        self.build_seconds = time.perf_counter() - started
        self._trim_problems: dict[tuple, RotorTrimProblem] = {}

    # -- construction --------------------------------------------------------------------------

    @property
    def n_inflow(self) -> int:
        """Number of inflow states (3 with Pitt-Peters, 0 when prescribed)."""
        return 3 if self.data.inflow == "pitt_peters" else 0

    def _build_blade(self) -> None:
        data, blade = self.data, self.blade
        n = self.n_modes
        q = blade.q
        qd, qdd = ca.SX.sym("qd", n), ca.SX.sym("qdd", n)
        psi, controls = ca.SX.sym("psi"), ca.SX.sym("controls", 3)
        hub_in, lam = ca.SX.sym("hub", len(HUB_MOTION)), ca.SX.sym("lambda", 3)
        omega, big_r, s = data.rotation_speed, data.radius, data.direction
        hub = hub_motion_in_rotating(hub_in, psi, omega, s)
        t_rn = rotating_from_nonrotating(psi, s)
        theta_c = controls[0] + controls[1] * ca.cos(psi) + controls[2] * ca.sin(psi)
        theta_c_rate = omega * (-controls[1] * ca.sin(psi) + controls[2] * ca.cos(psi))
        coupling = blade.pitch_coupling(q)
        coupling_rate = ca.jtimes(ca.SX(coupling), q, qd) if not isinstance(coupling, float) \
            else 0.0
        # Freestream and momentum inflow for tip loss (dimensionless, positive down).
        lambda_f = -hub_in[2] / (omega * big_r)
        loads, accelerations = [], []
        force_total, moment_total = ca.SX.zeros(3), ca.SX.zeros(3)
        thrust = c_sin = c_cos = 0.0
        norm = data.density * math.pi * big_r**2 * (omega * big_r) ** 2
        down = t_rn[:, 2]                       # NR z (down) in rotating components
        for st in blade.stations:
            velocity, acceleration, _ = point_kinematics(st.position, q, qd, qdd, hub)
            accelerations.append(acceleration)
            r_nd = st.radius / big_r
            if st.aero and data.density > 0.0:
                lam_local = pitt_peters.inflow_at(lam, r_nd, psi)
                air = lam_local * omega * big_r * down
                theta = theta_c + st.twist + s * st.twist_elastic + coupling
                theta_rate = (theta_c_rate + s * ca.jtimes(st.twist_elastic, q, qd)
                              + coupling_rate)
                tip = tip_loss_factor(data.n_blades, r_nd, lambda_f + lam[0]) \
                    if data.tip_loss else 1.0
                f, m1 = section_airloads(velocity, air, st.frame, theta, theta_rate, st.chord,
                                         st.ac_offset, data.airfoils[st.airfoil], data, tip)
            else:
                f, m1 = ca.SX.zeros(3), ca.SX(0.0)
            loads.append((f, m1))
            net = f - st.mass * (acceleration - hub.gravity)
            force_total += st.weight * net
            moment_total += st.weight * (cross(st.position, net) + m1 * st.frame[0, :].T)
            d_thrust = -st.weight * ca.dot(f, down)
            thrust += d_thrust
            c_sin += d_thrust * r_nd * ca.sin(psi)
            c_cos += d_thrust * r_nd * ca.cos(psi)
        residual = blade.structural_residual(q, qd, qdd, hub, loads, accelerations, theta_c)
        force_total, moment_total = blade.root_loads(q, qd, qdd, hub, loads, theta_c,
                                                     (force_total, moment_total))
        forcing = ca.vertcat(thrust, c_sin, c_cos) / (norm if norm > 0 else 1.0)
        self.blade_terms = ca.Function(
            f"{data.name}_blade", [q, qd, qdd, psi, controls, hub_in, lam],
            [residual, ca.mtimes(t_rn.T, force_total), ca.mtimes(t_rn.T, moment_total),
             forcing],
            ["q", "qdot", "qddot", "psi", "controls", "hub", "lambda"],
            ["residual", "force", "moment", "forcing"])

    def _build_rotor(self) -> None:
        data = self.data
        nb, n, ni = data.n_blades, self.n_modes, self.n_inflow
        names = self.blade.coordinates
        self.states = tuple(
            [f"{c}_{b}" for b in range(1, nb + 1) for c in names]
            + [f"{c}_dot_{b}" for b in range(1, nb + 1) for c in names]
            + list(pitt_peters.INFLOW_STATES[:ni]))
        self.inputs = CONTROLS + HUB_MOTION + (pitt_peters.INFLOW_STATES if ni == 0 else ())
        nx, nu = len(self.states), len(self.inputs)
        xd, x, u, psi = ca.SX.sym("xdot", nx), ca.SX.sym("x", nx), ca.SX.sym("u", nu), \
            ca.SX.sym("psi")
        pos, vel = x[:nb * n], x[nb * n:2 * nb * n]
        acc = xd[nb * n:2 * nb * n]
        controls, hub = u[:3], u[3:3 + len(HUB_MOTION)]
        lam = x[2 * nb * n:] if ni else u[3 + len(HUB_MOTION):]
        blade_res, forcing = [], ca.SX.zeros(3)
        force, moment = ca.SX.zeros(3), ca.SX.zeros(3)
        for b in range(nb):
            sl = slice(b * n, (b + 1) * n)
            psi_b = psi + 2.0 * math.pi * b / nb
            r_b, f_b, m_b, c_b = self.blade_terms(pos[sl], vel[sl], acc[sl], psi_b, controls,
                                                  hub, lam)
            blade_res.append(r_b)
            force += f_b
            moment += m_b
            forcing += c_b
        rows = [xd[:nb * n] - vel, ca.vertcat(*blade_res)]
        if ni:
            omega_r = data.rotation_speed * data.radius
            rows.append(pitt_peters.pitt_peters_residual(
                xd[2 * nb * n:] / data.rotation_speed, lam, forcing, hub[0] / omega_r,
                hub[1] / omega_r, -hub[2] / omega_r, data.direction))
        residual, outputs = ca.vertcat(*rows), ca.vertcat(force, moment, forcing)
        self.residual = ca.Function(f"{data.name}_residual", [xd, x, u, psi], [residual],
                                    ["xdot", "x", "u", "psi"], ["r"])
        self.outputs = ca.Function(f"{data.name}_outputs", [xd, x, u, psi], [outputs],
                                   ["xdot", "x", "u", "psi"], ["y"])
        self.jacobians = Jacobians(xd, x, u, psi, residual, outputs, self.residual)

    # -- helpers -------------------------------------------------------------------------------

    def input_vector(self, controls=(0.0, 0.0, 0.0), hub=None, inflow=None) -> np.ndarray:
        """Assemble ``u`` from controls (rad), hub motion (15-vector) and prescribed inflow."""
        hub = np.zeros(len(HUB_MOTION)) if hub is None else np.asarray(hub, float)
        parts = [np.asarray(controls, float), hub]
        if self.n_inflow == 0:
            parts.append(np.zeros(3) if inflow is None else np.asarray(inflow, float))
        return np.concatenate(parts)

    def hub_motion(self, mu: float = 0.0, climb_ratio: float = 0.0,
                   gravity: float = 0.0) -> np.ndarray:
        """Hub moving forward at ``mu Omega R`` (and climbing at ``climb_ratio Omega R``) with
        gravity ``gravity`` (m/s^2) down the shaft; the 15-vector of :data:`HUB_MOTION`."""
        v_tip = self.data.rotation_speed * self.data.radius
        hub = np.zeros(len(HUB_MOTION))
        hub[0], hub[2], hub[14] = mu * v_tip, -climb_ratio * v_tip, gravity
        return hub

    # -- trim ----------------------------------------------------------------------------------

    def trim(self, collective: float | None = None, thrust_coefficient: float | None = None,
             cyclic: Sequence[float] = (0.0, 0.0), hub=None, inflow=None,
             n_harmonics: int = 2, n_azimuth: int | None = None, tolerance: float = 1e-11,
             max_iterations: int = 50, initial: TrimResult | None = None) -> TrimResult:
        """Harmonic-balance trim of blade motion and inflow (Sec. 3.4.2-3.4.3).

        Parameters
        ----------
        collective : float, optional
            ``theta_0``, rad (give this or ``thrust_coefficient``).
        thrust_coefficient : float, optional
            Target aerodynamic ``C_T``; ``theta_0`` becomes an unknown.
        cyclic : (float, float)
            ``theta_1c, theta_1s``, rad.
        hub : array_like, optional
            15-vector :data:`HUB_MOTION` (default hover, no gravity); see :meth:`hub_motion`.
        inflow : array_like, optional
            Prescribed ``(lambda_0, lambda_s, lambda_c)`` (``inflow: prescribed`` only).
        n_harmonics : int
            Harmonics per blade mode, N_h.
        n_azimuth : int, optional
            Azimuth samples of the residual integrals (default ``max(24, 4 N_h + 4)``).
        tolerance : float
            Max-norm of the (scaled) trim equations.
        max_iterations : int
        initial : TrimResult, optional
            Start from a previous solution of this rotor.

        Returns
        -------
        TrimResult
            Unknowns ``<coordinate>_1`` (blade 1's harmonics, :class:`RotorTrimProblem`),
            the inflow states, ``theta_0`` for a thrust target; ``inputs`` (controls, hub
            motion, prescribed inflow), ``outputs`` (mean :data:`OUTPUTS`), every blade's
            harmonics and the orbit at the trim's azimuths.

        Raises
        ------
        TrimError
            Newton's method did not converge (the message gives the residual reached).
        """
        if (collective is None) == (thrust_coefficient is None):
            raise TrimError("give exactly one of collective or thrust_coefficient",
                            f"{self.data.name}: trim")
        key = (n_harmonics, n_azimuth or max(24, 4 * n_harmonics + 4),
               thrust_coefficient is not None)
        if key not in self._trim_problems:
            self._trim_problems[key] = RotorTrimProblem(self, *key)
        return self._trim_problems[key].solve(collective, thrust_coefficient, cyclic, hub,
                                              inflow, tolerance, max_iterations, initial)

    # -- linearization -------------------------------------------------------------------------

    def orbit(self, coefficients: dict, u, azimuths, condition: dict | None = None
              ) -> OperatingPoint:
        """States and rates on a periodic orbit at the given blade-1 azimuths.

        Parameters
        ----------
        coefficients : dict
            Every displacement state (``<coordinate>_<b>``, every blade) -> its Fourier
            coefficients ``[y_0, y_1c, y_1s, ...]``; every inflow state -> ``[value]``.
        u : array_like
            Inputs (:attr:`inputs`).
        azimuths : array_like
            rad.
        condition : dict, optional
            Kept in the operating point.
        """
        nb, omega = self.data.n_blades, self.data.rotation_speed
        displacements = self.states[:nb * self.n_modes]
        pos, vel, acc = [], [], []
        for s in displacements:
            y = np.asarray(coefficients[s], float)
            c0, c1, c2 = fourier_basis_at((y.size - 1) // 2, azimuths)
            pos.append(y @ c0)
            vel.append(omega * (y @ c1))
            acc.append(omega**2 * (y @ c2))
        n_psi = len(azimuths)
        inflow = [np.full(n_psi, float(coefficients[s][0]))
                  for s in pitt_peters.INFLOW_STATES[:self.n_inflow]]
        rest = [np.zeros(n_psi)] * self.n_inflow
        x = np.array(pos + vel + inflow).T
        xd = np.array(vel + acc + rest).T
        return OperatingPoint(np.array(azimuths, float), x, xd, np.asarray(u, float),
                              dict(condition or {}))

    def operating_point(self, trim: TrimResult, azimuths) -> OperatingPoint:
        """The trimmed orbit of ``trim`` (a trim of this rotor) at blade-1 azimuths (rad)."""
        nb = self.data.n_blades
        coefficients = {s: trim.harmonics(s) for s in self.states[:nb * self.n_modes]}
        coefficients.update({s: [trim.unknowns[s]]
                             for s in pitt_peters.INFLOW_STATES[:self.n_inflow]})
        return self.orbit(coefficients, trim.point.u, azimuths, trim.point.condition)

    def linearize(self, trim: TrimResult, n_azimuth: int | None = None) -> RotorLinearization:
        """Exact linearization over azimuth, MBC transform and azimuth average (Sec. 3.5-3.6).

        Parameters
        ----------
        trim : TrimResult
            Operating point (a trim of this rotor).
        n_azimuth : int, optional
            Azimuths per revolution (default ``max(4 N_b, 4 N_h + 4)``).

        Returns
        -------
        RotorLinearization
            With ``model`` in multi-blade coordinates (states ``<coord>_0``, ``_1c``, ``_1s``,
            ..., ``_d``, their ``_dot`` rates, then inflow); inputs as :attr:`inputs`,
            outputs :data:`OUTPUTS`.
        """
        started = time.perf_counter()
        nb = self.data.n_blades
        n_harmonics = (trim.harmonics(self.states[0]).size - 1) // 2
        n_azimuth = n_azimuth or max(4 * nb, 4 * n_harmonics + 4)
        azimuths = 2.0 * math.pi * np.arange(n_azimuth) / n_azimuth
        point = self.operating_point(trim, azimuths)
        models = azimuth_models(self.jacobians.linearization, point, self.mbc_transform,
                                f"{self.data.name}: linearize", rotating=True)
        mean = models.A.mean(axis=0)
        content = float(np.max(np.abs(models.A - mean)) / max(np.max(np.abs(mean)), 1e-300))
        coords = mbc_coordinate_names(self.blade.coordinates, nb)
        states = tuple(coords + [f"{c}_dot" for c in coords]
                       + list(pitt_peters.INFLOW_STATES[:self.n_inflow]))
        _, b, c, d = models.mean()
        model = LinearModel(mean, b, c, d, states=states, inputs=self.inputs,
                            outputs=OUTPUTS, name=f"{self.data.name}_mbc",
                            metadata={"source": "workbench.aircraft.rotor.linearize",
                                      "n_blades": nb, "n_azimuth": int(n_azimuth),
                                      "rotation_speed": self.data.rotation_speed,
                                      "periodic_content": content})
        return RotorLinearization(model, content, models.A, models.A_rotating, azimuths,
                                  time.perf_counter() - started)

    def mbc_transform(self, psi: float) -> tuple[np.ndarray, np.ndarray]:
        """Full-state MBC matrices ``T`` and its time derivative ``T_dot`` (1/s) at blade-1
        azimuth ``psi`` (Eqns. 3.76-3.77): ``x_rotating = T x_fixed``."""
        size = self.data.n_blades * self.n_modes
        t, t_dot = np.eye(len(self.states)), np.zeros((len(self.states),) * 2)
        place_blade_transform(t, t_dot, range(size), range(size, 2 * size), psi,
                              self.data.n_blades, self.data.rotation_speed)
        return t, t_dot


def load_rotor(path: str | Path) -> tuple[Rotor, dict]:
    """Read a rotor YAML file (root key ``rotor:``, see ``models/rotors/*.yaml``).

    Returns
    -------
    Rotor
    dict
        Analysis options (``n_harmonics``, ``n_azimuth``, ``gravity``).

    Raises
    ------
    ConfigError
        ``file:line: field ...: what is wrong`` for any bad entry.
    """
    path = Path(path)
    document = load_yaml(path)
    mapping = document.get("rotor", document) if isinstance(document, dict) else document
    data, analysis = rotor_from_mapping(mapping, base=path.parent)
    try:
        return Rotor(data), analysis
    except ModelError as exc:
        raise ConfigError(exc.message, str(path)) from None
