"""Benchmark: 60 s of the full-order LCTR2 design's closed loop at 100 Hz output.

``designs/lctr_acah_full.yaml`` (63-state plant, cached in ``reports/.cache``), linear plant,
continuous controller, every stick a 0.5 in step plus seed-1 CETI turbulence, actuator limits
active. Measured side by side in one run (best of ``--repeat``, wall-clock):

* ``simulate``: :meth:`ClosedLoopSimulation.run` (exact per-mode stepping at the 1 ms internal
  step, limits checked) — the target is under 10 s on the 2-core machine;
* ``lsim``: ``scipy.signal.lsim`` of the same closed loop and inputs on the 1 ms grid (linear,
  no limits; the yardstick), printed as the ratio simulate / lsim;
* ``sampled``: the same run with the controller sampled at 100 Hz (Tustin law, ZOH);
* ``nonlinear``: ``--nonlinear-duration`` s (default 10; 0 skips) of the control law around the
  nonlinear aircraft (:class:`NonlinearClosedLoopSimulation`, IDAS, rtol 1e-6) after a 0.05 in
  roll step, once (the trim, the integrator's build and the integration timed apart), printed
  beside the linear simulation of the same input and duration; then 8 s of a 2 in roll step, whose
  peaks are printed for both plants (where they part);
* ``saturating``: ``--saturating-duration`` s (default 8; 0 skips) of a 4 in pedal step, which
  drives the yaw actuator into its 100 in/s rate limit and its 10 in stop, flown nonlinear with
  the hard (switched) limits and with the smooth limits of width 1 % (``saturation_width``),
  beside the linear simulation (hard limits): peaks, time at each limit, IDAS steps, run time and
  when each nonlinear record parts from the linear one (measured: 9278 steps hard, 9255 smooth,
  44 s each; bank 0.147 rad against 0.052, parting at 0.44 s, during the saturation).

Run from the repository root: ``OPENBLAS_NUM_THREADS=1 python -m tests.benchmarks.bench_simulate
[--repeat N] [--duration S] [--nonlinear-duration S] [--saturating-duration S]``.
"""
from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np
import scipy.signal

from workbench.design import load_design
from workbench.errors import ModelError
from workbench.simulation import ClosedLoopSimulation, StickTrace, step_input, turbulence_noise
from workbench.simulation.nonlinear_simulation import NonlinearClosedLoopSimulation, trimmed_aircraft

ROOT = Path(__file__).resolve().parents[2]
#: in and s: the large roll step of the nonlinear comparison; IDAS fails at 8.49 s of it (the
#: nonlinear aircraft departs: corrector convergence failure), so it is flown for 8 s.
LARGE_ROLL_STEP, LARGE_STEP_DURATION = 2.0, 8.0
#: in: the pedal step of the saturating case (linear: 0.1 s at the yaw rate limit, 0.3 s at the stop).
SATURATING_PEDAL_STEP = 4.0
#: fraction of each limit: the smooth limits' band flown beside the hard ones.
SMOOTH_WIDTH = 0.01


def _best(fn, repeat):
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return min(times), out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--duration", type=float, default=60.0)
    ap.add_argument("--nonlinear-duration", type=float, default=10.0)
    ap.add_argument("--saturating-duration", type=float, default=8.0)
    args = ap.parse_args(argv)
    t0 = time.perf_counter()
    design = load_design(ROOT / "designs" / "lctr_acah_full.yaml")
    print(f"design loaded in {time.perf_counter() - t0:.1f} s")
    arch, g = design.architecture, design.initial_gains
    sim = ClosedLoopSimulation(arch, g)
    sticks = StickTrace(np.array([0.0, 1.0]), {a: np.full(2, 0.5) for a in sim.stick_axes}, "0.5 in steps")
    print(f"closed loop: {sim.model.n_states} states, {len(sim.actuators)} actuators, sticks {', '.join(sim.stick_axes)}")
    t_sim, res = _best(lambda: sim.run(sticks, args.duration, 100.0, turbulence_seed=1), args.repeat)
    print(f"simulate  {t_sim:7.2f} s   ({args.duration:g} s at 100 Hz; at the limits: {res.saturation})")
    h = res.metadata["internal_step_s"]
    t = np.arange(int(round(args.duration / h)) + 1) * h
    u = np.zeros((t.size, sim.model.n_inputs))
    for a in sim.stick_axes:
        u[:, sim.model.input_index(f"{a}/stick")[0]] = 0.5
    u[:, sim.model.input_index("turbulence")[0]] = turbulence_noise(1, h, t.size)
    m = sim.model
    t_lsim, _ = _best(lambda: scipy.signal.lsim((m.A, m.B, m.C, m.D), u, t), args.repeat)
    print(f"lsim      {t_lsim:7.2f} s   (scipy.signal.lsim, same loop and grid, no limits)")
    sampled = ClosedLoopSimulation(arch, g, controller_rate=100.0)
    t_smp, _ = _best(lambda: sampled.run(sticks, args.duration, 100.0, turbulence_seed=1), args.repeat)
    print(f"sampled   {t_smp:7.2f} s   (controller at 100 Hz, Tustin + ZOH)")
    print(f"ratio simulate / lsim = {t_sim / t_lsim:.2f}; target simulate < 10 s: "
          f"{'met' if t_sim < 10 else 'NOT met'}")
    if args.nonlinear_duration > 0 or args.saturating_duration > 0:
        t0 = time.perf_counter()
        aircraft, point = trimmed_aircraft(design.file.plant)
        print(f"trim {time.perf_counter() - t0:.1f} s")
    if args.nonlinear_duration > 0:
        _nonlinear(design, aircraft, point, args.nonlinear_duration)
    if args.saturating_duration > 0:
        _saturating(design, aircraft, point, args.saturating_duration)


