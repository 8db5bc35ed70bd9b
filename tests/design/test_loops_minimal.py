"""``design loops --minimal``: minimal realisations of the committed designs' loops.

Independent sources: python-control evaluates the full and the minimal model's frequency
responses (not the workbench's responder), python-control's ``stability_margins`` (polynomial
method) runs on the minimal loop, and the full loop's margins are found on its own exact
frequency response by root finding (the phase and gain crossings, ``scipy.optimize.brentq``).
"""
from __future__ import annotations

import math
from pathlib import Path

import control as ct
import numpy as np
import pytest
from scipy.optimize import brentq

from workbench.cli import main
from workbench.design import load_design
from workbench.lti import LinearModel

ROOT = Path(__file__).resolve().parents[2]
DESIGNS = {"heave": ROOT / "designs" / "lctr_hover_heave.yaml", "latdir": ROOT / "designs" / "lctr_hover_latdir.yaml"}
#: The frequency band compared, rad/s: two decades below the slowest crossover to beyond the
#: actuator (8 Hz = 50 rad/s) and the Pade delay poles. Outside it the polynomial method reports
#: crossings near 1e8 rad/s (rounding in a transfer function of order 16 to 30) and one at 0 rad/s
#: (the PI integrators), neither a margin of the loop.
BAND = (1e-2, 1e3)
GRID = np.logspace(np.log10(BAND[0]), np.log10(BAND[1]), 600)
#: Largest response difference allowed, relative to the loop's peak gain on the grid: the
#: reduction is two orthogonal projections onto invariant subspaces, exact but for rounding
#: amplified by the loops' conditioning (the worst seen is 3e-12); 1e-8 leaves room for other
#: BLAS kernels and would still catch a dropped state (which changes a response by O(1)).
RESPONSE_TOLERANCE = 1e-8


@pytest.fixture(scope="module")
def exported(tmp_path_factory):
    """``{design: (full folder, minimal folder, axes)}``, written through the CLI."""
    out = {}
    for name, path in DESIGNS.items():
        root = tmp_path_factory.mktemp(name)
        assert main(["loops", str(path), "--out", str(root / "full")]) == 0
        assert main(["loops", str(path), "--out", str(root / "minimal"), "--minimal"]) == 0
        out[name] = (root / "full", root / "minimal", load_design(path).axes())
    return out


def _broken_loops(exported):
    for name, (full, minimal, axes) in exported.items():
        for axis in axes:
            for stem in (f"broken_{axis}", f"broken_{axis}_nostruct"):
                yield (f"{name}/{stem}", LinearModel.load(full / f"{stem}.npz"),
                       LinearModel.load(minimal / f"{stem}.npz"))


def _response(model, w):
    """Frequency response (frequencies, outputs, inputs) by python-control."""
    return np.moveaxis(ct.frequency_response(model.to_control(), w, squeeze=False).complex, -1, 0)


def test_minimal_path_models_have_fewer_states_and_the_same_response(exported):
    """Every path model of both designs: fewer states than the full one, its response the same
    to RESPONSE_TOLERANCE of the peak on the grid; closed_loop.npz is written full either way."""
    for name, (full, minimal, _) in exported.items():
        files = sorted(p.name for p in full.glob("*.npz"))
        assert files == sorted(p.name for p in minimal.glob("*.npz"))
        for fname in files:
            a, b = LinearModel.load(full / fname), LinearModel.load(minimal / fname)
            if fname == "closed_loop.npz":
                assert b.states == a.states and np.array_equal(b.A, a.A)
                continue
            assert b.n_states < a.n_states, (name, fname)
            assert b.metadata["realisation"] == "minimal" and b.metadata["full_states"] == a.n_states
            assert (b.inputs, b.outputs) == (a.inputs, a.outputs)
            H_full, H_min = _response(a, GRID), _response(b, GRID)
            peak = np.max(np.abs(H_full), axis=0)
            assert np.max(np.abs(H_min - H_full) / peak) < RESPONSE_TOLERANCE, (name, fname)


