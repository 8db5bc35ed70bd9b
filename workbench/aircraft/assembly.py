"""The aircraft: the implicit residual f(xdot, x, u, psi) = 0 and outputs y (Sec. 2.8).

The bodies of a :class:`~workbench.aircraft.tree.BodyTree` are assembled in one outward pass
(frames, velocities and accelerations from the CG, App. A) and one inward pass (loads to the
CG, Sec. 2.7). The state vector is ordered as Eqn. 2.147: rigid-body states (Eqn. 2.32), the
inflow states of every rotor (Eqn. 2.144), then the structural states of each flexible body
(wings, nacelles, blades; modal displacements followed by their rates, Eqn. 3.8 in first-order
form, Sec. 2.5.12). Each state has one equation, named after it: the kinematic equation
``d(xi)/dt - xi_dot = 0`` for a modal displacement, the modal (or hinge) equilibrium for its
rate, the 6-DOF and Euler equations for the rigid-body states.

Inputs are the pilot stick inputs (inches, or whatever the model file states) mapped to the
bodies' actuators by the configuration's linear mixing/gearing, followed by the inputs the
bodies expose directly (nacelle torques).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Sequence

import casadi as ca
import numpy as np

from workbench.aircraft.hub import RotorBody
from workbench.aircraft.jacobians import Jacobians
from workbench.aircraft.rigid_body import RIGID_STATES, Fuselage
from workbench.aircraft.tree import Body, BodyTree, FrameMotion, propagate, transfer_loads
from workbench.errors import ModelError, SignalError


@dataclass(frozen=True)
class Mixing:
    """Linear mixing/gearing from pilot inputs to actuators: ``a = offset + K u_pilot``.

    Parameters
    ----------
    pilot_inputs : tuple of str
        Pilot input names (``dlat``, ``dlon``, ``dcol``, ``dped``), in the model's stick unit.
    gains : dict
        ``{actuator: {pilot input: gain}}`` (actuator unit per stick unit, rad/in for blade
        pitch, rad/in for surfaces, or N/in for a point-force rotor).
    offsets : dict
        ``{actuator: value}`` at zero stick.
    trim_inputs : tuple of str
        The pilot inputs that are trim unknowns (Eqn. 3.32), default all.
    """

    pilot_inputs: tuple[str, ...]
    gains: dict = field(default_factory=dict)
    offsets: dict = field(default_factory=dict)
    trim_inputs: tuple[str, ...] | None = None


class Context:
    """What a body sees while the residual is built (symbols, actuators, time derivative)."""

    def __init__(self, aircraft: "Aircraft"):
        self.aircraft = aircraft
        self.x, self.xdot, self.u, self.psi = (aircraft.x, aircraft.xdot, aircraft.u,
                                               aircraft.psi)
        self.gravity = aircraft.environment["gravity"]
        self.density = aircraft.environment["density"]
        self.environment = aircraft.environment
        index = aircraft.state_index
        rate = [self.xdot[i] for i in range(len(aircraft.states))]
        for disp, vel in aircraft.second_order:
            rate[index[disp]] = self.x[index[vel]]
        self._rate_vector = ca.vertcat(*rate) if rate else ca.SX(0, 1)

    def state(self, name: str):
        """Symbol of state ``name``."""
        return self.x[self.aircraft.state_index[name]]

    def rate(self, name: str):
        """Symbol of the time derivative of state ``name`` (from ``xdot``)."""
        return self.xdot[self.aircraft.state_index[name]]

    def input(self, name: str):
        """Symbol of plant input ``name``."""
        return self.u[self.aircraft.inputs.index(name)]

    def actuator(self, name: str):
        """Actuator value after the pilot mixing (zero when the mixing does not drive it)."""
        return self.aircraft.actuator_expressions.get(name, ca.SX(0.0))

    def derivative(self, expr):
        """Exact time derivative of an expression of the states (not of their rates).

        Displacement states move with their rate states; all other states with ``xdot``.
        """
        expr = ca.SX(expr) if not isinstance(expr, ca.SX) else expr
        if expr.is_constant() or self.x.numel() == 0:
            return ca.SX.zeros(expr.shape)
        if ca.depends_on(expr, self.xdot):
            raise ModelError("time derivative of an expression of the state rates",
                             "aircraft assembly")
        shape = expr.shape
        flat = ca.reshape(expr, -1, 1)
        d = ca.jtimes(flat, self.x, self._rate_vector)
        return ca.reshape(d, shape[0], shape[1])


class Aircraft:
    """An assembled aircraft model.

    Parameters
    ----------
    tree : BodyTree
    bodies : dict of str to Body
        One per tree node, the root a :class:`~workbench.aircraft.rigid_body.Fuselage`.
    mixing : Mixing
    environment : dict
        ``gravity`` (m/s^2), ``density`` (kg/m^3).
    sensors : sequence of dict
        ``{name, body, position (own frame, m) or station + offset}``: named points whose
        absolute acceleration (fuselage body axes, m/s^2) is an output ``a_x_<name>`` ...
    name : str
    units : dict
        Unit system of the model file (kept in the linear model's metadata).

    Attributes
    ----------
    states, inputs, outputs : tuple of str
    residual : casadi.Function ``(xdot, x, u, psi) -> f``
    output : casadi.Function ``(xdot, x, u, psi) -> y``
        ``psi`` has one azimuth per distinct rotor speed (:attr:`clock_speeds`, rad/s), so a
        tail rotor keeps its own azimuth; a scalar ``psi`` is broadcast to every clock (the
        harmonic balance and the MBC sample each rotor over its own revolution).
    control_limits : dict
        Pilot input -> ``(low, high)`` range a trim may use (the file's ``controls.limits``;
        empty: no limits).
    trim_options : dict
        The file's ``trim`` section, as read.
    jacobians : Jacobians
        Exact derivatives of the residual and outputs, compiled on first use and kept for
        the trims and linearizations of this aircraft.
    """

    def __init__(self, tree: BodyTree, bodies: dict[str, Body], mixing: Mixing,
                 environment: dict, sensors: Sequence[dict] = (), name: str = "aircraft",
                 units: dict | None = None, source: str = "<input>"):
        self.tree, self.bodies, self.mixing = tree, bodies, mixing
        self.environment = dict(environment)
        self.name, self.units, self.source = name, dict(units or {}), source
        self.sensors = list(sensors)
        self.control_limits: dict[str, tuple[float, float]] = {}
        self.trim_options: dict = {}
        root = bodies[tree.root]
        if not isinstance(root, Fuselage):
            raise ModelError("the root body must be the fuselage (kind: fuselage)",
                             tree.specs[tree.root].location)
        for name in tree.order:
            bodies[name].attach([tree.specs[c] for c in tree.children(name)])
        self._order_states()
        self.plant_inputs = tuple(i for n in tree.order for i in bodies[n].plant_inputs)
        self.inputs = tuple(mixing.pilot_inputs) + self.plant_inputs
        self.x = ca.SX.sym("x", len(self.states))
        self.xdot = ca.SX.sym("xdot", len(self.states))
        self.u = ca.SX.sym("u", len(self.inputs))
        self._assign_clocks()
        self.psi = ca.SX.sym("psi", max(1, len(self.clock_speeds)))
        self._mix()
        self._build()

    # -------------------------------------------------------------------- layout
    def _order_states(self) -> None:
        groups = {"rigid": [], "inflow": [], "structure": []}
        pairs = []
        for name in self.tree.order:
            body = self.bodies[name]
            inflow = set(body.inflow_state_names)
            for s in body.state_names:
                groups["rigid" if body.group == "rigid" else
                       "inflow" if s in inflow else "structure"].append(s)
            pairs += list(body.second_order)
        self.states = tuple(groups["rigid"] + groups["inflow"] + groups["structure"])
        if len(set(self.states)) != len(self.states):
            raise ModelError("duplicate state names", self.source)
        self.state_index = {s: i for i, s in enumerate(self.states)}
        self.second_order = tuple(pairs)
        self.velocity_of = dict(pairs)

    def _assign_clocks(self) -> None:
        """One azimuth ``psi_k = Omega_k t`` per distinct rotor speed (rotors of one speed
        keep their relative phase); ``clock_speeds[0]`` is the first rotor's (reference)."""
        speeds: list[float] = []
        for body in self.rotors():
            model = body.model
            if model.rotation_speed <= 0.0:
                continue
            match = [k for k, w in enumerate(speeds)
                     if abs(w - model.rotation_speed) <= 1e-9 * w]
            if not match:
                speeds.append(float(model.rotation_speed))
            body.clock = match[0] if match else len(speeds) - 1
        self.clock_speeds = np.array(speeds, float)

    def state_rotation_speed(self, state: str) -> float:
        """Rotation speed whose azimuth the harmonics of ``state`` follow in trim (rad/s):
        its rotor's, or the reference speed for every other body."""
        for body in self.rotors():
            if state in body.state_names and body.model.rotation_speed > 0.0:
                return float(body.model.rotation_speed)
        return self.rotation_speed

    def _mix(self) -> None:
        known = {a for n in self.tree.order for a in self.bodies[n].actuators}
        pilot = list(self.mixing.pilot_inputs)
        self.actuator_expressions = {}
        for actuator, row in self.mixing.gains.items():
            if actuator not in known:
                raise SignalError(f"mixing drives actuator {actuator!r}, which no body has "
                                  f"(actuators: {', '.join(sorted(known)) or 'none'})",
                                  f"{self.source}: field controls.mixing")
            expr = ca.SX(float(self.mixing.offsets.get(actuator, 0.0)))
            for stick, gain in row.items():
                if stick not in pilot:
                    raise SignalError(f"mixing of {actuator!r} uses pilot input {stick!r}, "
                                      f"not one of {', '.join(pilot)}",
                                      f"{self.source}: field controls.mixing.{actuator}")
                expr += float(gain) * self.u[pilot.index(stick)]
            self.actuator_expressions[actuator] = expr
        for actuator, value in self.mixing.offsets.items():
            if actuator not in self.actuator_expressions:
                self.actuator_expressions[actuator] = ca.SX(float(value))

    # -------------------------------------------------------------------- build
    def _build(self) -> None:
        ctx = self.context = Context(self)
        tree, bodies = self.tree, self.bodies
        motions: dict[str, FrameMotion] = {tree.root: bodies[tree.root].root_motion(ctx)}
        connections: dict[str, tuple[Any, Any]] = {}
        for name in tree.order[1:]:
            spec = tree.specs[name]
            parent = bodies[spec.parent]
            r, S_flex = parent.connection(ctx, spec)
            S_conn = _rotation(spec.rotations)
            S = ca.mtimes(ca.mtimes(bodies[name].joint(ctx), S_conn), S_flex)
            connections[name] = (r, S)
            motions[name] = propagate(motions[spec.parent], r, S, ctx.derivative)
        self.motions = motions
        equations: dict[str, Any] = {}
        passed: dict[str, list] = {n: [] for n in tree.order}
        for name in reversed(tree.order):
            body = bodies[name]
            F, M, eqs = body.loads(ctx, motions[name], passed[name])
            for state, expr in eqs:
                if state in equations:
                    raise ModelError(f"two equations for state {state!r}", name)
                equations[state] = expr
            if name != tree.root:
                r, S = connections[name]
                f_p, m_p = transfer_loads(F, M, ca.DM.zeros(3), S)
                passed[tree.specs[name].parent].append((tree.specs[name], r, f_p, m_p))
        for disp, vel in self.second_order:
            equations[disp] = ctx.rate(disp) - ctx.state(vel)
        missing = [s for s in self.states if s not in equations]
        if missing:
            raise ModelError(f"no equation for states {', '.join(missing)}", self.source)
        f = ca.vertcat(*[equations[s] for s in self.states])
        args = [self.xdot, self.x, self.u, self.psi]
        self.residual_expr = f
        self.residual = ca.Function("residual", args, [f], ["xdot", "x", "u", "psi"], ["f"])
        self._build_outputs(ctx)

    def _build_outputs(self, ctx: Context) -> None:
        outputs = [(s, ctx.state(s)) for s in RIGID_STATES]
        for name in self.tree.order:
            outputs += self.bodies[name].outputs(ctx, self.motions[name])
        for sensor in self.sensors:
            body = self.bodies[sensor["body"]]
            motion = self.motions[sensor["body"]]
            r, r_dot, r_ddot = body.point(ctx, sensor)
            _, a = motion.point(r, r_dot, r_ddot)
            a_body = ca.mtimes(motion.S.T, a)
            for k, axis in enumerate("xyz"):
                outputs.append((f"a_{axis}_{sensor['name']}", a_body[k]))
        names = [n for n, _ in outputs]
        if len(set(names)) != len(names):
            dup = sorted({n for n in names if names.count(n) > 1})
            raise ModelError(f"duplicate output names {', '.join(dup)}", self.source)
        self.outputs = tuple(names)
        self.output_expr = ca.vertcat(*[e for _, e in outputs])
        self.output = ca.Function("output", [self.xdot, self.x, self.u, self.psi],
                                  [self.output_expr], ["xdot", "x", "u", "psi"], ["y"])
        self.jacobians = Jacobians(self.xdot, self.x, self.u, self.psi, self.residual_expr,
                                   self.output_expr, self.residual)

    # -------------------------------------------------------------------- facts
    @property
    def rotation_speed(self) -> float:
        """Reference rotation speed ``Omega`` (the first rotor's), rad/s; 0 without rotors."""
        return float(self.clock_speeds[0]) if self.clock_speeds.size else 0.0

    def azimuths(self, t: float) -> np.ndarray:
        """The ``psi`` input at time ``t`` (s): ``Omega_k t`` for every clock, rad."""
        return self.clock_speeds * t if self.clock_speeds.size else np.zeros(1)

    def rotors(self) -> list[RotorBody]:
        """The rotor bodies, in tree order."""
        return [b for n in self.tree.order if isinstance(b := self.bodies[n], RotorBody)]

    def mass_properties(self) -> tuple[float, np.ndarray, np.ndarray]:
        """Total mass (kg), CG position (m, body axes) and inertia about the origin (kg m^2)
        of the undeformed aircraft at rest, from the mass matrix of the residual
        (``df/dxdot`` rows u..r at zero state): exact for any tree."""
        E = ca.Function("E", [self.xdot, self.x, self.u, self.psi],
                        [ca.jacobian(self.residual_expr, self.xdot)])
        n = len(self.states)
        M = np.array(E(np.zeros(n), np.zeros(n), np.zeros(len(self.inputs)), 0.0))[:6, :6]
        mass = M[0, 0]
        # Coupling block: M[0:3, 3:6] = -m [c x] for a CG at c.
        C = M[0:3, 3:6] / mass
        cg = -np.array([C[2, 1], C[0, 2], C[1, 0]])
        return mass, cg, M[3:6, 3:6]


def _rotation(sequence):
    from workbench.aircraft.tree import rotation_matrix
    S = rotation_matrix(sequence)
    return ca.SX(ca.DM(S)) if isinstance(S, np.ndarray) else S
