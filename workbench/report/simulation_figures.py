"""Figures of a closed-loop time simulation (Ch. 7): time histories and autospectra.

* :func:`time_history_figure` (Fig. 7.5): the sticks, each actuator's position with the times
  it sits at a rate or position limit shaded, and each strain, over time; compared runs overlaid
  in their design colours.
* :func:`autospectra_figure` (Figs 7.2-7.4): the stick (input) and strain (output) autospectra
  of each run (Welch, :func:`workbench.simulation.spectra.autospectrum`), log-log against rad/s,
  each stick's pilot cut-off frequency marked.

:func:`write_simulation_figures` writes them as PNG (records have thousands of samples; a raster
keeps the files small) next to the records ``design simulate`` writes.
"""
from __future__ import annotations

import io
from pathlib import Path
from typing import Sequence

import numpy as np
from matplotlib import rc_context

from workbench.config import atomic_write
from workbench.report.plots import add_legend, design_color, new_figure, styled
from workbench.simulation.spectra import autospectrum, pilot_cutoff

__all__ = ["time_history_figure", "autospectra_figure", "write_simulation_figures"]

SATURATION_SHADE = {"color": "#d62728", "alpha": 0.15, "linewidth": 0}


def _groups(result) -> tuple[list[str], list[str], list[str]]:
    names = list(result.signals)
    sticks = [n for n in names if n.endswith("/stick")]
    actuators = [n for n in names if n.endswith("/actuator")]
    strains = [n for n in names if n.startswith("strain:")]
    return sticks, actuators, strains


@styled
def time_history_figure(runs: Sequence[tuple[str, object]]):
    """Sticks, actuator positions (limits shaded) and strains of each run against time (s)."""
    sticks, actuators, strains = _groups(runs[0][1])
    rows = [("stick", sticks), ("actuator", actuators), ("strain", strains)]
    rows = [(k, v) for k, v in rows if v]
    fig, axes = new_figure((6.4, 1.9 * len(rows) + 0.6), nrows=len(rows), sharex=True)
    axes = np.atleast_1d(axes)
    for ax, (kind, names) in zip(axes, rows):
        for i, (label, res) in enumerate(runs):
            for j, n in enumerate(names):
                style = ("-", "--", ":", "-.")[j % 4]
                ax.plot(res.time, res.signals[n], style, color=design_color(i), linewidth=0.9,
                        label=f"{label} {n}" if len(runs) > 1 else n)
                axis = n.split("/")[0]
                limited = res.limit_modes.get(axis)
                if kind == "actuator" and limited is not None and limited.any():
                    ax.fill_between(res.time, 0, 1, where=limited != 0, transform=ax.get_xaxis_transform(),
                                    **SATURATION_SHADE)
        unit = runs[0][1].units.get(names[0], "")
        ax.set_ylabel(f"{kind} ({unit})" if unit else kind)
        add_legend(ax, loc="upper right")
    axes[-1].set_xlabel("Time (s)")
    axes[0].set_title("Time histories" + (" (limits shaded)" if actuators else ""))
    return fig


@styled
def autospectra_figure(runs: Sequence[tuple[str, object]]):
    """Stick and strain autospectra of each run, pilot cut-off of each stick marked."""
    sticks, _, strains = _groups(runs[0][1])
    moving = [n for n in sticks if any(np.ptp(r.signals[n]) > 0 for _, r in runs)]
    rows = [r for r in (moving, strains) if r]
    if not rows:
        return None
    fig, axes = new_figure((6.4, 2.4 * len(rows) + 0.6), nrows=len(rows), sharex=True)
    axes = np.atleast_1d(axes)
    for ax, names in zip(axes, rows):
        for i, (label, res) in enumerate(runs):
            rate = res.metadata["output_rate_hz"]
            for j, n in enumerate(names):
                w, G = autospectrum(res.signals[n], rate)
                keep = w > 0
                ax.loglog(w[keep], np.maximum(G[keep], 1e-300), ("-", "--", ":", "-.")[j % 4],
                          color=design_color(i), linewidth=0.9, label=f"{label} {n}" if len(runs) > 1 else n)
                if n.endswith("/stick"):
                    wc = pilot_cutoff(w, G)
                    if np.isfinite(wc):
                        ax.axvline(wc, color=design_color(i), linewidth=0.7, linestyle=":")
        ax.set_ylabel("autospectrum (units$^2$/(rad/s))")
        add_legend(ax, loc="lower left")
    axes[-1].set_xlabel("Frequency (rad/s)")
    axes[-1].set_xlim(0.1, 100.0)
    axes[0].set_title("Autospectra (Welch; dotted: pilot cut-off)")
    return fig


def _png(fig) -> bytes:
    buf = io.BytesIO()
    with rc_context({"svg.fonttype": "none"}):
        fig.savefig(buf, format="png", dpi=110)
    return buf.getvalue()


def write_simulation_figures(runs: Sequence[tuple[str, object]], out_dir) -> list[Path]:
    """Write ``time_histories.png`` and ``autospectra.png`` (when a stick moves or a strain is
    recorded) into ``out_dir``, atomically."""
    out_dir = Path(out_dir)
    written = [atomic_write(out_dir / "time_histories.png", _png(time_history_figure(runs)))]
    fig = autospectra_figure(runs)
    if fig is not None:
        written.append(atomic_write(out_dir / "autospectra.png", _png(fig)))
    return written
