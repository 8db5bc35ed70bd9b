"""``design dmo`` on the heave design (Sec. 6.2.3): the DMO's guarantees, checked against
independent computations, a SIGKILL-and-resume run, and bad input.

Independent sources: the requirement per step is the closed form ``level12 - m (level23 -
level12)`` from the design file's boundaries; the strain and actuator RMS columns are recomputed
by adaptive quadrature (scipy) of the python-control closed loop's frequency response (Eqn 6.8);
the damping column is a damping ratio of ``control.damp`` of the closed loop, and on the plant
itself it is the open-loop ``-Re(lambda)/|lambda|``.
"""
from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

REPO = Path(__file__).resolve().parents[2]
HEAVE = REPO / "designs" / "lctr_hover_heave.yaml"
LATDIR = REPO / "designs" / "lctr_hover_latdir.yaml"
STRAIN = "RmsAcG1.strain_beam"


def _dmo(*args) -> int:
    from workbench.cli import main

    return main(["dmo", *map(str, args)])


def _snapshot(folder: Path) -> dict[str, tuple[int, bytes]]:
    return {str(p.relative_to(folder)): (p.stat().st_mtime_ns, p.read_bytes())
            for p in sorted(folder.rglob("*")) if p.is_file()}


@pytest.fixture(scope="module")
def heave_file(tmp_path_factory):
    """The heave design file as it is when the tests start: every DMO of this module runs on
    the same content even while the design in ``designs/`` is being tuned."""
    copy = tmp_path_factory.mktemp("design") / HEAVE.name
    copy.write_bytes(HEAVE.read_bytes())
    return copy


@pytest.fixture(scope="module")
def heave_dmo(tmp_path_factory, heave_file):
    """An uninterrupted DMO of the heave design with the file's settings, with its report."""
    out = tmp_path_factory.mktemp("dmo") / "heave"
    assert _dmo(heave_file, "--out", out, "--quiet") == 0
    return out


def _closed_loop_rms(design, x, output, w_range):
    """Eqn 6.8 by adaptive quadrature of the python-control closed loop (unit white noise)."""
    from scipy.integrate import quad

    sys_ = design.architecture.closed_loop(x).select(inputs=["turbulence"], outputs=[output]).to_control()
    poles = [abs(p) for p in sys_.poles() if w_range[0] < abs(p) < w_range[1]]
    value, _ = quad(lambda w: abs(sys_(1j * w)) ** 2, *w_range, limit=800, points=poles or None)
    return np.sqrt(value / np.pi)


def test_dmo_heave_guarantees(heave_dmo, heave_file):
    from workbench.design import load_design

    table = pd.read_csv(heave_dmo / "dmo.csv")
    assert list(table["step"]) == list(range(len(table)))
    assert len(table) >= 2
    # the DMO ends at a reported infeasible step, the one before it is the Pareto-optimal design
    assert not table["feasible"].iloc[-1]
    feasible = table[table["feasible"]]
    assert len(feasible) >= 1
    assert table["pareto"].sum() == 1
    assert int(table.loc[table["pareto"], "step"].iloc[0]) == int(feasible["step"].max())
    # achieved strain RMS non-increasing with the step
    strain = feasible[f"raw:{STRAIN}"].to_numpy()
    assert np.all(np.diff(strain) <= 1e-12 * strain[0])
    # steps are step_percent apart and start at start_percent (or lower, if the baseline needed it)
    design = load_design(heave_file)
    section = design.file.dmo
    margins = table[f"margin:{STRAIN}"].to_numpy()
    np.testing.assert_allclose(np.diff(margins), section.step_percent)
    assert margins[0] <= section.start_percent
    # requirement in raw units, closed form from the file's boundaries
    p = design.specs[design.spec_index(STRAIN)].params
    np.testing.assert_allclose(table[f"required:{STRAIN}"],
                               p["level12"] - margins / 100.0 * (p["level23"] - p["level12"]), rtol=1e-12)
    np.testing.assert_array_less(feasible[f"raw:{STRAIN}"], feasible[f"required:{STRAIN}"] * (1 + 1e-9))
    # every feasible step: every hard and soft spec Level 1 against the step's boundaries; hard
    # specs and the soft specs the DMO did not move are Level 1 against the file's own
    for step in feasible["step"]:
        doc = json.loads((heave_dmo / f"step_{step:03d}" / "result.json").read_text())
        for spec in doc["specs"]:
            if spec["type"] not in ("hard", "soft"):
                continue
            assert spec["normalized"] + spec["margin"] <= 1e-9, (step, spec["key"])
            if spec["margin"] >= 0:
                assert spec["level"] == 1, (step, spec["key"])
        assert doc["success"]
    last = json.loads((heave_dmo / f"step_{len(table) - 1:03d}" / "result.json").read_text())
    assert not last["success"] and last["failing"]
    # the top-level result is the Pareto step's (what the report shows)
    top = json.loads((heave_dmo / "result.json").read_text())
    assert top["dmo"]["step"] == int(feasible["step"].max())


