"""The DMO sweep figures (Figs 6.7-6.10 of the dissertation) from a ``dmo.csv`` table, and the
names the report gives a DMO's specs.

Reads the columns of :data:`DMO_COLUMNS` (written by :mod:`workbench.optimize.dmo`): the design
margin per step (Fig. 6.7's abscissa), each DMO spec's achieved value against its requirement,
the gains that move (Fig. 6.8), the DMO specs' values against actuator RMS (Fig. 6.9) and the
structural mode damping per step (Fig. 6.10). Built on the primitives of
:mod:`workbench.report.plots`.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Iterable, Sequence

import numpy as np
from matplotlib.figure import Figure

from workbench.report.plots import DESIGN_COLORS, add_legend, new_figure, styled

#: Column convention of ``dmo.csv`` read by the DMO figures (prefix ``kind:name``).
DMO_COLUMNS = {
    "step": "DMO step number (0 = nominal)",
    "margin_percent": "design margin of the step, % of the Level 2 width",
    "feasible": "every hard and soft spec Level 1 at this step (bool)",
    "pareto": "the Pareto-optimal step of a DMO that reached its own end (bool)",
    "raw:<spec key>": "spec raw value (e.g. raw:RmsAcG1.strain_beam)",
    "normalized:<spec key>": "spec normalized value",
    "required:<spec key>": "the Level 1 requirement (raw units) of a DMO spec at this step",
    "gain:<name>": "gain value",
    "actuator_rms:<axis>": "actuator RMS of an axis",
    "damping:<mode>": "closed-loop damping ratio of a structural mode (-)",
}


def _columns(df, prefix: str) -> list[str]:
    return [c for c in df.columns if str(c).startswith(prefix)]


def _step_axis(ax, df):
    ax.set_xlabel("DMO step (-)")
    if "feasible" in df.columns:
        bad = df[~df["feasible"].astype(bool)]
        for s in bad["step"]:
            ax.axvline(float(s), color="#d62728", linewidth=0.8, linestyle=":")


@dataclass(frozen=True)
class DmoSpecLabel:
    """How the DMO figures and table name one of the DMO's specs (besides its key).

    Attributes
    ----------
    description : str
        The spec library's description (``"Disturbance rejection bandwidth"``).
    unit : str
        Units of its raw value and requirement (its Level 1/2 parameter's, ``"rad/s"``).
    strain_rms : bool
        A strain RMS (turbulence -> strain): drawn relative to step 0, as Fig. 6.7.
    """

    description: str = ""
    unit: str = ""
    strain_rms: bool = False


def dmo_spec_label(key: str) -> DmoSpecLabel:
    """The label of a DMO spec known by its key only: a strain RMS when it is an ``RmsAc``
    spec on an output named like ``*strain*`` (the report passes the spec library's labels)."""
    name, _, axis = key.partition(".")
    return DmoSpecLabel(strain_rms=name.startswith("RmsAc") and "strain" in axis.lower())


def dmo_moving_gains(df, rel_tol: float = 1e-6) -> list[str]:
    """``gain:`` columns of a DMO table whose value changes over the steps (by more than
    ``rel_tol`` of the larger of 1 and the gain's magnitude)."""
    out = []
    for col in _columns(df, "gain:"):
        v = df[col].to_numpy(dtype=float)
        v = v[np.isfinite(v)]
        if v.size and float(np.ptp(v)) > rel_tol * max(1.0, float(np.max(np.abs(v)))):
            out.append(col)
    return out


def dmo_value_label(keys: Sequence[str], labels: dict) -> tuple[str, bool]:
    """Axis label of the DMO specs' values and whether they are drawn relative to step 0
    (strain RMS as Fig. 6.7, and specs of different or unknown units); raw units otherwise."""
    units = {labels[k].unit for k in keys}
    if keys and all(labels[k].strain_rms for k in keys):
        return "Strain RMS / step-0 RMS (-)", True
    what = (labels[keys[0]].description or keys[0]) if len(keys) == 1 else "Requirement and achieved"
    if len(units) != 1 or not next(iter(units)):
        return f"{what} / step-0 value (-)", True
    return f"{what} ({next(iter(units))})", False


@styled
def dmo_figures(df, colors: Iterable[str] = DESIGN_COLORS, spec_labels: dict | None = None,
                structural_gains: Iterable[str] | None = None) -> list[tuple[str, Figure]]:
    """Figures 6.7-6.10 equivalents of a DMO sweep, titled by the DMO's own specs.

    Reads the columns of :data:`DMO_COLUMNS`: design margin per step; each DMO spec's achieved
    value (``raw:``) against its requirement (``required:``), as in Fig. 6.7 relative to the
    step-0 achieved value for a strain RMS (and for specs of different units), else in the
    spec's units; the gains that move over the steps (Fig. 6.8; "structural" only when every
    one of them is); the DMO specs' values against actuator RMS (Fig. 6.9); structural mode
    damping per step (Fig. 6.10). Steps that were infeasible are marked by dotted red lines.
    Every title names the DMO specs by key (the DMO specs are the ``required:`` columns).

    Parameters
    ----------
    df : pandas.DataFrame
        One row per step, sorted or not.
    colors : iterable of str
    spec_labels : dict, optional
        DMO spec key -> :class:`DmoSpecLabel` (description and units from the spec library;
        default :func:`dmo_spec_label` of the key).
    structural_gains : iterable of str, optional
        Names of the gains in structural feedback paths (default: names containing ``str``).

    Returns
    -------
    list of (title, Figure)
        Titles ``"<subject> per step"`` and ``"<subject> vs actuator RMS"`` with the subject
        ``"Strain RMS"`` for strain RMS specs, else the DMO spec keys.
    """
    if "step" not in df.columns:
        raise ValueError("a DMO table needs a 'step' column")
    df = df.sort_values("step").reset_index(drop=True)
    colors = list(colors)
    out = []
    step = df["step"].to_numpy(dtype=float)
    keys = [c.split(":", 1)[1] for c in _columns(df, "required:")]
    labels = {k: (spec_labels or {}).get(k) or dmo_spec_label(k) for k in keys}
    named = ", ".join(keys)
    strain = bool(keys) and all(labels[k].strain_rms for k in keys)
    subject = "Strain RMS" if strain else named
    of_dmo = f"DMO of {named}" if keys else "DMO"
    value_label, relative = dmo_value_label(keys, labels) if keys else ("", False)

    def scale(key):
        achieved = df.get(f"raw:{key}")
        first = float(achieved.iloc[0]) if achieved is not None else float("nan")
        return first if relative and math.isfinite(first) and first != 0 else 1.0

    if "margin_percent" in df.columns:
        fig, ax = new_figure((4.4, 3.0))
        ax.plot(step, df["margin_percent"].to_numpy(dtype=float), "o-", color=colors[0])
        ax.set_ylabel("Design margin (% of Level 2 width)")
        _step_axis(ax, df)
        ax.set_title(f"Design margin per step\n{of_dmo}")
        out.append(("Design margin per step", fig))

    if keys:
        fig, ax = new_figure((4.4, 3.2))
        for i, key in enumerate(keys):
            achieved, ref, col = df.get(f"raw:{key}"), scale(key), colors[i % len(colors)]
            ax.plot(step, df[f"required:{key}"].to_numpy(dtype=float) / ref, "--", color=col,
                    label=f"{key} required")
            if achieved is not None:
                ax.plot(step, achieved.to_numpy(dtype=float) / ref, "o-", color=col,
                        label=f"{key} achieved")
        ax.set_ylabel(value_label)
        _step_axis(ax, df)
        ax.set_title(f"{named}: requirement and achieved" + (" (Fig. 6.7)" if strain else ""))
        add_legend(ax)
        out.append((f"{subject} per step", fig))

    gains = _columns(df, "gain:")
    moving = dmo_moving_gains(df)
    structural = (set(structural_gains) if structural_gains is not None else
                  {g.split(":", 1)[1] for g in gains if "str" in g.split(":", 1)[1].lower()})
    all_structural = bool(moving) and all(g.split(":", 1)[1] in structural for g in moving)
    if gains:
        fig, ax = new_figure((4.4, 3.2))
        for i, g in enumerate(moving or gains):
            name = g.split(":", 1)[1]
            tag = " (structural)" if name in structural and not all_structural else ""
            ax.plot(step, df[g].to_numpy(dtype=float), "o-", color=colors[i % len(colors)], label=name + tag)
        ax.set_ylabel("Gain value (gain units)")
        _step_axis(ax, df)
        what = ("Structural gains" if all_structural else "Gains that move" if moving else
                "Gains (none moved)")
        ax.set_title(f"{what} per step" + (" (Fig. 6.8)" if all_structural else "") + f"\n{of_dmo}")
        add_legend(ax)
        out.append((f"{'Structural gains' if all_structural else 'Gains'} per step", fig))

    act = _columns(df, "actuator_rms:")
    if act and keys:
        fig, ax = new_figure((4.4, 3.2))
        for i, key in enumerate(keys):
            achieved = df.get(f"raw:{key}")
            if achieved is None:
                continue
            for j, a in enumerate(act):
                ax.plot(achieved.to_numpy(dtype=float) / scale(key), df[a].to_numpy(dtype=float), "o-",
                        color=colors[(i * len(act) + j) % len(colors)],
                        label=f"{a.split(':', 1)[1]} vs {key}")
        ax.set_xlabel(value_label)
        ax.set_ylabel("Actuator RMS (actuator units)")
        ax.set_title(f"{named} vs actuator RMS" + (" (Fig. 6.9)" if strain else ""))
        add_legend(ax)
        out.append((f"{subject} vs actuator RMS", fig))

    damp = _columns(df, "damping:")
    if damp:
        fig, ax = new_figure((4.4, 3.2))
        for i, d in enumerate(damp):
            ax.plot(step, df[d].to_numpy(dtype=float), "o-", color=colors[i % len(colors)],
                    label=d.split(":", 1)[1])
        ax.set_ylabel("Damping ratio (-)")
        _step_axis(ax, df)
        ax.set_title(f"Structural mode damping per step (Fig. 6.10)\n{of_dmo}")
        add_legend(ax)
        out.append(("Structural mode damping per step", fig))
    return out
