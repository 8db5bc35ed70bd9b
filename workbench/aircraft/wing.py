"""Flexible wings: the beam FE (issue 5) in modal form, quasi-steady section aerodynamics with
flaperons, artificial modal damping, root strains, and force summation to the root.

Reading of the reference equations
----------------------------------
* Sec. 2.5.11.1: a wing is a beam with zero rotation speed and precone; its modal equations
  (Eqns. 3.5-3.6) are :class:`workbench.aircraft.modal_beam.ModalBeam`'s residual with the wing root
  motion (App. A) as ``root_motion``, the aerodynamic line loads and the loads of the bodies
  it carries (nacelles) as point loads at their stations; Sec. 3.2.2 adds artificial modal
  damping (about 6 %).
* Sec. 2.1.3.1 (frames): a right wing uses the standard beam frame (axis 3 up); a left wing
  the nonstandard one with axis 3 down, so a left wing is the mirror image of the right one.
  ``mirror: true`` builds it from the same data with the twist and the normal offsets
  negated (the mirror map ``(v, v_x, w, w_x, phi) -> (v, v_x, -w, -w_x, -phi)`` is then a
  symmetry of the beam equations), and its modes are taken as the mirrored right-wing modes,
  so that Eqn. 3.70 pairs them exactly.
* Quasi-steady section aerodynamics (Sec. 2.5.8.1) at the aerodynamic centre: with the
  section velocity ``v`` (absolute, beam frame), chord direction ``c`` (forward, pitched by
  twist and elastic twist) and upward normal ``n``, ``U_T = v . c``, ``U_P = -v . n``,
  ``alpha = atan2(U_P, U_T)``; lift per length ``1/2 rho c U^2 C_L`` normal to the relative
  air in the (c, n) plane, drag ``1/2 rho c U^2 C_D`` along it, moment
  ``1/2 rho c^2 U^2 C_M`` nose up; ``C_L = a (alpha + alpha_0) + dC_L``.
* Eqns. 2.119-2.125 (flaperons over a span range): ``dC_L = a tau eta delta`` with
  ``theta_f = acos(2 c_f/c - 1)``, ``tau = 1 - (theta_f - sin theta_f)/pi`` (the OCR drops
  the pi), ``eta = 0.85 - 0.15 |delta| / 20 deg`` (the slotted-flap effectiveness, linear from
  0 to 20 deg), ``dC_M = -dC_L (2 sin theta_f - sin 2 theta_f) / (8 (pi - theta_f +
  sin theta_f))``. ``|delta|`` is smoothed as ``sqrt(delta^2 + 1e-12)``.
* Sec. 4.1.1 (rigid wings of the XV-15 validation): ``n_modes: 0`` keeps the beam undeformed
  (``q = 0``): no states or trim unknowns, while the force summation below still carries the
  beam's distributed mass, the section aerodynamics (including the rotor-wake download) and
  the carried bodies' loads to the root. It is the flexible wing's limit of infinite
  stiffness, so a model can switch between rigid and flexible wings without other changes.
* Sec. 4.2.1 ("the same wing airfoil data ... for very large angles of attack as are needed
  by a wing experiencing downwash in hover"): ``aero.airfoil`` takes the section coefficients
  from a :mod:`workbench.aircraft.airfoil` description (e.g. ``models/airfoils/``, shared by
  aircraft) at the section angle ``alpha`` (the wing's twist is its incidence); the
  flaperon increments use that airfoil's lift slope.
* Eqns. 2.134-2.135 (root loads by force summation): ``F = sum (f_A + f_I)``,
  ``M = sum R x (f_A + f_I) + m_A`` over the section and lumped mass sample points, the
  aerodynamic line loads (moved to the elastic axis) and the carried bodies, by
  :meth:`workbench.aircraft.beam.Beam.root_load_function` (at the modal state through
  :meth:`workbench.aircraft.modal_beam.ModalBeam.root_loads`; at zero deformation for a rigid wing).
"""
from __future__ import annotations

from pathlib import Path

import casadi as ca
import numpy as np

