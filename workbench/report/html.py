"""The self-contained HTML design report (one file; inline CSS and SVG; no network, no script).

``write_report([dir])`` renders one design; ``write_report([dir1, dir2, ...])`` a comparison in
which every figure overlays the designs (one colour each, the same in every figure, legend
naming each) and a key-figures table compares them like Tables 6.3-6.4 of the dissertation.
Designs on different plants may be compared; the page says so and every label carries its
plant.

Sections: summary (plant, architecture, free/fixed/tied gains, stage history with the worst
value per iteration, timings, versions); the spec table grouped by type (hard, soft, summed,
check) with raw and normalized values and the Level colour-coded; the spec windows (each spec's
own CONDUIT-style figure); per axis the broken-loop Bode, Nichols charts over the rigid-body
and the structural range with their exclusion zones, the command response against the command
model, step responses with the command model and the disturbance response; strain responses to
turbulence; the DMO figures when the directory holds ``dmo.csv``.

The page is assembled from figure jobs (:mod:`workbench.report.figure_jobs`) salted by their
order in the page, drawn by worker processes when there are idle CPUs (they start before the
result is collected) and in this process otherwise: the same bytes either way.
"""
from __future__ import annotations

import dataclasses
import html as _html
import math
import time
from pathlib import Path
from typing import Sequence

import numpy as np

from workbench.config import atomic_write, check_writable
from workbench.errors import WorkbenchError
from workbench.report import plots as P
from workbench.report.dmo_figures import dmo_figures, dmo_moving_gains
from workbench.report.figure_jobs import FigureJob, FigureRenderer, JobFailure
from workbench.report.simulation_section import simulation_section
from workbench.report.spec_windows import draw_window, window_plan
from workbench.report.data import RMS_RANGE, DesignView, axis_rule_units, collect

SPEC_TYPE_ORDER = ("hard", "soft", "summed", "check")
#: Figures whose SVG exceeds this many bytes are inlined as PNG instead.
MAX_SVG_BYTES = 700_000

