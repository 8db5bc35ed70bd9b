"""Tree of bodies: frames and kinematics outward from the CG, loads inward (Sec. 3.1, App. A).

Each body knows only its connection to its parent: the offset ``q`` of its origin in the
parent's frame and a rotation sequence from the parent's frame to its own (sweep, dihedral,
incidence, ...). A flexible parent adds a displacement and a rotation at the connection
(Eqns. A.10-A.14); a hinged body (a nacelle) adds its own rotation.

Reading of the reference equations
----------------------------------
* Eqn. A.2 (elementary rotations; ``{n^k} = [S^kj] {n^j}``, so components transform as
  ``x_k = S x_j``): ``S_1(phi) = [[1,0,0],[0,c,s],[0,-s,c]]``,
  ``S_2(theta) = [[c,0,-s],[0,1,0],[s,0,c]]``, ``S_3(psi) = [[c,s,0],[-s,c,0],[0,0,1]]``; a
  sequence is applied left to right (first rotation first): ``S = S_n ... S_2 S_1``. The
  aerospace sequence psi, theta, phi of Eqn. A.4 is ``[(3, psi), (2, theta), (1, phi)]``.
* Eqns. A.10-A.13: a flexible parent moves the connection by ``q_f`` (beam displacement at the
  station) and rotates it by ``[S^fj] = [phi_f][theta_f][psi_f]`` with ``psi_f = v_x`` (lag
  slope), ``theta_f = -w_x`` (a positive rotation about axis 2 lowers the outboard axis, so the
  flap slope enters with a minus sign) and ``phi_f`` the elastic twist.
* Eqns. A.15-A.31 (velocities and accelerations) are evaluated here in each body's own frame by
  the equivalent recursive form: with ``r`` the origin of body k in its parent p (parent
  components) and ``S = S^kp``,
  ``v_k = S (v_p + w_p x r + r')``,
  ``a_k = S (a_p + alpha_p x r + w_p x (w_p x r) + 2 w_p x r' + r'')``,
  ``w_k = S w_p + w_rel`` with ``skew(w_rel) = S' ... `` read from Eqn. A.22 as
  ``[S'] = -[Omega][S]``, i.e. ``w_rel = vee(S S'^T)`` (components in k), and
  ``alpha_k = S alpha_p + S' w_p + w_rel'``. The primes (time derivatives of functions of the
  flexible/hinge coordinates) are exact CasADi directional derivatives (``jtimes``) along the
  state rates, which is what Eqns. A.16-A.19 and A.25-A.31 expand by hand.
* Sec. 2.7 (loads inward): a body's loads ``(F_k, M_k)`` at its origin in its frame act on the
  parent as ``F_p = S^T F_k`` and ``M_p = S^T M_k + r x F_p`` about the parent's origin.
"""
from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from typing import Any, Callable, Sequence

import casadi as ca
import numpy as np

from workbench.errors import ConfigError

#: Axis names accepted in rotation sequences.
AXES = {"1": 1, "2": 2, "3": 3, "x": 1, "y": 2, "z": 3, 1: 1, 2: 2, 3: 3}
#: A body, rotor or airfoil name: letters, digits and single underscores, starting with a letter
#: and not ending with an underscore. Names prefix state and actuator names (``<body>.<state>``)
#: and name CasADi functions (``<rotor>_blade``, ``<wing>_strain``), which accept exactly these.
NAME_PATTERN = re.compile(r"[A-Za-z][A-Za-z0-9]*(?:_[A-Za-z0-9]+)*")


def check_name(value: Any, location: str) -> str:
    """``value`` if it is a valid name (:data:`NAME_PATTERN`), else a located ConfigError.

    Parameters
    ----------
    value : any
        The name as read from the input.
    location : str
        Where it was read (``file:line: field ...``).

    Returns
    -------
    str
    """
    if not isinstance(value, str) or not NAME_PATTERN.fullmatch(value):
        raise ConfigError(f"expected a name of letters, digits and single underscores that starts "
                          f"with a letter (it names states and CasADi functions), got {value!r}"[:300],
                          location)
    return value


