"""Multi-blade coordinate transform (dissertation Sec. 3.5.2, Eqns. 3.71-3.80).

For ``N_b`` blades at azimuths ``psi_b = psi + 2 pi (b - 1) / N_b`` (b = 1..N_b) a blade
coordinate ``q_b`` is written in fixed-frame coordinates as

    q_b = q_0 + sum_n (q_nc cos n psi_b + q_ns sin n psi_b) [+ q_d (-1)^b for even N_b]

with ``n = 1 .. (N_b - 1) // 2`` (cyclic pairs) and the differential (reactionless) coordinate
for even ``N_b``. For four blades this is Eqn. 3.73 row by row (``1, cos psi_b, sin psi_b,
(-1)^b``); its inverse (Eqn. 3.78) is ``1/N_b`` for the collective and differential rows and
``2/N_b cos`` / ``2/N_b sin`` for the cyclic rows. The rates follow from ``dT/dpsi`` and
``d2T/dpsi2`` (Eqns. 3.74-3.75 with Omega constant, so the ``Omega_dot`` terms vanish).
"""
from __future__ import annotations

import math
from typing import Sequence

import numpy as np


def mbc_labels(n_blades: int) -> list[str]:
    """Fixed-frame coordinate suffixes: ``["0", "1c", "1s", ..., "d"]`` (``N_b`` of them)."""
    labels = ["0"]
    for n in range(1, (n_blades - 1) // 2 + 1):
        labels += [f"{n}c", f"{n}s"]
    if n_blades % 2 == 0 and n_blades > 1:
        labels.append("d")
    return labels


def mbc_coordinate_names(coordinates: Sequence[str], n_blades: int) -> list[str]:
    """Names ``<coord>_<label>`` ordered like :func:`mbc_matrices` columns (label-major)."""
    return [f"{c}_{lbl}" for lbl in mbc_labels(n_blades) for c in coordinates]


def blade_basis(psi: float, n_blades: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``T_D`` for one coordinate (rows: blades, columns: fixed-frame coordinates) and its first
    and second derivatives with respect to ``psi`` (rad)."""
    labels = mbc_labels(n_blades)
    t, t1, t2 = (np.zeros((n_blades, n_blades)) for _ in range(3))
    for b in range(n_blades):
        psi_b = psi + 2.0 * math.pi * b / n_blades
        for j, label in enumerate(labels):
            if label == "0":
                t[b, j] = 1.0
            elif label == "d":
                t[b, j] = (-1.0) ** (b + 1)
            else:
                n = int(label[:-1])
                c, s = math.cos(n * psi_b), math.sin(n * psi_b)
                if label.endswith("c"):
                    t[b, j], t1[b, j], t2[b, j] = c, -n * s, -n * n * c
                else:
                    t[b, j], t1[b, j], t2[b, j] = s, n * c, -n * n * s
    return t, t1, t2


def mbc_matrices(psi: float, n_blades: int, n_coordinates: int = 1
                 ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``T``, ``dT/dpsi``, ``d2T/dpsi2`` for ``n_coordinates`` per blade.

    Rotating-frame order is blade-major (``q_{k,b}`` at ``b * n_coordinates + k``), fixed-frame
    order label-major (``q_{k,label}`` at ``j * n_coordinates + k``), so each mode is transformed
    independently as Sec. 3.5.2 prescribes.

    Returns
    -------
    T, T1, T2 : ndarray, shape (N_b n, N_b n)
        ``q_R = T q_F``; multiply ``T1`` by Omega (and ``T2`` by Omega^2) for time derivatives.
    """
    base = blade_basis(psi, n_blades)
    eye = np.eye(n_coordinates)
    return tuple(np.kron(m, eye) for m in base)


def mbc_inverse(psi: float, n_blades: int, n_coordinates: int = 1) -> np.ndarray:
    """Closed-form inverse of ``T`` (Eqn. 3.78): ``1/N_b`` (collective, differential) and
    ``2/N_b`` (cyclic) times the transposed basis."""
    t, _, _ = blade_basis(psi, n_blades)
    scale = np.array([1.0 if lbl in ("0", "d") else 2.0 for lbl in mbc_labels(n_blades)])
    inverse = (scale[:, None] * t.T) / n_blades
    return np.kron(inverse, np.eye(n_coordinates))


def place_blade_transform(T: np.ndarray, T_dot: np.ndarray, displacements: Sequence[int],
                          rates: Sequence[int], psi: float, n_blades: int, omega: float) -> None:
    """Write one rotor's blocks into a full-state transform ``x_R = T x_F`` and its time
    derivative (in place).

    For a blade displacement/rate pair the block is ``[[T_D, 0], [Omega T_1, T_D]]`` (the
    rotating-frame rate of a blade is ``T_D xi_F' + T_D' xi_F``, Eqns. 3.76-3.77) and its time
    derivative ``[[Omega T_1, 0], [Omega^2 T_2, Omega T_1]]``, with
    ``T_D, T_1, T_2 = mbc_matrices(psi, n_blades, n_coordinates)``.

    Parameters
    ----------
    T, T_dot : ndarray, shape (n, n)
        Full-state matrices (identity and zero outside the rotors' blocks).
    displacements, rates : sequence of int
        State indices of the blade displacements in blade-major order (``q_{k,b}`` at
        ``b * n_coordinates + k``) and of their rates, in the same order.
    psi : float
        Azimuth of blade 1, rad.
    n_blades : int
    omega : float
        Rotation speed, rad/s.
    """
    t, t1, t2 = mbc_matrices(psi, n_blades, len(displacements) // n_blades)
    D, V = np.ix_(displacements, displacements), np.ix_(rates, displacements)
    T[D], T[np.ix_(rates, rates)], T[V] = t, t, omega * t1
    T_dot[D], T_dot[np.ix_(rates, rates)], T_dot[V] = omega * t1, omega * t1, omega**2 * t2
