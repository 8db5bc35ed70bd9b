"""Every spec's CONDUIT-like window, drawn by the report from the data the spec describes it with:
the Level regions shaded in the report's three Level colours, the design drawn (a line or
marker), the title naming the spec; the Nichols window on the report's zone outline (checked
against the zone gauge, an independent closed form) and phase branch; no module switches the
matplotlib backend or uses pyplot."""
from __future__ import annotations

import ast
from pathlib import Path

import numpy as np
import pytest
from matplotlib.colors import to_hex
from matplotlib.figure import Figure

from workbench.report import plots as P
from workbench.report.spec_windows import draw_spec_window, level_bar, spec_window
from workbench.specs.nichols import nichols_gauge

from tests.support.spec_cases import CASES, make
from tests.support.toy_analysis import LATDIR_GAINS, ToyAnalysis, latdir_toy

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def analysis():
    return ToyAnalysis(latdir_toy(), LATDIR_GAINS.copy())


def _colors(ax):
    out = set()
    for artist in list(ax.patches) + list(ax.collections):
        for c in np.atleast_2d(artist.get_facecolor()):
            out.add(to_hex(c[:3]))
    out.add(to_hex(ax.get_facecolor()[:3]))
    return out


@pytest.mark.parametrize("name,axis,params", CASES, ids=[f"{c[0]}.{c[1]}.{i}" for i, c in enumerate(CASES)])
def test_spec_window(analysis, name, axis, params, tmp_path):
    """Each spec's window shades Level 1, 2 and 3, draws the design and names the spec."""
    spec = make(name, axis, params)
    res = spec.evaluate(analysis)
    fig = spec_window(spec.id, spec, res)
    ax = fig.axes[0]
    assert {P.LEVEL_COLORS[1], P.LEVEL_COLORS[2], P.LEVEL_COLORS[3]} <= _colors(ax)
    assert len(ax.lines) >= 1                       # the design's point or curve
    assert name in ax.get_title()
    fig.savefig(tmp_path / f"{name}.png", dpi=60)
    assert (tmp_path / f"{name}.png").stat().st_size > 2000


def test_draw_into_given_axes(analysis):
    """The window is drawn into the axes it is given."""
    fig, axs = P.new_figure((6.0, 3.0), 1, 2)
    spec = make("DstBwG1", "roll", {})
    assert draw_spec_window(axs[1], spec, spec.evaluate(analysis)) is axs[1]
    assert axs[1].lines and not axs[0].lines


def test_not_evaluable_window_states_the_reason(analysis):
    """A spec that is not evaluable at the gains shows why instead of a plane."""
    spec = make("DstBwG1", "roll", {})
    res = spec.not_evaluable(analysis, "the step response diverges")
    ax = spec_window(spec.id, spec, res).axes[0]
    assert any("the step response diverges" in t.get_text() for t in ax.texts)
    assert "Level 3" in ax.get_title()


def test_spec_without_a_window_shows_its_normalized_value(analysis):
    """A spec whose ``window`` is None falls back to the normalized-value bar."""
    spec = make("DstBwG1", "roll", {})
    res = spec.evaluate(analysis)
    spec.window = lambda result: None
    ax = spec_window(spec.id, spec, res).axes[0]
    marker = [ln for ln in ax.lines if ln.get_marker() == "D"][0]
    assert marker.get_xdata()[0] == pytest.approx(res.normalized)
    assert ax.get_xlabel() == "Normalized value (-)"


@pytest.mark.parametrize("shape", ["ellipse", "diamond"])
def test_nichols_window_zones_and_branch(analysis, shape):
    """The Nichols window's zones are the curves where the zone gauge is 1 (the Level 1/2 zone
    and the Level 2/3 zone) and its curve is the loop on the report's phase branch and dB floor."""
    spec = make("NicMgG1", "roll", {"shape": shape})
    res = spec.evaluate(analysis)
    ax = spec_window(spec.id, spec, res).axes[0]
    p = spec.params
    zones = [patch.get_path().vertices for patch in ax.patches]
    for verts, (gm, pm) in zip(zones, ((p["gm_level12"], p["pm_level12"]), (p["gm_level23"], p["pm_level23"]))):
        rho = nichols_gauge(verts[:, 0] + 180.0, verts[:, 1], gm, pm, shape)
        np.testing.assert_allclose(rho, 1.0, atol=1e-9)
    curve = ax.lines[0]
    np.testing.assert_array_equal(curve.get_xdata(), P.loop_phase_deg(res.plot_data["curve"]))
    np.testing.assert_array_equal(curve.get_ydata(), P.magnitude_db(res.plot_data["curve"]))


def test_level_bar_regions():
    """The normalized-value bar puts the value where it is and spans Level 1 to Level 3."""
    fig = level_bar(0.4, "DstBwG1.roll")
    ax = fig.axes[0]
    marker = [ln for ln in ax.lines if ln.get_marker() == "D"][0]
    assert marker.get_xdata()[0] == 0.4
    assert ax.get_xlim()[0] <= -1.0 and ax.get_xlim()[1] >= 2.0
    assert isinstance(fig, Figure)


def _calls_and_imports(path):
    tree = ast.parse(path.read_text(), filename=str(path))
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            yield from (a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module:
            yield node.module
        elif isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute) and node.func.attr == "use":
            if isinstance(node.func.value, ast.Name) and node.func.value.id == "matplotlib":
                yield "matplotlib.use()"


def test_no_backend_switch_no_pyplot_and_specs_draw_nothing():
    """Figures are made without pyplot and no module switches the matplotlib backend; the spec
    library imports no matplotlib at all (the report is the only plotting layer)."""
    for path in sorted((ROOT / "workbench").rglob("*.py")):
        names = set(_calls_and_imports(path))
        rel = path.relative_to(ROOT)
        assert "matplotlib.pyplot" not in names and "matplotlib.use()" not in names, rel
        if rel.parts[1] == "specs":
            assert not any(n.split(".")[0] == "matplotlib" for n in names), rel