def axis_of(value: Any, location: str) -> int:
    """Axis number 1, 2 or 3 of an axis entry (``1``, ``"2"``, ``"z"``), else a located ConfigError."""
    axis = AXES.get(value) if isinstance(value, (int, str)) and not isinstance(value, bool) else None
    if axis is None:
        raise ConfigError(f"axis must be 1, 2 or 3 (or x, y, z), got {value!r}"[:200], location)
    return axis


def elementary_rotation(axis: int, angle) -> Any:
    """Elementary transformation of Eqn. A.2 about ``axis`` (1, 2, 3) by ``angle`` (rad).

    Returns a 3x3 matrix (numpy for numbers, CasADi for symbols) with ``x_new = S x_old``.
    """
    symbolic = isinstance(angle, (ca.SX, ca.MX, ca.DM))
    c, s = (ca.cos(angle), ca.sin(angle)) if symbolic else (np.cos(angle), np.sin(angle))
    rows = {1: [[1, 0, 0], [0, c, s], [0, -s, c]],
            2: [[c, 0, -s], [0, 1, 0], [s, 0, c]],
            3: [[c, s, 0], [-s, c, 0], [0, 0, 1]]}[axis]
    if symbolic:
        return ca.vertcat(*[ca.horzcat(*r) for r in rows])
    return np.array(rows, dtype=float)


def rotation_matrix(sequence: Sequence[tuple[int, Any]]) -> Any:
    """Product of elementary rotations, first rotation applied first (Eqn. A.4).

    Parameters
    ----------
    sequence : sequence of (axis, angle)
        Axis 1, 2 or 3 and angle in rad (number or CasADi expression).

    Returns
    -------
    3x3 matrix ``S`` with ``x_child = S x_parent``.
    """
    symbolic = any(isinstance(angle, (ca.SX, ca.MX)) for _, angle in sequence)
    S = ca.SX.eye(3) if symbolic else np.eye(3)
    for axis, angle in sequence:
        E = elementary_rotation(axis, angle)
        S = ca.mtimes(E, S) if symbolic else E @ S
    return S


def cross(a, b):
    """Cross product of two 3-vectors (CasADi or numpy)."""
    return ca.vertcat(a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                      a[0] * b[1] - a[1] * b[0])


def skew(a):
    """Skew matrix ``[a x]`` of a CasADi 3-vector."""
    return ca.vertcat(ca.horzcat(0, -a[2], a[1]), ca.horzcat(a[2], 0, -a[0]),
                      ca.horzcat(-a[1], a[0], 0))


@dataclass(frozen=True)
class BodySpec:
    """One body of the tree as read from the aircraft file.

    Parameters
    ----------
    name : str
        Unique body name.
    kind : str
        ``fuselage`` (the root), ``rigid``, ``nacelle``, ``wing``, ``surface``, ``rotor``.
    parent : str or None
        Name of the parent body (None for the root).
    offset : tuple of 3 floats
        Origin of this body in the parent's frame at the connection, m. For a flexible parent
        it is the offset from the elastic axis at ``station`` in the deformed section frame.
    rotations : tuple of (axis, angle)
        Rotation sequence from the parent's (connection) frame to this body's, rad.
    station : float or None
        Spanwise station of the connection on a flexible parent, m.
    data : dict
        Kind-specific parameters (validated by the body's own module).
    location : str
        Where in the input the body is defined (for messages).
    """

    name: str
    kind: str
    parent: str | None
    offset: tuple[float, float, float] = (0.0, 0.0, 0.0)
    rotations: tuple[tuple[int, float], ...] = ()
    station: float | None = None
    data: dict = field(default_factory=dict, compare=False)
    location: str = "<input>"


