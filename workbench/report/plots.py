"""The report's figure primitives and its response figures (matplotlib).

The only plotting layer of the workbench is this package (the spec library describes its windows
as data and draws nothing). This module draws the figures of the design report in the planes
the dissertation uses (Ch. 6) and holds the primitives the other figure modules build on
(:func:`new_figure`, :func:`styled`, :func:`add_legend`, the colours, :func:`magnitude_db`,
:func:`phase_deg` / :func:`loop_phase_deg`, :func:`exclusion_zone_outline`); they are turned into
inline SVG or PNG by :mod:`workbench.report.inline_figures`:

- broken-loop Bode with crossovers and margins marked (Figs 6.11, 6.13, 6.15, 6.17);
- Nichols charts over a frequency range with the exclusion zone(s) around (-180 deg, 0 dB)
  (Figs 6.12, 6.14, 6.16, 6.18): 6 dB / 45 deg in the rigid-body range, 8 dB / 60 deg in the
  structural range (Table 6.1);
- closed-loop response against the command model (Fig. 6.19) and step responses with the
  command model (Fig. 6.20);
- disturbance (sensitivity) responses with DRB and DRP marked (Fig. 6.31);
- strain responses to turbulence with their RMS (Eqn 6.8).

The spec windows are drawn by :mod:`workbench.report.spec_windows`, the DMO sweep figures
(Figs 6.7-6.10) by :mod:`workbench.report.dmo_figures`.

Conventions: frequency in rad/s on a log axis; gain in dB (``20 log10 |H|``, floored at
:data:`MAGNITUDE_FLOOR`); phase in degrees, unwrapped along frequency from a first sample placed
in (-270, 90] deg, so a type-1 loop starts near -90 deg and a command response near 0 deg, and a
loop's phase on the branch of :func:`loop_phase_deg` (its first crossover in (-360, 0]); time in
s. Every design keeps one colour across all figures (:func:`design_color` by its position in the
comparison); the command model is black dashed; exclusion zones are red.

Figures are :class:`matplotlib.figure.Figure` objects made without pyplot (no global state, no
interactive backend, no backend switch; the Agg/SVG canvases are used directly), so this module
is safe to import from any process, worker processes included
(:mod:`workbench.report.figure_jobs`).
"""
from __future__ import annotations

import functools
import math
import pickle
from dataclasses import dataclass
from typing import Sequence

import numpy as np
from matplotlib import rc_context, rcParams
from matplotlib.figure import Figure
from matplotlib.patches import Polygon

from workbench.specs.disturbance import disturbance_rejection
from workbench.specs.rms import rms
from workbench.specs.stability import stability_margins

DEG = 180.0 / math.pi
#: One colour per design in a comparison, by position (colour-blind-safe Okabe-Ito order, with
#: red left out: red marks exclusion zones and Level 3).
DESIGN_COLORS = ("#0072B2", "#E69F00", "#009E73", "#CC79A7", "#56B4E9", "#8C564B", "#F0E442",
                 "#000080")
#: Command-model line style.
COMMAND_MODEL_STYLE = {"color": "black", "linestyle": "--", "linewidth": 1.2}
#: Exclusion-zone fill and edge.
ZONE_STYLE = {"facecolor": "#d62728", "alpha": 0.18, "edgecolor": "#d62728", "linewidth": 1.0}
#: Level 1 / 2 / 3 colours (spec windows and the spec table).
LEVEL_COLORS = {1: "#cfe8cf", 2: "#fbe3a6", 3: "#f4b6b6"}
#: Smallest magnitude a figure draws (-400 dB): a zero of the response stays on the plot (the one
#: dB floor of every figure, spec windows included).
MAGNITUDE_FLOOR = 1e-20
#: Default figure sizes, in.
BODE_SIZE = (6.4, 4.6)
SMALL_SIZE = (3.2, 2.6)
#: The report's matplotlib settings (fonts, grid, lines), applied while figures are built and drawn.
REPORT_RC = {"svg.fonttype": "none", "font.size": 8.0, "axes.titlesize": 9.0, "axes.labelsize": 8.0,
       "legend.fontsize": 7.0, "xtick.labelsize": 7.0, "ytick.labelsize": 7.0,
       "axes.grid": True, "grid.alpha": 0.35, "grid.linewidth": 0.5, "lines.linewidth": 1.3,
       "path.simplify": True, "path.simplify_threshold": 0.2}

