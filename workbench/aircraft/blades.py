"""The blades of a rotor: their integration points and structural models (Sec. 2.5, 3.2.2).

A blade is either

* **articulated** (:class:`RigidFlapBlade`): a rigid blade flapping about a hinge at offset
  ``e`` with a hinge spring ``K_beta`` (neutral at the precone angle) and optional pitch-flap
  coupling ``theta -= K_P beta``; one coordinate ``beta`` (rad); or
* **hingeless** (:class:`ElasticBlade`): a :class:`workbench.aircraft.beam.Beam` cantilevered
  at the elastic offset, reduced to its lowest rotating modes
  (:class:`~workbench.aircraft.modal_beam.ModalBeam`); the rotor passes the beam its root motion and
  the aerodynamic line loads at the beam's Gauss points, the beam returns the modal inertial +
  structural residual.

Each blade lists its :class:`BladePoint` s: the Gauss points where the rotor evaluates the
kinematics, the section airloads (:mod:`workbench.aircraft.blade_aerodynamics`) and the
force summation of the hub loads.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import casadi as ca
import numpy as np

from workbench.aircraft.beam_element import GAUSS_WEIGHTS, local_matrices
from workbench.aircraft.beam_modes import BeamModes
from workbench.aircraft.modal_beam import ModalBeam
from workbench.aircraft.blade_kinematics import precone_matrix
from workbench.aircraft.rotor_data import RotorData
from workbench.errors import ModelError


@dataclass
class BladePoint:
    """One integration point of a blade, its kinematics symbolic in the blade coordinates.

    Attributes
    ----------
    radius : float
        Nominal radius from the hub centre, m.
    weight : float
        Quadrature weight, m.
    mass : float
        Mass per length at the elastic axis, kg/m.
    aero : bool
        Whether the point carries airloads (outboard of the root cut-out).
    position : casadi.SX, shape (3,)
        ``R_B(q)`` in the rotating frame, m.
    frame : casadi.SX, shape (3, 3)
        Rows ``f1, f2, f3`` of the deformed section axes in the rotating frame.
    twist_elastic : casadi.SX
        Elastic twist ``phi(q)`` (frame sign), rad.
    chord, twist, ac_offset : float
        Chord (m), built-in twist (rad) and aerodynamic centre ahead of the elastic axis (m).
    airfoil : str
        Name of the section's airfoil.
    """

    radius: float
    weight: float
    mass: float
    aero: bool
    position: Any
    frame: Any
    twist_elastic: Any
    chord: float = 0.0
    twist: float = 0.0
    ac_offset: float = 0.0
    airfoil: str = ""


class RigidFlapBlade:
    """Articulated rigid blade flapping about an offset hinge (one coordinate ``beta``).

    Position of a point at ``rho`` outboard of the hinge (rotating frame):
    ``R = (e + rho cos beta) n1 + rho sin beta n3``; the section frame is the blade frame
    rotated by ``beta`` (exact). In vacuum with a uniform blade this gives the flap frequency
    ``nu^2 = 1 + e S_beta / I_beta = 1 + 3 e / (2 (R - e))`` per rev.
    """

    coordinates = ("beta",)

    def __init__(self, data: RotorData):
        self.data = data
        self.q = ca.SX.sym("beta", 1)
        beta = self.q[0]
        e, big_r = data.hinge_offset, data.radius
        if not 0.0 <= e < big_r:
            raise ModelError(f"hinge offset {e:g} must lie in [0, R = {big_r:g})",
                             f"{data.name}: field hinge_offset")
        cutout = max(data.stations.r[0], e)
        points = []
        gx, gw = np.polynomial.legendre.leggauss(data.n_gauss)
        spans = [(cutout, big_r, True)] + ([(e, cutout, False)] if cutout > e + 1e-12 else [])
        for lo, hi, aero in spans:
            for x, w in zip(gx, gw):
                radius = lo + (hi - lo) * (x + 1.0) / 2.0
                weight = (hi - lo) * w / 2.0
                rho = radius - e
                position = ca.vertcat(e + rho * ca.cos(beta), 0.0, rho * ca.sin(beta))
                frame = ca.vertcat(ca.horzcat(ca.cos(beta), 0.0, ca.sin(beta)),
                                   ca.horzcat(0.0, 1.0, 0.0),
                                   ca.horzcat(-ca.sin(beta), 0.0, ca.cos(beta)))
                st = data.stations
                points.append(BladePoint(radius, weight, st.at("mass_per_length", radius), aero,
                                       position, frame, ca.SX(0.0),
                                       st.at("chord", radius), st.at("twist", radius),
                                       st.at("ac_offset", radius), st.airfoil_at(radius)))
        self.stations = points

    def pitch_coupling(self, q):
        """Pitch change from pitch-flap coupling, rad (``-K_P beta``)."""
        return -self.data.pitch_flap_coupling * q[0]

    def structural_residual(self, q, qd, qdd, hub, loads, accelerations, pitch):
        """Inertial + spring - aerodynamic generalised force (N m)."""
        data = self.data
        total = data.hinge_spring * (q[0] - data.precone)
        for st, (f, _), a in zip(self.stations, loads, accelerations):
            jac = ca.jacobian(st.position, q)
            total += st.weight * ca.mtimes(jac.T, st.mass * (a - hub.gravity) - f)
        return total

    def root_loads(self, q, qd, qdd, hub, loads, pitch, summation):
        """Force and moment of the blade on the hub centre, rotating frame (N, N m): the
        rotor's force summation over the blade points, exact for a blade whose mass lies on
        its axis."""
        return summation

    @property
    def flap_inertia(self) -> float:
        """``I_beta = int m (r - e)^2 dr`` about the hinge, kg m^2."""
        e = self.data.hinge_offset
        return float(sum(st.weight * st.mass * (st.radius - e) ** 2 for st in self.stations))

    def modal_scale(self) -> float:
        """Size of the flap equation per radian of flap, ``I_beta Omega^2`` (N m), that makes
        the trim's blade equations O(1)."""
        return max(self.flap_inertia * self.data.rotation_speed**2, 1e-12)


