"""Blade symmetry of a trim: which rotors trim on blade 1, and which azimuths repeat.

Blade 1 only (Sec. 3.4.2): in a trim every body state but the blades' is constant, so
identical, equally spaced blades follow one periodic motion shifted by their spacing,
``x_b(psi) = x_1(psi + 2 pi (b - 1)/N_b)``. Blade 1's harmonics are the unknowns; blade b's
coordinates, rates and accelerations are blade 1's series evaluated at the shifted azimuth, so
the rigid, wing, nacelle and inflow averages see every blade's motion. Blade b's equation is
then blade 1's shifted in time, ``E_b(psi) = E_1(psi + 2 pi (b - 1)/N_b)``, and with ``N_b``
dividing ``N_psi`` its discrete harmonics are blade 1's rotated by ``k 2 pi (b - 1)/N_b``: they
vanish with blade 1's, the balance of blades 2..N_b is redundant and is dropped. The trim is
the every-blade trim (``blades="all"``), not an approximation of it. The premise is checked on
the residual, not assumed: relabelling a rotor's blades by one (``x[p]``) and advancing its
clock by ``2 pi / N_b`` must permute its blade equations the same way at two random points
(:func:`equivariant`). A rotor that fails (a dissimilar blade, a per-blade state the rotor does
not list in ``blade_states``, a blade coupled to another rotor), or whose ``N_b`` does not
divide ``N_psi``, keeps every blade's harmonics and balance (``blades="auto"``).

Azimuth symmetry: when every rotor is trimmed on blade 1 and the whole residual passes the same
check for a common shift ``2 pi / G`` (``G`` the greatest common divisor of the blade counts,
dividing ``N_psi``), the states at ``psi_j + 2 pi k / G`` are those at ``psi_j`` with the blades
relabelled, so the aircraft residual and its Jacobian are evaluated at the first ``N_psi / G``
azimuths only and permuted to the others (``f_x(psi_j + 2 pi k / G) = f_x(psi_j)[p_k][:, p_k]``).
"""
from __future__ import annotations

import numpy as np

from workbench.errors import TrimError


def blade_one_followers(aircraft, harmonics: dict, n_psi: int, required: bool
                        ) -> tuple[dict, tuple[str, ...]]:
    """The rotors trimmed on blade 1 and the blade states that follow blade 1's.

    Parameters
    ----------
    aircraft : Aircraft
    harmonics : dict
        Harmonic trim unknowns: displacement state -> ``N_h``.
    n_psi : int
        Azimuths of the harmonic balance.
    required : bool
        Raise instead of keeping every blade of a rotor that cannot follow blade 1
        (``blades="one"``).

    Returns
    -------
    followers : dict
        Displacement state of blade ``b > 1`` -> ``(blade 1's state, 2 pi (b - 1) / N_b)``.
    blade_one : tuple of str
        Rotor bodies trimmed on blade 1.

    Raises
    ------
    TrimError
        ``required`` and a rotor that does not turn, whose blade coordinates are not harmonic
        unknowns, whose ``N_b`` does not divide ``N_psi`` or whose blades differ.
    """
    followers, blade_one = {}, ()
    rng = np.random.default_rng(1)
    for body in aircraft.rotors():
        model = body.model
        nb = int(model.n_blades)
        blade_states = model.blade_states
        if nb < 2 or not blade_states:
            continue
        local = [f"{body.name}.{d}" for dlist in blade_states.values() for d in dlist]
        reason = None
        if model.rotation_speed <= 0.0:
            reason = "it does not turn"
        elif any(s not in harmonics for s in local):
            reason = "a blade coordinate is not a harmonic trim unknown"
        elif n_psi % nb:
            reason = f"N_psi = {n_psi} is not a multiple of its {nb} blades"
        elif not equivariant(aircraft, cyclic_permutation(aircraft, {body: 1}),
                             {body.clock: 2 * np.pi / nb}, blade_rows(aircraft, body), rng):
            reason = "its blades are not identical (the blade equations do not follow " \
                     "a shift of one blade spacing)"
        if reason is not None:
            if required:
                raise TrimError(f"rotor {body.name!r} cannot be trimmed on blade 1: "
                                f"{reason}; use blades='all'", aircraft.source)
            continue
        for dlist in blade_states.values():
            lead = f"{body.name}.{dlist[0]}"
            for b in range(1, nb):
                followers[f"{body.name}.{dlist[b]}"] = (lead, 2 * np.pi * b / nb)
        blade_one += (body.name,)
    return followers, blade_one


