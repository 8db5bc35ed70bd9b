"""Trim and linearize our own flexible LCTR2 in hover (the 63-state plant of the full-order
design), then look at its structural modes. About a minute for the first trim.

    python examples/lctr2_trim_linearize.py [OUT.npz]
"""
import sys
from pathlib import Path

import numpy as np

from workbench.aircraft import TrimCondition, linearize, load_aircraft, trim

ROOT = Path(__file__).resolve().parents[1]
aircraft = load_aircraft(ROOT / "models" / "lctr2.yaml")
result = trim(aircraft, TrimCondition(speed=0.0))                  # hover, ft/s
print(f"trimmed in {result.iterations} Newton steps, residual {result.max_residual:.1e}; "
      f"pitch {np.degrees(result.unknowns['theta']):.2f} deg")
plant = linearize(aircraft, result.point)                          # exact CasADi Jacobians, MBC
print(f"{plant.n_states} states, {plant.n_inputs} inputs, {plant.n_outputs} outputs")
modes = plant.modes()                                              # a table, one row per mode
structural = modes[(modes["frequency"] > 5.0) & (modes["damping"] < 0.2)]
print(structural[["frequency", "damping", "dominant"]].head(8).to_string())
if len(sys.argv) > 1:
    print(f"saved {plant.save(Path(sys.argv[1]))}")