_TEMPLATE = r"""<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>{{ title }}</title>
<style>
body { font-family: -apple-system, "Segoe UI", Helvetica, Arial, sans-serif; margin: 0 auto;
       max-width: 1200px; padding: 0 1.2em 3em; color: #222; line-height: 1.4; }
h1 { font-size: 1.5em; border-bottom: 2px solid #0072B2; padding-bottom: .2em; }
h2 { font-size: 1.2em; margin-top: 2em; border-bottom: 1px solid #ccc; }
h3 { font-size: 1.05em; margin-top: 1.4em; }
table { border-collapse: collapse; margin: .6em 0; font-size: .85em; }
th, td { border: 1px solid #ccc; padding: .2em .5em; text-align: left; vertical-align: top; }
th { background: #f2f2f2; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
td.level1 { background: {{ level_colors[1] }}; } td.level2 { background: {{ level_colors[2] }}; }
td.level3 { background: {{ level_colors[3] }}; }
.swatch { display: inline-block; width: .9em; height: .9em; vertical-align: -.1em;
          margin-right: .3em; border-radius: 2px; }
.note { background: #fff6d6; border-left: 4px solid #e6b800; padding: .4em .8em; margin: .6em 0; }
.fail { background: #fde2e2; border-left: 4px solid #d62728; padding: .4em .8em; }
.ok { background: #e3f3e3; border-left: 4px solid #2a9d2a; padding: .4em .8em; }
.grid { display: flex; flex-wrap: wrap; gap: .8em; }
figure.plot { margin: .4em 0; padding: 0; }
figure.plot figcaption { font-size: .8em; color: #555; }
.grid figure.plot { width: 360px; }
.wide figure.plot { width: 100%; max-width: 760px; }
pre { background: #f7f7f7; padding: .6em; font-size: .8em; overflow-x: auto; }
nav a { margin-right: 1em; }
</style>
</head>
<body>
<h1>{{ title }}</h1>
<nav>{% for id, name in toc %}<a href="#{{ id }}">{{ name }}</a>{% endfor %}</nav>
{% for note in notes %}<p class="note">{{ note }}</p>{% endfor %}

<h2 id="summary">Summary</h2>
<table>
<tr><th>Design</th><th>Plant</th><th>Axes</th><th>Result</th><th>Outcome</th><th>Total time (s)</th></tr>
{% for d in designs %}
<tr><td><span class="swatch" style="background:{{ d.color }}"></span>{{ d.label }}</td><td>{{ d.plant }}</td>
<td>{{ d.axes|join(", ") }}</td><td>{{ d.directory }}</td>
<td class="{{ 'level1' if d.success else 'level3' }}">{{ d.message }}</td><td class="num">{{ d.total_time }}</td></tr>
{% endfor %}
</table>
{% for d in designs %}
<h3>{{ d.label }}: gains</h3>
<table>
<tr><th>Gain</th><th>Role</th><th>Initial</th><th>Final</th></tr>
{% for g in d.gains %}<tr><td>{{ g.name }}</td><td>{{ g.role }}</td><td class="num">{{ g.initial }}</td><td class="num">{{ g.value }}</td></tr>
{% endfor %}
</table>
<p>Initial gains from: {{ d.initial_source }}.</p>
{% if d.failing %}<p class="fail">Specs not in Level 1: {{ d.failing }}</p>{% endif %}
<h3>{{ d.label }}: optimisation stages</h3>
<table>
<tr><th>Stage</th><th>Status</th><th>Iterations</th><th>Evaluations</th><th>Wall time (s)</th><th>Reached Level 1</th><th>Worst value per iteration (normalized)</th></tr>
{% for s in d.stages %}<tr><td>{{ s.stage }}</td><td>{{ s.status }}</td><td class="num">{{ s.iterations }}</td><td class="num">{{ s.evaluations }}</td>
<td class="num">{{ s.wall_time }}</td><td>{{ s.reached }}</td><td>{{ s.history }}</td></tr>
{% endfor %}
</table>
<h3>{{ d.label }}: timings and versions</h3>
<table><tr>{% for k, v in d.timings %}<th>{{ k }}</th>{% endfor %}</tr>
<tr>{% for k, v in d.timings %}<td class="num">{{ v }}</td>{% endfor %}</tr></table>
<table><tr>{% for k, v in d.versions %}<th>{{ k }}</th>{% endfor %}</tr>
<tr>{% for k, v in d.versions %}<td>{{ v }}</td>{% endfor %}</tr></table>
{% if d.architecture %}<details><summary>Architecture ({{ d.design_file }})</summary><pre>{{ d.architecture }}</pre></details>{% endif %}
{% endfor %}
<div class="wide">{{ stage_figure|safe }}</div>

{% if key_table %}
<h2 id="key-figures">Key figures</h2>
<p>Like Tables 6.3–6.4 of the dissertation. Rigid-body margins: requirement 6 dB / 45°;
structural-range margins: 8 dB / 60°; “–” where the loop has no crossing in the range.</p>
<table>
<tr><th>Figure</th>{% for d in designs %}<th><span class="swatch" style="background:{{ d.color }}"></span>{{ d.label }}</th>{% endfor %}</tr>
{% for row in key_table %}<tr><td>{{ row.name }}</td>{% for v in row['values'] %}<td class="num">{{ v }}</td>{% endfor %}</tr>
{% endfor %}
</table>
{% endif %}

<h2 id="specs">Specifications</h2>
{% for group in spec_groups %}
<h3>{{ group.type }} specs</h3>
<table>
<tr><th>Spec</th><th>Axis</th>{% for d in designs %}<th>{{ d.label }}: raw</th><th>normalized</th><th>Level</th>{% endfor %}</tr>
{% for row in group.rows %}<tr><td>{{ row.name }}</td><td>{{ row.axis }}</td>
{% for c in row.cells %}<td>{{ c.raw }}</td><td class="num {{ c.cls }}">{{ c.normalized }}</td><td class="num {{ c.cls }}">{{ c.level }}</td>{% endfor %}</tr>
{% endfor %}
</table>
{% endfor %}

<h2 id="windows">Spec windows</h2>
{% for d in designs %}
<h3>{{ d.label }}</h3>
<div class="grid">{% for f in d.windows %}{{ f|safe }}{% endfor %}</div>
{% endfor %}

{% for a in axes %}
<h2 id="axis-{{ a.name }}">Axis: {{ a.name }}</h2>
{% for f in a.figures %}{{ f|safe }}{% endfor %}
{% endfor %}

{% if strain_figures %}
<h2 id="strain">Strain response to turbulence</h2>
{% for f in strain_figures %}{{ f|safe }}{% endfor %}
{% endif %}
{{ simulation|safe }}

{% for d in designs %}{% if d.dmo %}
<h2 id="dmo-{{ loop.index }}">Design margin optimisation: {{ d.label }} ({{ d.dmo.spec_keys }})</h2>
<p>DMO specs: {{ d.dmo.specs }}.</p>
<p class="{{ 'ok' if d.dmo.complete else 'note' }}" data-kind="dmo-status">{{ d.dmo.status }}</p>
<table data-kind="dmo-table">
<tr>{% for h in d.dmo.header %}<th>{{ h }}</th>{% endfor %}</tr>
{% for row in d.dmo.rows %}<tr>{% for c in row %}<td class="num">{{ c }}</td>{% endfor %}</tr>
{% endfor %}
</table>
<div class="grid">{% for f in d.dmo.figures %}{{ f|safe }}{% endfor %}</div>
{% endif %}{% endfor %}

<p style="font-size:.75em;color:#777">Generated by workbench {{ version }} in {{ elapsed }} s.</p>
</body>
</html>
"""