from workbench.aircraft.airfoil import Airfoil, airfoil_from_mapping, load_airfoil_file
from workbench.aircraft.beam import Beam
from workbench.aircraft.beam_element import GAUSS_POINTS, GAUSS_WEIGHTS, local_matrices
from workbench.aircraft.modal_beam import ModalBeam
from workbench.aircraft.beam_data import BEAM_LENGTH_RANGE, BeamData, LumpedMass, beam_data_from_mapping
from workbench.aircraft.hub import RotorBody
from workbench.aircraft.rotor_data import MAX_HARMONICS
from workbench.aircraft.tree import Body, BodySpec, cross, rotation_matrix
from workbench.config import as_integer, as_mapping, as_number, as_text, as_vector, check_keys, where
from workbench.errors import ConfigError

_AERO_FIELDS = ("lift_slope", "alpha0_deg", "CD0", "CM0", "CD90", "airfoil", "speed_of_sound",
                "flaperon", "wake")
_LABEL = {"flap": "beam", "lag": "chord", "torsion": "torsion"}
_FIELDS = ("beam", "n_modes", "damping_ratio", "mirror", "mirror_of", "aero", "strain_gauges",
           "trim_harmonics")


def mirror_dofs(n_dof: int) -> np.ndarray:
    """Diagonal of the mirror map on nodal DOFs: +1 for v, v_x; -1 for w, w_x, phi."""
    sign = np.ones(n_dof)
    for i in range(n_dof):
        if i % 6 in (2, 3, 4, 5):
            sign[i] = -1.0
    return sign


def mirrored_data(data: BeamData) -> BeamData:
    """Beam data of the mirror image in the nonstandard (axis 3 down) frame."""
    lumps = tuple(LumpedMass(m.station, m.mass, (m.offset[0], m.offset[1], -m.offset[2]),
                             m.radii_of_gyration) for m in data.lumped_masses)
    return BeamData(x=data.x, mass_per_length=data.mass_per_length, EI_flap=data.EI_flap,
                    EI_lag=data.EI_lag, GJ=data.GJ,
                    polar_inertia_per_length=data.polar_inertia_per_length,
                    flap_inertia_per_length=data.flap_inertia_per_length,
                    cg_offset=data.cg_offset, ac_offset=data.ac_offset, twist=-data.twist,
                    chord=data.chord, lumped_masses=lumps, source=data.source + " (mirrored)")


def _flag(mapping, key: str, location: str) -> bool:
    """An optional true/false field (default false)."""
    value = mapping.get(key, False)
    if not isinstance(value, bool):
        raise ConfigError(f"expected true or false, got {value!r}"[:200], where(mapping, key, location))
    return value


def _flaperon(flap, length: float, location: str) -> tuple[float, float, float, float]:
    """``(start, end, tau, moment factor)`` of a flaperon (Eqns. 2.119-2.125) from its mapping."""
    check_keys(flap, ("start", "end", "chord_ratio"), location)
    # the flap chord is a part of the chord (0 would divide the moment factor by zero)
    ratio = as_number(flap, "chord_ratio", location, default=0.25, low=0.0, high=1.0, open_low=True)
    start = as_number(flap, "start", location, default=0.0, low=0.0, high=length)
    end = as_number(flap, "end", location, default=length, low=start, high=length)
    theta_f = np.arccos(2 * ratio - 1)
    tau = 1 - (theta_f - np.sin(theta_f)) / np.pi
    moment = -(2 * np.sin(theta_f) - np.sin(2 * theta_f)) / (8 * (np.pi - theta_f + np.sin(theta_f)))
    return start, end, tau, moment


