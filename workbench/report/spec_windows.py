"""Spec windows: each spec's CONDUIT-like window drawn from the plain data the spec describes it
with (:meth:`workbench.specs.base.Spec.window`, the kinds of :mod:`workbench.specs.window`).

A window shows the spec's own plane with its Level 1, 2 and 3 regions shaded in
:data:`workbench.report.plots.LEVEL_COLORS` (the colours of the spec table) and the design's
point or curve. A spec without a window of its own is shown as its normalized value
(:func:`level_bar`), a result that is not evaluable as its reason. The Nichols window uses the
report's one zone outline (:func:`~workbench.report.plots.exclusion_zone_outline`), phase branch
(:func:`~workbench.report.plots.loop_phase_deg`) and dB floor
(:data:`~workbench.report.plots.MAGNITUDE_FLOOR`), as the report's Nichols charts do.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from matplotlib.figure import Figure
from matplotlib.patches import Rectangle

from workbench.report.plots import (LEVEL_COLORS, SMALL_SIZE, exclusion_zone_outline, loop_phase_deg,
                                    magnitude_db, new_figure, styled)
from workbench.specs.window import BoxRegions, LevelBands, LineRegions, NicholsZones, SPlaneRegions

#: The design's point in a spec window.
DESIGN_STYLE = {"color": "#1f4e9c", "marker": "o", "markersize": 7, "zorder": 5}
#: Size of a spec window, and of the normalized-value bar that stands in for a missing one, in.
WINDOW_SIZE = (3.6, 3.0)
LEVEL_BAR_SIZE = (3.6, 1.6)


@dataclass(frozen=True)
class WindowPlan:
    """What one spec window shows, as plain data (it pickles: a worker process may draw it).

    Attributes
    ----------
    key : str
        The spec's id (the title of the normalized-value fallback).
    title : str
        The window's title (name, axis, type, description, Level).
    window : object or None
        The spec's window (a kind of :mod:`workbench.specs.window`); None when the spec has
        none or the result is not evaluable.
    not_evaluable : str or None
        Why the result is not evaluable at these gains.
    normalized : float
        The result's normalized value (the fallback bar).
    """

    key: str
    title: str
    window: Any = None
    not_evaluable: str | None = None
    normalized: float | None = math.nan


def window_plan(key: str, spec, result) -> WindowPlan:
    """The :class:`WindowPlan` of one evaluated spec (see :func:`spec_window`)."""
    reason = result.plot_data.get("not_evaluable")
    window = None if reason is not None else spec.window(result)
    return WindowPlan(key, f"{spec.name} ({spec.axis}) — {spec.type}\n{spec.description} — Level {result.level}",
                      window, None if reason is None else str(reason), result.normalized)


def draw_window(plan: WindowPlan) -> Figure:
    """The figure of a :class:`WindowPlan`: the spec's own plane, the reason it is not evaluable,
    or its normalized value (:func:`level_bar`) when it has no window."""
    if plan.not_evaluable is not None or plan.window is not None:
        fig, ax = new_figure(WINDOW_SIZE)
        _draw_plan(ax, plan)
        return fig
    fig, ax = new_figure(LEVEL_BAR_SIZE)
    level_bar(plan.normalized, f"{plan.key} (normalized)", ax=ax)
    return fig


def spec_window(key: str, spec, result) -> Figure:
    """The window of one evaluated spec as a figure (its own plane, or its normalized value).

    Parameters
    ----------
    key : str
        The spec's id (``"StbMgG1.roll"``), for the title of the normalized-value fallback.
    spec : workbench.specs.Spec
    result : workbench.specs.SpecResult
        The spec's result at the design's gains.

    Returns
    -------
    Figure
    """
    return draw_window(window_plan(key, spec, result))


def draw_spec_window(ax, spec, result):
    """Draw a spec's window into ``ax``: the plane of :meth:`~workbench.specs.base.Spec.window`
    (or the reason a result is not evaluable) and the title (name, axis, type, level).

    Returns
    -------
    matplotlib.axes.Axes
        ``ax``.

    Raises
    ------
    ValueError
        The spec has no window of its own (its :meth:`window` is None).
    """
    plan = window_plan(getattr(spec, "id", f"{spec.name}.{spec.axis}"), spec, result)
    if plan.window is None and plan.not_evaluable is None:
        raise ValueError(f"{spec.name} has no window of its own (draw its level_bar)")
    return _draw_plan(ax, plan)


def _draw_plan(ax, plan: WindowPlan):
    if plan.not_evaluable is not None:
        ax.text(0.5, 0.5, f"not evaluable at these gains:\n{plan.not_evaluable}",
                ha="center", va="center", wrap=True, transform=ax.transAxes)
        ax.set_xticks([])
        ax.set_yticks([])
    else:
        _DRAW[type(plan.window)](ax, plan.window)
    ax.set_title(plan.title, fontsize=8)
    ax.tick_params(labelsize=7)
    return ax


@styled
def level_bar(normalized: float, title: str = "", ax=None, size=SMALL_SIZE) -> Figure:
    """A one-dimensional spec window in the normalized plane: Level 1 (<= 0), Level 2 (0-1),
    Level 3 (> 1) shaded, the design's value as a marker (the fallback for a spec without its
    own window, and what a check-only scalar spec can reuse).

    Parameters
    ----------
    normalized : float
        The spec's normalized value (Level 1/2 boundary at 0, Level 2/3 at 1).
    ax : matplotlib Axes, optional
        Draw into it instead of a new figure.

    Returns
    -------
    Figure
    """
    if ax is None:
        fig, ax = new_figure((size[0], 1.4))
    else:
        fig = ax.figure
    v = float(normalized)
    lo = min(-1.0, v - 0.25) if math.isfinite(v) else -1.0
    hi = max(2.0, v + 0.25) if math.isfinite(v) else 2.0
    ax.axvspan(lo, 0.0, color=LEVEL_COLORS[1], label="Level 1")
    ax.axvspan(0.0, 1.0, color=LEVEL_COLORS[2], label="Level 2")
    ax.axvspan(1.0, hi, color=LEVEL_COLORS[3], label="Level 3")
    if math.isfinite(v):
        ax.plot([v], [0.5], "D", color="black", markersize=6)
    ax.set_xlim(lo, hi)
    ax.set_ylim(0, 1)
    ax.set_yticks([])
    ax.set_xlabel("Normalized value (-)")
    ax.set_title(title)
    ax.grid(False)
    return fig


# ---------------------------------------------------------------------------- one per window kind
def _level_bands(ax, win: LevelBands) -> None:
    """The value axis split into Level 1/2/3 bands, the design as a marker."""
    b12, b23, x, log = win.level12, win.level23, win.value, win.log
    vals = [v for v in (b12, b23, x) if v is not None and math.isfinite(v)]
    lo, hi = min(vals), max(vals)
    if log and lo > 0:
        lo, hi = lo / 2, hi * 2
    else:
        span = hi - lo or abs(hi) or 1.0
        lo, hi = lo - 0.5 * span, hi + 0.5 * span
    if win.bigger_is_better:
        bands = [(b12, hi, 1), (b23, b12, 2), (lo, b23, 3)]
    else:
        bands = [(lo, b12, 1), (b12, b23, 2), (b23, hi, 3)]
    for a, b, lvl in bands:
        ax.axvspan(a, b, color=LEVEL_COLORS[lvl], lw=0)
        ax.text(math.sqrt(a * b) if log and a > 0 else (a + b) / 2, 0.9, f"L{lvl}", ha="center", fontsize=7)
    if math.isfinite(x):
        ax.plot([x], [0.5], **DESIGN_STYLE)
    if log:
        ax.set_xscale("log")
    ax.set_xlim(lo, hi)
    ax.set_ylim(0, 1)
    ax.set_yticks([])
    ax.set_xlabel(f"{win.label} [{win.unit}]" if win.unit else win.label, fontsize=8)


def _box_regions(ax, win: BoxRegions) -> None:
    """Nested Level boxes (Level 3 everywhere else), the design as a marker."""
    x, y = win.point
    xs = [v for v in (*win.level12[:2], *win.level23[:2], x) if v is not None and np.isfinite(v)]
    ys = [v for v in (*win.level12[2:], *win.level23[2:], y) if v is not None and np.isfinite(v)]
    xlim, ylim = win.xlim, win.ylim
    if xlim is None:
        xlim = (min(xs) / 3, max(xs) * 3) if win.xlog else (min(xs) - 1, max(xs) + 1)
    if ylim is None:
        ylim = (min(0.0, min(ys)), max(ys) * 1.5 + 1e-3)
    ax.add_patch(_rectangle(xlim, ylim, (None, None, None, None), 3))
    ax.add_patch(_rectangle(xlim, ylim, win.level23, 2))
    ax.add_patch(_rectangle(xlim, ylim, win.level12, 1))
    if np.isfinite(x) and np.isfinite(y):
        ax.plot([x], [y], **DESIGN_STYLE)
    if win.xlog:
        ax.set_xscale("log")
    ax.set_xlim(*xlim)
    ax.set_ylim(*ylim)
    ax.set_xlabel(win.xlabel, fontsize=8)
    ax.set_ylabel(win.ylabel, fontsize=8)


def _rectangle(xlim, ylim, box, level):
    """A Level region ``(x0, x1, y0, y1)`` with its unbounded sides at the plane's edge."""
    x0 = box[0] if box[0] is not None else xlim[0]
    x1 = box[1] if box[1] is not None else xlim[1]
    y0 = box[2] if box[2] is not None else ylim[0]
    y1 = box[3] if box[3] is not None else ylim[1]
    return Rectangle((x0, y0), x1 - x0, y1 - y0, color=LEVEL_COLORS[level], lw=0)


