"""In-vacuo modes of a beam (dissertation Sec. 3.2, Eqn. 3.2): the eigen-solution of the
:class:`~workbench.aircraft.beam.Beam`'s exact-AD mass and stiffness matrices under a boundary
condition, with each mode labelled by its dominant motion.

A stiffness matrix symmetric to 1e-9 (relative) is solved with the symmetric-definite solver
(shapes mass-normalised by it); otherwise the general solver is used and the shapes are
mass-normalised afterwards. A boundary condition removes the DOFs of one node
(:func:`constrained_dofs`).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
import scipy.linalg

from workbench.errors import ConfigError, ModelError

if TYPE_CHECKING:
    from workbench.aircraft.beam import Beam

#: Boundary conditions :func:`constrained_dofs` knows.
BOUNDARIES = ("cantilever", "pinned", "free")


@dataclass(frozen=True)
class BeamModes:
    """In-vacuo modes of a beam.

    Attributes
    ----------
    frequencies : ndarray
        Natural frequencies, rad/s, ascending (a negative value marks a divergent mode,
        ``-sqrt(|lambda|)``).
    shapes : ndarray, shape (n_dof, n_modes)
        Mass-normalised mode shapes over all ``6 N + 5`` nodal DOFs (zero at constrained DOFs).
    labels : tuple of str
        Dominant motion of each mode: ``"flap"``, ``"lag"`` or ``"torsion"`` (or ``"rigid"``
        for a zero-frequency mode of a pinned or free beam, with its motion in brackets).
    fractions : ndarray, shape (n_modes, 3)
        Share of each mode's kinetic energy in flap, lag and torsion DOFs.
    rotation_speed : float
        Rotation speed the modes were computed at, rad/s.
    boundary : str
        Boundary condition used.
    node : int
        Node the boundary condition was applied at.
    """

    frequencies: np.ndarray
    shapes: np.ndarray
    labels: tuple[str, ...]
    fractions: np.ndarray
    rotation_speed: float
    boundary: str
    node: int

    def __len__(self) -> int:
        return len(self.frequencies)


def constrained_dofs(beam: "Beam", boundary: str = "cantilever", node: int | None = None
                     ) -> np.ndarray:
    """Global DOFs of a beam removed by a boundary condition.

    ``"cantilever"`` clamps all five DOFs of ``node``; ``"pinned"`` fixes its displacements
    ``v, w`` and twist ``phi`` but leaves both slopes free (the nacelle's rigid rotation,
    Sec. 2.5.11.2, 3.2.1); ``"free"`` constrains nothing.

    Parameters
    ----------
    beam : Beam
    boundary : {"cantilever", "pinned", "free"}
    node : int, optional
        Node of the boundary condition; default the beam's connection node.

    Returns
    -------
    ndarray of int
        Indices into the ``6 N + 5`` nodal DOFs.

    Raises
    ------
    ModelError
        An unknown boundary or a node that does not exist.
    """
    if boundary not in BOUNDARIES:
        raise ModelError(f"unknown boundary {boundary!r} (known: {', '.join(BOUNDARIES)})",
                         f"{beam.name}: boundary")
    node = beam.connection_node if node is None else beam.check_node(node, "node")
    base = 6 * node
    if boundary == "cantilever":
        return base + np.arange(5)
    if boundary == "pinned":
        return base + np.array([0, 2, 4])
    return np.array([], dtype=int)


def beam_modes(beam: "Beam", rotation_speed: float = 0.0, boundary: str = "cantilever",
               n_modes: int = 6, node: int | None = None, pitch: float = 0.0) -> BeamModes:
    """In-vacuo modes: ``(K - omega^2 M) v = 0`` on the unconstrained DOFs (Eqn. 3.2).

    Parameters
    ----------
    beam : Beam
    rotation_speed : float
        Rotation speed, rad/s (centrifugal stiffening and softening enter ``K``).
    boundary : {"cantilever", "pinned", "free"}
        Boundary condition at ``node`` (see :func:`constrained_dofs`).
    n_modes : int
        Number of lowest modes returned.
    node : int, optional
        Node of the boundary condition; default the connection node.
    pitch : float
        Pitch angle theta_G, rad.

    Returns
    -------
    BeamModes
        Frequencies in rad/s, mass-normalised shapes and dominant-motion labels.

    Raises
    ------
    ConfigError
        The matrices overflow (section properties outside any physical range).
    ModelError
        An unknown boundary, a node that does not exist, ``n_modes`` out of range.
    """
    mass, _, stiffness = beam.linear_matrices(rotation_speed=rotation_speed, pitch=pitch)
    if not (np.all(np.isfinite(mass)) and np.all(np.isfinite(stiffness))):
        # section properties far beyond any real beam (1e308 N m^2) overflow the matrices
        raise ConfigError("the beam's mass or stiffness matrix overflows: section properties "
                          "or station spacing are outside any physical range",
                          beam.data.locate("stations", None) if beam.data.locate else
                          f"{beam.data.source}: field stations")
    fixed = constrained_dofs(beam, boundary, node)
    free = np.setdiff1d(np.arange(beam.n_dof), fixed)
    if not 1 <= n_modes <= free.size:
        raise ModelError(f"n_modes must be 1..{free.size}, got {n_modes}",
                         f"{beam.name}: n_modes")
    m_ff, k_ff = mass[np.ix_(free, free)], stiffness[np.ix_(free, free)]
    asym = np.abs(k_ff - k_ff.T).max() / max(np.abs(k_ff).max(), 1e-300)
    if asym < 1e-9:
        eigenvalues, vectors = scipy.linalg.eigh(0.5 * (k_ff + k_ff.T), m_ff,
                                                 subset_by_index=(0, n_modes - 1))
    else:
        eigenvalues, vectors = scipy.linalg.eig(k_ff, m_ff)
        order = np.argsort(eigenvalues.real)[:n_modes]
        eigenvalues, vectors = eigenvalues.real[order], vectors.real[:, order]
        vectors /= np.sqrt(np.einsum("ij,ik,kj->j", vectors, m_ff, vectors))
    shapes = np.zeros((beam.n_dof, n_modes))
    shapes[free] = vectors
    frequencies = np.sign(eigenvalues) * np.sqrt(np.abs(eigenvalues))
    fractions = motion_fractions(mass, shapes)
    scale = np.sqrt(max(eigenvalues.max(), 0.0)) if eigenvalues.size else 0.0
    labels = []
    for freq, frac in zip(frequencies, fractions):
        motion = ("flap", "lag", "torsion")[int(np.argmax(frac))]
        labels.append(f"rigid ({motion})" if abs(freq) <= 1e-6 * max(scale, 1.0) else motion)
    return BeamModes(frequencies, shapes, tuple(labels), fractions, float(rotation_speed),
                     boundary, beam.connection_node if node is None else int(node))


def motion_fractions(mass: np.ndarray, shapes: np.ndarray) -> np.ndarray:
    """Kinetic-energy share of flap (w, w_x), lag (v, v_x) and torsion DOFs of each mode.

    Parameters
    ----------
    mass : ndarray, shape (n_dof, n_dof)
        Nodal mass matrix (kg, kg m, kg m^2) of a beam's ``6 N + 5`` DOFs.
    shapes : ndarray, shape (n_dof, n_modes)
        Mode shapes.

    Returns
    -------
    ndarray, shape (n_modes, 3)
        Fractions (dimensionless, each row sums to 1) in flap, lag and torsion.
    """
    n_dof = mass.shape[0]
    kind = np.empty(n_dof, dtype=int)
    for i in range(n_dof):
        local = i % 6
        kind[i] = 2 if local in (4, 5) else (0 if local in (2, 3) else 1)
    fractions = np.zeros((shapes.shape[1], 3))
    for k in range(3):
        sel = kind == k
        block = mass[np.ix_(sel, sel)]
        fractions[:, k] = np.einsum("ij,ik,kj->j", shapes[sel], block, shapes[sel])
    fractions = np.abs(fractions)
    return fractions / np.maximum(fractions.sum(axis=1, keepdims=True), 1e-300)
