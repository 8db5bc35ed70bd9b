"""Linearization by exact Jacobians, Fourier constant term, MBC and wing transform (Sec. 3.6).

Reading of the reference equations
----------------------------------
* Eqns. 3.87-3.91: ``E(psi) = df/dxdot``, ``F(psi) = -df/dx``, ``G(psi) = -df/du`` at the trim
  point, so that ``E dxdot = F dx + G du`` and ``A = E^-1 F``, ``B = E^-1 G``. The dissertation
  takes them by central differences; here they are CasADi Jacobians of the same residual
  (:class:`workbench.aircraft.jacobians.Jacobians`, the model's ``jacobians``).
* Sec. 3.6.2: ``C'(psi) = dy/dxdot``, ``C(psi) = dy/dx``, ``D(psi) = dy/du``.
* Eqns. 3.71-3.80 and 3.94-3.96 (multi-blade coordinates): ``x_R = T(psi) x_F``, so
  ``E (T x_F' + T' x_F) = F T x_F + G u`` and, at each azimuth,
  ``A_F = (E T)^-1 (F T - E T')``, ``B_F = (E T)^-1 G``. For a blade displacement/rate pair
  the transform is the block ``[[T, 0], [T', T]]`` (Eqns. 3.76-3.77: the rotating-frame rate
  of a blade is ``T xi_F' + T' xi_F``); the per-coordinate basis (collective, cyclic pairs,
  differential for even N, Eqn. 3.73 for four blades) is :mod:`workbench.aircraft.mbc`, the
  one the isolated rotor uses.
* Eqns. 3.98-3.101 (outputs): ``y = C' x_R' + C x_R + D u`` becomes
  ``y = (C' T) (A_F x_F + B_F u) + (C' T' + C T) x_F + D u``.
* Eqn. 3.92: the linear time-invariant model is the constant Fourier term, i.e. the mean
  over ``N_psi`` equally spaced azimuths (exact for harmonics below ``N_psi``); the largest
  deviation from the mean is kept as ``metadata["periodic_residue"]``.
* Eqn. 3.70 (wing transform): ``[x_l; x_r] = [[1, 1], [1, -1]] [x_s; x_a]`` for every pair of
  mirrored wing (or nacelle, or rotor) states; applied as a constant state transform
  ``x = P z``: ``A_z = P^-1 A P``, ``B_z = P^-1 B``, ``C_z = C P``.
"""
from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Sequence

import numpy as np

from workbench.aircraft.hub import RotorBody
from workbench.aircraft.mbc import mbc_coordinate_names, place_blade_transform
from workbench.errors import ModelError
from workbench.lti.linear_model import LinearModel


@dataclass(frozen=True)
class OperatingPoint:
    """A trim solution sampled over the azimuth: ``x(psi_j)``, ``xdot(psi_j)``, ``u``.

    Attributes
    ----------
    psi : ndarray (N_psi,)
        Azimuths, rad.
    x, xdot : ndarray (N_psi, n)
    u : ndarray (m,)
    condition : dict
        Flight condition (speed, climb, turn rate, ...), for metadata.
    """

    psi: np.ndarray
    x: np.ndarray
    xdot: np.ndarray
    u: np.ndarray
    condition: dict


def mbc_transform(aircraft, psi: float) -> tuple[np.ndarray, np.ndarray, list[str]]:
    """Multi-blade transform ``T(psi)``, its time derivative and the fixed-frame state names.

    Each rotor's blade coordinates use :func:`workbench.aircraft.mbc.mbc_matrices` at the
    azimuth of its blade 1 (clock ``psi`` plus phase) with its own speed ``Omega``: for a
    displacement/rate pair the block is ``[[T, 0], [Omega T1, T]]`` and its time derivative
    ``[[Omega T1, 0], [Omega^2 T2, Omega T1]]``. States that are not blade states map
    identically. Returns ``(T, T_dot, names)`` with ``x_rotating = T x_fixed``; fixed-frame
    names are ``<rotor>.<coordinate>_<0|1c|1s|..|d>`` and ``..._dot``.
    """
    states = list(aircraft.states)
    index = aircraft.state_index
    n = len(states)
    T, Td = np.eye(n), np.zeros((n, n))
    names = list(states)
    for rotor in aircraft.rotors():
        model = rotor.model
        blade_states = model.blade_states
        if not blade_states:
            continue
        nb, omega = int(model.n_blades), float(model.rotation_speed)
        coords = list(blade_states)
        # rotating order blade-major, as mbc_matrices expects
        disp = [index[f"{rotor.name}.{blade_states[c][b]}"] for b in range(nb) for c in coords]
        vel = [index[aircraft.velocity_of[states[i]]] for i in disp]
        place_blade_transform(T, Td, disp, vel, rotor.azimuth(psi), nb, omega)
        fixed = mbc_coordinate_names(coords, nb)
        for k, (i, j) in enumerate(zip(disp, vel)):
            names[i] = f"{rotor.name}.{fixed[k]}"
            names[j] = f"{rotor.name}.{fixed[k]}_dot"
    return T, Td, names


