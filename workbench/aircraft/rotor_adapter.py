"""The blade-element rotor (:class:`workbench.aircraft.rotor.Rotor`) as an aircraft body.

:class:`RotorAdapter` gives a :class:`~workbench.aircraft.rotor.Rotor` the
:class:`~workbench.aircraft.hub.RotorModel` interface of the assembly: the hub frame motion
that the tree of bodies computes (App. A) becomes the rotor's 15-vector
:data:`~workbench.aircraft.blade_kinematics.HUB_MOTION`, each blade's coordinates, rates and
accelerations are aircraft states (``beta_1 .. beta_N`` or ``xi1_1 ..``, their ``_dot``
rates), the Pitt-Peters inflow states are aircraft states too (Eqn. 2.144), and the hub force
and moment go back to the parent (Sec. 2.7).

Reading of the reference equations
----------------------------------
* Frames: the assembly's hub frame (axis 3 along the shaft, pointing down the thrust, axis 1
  forward at zero azimuth) is the rotor's non-rotating shaft frame ``NR`` of Sec. 2.1.4 (x
  forward, z down the shaft), so the frame motion maps one to one onto ``HUB_MOTION``:
  velocity, angular velocity, acceleration, angular acceleration and gravity, all absolute and
  in hub components. The hub velocity is the velocity relative to the air (no wind).
* Azimuth (Sec. 2.1.4): blade 1 sits at ``psi_1 = psi_clock + phase`` and blade b at
  ``psi_1 + 2 pi (b - 1)/N_b``, measured from the tail in the direction of rotation, so it
  grows at ``+Omega`` for both rotation directions (the rotor's rotating frame carries the
  direction). ``psi_clock = Omega t`` is the azimuth input of this rotor's speed (rotors of
  one speed share one clock, see :class:`workbench.aircraft.assembly.Aircraft`).
* Blade equations (Sec. 2.5.12): the rotor's :attr:`~workbench.aircraft.rotor.Rotor.
  blade_terms` of each blade, one equation per rate state; the displacement rows are the
  assembly's kinematic equations.
* Inflow (Eqn. 2.133, Sec. 2.6): ``M lambda' + V Lt^-1 lambda = (C_T, C_sin, C_cos)`` with
  ``lambda' = d lambda/d(Omega t)``, forced by the sum of the blades' aerodynamic thrust and
  its first azimuthal moments; ``mu_x = u_h/(Omega R)``, ``mu_y = v_h/(Omega R)``,
  ``lambda_f = -w_h/(Omega R)`` from the hub velocity.
* Mirror images (Eqn. 3.70): a clockwise rotor built from the same blade data is the mirror
  image of a counter-clockwise one when blade b of both sits at the same azimuth; a blade
  coordinate measured along the rotating frame's third axis (flap angle, flap modes, torsion)
  changes sign, a lag coordinate and the inflow do not. :attr:`RotorAdapter.mirror_signs`
  holds those signs for the symmetric/antisymmetric transform.
* Trim (Sec. 3.4.2-3.4.3): blade 1's coordinates are trim unknowns with ``n_harmonics``
  cosine/sine harmonics of the rotor's azimuth (Eqn. 3.49), each inflow state a constant; the
  other blades follow blade 1 shifted by ``2 pi (b - 1)/N_b``, which holds because every blade
  runs through the same :meth:`~workbench.aircraft.rotor.Rotor.blade_terms` at its own azimuth
  (:mod:`workbench.aircraft.trim` checks that symmetry on the residual).
"""
from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path
from typing import Any

import casadi as ca

from workbench.aircraft import inflow as pitt_peters
from workbench.aircraft.blades import RigidFlapBlade
from workbench.aircraft.rotor import CONTROLS, Rotor
from workbench.aircraft.rotor_data import MAX_HARMONICS, rotor_from_mapping
from workbench.aircraft.wing import mirror_dofs
from workbench.config import as_integer, as_number, as_text, check_keys, load_yaml, where
from workbench.errors import ConfigError, ModelError

MODEL_FIELDS = ("type", "file", "rotor", "direction", "n_harmonics",
                "initial_thrust_coefficient")