#: Ticks (major, minor) a template figure holds per axis: the x axis, a log x axis, the y axis.
TEMPLATE_TICKS = {"x": (10, 1), "log": (8, 36), "y": (10, 1)}
_templates: dict = {}


def styled(func):
    """Decorator: run a figure builder inside the report's rc settings (fonts, grid), so legends
    and ticks created anywhere in it use them (every figure function of the report uses it)."""
    @functools.wraps(func)
    def wrapper(*args, **kwargs):
        with rc_context(REPORT_RC):
            return func(*args, **kwargs)
    return wrapper


def design_color(index: int) -> str:
    """Colour of the design at position ``index`` of a comparison (cycles after 8)."""
    return DESIGN_COLORS[int(index) % len(DESIGN_COLORS)]


# ---------------------------------------------------------------------------- data holders
@dataclass(frozen=True)
class Curve:
    """One labelled SISO frequency response to draw.

    Attributes
    ----------
    label : str
        Legend text (the design name, or ``"Command model"``).
    w : ndarray (nw,)
        Frequencies, rad/s, increasing.
    value : ndarray complex (nw,)
        Response, units of the path (output per input).
    color : str
        Matplotlib colour.
    linestyle : str
        Matplotlib line style.
    legend_note : str, optional
        Text the legend shows after the label instead of the margins the Bode figure would find on
        the sampled curve itself (the report passes the specs' margins, in their convention).
    """

    label: str
    w: np.ndarray
    value: np.ndarray
    color: str = DESIGN_COLORS[0]
    linestyle: str = "-"
    legend_note: str | None = None

    def __post_init__(self):
        w = np.asarray(self.w, dtype=float).ravel()
        v = np.asarray(self.value, dtype=complex).ravel()
        if w.shape != v.shape:
            raise ValueError(f"curve {self.label!r}: {w.size} frequencies but {v.size} values")
        object.__setattr__(self, "w", w)
        object.__setattr__(self, "value", v)

    def within(self, w_range) -> "Curve":
        """The part of the curve with ``w_range[0] <= w <= w_range[1]`` (rad/s)."""
        if w_range is None:
            return self
        keep = (self.w >= w_range[0]) & (self.w <= w_range[1])
        return Curve(self.label, self.w[keep], self.value[keep], self.color, self.linestyle)


@dataclass(frozen=True)
class TimeTrace:
    """One labelled time history.

    Attributes
    ----------
    label : str
    t : ndarray
        Time, s.
    y : ndarray
        Response, units stated by the figure's axis label.
    color, linestyle : str
    """

    label: str
    t: np.ndarray
    y: np.ndarray
    color: str = DESIGN_COLORS[0]
    linestyle: str = "-"


@dataclass(frozen=True)
class ExclusionZone:
    """A Nichols exclusion zone around (-180 deg + k 360 deg, 0 dB).

    Attributes
    ----------
    gm_db : float
        Half-height in gain, dB (the gain-margin requirement).
    pm_deg : float
        Half-width in phase, deg (the phase-margin requirement).
    shape : {"ellipse", "diamond"}
        Same reading as :func:`workbench.specs.nichols.nichols_gauge`.
    label : str
        Legend text.
    """

    gm_db: float
    pm_deg: float
    shape: str = "ellipse"
    label: str = ""

    def outline(self, center_deg: float = -180.0, n: int = 181):
        """Boundary of the zone: ``(phase_deg, gain_db)`` arrays of ``n`` points, closed."""
        return exclusion_zone_outline(self.gm_db, self.pm_deg, self.shape, center_deg, n)


# ---------------------------------------------------------------------------- conversions
def magnitude_db(value) -> np.ndarray:
    """``20 log10 |value|`` in dB, floored at :data:`MAGNITUDE_FLOOR` (-400 dB) for zeros."""
    return 20.0 * np.log10(np.maximum(np.abs(np.asarray(value, dtype=complex)), MAGNITUDE_FLOOR))


