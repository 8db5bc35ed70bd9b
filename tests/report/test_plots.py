"""The report's plotting module: what is drawn is where closed forms and python-control put it."""
from __future__ import annotations

import math
import re

import control
import numpy as np
import pytest
from matplotlib.lines import Line2D
from matplotlib.patches import Polygon

from workbench.report import plots as P
from workbench.specs.nichols import nichols_gauge

W = np.geomspace(0.01, 100.0, 1500)


def _loop(K=2.0, T=0.5):
    s = 1j * W
    return K / (s * (T * s + 1.0))


def _lines(ax):
    return [ln for ln in ax.get_lines() if isinstance(ln, Line2D)]


@pytest.mark.parametrize("shape", ["ellipse", "diamond"])
@pytest.mark.parametrize("center", [-180.0, -540.0])
def test_zone_outline_is_gauge_one(shape, center):
    ph, g = P.exclusion_zone_outline(6.0, 45.0, shape, center_deg=center, n=241)
    rho = nichols_gauge(ph - center, g, 6.0, 45.0, shape)
    np.testing.assert_allclose(rho, 1.0, atol=1e-12)
    # the four points the requirement names: (center +- PM, 0 dB) and (center, +- GM)
    pts = np.column_stack([ph, g])
    for target in ([center + 45, 0], [center - 45, 0], [center, 6], [center, -6]):
        assert np.min(np.hypot(*(pts - target).T)) < 1e-9


def test_zone_rejects_bad_sizes():
    with pytest.raises(ValueError):
        P.exclusion_zone_outline(0.0, 45.0)
    with pytest.raises(ValueError):
        P.exclusion_zone_outline(6.0, 45.0, shape="square")


def test_phase_branch():
    s = 1j * W
    # type-1 loop starts at -90 deg; 1/(s(s+1)^3) ends near -360 without jumps
    ph = P.phase_deg(1.0 / (s * (s + 1) ** 3))
    assert ph[0] == pytest.approx(-90.0 - 3 * math.degrees(math.atan(W[0])), abs=1e-9)
    assert ph[-1] == pytest.approx(-360.0, abs=2.0)
    assert np.max(np.abs(np.diff(ph))) < 5.0
    # a command response starts at 0 deg, not -360
    assert P.phase_deg(1.0 / (s + 1))[0] == pytest.approx(0.0, abs=1.0)
    # pure delay: phase = -w tau in deg, unwrapped
    tau = 0.1
    np.testing.assert_allclose(P.phase_deg(np.exp(-tau * s)), -W * tau * P.DEG, atol=1e-9)
    np.testing.assert_allclose(P.magnitude_db(np.full(3, 10.0)), 20.0)


def test_bode_marks_closed_form_margins():
    """L = K/(s(Ts+1)): |L(jwc)| = 1 gives wc^2 = (-1 + sqrt(1 + 4 K^2 T^2)) / (2 T^2),
    PM = 90 deg - atan(wc T)."""
    K, T = 2.0, 0.5
    wc = math.sqrt((-1 + math.sqrt(1 + 4 * K ** 2 * T ** 2)) / (2 * T ** 2))
    pm = 90.0 - math.degrees(math.atan(wc * T))
    fig = P.bode([P.Curve("A", W, _loop(K, T))], "roll")
    ax_m, ax_p = fig.axes
    circles = [ln for ln in _lines(ax_m) if ln.get_marker() == "o"]
    assert len(circles) == 1
    assert circles[0].get_xdata()[0] == pytest.approx(wc, rel=1e-4)
    # the phase-margin segment runs from -180 deg to the phase at crossover
    seg = [ln for ln in _lines(ax_p) if len(ln.get_xdata()) == 2 and ln.get_xdata()[0] == ln.get_xdata()[1]]
    assert len(seg) == 1
    y = sorted(seg[0].get_ydata())
    assert y[0] == pytest.approx(-180.0)
    assert y[1] - y[0] == pytest.approx(pm, abs=0.05)
    text = ax_m.get_legend().get_texts()[0].get_text()
    assert f"PM {pm:.3g}" in text
    assert ax_p.get_xscale() == "log" and "rad/s" in ax_p.get_xlabel()
    assert "dB" in ax_m.get_ylabel() and "deg" in ax_p.get_ylabel()


def test_bode_gain_margin_matches_python_control():
    sys = control.tf([4.0], [1.0, 3.0, 2.0, 0.0])  # 4/(s(s+1)(s+2)): GM = 20log10(6/4)
    L = control.frequency_response(sys, W).complex.ravel()
    gm, pm, wcg, wcp = control.margin(sys)
    fig = P.bode([P.Curve("A", W, L)])
    ax_m = fig.axes[0]
    seg = [ln for ln in _lines(ax_m) if len(ln.get_xdata()) == 2 and ln.get_xdata()[0] == ln.get_xdata()[1]]
    assert len(seg) == 1
    assert seg[0].get_xdata()[0] == pytest.approx(wcg, rel=1e-3)
    assert -min(seg[0].get_ydata()) == pytest.approx(20 * math.log10(gm), abs=0.02)


