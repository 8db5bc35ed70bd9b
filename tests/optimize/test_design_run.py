"""`design run` / `design evaluate` on the published heave design: the guarantees of the
multi-stage optimiser recorded in result.json, determinism, an unstable start, and bad input."""
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from workbench.design import load_design
from workbench.optimize.run import evaluate_design, optimize_design, run_design

ROOT = Path(__file__).resolve().parents[2]
HEAVE = ROOT / "designs" / "lctr_hover_heave.yaml"


@pytest.fixture(scope="module")
def heave_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("heave")
    return run_design(HEAVE, out_dir=out, quiet=True, max_iterations=25)


def test_result_file_has_every_spec_and_the_versions(heave_run):
    out, doc = heave_run
    data = json.loads((out / "result.json").read_text())
    assert data["format"] == "workbench-result" and data["format_version"] == 1
    keys = {row["key"] for row in data["specs"]}
    assert {"EigLcG1.all", "StbMgG1.heave", "DstBwG1.heave", "RmsAcG1.strain_beam"} <= keys
    assert set(data["gains"]) == {"K_hdot", "K_str_heave"}
    assert {"workbench", "casadi", "numpy", "control"} <= set(data["versions"])
    for row in data["specs"]:
        assert row["level"] == (1 if row["normalized"] <= 0 else 2 if row["normalized"] <= 1 else 3)


def test_worst_value_never_increases_and_hard_specs_stay_level1(heave_run):
    _, doc = heave_run
    stages = {s["stage"]: s for s in doc["stages"]}
    assert "hard" in stages and stages["hard"]["reached_level1"]
    for s in doc["stages"]:
        hist = np.array(s["worst_history"])
        assert np.all(np.diff(hist) <= 1e-12), s["stage"]
    # stages 2 and 3 hold the earlier specs: every accepted iterate keeps them <= 0
    for name in ("soft", "summed"):
        if name in stages:
            held = [c for c in stages[name]["constraint_history"] if c is not None]
            assert held and max(held) <= 0.0, name
    # and the reported final values agree with a fresh evaluation at the final gains
    design = load_design(HEAVE)
    ev = design.evaluate(np.array([doc["gains"][n] for n in design.gain_names]))
    np.testing.assert_allclose([r["normalized"] for r in doc["specs"]], ev.values, rtol=1e-9, atol=1e-12)
    hard = [r for r in doc["specs"] if r["type"] == "hard"]
    assert all(r["normalized"] <= 0 for r in hard)


def test_same_run_twice_gives_the_same_gains():
    design_a, design_b = load_design(HEAVE), load_design(HEAVE)
    a = optimize_design(design_a, max_iterations=6)
    b = optimize_design(design_b, max_iterations=6)
    np.testing.assert_allclose(a.x, b.x, rtol=0, atol=1e-10)


def test_unstable_start_reaches_level1_on_every_hard_spec():
    design = load_design(HEAVE)
    x0 = np.array([0.5, 0.05])          # a positive structural gain destabilises the beam mode
    gate = design.spec_index("EigLcG1.all")
    assert design.evaluate(x0).values[gate] > 1.0      # closed loop unstable: Level 3
    res = optimize_design(design, x0, max_iterations=25)
    assert [s.stage for s in res.stages][:2] == ["stability", "hard"]
    assert all(s.reached_level1 for s in res.stages[:2])
    hard = [i for i, t in enumerate(design.spec_types) if t == "hard"]
    assert np.all(res.values[hard] <= 0.0)


def test_evaluate_matches_design_evaluation():
    doc = evaluate_design(HEAVE)
    design = load_design(HEAVE)
    ev = design.evaluate()
    assert doc["initial_gains_source"] == "yaml" and doc["stages"] == []
    np.testing.assert_allclose([r["normalized"] for r in doc["specs"]], ev.values, rtol=1e-12)


def _cli(*args):
    return subprocess.run([sys.executable, "-m", "workbench.cli", *args], capture_output=True, text=True)


def _broken_design(tmp_path, edit):
    text = HEAVE.read_text().replace("specs/acah_hover.yaml", str(ROOT / "specs" / "acah_hover.yaml"))
    path = tmp_path / "broken.yaml"
    path.write_text(edit(text))
    return path


@pytest.mark.parametrize("edit, needles", [
    (lambda t: t[:t.index("specs:")], ["broken.yaml", "missing required field 'specs'"]),
    (lambda t: t.replace("architecture:", "architecturex:", 1), ["broken.yaml", "unknown field 'architecturex'"]),
    (lambda t: t.replace("bounds: [0.0, 2.0]", "bounds: [2.0, 0.0]"), ["broken.yaml:", "K_hdot"]),
    (lambda t: t.replace("initial: 0.5,", "initial: 5.0,"), ["broken.yaml:", "K_hdot", "bounds"]),
    (lambda t: t.replace("initial: 0.5,", "initial: .nan,"), ["broken.yaml:", "non-finite"]),
])
def test_bad_design_is_one_located_line_exit_2_and_no_files(tmp_path, edit, needles):
    design = _broken_design(tmp_path, edit)
    out = tmp_path / "out"
    proc = _cli("run", str(design), "--out", str(out), "--quiet")
    assert proc.returncode == 2, proc.stderr
    lines = [ln for ln in proc.stderr.splitlines() if ln.strip()]
    assert len(lines) == 1 and "Traceback" not in proc.stderr, proc.stderr
    for needle in needles:
        assert needle in lines[0], lines[0]
    assert not out.exists() or not any(out.iterdir())


def test_gains_without_initial_values_start_from_the_loop_shaping_heuristic(tmp_path):
    import re

    from workbench.optimize.run import initial_point

    text = HEAVE.read_text().replace("specs/acah_hover.yaml", str(ROOT / "specs" / "acah_hover.yaml"))
    text = re.sub(r"initial: [-0-9.eE]+, ", "", text)
    path = tmp_path / "no_initial.yaml"
    path.write_text(text)
    design = load_design(path)
    assert set(design.architecture.gain_table.missing_initial) == {"K_hdot", "K_str_heave"}
    x0, source = initial_point(design)
    assert source == "heuristic"
    assert x0[design.gain_names.index("K_str_heave")] == 0.0          # structural gains start off
    # the heave loop crosses over near the design's 1.5 rad/s (41-point grid over the bounds)
    L = design.analysis(x0).response("broken", "heave", np.array([1.5])).value[0]
    assert abs(np.log10(abs(L))) < 0.1
    res = optimize_design(design, x0, max_iterations=20)
    hard = [i for i, t in enumerate(design.spec_types) if t == "hard"]
    assert np.all(res.values[hard] <= 0.0)
