"""Your own aircraft model from A, B, C, D matrices to an optimised design and its report.

A hypothetical 8-state rigid helicopter in hover (longitudinal and lateral body axes, ft, rad,
inches of stick) written as a generic state-space model file, a two-axis ACAH design file around
it with the rigid-aircraft spec set, then the same steps as ``design model show``, ``design
run`` and ``design report`` from Python. The derivatives are invented round numbers of the
right signs, not a real helicopter.

    python examples/own_helicopter.py [OUT_DIR]
"""
import sys
import tempfile
from pathlib import Path

import numpy as np

import workbench

ROOT = Path(__file__).resolve().parents[1]
work = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(tempfile.mkdtemp(prefix="own_heli_"))
work.mkdir(parents=True, exist_ok=True)

states = ["u", "w", "q", "theta", "v", "p", "r", "phi"]
inputs = ["dlon", "dcol", "dlat", "dped"]
g = 32.17
A = np.array([[-0.02, 0.01, 0.5, -g, 0.0, 0.0, 0.0, 0.0],        # u_dot
              [0.01, -0.3, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],         # w_dot
              [0.01, 0.0, -0.8, 0.0, 0.0, 0.0, 0.0, 0.0],         # q_dot
              [0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0],           # theta_dot
              [0.0, 0.0, 0.0, 0.0, -0.05, -0.5, 0.0, g],          # v_dot
              [0.0, 0.0, 0.0, 0.0, -0.02, -2.5, 0.1, 0.0],        # p_dot
              [0.0, 0.0, 0.0, 0.0, 0.01, -0.1, -0.4, 0.0],        # r_dot
              [0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0]])          # phi_dot
B = np.zeros((8, 4))
B[0, 0], B[2, 0] = 0.5, 0.12           # longitudinal cyclic: X, M
B[1, 1] = -6.0                         # collective: Z
B[4, 2], B[5, 2] = 0.4, 0.35           # lateral cyclic: Y, L
B[6, 3] = 0.3                          # pedal: N
model = workbench.LinearModel(A, B, np.eye(8), np.zeros((8, 4)), states=states, inputs=inputs,
                              outputs=states, name="own_heli_hover",
                              units={"u": "ft/s", "w": "ft/s", "q": "rad/s", "theta": "rad", "v": "ft/s",
                                     "p": "rad/s", "r": "rad/s", "phi": "rad", "dlon": "in", "dcol": "in",
                                     "dlat": "in", "dped": "in"})
model_file = workbench.write_model(model, work / "own_heli.yaml")     # the generic state-space YAML
print(workbench.load_model(model_file))                                # what `design model show` reads

axis = """    {name}:
      stick: {stick}
      actuator: {stick}
      response: {attitude}
      crossover: 2.0
      command_model: {{type: acah, axis: {kind}}}
      inverse: {{type: fit, output: {rate}, order: 1, range: [1.0, 10.0]}}
      feedback:
        - {{signal: {attitude}, reference: 0, proportional: K_{attitude}, integral_ratio: crossover/5}}
        - {{signal: {rate}, reference: 1, proportional: K_{rate}}}
"""
design_text = f"""name: own_heli_acah
plant:
  model: {model_file.name}
architecture:
  actuators: {{natural_frequency_hz: 8.0, damping: 0.7}}
  turbulence:                    # the summed actuator-RMS spec needs a gust input
    provenance: "assumed: first-order filters on one white-noise source, gains 0.1 in"
    filters: {{roll: {{gain: 0.1, break_frequency: 1.0}}, pitch: {{gain: 0.1, break_frequency: 1.0}}}}
  axes:
{axis.format(name="roll", stick="dlat", attitude="phi", rate="p", kind="lateral")}\
{axis.format(name="pitch", stick="dlon", attitude="theta", rate="q", kind="longitudinal")}\
gains:
  K_phi: {{initial: 2.0, bounds: [0.0, 20.0]}}
  K_p: {{initial: 1.0, bounds: [0.0, 10.0]}}
  K_theta: {{initial: 2.0, bounds: [0.0, 20.0]}}
  K_q: {{initial: 1.0, bounds: [0.0, 10.0]}}
specs:
  set: {ROOT / 'specs' / 'acah_hover_rigid.yaml'}
optimizer: {{max_iterations: 30}}
"""
design_file = work / "own_heli_acah.yaml"
design_file.write_text(design_text)
design = workbench.load_design(design_file)
folder, result = workbench.run(design, work / "result")
report = workbench.write_report([folder])
print(f"gains {result['gains']}; report: {report}")