def _nichols_zones(ax, win: NicholsZones) -> None:
    """Nested exclusion zones at (-180 deg, 0 dB) (Level 1 outside), the loop's curve on the
    report's phase branch and its worst point."""
    ph, g = loop_phase_deg(win.curve), magnitude_db(win.curve)
    ax.set_facecolor(LEVEL_COLORS[1])
    for gm, pm, lvl in win.zones:
        zx, zy = exclusion_zone_outline(gm, pm, win.shape)
        ax.fill(zx, zy, color=LEVEL_COLORS[lvl], lw=0.5, ec="k")
    ax.plot(ph, g, color=DESIGN_STYLE["color"], lw=1.2)
    if win.worst is not None:
        ax.plot([win.worst[0]], [win.worst[1]], **DESIGN_STYLE)
    ax.set_xlim(-360, 0)
    ax.set_ylim(max(-40, np.nanmin(g) - 3) if g.size else -40, min(40, np.nanmax(g) + 3) if g.size else 40)
    ax.set_xlabel("phase [deg]", fontsize=8)
    ax.set_ylabel("gain [dB]", fontsize=8)


def _line_regions(ax, win: LineRegions) -> None:
    """Level regions between two polylines (worse above), the design as a marker."""
    l12, l23, point = np.asarray(win.line12), np.asarray(win.line23), win.point
    xlim = (min(l12[:, 0].min(), point[0]) - 20, max(l12[:, 0].max(), point[0]) + 20)
    ylim = (min(l12[:, 1].min(), point[1]) - 10, max(l23[:, 1].max(), point[1]) + 10)
    ax.set_facecolor(LEVEL_COLORS[3])
    xs = np.linspace(*xlim, 200)
    y12 = np.interp(xs, l12[:, 0], l12[:, 1])
    y23 = np.interp(xs, l23[:, 0], l23[:, 1])
    ax.fill_between(xs, ylim[0], y12, color=LEVEL_COLORS[1], lw=0)
    ax.fill_between(xs, y12, y23, color=LEVEL_COLORS[2], lw=0)
    if all(np.isfinite(point)):
        ax.plot([point[0]], [point[1]], **DESIGN_STYLE)
    ax.set_xlim(*xlim)
    ax.set_ylim(*ylim)
    ax.set_xlabel(win.xlabel, fontsize=8)
    ax.set_ylabel(win.ylabel, fontsize=8)