def _fmt(x, digits: int = 3) -> str:
    if x is None:
        return "–"
    if isinstance(x, bool):
        return "yes" if x else "no"
    if isinstance(x, (int, np.integer)):
        return str(int(x))
    try:
        x = float(x)
    except (TypeError, ValueError):
        return str(x)
    if not math.isfinite(x):
        return "–" if math.isnan(x) else ("∞" if x > 0 else "−∞")
    return f"{x:.{digits}g}"


def _fmt_raw(raw) -> str:
    if isinstance(raw, dict):
        return ", ".join(f"{k}={_fmt(v)}" for k, v in raw.items() if not isinstance(v, (list, dict)))
    return _fmt(raw, 4)


def _figure(body: str, kind: str, caption: str, axis: str = "", labels: Sequence[str] = ()) -> str:
    """A figure's inline SVG or PNG as ``<figure class="plot">`` with data attributes naming what
    it shows (the designs overlaid, for the comparison check)."""
    attrs = f'data-kind="{_html.escape(kind)}" data-axis="{_html.escape(axis)}"'
    if labels:
        attrs += f' data-designs="{_html.escape("|".join(labels))}"'
    return (f'<figure class="plot" {attrs}>{body}<figcaption>{_html.escape(caption)}</figcaption></figure>')


class _Slot:
    """A figure of the page, filled in once its job has been rendered (jinja2 inserts it through
    ``__html__``); the DMO slot holds all of a design's DMO figures."""

    def __init__(self, kind: str, caption: str, axis: str, labels: Sequence[str]):
        self.kind, self.caption, self.axis, self.labels = kind, caption, axis, list(labels)
        self.body = None

    def __html__(self) -> str:
        if isinstance(self.body, list):
            return "".join(_figure(b, self.kind, title, self.axis, self.labels) for title, b in self.body)
        return _figure(self.body, self.kind, self.caption, self.axis, self.labels)


class _PageFigures:
    """The page's figure jobs in page order; their SVG ids are salted by that order, so the page
    is the same bytes however (and in whichever process) the figures are drawn."""

    def __init__(self):
        self.jobs: list[FigureJob] = []
        self.slots: list[_Slot] = []

    def add(self, draw, *args, kind: str, caption: str, axis: str = "", labels: Sequence[str] = (),
            error=None, **kwargs) -> _Slot:
        self.jobs.append(FigureJob(draw, args, kwargs, f"fig{len(self.jobs)}", caption, MAX_SVG_BYTES, error))
        self.slots.append(_Slot(kind, caption, axis, labels))
        return self.slots[-1]

    def fill(self, renderer: FigureRenderer) -> None:
        for slot, body in zip(self.slots, renderer.render(self.jobs)):
            if isinstance(body, JobFailure):
                raise WorkbenchError(f"{body.context}: {body.message}", body.location)
            slot.body = body


