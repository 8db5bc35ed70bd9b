"""Broken-loop margins against python-control, and the App. C.3 PI result (Eqns C.33-C.34)."""
import math

import control as ct
import numpy as np
import pytest
from scipy.optimize import brentq

from workbench.config import loads_yaml
from workbench.design import architecture_from_sections
from workbench.control.structural_feedback import pi_closed_loop_mode
from workbench.lti import LinearModel


def _our_margins(analysis, axis, w_lo=0.05, w_hi=200.0):
    """Gain and phase crossings of the Analysis' broken loop, refined by root finding on it."""
    def L(w):
        return analysis.response("broken", axis, np.atleast_1d(w)).value
    w = np.logspace(np.log10(w_lo), np.log10(w_hi), 3000)
    val = L(w)
    mag, ph = np.abs(val), np.unwrap(np.angle(val))
    gains, phases = [], []
    for k in np.nonzero(np.diff(np.sign(mag - 1.0)))[0]:
        wc = brentq(lambda x: abs(L(x)[0]) - 1.0, w[k], w[k + 1], xtol=1e-13)
        phases.append((wc, (math.degrees(np.angle(L(wc)[0])) % 360.0) - 180.0))
    branch = np.floor((ph + np.pi) / (2 * np.pi))
    for k in np.nonzero(np.diff(branch))[0]:
        wp = brentq(lambda x: np.imag(L(x)[0]), w[k], w[k + 1], xtol=1e-13)
        if np.real(L(wp)[0]) < 0:
            gains.append((wp, 1.0 / abs(L(wp)[0])))
    return gains, phases


@pytest.mark.parametrize("design,axis", [("heave", "heave"), ("latdir", "roll"), ("latdir", "yaw")])
def test_broken_loop_margins_equal_python_control(design, axis, request, tmp_path):
    plant, arch = request.getfixturevalue(design)
    an = arch.evaluate()
    from workbench.design import export_loops
    files = export_loops(arch.source, tmp_path)
    model = LinearModel.load(tmp_path / f"broken_{axis}.npz")
    assert tmp_path / f"broken_{axis}.npz" in files
    gm, pm, sm, wpc, wgc, wms = ct.stability_margins(model.to_control(), returnall=True)
    gains, phases = _our_margins(an, axis)
    keep = (wpc > 0.05) & (wpc < 200.0)
    assert len(gains) == keep.sum() and len(gains) > 0
    for (w_ours, g_ours), w_pc, g_pc in zip(sorted(gains), np.sort(wpc[keep]), gm[keep][np.argsort(wpc[keep])]):
        assert w_ours == pytest.approx(w_pc, rel=1e-6)
        assert g_ours == pytest.approx(g_pc, rel=1e-6)
    keep = (wgc > 0.05) & (wgc < 200.0)
    assert len(phases) == keep.sum() and len(phases) > 0
    for (w_ours, p_ours), w_gc, p_gc in zip(sorted(phases), np.sort(wgc[keep]), pm[keep][np.argsort(wgc[keep])]):
        assert w_ours == pytest.approx(w_gc, rel=1e-6)
        assert p_ours == pytest.approx(p_gc, abs=1e-4)


def _isolated_mode(omega, zeta, n):
    """Eqn C.30: eta_ddot/delta = n s^2 / (s^2 + 2 zeta w s + w^2)."""
    A = [[-2 * zeta * omega, -omega ** 2], [1.0, 0.0]]
    return LinearModel(A, [[n], [0.0]], [[-2 * zeta * omega, -omega ** 2]], [[n]], states=["eta_dot", "eta"],
                       inputs=["delta"], outputs=["eta_ddot"], name="isolated_mode")


_APPC = """
architecture:
  algebraic_loops: solve          # App. C.3 assumes an ideal actuator: the PI sees delta directly
  axes:
    mode:
      stick: pilot
      actuator: delta
      actuator_dynamics: none
      response: eta_ddot
      structural:
        - {{signal: eta_ddot, proportional: P, pi_ratio: {ratio}}}
gains:
  P: {{initial: {P}, bounds: [-1.0, 1.0]}}
"""


@pytest.mark.parametrize("P,ratio", [(0.05, 10.0), (0.2, 20.0), (0.5, 40.0), (1.0, 3.0)])
def test_appendix_c3_pi_on_isolated_mode(P, ratio):
    omega, zeta, n = 9.73, 0.08, 0.45                   # the heave beam mode of Eqns C.2-C.3
    doc = loads_yaml(_APPC.format(P=P, ratio=ratio), source="appc.yaml")
    arch = architecture_from_sections(_isolated_mode(omega, zeta, n), doc["architecture"], doc["gains"], source="appc.yaml")
    lam = np.linalg.eigvals(arch.closed_loop_matrix()[0])
    osc = lam[lam.imag > 1e-9]
    assert len(osc) == 1
    w_cl, z_cl = abs(osc[0]), -osc[0].real / abs(osc[0])
    # Eqns C.33-C.34 written out here from the characteristic polynomial (1+Pn)s^2+(2zw+PnR)s+w^2
    w_c33 = omega / math.sqrt(1 + P * n)
    z_c34 = zeta / math.sqrt(1 + P * n) + P * n * ratio / (2 * omega * math.sqrt(1 + P * n))
    assert w_cl == pytest.approx(w_c33, rel=0.01)
    assert z_cl == pytest.approx(z_c34, rel=0.01)
    assert (w_cl, z_cl) == pytest.approx(pi_closed_loop_mode(omega, zeta, n, P, ratio), rel=1e-9)
    # the remaining eigenvalue is the integrator of an acceleration: exactly at s = 0
    assert np.min(np.abs(lam)) < 1e-9


def test_appendix_c3_zero_gain_is_the_open_loop_mode():
    assert pi_closed_loop_mode(9.73, 0.08, 0.45, 0.0, 10.0) == pytest.approx((9.73, 0.08))
