"""LCTR2 full-order plant in the design loop: time per phase of trim + linearization + one full
spec evaluation of designs/lctr_acah_full.yaml (issue 10 asks this be stated).

Run: ``python tests/benchmarks/bench_lctr2.py``. Phases, each timed on its own, in one run:

* ``assemble``   load models/lctr2.yaml and build the symbolic CasADi model (residual, outputs);
* ``trim``       hover harmonic-balance trim (Sec. 3.4);
* ``linearize``  exact Jacobians over the azimuths, MBC, averaging, sym/antisym transform (Sec. 3.6);
* ``design``     the design file made live on that plant (nacelle loops closed, architecture
                 assembled, spec set loaded) -- the plant itself read from the cache that
                 ``plant: {aircraft: ...}`` keeps, which this run has just written;
* ``evaluate``   one evaluation of every spec of the design at its initial gains, cold (first
                 frequency grids) and ``evaluate_warm`` again at slightly different gains (what
                 one optimiser iteration costs without gradients).

The plant is the one the design reads (``plant: {aircraft: models/lctr2.yaml, condition:
{speed_kt: 0}}``): the nacelle hinge rates and the climb rate ``hdot`` are outputs of the model
itself, and the nacelle torques stay in lbf ft (``LinearModel.connect`` judges the nacelle loop
after equilibration, so the 1e5 lbf ft unit the earlier plant file used is no longer needed).
"""
from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).parents[2]
MODEL = ROOT / "models" / "lctr2.yaml"
DESIGN = ROOT / "designs" / "lctr_acah_full.yaml"


def timed_plant() -> tuple[object, dict]:
    """Assemble, trim and linearize models/lctr2.yaml in hover; returns (model, seconds by phase)."""
    from workbench.aircraft.aircraft_data import load_aircraft
    from workbench.aircraft.linearize import linearize
    from workbench.aircraft.trim import TrimCondition, trim

    times = {}
    t0 = time.perf_counter()
    aircraft = load_aircraft(MODEL)
    times["assemble"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    result = trim(aircraft, TrimCondition())
    times["trim"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    model = linearize(aircraft, result.point)
    times["linearize"] = time.perf_counter() - t0
    return model, times


def timed_design(times: dict) -> tuple[object, object]:
    """The design on the (now cached) plant and one cold and one warm full evaluation."""
    from workbench.design.plant_source import plant_from_section
    from workbench.design import load_design

    # the design's own plant path, so that the design below reads this run's plant from the cache
    t0 = time.perf_counter()
    plant_from_section({"aircraft": "models/lctr2.yaml", "condition": {"speed_kt": 0}}, ROOT)
    times["plant_cache"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    design = load_design(DESIGN)
    times["design"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    evaluation = design.evaluate()
    times["evaluate"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    design.evaluate(design.initial_gains * (1.0 + 1e-3))
    times["evaluate_warm"] = time.perf_counter() - t0
    return design, evaluation


def main() -> int:
    model, times = timed_plant()
    print(f"plant: {model.n_states} states, {model.n_inputs} inputs, {model.n_outputs} outputs")
    design, evaluation = timed_design(times)
    total = sum(v for k, v in times.items() if k != "evaluate_warm")
    for key, value in times.items():
        print(f"{key:14s} {value:8.2f} s  ({value / total:5.1%} of all but evaluate_warm)")
    core = times["assemble"] + times["trim"] + times["linearize"] + times["design"] + times["evaluate"]
    print(f"{'total':14s} {core:8.2f} s  (assemble + trim + linearize + design + one evaluation)")
    levels = np.bincount([r.level for r in evaluation.results], minlength=4)[1:]
    print(f"specs evaluated: {len(evaluation.results)}  (Level 1/2/3: {levels[0]}/{levels[1]}/{levels[2]})"
          f", closed-loop states {design.architecture.closed_loop().n_states}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
