"""Lumped fuselage aerodynamics from coefficient tables and empennage lifting surfaces.

Sec. 2.2 assumption 4: fuselage aerodynamic properties lumped into lift, drag, side force and
moment coefficients; here tabulated against angle of attack (longitudinal: CL, CD, Cm) and
sideslip (lateral: CY, Cl, Cn), in wind axes for the forces and body axes for the moments, at
an aerodynamic reference point. The horizontal and vertical tails are separate bodies of kind
``surface`` (quasi-steady lift-curve surfaces with a control), so their moment arms and the
local velocity ``v + w x r`` come from the tree like any other body.

Conventions
-----------
* Angle of attack ``alpha = atan2(w, u + delta)`` and sideslip
  ``beta = asin(v / sqrt(V^2 + delta^2))`` with ``delta = 1e-6`` (velocity unit) so that the
  expressions and their derivatives stay finite in hover, where the dynamic pressure, and so
  every load, is zero anyway.
* Wind to body: ``S_wb = S_3(beta) S_2(-alpha)`` (Eqn. A.2 matrices); the wind-axis force is
  ``(-D, Y, -L)``.
* A surface's own frame has axis 1 forward and axis 3 along its "down" normal (rotate a
  vertical tail by 90 deg about axis 1); its lift ``L = q S (CL0 + a (alpha_s + i) + tau d)``
  acts normal to the local velocity in its 1-3 plane and drag ``q S (CD0 + k CL^2)`` along it:
  ``F = 1/2 rho S V_13 [CL (w_s, 0, -u_s) - CD (u_s, 0, w_s)]``.
"""
from __future__ import annotations

from typing import Any

import casadi as ca
import numpy as np

from workbench.aircraft.tree import Body, BodySpec, child_sum, cross, elementary_rotation
from workbench.config import as_number, as_text, as_vector, check_keys, where
from workbench.errors import ConfigError

#: Regularisation of the flow angles at zero airspeed (velocity unit of the model).
DELTA = 1e-6
#: Table grids of flow angles are within +-180 deg (every angle of attack or sideslip has a
#: representative there).
MAX_TABLE_ANGLE_DEG = 180.0


def _table(name: str, grid_deg, values, location: str):
    grid = np.deg2rad(np.asarray(grid_deg, dtype=float))
    values = np.asarray(values, dtype=float)
    if grid.ndim != 1 or grid.size < 2 or values.shape != grid.shape:
        raise ConfigError(f"table {name} needs as many values as grid points (>= 2)", location)
    if np.any(np.diff(grid) <= 0):
        raise ConfigError(f"grid of table {name} must be strictly increasing", location)
    method = "bspline" if grid.size >= 4 else "linear"
    return ca.interpolant(name, method, [grid.tolist()], values.tolist())