def test_dmo_columns_against_python_control(heave_dmo, heave_file):
    import control

    from workbench.design import load_design

    table = pd.read_csv(heave_dmo / "dmo.csv")
    design = load_design(heave_file)
    row = table[table["pareto"]].iloc[0]
    x = np.array([row[f"gain:{n}"] for n in design.gain_names])
    assert row[f"raw:{STRAIN}"] == pytest.approx(
        _closed_loop_rms(design, x, "strain:strain_root_beam", (1.0, 100.0)), rel=1e-3)
    assert row["actuator_rms:heave"] == pytest.approx(
        _closed_loop_rms(design, x, "heave/actuator", (0.1, 100.0)), rel=1e-3)
    damping = [c for c in table.columns if c.startswith("damping:")]
    assert damping, "no structural mode damping column"
    _, zeta, _ = control.damp(design.architecture.closed_loop(x).to_control(), doprint=False)
    for col in damping:
        assert np.min(np.abs(zeta - row[col])) < 1e-9
    for name in ("DstBwG1.heave", STRAIN):
        assert f"normalized:{name}" in table.columns
    for gain in design.gain_names:
        assert f"gain:{gain}" in table.columns


def test_structural_damping_on_the_plant_is_the_open_loop_damping():
    import control

    from workbench.lti.published import load_model
    from workbench.optimize.sweep import structural_mode_damping

    plant = load_model("heave_multibody")
    damping = structural_mode_damping(plant, plant)
    assert len(damping) == 1
    lam = np.linalg.eigvals(plant.A)
    beam = lam[np.argmax(lam.imag)]
    (value,) = damping.values()
    assert value == pytest.approx(-beam.real / abs(beam), rel=1e-12)
    wn, zeta, _ = control.damp(plant.to_control(), doprint=False)
    assert value == pytest.approx(zeta[np.argmax(wn)], rel=1e-9)


def test_dmo_report_has_the_dmo_figures(heave_dmo):
    text = (heave_dmo / "report.html").read_text()
    assert text.count('data-kind="dmo"') >= 4


_KILLABLE = textwrap.dedent("""
    import pathlib, sys, time
    from workbench.optimize.dmo import run_dmo
    from workbench.optimize.executors import SerialExecutor

    class PauseInStep(SerialExecutor):
        # the step's optimisation has run, its result is only in memory: a SIGKILL now loses it
        def run(self, function, task):
            answer = function(task)
            if task["label"] == sys.argv[3]:
                pathlib.Path(sys.argv[4]).write_text("in step")
                time.sleep(600)
            return answer

    run_dmo(sys.argv[1], out_dir=sys.argv[2], executor=PauseInStep())
""")


