"""Inline figures: unique ids and no external reference; and the two drawing savings of
``to_svg`` change nothing matplotlib draws.

The reference for "nothing changed" is matplotlib itself: the same figure drawn by its own
locators and its own per-renderer mathtext parser (an Agg pixel buffer, and the SVG text
matplotlib writes) must equal what the report draws with in-view locators and the shared parser.
"""
from __future__ import annotations

import io
import re
import xml.etree.ElementTree as ET

import numpy as np
from matplotlib import rc_context
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from workbench.report import plots as P
from workbench.report.inline_figures import InViewLocator, to_html, to_svg
from workbench.report.spec_windows import level_bar

W = np.geomspace(0.01, 100.0, 1500)


def _loop(K=2.0, T=0.5):
    s = 1j * W
    return K / (s * (T * s + 1.0))


def _figures():
    """The report's Bode (shared log x), a bare matplotlib figure with a log axis and its 10^k
    mathtext labels, and the report's normalized-value bar (linear)."""
    bode = P.bode([P.Curve("A", W, _loop())], "bode", w_range=(0.1, 100.0))
    with rc_context(P.REPORT_RC):
        logx = Figure(figsize=(3.6, 3.0))
        ax = logx.subplots()
        ax.plot([0.3, 2.0, 7.0], [1.0, 2.0, 1.5], "o-")
        ax.set_xscale("log")
        ax.set_xlim(0.2, 9.0)
    return [bode, logx, level_bar(0.4, "bar")]


def _pixels(fig) -> np.ndarray:
    canvas = FigureCanvasAgg(fig)
    with rc_context(P.REPORT_RC):
        canvas.draw()
    return np.asarray(canvas.buffer_rgba()).copy()


def test_in_view_locator_draws_the_same_ticks():
    """Every axis given InViewLocators draws pixel for pixel what matplotlib's own locators draw,
    with fewer ticks built where the locator returns ticks outside the view (a log axis)."""
    for fig, twin in zip(_figures(), _figures()):
        reference = _pixels(fig)
        built = sum(len(a.majorTicks) + len(a.minorTicks) for ax in fig.axes for a in (ax.xaxis, ax.yaxis))
        for ax in twin.axes:
            for axis in (ax.xaxis, ax.yaxis):
                for ticker in (axis.major, axis.minor):
                    if not isinstance(ticker.locator, InViewLocator):
                        ticker.locator = InViewLocator(ticker.locator, axis)
        assert np.array_equal(_pixels(twin), reference)
        kept = sum(len(a.majorTicks) + len(a.minorTicks) for ax in twin.axes for a in (ax.xaxis, ax.yaxis))
        assert kept <= built
        if fig.axes[0].get_xscale() == "log" and len(fig.axes) == 1:
            assert kept < built      # the bare figure's log axis: ticks outside the view not built


def _matplotlib_svg(fig, salt) -> str:
    """The SVG matplotlib writes itself, cut to its ``<svg>`` element without metadata."""
    buf = io.StringIO()
    with rc_context({**P.REPORT_RC, "svg.hashsalt": salt}):
        fig.savefig(buf, format="svg", metadata={"Date": None, "Creator": None})
    text = buf.getvalue()
    return re.sub(r"\s*<metadata>.*?</metadata>", "", text[text.find("<svg"):], count=1, flags=re.S)


def test_to_svg_is_matplotlibs_svg_with_prefixed_ids():
    """``to_svg`` (in-view locators, shared mathtext parser, after other figures warmed the
    parser) is matplotlib's own SVG of the figure but for the id prefix and the class/style of
    the root element; the figure's own locators are back afterwards."""
    for _ in range(2):                                   # the second round: parser cache warm
        for fig, twin in zip(_figures(), _figures()):
            locators = [(a.major.locator, a.minor.locator) for ax in fig.axes for a in (ax.xaxis, ax.yaxis)]
            ours = to_svg(fig, salt="s")
            assert [(a.major.locator, a.minor.locator) for ax in fig.axes for a in (ax.xaxis, ax.yaxis)] == locators
            plain = ours.replace('<svg class="figure" style="max-width:100%;height:auto" ', "<svg ", 1)
            plain = re.sub(r'(id="|href="#|url\(#)s-', r"\1", plain)
            assert plain == _matplotlib_svg(twin, "s")


def test_svg_ids_unique_and_no_external_reference():
    """Ids differ between two figures of a page, every reference points into the figure, the
    text is deterministic, and a figure over the size limit becomes a PNG data URI."""
    f1 = P.bode([P.Curve("A", W, _loop())])
    f2 = P.bode([P.Curve("A", W, _loop())])
    s1, s2 = to_svg(f1, salt="a"), to_svg(f2, salt="b")
    ids1 = set(re.findall(r'id="([^"]+)"', s1))
    ids2 = set(re.findall(r'id="([^"]+)"', s2))
    assert ids1 and not (ids1 & ids2)
    # every reference points at an id of the same figure
    refs = set(re.findall(r'href="#([^"]+)"', s1)) | set(re.findall(r"url\(#([^)]+)\)", s1))
    assert refs and refs <= ids1
    assert to_svg(f1, salt="a") == s1  # deterministic
    root = ET.fromstring(s1)
    for el in root.iter():
        for k, v in el.attrib.items():
            if k.endswith("href"):
                assert v.startswith("#"), v
    assert "<metadata" not in s1 and s1.startswith("<svg")
    png = to_html(f1, max_svg_bytes=10)
    assert png.startswith('<img') and "data:image/png;base64," in png
