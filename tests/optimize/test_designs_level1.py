"""The two LCTR2 hover designs after `design run` (``run_design``): every hard and soft spec in
Level 1 (normalized <= 0, the CONDUIT level read from the raw value), re-evaluated independently
of the optimiser's own record at the returned gains.

Heave: all Level 1. Lat/dir: every hard spec Level 1; OlpOpG1.yaw cannot reach Level 1 together
with CrsMnG2.yaw under the assumed OLOP inputs (see the comment in designs/lctr_hover_latdir.yaml),
and the minimax then leaves DstBwG1.roll at the same worst value; the test pins that only these
three fail, and that with OlpOpG1.yaw check-only every other hard and soft spec is Level 1."""
import numpy as np
import pytest

from workbench.design import load_design
from workbench.optimize.run import optimize_design, run_design
from workbench.design.spec_sets import repo_root

DESIGNS = repo_root() / "designs"
LATDIR_UNRESOLVED = {"OlpOpG1.yaw", "CrsMnG2.yaw", "DstBwG1.roll"}


def not_level_1(path, doc):
    """Hard/soft specs not Level 1 at the result's gains, re-evaluated by a fresh Design."""
    design = load_design(path)
    x = np.array([doc["gains"][n] for n in design.gain_names])
    ev = design.evaluate(x)
    return {sid: float(v) for sid, st, v, r in zip(design.spec_ids, design.spec_types, ev.values, ev.results)
            if st in ("hard", "soft") and (v > 0 or r.level != 1)}


def test_heave_design_every_hard_and_soft_spec_level_1(tmp_path):
    path = DESIGNS / "lctr_hover_heave.yaml"
    _, doc = run_design(path, tmp_path, quiet=True)
    assert doc["success"]
    assert not_level_1(path, doc) == {}


@pytest.mark.slow
def test_latdir_design_hard_specs_level_1_and_only_the_documented_soft_failures(tmp_path):
    path = DESIGNS / "lctr_hover_latdir.yaml"
    _, doc = run_design(path, tmp_path, quiet=True)
    failing = not_level_1(path, doc)
    design = load_design(path)
    hard = {s.id for s in design.specs if s.type == "hard"}
    assert not (set(failing) & hard)
    assert set(failing) <= LATDIR_UNRESOLVED and "OlpOpG1.yaw" in failing


@pytest.mark.slow
def test_latdir_design_level_1_without_the_yaw_olop():
    design = load_design(DESIGNS / "lctr_hover_latdir.yaml", spec_overrides={"OlpOpG1.yaw": {"type": "check"}})
    result = optimize_design(design)
    ev = design.evaluate(np.asarray(result.x))
    bad = {sid: v for sid, st, v in zip(design.spec_ids, design.spec_types, ev.values)
           if st in ("hard", "soft") and v > 0}
    assert bad == {}