class BodyTree:
    """The connection graph of the bodies: validated, ordered outward from the root.

    Parameters
    ----------
    specs : sequence of BodySpec

    Raises
    ------
    ConfigError
        No root or several roots, duplicate names, a parent that does not exist, a cycle;
        each message names the body and where it is defined.
    """

    def __init__(self, specs: Sequence[BodySpec]):
        self.specs = {}
        for spec in specs:
            if spec.name in self.specs:
                raise ConfigError(f"duplicate body name {spec.name!r}", spec.location)
            self.specs[spec.name] = spec
        roots = [s for s in specs if s.parent is None]
        if len(roots) != 1:
            names = ", ".join(s.name for s in roots) or "none"
            raise ConfigError(f"the tree needs exactly one root body (parent: none), found "
                              f"{len(roots)} ({names})",
                              roots[1].location if len(roots) > 1 else
                              (specs[0].location if specs else "<input>"))
        self.root = roots[0].name
        for spec in specs:
            if spec.parent is not None and spec.parent not in self.specs:
                raise ConfigError(f"body {spec.name!r} names parent {spec.parent!r}, which does "
                                  f"not exist (bodies: {', '.join(self.specs)})", spec.location)
        for spec in specs:
            seen = [spec.name]
            node = spec
            while node.parent is not None:
                if node.parent in seen:
                    loop = " -> ".join(seen[seen.index(node.parent):] + [node.parent])
                    raise ConfigError(f"cycle in the body tree: {loop}",
                                      self.specs[node.parent].location)
                seen.append(node.parent)
                node = self.specs[node.parent]
        self.order: tuple[str, ...] = tuple(self._outward())

    def _outward(self) -> list[str]:
        order, frontier = [], [self.root]
        while frontier:
            name = frontier.pop(0)
            order.append(name)
            frontier += [s.name for s in self.specs.values() if s.parent == name]
        return order

    def children(self, name: str) -> list[str]:
        """Names of the bodies attached to ``name``, in tree order."""
        return [n for n in self.order if self.specs[n].parent == name]

    def path(self, name: str) -> list[str]:
        """Bodies from the root to ``name`` (the column of Table 3.1)."""
        out = [name]
        while self.specs[out[-1]].parent is not None:
            out.append(self.specs[out[-1]].parent)
        return out[::-1]


@dataclass
class FrameMotion:
    """Motion of a body frame, all vectors in the body's own components (CasADi expressions).

    Attributes
    ----------
    S : 3x3
        Transformation from the fuselage body axes to this frame (``x_k = S x_body``).
    position : 3-vector
        Origin relative to the CG, fuselage body components, m.
    velocity, acceleration : 3-vectors
        Absolute (inertial) velocity m/s and acceleration m/s^2 of the origin.
    omega, alpha : 3-vectors
        Absolute angular velocity rad/s and angular acceleration rad/s^2.
    gravity : 3-vector
        Gravitational acceleration, m/s^2.
    """

    S: Any
    position: Any
    velocity: Any
    acceleration: Any
    omega: Any
    alpha: Any
    gravity: Any

    def point(self, r, r_dot=None, r_ddot=None):
        """Absolute velocity and acceleration of a point at ``r`` (own frame) moving with
        relative rate ``r_dot`` and acceleration ``r_ddot`` (zero for a fixed point)."""
        r_dot = ca.DM.zeros(3) if r_dot is None else r_dot
        r_ddot = ca.DM.zeros(3) if r_ddot is None else r_ddot
        v = self.velocity + cross(self.omega, r) + r_dot
        a = (self.acceleration + cross(self.alpha, r) + cross(self.omega, cross(self.omega, r))
             + 2 * cross(self.omega, r_dot) + r_ddot)
        return v, a