def _curves(views, colors, kind, axis, linestyle="-", suffix="", scales=None):
    """One Curve per view that has the path; ``scales`` (one per view) turns each design's
    response into the units shown (designs on different plants may carry different units)."""
    out = []
    for i, (v, c) in enumerate(zip(views, colors)):
        val = v.responses.get((kind, axis))
        if val is not None:
            out.append(P.Curve(v.label + suffix, v.w, val if scales is None else scales[i] * val, c, linestyle))
    return out


def _joined(names) -> str:
    """Distinct unit names in first-seen order, ", "-joined (one name when the designs agree)."""
    return ", ".join(dict.fromkeys(names))


def _same_response(a: "P.Curve", b: "P.Curve") -> bool:
    """Equal on the frequencies both grids share (every report grid holds the same log grid)."""
    common, ia, ib = np.intersect1d(a.w, b.w, return_indices=True)
    return common.size > 10 and bool(np.allclose(a.value[ia], b.value[ib], rtol=1e-9, atol=0.0))


def _axis_figures(page: _PageFigures, views, colors, axis) -> list[_Slot]:
    figs = []
    present = [v for v in views if axis in v.axes]
    col = [colors[i] for i, v in enumerate(views) if axis in v.axes]
    labels = [v.label for v in present]
    broken = _curves(present, col, "broken", axis)
    # the legend states the margins the spec table and key figures state (one convention)
    broken = [dataclasses.replace(c, legend_note=f"rigid: {fig['margins_rigid']}; structural: "
                                                 f"{fig['margins_structural']}") if "margins_rigid" in fig else c
              for c, fig in ((c, v.key_figures.get(axis, {})) for c, v in zip(broken, present))]
    nostruct = []
    for v, c in zip(present, col):
        a, b = v.responses.get(("broken", axis)), v.responses.get(("broken_nostruct", axis))
        if a is not None and b is not None and np.max(np.abs(a - b)) > 1e-9 * np.max(np.abs(a)):
            nostruct.append(P.Curve(v.label + " (structural feedback cut)", v.w, b, c, ":"))
    if broken:
        figs.append(page.add(P.bode, broken + nostruct, f"{axis}: broken-loop response (loop broken at the actuator)",
                             w_range=(0.1, 100.0), kind="bode",
                             caption=f"{axis}: broken-loop Bode, crossovers (circles) and margins (bars) marked",
                             axis=axis, labels=labels))
        rng = present[0].ranges[axis]
        for name, w_range, zone, extra in (
                ("rigid-body range", rng.low, rng.low_zone, []),
                ("structural range", rng.structural, rng.structural_zone, [rng.low_zone])):
            zones = [P.ExclusionZone(zone[0], zone[1], zone[2], f"exclusion zone {zone[0]:g} dB / {zone[1]:g}°")]
            figs.append(page.add(P.nichols, broken + nostruct, zones, w_range, f"{axis}: Nichols, {name}",
                                 kind="nichols", caption=f"{axis}: Nichols chart, {name} {w_range[0]:g}–"
                                 f"{w_range[1]:g} rad/s, {zone[2]} exclusion zone {zone[0]:g} dB / {zone[1]:g}°",
                                 axis=axis, labels=labels))
    # each design in its own plant's units (DesignView.units; the axis-name rule for a view
    # made without them), so the figures overlay values already scaled
    units = [v.units.get(axis) or axis_rule_units(axis) for v in present]
    scales = [u.scale for u in units]
    unit = _joined(u.label for u in units)
    command = _curves(present, col, "command", axis, scales=scales)
    if command:
        models = _curves(present, col, "command_model", axis, suffix=": command model", scales=scales)
        same = len(models) > 0 and all(_same_response(m, models[0]) for m in models)
        if same:
            models = [P.Curve("Command model", models[0].w, models[0].value, "black", "--")]
        figs.append(page.add(P.command_response, command, models, f"{axis}: closed-loop response to stick",
                             magnitude_unit=unit, scale=1.0, w_range=(0.1, 100.0), kind="command",
                             caption=f"{axis}: closed-loop response against the command model (with its "
                             "equivalent delay)", axis=axis, labels=labels))
    traces, cmds = [], []
    for v, c, u in zip(present, col, units):
        st = v.steps.get(axis)
        if st is None:
            continue
        t, y, yc = st
        traces.append(P.TimeTrace(v.label, t, u.scale * y, c))
        if yc is not None:
            cmds.append(P.TimeTrace(v.label + ": command model", t, u.scale * yc, c))
    if traces:
        if cmds and all(c.y.shape == cmds[0].y.shape and np.allclose(c.y, cmds[0].y) for c in cmds):
            cmds = [P.TimeTrace("Command model", cmds[0].t, cmds[0].y, "black", "--")]
        step = _joined(u.input for u in units)
        ylabel = f"Response to a 1-{step} step ({_joined(u.response for u in units)})"
        figs.append(page.add(P.step_responses, traces, cmds, f"{axis}: response to a 1-{step} stick step", ylabel,
                             kind="step", caption=f"{axis}: closed-loop step response with the command model",
                             axis=axis, labels=labels))
    dist = _curves(present, col, "disturbance", axis)
    if dist:
        figs.append(page.add(P.disturbance_responses, dist, f"{axis}: output disturbance response",
                             w_range=(0.01, 100.0), kind="disturbance",
                             caption=f"{axis}: disturbance response (DRB circles at -3 dB, DRP triangles)",
                             axis=axis, labels=labels))
    return figs


