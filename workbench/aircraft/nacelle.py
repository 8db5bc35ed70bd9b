"""Nacelles pinned to the wing: the rigid rotation mode and a torque input (Sec. 2.5.11.2).

The dissertation models a nacelle as a beam pinned at its connection node and keeps only its
rigid-body rotation mode (Sec. 3.2.1, 3.4.2.1). Here that mode is written directly: the
nacelle is a rigid body whose frame turns by the hinge angle ``beta`` about axis
``hinge_axis`` of the connection frame (``S = S_axis(beta) S_connection S_flex``); the angle and
its rate are the states ``<nacelle>.angle`` and ``<nacelle>.angle_dot`` (also the outputs
``angle_<nacelle>`` and ``angle_dot_<nacelle>``) and the plant input ``tau_<nacelle>`` is the
torque the wing applies about the hinge.

Hinge equation: the subtree's d'Alembert moment about the pin (inertial, gravity, the rotor it
carries), ``M_sub``, plus the applied torque balance about the axis:
``f = -(M_sub . e + tau) = 0`` (its ``beta''`` coefficient is the hinge inertia, positive).
The pin passes ``F_sub`` and ``M_sub`` to the wing (the actuator carries the axial part).
In trim the angle is a condition and the torque an unknown (Eqns. 3.58-3.62).
"""
from __future__ import annotations

import casadi as ca
import numpy as np

from workbench.aircraft.rigid_body import mass_data, rigid_inertial_loads
from workbench.aircraft.tree import Body, BodySpec, axis_of, child_sum, elementary_rotation
from workbench.config import as_number, as_text, where
from workbench.errors import ConfigError

_FIELDS = ("mass", "cg", "inertia", "hinge_axis", "trim_angle_deg", "mirror_of")


class Nacelle(Body):
    """A nacelle with a hinge (kind ``nacelle``).

    ``data``: ``mass`` kg, ``cg`` m (nacelle frame, from the pin), ``inertia`` about its CG
    (kg m^2), ``hinge_axis`` (1, 2, 3; default 1), ``trim_angle_deg`` (default 0: the
    angle given by the rotations), ``mirror_of`` (for Eqn. 3.70).
    """

    def __init__(self, spec: BodySpec):
        super().__init__(spec)
        for key in spec.data:
            if key not in _FIELDS:
                raise ConfigError(f"unknown field {key!r} for a nacelle (allowed: "
                                  f"{', '.join(_FIELDS)})", where(spec.data, key, spec.location))
        self.mass, self.inertia, self.cg = mass_data(spec, spec.location)
        self.axis = axis_of(spec.data.get("hinge_axis", 1), where(spec.data, "hinge_axis", spec.location))
        self.trim_angle = np.deg2rad(as_number(spec.data, "trim_angle_deg", spec.location, default=0.0))
        self.mirror_of = as_text(spec.data, "mirror_of", spec.location, default=None)
        self.hinge_state = f"{self.name}.angle"
        self.state_names = (self.hinge_state, f"{self.name}.angle_dot")
        self.second_order = ((self.hinge_state, f"{self.name}.angle_dot"),)
        self.plant_inputs = (f"tau_{self.name}",)
        self.trim_inputs = self.plant_inputs

    def joint(self, ctx):
        return elementary_rotation(self.axis, ctx.state(self.hinge_state))

    def loads(self, ctx, motion, child_loads):
        F, M = child_sum(child_loads)
        Fi, Mi = rigid_inertial_loads(self.mass, self.inertia, self.cg, motion)
        F, M = F + Fi, M + Mi
        e = np.zeros(3)
        e[self.axis - 1] = 1.0
        hinge = -(ca.dot(M, ca.DM(e)) + ctx.input(self.plant_inputs[0]))
        return F, M, [(f"{self.name}.angle_dot", hinge)]

    def outputs(self, ctx, motion):
        """Hinge angle ``angle_<nacelle>`` (rad) and hinge rate ``angle_dot_<nacelle>`` (rad/s).

        The rate is the state itself (not a derivative of the angle output), so the nacelle
        controller of Sec. 4.3.2 / 6.1.2 reads it without a feed-through from the torque.
        """
        return [(f"angle_{self.name}", ctx.state(self.hinge_state)),
                (f"angle_dot_{self.name}", ctx.state(self.state_names[1]))]