def _crossings(L, w):
    """Phase crossings ``(w, gain margin)`` and gain crossings ``(w, phase margin deg)`` of the
    loop ``L(w)`` (a complex scalar function), bracketed on the grid ``w`` and refined by brentq."""
    values = np.array([L(x) for x in w])
    gains, phases = [], []
    for k in np.nonzero(np.diff(np.sign(values.imag)))[0]:
        wp = brentq(lambda x: L(x).imag, w[k], w[k + 1], xtol=1e-14, rtol=1e-13)
        if L(wp).real < 0:
            gains.append((wp, 1.0 / abs(L(wp))))
    for k in np.nonzero(np.diff(np.sign(np.abs(values) - 1.0)))[0]:
        wc = brentq(lambda x: abs(L(x)) - 1.0, w[k], w[k + 1], xtol=1e-14, rtol=1e-13)
        phases.append((wc, math.degrees(np.angle(L(wc))) % 360.0 - 180.0))
    return gains, phases


def test_python_control_margins_of_the_minimal_loop_equal_the_full_loops(exported):
    """stability_margins (polynomial method) on the minimal broken loop: every gain and phase
    margin in the band finite and equal to the full loop's, found on its exact response."""
    w_dense = np.logspace(np.log10(BAND[0]), np.log10(BAND[1]), 4000)
    for label, full, minimal in _broken_loops(exported):
        system = full.to_control()                         # SISO: system(s) is a complex scalar
        gains, phases = _crossings(lambda x: complex(system(1j * x)), w_dense)
        with np.errstate(over="ignore"):   # python-control's stability-margin polynomial, not gm / pm
            gm, pm, _, wpc, wgc, _ = ct.stability_margins(minimal.to_control(), returnall=True, epsw=BAND[0])
        in_band = (wpc >= BAND[0]) & (wpc <= BAND[1])
        assert np.all(np.isfinite(gm[in_band])) and in_band.sum() == len(gains) > 0, (label, wpc, gains)
        order = np.argsort(wpc[in_band])
        for (w_full, g_full), w_pc, g_pc in zip(gains, wpc[in_band][order], gm[in_band][order]):
            assert w_pc == pytest.approx(w_full, rel=1e-6) and g_pc == pytest.approx(g_full, rel=1e-6), label
        in_band = (wgc >= BAND[0]) & (wgc <= BAND[1])
        assert np.all(np.isfinite(pm[in_band])) and in_band.sum() == len(phases) > 0, (label, wgc, phases)
        order = np.argsort(wgc[in_band])
        for (w_full, p_full), w_gc, p_gc in zip(phases, wgc[in_band][order], pm[in_band][order]):
            assert w_gc == pytest.approx(w_full, rel=1e-6) and p_gc == pytest.approx(p_full, abs=1e-4), label


def test_minimal_realisation_of_a_hidden_kalman_structure():
    """Closed form: diag(-1, -2, -3, -4) with the -3 mode unreachable and the -4 mode unseen,
    hidden by a random rotation and a state scaling over twelve decades (both exact to rounding:
    an orthogonal matrix and powers of two); the minimal model has 2 states, eigenvalues -1, -2,
    and the transfer function 1/(s+1) + 2/(s+2) (independent of the realisation)."""
    from workbench.lti.minimal import minimal_realisation

    rotation, _ = np.linalg.qr(np.random.default_rng(3).normal(size=(4, 4)))
    scale = 2.0 ** np.array([-20.0, 0.0, 10.0, 20.0])
    T, T_inverse = scale[:, None] * rotation, rotation.T / scale[None, :]    # diag(scale) @ rotation
    A = T @ np.diag([-1.0, -2.0, -3.0, -4.0]) @ T_inverse
    B = T @ np.array([[1.0], [1.0], [0.0], [1.0]])
    C = np.array([[1.0, 2.0, 1.0, 0.0]]) @ T_inverse
    model = LinearModel(A, B, C, states=["a", "b", "c", "d"], inputs=["u"], outputs=["y"], name="kalman")
    reduced = minimal_realisation(model)
    assert reduced.n_states == 2 and reduced.states == ("minimal_1", "minimal_2")
    np.testing.assert_allclose(np.sort(reduced.eig().real), [-2.0, -1.0], rtol=1e-10)
    s = 1j * GRID
    np.testing.assert_allclose(_response(reduced, GRID)[:, 0, 0], 1 / (s + 1) + 2 / (s + 2), rtol=1e-10)
    assert minimal_realisation(reduced) is reduced      # minimal already: returned as it is