def _key_table(views) -> list[dict]:
    rows = []
    axes = []
    for v in views:
        for a in v.axes:
            if a not in axes:
                axes.append(a)
    # gain margins signed (upper > 0: the gain may rise by it; lower < 0: it may fall by it), the
    # convention of the spec table, result.json and the Bode legends (workbench.specs.ranges)
    names = (("crossover", "ωc (rad/s)"), ("pm_rigid", "PM rigid (deg)"),
             ("gm_rigid_upper", "GM rigid, upper (dB)"), ("gm_rigid_lower", "GM rigid, lower (dB)"),
             ("pm_structural", "PM structural (deg)"), ("gm_structural_upper", "GM structural, upper (dB)"),
             ("gm_structural_lower", "GM structural, lower (dB)"),
             ("bandwidth", "ω_BW (rad/s)"), ("phase_delay", "τ_p (s)"),
             ("inverse_time_constant", "1/T_ḣ (rad/s)"), ("loes_delay", "τ_ḣ (s)"),
             ("drb", "DRB (rad/s)"), ("drp", "DRP (dB)"))
    for a in axes:
        for key, name in names:
            vals = [v.key_figures.get(a, {}).get(key, "absent") for v in views]
            if all(x == "absent" for x in vals):
                continue
            rows.append({"name": f"{a} {name}", "values": [_fmt(None if x == "absent" else x) for x in vals]})
    strains = []
    for v in views:
        for s in v.key_figures.get("strain", {}):
            if s not in strains:
                strains.append(s)
    for s in strains:
        vals = [v.key_figures.get("strain", {}).get(s) for v in views]
        rows.append({"name": f"{s} RMS, {RMS_RANGE[0]:g}–{RMS_RANGE[1]:g} rad/s", "values": [_fmt(x, 4) for x in vals]})
        ref = vals[0]
        if len(views) > 1 and ref:
            rows.append({"name": f"{s} RMS change vs {views[0].label} (%)",
                         "values": [_fmt(None if x is None else 100.0 * (x - ref) / ref) for x in vals]})
    return rows


def _spec_groups(views) -> list[dict]:
    keys: dict[str, dict] = {}
    for v in views:
        for s in v.result.get("specs", []):
            key = s.get("key") or f"{s.get('name')}.{s.get('axis')}"
            keys.setdefault(key, {"name": s.get("name", key), "axis": s.get("axis", ""),
                                  "type": s.get("type", "check")})
    groups = []
    for typ in SPEC_TYPE_ORDER + tuple(sorted({k["type"] for k in keys.values()} - set(SPEC_TYPE_ORDER))):
        rows = []
        for key, info in keys.items():
            if info["type"] != typ:
                continue
            cells = []
            for v in views:
                s = next((x for x in v.result.get("specs", [])
                          if (x.get("key") or f"{x.get('name')}.{x.get('axis')}") == key), None)
                if s is None:
                    cells.append({"raw": "–", "normalized": "–", "level": "–", "cls": ""})
                else:
                    lvl = s.get("level")
                    cells.append({"raw": _fmt_raw(s.get("raw")), "normalized": _fmt(s.get("normalized")),
                                  "level": _fmt(lvl), "cls": f"level{lvl}" if lvl in (1, 2, 3) else ""})
            rows.append({"name": info["name"], "axis": info["axis"], "cells": cells})
        if rows:
            groups.append({"type": typ, "rows": rows})
    return groups


