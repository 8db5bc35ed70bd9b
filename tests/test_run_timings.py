"""``design run`` prints the optimisation time and the whole command's wall time (with its load
and report shares) separately, and result.json's ``timings`` hold the same numbers.

Independent source: the test's own clock around the command (the printed total cannot exceed
it) and the arithmetic of disjoint intervals (the parts cannot sum to more than the whole). No
timing thresholds: only orderings, with the printed one-decimal rounding allowed for.
"""
from __future__ import annotations

import json
import re
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
#: Half a unit of the printed last digit (0.1 s), once per rounded number in a comparison.
ROUNDING_S = 0.05
#: Rounding of a sum of differences of perf_counter readings against one difference, s.
SUBTRACTION_ROUNDING_S = 1e-9
SUMMARY = re.compile(r"optimised in (?P<optimise>\d+\.\d) s; (?P<total>\d+\.\d) s in all "
                     r"\(load (?P<load>\d+\.\d) s, report (?P<report>\d+\.\d) s\)")


def test_run_prints_optimisation_and_total_time_and_records_them(tmp_path):
    """One iteration of the heave design: the summary line has both times, the total is at least
    the optimisation time and the sum of the parts, at most the test's own clock; result.json's
    optimize_s and load_s are the printed ones, and its total_s (which ends before the report)
    covers setup and optimisation."""
    started = time.perf_counter()
    proc = subprocess.run([sys.executable, "-m", "workbench.cli", "run", "designs/lctr_hover_heave.yaml",
                           "--max-iter", "1", "--out", str(tmp_path / "out")],
                          capture_output=True, text=True, cwd=ROOT)
    elapsed = time.perf_counter() - started
    assert proc.returncode == 0, proc.stderr
    match = SUMMARY.search(proc.stdout)
    assert match, proc.stdout
    printed = {k: float(v) for k, v in match.groupdict().items()}
    assert printed["total"] >= printed["optimise"]
    assert printed["total"] + 4 * ROUNDING_S >= printed["load"] + printed["optimise"] + printed["report"]
    assert printed["total"] <= elapsed + ROUNDING_S

    timings = json.loads((tmp_path / "out" / "result.json").read_text())["timings"]
    assert f"{timings['optimize_s']:.1f}" == match["optimise"] and f"{timings['load_s']:.1f}" == match["load"]
    # differences of one clock's readings: equal sums but for the rounding of a few subtractions
    assert timings["setup_s"] >= timings["load_s"] + timings["initial_s"] - SUBTRACTION_ROUNDING_S
    assert (timings["total_s"] >= timings["setup_s"] + timings["optimize_s"] + timings["result_s"]
            - SUBTRACTION_ROUNDING_S)
    assert printed["total"] + ROUNDING_S >= timings["total_s"]
