"""Comparisons of two trims of one aircraft, scaled by the quantities' natural sizes (the
blade-1 and every-blade trim tests and the trim benchmark share them)."""
import numpy as np
import pytest


def point_difference(a, b, aircraft) -> tuple[float, float]:
    """Differences of two operating points (x and xdot over the azimuths, u) of ``aircraft``.

    Each state's trajectory (and each input) has an amplitude ``max_j |a_j|`` and a natural
    scale: ``X = max |x|`` over the displacement-like states, ``Omega X`` for a rate state and
    for the derivative of a displacement, ``Omega^2 X`` for the derivative of a rate
    (``Omega`` the reference rotor speed, 1 without rotors), ``max |u|`` for the inputs.
    Returns ``(relative, absolute)``: the largest ``max_j |a_j - b_j| / amplitude`` over the
    quantities whose amplitude exceeds 1e-6 of their scale, and the largest
    ``max_j |a_j - b_j| / scale`` over the others (zero up to round-off, e.g. the cyclic
    flapping of an axisymmetric hover).
    """
    omega = aircraft.rotation_speed or 1.0
    rates = set(aircraft.velocity_of.values())
    order = np.array([1.0 if s in rates else 0.0 for s in aircraft.states])
    X = float(np.max(np.abs(a.x[:, order == 0.0]), initial=0.0)) or 1.0
    pairs = ((a.x, b.x, X * omega**order), (a.xdot, b.xdot, X * omega ** (order + 1)),
             (a.u[None, :], b.u[None, :], np.full(a.u.size, float(np.max(np.abs(a.u),
                                                                          initial=0.0)) or 1.0)))
    relative = absolute = 0.0
    for first, second, scale in pairs:
        assert first.shape == second.shape
        amplitude = np.abs(first).max(axis=0)
        diff = np.abs(first - second).max(axis=0)
        large = amplitude > 1e-6 * scale
        relative = max(relative, float(np.max(diff[large] / amplitude[large], initial=0.0)))
        absolute = max(absolute, float(np.max(diff[~large] / scale[~large], initial=0.0)))
    return relative, absolute


def assert_same_trim(aircraft, condition, every, one):
    """The blade-1 trim ``one`` against the every-blade trim ``every`` (same condition)."""
    relative, absolute = point_difference(every.point, one.point, aircraft)
    assert relative < 1e-8 and absolute < 1e-12
    # every blade's harmonics, blade 1's shifted, are the every-blade trim's own unknowns
    blade = {k: v for k, v in every.unknowns.items() if k in every.blade_harmonics}
    assert set(one.blade_harmonics) == set(blade)
    scale = max([abs(v) for v in blade.values()] + [1e-300])
    for name, value in blade.items():
        assert one.blade_harmonics[name] == pytest.approx(value, rel=1e-7, abs=1e-8 * scale)