def propagate(parent: FrameMotion, r, S, derivative: Callable) -> FrameMotion:
    """One outward step of App. A: the frame of a child from its parent's.

    Parameters
    ----------
    parent : FrameMotion
    r : 3-vector
        Origin of the child in the parent frame (may depend on flexible/hinge coordinates), m.
    S : 3x3
        Transformation parent -> child (may depend on those coordinates).
    derivative : callable
        Exact time derivative of an expression of the coordinates (``jtimes`` along the rates).

    Returns
    -------
    FrameMotion of the child.
    """
    r = ca.SX(r) if not isinstance(r, ca.SX) else r
    S = ca.SX(S) if not isinstance(S, ca.SX) else S
    r_dot = derivative(r)
    r_ddot = derivative(r_dot)
    S_dot = derivative(S)
    w_rel = _vee(ca.mtimes(S, S_dot.T))
    v_p, a_p = parent.point(r, r_dot, r_ddot)
    omega = ca.mtimes(S, parent.omega) + w_rel
    alpha = ca.mtimes(S, parent.alpha) + ca.mtimes(S_dot, parent.omega) + derivative(w_rel)
    return FrameMotion(S=ca.mtimes(S, parent.S),
                       position=parent.position + ca.mtimes(parent.S.T, r),
                       velocity=ca.mtimes(S, v_p), acceleration=ca.mtimes(S, a_p),
                       omega=omega, alpha=alpha, gravity=ca.mtimes(S, parent.gravity))


def _vee(W):
    """Axial vector of the skew part of ``W`` (``W = [w x]`` for a skew matrix)."""
    return 0.5 * ca.vertcat(W[2, 1] - W[1, 2], W[0, 2] - W[2, 0], W[1, 0] - W[0, 1])


def transfer_loads(force, moment, r, S):
    """Loads of a child at its origin (child frame) moved to its parent's origin (Sec. 2.7).

    Returns ``(F_p, M_p)`` in parent components: ``F_p = S^T F``, ``M_p = S^T M + r x F_p``.
    """
    f_p = ca.mtimes(ca.SX(S).T, force)
    return f_p, ca.mtimes(ca.SX(S).T, moment) + cross(r, f_p)


def parse_rotations(entries: Any, where: Callable[[Any], str]) -> tuple[tuple[int, float], ...]:
    """Rotation sequence from YAML: a list of ``{axis: 1|2|3|x|y|z, angle_deg: ...}`` (or
    ``angle`` in rad). Angles are returned in rad; ``where(k)`` locates entry ``k`` and
    ``where(None)`` the list."""
    if entries is not None and not isinstance(entries, (list, tuple)):
        raise ConfigError(f"rotations must be a list of {{axis, angle_deg}}, got {entries!r}"[:200],
                          where(None))
    out = []
    for k, entry in enumerate(entries or []):
        if not isinstance(entry, dict) or "axis" not in entry or not (
                "angle_deg" in entry or "angle" in entry):
            raise ConfigError("each rotation needs 'axis' (1, 2, 3) and 'angle_deg' (or "
                              "'angle' in rad)", where(k))
        if set(entry) - {"axis", "angle_deg", "angle"} or len(set(entry) & {"angle_deg", "angle"}) > 1:
            raise ConfigError(f"a rotation has 'axis' and one of 'angle_deg', 'angle'; got fields "
                              f"{', '.join(map(str, entry))}", where(k))
        axis = axis_of(entry["axis"], entry.where("axis") if callable(getattr(entry, "where", None))
                       else where(k))
        value = entry.get("angle_deg", entry.get("angle"))
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
            raise ConfigError(f"rotation angle must be a finite number, got {value!r}"[:200], where(k))
        out.append((axis, np.deg2rad(float(value)) if "angle_deg" in entry else float(value)))
    return tuple(out)


