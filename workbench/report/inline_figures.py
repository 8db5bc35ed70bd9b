"""A report figure as inline HTML: deterministic SVG with ids unique in the page, or a PNG data URI
for a figure whose SVG would be huge.

:func:`to_svg` draws with the report's settings (:data:`workbench.report.plots.REPORT_RC`) and
two savings that change no byte of the output (the report benchmark checks it on every figure):

- one mathtext parser and one memo of text sizes per set of font settings for all figures:
  matplotlib makes both anew for every renderer, so the log axes' ``10^k`` labels were parsed
  again, and every tick label measured again, in every figure (a sixth of the drawing time);
- tick locators that return only the ticks in view (:class:`InViewLocator`): matplotlib builds a
  tick (two lines, a grid line, two labels) for every location its locator returns, a third of
  them outside the axes on the report's log axes, and then draws only those inside.
"""
from __future__ import annotations

import base64
import contextlib
import io
import itertools
import re

import numpy as np
from matplotlib import rc_context, rcParams
from matplotlib.figure import Figure
from matplotlib.mathtext import MathTextParser
from matplotlib.textpath import TextToPath
from matplotlib.ticker import Locator

from workbench.report.plots import REPORT_RC

#: Fraction of an axis's (scaled) view span by which a tick may lie outside the view and still be
#: kept: more than matplotlib's own tolerances for drawing a tick (1e-10) and for dropping a minor
#: tick under a major one (1e-5), so every tick drawn, and every major tick that hides a minor
#: one, is kept.
IN_VIEW_TOLERANCE = 1e-4
#: Text sizes kept per set of font settings before the memo starts again.
MAX_TEXT_SIZES = 20_000
_svg_counter = itertools.count()
_shared: dict = {}


class _SharedMathTextToPath(TextToPath):
    """matplotlib's text-to-path converter whose mathtext parser and memo of text sizes are
    shared by every converter made under the same font settings (matplotlib keeps both per
    renderer, that is per figure)."""

    def __init__(self):
        super().__init__()
        fonts = tuple((k, str(v)) for k, v in sorted(rcParams.items()) if k.startswith(("mathtext.", "font.")))
        self.mathtext_parser, self.text_sizes = _shared.setdefault(fonts, (MathTextParser("path"), {}))

    def get_text_width_height_descent(self, s, prop, ismath):
        key = (s, prop.copy(), ismath)      # a copy: FontProperties hash by their mutable state
        size = self.text_sizes.get(key)
        if size is None:
            if len(self.text_sizes) >= MAX_TEXT_SIZES:
                self.text_sizes.clear()
            size = self.text_sizes[key] = super().get_text_width_height_descent(s, prop, ismath)
        return size


@contextlib.contextmanager
def _shared_mathtext():
    """Renderers made inside take the shared mathtext parser (matplotlib's renderers make their
    converter from ``matplotlib.text.TextToPath``; the original is restored on leaving)."""
    import matplotlib.text

    original = matplotlib.text.TextToPath
    matplotlib.text.TextToPath = _SharedMathTextToPath
    try:
        yield
    finally:
        matplotlib.text.TextToPath = TextToPath if original is _SharedMathTextToPath else original


class InViewLocator(Locator):
    """A tick locator returning the ticks of another that lie in the axis's view (within
    :data:`IN_VIEW_TOLERANCE` of its scaled span).

    Parameters
    ----------
    base : matplotlib.ticker.Locator
        The locator whose ticks are filtered (already attached to ``axis``).
    axis : matplotlib.axis.Axis
    """

    def __init__(self, base, axis):
        self.base = base
        self.axis = axis

    def __call__(self):
        locs = np.asarray(self.base(), dtype=float)
        if locs.size == 0:
            return locs
        transform = self.axis.get_transform()
        lo, hi = sorted(np.asarray(transform.transform(np.asarray(self.axis.get_view_interval(), dtype=float))))
        scaled = np.asarray(transform.transform(locs))
        tol = (hi - lo) * IN_VIEW_TOLERANCE
        return locs[(scaled >= lo - tol) & (scaled <= hi + tol)]

    def tick_values(self, vmin, vmax):
        return self.base.tick_values(vmin, vmax)

    def nonsingular(self, v0, v1):
        return self.base.nonsingular(v0, v1)

    def view_limits(self, vmin, vmax):
        return self.base.view_limits(vmin, vmax)


