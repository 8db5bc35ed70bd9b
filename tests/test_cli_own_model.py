"""A user's own A, B, C, D helicopter model goes through ``design model show``, ``design run``
and ``design export-controller`` without any Python: three commands on two YAML files.

Independent source: python-control (the model's frequency response as the file states it).
"""
from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import control
import numpy as np

from workbench.design import load_design
from workbench.lti import load_model

ROOT = Path(__file__).resolve().parents[1]
G = 32.17
A = [[-0.02, 0.0, 0.5, -G, 0.0, 0.0, 0.0, 0.0], [0.0, -0.3, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
     [0.01, 0.0, -0.8, 0.0, 0.0, 0.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0],
     [0.0, 0.0, 0.0, 0.0, -0.05, -0.5, 0.0, G], [0.0, 0.0, 0.0, 0.0, -0.02, -2.5, 0.1, 0.0],
     [0.0, 0.0, 0.0, 0.0, 0.01, -0.1, -0.4, 0.0], [0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0]]
B = [[0.5, 0, 0, 0], [0, -6.0, 0, 0], [0.12, 0, 0, 0], [0, 0, 0, 0], [0, 0, 0.4, 0], [0, 0, 0.35, 0],
     [0, 0, 0, 0.3], [0, 0, 0, 0]]
STATES = ["u", "w", "q", "theta", "v", "p", "r", "phi"]
MODEL = f"""name: my_heli
description: a hypothetical 8-state hingeless helicopter in hover (invented derivatives)
states: {STATES}
inputs: [dlon, dcol, dlat, dped]
outputs: {STATES}
A: {A}
B: {B}
C: {np.eye(8).tolist()}
units: {{u: ft/s, w: ft/s, q: rad/s, theta: rad, v: ft/s, p: rad/s, r: rad/s, phi: rad, dlon: in,
         dcol: in, dlat: in, dped: in}}
"""
DESIGN = f"""name: my_heli_roll
plant: {{model: my_heli.yaml}}
architecture:
  turbulence:
    provenance: "assumed: one first-order filter, gain 0.1 in"
    filters: {{roll: {{gain: 0.1, break_frequency: 1.0}}}}
  axes:
    roll:
      stick: dlat
      actuator: dlat
      response: phi
      crossover: 2.0
      command_model: {{type: acah, axis: lateral}}
      inverse: {{type: fit, output: p, order: 1, range: [1.0, 10.0]}}
      feedback:
        - {{signal: phi, reference: 0, proportional: K_phi, integral_ratio: crossover/5}}
        - {{signal: p, reference: 1, proportional: K_p}}
gains:
  K_phi: {{initial: 2.0, bounds: [0.0, 20.0]}}
  K_p: {{initial: 1.0, bounds: [0.0, 10.0]}}
specs: {{set: {ROOT / 'specs' / 'acah_hover_rigid.yaml'}}}
optimizer: {{max_iterations: 20}}
"""


def _design(*args, cwd):
    return subprocess.run([sys.executable, "-m", "workbench.cli", *args], cwd=cwd, capture_output=True, text=True)


def test_own_model_show_run_and_export_without_python(tmp_path):
    """The file's model is python-control's ``ss(A, B, C, D)``; ``model show`` lists every
    state row and the matrices; ``run`` writes a result with its controller section; the
    exported law (and its Tustin form) is the design's law at the result's gains (its closed
    loop is checked against the design's in tests/control/test_control_law.py)."""
    (tmp_path / "my_heli.yaml").write_text(MODEL)
    (tmp_path / "my_heli_roll.yaml").write_text(DESIGN)
    model = load_model(tmp_path / "my_heli.yaml")
    w = np.logspace(-1, 1, 7)
    reference = control.ss(np.array(A), np.array(B, dtype=float), np.eye(8), np.zeros((8, 4)))
    ours = model.freqresp(w)
    theirs = np.moveaxis(control.frequency_response(reference, w).complex, -1, 0)
    np.testing.assert_allclose(ours, theirs, rtol=1e-10, atol=1e-14)

    shown = _design("model", "show", "my_heli.yaml", "--format", "json", cwd=tmp_path)
    assert shown.returncode == 0, shown.stderr
    doc = json.loads(shown.stdout)
    assert doc["states"] == STATES and np.array(doc["A"]).shape == (8, 8)

    ran = _design("run", "my_heli_roll.yaml", "--out", "result", "--quiet", "--no-report", cwd=tmp_path)
    assert ran.returncode == 0, ran.stderr
    result = json.loads((tmp_path / "result" / "result.json").read_text())
    assert set(result["gains"]) == {"K_phi", "K_p"} and "roll" in result["controller"]["axes"]

    exported = _design("export-controller", "my_heli_roll.yaml", "--gains", "result/result.json", "--out", "law",
                       "--sample-rate", "100", cwd=tmp_path)
    assert exported.returncode == 0, exported.stderr
    law = load_model(tmp_path / "law" / "control_law.npz")
    assert (tmp_path / "law" / "control_law_discrete.npz").is_file()
    design = load_design(tmp_path / "my_heli_roll.yaml")
    x = design.gains_from_file(tmp_path / "result" / "result.json")
    np.testing.assert_allclose(law.D, design.architecture.control_law(x).D, rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(law.freqresp(w), design.architecture.control_law(x).freqresp(w), rtol=1e-10)
