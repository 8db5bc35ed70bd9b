"""One beam finite element (dissertation Sec. 2.5.5): its shape functions, quadrature and the
section quantities every beam computation shares.

The element has 11 DOFs in the order of Eqn. 2.72, ``(v0, v0x, w0, w0x, phi0, phim, v1, v1x,
w1, w1x, phi1)``: at each end node the lag and flap displacements and slopes and the twist, and
one mid-element torsion node (Fig. 2.9). :class:`~workbench.aircraft.beam.Beam` assembles the
elements; its outputs (:mod:`workbench.aircraft.beam_outputs`) and the rotor and wing bodies
interpolate the section state with the same functions.

Reading of the reference equations
----------------------------------
* Eqn. 2.67 (Hermite cubics, ``eta`` in [0, 1], element length ``l``):
  ``H = [1 - 3 eta^2 + 2 eta^3, l (eta - 2 eta^2 + eta^3), 3 eta^2 - 2 eta^3, l (eta^3 - eta^2)]``
  for ``(u_0, u_0x, u_1, u_1x)``. Eqn. 2.68 (quadratic torsion):
  ``H_phi = [1 - 3 eta + 2 eta^2, 4 eta - 4 eta^2, 2 eta^2 - eta]`` for ``(phi_0, phi_m, phi_1)``.
* Table 2.1: 8-point Gauss-Legendre rule on (-1, 1), mapped to each element (Eqns. 2.74, 2.76).
* Eqns. 2.78-2.80 (inertia of a section or a lumped body): the integrand of the inertial
  virtual work is quadratic in the offset of a mass point from the elastic axis, so a few
  sample points reproducing the body's mass, first and second moments integrate it exactly
  (:func:`sample_points`); this is Eqns. 2.79-2.80 with radii of gyration.
* Eqns. 2.81-2.84 and 3.9-3.14 (section curvatures, :func:`section_curvatures`): in the pitched
  principal axes ``k_f = w_xx cos theta - v_xx sin theta``, ``k_l = v_xx cos theta + w_xx sin
  theta``, and the Hodges-Dowell twist rate ``tau = phi_x + v_xx w_x`` (Eqn. 2.84:
  ``M_t1 = GJ (phi_x + v_xx w_x)``).
"""
from __future__ import annotations

import numpy as np

#: Gauss-Legendre points and weights mapped to (0, 1) (Table 2.1 on (-1, 1)).
_GL_X, _GL_W = np.polynomial.legendre.leggauss(8)
GAUSS_POINTS = 0.5 * (_GL_X + 1.0)
GAUSS_WEIGHTS = 0.5 * _GL_W

# Element DOF order: (v0, v0x, w0, w0x, phi0, phim, v1, v1x, w1, w1x, phi1).
_V = (0, 1, 6, 7)
_W = (2, 3, 8, 9)
_PHI = (4, 5, 10)


