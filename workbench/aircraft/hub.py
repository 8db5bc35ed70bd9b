"""Rotors at the hubs, through one interface: hub loads given hub motion and rotor states.

A rotor is a body of kind ``rotor`` in the tree whose physics lives in a *rotor model* with the
small interface :class:`RotorModel`. The assembly gives the model the hub frame motion (App. A,
in hub components), its own states and rates, its actuator values and the azimuth; the model
returns the hub force and moment on the parent (hub frame, N and N m) and its own equations.
:class:`PointForceRotor` is the "fixed point force" stand-in (loads linear in its controls,
independent of motion); the blade-element rotor with Pitt-Peters inflow plugs in through
:class:`workbench.aircraft.rotor_adapter.RotorAdapter`.

Hub frame convention: axis 3 along the shaft, pointing *down* the thrust (so a thrusting rotor
pushes along -3), axis 1 forward at zero azimuth; for a rotor whose hub frame is the body frame
this is the usual helicopter shaft.
"""
from __future__ import annotations

from typing import Any, Protocol

import casadi as ca
import numpy as np

from workbench.aircraft.rotor_data import MAX_BLADES
from workbench.aircraft.tree import Body, BodySpec, FrameMotion, child_sum
from workbench.config import as_integer, as_mapping, as_number, as_text, as_vector, check_keys, where
from workbench.errors import ConfigError


#: Largest hub load component of a point-force rotor, N or lbf (N m, lbf ft for moments): the
#: heaviest rotorcraft lift about 1e6 N; near the float range the residual overflows.
MAX_HUB_LOAD = 1e12


def _load(mapping: Any, key: str, location: str) -> tuple[float, float, float]:
    """A 3-vector hub load (default zero), each component within :data:`MAX_HUB_LOAD`."""
    value = as_vector(mapping, key, 3, location, default=(0.0, 0.0, 0.0))
    if max(map(abs, value)) > MAX_HUB_LOAD:
        raise ConfigError(f"expected components within +-{MAX_HUB_LOAD:g}, got {list(value)}",
                          where(mapping, key, location))
    return value


class RotorModel(Protocol):
    """What a rotor model provides to the assembly.

    Attributes
    ----------
    state_names : tuple of str
        Local names of the rotor's states (inflow, blade modes and rates); the assembly
        prefixes them with the rotor body name.
    second_order : tuple of (str, str)
        Displacement/rate pairs among them.
    actuators : tuple of str
        Local names of its controls (e.g. ``theta_0``, ``theta_1c``, ``theta_1s``), rad.
    n_blades : int
    rotation_speed : float
        rad/s (constant, Sec. 2.2 assumption 10).
    direction : int
        +1 counter-clockwise seen from above the hub (along -axis 3), -1 clockwise.
    blade_states : dict
        ``{coordinate: [displacement state of blade 1, ..., blade N]}`` for the multi-blade
        transform (the rates are found through ``second_order``), empty for none.
    inflow_states : tuple of str
        States that belong to the inflow group of Eqn. 2.144; a model with inflow states also
        has ``radius`` and ``inflow_velocity(states, radius_ratio, cos_psi, sin_psi)`` (the
        induced velocity down the shaft, for a wing in the rotor's wake).
    trim_harmonics : int
        Cosine/sine harmonics per blade coordinate in trim (Eqn. 3.49).
    mirror_signs : dict
        Local state name -> +1 or -1 relating it to the mirror image's state (Eqn. 3.70), or
        None for a blade mode that has no mirror image.
    """

    state_names: tuple[str, ...]
    second_order: tuple[tuple[str, str], ...]
    actuators: tuple[str, ...]
    n_blades: int
    rotation_speed: float
    direction: int
    blade_states: dict
    inflow_states: tuple[str, ...]
    trim_harmonics: int
    mirror_signs: dict

    def trim_initial(self) -> dict:
        """Starting values of the model's trim unknowns, local names."""

    def check_mirror_image(self, left: "RotorModel", location: str) -> None:
        """Raise ModelError unless this rotor can be the mirror image of ``left``."""

    def hub_loads(self, hub: FrameMotion, states: dict, rates: dict, actuators: dict, psi,
                  environment: dict) -> tuple[Any, Any, list]:
        """Hub force and moment (hub frame) and the rotor's own equations ``[(state, expr)]``."""