def phase_deg(value) -> np.ndarray:
    """Phase in degrees, unwrapped along the samples, the first sample placed in (-270, 90]."""
    ph = np.unwrap(np.angle(np.asarray(value, dtype=complex))) * DEG
    if ph.size:
        first = ph[0]
        target = first - 360.0 * math.floor((first + 270.0) / 360.0)
        if target <= -270.0:
            target += 360.0
        ph = ph + (target - first)
    return ph


def loop_phase_deg(value) -> np.ndarray:
    """Phase of a loop transfer in degrees, unwrapped, on the branch that puts the phase at the
    first gain crossover (``|L| = 1``) in (-360, 0] deg, so the critical point it is measured
    against is drawn at -180 deg (as in Figs 6.11-6.18); :func:`phase_deg` if it never crosses."""
    value = np.asarray(value, dtype=complex)
    ph = phase_deg(value)
    mag = np.abs(value)
    idx = np.nonzero((mag[:-1] - 1.0) * (mag[1:] - 1.0) <= 0)[0]
    if idx.size:
        p = ph[idx[0]]
        ph = ph - 360.0 * math.floor(p / 360.0) - (360.0 if p - 360.0 * math.floor(p / 360.0) > 0 else 0.0)
    return ph


def exclusion_zone_outline(gm_db: float, pm_deg: float, shape: str = "ellipse",
                           center_deg: float = -180.0, n: int = 181):
    """Boundary of a Nichols exclusion zone, the curve where the zone gauge equals 1.

    Ellipse: ``(dphase/pm)^2 + (gain/gm)^2 = 1``; diamond: ``|dphase|/pm + |gain|/gm = 1`` (the
    straight lines through (-180 +- pm, 0) and (-180, +- gm)), ``dphase`` measured from
    ``center_deg``. Both pass through the four points (center +- pm, 0 dB) and (center, +- gm).

    Parameters
    ----------
    gm_db, pm_deg : float
        Half-height (dB) and half-width (deg); positive.
    shape : {"ellipse", "diamond"}
    center_deg : float
        Phase of the critical point, deg (-180 + k 360).
    n : int
        Points on the outline.

    Returns
    -------
    phase_deg, gain_db : ndarray (n,)
    """
    if not (gm_db > 0 and pm_deg > 0):
        raise ValueError(f"exclusion zone needs positive gm_db and pm_deg, got {gm_db}, {pm_deg}")
    t = np.linspace(0.0, 2.0 * np.pi, n)
    c, s = np.cos(t), np.sin(t)
    if shape == "ellipse":
        x, y = c, s
    elif shape == "diamond":
        r = 1.0 / (np.abs(c) + np.abs(s))
        x, y = r * c, r * s
    else:
        raise ValueError(f"unknown exclusion-zone shape {shape!r} (use 'ellipse' or 'diamond')")
    return center_deg + pm_deg * x, gm_db * y


# ---------------------------------------------------------------------------- figures
def new_figure(size=BODE_SIZE, nrows: int = 1, ncols: int = 1, sharex: bool = False,
               margins_in=(0.62, 0.12, 0.45, 0.36), hspace: float = 0.12, log_x: bool = False):
    """A pyplot-free figure and its axes (array when more than one), sizes in inches.

    The margins are fixed (``left, right, bottom, top`` in inches) rather than computed by a
    layout engine: constrained layout measured every tick label of every figure and was half
    of the report's generation time. ``log_x`` says the x axis will be made logarithmic (by
    :func:`_freq_axis`, after the curves are drawn, as matplotlib then slices long curves to the
    view): the template then holds the minor ticks a log axis draws.

    Each layout is built once per process and kept pickled with :data:`TEMPLATE_TICKS` ticks on
    every axis: a figure unpickles in a third of the time it takes to build, and so do its ticks
    (matplotlib builds a tick, two lines, a grid line and two labels, for every location drawn
    and draws only as many as it locates), so the figure drawn is the same.
    """
    with rc_context(REPORT_RC):
        key = (tuple(size), nrows, ncols, sharex, tuple(margins_in), hspace, log_x,
               tuple((k, repr(v)) for k, v in sorted(rcParams.items())))
        blob = _templates.get(key)
        if blob is None:
            fig = Figure(figsize=size)
            fig.subplots(nrows, ncols, sharex=sharex, squeeze=True)
            left, right, bottom, top = margins_in
            fig.subplots_adjust(left=left / size[0], right=1.0 - right / size[0], bottom=bottom / size[1],
                                top=1.0 - top / size[1], hspace=hspace, wspace=0.3)
            for ax in fig.axes:
                for axis, (major, minor) in ((ax.xaxis, TEMPLATE_TICKS["log" if log_x else "x"]),
                                             (ax.yaxis, TEMPLATE_TICKS["y"])):
                    axis.get_major_ticks(major)
                    axis.get_minor_ticks(minor)
            blob = _templates[key] = pickle.dumps(fig)
        fig = pickle.loads(blob)
    axes = fig.axes
    return fig, (axes[0] if len(axes) == 1 else np.array(axes, dtype=object).reshape(nrows, ncols).squeeze())