class FuselageAero:
    """Fuselage aerodynamic loads from coefficient tables (Sec. 2.2 assumption 4).

    Parameters
    ----------
    area, chord, span : float
        Reference area m^2, length for pitch m, length for roll/yaw m.
    point : sequence of 3 floats
        Aerodynamic reference point, body axes from the CG, m.
    alpha_deg, CL, CD, Cm : sequences
        Longitudinal tables against angle of attack, deg.
    beta_deg, CY, Cl, Cn : sequences
        Lateral tables against sideslip, deg.
    location : str
    """

    actuators: tuple[str, ...] = ()

    def __init__(self, area, chord, span, point, alpha_deg, CL, CD, Cm, beta_deg, CY, Cl, Cn,
                 location="<input>"):
        self.area, self.chord, self.span = float(area), float(chord), float(span)
        self.point = np.asarray(point, float)
        self.tables = {k: _table(k, alpha_deg, v, location)
                       for k, v in (("CL", CL), ("CD", CD), ("Cm", Cm))}
        self.tables.update({k: _table(k, beta_deg, v, location)
                            for k, v in (("CY", CY), ("Cl", Cl), ("Cn", Cn))})

    @classmethod
    def from_mapping(cls, data: Any, spec: BodySpec) -> "FuselageAero":
        """From the fuselage's ``aero`` mapping (keys as the constructor's)."""
        keys = ("area", "chord", "span", "point", "alpha_deg", "CL", "CD", "Cm", "beta_deg",
                "CY", "Cl", "Cn")
        check_keys(data, keys, spec.location)
        loc = where(data, None, spec.location)
        sizes = {key: as_number(data, key, loc, default=1.0, low=0.0, open_low=True)
                 for key in ("area", "chord", "span")}
        grids = {}
        for grid in ("alpha_deg", "beta_deg"):
            values = np.array(as_vector(data, grid, None, loc, default=(-90.0, 90.0)))
            if values.size < 2 or np.any(np.abs(values) > MAX_TABLE_ANGLE_DEG) or np.any(np.diff(values) <= 0):
                raise ConfigError(f"expected at least 2 strictly increasing angles within "
                                  f"+-{MAX_TABLE_ANGLE_DEG:g} deg", where(data, grid, loc))
            grids[grid] = values
        tables = {}
        for key in ("CL", "CD", "Cm", "CY", "Cl", "Cn"):
            n = grids["alpha_deg" if key in ("CL", "CD", "Cm") else "beta_deg"].size
            tables[key] = as_vector(data, key, n if key in data else None, loc, default=(0.0, 0.0))
        return cls(sizes["area"], sizes["chord"], sizes["span"],
                   as_vector(data, "point", 3, loc, default=(0.0, 0.0, 0.0)), grids["alpha_deg"],
                   tables["CL"], tables["CD"], tables["Cm"], grids["beta_deg"], tables["CY"],
                   tables["Cl"], tables["Cn"], loc)

    def loads(self, ctx, motion):
        """Force and moment about the CG, body axes, N and N m."""
        r = ca.DM(self.point)
        v, _ = motion.point(r)
        u, vv, w = v[0], v[1], v[2]
        V2 = u**2 + vv**2 + w**2
        alpha = ca.atan2(w, u + DELTA)
        beta = ca.asin(vv / ca.sqrt(V2 + DELTA**2))
        qS = 0.5 * ctx.density * V2 * self.area
        t = self.tables
        wind = ca.vertcat(-t["CD"](alpha), t["CY"](beta), -t["CL"](alpha)) * qS
        S_wb = ca.mtimes(elementary_rotation(3, beta), elementary_rotation(2, -alpha))
        F = ca.mtimes(S_wb.T, wind)
        M = qS * ca.vertcat(self.span * t["Cl"](beta), self.chord * t["Cm"](alpha),
                            self.span * t["Cn"](beta)) + cross(r, F)
        return F, M


class LiftingSurface(Body):
    """A quasi-steady lifting surface (horizontal or vertical tail, canard) with a control.

    ``data``: ``area`` m^2, ``lift_slope`` 1/rad, ``CL0``, ``CD0``, ``induced_drag`` (k),
    ``incidence_deg``, ``control`` (actuator name, default ``deflection``) and
    ``effectiveness`` (dCL per rad of control). The actuator is ``<body>.<control>``.
    """

    def __init__(self, spec: BodySpec):
        super().__init__(spec)
        d = spec.data
        for key in d:
            if key not in ("area", "lift_slope", "CL0", "CD0", "induced_drag", "incidence_deg",
                           "control", "effectiveness"):
                raise ConfigError(f"unknown field {key!r} for a surface body", where(d, key, spec.location))
        loc = spec.location
        self.area = as_number(d, "area", loc, default=0.0, low=0.0)
        self.lift_slope = as_number(d, "lift_slope", loc, default=2 * np.pi, low=0.0)
        self.CL0 = as_number(d, "CL0", loc, default=0.0)
        self.CD0 = as_number(d, "CD0", loc, default=0.0, low=0.0)
        self.k = as_number(d, "induced_drag", loc, default=0.0, low=0.0)
        self.incidence = np.deg2rad(as_number(d, "incidence_deg", loc, default=0.0, low=-90.0, high=90.0))
        self.control = as_text(d, "control", loc, default="deflection")
        self.effectiveness = as_number(d, "effectiveness", loc, default=0.0)
        self.actuators = (f"{self.name}.{self.control}",)

    def loads(self, ctx, motion, child_loads):
        F, M = child_sum(child_loads)
        v = motion.velocity
        u, w = v[0], v[2]
        alpha = ca.atan2(w, u + DELTA) + self.incidence
        CL = (self.CL0 + self.lift_slope * alpha
              + self.effectiveness * ctx.actuator(self.actuators[0]))
        CD = self.CD0 + self.k * CL**2
        V13 = ca.sqrt(u**2 + w**2 + DELTA**2)
        half = 0.5 * ctx.density * self.area * V13
        F += half * (CL * ca.vertcat(w, 0, -u) - CD * ca.vertcat(u, 0, w))
        return F, M, []