def _nonlinear(design, aircraft, point, duration: float) -> None:
    """The nonlinear closed loop's cost, stated (no target: the issue asks for the time)."""
    arch, g = design.architecture, design.initial_gains
    nl = NonlinearClosedLoopSimulation(arch, g, aircraft, point)
    step = step_input("roll", 0.05)
    res = nl.run(step, duration)
    t_lin, _ = _best(lambda: nl.linear.run(step, duration), 1)
    m = res.metadata
    print(f"nonlinear {m['integration_seconds']:7.2f} s   ({duration:g} s at 100 Hz, 0.05 in roll step; IDAS "
          f"{m['idas']}); integrator build {m['build_seconds']:.1f} s")
    print(f"ratio nonlinear / linear simulate ({duration:g} s) = {m['integration_seconds'] / t_lin:.0f}")
    # a large step: where the two part (shown, not asserted)
    big = step_input("roll", LARGE_ROLL_STEP)
    res, lin = nl.run(big, LARGE_STEP_DURATION), nl.linear.run(big, LARGE_STEP_DURATION)
    print(f"roll step {LARGE_ROLL_STEP:g} in for {LARGE_STEP_DURATION:g} s, peaks nonlinear / linear (IDAS {res.metadata['integration_seconds']:.1f} s; "
          f"at the limits: {res.saturation}):")
    for s in ("phi", "p", "r", "theta", "hdot", "roll/actuator", "roll/actuator_rate", "strain_root_beam_wing_right"):
        print(f"  {s:30s} {np.abs(res.signals[s]).max():10.4g} {np.abs(lin.signals[s]).max():10.4g}")



def _saturating(design, aircraft, point, duration: float) -> None:
    """A pedal step into the yaw actuator's limits, nonlinear (hard and smooth limits) and linear."""
    arch, g = design.architecture, design.initial_gains
    step = step_input("yaw", SATURATING_PEDAL_STEP)
    runs = {}
    for label, width in (("hard", 0.0), (f"smooth {SMOOTH_WIDTH:g}", SMOOTH_WIDTH)):
        nl = NonlinearClosedLoopSimulation(arch, g, aircraft, point, saturation_width=width)
        try:
            runs[f"nonlinear {label}"] = nl.run(step, duration)
        except ModelError as exc:
            print(f"nonlinear {label}: {exc}")
    runs["linear"] = nl.linear.run(step, duration)
    print(f"pedal step {SATURATING_PEDAL_STEP:g} in for {duration:g} s:")
    for label, res in runs.items():
        m = res.metadata
        cost = (f"IDAS {m['integration_seconds']:.1f} s, build {m['build_seconds']:.1f} s, {m['idas']}"
                if "idas" in m else "exact stepping")
        print(f"  {label:18s} at the limits (s): "
              f"{ {a: v for a, v in res.saturation.items() if v['rate_s'] or v['position_s']} }; {cost}")
    print("  peaks:" + "".join(f" {label:>18s}" for label in runs))
    for s in ("psi", "r", "p", "phi", "yaw/actuator", "yaw/actuator_rate", "roll/actuator",
              "strain_root_beam_wing_right"):
        if all(s in res.signals for res in runs.values()):
            print(f"  {s:28s}" + "".join(f" {np.abs(res.signals[s]).max():18.4g}" for res in runs.values()))
    # where they part: the first time a nonlinear record is off the linear one by 10 % of its peak
    linear = runs["linear"]
    for s in ("phi", "roll/actuator", "r"):
        ref = linear.signals[s]
        parts = {label: res.time[np.argmax(np.abs(res.signals[s] - ref) > 0.1 * np.abs(ref).max())]
                 for label, res in runs.items() if label != "linear"}
        print(f"  {s} parts from linear (10 % of its peak) at t = "
              + ", ".join(f"{t:.2f} s ({label})" for label, t in parts.items()))


if __name__ == "__main__":
    main()