def test_sigkill_mid_step_and_resume_gives_the_same_table(heave_file, tmp_path):
    # the uninterrupted reference is run here, next to the killed one, so both use the same code
    assert _dmo(heave_file, "--out", tmp_path / "reference", "--quiet", "--no-report") == 0
    reference = (tmp_path / "reference" / "dmo.csv").read_bytes()
    n_steps = len(pd.read_csv(tmp_path / "reference" / "dmo.csv"))
    kill_step = max(1, n_steps // 2)
    out, marker, script = tmp_path / "killed", tmp_path / "marker", tmp_path / "killable.py"
    script.write_text(_KILLABLE)
    proc = subprocess.Popen([sys.executable, str(script), str(heave_file), str(out), f"step {kill_step}", str(marker)],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    deadline = time.monotonic() + 120
    while not marker.exists():
        assert proc.poll() is None, proc.stderr.read().decode()
        assert time.monotonic() < deadline, "the DMO never reached the step"
        time.sleep(0.05)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait(timeout=30)
    assert proc.returncode == -signal.SIGKILL
    assert not (out / f"step_{kill_step:03d}" / "result.json").exists()
    assert (out / f"step_{kill_step - 1:03d}" / "result.json").exists()
    done = {k: v for k, v in _snapshot(out).items() if k.startswith(("step_", "baseline"))}

    assert _dmo(heave_file, "--out", out, "--resume", "--quiet", "--no-report") == 0
    assert (out / "dmo.csv").read_bytes() == reference
    after = _snapshot(out)
    for name, (mtime, content) in done.items():     # completed steps never recomputed
        assert after[name] == (mtime, content), name
    # resuming a finished DMO computes nothing and changes no step
    assert _dmo(heave_file, "--out", out, "--resume", "--quiet", "--no-report") == 0
    assert {k: v for k, v in _snapshot(out).items() if k.startswith("step_")} == \
           {k: v for k, v in after.items() if k.startswith("step_")}
    assert (out / "dmo.csv").read_bytes() == reference


def _one_error_line(capsys) -> str:
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1, err
    return err[0]


def test_resume_on_another_designs_folder(heave_dmo, heave_file, tmp_path, capsys):
    import shutil

    folder = tmp_path / "heave"
    shutil.copytree(heave_dmo, folder)
    before = _snapshot(folder)
    assert _dmo(LATDIR, "--out", folder, "--resume", "--quiet") == 2
    line = _one_error_line(capsys)
    assert line.startswith("design: error: ") and str(folder / "manifest.json") in line
    assert "lctr_hover_heave" in line and "lctr_hover_latdir" in line
    assert _snapshot(folder) == before
    # the same design without --resume: refused, nothing overwritten
    assert _dmo(heave_file, "--out", folder, "--quiet") == 2
    assert "--resume" in _one_error_line(capsys)
    assert _snapshot(folder) == before
    # other DMO settings on resume: refused
    assert _dmo(heave_file, "--out", folder, "--resume", "--step", "7", "--quiet") == 2
    assert "step_percent" in _one_error_line(capsys)
    assert _snapshot(folder) == before
    # a DMO made from another version of the design file: refused
    manifest = json.loads((folder / "manifest.json").read_text())
    manifest["design_sha256"] = "0" * 64
    (folder / "manifest.json").write_text(json.dumps(manifest))
    before = _snapshot(folder)
    assert _dmo(heave_file, "--out", folder, "--resume", "--quiet") == 2
    assert "content hash differs" in _one_error_line(capsys)
    assert _snapshot(folder) == before


def test_dmo_section_naming_a_missing_spec(tmp_path, capsys):
    text = HEAVE.read_text()
    assert "dmo: {specs: [RmsAcG1.strain_beam]" in text
    bad = tmp_path / "designs" / "bad_dmo.yaml"
    bad.parent.mkdir()
    bad.write_text(text.replace("dmo: {specs: [RmsAcG1.strain_beam]", "dmo: {specs: [RmsAcG1.strain_chord]"))
    line_no = next(i for i, line in enumerate(bad.read_text().splitlines(), 1) if line.startswith("dmo:"))
    out = tmp_path / "out"
    out.mkdir()
    (out / "keep.txt").write_text("mine")
    before = _snapshot(out)
    assert _dmo(bad, "--out", out, "--quiet") == 2
    line = _one_error_line(capsys)
    assert f"{bad}:{line_no}: field dmo.specs" in line and "RmsAcG1.strain_chord" in line
    assert _snapshot(out) == before


def test_settings_validation(tmp_path, capsys):
    assert _dmo(HEAVE, "--out", tmp_path / "a", "--step", "0", "--quiet") == 2
    assert "step_percent must be positive" in _one_error_line(capsys)
    assert not (tmp_path / "a").exists()
    assert _dmo(HEAVE, "--out", tmp_path / "b", "--resume", "--quiet") == 2
    assert "no DMO to resume" in _one_error_line(capsys)
    assert not (tmp_path / "b").exists()


def test_freezing_two_specs_state_machine():
    """Two DMO specs (say beam and chord strain, as in Sec. 6.2.3): both tightened together; the
    one that misses its requirement is frozen at its last met margin, the other continues from
    the margin it met; the DMO ends when the last one misses."""
    from workbench.optimize.dmo import DmoSettings, _State

    settings = DmoSettings(("beam", "chord"), step_percent=10.0, start_percent=-20.0, steps=20)
    state = _State(settings, {"beam": 0, "chord": 0}, {}, ["beam", "chord"], x_warm=[0.0])
    state.advance(0, True, {}, [1.0])
    state.advance(1, True, {}, [2.0])
    assert state.margins == {"beam": 0.0, "chord": 0.0} and state.pareto == 1
    state.advance(2, False, {"chord": 0.05}, [9.0])       # chord cannot reach 0 %
    assert state.active == ["beam"] and "chord" in state.frozen
    assert state.margins == {"beam": 0.0, "chord": -0.1}  # chord back at its last met margin
    assert state.x_warm == [2.0] and not state.done       # retried from the last feasible gains
    state.advance(3, True, {}, [3.0])
    assert state.margins == {"beam": 0.1, "chord": -0.1} and state.pareto == 3
    state.advance(4, False, {"beam": 0.01}, [9.0])
    assert state.done and state.pareto == 3 and "step 4 infeasible" in state.end_reason


def test_freeze_after_cap_ends_without_an_infeasible_step():
    from workbench.optimize.dmo import DmoSettings, _State

    settings = DmoSettings(("beam",), 10.0, 0.0, 20, {"beam": 20.0})
    state = _State(settings, {"beam": 0}, {}, ["beam"])
    for step in range(3):
        assert not state.done
        state.advance(step, True, {}, [float(step)])
    assert state.done and state.pareto == 2 and state.margins == {"beam": 0.2}
    assert "freeze_after" in state.end_reason