def azimuth_symmetry(aircraft, blade_one: tuple[str, ...], n_psi: int) -> list[np.ndarray]:
    """State permutations ``p_k`` with ``x(psi_j + 2 pi k / G) = x(psi_j)[p_k]``.

    When every rotor with blades is trimmed on blade 1 (``blade_one``) and the whole residual
    is equivariant under a shift of all clocks by ``2 pi / G`` (``G`` the greatest common
    divisor of the blade counts, dividing ``n_psi``) with each rotor's blades relabelled by
    ``N_b / G``, the residual at ``psi_j + 2 pi k / G`` is the permuted residual at ``psi_j``;
    otherwise ``[identity]`` (every azimuth evaluated).
    """
    identity = [np.arange(len(aircraft.states))]
    bladed = [b for b in aircraft.rotors() if int(b.model.n_blades) > 1 and b.model.blade_states]
    if not bladed or any(b.name not in blade_one for b in bladed):
        return identity
    group = int(np.gcd.reduce([int(b.model.n_blades) for b in bladed]))
    if group < 2 or n_psi % group:
        return identity
    perm = cyclic_permutation(aircraft, {b: int(b.model.n_blades) // group for b in bladed})
    shifts = {k: 2 * np.pi / group for k in range(aircraft.psi.numel())}
    if not equivariant(aircraft, perm, shifts, np.arange(len(aircraft.states)),
                       np.random.default_rng(2)):
        return identity
    steps = identity
    for _ in range(group - 1):
        steps.append(steps[-1][perm])
    return steps


def cyclic_permutation(aircraft, shifts: dict) -> np.ndarray:
    """State index permutation ``p`` relabelling each rotor's blades: ``x[p]`` has blade b's
    coordinates and rates where ``x`` has blade ``b + shifts[rotor]``'s (cyclically).

    Parameters
    ----------
    aircraft : Aircraft
    shifts : dict
        Rotor body -> number of blades to relabel by.
    """
    index, velocity = aircraft.state_index, aircraft.velocity_of
    perm = np.arange(len(aircraft.states))
    for body, k in shifts.items():
        nb = int(body.model.n_blades)
        for dlist in body.model.blade_states.values():
            for b in range(nb):
                dst, src = f"{body.name}.{dlist[b]}", f"{body.name}.{dlist[(b + k) % nb]}"
                perm[index[dst]] = index[src]
                if dst in velocity:
                    perm[index[velocity[dst]]] = index[velocity[src]]
    return perm


def blade_rows(aircraft, body) -> np.ndarray:
    """Indices of a rotor body's blade equations (displacement and rate rows) in the
    aircraft residual."""
    index, velocity = aircraft.state_index, aircraft.velocity_of
    rows = []
    for dlist in body.model.blade_states.values():
        for d in dlist:
            name = f"{body.name}.{d}"
            rows += [index[name]] + ([index[velocity[name]]] if name in velocity else [])
    return np.array(rows, int)


def equivariant(aircraft, perm: np.ndarray, shifts: dict, rows: np.ndarray, rng) -> bool:
    """Whether ``f(xdot[p], x[p], u, psi + shift)[rows] = f(xdot, x, u, psi)[p][rows]`` at two
    generic points (``shifts``: clock index -> azimuth shift, rad).

    This is the blade symmetry the blade-1 trim rests on (module docstring): identical blades
    at equal spacing, each seeing the same hub, inflow and controls. Dissimilar blades, a
    per-blade state outside ``blade_states`` or a blade coupled to another rotor fail it.

    Parameters
    ----------
    aircraft : Aircraft
    perm : ndarray of int
        State permutation (:func:`cyclic_permutation`).
    shifts : dict
        Clock index -> azimuth shift, rad.
    rows : ndarray of int
        Residual rows compared.
    rng : numpy.random.Generator
        Source of the generic points.
    """
    n, m, n_clock = len(aircraft.states), len(aircraft.inputs), aircraft.psi.numel()
    shift = np.array([shifts.get(k, 0.0) for k in range(n_clock)])
    for _ in range(2):
        x = 0.05 + 0.02 * rng.standard_normal(n)
        xd = 0.02 * rng.standard_normal(n)
        u = 0.1 * rng.standard_normal(m)
        psi = rng.uniform(0.0, 2 * np.pi, n_clock)
        base = np.array(aircraft.residual(xd, x, u, psi)).ravel()
        moved = np.array(aircraft.residual(xd[perm], x[perm], u, psi + shift)).ravel()
        want, got = base[perm][rows], moved[rows]
        size = max(1.0, float(np.max(np.abs(want), initial=0.0)))
        if not np.allclose(got, want, rtol=1e-9, atol=1e-11 * size, equal_nan=True):
            return False
    return True