# ---------------------------------------------------------------------------- helpers
def _freq_axis(ax, w_range=None):
    from matplotlib.ticker import FuncFormatter, NullFormatter

    ax.set_xscale("log")
    # plain decade labels (0.1, 1, 10): mathtext 10^k labels cost a parser run per figure
    ax.xaxis.set_major_formatter(FuncFormatter(lambda x, _: f"{x:g}"))
    ax.xaxis.set_minor_formatter(NullFormatter())
    ax.set_xlabel("Frequency (rad/s)")
    if w_range is not None:
        ax.set_xlim(*w_range)


def add_legend(ax, **kw):
    """The report's legend on ``ax`` (framed, ``loc`` default "best"), if anything is labelled."""
    handles, labels = ax.get_legend_handles_labels()
    if handles:
        ax.legend(loc=kw.pop("loc", "best"), frameon=True, framealpha=0.85, **kw)


def _margins(curve: Curve, w_range):
    """Every crossing of a sampled loop (:func:`workbench.specs.stability.stability_margins` on
    the data)."""
    c = curve.within(w_range)
    if c.w.size < 2:
        return None
    return stability_margins((c.w, c.value), w_range=(c.w[0], c.w[-1]))


def _interp_phase(curve: Curve, w0: float, ph=None) -> float:
    ph = phase_deg(curve.value) if ph is None else ph
    return float(np.interp(math.log(w0), np.log(curve.w), ph))


def _loop_phase_within(curve: Curve, w_range):
    """Loop phase on the branch fixed by the whole curve, then restricted to ``w_range``."""
    ph = loop_phase_deg(curve.value)
    if w_range is None:
        return ph
    return ph[(curve.w >= w_range[0]) & (curve.w <= w_range[1])]


def _interp_db(curve: Curve, w0: float) -> float:
    return float(np.interp(math.log(w0), np.log(curve.w), magnitude_db(curve.value)))