class RotorAdapter:
    """A :class:`~workbench.aircraft.rotor.Rotor` behind the assembly's rotor interface.

    Parameters
    ----------
    rotor : Rotor
        With Pitt-Peters inflow (the assembly needs inflow states).
    n_harmonics : int
        Harmonics per blade coordinate in trim (Eqn. 3.49).
    initial_thrust_coefficient : float
        Thrust coefficient of the trim's starting inflow ``lambda_0 = sqrt(C_T / 2)``
        (momentum theory; the Pitt-Peters mass flow is singular at zero inflow in hover).

    Attributes
    ----------
    state_names, second_order, actuators, n_blades, rotation_speed, direction, blade_states,
    inflow_states :
        See :class:`workbench.aircraft.hub.RotorModel`; ``blade_states`` maps each blade
        coordinate to its displacement states of blades 1..N.
    mirror_signs : dict
        Local state name -> +1 or -1 relating this rotor's states to those of its mirror
        image (module docstring), or None for a blade mode that is not mirror symmetric.
    trim_harmonics : int
    """

    def __init__(self, rotor: Rotor, n_harmonics: int = 2,
                 initial_thrust_coefficient: float = 0.006):
        if rotor.n_inflow != 3:
            raise ModelError("a rotor on an aircraft needs dynamic inflow (inflow: pitt_peters)",
                             f"{rotor.data.name}: field inflow")
        self.rotor = rotor
        data = rotor.data
        nb, coords = data.n_blades, rotor.blade.coordinates
        self.n_blades = nb
        self.rotation_speed = float(data.rotation_speed)
        self.direction = int(data.direction)
        self.radius = float(data.radius)
        self.coordinates = tuple(coords)
        self.state_names = tuple(rotor.states)
        disp = [f"{c}_{b}" for b in range(1, nb + 1) for c in coords]
        rate = [f"{c}_dot_{b}" for b in range(1, nb + 1) for c in coords]
        self.second_order = tuple(zip(disp, rate))
        self.actuators = CONTROLS
        self.blade_states = {c: [f"{c}_{b}" for b in range(1, nb + 1)] for c in coords}
        self.inflow_states = pitt_peters.INFLOW_STATES
        self.trim_harmonics = int(n_harmonics)
        self.initial_thrust_coefficient = float(initial_thrust_coefficient)
        self.mirror_signs = self._mirror_signs()

    def _mirror_signs(self) -> dict:
        blade = self.rotor.blade
        if isinstance(blade, RigidFlapBlade):
            per_coordinate = {c: -1.0 for c in blade.coordinates}
        else:
            shapes = blade.modal.shapes
            sign = mirror_dofs(shapes.shape[0])
            per_coordinate = {}
            for k, c in enumerate(blade.coordinates):
                v = shapes[:, k]
                ratio = float(v @ (sign * v) / (v @ v))
                per_coordinate[c] = (1.0 if ratio > 0 else -1.0) if abs(abs(ratio) - 1.0) < 1e-9 \
                    else None
        signs = {s: 1.0 for s in self.inflow_states}
        for b in range(1, self.n_blades + 1):
            for c, value in per_coordinate.items():
                signs[f"{c}_{b}"] = signs[f"{c}_dot_{b}"] = value
        return signs

    def check_mirror_image(self, left, location: str) -> None:
        """Check this rotor can be the mirror image of ``left`` (opposite directions, same
        blades, every blade mode mirror symmetric).

        Raises
        ------
        ModelError
            Same rotation direction, different blades, or a blade mode without a mirror sign.
        """
        if self.direction == left.direction:
            raise ModelError("mirror-image rotors turn in opposite directions", location)
        if self.n_blades != left.n_blades or tuple(self.blade_states) != tuple(left.blade_states):
            raise ModelError("mirror-image rotors need the same blades", location)
        if any(v is None for v in self.mirror_signs.values()):
            raise ModelError("a blade mode of the rotor is not mirror symmetric (flap-lag "
                             "coupled); the symmetric/antisymmetric transform needs pure modes",
                             location)

    def trim_initial(self) -> dict:
        """Starting values of trim unknowns (local names): the momentum-theory inflow."""
        return {"lambda_0": math.sqrt(self.initial_thrust_coefficient / 2.0)}

    def hub_loads(self, hub, states: dict, rates: dict, actuators: dict, psi,
                  environment: dict) -> tuple[Any, Any, list]:
        """Hub force and moment (hub frame, N and N m) and the blade and inflow equations.

        Parameters
        ----------
        hub : FrameMotion
            Motion of the hub frame (own components).
        states, rates : dict
            Local state name -> symbol of the state and of its time derivative.
        actuators : dict
            ``theta_0``, ``theta_1c``, ``theta_1s`` (rad).
        psi : casadi.SX
            Azimuth of blade 1, rad.
        environment : dict
            Unused (density is taken by the loader, gravity comes with ``hub``).
        """
        rotor, data = self.rotor, self.rotor.data
        nb, coords = data.n_blades, self.coordinates
        hub_vector = ca.vertcat(hub.velocity, hub.omega, hub.acceleration, hub.alpha,
                                hub.gravity)
        controls = ca.vertcat(*[actuators[a] for a in CONTROLS])
        lam = ca.vertcat(*[states[s] for s in self.inflow_states])
        force, moment, forcing = ca.SX.zeros(3), ca.SX.zeros(3), ca.SX.zeros(3)
        equations = []
        for b in range(1, nb + 1):
            q = ca.vertcat(*[states[f"{c}_{b}"] for c in coords])
            qd = ca.vertcat(*[states[f"{c}_dot_{b}"] for c in coords])
            qdd = ca.vertcat(*[rates[f"{c}_dot_{b}"] for c in coords])
            psi_b = psi + 2.0 * math.pi * (b - 1) / nb
            residual, f_b, m_b, c_b = rotor.blade_terms(q, qd, qdd, psi_b, controls,
                                                        hub_vector, lam)
            force += f_b
            moment += m_b
            forcing += c_b
            equations += [(f"{c}_dot_{b}", residual[k]) for k, c in enumerate(coords)]
        tip_speed = data.rotation_speed * data.radius
        lam_rate = ca.vertcat(*[rates[s] for s in self.inflow_states]) / data.rotation_speed
        inflow = pitt_peters.pitt_peters_residual(
            lam_rate, lam, forcing, hub.velocity[0] / tip_speed, hub.velocity[1] / tip_speed,
            -hub.velocity[2] / tip_speed, data.direction)
        equations += [(s, inflow[k]) for k, s in enumerate(self.inflow_states)]
        return force, moment, equations

    def inflow_velocity(self, states: dict, radius_ratio, cos_psi, sin_psi):
        """Induced inflow speed ``lambda(r, psi) Omega R`` down the shaft (m/s) at radius
        ratio ``r/R`` and azimuth given by its cosine and sine (Eqn. 2.132)."""
        lam = [states[s] for s in self.inflow_states]
        value = lam[0] + radius_ratio * (lam[1] * sin_psi + lam[2] * cos_psi)
        return value * self.rotation_speed * self.radius