def mirror_pairs(aircraft) -> list[tuple[str, str, str, float]]:
    """Pairs ``(left state, right state, local name, sign)`` for the transform of Eqn. 3.70.

    Bodies declare their mirror partner with ``mirror_of`` (the right body names the left
    one); states pair by their local name. ``sign`` relates the two in a symmetric motion
    (``x_right = sign x_left``): +1 for wings and nacelles (mirrored frames), the rotor's
    :attr:`~workbench.aircraft.rotor_adapter.RotorAdapter.mirror_signs` for blade
    coordinates (a flap angle measured along the rotating frame's third axis flips).

    Raises
    ------
    ModelError
        Mirror-image rotors that cannot be (same direction, different blades, coupled modes).
    """
    pairs = []
    names = set(aircraft.states)
    for body in aircraft.bodies.values():
        partner = body.mirror_of
        if not partner or partner not in aircraft.bodies:
            continue
        right, left = body.name, partner
        signs = body.mirror_signs
        if isinstance(body, RotorBody):
            other = aircraft.bodies[left]
            if not isinstance(other, RotorBody):
                raise ModelError(f"rotor {right!r} names {left!r} as its mirror image, which is "
                                 f"not a rotor", body.spec.location)
            body.model.check_mirror_image(other.model, body.spec.location)
        for s in body.state_names:
            if not s.startswith(right + "."):
                continue
            local = s[len(right) + 1:]
            other = f"{left}.{local}"
            if other in names:
                pairs.append((other, s, local, float(signs.get(local, 1.0))))
    return pairs


def symmetric_transform(aircraft, names: Sequence[str]) -> tuple[np.ndarray, list[str]]:
    """Constant transform ``x = P z`` of Eqn. 3.70 and the new state names.

    For each mirrored pair, ``x_left = z_sym + z_antisym`` and
    ``x_right = sign (z_sym - z_antisym)``; ``names`` are the current names of the states
    (after the multi-blade transform), and a pair ``<left>.<base>`` / ``<right>.<base>``
    becomes ``<base>_sym_<family>`` / ``<base>_antisym_<family>``.
    """
    names = list(names)
    n = len(names)
    P = np.eye(n)
    index = aircraft.state_index
    for left, right, _, sign in mirror_pairs(aircraft):
        il, ir = index[left], index[right]
        P[il, il], P[il, ir] = 1.0, 1.0
        P[ir, il], P[ir, ir] = sign, -sign
        body = right.split(".", 1)[0]
        base = names[ir].split(".", 1)[1] if "." in names[ir] else names[ir]
        names[il] = f"{base}_sym_{_family(body)}"
        names[ir] = f"{base}_antisym_{_family(body)}"
    return P, names


def _family(body_name: str) -> str:
    for suffix in ("_right", "_left", "_r", "_l"):
        if body_name.endswith(suffix):
            return body_name[: -len(suffix)]
    return body_name


