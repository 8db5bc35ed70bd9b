"""Harmonic-balance trim: every blade's harmonics vs blade 1's (Sec. 3.4.2), side by side.

Run from the repository root: ``python -m tests.benchmarks.bench_trim [--repeat N]``. For the LCTR2 hover with three wing
modes and fixed nacelles (59 states), with pinned nacelles (63 states) and at 15 kt (63 states)
it trims the same aircraft with ``blades="all"`` (130/132/134 unknowns, the residual at all
``N_psi`` azimuths) and ``blades="one"`` (46/48/50 unknowns, the residual at ``N_psi / N_b``
azimuths), in the same run and the same process, and prints the wall times, the ratio and the
differences of the two operating points (``point_difference`` of tests/support/trims.py:
relative over the quantities that are not round-off zeros, absolute in units of the natural
scale over the others).

15 kt, not 40 kt: the LCTR2 of models/lctr2.yaml (no tail, nacelles at 86 deg) has no trim
beyond about 20 kt on the hover branch, on either path: from 19 to 20 kt the smallest singular
value of the scaled trim Jacobian halves (a fold), and Newton from the 20 kt trim fails at
20.5 kt; the speed continuation of ``trim`` then ends in the least-squares fallback at 40 kt.

The aircraft's residual Jacobian (built once per aircraft, shared by both paths and by every
later trim of it) is built before the timed trims and reported on its own line, so that the
ratio compares the trims and not the first-call set-up; ``first call`` is what a fresh
``trim`` call pays on top.
"""
from __future__ import annotations

import argparse
import time
from pathlib import Path


ROOT = Path(__file__).parents[2]

KNOT = 1.6878098571011957


def run(repeat: int) -> None:
    from tests.support.lctr2 import lctr2
    from tests.support.trims import point_difference
    from workbench.aircraft.trim import TrimCondition, trim

    cases = [("LCTR2 hover, 59 states", (3, False), 0.0),
             ("LCTR2 hover, 63 states", (3, True), 0.0),
             ("LCTR2 15 kt, 63 states", (3, True), 15.0)]
    print(f"{'case':26s} {'unknowns':>13s} {'all blades':>11s} {'blade 1':>9s} {'ratio':>6s} "
          f"{'rel diff':>8s} {'abs diff':>8s}")
    for label, variant, speed_kt in cases:
        t0 = time.perf_counter()
        aircraft = lctr2(*variant)
        assembled = time.perf_counter() - t0
        t0 = time.perf_counter()
        aircraft.jacobians.residual_derivatives
        jacobian = time.perf_counter() - t0
        condition = TrimCondition(speed=speed_kt * KNOT)
        times = {"all": [], "one": []}
        results = {}
        for _ in range(repeat):
            for mode in ("all", "one"):
                t0 = time.perf_counter()
                results[mode] = trim(aircraft, condition, blades=mode)
                times[mode].append(time.perf_counter() - t0)
        t_all, t_one = min(times["all"]), min(times["one"])
        relative, absolute = point_difference(results["all"].point, results["one"].point,
                                              aircraft)
        counts = f"{len(results['all'].unknowns)} -> {len(results['one'].unknowns)}"
        print(f"{label:26s} {counts:>13s} {t_all:9.2f} s {t_one:7.2f} s {t_all / t_one:6.2f} "
              f"{relative:8.1e} {absolute:8.1e}", flush=True)
        print(f"{'':26s} (assembly {assembled:.2f} s, residual Jacobian {jacobian:.2f} s, "
              f"iterations {results['all'].iterations}/{results['one'].iterations})")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=1, help="trims per path (best taken)")
    run(parser.parse_args().repeat)


if __name__ == "__main__":
    main()