class ElasticBlade:
    """Hingeless blade: a rotating beam reduced to its lowest modes (modal interface).

    Parameters
    ----------
    data : RotorData
        With ``beam`` (a :class:`~workbench.aircraft.beam.Beam` whose ``elastic_offset`` and
        ``precone`` place it on the hub) and optionally ``modes``.

    Notes
    -----
    The modal interface is the mode-shape matrix over the beam's nodal DOFs plus one frequency
    per mode (for the artificial damping); the shapes are interpolated to the Gauss points
    with the beam's own Hermite / quadratic shape functions. The beam's residual carries the
    blade inertia (with section offsets), structure and the aerodynamic line loads; the
    rotor adds kinematics, aerodynamics and hub loads. For a clockwise rotor the structural
    pitch is negated (non-standard frame, Sec. 2.1.6); the beam data's own pretwist keeps its
    sign (the beam has no mirror option yet).
    """

    def __init__(self, data: RotorData):
        beam = data.beam
        self.data = data
        if data.modes is None:
            modes = beam.modes(rotation_speed=data.rotation_speed, n_modes=data.n_modes)
        else:
            modes = data.modes
        if isinstance(modes, BeamModes):
            self.labels = modes.labels
            frequencies = modes.frequencies
        else:
            self.labels = tuple(f"mode{k + 1}" for k in range(np.shape(modes)[1]))
            frequencies = None
        self.modal = ModalBeam(beam, modes, damping_ratio=data.modal_damping,
                               frequencies=frequencies, rotation_speed=data.rotation_speed)
        self.frequencies = self.modal.frequencies
        n = self.modal.n_modes
        self.coordinates = tuple(f"xi{k + 1}" for k in range(n))
        self.q = ca.SX.sym("xi", n)
        shapes = self.modal.shapes
        e, bp = beam.elastic_offset, beam.precone
        p_t = precone_matrix(bp).T          # b -> R
        st = data.stations
        points = []
        l = beam.element_length
        for k, x in enumerate(beam.gauss_stations):
            element, eta = beam.element_of(x)
            rows = np.zeros((5, beam.n_dof))
            rows[:, beam.element_dofs(element)] = local_matrices(eta, l)[0]
            s = ca.mtimes(ca.DM(rows @ shapes), self.q)
            v, v_x, w, w_x, phi = (s[i] for i in range(5))
            pos_b = ca.vertcat(e * np.cos(bp) + x, v, w - e * np.sin(bp))
            frame_b = ca.vertcat(ca.horzcat(1.0, v_x, w_x), ca.horzcat(-v_x, 1.0, 0.0),
                                 ca.horzcat(-w_x, 0.0, 1.0))
            radius = e + x * np.cos(bp)
            points.append(BladePoint(
                radius, l * GAUSS_WEIGHTS[k % GAUSS_WEIGHTS.size], float(beam.data.at("mass_per_length", x)),
                radius >= st.r[0] - 1e-12, ca.mtimes(ca.DM(p_t), pos_b),
                ca.mtimes(frame_b, ca.DM(p_t.T)), phi, st.at("chord", radius),
                st.at("twist", radius), float(beam.data.at("ac_offset", x)),
                st.airfoil_at(radius)))
        self.stations = points
        self._precone = precone_matrix(bp)

    def pitch_coupling(self, q):
        """No pitch-flap coupling (the beam's elastic twist enters the pitch directly)."""
        return 0.0

    def modal_scale(self) -> float:
        """Size of the modal equations per unit modal coordinate, the largest modal mass times
        ``Omega^2`` (N m), that makes the trim's blade equations O(1)."""
        omega = self.data.rotation_speed
        mass, _, _ = self.modal.linear_matrices(rotation_speed=omega)
        return max(float(np.max(np.abs(np.diag(mass)))) * omega**2, 1e-12)

    def _beam_inputs(self, hub, loads):
        """Root motion and line loads in the preconed beam frame."""
        p = ca.DM(self._precone)
        root = ca.vertcat(ca.mtimes(p, hub.acceleration), ca.mtimes(p, hub.omega),
                          ca.mtimes(p, hub.spin_rate), ca.mtimes(p, hub.gravity))
        line = ca.horzcat(*[ca.vertcat(ca.mtimes(p, f), m1) for f, m1 in loads])
        return root, line, ca.DM.zeros(6, self.data.beam.load_stations.size)

    def structural_residual(self, q, qd, qdd, hub, loads, accelerations, pitch):
        """Modal residual of the beam with the rotor's root motion and airloads (N m)."""
        root, line, points = self._beam_inputs(hub, loads)
        return self.modal.residual(q, qd, qdd, root, points, line, self.data.rotation_speed,
                                   self.data.direction * pitch)

    def root_loads(self, q, qd, qdd, hub, loads, pitch, summation):
        """Force and moment of the blade on the hub centre, rotating frame (N, N m), by
        :meth:`~workbench.aircraft.modal_beam.ModalBeam.root_loads` (section CG offsets, radii of
        gyration and lumped masses included), in place of the rotor's ``summation`` over
        the elastic-axis points."""
        root, line, points = self._beam_inputs(hub, loads)
        force, moment = self.modal.root_loads(q, qd, qdd, root, points, line,
                                              self.data.rotation_speed,
                                              self.data.direction * pitch)
        p_t = ca.DM(self._precone.T)
        return ca.mtimes(p_t, force), ca.mtimes(p_t, moment)