# ---------------------------------------------------------------------------- Bode
@styled
def bode(curves: Sequence[Curve], title: str = "", w_range=None, mark_margins: bool = True,
         magnitude_unit: str = "dB", size=BODE_SIZE) -> Figure:
    """Broken-loop Bode plot (gain dB and phase deg against rad/s) with margins marked.

    For each curve, every gain crossover (``|L| = 1``) is marked with a circle on the 0 dB
    line, the phase margin as a vertical segment from -180 deg (+k 360) to the phase at the
    crossover, and every gain margin as a vertical segment on the gain plot from 0 dB to the
    gain at the phase crossover (``arg L = -180 deg``). The legend names the smallest margins.

    Parameters
    ----------
    curves : sequence of Curve
        Loop transfers ``L`` (negative feedback, closed loop ``1/(1+L)``).
    title : str
    w_range : (float, float), optional
        Frequency axis limits, rad/s.
    mark_margins : bool
        Draw crossover and margin marks.
    magnitude_unit : str
        Unit shown on the gain axis (``"dB"``).
    size : (float, float)
        Figure size, in.

    Returns
    -------
    Figure
    """
    fig, (ax_m, ax_p) = new_figure(size, 2, 1, sharex=True, log_x=True)
    for c in curves:
        cw = c.within(w_range)
        ph = _loop_phase_within(c, w_range)
        label = c.label
        if mark_margins and cw.w.size >= 2:
            m = _margins(cw, None)
            if m is not None:
                parts = []
                if m["crossover_frequencies"].size:
                    parts.append(f"ωc {m['phase_margin_frequency']:.3g} rad/s, "
                                 f"PM {m['phase_margin_deg']:.3g}°")
                for key in ("gain_margin_upper", "gain_margin_lower"):
                    if math.isfinite(m[f"{key}_db"]):
                        parts.append(f"GM {m[f'{key}_db']:+.3g} dB @ {m[f'{key}_frequency']:.3g} rad/s")
                if c.legend_note is not None:
                    label = f"{c.label} ({c.legend_note})"
                elif parts:
                    label = f"{c.label} ({'; '.join(parts)})"
                for wc in m["crossover_frequencies"]:
                    p = float(np.interp(math.log(wc), np.log(cw.w), ph))
                    ref = -180.0 + 360.0 * round((p + 180.0) / 360.0)
                    ax_m.plot([wc], [0.0], "o", color=c.color, markersize=4, markerfacecolor="none")
                    ax_p.plot([wc, wc], [ref, p], color=c.color, linewidth=2.2, alpha=0.7)
                for w180 in m["gain_margin_frequencies"]:
                    g = _interp_db(cw, w180)
                    ax_m.plot([w180, w180], [0.0, g], color=c.color, linewidth=2.2, alpha=0.7)
                    ax_p.plot([w180], [_interp_phase(cw, w180, ph)], "s", color=c.color,
                              markersize=3.5, markerfacecolor="none")
        ax_m.plot(cw.w, magnitude_db(cw.value), color=c.color, linestyle=c.linestyle, label=label)
        ax_p.plot(cw.w, ph, color=c.color, linestyle=c.linestyle)
    ax_m.axhline(0.0, color="0.3", linewidth=0.8)
    lo, hi = ax_p.get_ylim()
    for k in range(math.floor((lo + 180) / 360), math.ceil((hi + 180) / 360) + 1):
        ax_p.axhline(-180.0 + 360.0 * k, color="0.3", linewidth=0.8)
    ax_p.set_ylim(lo, hi)
    return _finish_gain_phase(fig, ax_m, ax_p, f"Gain ({magnitude_unit})", w_range, title)


def _finish_gain_phase(fig, ax_m, ax_p, gain_label: str, w_range, title: str):
    """Labels, frequency axis, title and legend shared by the gain/phase figures."""
    ax_m.set_ylabel(gain_label)
    ax_p.set_ylabel("Phase (deg)")
    _freq_axis(ax_p, w_range)
    ax_m.set_title(title)
    add_legend(ax_m, loc="lower left")
    return fig


# ---------------------------------------------------------------------------- Nichols
@styled
def nichols(curves: Sequence[Curve], zones: Sequence[ExclusionZone] = (), w_range=None,
            title: str = "", size=(4.4, 3.8), mark_frequencies: Sequence[float] = ()) -> Figure:
    """Nichols chart (gain dB against phase deg) over a frequency range, with exclusion zones.

    Each zone is drawn around every critical point (-180 deg + k 360 deg, 0 dB) inside the
    phase span of the curves (at least the one nearest them), so a curve whose unwrapped phase
    has run to -540 deg meets its zone there (as in Fig. 6.18 of the dissertation).

    Parameters
    ----------
    curves : sequence of Curve
        Loop transfers.
    zones : sequence of ExclusionZone
        Drawn outermost first.
    w_range : (float, float), optional
        Frequency range of the curves, rad/s (the title states it).
    title : str
    size : (float, float)
        Figure size, in.
    mark_frequencies : sequence of float
        Frequencies (rad/s) to mark with a dot on each curve.

    Returns
    -------
    Figure
    """
    fig, ax = new_figure(size)
    spans = []
    for c in curves:
        cw = c.within(w_range)
        if cw.w.size == 0:
            continue
        ph, g = _loop_phase_within(c, w_range), magnitude_db(cw.value)
        spans.append((ph.min(), ph.max()))
        ax.plot(ph, g, color=c.color, linestyle=c.linestyle, label=c.label)
        ax.plot(ph[:1], g[:1], "o", color=c.color, markersize=3)  # start of the range
        for wm in mark_frequencies:
            if cw.w[0] <= wm <= cw.w[-1]:
                ax.plot([_interp_phase(cw, wm, ph)], [_interp_db(cw, wm)], ".", color=c.color)
    if spans:
        lo, hi = min(s[0] for s in spans), max(s[1] for s in spans)
    else:
        lo, hi = -270.0, -90.0
    k_lo = math.ceil((lo + 180.0) / 360.0 - 0.5)
    k_hi = math.floor((hi + 180.0) / 360.0 + 0.5)
    centers = [-180.0 + 360.0 * k for k in range(min(k_lo, k_hi), max(k_lo, k_hi) + 1)]
    for zone in sorted(zones, key=lambda z: -z.gm_db * z.pm_deg):
        for i, ctr in enumerate(centers):
            x, y = zone.outline(ctr)
            ax.add_patch(Polygon(np.column_stack([x, y]), closed=True, **ZONE_STYLE,
                                 label=(zone.label or f"exclusion zone {zone.gm_db:g} dB / "
                                        f"{zone.pm_deg:g}°") if i == 0 else None))
        for ctr in centers:
            ax.plot([ctr], [0.0], "+", color="#d62728", markersize=6)
    ax.set_xlabel("Phase (deg)")
    ax.set_ylabel("Gain (dB)")
    rng = f" ({w_range[0]:g}–{w_range[1]:g} rad/s)" if w_range is not None else ""
    ax.set_title(f"{title}{rng}")
    ax.autoscale_view()
    add_legend(ax, loc="best")
    return fig