def _spec_windows(page: _PageFigures, view) -> list[_Slot]:
    return [page.add(draw_window, window_plan(key, spec, res), kind="spec",
                     caption=f"{key}: Level {getattr(res, 'level', '?')}")
            for key, spec, res in view.spec_windows]


def _stage_figure(page: _PageFigures, views, colors) -> _Slot:
    markers = {"hard": "o", "soft": "s", "summed": "^"}
    series = []
    for v, c in zip(views, colors):
        start = 0
        for st in v.result.get("stages", []):
            hist = [np.nan if x is None else float(x) for x in st.get("worst_history", [])]
            if not hist:
                continue
            series.append((np.arange(start, start + len(hist)), hist, markers.get(st.get("stage"), "."), c,
                           f"{v.label}: {st.get('stage')}"))
            start += len(hist)
    return page.add(_draw_stage_history, series, kind="stages",
                    caption="Worst normalized value of the current stage per iteration (Level 1 is ≤ 0)",
                    labels=[v.label for v in views])


def _draw_stage_history(series):
    """The optimisation history: ``(iterations, worst values, marker, colour, label)`` per stage."""
    fig, ax = P.new_figure((6.4, 2.8))
    for it, hist, marker, color, label in series:
        ax.plot(it, hist, marker=marker, markersize=3, color=color, label=label)
    ax.axhline(0.0, color="0.3", linewidth=0.8)
    ax.set_xlabel("Iteration (all stages in order) (-)")
    ax.set_ylabel("Worst value of the stage (normalized, -)")
    ax.set_title("Optimisation history: worst value per iteration")
    if series:
        ax.legend(loc="best", fontsize=6)
    return fig


def _dmo_section(page: _PageFigures, view) -> dict | None:
    """The DMO section of one design (None without ``dmo.csv``): figures and a table titled by
    the DMO's own specs (key, description, units) and the gains that moved, and whether its
    best step is Pareto-optimal (the DMO reached its own end) or only the best so far."""
    from workbench.optimize.dmo import best_step_label

    df = view.dmo
    if df is None:
        return None
    figures = [page.add(dmo_figures, df, spec_labels=view.dmo_spec_labels,
                        structural_gains=view.dmo_structural_gains, kind="dmo", caption="", labels=[view.label],
                        error=("DMO table", str(view.directory / "dmo.csv")))]
    df = df.sort_values("step").reset_index(drop=True)
    labels = view.dmo_spec_labels
    keys = [str(c).split(":", 1)[1] for c in df.columns if str(c).startswith("required:")]
    feasible = [bool(x) for x in df["feasible"]] if "feasible" in df.columns else [True] * len(df)
    outcome = view.dmo_outcome or {}
    if "complete" in outcome:
        complete, best, reason = bool(outcome["complete"]), outcome.get("best_step"), outcome.get("end_reason", "")
    else:   # a table without the outcome record: its pareto column marks a finished DMO
        marked = [int(s) for s, p in zip(df["step"], df.get("pareto", [False] * len(df))) if bool(p)]
        done = [int(s) for s, ok in zip(df["step"], feasible) if ok]
        complete, best, reason = bool(marked), (marked or done or [None])[-1], ""
    label = best_step_label(complete)
    if best is None:
        status = "No feasible step" + (f": {reason}" if reason else "") + "."
    elif complete:
        status = f"{label.capitalize()}: {best}" + (f" (the DMO ended: {reason})" if reason else "") + "."
    else:
        status = (f"{label.capitalize()}: {best}, not Pareto-optimal: "
                  + (reason if reason else "the DMO has not reached its own end") + ".")

    def unit(key):
        return f" ({labels[key].unit})" if key in labels and labels[key].unit else ""

    moving = dmo_moving_gains(df)
    structural = set(view.dmo_structural_gains)
    header = ["Step", "Margin (% of Level 2 width)", "Feasible"]
    for key in keys:
        header += [f"{key} required{unit(key)}", f"{key} achieved{unit(key)}"]
    header += [g.split(":", 1)[1] + (" (structural)" if g.split(":", 1)[1] in structural else "") for g in moving]
    header.append("Design")
    rows = []
    for i, r in df.iterrows():
        cells = [_fmt(int(r["step"])), _fmt(r.get("margin_percent")), _fmt(feasible[i])]
        for key in keys:
            cells += [_fmt(r.get(f"required:{key}"), 4), _fmt(r.get(f"raw:{key}"), 4)]
        cells += [_fmt(r[g], 4) for g in moving]
        cells.append(label if best is not None and int(r["step"]) == int(best) else "")
        rows.append(cells)
    specs = "; ".join(f"{k}: {labels[k].description or k}{unit(k)}" if k in labels else k for k in keys)
    return {"spec_keys": ", ".join(keys) or "no DMO spec column", "specs": specs or "–", "complete": complete,
            "status": status, "header": header, "rows": rows, "figures": figures}


