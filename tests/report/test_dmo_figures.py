"""The DMO sweep figures (Figs 6.7-6.10 of the dissertation) draw the numbers of the DMO table."""
from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
from matplotlib.lines import Line2D

from workbench.report.dmo_figures import dmo_figures


def _lines(ax):
    return [ln for ln in ax.get_lines() if isinstance(ln, Line2D)]


def _dmo_table():
    steps = np.arange(5)
    raw = 1.0 - 0.1 * steps
    return pd.DataFrame({
        "step": steps, "margin_percent": 20.0 * steps, "feasible": [True] * 4 + [False],
        "raw:RmsAcG1.strain_beam": raw, "required:RmsAcG1.strain_beam": raw + 0.02,
        "gain:K_str_roll": 0.1 * steps, "gain:K_phi": np.ones(5),
        "actuator_rms:roll": 0.5 + 0.01 * steps, "damping:antisym_beam": 0.05 + 0.01 * steps})


def test_dmo_figures_values():
    """Fig. 6.7 reading of a DMO table (independent source: the table's own numbers): the strain
    RMS drawn relative to the step-0 achieved value, only the gains that move, the infeasible
    step marked, every axis labelled; a table without steps is refused."""
    figs = dict(dmo_figures(_dmo_table().sample(frac=1.0, random_state=0)))
    assert set(figs) == {"Design margin per step", "Strain RMS per step", "Structural gains per step",
                         "Strain RMS vs actuator RMS", "Structural mode damping per step"}
    ax = figs["Strain RMS per step"].axes[0]
    lines = {ln.get_label(): ln for ln in _lines(ax)}
    # normalized by the step-0 achieved value, as Fig. 6.7
    np.testing.assert_allclose(lines["RmsAcG1.strain_beam achieved"].get_ydata(), 1.0 - 0.1 * np.arange(5))
    np.testing.assert_allclose(lines["RmsAcG1.strain_beam required"].get_ydata(), 1.02 - 0.1 * np.arange(5))
    gains = {ln.get_label() for ln in _lines(figs["Structural gains per step"].axes[0])}
    assert "K_str_roll" in gains and "K_phi" not in gains
    # the infeasible step is marked
    xs = [ln.get_xdata()[0] for ln in _lines(ax) if ln.get_linestyle() == ":"]
    assert xs == [4.0]
    for fig in figs.values():
        a = fig.axes[0]
        assert a.get_xlabel() and a.get_ylabel()
    with pytest.raises(ValueError):
        dmo_figures(pd.DataFrame({"x": [1]}))