def hermite(eta: float, length: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Hermite cubic shape functions of Eqn. 2.67 and their x-derivatives.

    Parameters
    ----------
    eta : float
        Position in the element, 0 at the inboard and 1 at the outboard node.
    length : float
        Element length, m.

    Returns
    -------
    H, H_x, H_xx : ndarray, shape (4,)
        Values, first (1/m) and second (1/m^2) derivatives for ``(u_0, u_0x, u_1, u_1x)``.
    """
    e, l = eta, length
    h = np.array([1 - 3 * e**2 + 2 * e**3, l * (e - 2 * e**2 + e**3), 3 * e**2 - 2 * e**3,
                  l * (e**3 - e**2)])
    h1 = np.array([-6 * e + 6 * e**2, l * (1 - 4 * e + 3 * e**2), 6 * e - 6 * e**2,
                   l * (3 * e**2 - 2 * e)]) / l
    h2 = np.array([-6 + 12 * e, l * (-4 + 6 * e), 6 - 12 * e, l * (6 * e - 2)]) / l**2
    return h, h1, h2


def torsion_shape(eta: float, length: float) -> tuple[np.ndarray, np.ndarray]:
    """Quadratic torsion shape functions of Eqn. 2.68 and their x-derivative.

    Parameters
    ----------
    eta, length : float
        As for :func:`hermite`: position in the element (0 inboard, 1 outboard) and element
        length, m.

    Returns
    -------
    H_phi, H_phi_x : ndarray, shape (3,)
        Values and first derivatives (1/m) for ``(phi_0, phi_m, phi_1)``.
    """
    e = eta
    h = np.array([1 - 3 * e + 2 * e**2, 4 * e - 4 * e**2, 2 * e**2 - e])
    h1 = np.array([-3 + 4 * e, 4 - 8 * e, 4 * e - 1]) / length
    return h, h1


def local_matrices(eta: float, length: float) -> tuple[np.ndarray, np.ndarray]:
    """Maps of the 11 element DOFs to the section state and to its curvatures.

    Parameters
    ----------
    eta, length : float
        As for :func:`hermite`: position in the element (0 inboard, 1 outboard) and element
        length, m.

    Returns
    -------
    kin : ndarray, shape (5, 11)
        ``(v, v_x, w, w_x, phi)`` (m, rad) from the element DOFs (Eqns. 2.67-2.68).
    curv : ndarray, shape (3, 11)
        ``(v_xx, w_xx, phi_x)`` (1/m) from the element DOFs.
    """
    h, h1, h2 = hermite(eta, length)
    t, t1 = torsion_shape(eta, length)
    kin = np.zeros((5, 11))
    curv = np.zeros((3, 11))
    kin[0, _V], kin[1, _V], kin[2, _W], kin[3, _W] = h, h1, h, h1
    kin[4, _PHI] = t
    curv[0, _V], curv[1, _W], curv[2, _PHI] = h2, h2, t1
    return kin, curv


def _partial_integrals() -> tuple[np.ndarray, np.ndarray]:
    """Weights giving ``integral_{eta_g}^1 f`` and ``integral_0^{eta_g} f`` from f at the points.

    The axial load is interpolated by the degree-7 polynomial through the 8 Gauss points of the
    element (exact for the polynomial loads of linear properties and cubic deflections), then
    integrated exactly.
    """
    n = GAUSS_POINTS.size
    vander = np.vander(GAUSS_POINTS, n, increasing=True)
    coeffs = np.linalg.inv(vander)  # l_j(eta) = sum_k coeffs[k, j] eta^k
    powers = np.arange(1, n + 1)
    antideriv = GAUSS_POINTS[:, None] ** powers[None, :] / powers[None, :]  # (g, k)
    inboard = antideriv @ coeffs
    outboard = (1.0 / powers)[None, :] @ coeffs - inboard
    return outboard, inboard


#: ``OUTBOARD_INTEGRAL[g, j]``, ``INBOARD_INTEGRAL[g, j]``: weights of the value at Gauss point
#: ``j`` in the integral of a quantity over an element from Gauss point ``g`` to the outboard
#: end (``eta = 1``) and from the inboard end (``eta = 0``) to ``g``, per unit element length
#: (multiply by the element length, m). Used to integrate the axial load into the tension.
OUTBOARD_INTEGRAL, INBOARD_INTEGRAL = _partial_integrals()


def sample_points(centre: np.ndarray, second_moments: np.ndarray) -> list[tuple[np.ndarray, float]]:
    """Points and mass fractions with the body's first and (diagonal) second moments.

    With ``k`` non-zero central second moments ``J_i`` (per unit mass, m^2), each is
    represented by two points at ``centre +- sqrt(k J_i)`` on axis ``i`` carrying
    ``1 / (2 k)`` of the mass; with none, the whole mass sits at the centre. Mass, first
    moments and the diagonal second moments are reproduced, so any integrand quadratic in the
    offset (the inertial virtual work, Eqns. 2.78-2.80) is integrated exactly.

    Parameters
    ----------
    centre : ndarray, shape (3,)
        Centre of mass from the elastic axis in the section frame, m.
    second_moments : ndarray, shape (3,)
        Central second moments per unit mass about the section axes, m^2 (>= 0).

    Returns
    -------
    list of (ndarray, float)
        Offsets of the points (m, section frame) and their fractions of the mass (sum 1).
    """
    active = [i for i in range(3) if second_moments[i] > 0.0]
    if not active:
        return [(np.asarray(centre, float), 1.0)]
    share = 1.0 / (2 * len(active))
    points = []
    for i in active:
        step = np.zeros(3)
        step[i] = np.sqrt(len(active) * second_moments[i])
        points += [(centre + step, share), (centre - step, share)]
    return points


def section_mass_points(data, station: float) -> tuple[float, list[tuple[np.ndarray, float]]]:
    """The distributed mass of a beam section as sample points (:func:`sample_points`).

    The section's chordwise CG offset, flap inertia and the rest of its polar inertia
    (chordwise) set the points, for the inertial virtual work.

    Parameters
    ----------
    data : BeamData
        Section properties (:class:`~workbench.aircraft.beam_data.BeamData`).
    station : float
        Spanwise station, m.

    Returns
    -------
    mass : float
        Mass per length, kg/m.
    points : list of (ndarray, float)
        Offsets in the section frame (m) and mass fractions.
    """
    mass = data.at("mass_per_length", station)
    cg = data.at("cg_offset", station)
    flap_moment = data.at("flap_inertia_per_length", station) / mass
    chord_moment = data.at("polar_inertia_per_length", station) / mass - flap_moment - cg**2
    return mass, sample_points(np.array([0.0, cg, 0.0]),
                               np.array([0.0, max(chord_moment, 0.0), flap_moment]))


def section_curvatures(curvatures, w_x, theta_cos, theta_sin):
    """Flap and lag curvatures in the pitched section axes and the twist rate (Eqns. 2.84, 3.9-3.14).

    Parameters
    ----------
    curvatures : casadi.SX, shape (3,)
        ``(v_xx, w_xx, phi_x)`` in the undeformed beam frame, 1/m.
    w_x : casadi.SX
        Flap slope, rad.
    theta_cos, theta_sin : casadi.SX
        Cosine and sine of the section's total pitch ``theta``.

    Returns
    -------
    k_flap, k_lag, tau : casadi.SX
        ``w_xx cos theta - v_xx sin theta``, ``v_xx cos theta + w_xx sin theta`` and
        ``phi_x + v_xx w_x``, 1/m.
    """
    v_xx, w_xx, phi_x = curvatures[0], curvatures[1], curvatures[2]
    k_flap = w_xx * theta_cos - v_xx * theta_sin
    k_lag = v_xx * theta_cos + w_xx * theta_sin
    tau = phi_x + v_xx * w_x
    return k_flap, k_lag, tau