@contextlib.contextmanager
def _ticks_in_view(fig: Figure):
    """Every axis of ``fig`` locates only the ticks in view while inside; its own locators are
    put back on leaving."""
    saved = []
    for ax in fig.axes:
        for axis in (ax.xaxis, ax.yaxis):
            for ticker in (axis.major, axis.minor):
                if not isinstance(ticker.locator, InViewLocator):
                    saved.append((ticker, ticker.locator))
                    ticker.locator = InViewLocator(ticker.locator, axis)
    try:
        yield
    finally:
        for ticker, locator in saved:
            ticker.locator = locator


def to_svg(fig: Figure, salt: str | None = None) -> str:
    """The figure as an ``<svg>`` element for inlining in HTML (no XML prolog or DOCTYPE).

    Element ids are hashed with ``salt`` (default: a per-process counter), so two figures in one
    page never share a clip-path id, and the output is deterministic for a given salt; the date
    metadata is dropped.
    """
    salt = salt if salt is not None else f"fig{next(_svg_counter)}"
    buf = io.StringIO()
    with rc_context({**REPORT_RC, "svg.hashsalt": salt}), _shared_mathtext(), _ticks_in_view(fig):
        fig.savefig(buf, format="svg", metadata={"Date": None, "Creator": None})
    text = buf.getvalue()
    start = text.find("<svg")
    svg = re.sub(r"\s*<metadata>.*?</metadata>", "", text[start:], count=1, flags=re.S)
    # matplotlib's group ids ("axes_1", "line2d_3") repeat in every figure: prefix every id and
    # every reference to one, so the page stays valid HTML with unique ids
    prefix = re.sub(r"[^A-Za-z0-9_-]", "_", salt) + "-"
    svg = re.sub(r'\bid="([^"]+)"', lambda m: f'id="{prefix}{m.group(1)}"', svg)
    svg = re.sub(r'href="#([^"]+)"', lambda m: f'href="#{prefix}{m.group(1)}"', svg)
    svg = re.sub(r"url\(#([^)]+)\)", lambda m: f"url(#{prefix}{m.group(1)})", svg)
    # responsive in the page, aspect ratio kept by the viewBox matplotlib writes
    return re.sub(r"<svg ", '<svg class="figure" style="max-width:100%;height:auto" ', svg, count=1)


def to_png_data_uri(fig: Figure, dpi: int = 110) -> str:
    """The figure as a ``data:image/png;base64,...`` URI (for figures whose SVG would be huge)."""
    buf = io.BytesIO()
    with rc_context(REPORT_RC), _ticks_in_view(fig):
        fig.savefig(buf, format="png", dpi=dpi)
    return "data:image/png;base64," + base64.b64encode(buf.getvalue()).decode("ascii")


def to_html(fig: Figure, max_svg_bytes: int = 600_000, salt: str | None = None,
            alt: str = "figure") -> str:
    """Inline HTML for a figure: its SVG, or an ``<img>`` PNG data URI when the SVG exceeds
    ``max_svg_bytes``."""
    svg = to_svg(fig, salt)
    if len(svg.encode("utf-8")) <= max_svg_bytes:
        return svg
    return f'<img class="figure" alt="{alt}" src="{to_png_data_uri(fig)}">'


__all__ = ["to_svg", "to_png_data_uri", "to_html", "InViewLocator", "IN_VIEW_TOLERANCE"]