def rotor_model_from_mapping(model: Any, spec, environment: dict | None = None) -> RotorAdapter:
    """A blade-element rotor body from the ``model:`` mapping of an aircraft file.

    Shape::

        model:
          type: blade_element
          file: ../rotors/articulated_demo.yaml   # rotor file (relative to the aircraft file)
          # rotor: {...}                          # or the rotor mapping inline
          direction: clockwise                    # override the file's (mirror-image rotors)
          n_harmonics: 2                          # trim harmonics (default: the rotor file's)
          initial_thrust_coefficient: 0.006

    The rotor file's density is replaced by the aircraft's ``environment.density`` (one
    atmosphere per model) and its ``gravity`` option is not used (gravity comes from the tree).

    Raises
    ------
    ConfigError
        Unknown type or field, a missing or unreadable rotor file, bad rotor data (located).
    """
    location = spec.location
    check_keys(model, MODEL_FIELDS, location)
    if model["type"] != "blade_element":
        raise ConfigError(f"unknown rotor model type {model['type']!r} (types: point_force, "
                          f"blade_element)", where(model, "type", location))
    if ("file" in model) == ("rotor" in model):
        raise ConfigError("a blade_element rotor needs exactly one of 'file' (a rotor YAML "
                          "file) or 'rotor' (the rotor data inline)", location)
    source = getattr(model, "source", None)
    base = Path(source).parent if source and not source.startswith("<") else Path.cwd()
    if "file" in model:
        name = as_text(model, "file", location)
        path = base / name
        if not path.is_file():
            raise ConfigError(f"rotor file {name!r} not found (looked for {path})",
                              where(model, "file", location))
        document = load_yaml(path)
        mapping = document.get("rotor", document) if isinstance(document, dict) else document
        base = path.parent
    else:
        mapping = model["rotor"]
    data, analysis = rotor_from_mapping(mapping, base=base)
    if environment is not None:
        data = replace(data, density=float(environment["density"]))
    if "direction" in model:
        direction = as_text(model, "direction", location, choices=("counterclockwise", "clockwise"))
        data = replace(data, direction=1 if direction == "counterclockwise" else -1)
    harmonics = as_integer(model, "n_harmonics", location, default=analysis["n_harmonics"], low=1,
                           high=MAX_HARMONICS)
    # a thrust coefficient is a fraction of rho A (Omega R)^2, well below 1 for any rotor; zero
    # would start the trim at the hover singularity of the inflow
    thrust = as_number(model, "initial_thrust_coefficient", location, default=0.006, low=0.0,
                       high=1.0, open_low=True)
    try:
        return RotorAdapter(Rotor(data), harmonics, thrust)
    except ModelError as exc:
        raise ConfigError(exc.message, location) from None