class Wing(Body):
    """A flexible wing (kind ``wing``).

    ``data``: ``beam`` (beam-data mapping of :mod:`workbench.aircraft.beam_data`),
    ``n_modes`` (default 3; 0 makes the wing rigid: no states, the undeformed beam's mass,
    section aerodynamics and wake download summed to the root, see :meth:`attach`),
    ``damping_ratio`` (default 0.06, Sec. 3.2.2), ``mirror`` (left
    wing), ``mirror_of`` (on the right wing: the left wing's name, for Eqn. 3.70), ``aero``
    {``lift_slope`` 1/rad, ``alpha0_deg``, ``CD0``, ``CM0``, ``CD90`` (broadside drag: turns
    on the all-angle coefficients ``C_L = a sin(a) cos(a)``, ``C_D = CD0 + (CD90 - CD0)
    sin^2(a)``), or instead ``airfoil`` (a :mod:`workbench.aircraft.airfoil` description, a
    file such as ``../airfoils/naca64a223.yaml`` or inline: ``C_L, C_D, C_M`` of the section
    angle of attack at every angle, the wing's twist being its incidence; ``speed_of_sound``
    for the Mach number of Mach-dependent tables, default incompressible), ``flaperon``: {``start``, ``end`` (m), ``chord_ratio``}, ``wake``:
    {``rotor``, ``velocity_factor``, ``azimuth_deg``} (rotor-wake impingement, download,
    see :meth:`_wake`)}, ``strain_gauges`` {name: [y0, z0] (m)}.

    States: ``<wing>.<label>`` and ``<wing>.<label>_dot`` per mode (labels ``beam1``,
    ``chord1``, ``torsion1`` from the dominant motion). Actuator ``<wing>.flaperon`` (rad).
    """

    def __init__(self, spec: BodySpec):
        super().__init__(spec)
        d, loc = spec.data, spec.location
        for key in d:
            if key not in _FIELDS:
                raise ConfigError(f"unknown field {key!r} for a wing (allowed: "
                                  f"{', '.join(_FIELDS)})", where(d, key, loc))
        if "beam" not in d:
            raise ConfigError("a wing needs its beam data (field beam)", loc)
        self.data, self.options = beam_data_from_mapping(d["beam"])
        self.mirror = _flag(d, "mirror", loc)
        self.sign = -1.0 if self.mirror else 1.0
        self.mirror_of = as_text(d, "mirror_of", loc, default=None)
        # a cantilevered beam of n elements has 6 n free DOFs, so at most that many modes
        self.n_modes = as_integer(d, "n_modes", loc, default=3, low=0, high=6 * self.options["n_elements"])
        self.damping_ratio = as_number(d, "damping_ratio", loc, default=0.06, low=0.0, high=1.0)
        self.trim_harmonics = as_integer(d, "trim_harmonics", loc, default=0, low=0, high=MAX_HARMONICS)
        aero = as_mapping(d, "aero", loc, default={})
        at = where(d, "aero", loc)
        unknown = sorted(set(aero) - set(_AERO_FIELDS), key=str)
        if unknown:
            raise ConfigError(f"unknown field {unknown[0]!r} in a wing's aero (allowed: "
                              f"{', '.join(_AERO_FIELDS)})", where(aero, unknown[0], at))
        self.airfoil = self._airfoil(aero, spec) if "airfoil" in aero else None
        self.lift_slope = (self.airfoil.lift_slope if self.airfoil is not None
                           else as_number(aero, "lift_slope", at, default=0.0, low=0.0))
        self.alpha0 = np.deg2rad(as_number(aero, "alpha0_deg", at, default=0.0, low=-90.0, high=90.0))
        self.CD0 = as_number(aero, "CD0", at, default=0.0, low=0.0)
        self.CM0 = as_number(aero, "CM0", at, default=0.0)
        self.CD90 = as_number(aero, "CD90", at, default=None, low=0.0)
        self.speed_of_sound = as_number(aero, "speed_of_sound", at, default=0.0, low=0.0)
        wake = as_mapping(aero, "wake", at, default=None)
        if wake is not None:
            check_keys(wake, ("rotor", "velocity_factor", "azimuth_deg"), where(aero, "wake", at))
            where_wake = where(aero, "wake", at)
            wake = {"rotor": as_text(wake, "rotor", where_wake),
                    "velocity_factor": as_number(wake, "velocity_factor", where_wake, default=1.0, low=0.0),
                    **({"azimuth_deg": as_number(wake, "azimuth_deg", where_wake)}
                       if wake.get("azimuth_deg") is not None else {})}
        self.wake = wake
        flap = as_mapping(aero, "flaperon", at, default=None)
        self.flaperon = None
        if flap:
            self.flaperon = _flaperon(flap, self.data.length, where(aero, "flaperon", at))
            self.actuators = (f"{self.name}.flaperon",)
        gauges = as_mapping(d, "strain_gauges", loc, default={})
        self.gauges = {name: as_vector(gauges, name, 2, where(d, "strain_gauges", loc)) for name in gauges}
        for name, offset in self.gauges.items():     # on the section, whose sizes are bounded
            if max(map(abs, offset)) > BEAM_LENGTH_RANGE[1]:
                raise ConfigError(f"a strain gauge sits on the section: offsets within "
                                  f"+-{BEAM_LENGTH_RANGE[1]:g}, got {list(offset)}",
                                  where(gauges, name, loc))
        if self.gauges and self.n_modes == 0:
            raise ConfigError("a rigid wing (n_modes: 0) has no root strain; remove "
                              "strain_gauges or keep at least one mode", loc)
        self.children_specs: list[BodySpec] = []
        self._modal = None

    @staticmethod
    def _airfoil(aero, spec: BodySpec) -> Airfoil:
        """The section's :class:`~workbench.aircraft.airfoil.Airfoil`: a file (relative to
        the aircraft file, e.g. ``../airfoils/naca64a223.yaml``) or an inline mapping."""
        clash = sorted(set(aero) & {"lift_slope", "alpha0_deg", "CD0", "CM0", "CD90"})
        if clash:
            raise ConfigError(f"aero.airfoil replaces {', '.join(clash)}: give one or the "
                              f"other", where(aero, clash[0], spec.location))
        entry = aero["airfoil"]
        source = getattr(aero, "source", None)
        base = Path(source).parent if source and not str(source).startswith("<") else Path.cwd()
        if isinstance(entry, str) and entry:
            return load_airfoil_file(base / entry)
        if not isinstance(entry, dict):
            raise ConfigError(f"aero.airfoil is a file name or an airfoil mapping, got {entry!r}"[:200],
                              where(aero, "airfoil", spec.location))
        return airfoil_from_mapping(f"{spec.name}_airfoil", entry, base=base)

    # ----------------------------------------------------------------- set-up
    def attach(self, children: list[BodySpec]) -> None:
        """Create the beam with load stations at the carried bodies (called by the assembly)."""
        self.children_specs = list(children)
        stations = []
        for child in children:
            if child.station is None:
                raise ConfigError(f"body {child.name!r} hangs on wing {self.name!r} and needs "
                                  f"a station (m along the elastic axis)", child.location)
            if not 0.0 <= child.station <= self.data.length:
                raise ConfigError(f"station {child.station:g} of {child.name!r} is off wing "
                                  f"{self.name!r} (0 to {self.data.length:g})", child.location)
            stations.append(child.station)
        n_el = self.options["n_elements"]
        right = Beam(self.data, n_elements=n_el, load_stations=stations, name=self.name)
        self._stations = {c.name: c.station for c in children}
        if self.n_modes == 0:
            # Rigid wing: the same force summation (Eqns. 2.134-2.135) on the undeformed
            # beam, so mass, aerodynamics and download are those of the flexible wing with
            # its modes frozen at zero.
            self.beam = Beam(mirrored_data(self.data), n_elements=n_el, load_stations=stations,
                             name=self.name) if self.mirror else right
            self.modal = self.modes = None
            self.mode_labels = self.state_names = self.second_order = ()
            self._root_load_function = self.beam.root_load_function()
            return
        modes = right.modes(n_modes=self.n_modes)
        if self.mirror:
            beam = Beam(mirrored_data(self.data), n_elements=n_el, load_stations=stations,
                        name=self.name)
            shapes = mirror_dofs(beam.n_dof)[:, None] * modes.shapes
            self.modal = ModalBeam(beam, shapes, self.damping_ratio, modes.frequencies)
        else:
            beam = right
            self.modal = ModalBeam(beam, modes, self.damping_ratio)
        self.beam, self.modes = beam, modes
        counts: dict[str, int] = {}
        labels = []
        for label in modes.labels:
            base = _LABEL.get(label.split()[0], label.split()[0])
            counts[base] = counts.get(base, 0) + 1
            labels.append(f"{base}{counts[base]}")
        self.mode_labels = tuple(labels)
        disp = tuple(f"{self.name}.{m}" for m in labels)
        rate = tuple(f"{self.name}.{m}_dot" for m in labels)
        self.state_names = disp + rate
        self.second_order = tuple(zip(disp, rate))

    # ----------------------------------------------------------------- kinematics
    def _nodal(self, ctx):
        if self.n_modes == 0:
            return ca.DM.zeros(self.beam.n_dof)
        xi = ca.vertcat(*[ctx.state(s) for s, _ in self.second_order])
        return ca.mtimes(ca.DM(self.modal.shapes), xi)

    def _section(self, q, station: float):
        element, eta = self.beam.element_of(station)
        dofs = self.beam.element_dofs(element)
        return ca.mtimes(ca.DM(local_matrices(eta, self.beam.element_length)[0]), q[dofs])

    def _frame_vectors(self, s, station: float):
        theta = float(self.beam.data.at("twist", station)) + s[4]
        c, sn = ca.cos(theta), ca.sin(theta)
        e1 = ca.vertcat(1.0, s[1], s[3])
        e2 = ca.vertcat(-(s[1] * c + s[3] * sn), c, sn)
        e3 = ca.vertcat(s[1] * sn - s[3] * c, -sn, c)
        return e1, e2, e3

    def _position(self, s, station: float, offset):
        e1, e2, e3 = self._frame_vectors(s, station)
        return (ca.vertcat(station, s[0], s[2]) + offset[0] * e1 + offset[1] * e2
                + offset[2] * e3)

    def connection(self, ctx, child: BodySpec):
        s = self._section(self._nodal(ctx), child.station)
        S_f = rotation_matrix([(3, s[1]), (2, -s[3]), (1, s[4])])
        r = ca.vertcat(child.station, s[0], s[2]) + ca.mtimes(S_f.T, ca.DM(child.offset))
        return r, S_f

    def point(self, ctx, sensor):
        station = float(sensor.get("station", 0.0))
        offset = np.asarray(sensor.get("offset", (0.0, 0.0, 0.0)), float) * np.array(
            [1.0, 1.0, self.sign])
        R = self._position(self._section(self._nodal(ctx), station), station, offset)
        R_dot = ctx.derivative(R)
        return R, R_dot, ctx.derivative(R_dot)

    # ----------------------------------------------------------------- loads
    def loads(self, ctx, motion, child_loads):
        q = self._nodal(ctx)
        beam = self.beam
        n_gauss = beam.gauss_stations.size
        line = [[0.0] * n_gauss for _ in range(4)]
        if self.airfoil is not None or self.lift_slope or self.CD0 or self.CM0 or self.CD90:
            wake = self._wake(ctx, motion, q) if self.wake else {}
            for k, x in enumerate(beam.gauss_stations):
                f_a, m_1 = self._section_aero(ctx, motion, self._section(q, float(x)), float(x),
                                              wake.get(k))
                line[0][k], line[1][k], line[2][k], line[3][k] = f_a[0], f_a[1], f_a[2], m_1
        order = {name: k for k, name in enumerate(self._stations)}
        loads = [None] * len(order)
        for spec, r, f, m in child_loads:
            s = self._section(q, spec.station)
            r_ea = ca.vertcat(spec.station, s[0], s[2])
            loads[order[spec.name]] = ca.vertcat(f, m + cross(r - r_ea, f))
        point_loads = ca.horzcat(*loads) if loads else ca.SX(6, 0)
        line_loads = ca.vertcat(*[ca.horzcat(*row) for row in line])
        root = ca.vertcat(motion.acceleration, motion.omega, motion.alpha, motion.gravity)
        if self.n_modes == 0:
            F, M = self._root_load_function(q, q, q, root, point_loads, line_loads, 0.0, 0.0)
            return F, M, []
        xi = ca.vertcat(*[ctx.state(a) for a, _ in self.second_order])
        xi_d = ca.vertcat(*[ctx.state(b) for _, b in self.second_order])
        xi_dd = ca.vertcat(*[ctx.rate(b) for _, b in self.second_order])
        modal = self.modal.residual(xi, xi_d, xi_dd, root, point_loads, line_loads, 0.0, 0.0)
        F, M = self.modal.root_loads(xi, xi_d, xi_dd, root, point_loads, line_loads, 0.0, 0.0)
        eqs = [(b, modal[k]) for k, (_, b) in enumerate(self.second_order)]
        return F, M, eqs

    def aero_resultant(self, ctx, motion):
        """Resultant of the section aerodynamic loads (rotor-wake download included) over the
        span, by the Gauss quadrature the force summation uses.

        Parameters
        ----------
        ctx : Context
            The aircraft's build context (``aircraft.context``).
        motion : FrameMotion
            This wing's frame motion (``aircraft.motions[wing.name]``).

        Returns
        -------
        F, M : casadi SX 3-vectors
            Force (N, or lbf in US units) in wing components and its moment (N m) about the
            wing-frame origin, in wing components, as expressions of ``aircraft.x``,
            ``aircraft.u``.
        """
        q = self._nodal(ctx)
        wake = self._wake(ctx, motion, q) if self.wake else {}
        F, M = ca.SX.zeros(3), ca.SX.zeros(3)
        for k, x in enumerate(self.beam.gauss_stations):
            s = self._section(q, float(x))
            f, m_1 = self._section_aero(ctx, motion, s, float(x), wake.get(k))
            weight = self.beam.element_length * GAUSS_WEIGHTS[k % GAUSS_POINTS.size]
            r_ea = ca.vertcat(float(x), s[0], s[2])
            F += weight * f
            M += weight * (cross(r_ea, f) + m_1 * ca.vertcat(1.0, s[1], s[3]))
        return F, M

    def _wake(self, ctx, motion, q) -> dict:
        """Air velocity of the rotor wake at the immersed aerodynamic stations (Sec. 4.2.1).

        The section's position relative to the hub in hub components ``d`` gives its radius
        ratio ``r = |d_12| / R`` and the azimuth of the blade passing over it
        (``cos psi = -d_1/|d_12|``, ``sin psi = s d_2/|d_12|`` for rotation direction ``s``,
        Eqn. 2.9), or ``azimuth_deg`` when given (270 deg in the dissertation); the air moves
        down the shaft (hub axis 3, turned with the nacelle) at ``k lambda(r, psi) Omega R``
        with the rotor's inflow states and ``k = velocity_factor`` (1: the inflow at the disk,
        2: the fully developed far wake). A station is immersed when it lies downstream of
        the disk within its radius in the undeformed aircraft.

        Returns
        -------
        dict
            Gauss-point index -> air velocity (wing frame, m/s).
        """
        ac = ctx.aircraft
        name = self.wake["rotor"]
        rotor = ac.bodies.get(name)
        if not isinstance(rotor, RotorBody) or not rotor.model.inflow_states:
            raise ConfigError(f"aero.wake.rotor {name!r} of wing {self.name!r} is not a "
                              f"blade-element rotor", self.spec.location)
        hub = ac.motions[name]
        model = rotor.model
        factor = float(self.wake.get("velocity_factor", 1.0))
        states = {s: ctx.state(f"{name}.{s}") for s in model.inflow_states}
        down = ca.mtimes(motion.S, hub.S[2, :].T)          # hub axis 3 in wing components
        out = {}
        probe = []
        for k, x in enumerate(self.beam.gauss_stations):
            R = self._position(self._section(q, float(x)), float(x), np.zeros(3))
            d = ca.mtimes(hub.S, motion.position + ca.mtimes(motion.S.T, R) - hub.position)
            probe.append(ca.vertcat(ca.sqrt(d[0] ** 2 + d[1] ** 2), d[2]))
            out[k] = d
        undeformed = np.array(ca.Function("wake_probe", [ac.x], [ca.horzcat(*probe)])(
            np.zeros(ac.x.numel())))
        air = {}
        for k, d in out.items():
            rho, depth = undeformed[:, k]
            if not (rho < model.radius and depth > 0.0):
                continue
            in_plane = ca.sqrt(d[0] ** 2 + d[1] ** 2 + 1e-12)
            if "azimuth_deg" in self.wake:
                psi = np.deg2rad(float(self.wake["azimuth_deg"]))
                cos_psi, sin_psi = np.cos(psi), np.sin(psi)
            else:
                cos_psi, sin_psi = -d[0] / in_plane, model.direction * d[1] / in_plane
            speed = model.inflow_velocity(states, in_plane / model.radius, cos_psi, sin_psi)
            air[k] = factor * speed * down
        return air

    def _section_aero(self, ctx, motion, s, x, air=None):
        """Quasi-steady section loads per unit length at station ``x``: force (beam frame,
        N/m, acting at the ac) and the moment about the elastic axis ``m_1`` (N m/m); moved to
        the elastic axis they are the beam's line loads."""
        data = self.beam.data
        chord = float(data.at("chord", x))
        ac = float(data.at("ac_offset", x))
        _, e2, e3 = self._frame_vectors(s, x)
        n_up = self.sign * e3
        R_ac = self._position(s, x, np.array([0.0, ac, 0.0]))
        v, _ = motion.point(R_ac, ctx.derivative(R_ac))
        if air is not None:
            v = v - air
        U_T = ca.dot(v, e2)
        U_P = -ca.dot(v, n_up)
        U2 = U_T**2 + U_P**2
        U = ca.sqrt(U2 + 1e-12)
        alpha = ca.atan2(U_P, U_T + 1e-6)
        CL = self.lift_slope * (alpha + self.alpha0)
        CD = self.CD0
        if self.CD90 is not None:
            # all angles (a wing in the rotor wake sees about -90 deg in hover): lift
            # a sin cos (linear near zero, none broadside), drag rising to CD90 broadside
            incidence = alpha + self.alpha0
            CL = self.lift_slope * ca.sin(incidence) * ca.cos(incidence)
            CD = self.CD0 + (self.CD90 - self.CD0) * ca.sin(incidence) ** 2
        CM = self.CM0
        if self.airfoil is not None:
            mach = U / self.speed_of_sound if self.speed_of_sound else 0.0
            CL, CD, CM = self.airfoil.coefficients(alpha, mach)
        if self.flaperon is not None:
            start, end, tau, moment = self.flaperon
            if start <= x <= end:
                delta = ctx.actuator(self.actuators[0])
                eta = 0.85 - 0.15 * ca.sqrt(delta**2 + 1e-12) / np.deg2rad(20.0)
                dCL = self.lift_slope * tau * eta * delta
                CL += dCL
                CM += moment * dCL
        q = 0.5 * ctx.density * chord * U
        f = q * (CL * (U_T * n_up + U_P * e2) + CD * (-U_T * e2 + U_P * n_up))
        # nose-up moment about the ac is about +e1 for the standard frame, -e1 when mirrored
        m_ac = self.sign * 0.5 * ctx.density * chord**2 * U2 * CM
        m_1 = m_ac + ca.dot(cross(ac * e2, f), ca.vertcat(1.0, s[1], s[3]))
        return f, m_1

    def outputs(self, ctx, motion):
        out = []
        xi = ca.vertcat(*[ctx.state(a) for a, _ in self.second_order])
        for gauge, (y0, z0) in self.gauges.items():
            fn = self.modal.root_strain((float(y0), float(z0) * self.sign))
            out.append((f"strain_root_{gauge}_{self.name}", fn(xi, 0.0)))
        return out
