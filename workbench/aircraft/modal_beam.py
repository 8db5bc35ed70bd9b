"""A beam reduced to a few modes (dissertation Sec. 3.2, Eqn. 3.3): ``q = V xi``.

:class:`ModalBeam` is the flexible body the aircraft uses for a wing or a hingeless blade: the
nodal :class:`~workbench.aircraft.beam.Beam`'s residual projected on a few mode shapes (in-vacuo
modes of :mod:`workbench.aircraft.beam_modes`, or shapes read from a file, Sec. 3.2.1) plus
artificial modal damping (Sec. 3.2.2), and the beam's outputs (point accelerations, strains,
root loads; Sec. 3.3) as CasADi functions of the modal state.
"""
from __future__ import annotations

from pathlib import Path
from typing import Sequence

import casadi as ca
import numpy as np

from workbench.aircraft.beam import Beam
from workbench.aircraft.beam_modes import BeamModes
from workbench.config import note_input
from workbench.errors import ConfigError, ModelError


class ModalBeam:
    """A beam reduced to a few modes (Sec. 3.2): ``q = V xi`` (Eqn. 3.3).

    Parameters
    ----------
    beam : Beam
        The nodal model.
    modes : BeamModes or ndarray
        Modes from :meth:`Beam.modes`, or a mode-shape matrix ``(n_dof, n_modes)`` (e.g. read
        from a file with :meth:`from_file`, Sec. 3.2.1).
    damping_ratio : float or sequence of float
        Artificial modal damping ratio per mode (Sec. 3.2.2 uses about 0.06 on the wings).
    frequencies : sequence of float, optional
        Modal frequencies (rad/s) for the damping when ``modes`` is a bare matrix; default from
        the modal mass and stiffness at ``rotation_speed``.
    rotation_speed : float
        Rotation speed for those default frequencies, rad/s.

    Attributes
    ----------
    shapes : ndarray, shape (n_dof, n_modes)
    frequencies : ndarray
        rad/s, used for the artificial damping.
    residual : casadi.Function
        ``(xi, xi_dot, xi_ddot, root_motion, point_loads, line_loads, rotation_speed, pitch) ->
        r`` = ``V^T r_nodal(V xi, ...) + 2 zeta omega m xi_dot``: the modal inertial,
        structural and external forcing of Sec. 3.2.2 (Eqns. 3.5-3.6) plus the damping.
    """

    def __init__(self, beam: Beam, modes: BeamModes | np.ndarray, damping_ratio=0.0,
                 frequencies: Sequence[float] | None = None, rotation_speed: float = 0.0):
        self.beam = beam
        if isinstance(modes, BeamModes):
            shapes = modes.shapes
            frequencies = modes.frequencies if frequencies is None else frequencies
            rotation_speed = modes.rotation_speed
        else:
            shapes = np.asarray(modes, dtype=float)
        if shapes.ndim != 2 or shapes.shape[0] != beam.n_dof or shapes.shape[1] < 1:
            raise ModelError(f"mode shapes must be a ({beam.n_dof}, n_modes) matrix for "
                             f"{beam.n_elements} elements, got shape {shapes.shape}",
                             f"{beam.name}: mode shapes")
        self.shapes = shapes
        self.n_modes = shapes.shape[1]
        mass, _, stiffness = beam.linear_matrices(rotation_speed=rotation_speed)
        modal_mass = np.einsum("ij,ik,kj->j", shapes, mass, shapes)
        if frequencies is None:
            modal_stiffness = np.einsum("ij,ik,kj->j", shapes, stiffness, shapes)
            frequencies = np.sqrt(np.maximum(modal_stiffness, 0.0) / modal_mass)
        self.frequencies = np.asarray(frequencies, dtype=float)
        self.damping_ratio = np.broadcast_to(np.asarray(damping_ratio, float), (self.n_modes,))
        if self.frequencies.shape != (self.n_modes,):
            raise ModelError(f"need {self.n_modes} frequencies, got {self.frequencies.size}",
                             f"{beam.name}: frequencies")
        self._build(modal_mass)

    @classmethod
    def from_file(cls, beam: Beam, path: str | Path, damping_ratio=0.0,
                  rotation_speed: float = 0.0) -> "ModalBeam":
        """Mode shapes read from a file (Sec. 3.2.1): ``.npz`` with ``shapes`` (and optionally
        ``frequencies``, rad/s) or a text/CSV matrix of shape ``(n_dof, n_modes)``."""
        path = Path(path)
        try:
            if path.suffix == ".npz":
                with np.load(path) as archive:
                    if "shapes" not in archive:
                        raise ConfigError("missing array 'shapes'", str(path))
                    shapes = archive["shapes"]
                    freqs = archive["frequencies"] if "frequencies" in archive else None
            else:
                shapes, freqs = np.loadtxt(path, delimiter="," if path.suffix == ".csv"
                                           else None, ndmin=2), None
        except (OSError, ValueError) as exc:
            raise ConfigError(f"cannot read mode shapes ({exc})", str(path)) from None
        note_input(path)
        try:
            return cls(beam, shapes, damping_ratio, freqs, rotation_speed)
        except ModelError as exc:
            raise ConfigError(exc.message, str(path)) from None

    def _build(self, modal_mass: np.ndarray) -> None:
        beam, k = self.beam, self.n_modes
        xi, xi_d, xi_dd = ca.SX.sym("xi", k), ca.SX.sym("xi_dot", k), ca.SX.sym("xi_ddot", k)
        sym = beam.symbols
        others = [sym[name] for name in ("root_motion", "point_loads", "line_loads",
                                         "rotation_speed", "pitch")]
        shapes = ca.DM(self.shapes)
        self._q = (ca.mtimes(shapes, xi), ca.mtimes(shapes, xi_d), ca.mtimes(shapes, xi_dd))
        nodal = beam.residual(*self._q, *others)
        damping = 2.0 * self.damping_ratio * np.abs(self.frequencies) * modal_mass
        modal = ca.mtimes(shapes.T, nodal) + ca.DM(damping) * xi_d
        self._xi = (xi, xi_d, xi_dd)
        self._others = dict(zip(("root_motion", "point_loads", "line_loads", "rotation_speed",
                                 "pitch"), others))
        self.residual = ca.Function(
            f"{beam.name}_modal_residual", [xi, xi_d, xi_dd, *others], [modal],
            ["xi", "xi_dot", "xi_ddot", "root_motion", "point_loads", "line_loads",
             "rotation_speed", "pitch"], ["residual"])

    def root_loads(self, xi, xi_dot, xi_ddot, root_motion, point_loads, line_loads,
                   rotation_speed=0.0, pitch=0.0):
        """Force and moment the beam puts on its root by force summation (Eqns. 2.134-2.135).

        :meth:`Beam.root_load_function` (which states the summation) evaluated at the nodal
        state ``q = V xi`` and its rates.

        Parameters
        ----------
        xi, xi_dot, xi_ddot : array_like or casadi.SX, shape (n_modes,)
            Modal displacements and their first and second time derivatives.
        root_motion : shape (12,)
            :data:`ROOT_MOTION` (m/s^2, rad/s, rad/s^2, m/s^2; beam undeformed frame).
        point_loads : shape (6, n_load_stations)
            N and N m, beam undeformed frame.
        line_loads : shape (4, n_gauss)
            N/m and N m/m at :attr:`Beam.gauss_stations`.
        rotation_speed : float
            rad/s about the shaft.
        pitch : float or casadi.SX
            rad.

        Returns
        -------
        force, moment : casadi.DM or casadi.SX, shape (3,)
            On the root, beam undeformed frame, N and N m about the beam-frame origin.
        """
        function = self.beam.root_load_function()
        shapes = ca.DM(self.shapes)
        return function(ca.mtimes(shapes, xi), ca.mtimes(shapes, xi_dot),
                        ca.mtimes(shapes, xi_ddot), root_motion, point_loads, line_loads,
                        rotation_speed, pitch)

    def linear_matrices(self, rotation_speed: float = 0.0
                        ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Modal mass, damping and stiffness ``(V^T M V, V^T C V + D, V^T K V)`` by AD."""
        xi, xi_d, xi_dd = self._xi
        r = self.residual(xi, xi_d, xi_dd, *self._others.values())
        function = ca.Function("modal_matrices", [xi, xi_d, xi_dd, *self._others.values()],
                               [ca.jacobian(r, xi_dd), ca.jacobian(r, xi_d), ca.jacobian(r, xi)])
        k, beam = self.n_modes, self.beam
        out = function(np.zeros(k), np.zeros(k), np.zeros(k), np.zeros(12),
                       np.zeros((6, beam.load_stations.size)),
                       np.zeros((4, beam.gauss_stations.size)), rotation_speed, 0.0)
        return tuple(np.array(m) for m in out)

    def nodal(self, xi: np.ndarray) -> np.ndarray:
        """Nodal displacements ``V xi`` (Eqn. 3.3)."""
        return self.shapes @ np.asarray(xi, dtype=float)

    def point_acceleration(self, station: float, offset: Sequence[float] = (0.0, 0.0, 0.0)
                           ) -> ca.Function:
        """Absolute acceleration of a point (Sec. 3.3) as a function of the modal state.

        Returns
        -------
        casadi.Function
            ``(xi, xi_dot, xi_ddot, root_motion, rotation_speed, pitch) -> a`` in m/s^2
            (beam undeformed frame); see :meth:`Beam.point_acceleration`.
        """
        nodal = self.beam.point_acceleration(station, offset)
        xi, xi_d, xi_dd = self._xi
        o = self._others
        a = nodal(*self._q, o["root_motion"], o["rotation_speed"], o["pitch"])
        return ca.Function(f"{self.beam.name}_modal_acceleration",
                           [xi, xi_d, xi_dd, o["root_motion"], o["rotation_speed"], o["pitch"]],
                           [a], ["xi", "xi_dot", "xi_ddot", "root_motion", "rotation_speed",
                                 "pitch"], ["acceleration"])

    def root_strain(self, gauge_offset: Sequence[float] = (0.0, 0.0), station: float = 0.0
                    ) -> ca.Function:
        """Strain at a gauge (Eqns. 3.9-3.14) as a function of the modal state.

        Returns
        -------
        casadi.Function
            ``(xi, pitch) -> strain``; see :meth:`Beam.strain`.
        """
        nodal = self.beam.strain(station, gauge_offset)
        xi = self._xi[0]
        pitch = self._others["pitch"]
        return ca.Function(f"{self.beam.name}_modal_strain", [xi, pitch],
                           [nodal(self._q[0], pitch)], ["xi", "pitch"], ["strain"])