def test_nichols_zones_at_every_critical_point():
    s = 1j * W
    # the phase falls by 540 deg over the range: two critical points (360 deg apart) are in its
    # span, and the loop's branch puts the crossover phase in (-360, 0], so -180 is one of them
    L = 30.0 / (s * (s + 1) ** 6)
    zones = [P.ExclusionZone(8.0, 60.0, "diamond", "structural"), P.ExclusionZone(6.0, 45.0)]
    fig = P.nichols([P.Curve("A", W, L)], zones, w_range=(0.1, 100.0), title="roll")
    ax = fig.axes[0]
    polys = [p for p in ax.patches if isinstance(p, Polygon)]
    centers = sorted({round(float(np.mean(p.get_xy()[:-1, 0]))) for p in polys})
    assert -180 in centers and len(centers) == 2 and centers[1] - centers[0] == 360
    ph = P.loop_phase_deg(L)
    i = np.argmin(np.abs(np.abs(L) - 1.0))
    assert -360.0 < ph[i] <= 0.0
    np.testing.assert_allclose(np.diff(ph), np.diff(P.phase_deg(L)), atol=1e-9)
    for p in polys:
        xy = p.get_xy()
        ctr = -180.0 + 360.0 * round((np.mean(xy[:-1, 0]) + 180) / 360)
        half_w = np.ptp(xy[:, 0]) / 2
        shape, gm, pm = ("diamond", 8.0, 60.0) if half_w > 50 else ("ellipse", 6.0, 45.0)
        np.testing.assert_allclose(nichols_gauge(xy[:, 0] - ctr, xy[:, 1], gm, pm, shape), 1.0, atol=1e-9)
    curve = [ln for ln in _lines(ax) if ln.get_label() == "A"][0]
    # the curve is the response over the range only, in (phase deg, gain dB)
    keep = (W >= 0.1) & (W <= 100.0)
    np.testing.assert_allclose(curve.get_ydata(), P.magnitude_db(L[keep]))
    assert "Phase (deg)" == ax.get_xlabel() and "Gain (dB)" == ax.get_ylabel()


def test_command_response_scales_to_degrees():
    s = 1j * W
    H = 0.2 / (s + 1) ** 2  # ACAH command model, rad/in
    fig = P.command_response([P.Curve("A", W, H)], P.Curve("Command model", W, H), "roll")
    ax_m, ax_p = fig.axes
    lines = {ln.get_label(): ln for ln in _lines(ax_m)}
    # 0.2 rad/in = 11.46 deg/in -> 21.18 dB re 1 deg/in at low frequency
    assert lines["A"].get_ydata()[0] == pytest.approx(20 * math.log10(0.2 * 180 / math.pi), abs=1e-3)
    assert lines["Command model"].get_linestyle() == "--"
    assert "deg/in" in ax_m.get_ylabel()


def test_disturbance_marks_first_order_drb():
    """L = K/s: S = s/(s+K), DRB = K exactly, DRP = 0 dB (high-frequency limit)."""
    K = 1.3
    s = 1j * W
    fig = P.disturbance_responses([P.Curve("A", W, s / (s + K))], drb_requirement=0.9,
                                  drp_requirement_db=5.0)
    ax = fig.axes[0]
    circle = [ln for ln in _lines(ax) if ln.get_marker() == "o"][0]
    assert circle.get_xdata()[0] == pytest.approx(K, rel=1e-4)
    assert circle.get_ydata()[0] == -3.0


def test_strain_rms_in_legend_matches_closed_form():
    """White noise through 1/(s+a) over (0, inf): RMS^2 = 1/(2a) (Lyapunov); over 1-100 rad/s
    (1/pi)(atan(100/a) - atan(1/a))/a."""
    a = 2.0
    s = 1j * W
    fig = P.strain_responses([P.Curve("A", W, 1.0 / (s + a))], rms_range=(1.0, 100.0))
    text = fig.axes[0].get_legend().get_texts()[0].get_text()
    expected = math.sqrt((math.atan(100 / a) - math.atan(1 / a)) / a / math.pi)
    value = float(re.search(r"RMS ([0-9.e+-]+)", text).group(1))
    assert value == pytest.approx(expected, rel=2e-3)


def _svg_of(fig) -> str:
    import io

    from matplotlib import rc_context

    buf = io.StringIO()
    with rc_context({**P.REPORT_RC, "svg.hashsalt": "t"}):
        fig.savefig(buf, format="svg", metadata={"Date": None, "Creator": None})
    return buf.getvalue()


def test_template_figure_draws_what_a_built_figure_draws():
    """``new_figure`` hands out copies of a pickled template (ticks built ahead); the reference is
    the same layout built directly with matplotlib: the SVG matplotlib writes must be the same,
    for the first figure of the layout and for one from the kept template."""
    from matplotlib import rc_context
    from matplotlib.figure import Figure

    size, (left, right, bottom, top) = P.BODE_SIZE, (0.62, 0.12, 0.45, 0.36)
    svgs = []
    for _ in range(2):
        fig, (ax_m, ax_p) = P.new_figure(size, 2, 1, sharex=True, log_x=True)
        with rc_context(P.REPORT_RC):
            ref = Figure(figsize=size)
            ref_m, ref_p = ref.subplots(2, 1, sharex=True)
            ref.subplots_adjust(left=left / size[0], right=1.0 - right / size[0], bottom=bottom / size[1],
                                top=1.0 - top / size[1], hspace=0.12, wspace=0.3)
        for m, p in ((ax_m, ax_p), (ref_m, ref_p)):
            m.plot(W, P.magnitude_db(_loop()), label="L")
            p.plot(W, P.phase_deg(_loop()))
            p.set_xscale("log")
            p.set_xlim(0.1, 100.0)
            m.set_title("loop")
            m.legend()
        svgs.append(_svg_of(fig))
        assert svgs[-1] == _svg_of(ref)
    assert svgs[0] == svgs[1]