# ---------------------------------------------------------------------------- closed loop
@styled
def command_response(curves: Sequence[Curve], command_model: Curve | Sequence[Curve] | None = None,
                     title: str = "", magnitude_unit: str = "deg/in", scale: float = DEG,
                     w_range=None, size=BODE_SIZE) -> Figure:
    """Closed-loop response to the pilot's stick against the command model (Fig. 6.19).

    Parameters
    ----------
    curves : sequence of Curve
        Stick -> response, in the path's SI-like units (e.g. rad/in).
    command_model : Curve or sequence of Curve, optional
        The command model with its equivalent delay, same units (black dashed; one per design
        when they differ).
    magnitude_unit : str
        Unit of ``|scale * H|`` on the gain axis (``"deg/in"``, ``"deg/s/in"``, ``"ft/s/in"``);
        the gain is ``20 log10 |scale H|`` dB re 1 of that unit.
    scale : float
        Factor applied before taking the gain (180/pi turns rad into deg).
    w_range : (float, float), optional
        Frequency limits, rad/s.

    Returns
    -------
    Figure
    """
    fig, (ax_m, ax_p) = new_figure(size, 2, 1, sharex=True, log_x=True)
    models = [] if command_model is None else (
        [command_model] if isinstance(command_model, Curve) else list(command_model))
    for c in list(curves):
        cw = c.within(w_range)
        ax_m.plot(cw.w, magnitude_db(scale * cw.value), color=c.color, linestyle=c.linestyle,
                  label=c.label)
        ax_p.plot(cw.w, phase_deg(cw.value), color=c.color, linestyle=c.linestyle)
    for i, m in enumerate(models):
        mw = m.within(w_range)
        style = dict(COMMAND_MODEL_STYLE)
        if len(models) > 1:
            style["color"] = m.color
            style["linestyle"] = ":"
        ax_m.plot(mw.w, magnitude_db(scale * mw.value), label=m.label, **style)
        ax_p.plot(mw.w, phase_deg(mw.value), **style)
    return _finish_gain_phase(fig, ax_m, ax_p, f"Gain (dB re 1 {magnitude_unit})", w_range, title)


@styled
def step_responses(traces: Sequence[TimeTrace], command: TimeTrace | Sequence[TimeTrace] | None = None,
                   title: str = "", ylabel: str = "Response", size=(6.4, 3.0)) -> Figure:
    """Step responses of the designs with the command model's (Fig. 6.20).

    Parameters
    ----------
    traces : sequence of TimeTrace
        The closed-loop responses (units in ``ylabel``).
    command : TimeTrace or sequence, optional
        Command-model response(s) (black dashed).
    ylabel : str
        Axis label with units, e.g. ``"Roll attitude (deg)"``.

    Returns
    -------
    Figure
    """
    fig, ax = new_figure(size)
    for tr in traces:
        ax.plot(tr.t, tr.y, color=tr.color, linestyle=tr.linestyle, label=tr.label)
    cmds = [] if command is None else ([command] if isinstance(command, TimeTrace) else list(command))
    for i, tr in enumerate(cmds):
        style = dict(COMMAND_MODEL_STYLE)
        if len(cmds) > 1:
            style.update(color=tr.color, linestyle=":")
        ax.plot(tr.t, tr.y, label=tr.label, **style)
    ax.set_xlabel("Time (s)")
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    add_legend(ax, loc="best")
    return fig