@dataclass(frozen=True)
class AzimuthModels:
    """State-space matrices at each azimuth of an operating point (before averaging).

    Attributes
    ----------
    A, B, C, D : ndarray, shape (N_psi, ., .)
        In the transformed coordinates ``x = T(psi) z`` (Eqns. 3.94-3.101).
    A_rotating : ndarray, shape (N_psi, n, n) or None
        ``E^-1 F`` in the model's own coordinates, when asked for.
    """

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    A_rotating: np.ndarray | None = None

    def mean(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """The constant Fourier terms ``(A, B, C, D)`` (Eqn. 3.92)."""
        return tuple(np.mean(M, axis=0) for M in (self.A, self.B, self.C, self.D))

    def periodic_residue(self) -> float:
        """Largest deviation of ``A`` or ``B`` from its azimuth mean (0 for one azimuth)."""
        return max(float(np.max(np.abs(M - np.mean(Ms, axis=0)))) if len(Ms) > 1 else 0.0
                   for Ms in (self.A, self.B) for M in Ms)


def azimuth_models(linearization, point: OperatingPoint, transform, location: str,
                   rotating: bool = False) -> AzimuthModels:
    """Exact linear models at every azimuth of ``point`` in the coordinates ``x = T(psi) z``.

    With ``E, F, G, C', C, D`` of ``linearization`` (a model's
    :attr:`~workbench.aircraft.jacobians.Jacobians.linearization`) at each azimuth:
    ``A_z = (E T)^-1 (F T - E T_dot)``, ``B_z = (E T)^-1 G``, ``C_z = C' T A_z + C' T_dot + C T``,
    ``D_z = C' T B_z + D`` (module docstring). The aircraft and the isolated rotor both
    linearize through here.

    Parameters
    ----------
    linearization : casadi.Function
        ``(xdot, x, u, psi) -> (E, F, G, C', C, D)``.
    point : OperatingPoint
    transform : callable
        ``psi -> (T, T_dot)`` (identity and zeros for the model's own coordinates).
    location : str
        Where the model comes from, for messages.
    rotating : bool
        Also keep ``A = E^-1 F`` untransformed.

    Raises
    ------
    ModelError
        A singular mass matrix ``E`` at some azimuth.
    """
    As, Bs, Cs, Ds, Rs = [], [], [], [], []
    for j, psi in enumerate(point.psi):
        E, F, G, Cp, C, D = (np.array(m) for m in linearization(point.xdot[j], point.x[j],
                                                                point.u, psi))
        T, Td = transform(psi)
        ET = E @ T
        try:
            lu = np.linalg.solve(ET, np.hstack([F @ T - E @ Td, G]))
        except np.linalg.LinAlgError:
            raise ModelError(f"the mass matrix E is singular at psi = {np.rad2deg(psi):.1f} "
                             f"deg; some state has no derivative in its equation",
                             location) from None
        if np.linalg.cond(ET) > 1e14:
            raise ModelError(f"the mass matrix E is singular at psi = {np.rad2deg(psi):.1f} deg",
                             location)
        n = ET.shape[0]
        A, B = lu[:, :n], lu[:, n:]
        As.append(A)
        Bs.append(B)
        Cs.append(Cp @ T @ A + Cp @ Td + C @ T)
        Ds.append(Cp @ T @ B + D)
        if rotating:
            Rs.append(np.linalg.solve(E, F))
    return AzimuthModels(np.array(As), np.array(Bs), np.array(Cs), np.array(Ds),
                         np.array(Rs) if rotating else None)


def linearize(aircraft, point: OperatingPoint, mbc: bool = True, symmetric: bool = True,
              reduce: Sequence[str] | None = None, name: str | None = None) -> LinearModel:
    """The linear time-invariant model about a trim point (Sec. 3.6).

    Parameters
    ----------
    aircraft : Aircraft
    point : OperatingPoint
        Trim solution at ``N_psi`` azimuths.
    mbc : bool
        Apply the multi-blade transform before averaging (Eqns. 3.94-3.101).
    symmetric : bool
        Apply the symmetric/antisymmetric transform of mirrored bodies (Eqn. 3.70).
    reduce : sequence of str, optional
        State-name prefixes or substrings of groups to eliminate quasi-statically
        (Sec. 4.2.3), e.g. ``["inflow"]`` or a rotor name.
    name : str, optional

    Returns
    -------
    LinearModel
        States, inputs and outputs named; ``metadata`` holds the condition, the trim inputs,
        ``periodic_residue`` and the build time.

    Raises
    ------
    ModelError
        A singular mass matrix ``E`` at some azimuth.
    """
    started = time.perf_counter()
    n = len(aircraft.states)
    if mbc:
        transform = lambda psi: mbc_transform(aircraft, psi)[:2]
        fixed_names = mbc_transform(aircraft, 0.0)[2]
    else:
        transform = lambda psi: (np.eye(n), np.zeros((n, n)))
        fixed_names = list(aircraft.states)
    models = azimuth_models(aircraft.jacobians.linearization, point, transform,
                            aircraft.source)
    A, B, C, D = models.mean()
    residue = models.periodic_residue()
    states = list(fixed_names)
    if symmetric:
        P, states = symmetric_transform(aircraft, states)
        Pi = np.linalg.inv(P)
        A, B, C = Pi @ A @ P, Pi @ B, C @ P
    metadata = {"source": aircraft.source, "condition": dict(point.condition),
                "trim_inputs": dict(zip(aircraft.inputs, map(float, point.u))),
                "n_psi": int(len(point.psi)), "periodic_residue": residue,
                "mbc": bool(mbc), "symmetric_transform": bool(symmetric),
                "seconds": time.perf_counter() - started,
                "units": dict(aircraft.units)}
    model = LinearModel(A, B, C, D, states=states, inputs=aircraft.inputs,
                        outputs=aircraft.outputs, name=name or aircraft.name, metadata=metadata)
    if reduce:
        chosen = [s for s in model.states if any(g in s for g in reduce)]
        if not chosen:
            raise ModelError(f"no states match the reduction groups {', '.join(reduce)}",
                             aircraft.source)
        model = model.quasi_static(chosen)
    return model