def _s_plane_regions(ax, win: SPlaneRegions) -> None:
    """The eigenvalues in the s-plane over the spec's Level regions (real-part bands, or
    damping wedges with the right half plane in Level 3), the band's circles, the active one."""
    if win.real_part_levels is not None:
        b12, b23 = win.real_part_levels
        ax.axvspan(-1e3, b12, color=LEVEL_COLORS[1], lw=0)
        ax.axvspan(b12, b23, color=LEVEL_COLORS[2], lw=0)
        ax.axvspan(b23, 1e3, color=LEVEL_COLORS[3], lw=0)
    if win.damping_levels is not None:
        r = win.radius
        ax.set_facecolor(LEVEL_COLORS[1])
        for z, lvl in zip(win.damping_levels, (2, 3)):
            th = np.arccos(np.clip(z, -1, 1))
            ax.fill([0, -r * np.cos(th), -r * np.cos(th) if z < 1 else 0, 0],
                    [0, r * np.sin(th), r, r], color=LEVEL_COLORS[lvl], lw=0)
            ax.fill([0, -r * np.cos(th), -r * np.cos(th), 0], [0, -r * np.sin(th), -r, -r],
                    color=LEVEL_COLORS[lvl], lw=0)
        ax.axvspan(0, r, color=LEVEL_COLORS[3], lw=0)
    if win.band is not None:
        t = np.linspace(0, 2 * np.pi, 200)
        for rad in win.band:
            ax.plot(rad * np.cos(t), rad * np.sin(t), "k--", lw=0.6)
    lam = np.asarray(win.eigenvalues)
    ax.plot(lam.real, lam.imag, "x", color=DESIGN_STYLE["color"], ms=5)
    if win.active is not None:
        ax.plot([win.active.real], [win.active.imag], **DESIGN_STYLE)
    ax.set_xlabel("real [1/s]", fontsize=8)
    ax.set_ylabel("imag [rad/s]", fontsize=8)
    ax.set_xlim(*win.xlim)
    ax.set_ylim(*win.ylim)


_DRAW = {LevelBands: _level_bands, BoxRegions: _box_regions, NicholsZones: _nichols_zones,
         LineRegions: _line_regions, SPlaneRegions: _s_plane_regions}

__all__ = ["spec_window", "draw_spec_window", "WindowPlan", "window_plan", "draw_window", "level_bar", "DESIGN_STYLE", "WINDOW_SIZE", "LEVEL_BAR_SIZE"]