# ---------------------------------------------------------------------------- disturbance, turbulence
@styled
def disturbance_responses(curves: Sequence[Curve], title: str = "", w_range=None,
                          size=(6.4, 3.2), drb_requirement: float | None = None,
                          drp_requirement_db: float | None = None) -> Figure:
    """Output-disturbance (sensitivity) gain with DRB and DRP marked (Fig. 6.31).

    DRB is where ``|S|`` first rises through -3 dB, DRP the peak of ``|S|``
    (:func:`workbench.specs.disturbance.disturbance_rejection` on the sampled data).

    Parameters
    ----------
    curves : sequence of Curve
        Sensitivities (dimensionless).
    drb_requirement : float, optional
        Level 1 minimum DRB, rad/s (drawn as a vertical line).
    drp_requirement_db : float, optional
        Level 1 maximum DRP, dB (drawn as a horizontal line).

    Returns
    -------
    Figure
    """
    fig, ax = new_figure(size, log_x=True)
    for c in curves:
        cw = c.within(w_range)
        label = c.label
        if cw.w.size >= 2:
            d = disturbance_rejection((cw.w, cw.value), w_range=(cw.w[0], cw.w[-1]))
            label = f"{c.label} (DRB {d['drb']:.3g} rad/s, DRP {d['drp_db']:.3g} dB)"
            ax.plot([d["drb"]], [-3.0], "o", color=c.color, markersize=4, markerfacecolor="none")
            ax.plot([d["drp_frequency"]], [d["drp_db"]], "^", color=c.color, markersize=4)
        ax.plot(cw.w, magnitude_db(cw.value), color=c.color, linestyle=c.linestyle, label=label)
    ax.axhline(-3.0, color="0.3", linewidth=0.8, linestyle=":")
    if drb_requirement is not None:
        ax.axvline(drb_requirement, color="#d62728", linewidth=0.9, linestyle="--",
                   label=f"DRB requirement {drb_requirement:g} rad/s")
    if drp_requirement_db is not None:
        ax.axhline(drp_requirement_db, color="#d62728", linewidth=0.9, linestyle="-.",
                   label=f"DRP requirement {drp_requirement_db:g} dB")
    ax.set_ylabel("Disturbance response gain (dB)")
    _freq_axis(ax, w_range)
    ax.set_title(title)
    add_legend(ax, loc="lower right")
    return fig


@styled
def strain_responses(curves: Sequence[Curve], title: str = "", unit: str = "strain per unit gust",
                     w_range=None, rms_range=(1.0, 100.0), size=(6.4, 3.2)) -> Figure:
    """Gain of turbulence -> wing-root strain, with each design's RMS in the legend.

    The RMS is Eqn 6.8, ``sqrt((1/pi) int |H|^2 dw)`` over ``rms_range`` (unit-intensity white
    input; :func:`workbench.specs.rms.rms` on the sampled data); the integration range is
    shaded.

    Parameters
    ----------
    curves : sequence of Curve
        Turbulence -> strain responses.
    unit : str
        Unit of ``|H|`` (for the axis label).
    rms_range : (float, float)
        Integration range, rad/s.

    Returns
    -------
    Figure
    """
    fig, ax = new_figure(size, log_x=True)
    for c in curves:
        cw = c.within(w_range)
        label = c.label
        inside = cw.within(rms_range)
        if inside.w.size >= 2:
            label = f"{c.label} (RMS {rms((inside.w, inside.value), w_range=(inside.w[0], inside.w[-1]))['rms']:.3g})"
        ax.plot(cw.w, magnitude_db(cw.value), color=c.color, linestyle=c.linestyle, label=label)
    ax.axvspan(*rms_range, color="0.5", alpha=0.06, linewidth=0)
    ax.set_ylabel(f"Gain (dB re 1 {unit})")
    _freq_axis(ax, w_range)
    ax.set_title(title)
    add_legend(ax, loc="best")
    return fig
