"""The contract between the control architecture and the specification library.

The architecture (``workbench.control.architecture``) evaluates, at one gain vector, every path a
specification looks at and returns them through an object satisfying :class:`Analysis`. The
specification library (``workbench.specs``) reads only this interface, so a spec core can be
tested on a hand-made analysis and the architecture on python-control, independently.

Derivatives are with respect to the *free* gain vector, in the order of ``Analysis.gain_names``.
A response's ``gradient[k, j]`` is ``d value[k] / d gain_j`` (complex, exact).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol, Sequence, runtime_checkable

import numpy as np

#: Path kinds an architecture provides (per axis unless noted):
#: ``broken``             loop transfer L at the axis' actuator, all other loops closed; negative
#:                        feedback convention, closed loop 1/(1+L);
#: ``broken_nostruct``    the same with every structural feedback path cut;
#: ``command``            stick -> controlled response (e.g. phi/dlat, rad/in);
#: ``command_model``      the command model with its equivalent delay (same units);
#: ``disturbance``        output disturbance -> response (sensitivity), 1 at high frequency;
#: ``turbulence_strain``  CETI turbulence -> wing-root strain (``axis`` names the strain output);
#: ``turbulence_actuator`` CETI turbulence -> actuator position of the axis;
#: ``actuator_command``   stick -> actuator position of the axis (for OLOP / actuator RMS).
PATH_KINDS = ("broken", "broken_nostruct", "command", "command_model", "disturbance",
              "turbulence_strain", "turbulence_actuator", "actuator_command")


@dataclass(frozen=True)
class Response:
    """A SISO frequency response and, optionally, its exact derivative with respect to the gains.

    Attributes
    ----------
    w : ndarray, shape (nw,)
        Frequencies, rad/s.
    value : ndarray, complex, shape (nw,)
        The response (units of the path: output per input).
    gradient : ndarray, complex, shape (nw, n_gains), or None
        ``d value / d gains`` when requested.
    name : str
        Human-readable path name (``"broken roll"``).
    d_w : ndarray, complex, shape (nw,), or None
        ``d value / d w`` (per rad/s) when requested from an analysis that offers it
        (``frequency_derivatives``).
    """

    w: np.ndarray
    value: np.ndarray
    gradient: np.ndarray | None = None
    name: str = ""
    d_w: np.ndarray | None = None


@runtime_checkable
class Analysis(Protocol):
    """What a specification may ask of a design evaluated at one gain vector."""

    #: Names of the free gains, the order of every gradient.
    gain_names: Sequence[str]
    #: Values of the free gains at which this analysis was made.
    gains: np.ndarray

    def with_gains(self, gains: np.ndarray) -> "Analysis":
        """The same design evaluated at other free-gain values (for an explicit finite-difference
        fallback of a spec that cannot differentiate, and for line searches)."""

    def response(self, kind: str, axis: str, w: np.ndarray, gradient: bool = False) -> Response:
        """The SISO path ``kind`` of ``axis`` at frequencies ``w`` (rad/s).

        Raises ``workbench.ArchitectureError`` for a path the design does not have. An analysis
        whose ``frequency_derivatives`` attribute is True also accepts
        ``frequency_derivative=True`` (then ``Response.d_w`` is the exact ``d value / d w``), and
        one with a ``responses(requests)`` method answers many ``(kind, axis, w, gradient[,
        frequency_derivative])`` requests at once (:mod:`workbench.specs.lockstep` batches
        the specs' requests through it).
        """

    def closed_loop_matrix(self, gradient: bool = False) -> tuple[np.ndarray, np.ndarray | None]:
        """Closed-loop state matrix ``A_cl`` (n x n) and, if asked, ``d A_cl / d gains``
        with shape (n_gains, n, n)."""

    def axes(self) -> Sequence[str]:
        """Names of the design's axes (``"roll"``, ``"yaw"``, ``"heave"``, ...)."""


def eigenvalue_gradients(A: np.ndarray, dA: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Eigenvalues of ``A`` and their exact first derivatives from ``dA`` (simple eigenvalues).

    ``d lambda_i / d g_j = (w_i^H dA_j v_i) / (w_i^H v_i)`` with ``v_i``, ``w_i`` the right and
    left eigenvectors. For a repeated (defective or derogatory) eigenvalue the derivative is not
    defined; such entries are returned but should not be trusted (check the separation).

    Parameters
    ----------
    A : ndarray, shape (n, n)
        Closed-loop state matrix (1/s).
    dA : ndarray, shape (n_gains, n, n)
        ``d A / d gains``, as from ``Analysis.closed_loop_matrix(gradient=True)``.

    Returns
    -------
    lam : ndarray, complex, shape (n,)
        Eigenvalues, rad/s.
    dlam : ndarray, complex, shape (n_gains, n)
        Their derivatives.
    """
    import scipy.linalg as sla

    lam, W, V = sla.eig(A, left=True, right=True)
    scale = np.einsum("ij,ij->j", W.conj(), V)
    dlam = np.einsum("ij,gik,kj->gj", W.conj(), np.asarray(dA), V, optimize=True) / scale[None, :]
    return lam, dlam