class PointForceRotor:
    """A rotor replaced by a fixed point force and moment at the hub, linear in its controls.

    Parameters
    ----------
    force, moment : sequence of 3 floats
        Hub loads at zero controls, hub frame, N and N m.
    controls : dict
        ``{actuator: {"force": [..3], "moment": [..3]}}``: load per unit of each actuator.
    n_blades, rotation_speed, direction :
        Kept for the multi-blade bookkeeping (no blade states here).
    """

    state_names: tuple[str, ...] = ()
    second_order: tuple[tuple[str, str], ...] = ()
    blade_states: dict = {}
    inflow_states: tuple[str, ...] = ()
    #: No blade coordinates, so nothing to trim in harmonics and no mirror signs.
    trim_harmonics: int = 0
    mirror_signs: dict = {}

    def __init__(self, force=(0.0, 0.0, 0.0), moment=(0.0, 0.0, 0.0), controls=None,
                 n_blades: int = 3, rotation_speed: float = 0.0, direction: int = 1):
        self.force = np.asarray(force, float)
        self.moment = np.asarray(moment, float)
        self.controls = {k: (np.asarray(v.get("force", (0, 0, 0)), float),
                             np.asarray(v.get("moment", (0, 0, 0)), float))
                         for k, v in (controls or {}).items()}
        self.actuators = tuple(self.controls)
        self.n_blades = int(n_blades)
        self.rotation_speed = float(rotation_speed)
        self.direction = int(direction)

    @classmethod
    def from_mapping(cls, data: Any, location: str) -> "PointForceRotor":
        """From the YAML ``model: {type: point_force, force, moment, controls}``."""
        controls = as_mapping(data, "controls", location, default={})
        loads = {}
        for name, entry in controls.items():
            at = where(controls, name, location)
            if not isinstance(name, str) or not name:
                raise ConfigError(f"a control is named by text, got {name!r}", at)
            check_keys(entry, ("force", "moment"), at)
            loads[name] = {key: _load(entry, key, at) for key in ("force", "moment")}
        direction = as_integer(data, "direction", location, default=1, low=-1, high=1)
        if direction == 0:
            raise ConfigError("direction must be 1 (counter-clockwise) or -1 (clockwise)",
                              where(data, "direction", location))
        return cls(_load(data, "force", location), _load(data, "moment", location), loads,
                   as_integer(data, "n_blades", location, default=3, low=1, high=MAX_BLADES),
                   as_number(data, "rotation_speed", location, default=0.0, low=0.0), direction)

    def trim_initial(self) -> dict:
        """No trim unknowns of its own."""
        return {}

    def check_mirror_image(self, left, location: str) -> None:
        """Any point-force rotor may mirror another (it has no blade states to pair)."""

    def hub_loads(self, hub, states, rates, actuators, psi, environment):
        F = ca.SX(ca.DM(self.force))
        M = ca.SX(ca.DM(self.moment))
        for name, (dF, dM) in self.controls.items():
            F += ca.DM(dF) * actuators[name]
            M += ca.DM(dM) * actuators[name]
        return F, M, []


class RotorBody(Body):
    """The tree body of a rotor: forwards hub motion to a :class:`RotorModel`.

    States and actuators of the model are named ``<body>.<local name>``. ``data``: ``phase``
    (azimuth of blade 1 at zero clock, rad), ``mirror_of`` (the mirror-image rotor, for the
    symmetric/antisymmetric transform of Eqn. 3.70). :attr:`clock` is set by the assembly:
    the index of this rotor's azimuth in the aircraft's ``psi`` vector.
    """

    def __init__(self, spec: BodySpec, model: RotorModel):
        super().__init__(spec)
        self.model = model
        self.local_states = tuple(model.state_names)
        self.state_names = tuple(f"{self.name}.{s}" for s in model.state_names)
        self.second_order = tuple((f"{self.name}.{a}", f"{self.name}.{b}")
                                  for a, b in model.second_order)
        self.actuators = tuple(f"{self.name}.{a}" for a in model.actuators)
        self.inflow_state_names = tuple(f"{self.name}.{s}" for s in model.inflow_states)
        self.trim_harmonics = int(model.trim_harmonics)
        self.mirror_of = as_text(spec.data, "mirror_of", spec.location, default=None)
        self.phase = as_number(spec.data, "phase", spec.location, default=0.0)
        self.clock = 0

    def azimuth(self, psi):
        """Azimuth of blade 1 (rad) at clock azimuth ``psi``: ``psi + phase``; it grows at
        ``+Omega`` whatever the rotation direction (the rotor's frames carry the direction)."""
        return psi + self.phase

    @property
    def mirror_signs(self) -> dict:
        """Local state -> sign against the mirror image (the model's, Eqn. 3.70)."""
        return dict(self.model.mirror_signs)

    def trim_initial(self) -> dict:
        """Starting values of the model's trim unknowns, aircraft names."""
        return {f"{self.name}.{k}": v for k, v in self.model.trim_initial().items()}

    def loads(self, ctx, motion, child_loads):
        states = {s: ctx.state(f"{self.name}.{s}") for s in self.local_states}
        rates = {s: ctx.rate(f"{self.name}.{s}") for s in self.local_states}
        acts = {a: ctx.actuator(f"{self.name}.{a}") for a in self.model.actuators}
        psi = ctx.psi[self.clock] if ctx.psi.numel() > 1 else ctx.psi
        F, M, eqs = self.model.hub_loads(motion, states, rates, acts, self.azimuth(psi),
                                         ctx.environment)
        Fc, Mc = child_sum(child_loads)
        return F + Fc, M + Mc, [(f"{self.name}.{s}", e) for s, e in eqs]