def _unique_labels(views) -> None:
    seen: dict[str, int] = {}
    for v in views:
        seen[v.label] = seen.get(v.label, 0) + 1
    for v in views:
        if seen[v.label] > 1:
            v.label = f"{v.label} [{v.directory.name}]"
    plants = {v.plant for v in views}
    if len(plants) > 1:
        for v in views:
            v.label = f"{v.label} ({v.plant})"


def render(views: list[DesignView], started: float | None = None, renderer: FigureRenderer | None = None,
           simulation: str = "") -> str:
    """The HTML page of one or several collected designs (see module docstring).

    Parameters
    ----------
    views : list of DesignView
    started : float, optional
        ``time.perf_counter()`` when the report was started (for the page's footer).
    renderer : FigureRenderer, optional
        Draws the figures (default: in this process only).
    simulation : str
        The simulation section's HTML (:func:`workbench.report.simulation_section.simulation_section`).
    """
    import jinja2

    import workbench

    started = time.perf_counter() if started is None else started
    _unique_labels(views)
    colors = [P.design_color(i) for i in range(len(views))]
    page = _PageFigures()
    notes = []
    plants = {v.plant for v in views}
    if len(plants) > 1:
        notes.append("These designs use different plants: " +
                     "; ".join(f"{v.label}: {v.plant}" for v in views) +
                     ". Their responses are compared as given; differences include the plant.")
    for v in views:
        notes.extend(f"{v.label}: {n}" for n in v.notes)
    designs = []
    for v, c in zip(views, colors):
        r = v.result
        free, fixed = set(r.get("free_gains", [])), set(r.get("fixed_gains", []))
        tied = r.get("tied_gains", {}) or {}
        gains = []
        for name, value in r.get("gains", {}).items():
            role = "free" if name in free else "fixed" if name in fixed else (
                f"tied: {tied[name]}" if name in tied else "")
            gains.append({"name": name, "role": role, "value": _fmt(value, 5),
                          "initial": _fmt(r.get("initial_gains", {}).get(name), 5)})
        stages = []
        for st in r.get("stages", []):
            hist = st.get("worst_history", [])
            stages.append({"stage": st.get("stage"), "status": st.get("status"),
                           "iterations": st.get("iterations"), "evaluations": st.get("evaluations"),
                           "wall_time": _fmt(st.get("wall_time_s")), "reached": _fmt(st.get("reached_level1")),
                           "history": ", ".join(_fmt(x) for x in hist)})
        designs.append({
            "label": v.label, "color": c, "plant": v.plant, "axes": v.axes, "directory": str(v.directory),
            "success": bool(r.get("success")), "message": r.get("message", ""),
            "total_time": _fmt(r.get("timings", {}).get("total_s")), "gains": gains,
            "initial_source": r.get("initial_gains_source", "–"),
            "failing": ", ".join(f"{k} ({_fmt(x)})" for k, x in (r.get("failing") or {}).items()),
            "stages": stages, "timings": [(k, _fmt(x)) for k, x in (r.get("timings") or {}).items()],
            "versions": list((r.get("versions") or {}).items()),
            "architecture": v.architecture_text, "design_file": r.get("design", {}).get("file", ""),
            "windows": _spec_windows(page, v), "dmo": _dmo_section(page, v)})
    axes = []
    for v in views:
        for a in v.axes:
            if a not in [x["name"] for x in axes]:
                axes.append({"name": a, "figures": _axis_figures(page, views, colors, a)})
    strain_figures = []
    strains = []
    for v in views:
        strains += [s for s in v.strain_axes if s not in strains]
    for s in strains:
        curves = _curves(views, colors, "turbulence_strain", s)
        labels = [c.label for c in curves]
        strain_figures.append(page.add(P.strain_responses, curves, f"Turbulence → {s}", unit="strain per unit noise",
                                       w_range=(0.1, 100.0), rms_range=RMS_RANGE, kind="strain",
                                       caption=f"CETI turbulence → {s} (RMS over {RMS_RANGE[0]:g}–{RMS_RANGE[1]:g} "
                                       "rad/s in the legend; shaded: integration range)", axis=s, labels=labels))
    title = ("Design report: " + views[0].label) if len(views) == 1 else (
        "Design comparison: " + ", ".join(v.label for v in views))
    toc = [("summary", "Summary"), ("key-figures", "Key figures"), ("specs", "Specifications"),
           ("windows", "Spec windows")] + [(f"axis-{a['name']}", a["name"]) for a in axes]
    if strain_figures:
        toc.append(("strain", "Strain"))
    if simulation:
        toc.append(("simulation", "Simulation"))
    stage_figure = _stage_figure(page, views, colors)
    if renderer is None:
        with FigureRenderer(workers=0) as serial:
            page.fill(serial)
    else:
        page.fill(renderer)
    env = jinja2.Environment(autoescape=True, undefined=jinja2.StrictUndefined)
    return env.from_string(_TEMPLATE).render(
        title=title, toc=toc, notes=notes, designs=designs, stage_figure=stage_figure,
        key_table=_key_table(views), spec_groups=_spec_groups(views), axes=axes,
        strain_figures=strain_figures, simulation=simulation, level_colors=P.LEVEL_COLORS, version=workbench.__version__,
        elapsed=f"{time.perf_counter() - started:.1f}")


