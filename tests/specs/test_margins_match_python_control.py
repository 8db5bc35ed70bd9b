"""The margin specs of the committed designs agree with python-control on the exported loops.

Every broken loop (with and without the structural paths) of the committed designs is exported
minimal (``design loops --minimal``), python-control's ``stability_margins(returnall=True)`` is
run on it, and every margin a spec reports (StbMgG1, StbMgG2 and the nostruct variant: the phase
margin at its crossover, the signed upper and lower gain margins at their phase crossings) is
found among python-control's crossings at the same frequency with the same value. Independent
source: python-control's polynomial method on the state-space model, against the workbench's
scan-and-refine on the architecture's exact frequency response. The 63-state full-order design is
in the slow run, through python-control's frequency-response route (``frd``): its polynomial
method overflows on those loops.
"""
from __future__ import annotations

import math
from pathlib import Path

import control as ct
import numpy as np
import pytest

from workbench.design import export_loops, load_design
from workbench.lti import LinearModel

ROOT = Path(__file__).resolve().parents[2]
#: python-control's crossings above this are rounding artefacts of the order-16..30 polynomials
#: (tests/design/test_loops_minimal.py); no spec range reaches it.
POLYNOMIAL_BAND = (1e-3, 1e3)


#: Frequencies of python-control's frequency-response route (the full-order design, whose loops'
#: polynomials overflow python-control's polynomial method even when minimal): 700 per decade,
#: where its spline interpolation of the crossings is good to ~1e-6 relative.
FRD_GRID = np.logspace(-3, 3, 4201)


def _pc_crossings(model: LinearModel, frd: bool = False):
    """python-control's crossings in :data:`POLYNOMIAL_BAND`: its polynomial method, or with
    ``frd`` its interpolation of its own frequency response of the state-space model."""
    sys = ct.frd(model.to_control(), FRD_GRID) if frd else model.to_control()
    gm, pm, _, wpc, wgc, _ = ct.stability_margins(sys, returnall=True)
    keep_g = (wpc > POLYNOMIAL_BAND[0]) & (wpc < POLYNOMIAL_BAND[1])
    keep_p = (wgc > POLYNOMIAL_BAND[0]) & (wgc < POLYNOMIAL_BAND[1])
    return (np.asarray(wpc)[keep_g], 20 * np.log10(np.asarray(gm)[keep_g]),
            np.asarray(wgc)[keep_p], np.asarray(pm)[keep_p])


def _check_design(name: str, tmp_path: Path, frd: bool = False, rel: float = 1e-6, abs_: float = 1e-4) -> int:
    path = ROOT / "designs" / f"{name}.yaml"
    design = load_design(path)
    export_loops(path, tmp_path, minimal=True)
    results = dict(zip(design.spec_ids, design.evaluate().results))
    compared = 0
    for key, res in results.items():
        spec_name, axis, *variant = key.split(".")
        if spec_name not in ("StbMgG1", "StbMgG2") or "not_evaluable" in res.raw:
            continue
        stem = f"broken_{axis}" + ("_nostruct" if variant == ["nostruct"] else "")
        wpc, gm_db, wgc, pm = _pc_crossings(LinearModel.load(tmp_path / f"{stem}.npz"), frd)
        raw = res.raw
        if math.isfinite(raw["phase_margin_deg"]):
            k = int(np.argmin(np.abs(wgc - raw["phase_margin_frequency"])))
            assert wgc[k] == pytest.approx(raw["phase_margin_frequency"], rel=rel), key
            assert abs(pm[k]) == pytest.approx(raw["phase_margin_deg"], abs=abs_), key
            compared += 1
        for side in ("upper", "lower"):
            value = raw[f"gain_margin_{side}_db"]
            if math.isfinite(value):
                k = int(np.argmin(np.abs(wpc - raw[f"gain_margin_{side}_frequency"])))
                assert wpc[k] == pytest.approx(raw[f"gain_margin_{side}_frequency"], rel=rel), key
                assert gm_db[k] == pytest.approx(value, abs=abs_), key
                compared += 1
    return compared


@pytest.mark.parametrize("name", ["lctr_hover_heave", "lctr_hover_latdir"])
def test_every_spec_margin_is_a_python_control_margin(name, tmp_path):
    assert _check_design(name, tmp_path) >= 4


@pytest.mark.slow
def test_every_spec_margin_of_the_full_order_design_is_a_python_control_margin(tmp_path):
    """The 63-state design through python-control's frequency-response route (its polynomial
    method overflows on these loops); tolerances of its spline interpolation."""
    assert _check_design("lctr_acah_full", tmp_path, frd=True, rel=1e-4, abs_=1e-3) >= 8
