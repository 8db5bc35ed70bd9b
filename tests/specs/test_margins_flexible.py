"""Every crossing of a 100-state lightly damped flexible loop, against a dense-grid brute force."""
import functools
import math

import numpy as np
import pytest
import scipy.linalg as sla

from workbench.lti import LinearModel
from workbench.specs.stability import stability_margins


def flexible_loop(n_modes=49, seed=11):
    """Rigid loop K (s + a)/(s (s + b)) plus 49 lightly damped modes in parallel (100 states)."""
    rng = np.random.default_rng(seed)
    K, a, b = 4.0, 0.5, 4.0
    # x1' = u, x2' = x1 - b x2, y = K x1 + K (a - b) x2  gives  y/u = K (s + a)/(s (s + b))
    A = [np.array([[0.0, 0.0], [1.0, -b]])]
    B = [np.array([[1.0], [0.0]])]
    C = [np.array([[K, K * (a - b)]])]
    for k in range(n_modes):
        wn = 3.0 * 1.08 ** k
        zeta = rng.uniform(0.003, 0.02)
        A.append(np.array([[0.0, 1.0], [-wn ** 2, -2 * zeta * wn]]))
        B.append(np.array([[0.0], [1.0]]))
        C.append(np.array([[rng.uniform(0.5, 3.0) * wn ** 2 * 0.3 * (-1) ** k, 0.0]]) * 2 * zeta)
    return LinearModel(sla.block_diag(*A), np.vstack(B), np.hstack(C), np.zeros((1, 1)), name="flex100")


@functools.lru_cache(maxsize=None)
def brute_force_cached(n):
    return brute_force(flexible_loop(), 0.05, 300.0, n)


def brute_force(model, lo, hi, n=400_000):
    w = np.geomspace(lo, hi, n)
    L = np.concatenate([model.freqresp(chunk)[:, 0, 0] for chunk in np.array_split(w, 20)])
    logmag = np.log(np.abs(L))
    cross = np.nonzero(np.sign(logmag[:-1]) != np.sign(logmag[1:]))[0]
    sine = L.imag / np.abs(L)
    ph = np.nonzero((np.sign(sine[:-1]) != np.sign(sine[1:])) & (L.real[:-1] < 0) & (L.real[1:] < 0))[0]
    mid = lambda idx: np.sqrt(w[idx] * w[idx + 1])
    return mid(cross), mid(ph), L[cross]


def test_flexible_loop_has_100_states_and_several_crossings():
    model = flexible_loop()
    assert model.n_states == 100
    wc_bf, w180_bf, _ = brute_force_cached(400_000)
    out = stability_margins(model, w_range=(0.05, 300.0))
    assert len(wc_bf) >= 3 and len(w180_bf) >= 3
    assert len(out["crossover_frequencies"]) == len(wc_bf)
    assert len(out["gain_margin_frequencies"]) == len(w180_bf)
    # brute-force spacing is 2.2e-5 relative; refined roots lie within half a step
    assert out["crossover_frequencies"] == pytest.approx(wc_bf, rel=1.2e-5)
    assert out["gain_margin_frequencies"] == pytest.approx(w180_bf, rel=1.2e-5)
    # the margins at the refined points are consistent with the exact response
    for wk, pm in zip(out["crossover_frequencies"], out["phase_margins_deg"]):
        Lk = model.freqresp([wk])[0, 0, 0]
        assert abs(Lk) == pytest.approx(1.0, abs=1e-10)
        assert pm == pytest.approx(math.degrees(np.angle(-Lk)), abs=1e-8)


def test_python_control_fails_where_the_core_does_not():
    """python-control's polynomial stability_margins breaks down on this 100-state loop (the
    polynomial coefficients overflow) or misses crossings; the core finds all of them."""
    import control
    model = flexible_loop()
    wc_bf, w180_bf, _ = brute_force_cached(400_000)
    try:
        gm, pm, sm, wpc, wgc, wms = control.stability_margins(model.to_control(), returnall=True)
        found = [w for w in np.atleast_1d(wgc) if 0.05 < w < 300]
        python_control_ok = len(found) == len(wc_bf)
    except (np.linalg.LinAlgError, ValueError, FloatingPointError):
        python_control_ok = False
    assert not python_control_ok
    out = stability_margins(model, w_range=(0.05, 300.0))
    assert len(out["crossover_frequencies"]) == len(wc_bf)