def write_report(result_dirs: Sequence[str | Path], out: str | Path | None = None,
                 workers: int | None = None, simulation_dirs: Sequence[str | Path] = (),
                 load_design=None) -> Path:
    """Render the HTML report of one result directory, or the comparison of several.

    Parameters
    ----------
    result_dirs : sequence of path-like
        Result directories (each with ``result.json``; ``dmo.csv`` adds the DMO section), in the
        order of the comparison (the first is the reference of the "change vs" rows).
    out : path-like, optional
        Output file. Default ``<first dir>/report.html`` for one directory and
        ``<first dir>/comparison.html`` for several.
    workers : int, optional
        Worker processes drawing figures beside this one (0: this process only; default one
        per further CPU, :func:`workbench.report.figure_jobs.default_workers`). The page is the
        same bytes for any number.
    simulation_dirs : sequence of path-like
        Folders ``design simulate`` wrote: adds the simulation section
        (:mod:`workbench.report.simulation_section`).
    load_design : callable, optional
        ``path -> design`` for :func:`~workbench.report.data.collect` (e.g. ``design run``
        hands over the design it has just optimised: no second load, and the spec evaluation
        at the final gains is its cached one).

    Returns
    -------
    Path
        The written file (written atomically: a failure leaves no partial file).

    Raises
    ------
    WorkbenchError
        No directory given; a directory without ``result.json``; a result of another format
        version; a design file that is gone or fails to load (one line naming the file).
    """
    started = time.perf_counter()
    dirs = [Path(d) for d in result_dirs]
    if not dirs:
        raise WorkbenchError("no result directory given (design report RESULT_DIR [RESULT_DIR ...])")
    for d in dirs:
        if not d.exists():
            raise WorkbenchError("no such result directory", str(d))
    if out is None:
        base = dirs[0] if dirs[0].is_dir() else dirs[0].parent
        out = base / ("report.html" if len(dirs) == 1 else "comparison.html")
    check_writable(out)  # before the figures are rendered (seconds)
    # the workers start first: they import matplotlib while this process collects the data
    with FigureRenderer(workers) as renderer:
        views = [collect(d, load_design=load_design) for d in dirs]
        page = render(views, started, renderer, simulation_section(simulation_dirs))
    return atomic_write(out, page)