class Body:
    """Base of every body in the tree: states, inputs, connection, loads, outputs.

    A subclass sets :attr:`state_names` (its own states, in the order of Eqn. 2.147 within
    the body), :attr:`second_order` (pairs ``(displacement, rate)`` whose kinematic equation
    ``d(displacement)/dt - rate = 0`` the assembly adds), :attr:`actuators` (names of the
    controls it reads, after the pilot mixing) and :attr:`plant_inputs` (inputs it exposes
    directly, e.g. a nacelle torque).

    The optional capabilities below have defaults that mean "the body has none"; the
    assembly, trim and linearization read them from every body without asking which kind
    it is, and a subclass overrides the ones it has.
    """

    state_names: tuple[str, ...] = ()
    second_order: tuple[tuple[str, str], ...] = ()
    actuators: tuple[str, ...] = ()
    plant_inputs: tuple[str, ...] = ()
    #: State group of the body for Eqn. 2.147 ordering: "rigid", "inflow" or "structure".
    group: str = "structure"
    #: Its states that belong to the inflow group of Eqn. 2.144 (a rotor's Pitt-Peters states).
    inflow_state_names: tuple[str, ...] = ()
    #: Plant inputs that are trim unknowns (a nacelle's hinge torque, Eqn. 3.58).
    trim_inputs: tuple[str, ...] = ()
    #: Cosine/sine harmonics per modal displacement in trim (Eqn. 3.49); 0 makes each
    #: displacement a trim constant (wings, Sec. 3.4.2).
    trim_harmonics: int = 0
    #: Displacement state that a trim holds at a given value instead of solving for it (a
    #: nacelle's hinge angle, Eqns. 3.59-3.62), or None.
    hinge_state: str | None = None
    #: Value of :attr:`hinge_state` in a trim whose condition does not set it, rad.
    trim_angle: float = 0.0
    #: Name of the mirror-image partner (the right body names the left one) for the
    #: symmetric/antisymmetric transform of Eqn. 3.70, or None.
    mirror_of: str | None = None
    #: In-vacuo structural modes of a flexible body (a
    #: :class:`~workbench.aircraft.beam_modes.BeamModes`), None for a rigid one.
    modes: Any = None
    #: Names of the modal coordinates, one per mode of :attr:`modes`.
    mode_labels: tuple[str, ...] = ()

    def __init__(self, spec: BodySpec):
        self.spec = spec
        self.name = spec.name

    @property
    def mirror_signs(self) -> dict:
        """Local state name -> sign relating it to the mirror image's state (``x_right = sign
        x_left`` in a symmetric motion, Eqn. 3.70); a state not listed has sign +1."""
        return {}

    def attach(self, children: list[BodySpec]) -> None:
        """Learn the bodies attached to this one (called once by the assembly before any
        state is read; a wing places its load stations there). Default: nothing to do."""

    def trim_initial(self) -> dict:
        """Starting values of the body's trim unknowns by aircraft name (default none)."""
        return {}

    def joint(self, ctx) -> Any:
        """Extra rotation of the body's own frame after the connection (a hinge), 3x3."""
        return np.eye(3)

    def connection(self, ctx, child: BodySpec) -> tuple[Any, Any]:
        """Origin ``r`` (own frame, m) and extra rotation ``S_f`` of a child's connection.

        A rigid body returns the fixed offset and the identity; a flexible body adds the
        displacement and rotation of Eqns. A.10-A.13 at the child's station.
        """
        return ca.DM(child.offset), np.eye(3)

    def loads(self, ctx, motion: FrameMotion, child_loads: list) -> tuple[Any, Any, list]:
        """Loads on the parent and own equations.

        Parameters
        ----------
        ctx : assembly context (states, rates, actuators, environment, time derivative)
        motion : FrameMotion of the body
        child_loads : list of (child spec, r, F, M)
            Each child's loads at its connection point ``r``, in this body's components.

        Returns
        -------
        F, M : 3-vectors
            Total load the body and its subtree put on the parent, at the body origin, in
            the body's components (N, N m).
        residuals : list of (name, expression)
            The body's own equations, one per state in :attr:`state_names` not covered by a
            ``second_order`` kinematic equation, named after the state they govern.
        """
        raise NotImplementedError

    def point(self, ctx, sensor: dict) -> tuple[Any, Any, Any]:
        """Position, relative rate and acceleration (own frame) of a sensor point on the body.

        A rigid body's point is fixed at ``sensor["position"]`` (m); flexible bodies override.
        """
        return ca.DM(np.asarray(sensor.get("position", (0.0, 0.0, 0.0)), float)), None, None

    def outputs(self, ctx, motion: FrameMotion) -> list[tuple[str, Any]]:
        """Named output expressions of the body (default none)."""
        return []


def child_sum(child_loads: list) -> tuple[Any, Any]:
    """Sum of child loads moved to the body origin (own components)."""
    F, M = ca.SX.zeros(3), ca.SX.zeros(3)
    for _, r, f, m in child_loads:
        F += f
        M += m + cross(r, f)
    return F, M
