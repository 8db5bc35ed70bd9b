"""Benchmark: every analysed path of a design, evaluated by the assembled architecture versus
rebuilding the same loops with python-control ``interconnect`` + ``frequency_response``.

Run on demand (not part of the test suite)::

    python tests/benchmarks/bench_architecture.py

For the lat/dir design and for a 100-state random flexible plant with 4 axes it prints, measured
side by side in one run: the time of one evaluation of every path (all kinds, all axes, one
frequency grid, at a new gain vector), the time with exact gradients relative to it (target
<= 3x), and the python-control time relative to it (target >= 50x). The python-control rebuild
closes the same fixed system (plant + controller filters) with the same diagonal gain matrix, one
interconnect per loop configuration (all loops closed; each actuator broken, with and without
structural feedback), then one ``frequency_response`` per configuration.
"""
from __future__ import annotations

import time
from pathlib import Path

import control as ct
import numpy as np

from workbench.control import Architecture
from workbench.control.analysis import PATH_KINDS
from workbench.control.signal_names import SignalKind
from workbench.design import architecture_from_sections
from workbench.design import load_design
from workbench.lti import LinearModel

ROOT = Path(__file__).resolve().parents[2]
W = np.logspace(-2, 2, 500)


def random_flexible_plant(n_axes: int = 4, n_modes: int = 46, seed: int = 0) -> LinearModel:
    """A 100-state plant: per axis an attitude/rate pair, plus lightly damped structural modes
    between 5 and 60 rad/s coupled to every input and output (deterministic with ``seed``)."""
    rng = np.random.default_rng(seed)
    n = 2 * n_axes + 2 * n_modes
    A = np.zeros((n, n))
    B = np.zeros((n, n_axes))
    for a in range(n_axes):
        A[2 * a, 2 * a + 1] = 1.0                         # attitude' = rate
        A[2 * a + 1, 2 * a + 1] = -rng.uniform(0.5, 2.0)  # rate damping
        B[2 * a + 1, a] = rng.uniform(0.5, 1.5)
        for b in range(n_axes):
            if b != a:
                B[2 * a + 1, b] = 0.1 * rng.standard_normal()
    freqs = np.sort(rng.uniform(5.0, 60.0, n_modes))
    for k, wk in enumerate(freqs):
        i = 2 * n_axes + 2 * k
        A[i, i], A[i, i + 1], A[i + 1, i] = -2 * 0.03 * wk, -wk ** 2, 1.0
        B[i] = 0.3 * rng.standard_normal(n_axes)
    outputs, rows, drows = [], [], []
    for a in range(n_axes):
        for kind in ("att", "rate", "acc"):
            c = np.zeros(n)
            if kind == "att":
                c[2 * a] = 1.0
            elif kind == "rate":
                c[2 * a + 1] = 1.0
                c[2 * n_axes::2] = 0.01 * rng.standard_normal(n_modes)
            else:                                         # modal acceleration: sum of mode accelerations
                sel = 2 * n_axes + 2 * np.arange(n_modes)
                wts = 0.5 * rng.standard_normal(n_modes)
                c = wts @ A[sel]
                drows.append((len(rows), wts @ B[sel]))
            outputs.append(f"{kind}{a}")
            rows.append(c)
    c = np.zeros(n)
    c[2 * n_axes + 1::2] = rng.standard_normal(n_modes)
    outputs.append("strain")
    rows.append(c)
    C = np.array(rows)
    D = np.zeros((len(rows), n_axes))
    for r, d in drows:
        D[r] = d
    return LinearModel(A, B, C, D, inputs=[f"u{a}" for a in range(n_axes)], outputs=outputs,
                       name="random_flexible")


def random_design(plant: LinearModel, n_axes: int = 4) -> Architecture:
    notch = {"frequency": 20.0, "damping_num": 0.05, "damping_den": 0.6}
    axes, gains = {}, {}
    for a in range(n_axes):
        axes[f"a{a}"] = {
            "stick": f"s{a}", "actuator": f"u{a}", "response": f"att{a}", "crossover": 2.0,
            "command_model": {"type": "acah"}, "delay": "auto",
            "inverse": {"type": "fit", "output": f"rate{a}", "order": 1},
            "notches": {"feedforward": [notch]},
            "crossfeeds": [{"to": f"a{(a + 1) % n_axes}", "gain": 0.05}],
            "feedback": [{"signal": f"att{a}", "reference": 0, "proportional": f"K_att{a}",
                          "integral_ratio": "crossover/5"},
                         {"signal": f"rate{a}", "reference": 1, "proportional": f"K_rate{a}",
                          "notches": [notch]}],
            "structural": [{"signal": f"acc{a}", "proportional": f"K_str{a}", "pi_ratio": 10.0,
                            "integral_leak": 0.1}],
        }
        gains.update({f"K_att{a}": {"initial": 4.0, "bounds": [0.0, 50.0]},
                      f"K_rate{a}": {"initial": 2.0, "bounds": [0.0, 50.0]},
                      f"K_str{a}": {"initial": 0.001, "bounds": [-1.0, 1.0]}})
    arch = {"turbulence": {"provenance": "assumed: benchmark", "strain": ["strain"],
                           "filters": {f"a{a}": {"gain": 0.1, "break_frequency": 1.0} for a in range(n_axes)}},
            "axes": axes}
    return architecture_from_sections(plant, arch, gains, name="random_4axis", source="<benchmark>")


def all_paths(arch: Architecture):
    paths = [(k, a) for a in arch.axes() for k in PATH_KINDS if k != "turbulence_strain"]
    return paths + [("turbulence_strain", s) for s in arch.strain_outputs]


def evaluate_all(arch: Architecture, gains, gradient: bool):
    an = arch.evaluate(gains)
    return [an.response(k, a, W, gradient=gradient) for k, a in all_paths(arch)]


def python_control_all(arch: Architecture, gains):
    """The same loops rebuilt with python-control: every block of the architecture as its own
    system, wired by ``interconnect`` with the architecture's connection list, the gains as
    connection weights; one interconnect and one ``frequency_response`` per loop configuration."""
    gamma = arch.gamma(gains)
    systems, owner_in, owner_out = [], {}, {}
    for k, b in enumerate(list(arch.blocks) + [arch.plant]):
        name = f"b{k}"
        systems.append(ct.ss(b.A, b.B, b.C, b.D, inputs=list(b.inputs), outputs=list(b.outputs), name=name))
        owner_in.update({u: name for u in b.inputs})
        owner_out.update({y: name for y in b.outputs})
    wiring = {}
    for out, inp, gain in arch.connections:
        wiring.setdefault(inp, []).append((owner_out[out], out, gain))
    ic = arch.interconnection
    for o in ic.measured:                                 # plant outputs -> controller
        wiring.setdefault(SignalKind.PLANT_OUTPUT.of(o), []).append((owner_out[o], o, 1.0))
    for i in ic.driven:                                   # controller -> plant inputs
        u = SignalKind.PLANT_INPUT.of(i)
        wiring.setdefault(i, []).append((owner_out[u], u, 1.0))
    configs = [("full", None)] + [(k, a) for a in arch.axes() for k in ("broken", "broken_nostruct")]
    out = []
    for kind, axis in configs:
        g = gamma * arch.lft.loop_mask(kind, axis) if axis else gamma
        conns = [[(owner_in[inp], inp)] + srcs for inp, srcs in wiring.items()]
        conns += [[(owner_in[v], v), (owner_out[z], z, float(gk))]
                  for v, z, gk in zip(ic.gain_outputs, ic.gain_inputs, g)]
        sys = ct.interconnect(systems, connections=conns, inplist=[(owner_in[e], e) for e in ic.inputs],
                              outlist=[(owner_out[o], o) for o in ic.outputs],
                              inputs=list(ic.inputs), outputs=list(ic.outputs), check_unused=False)
        out.append(ct.frequency_response(sys, W))
    return out


def timed(fn, repeat):
    best = np.inf
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def check_agreement(arch, gains, pc):
    """The python-control rebuild gives the same numbers (so the comparison is like for like)."""
    an = arch.evaluate(gains)
    full = pc[0]
    ic = arch.interconnection
    o, i = ic.outputs.index(f"{arch.axes()[0]}/response"), ic.inputs.index(f"{arch.axes()[0]}/stick")
    want = np.asarray(full.complex)[o, i]
    got = an.response("command", arch.axes()[0], W).value
    return float(np.max(np.abs(got - want) / np.abs(want)))


def bench(label, arch):
    rng = np.random.default_rng(1)
    g = arch.initial_gains * (1 + 0.05 * rng.standard_normal(len(arch.initial_gains)))
    evaluate_all(arch, g, False)                          # the per-grid plant response, once
    t_eval = timed(lambda: evaluate_all(arch, g, False), 20)
    t_grad = timed(lambda: evaluate_all(arch, g, True), 20)
    pc = python_control_all(arch, g)
    t_pc = timed(lambda: python_control_all(arch, g), 2)
    err = check_agreement(arch, g, pc)
    n_paths = len(all_paths(arch))
    print(f"{label:28s} states {arch.sigma.n_states:4d}  gain uses {len(arch.gain_uses):3d}  free gains "
          f"{len(arch.gain_names):3d}  paths {n_paths:3d}  grid {len(W)}")
    print(f"{'':28s} evaluation {1e3 * t_eval:8.2f} ms   with gradient {1e3 * t_grad:8.2f} ms "
          f"({t_grad / t_eval:4.2f}x, target <= 3)   python-control {1e3 * t_pc:9.1f} ms "
          f"({t_pc / t_eval:6.0f}x, target >= 50)   agreement {err:.1e}")


def main():
    _d = load_design(ROOT / "designs" / "lctr_hover_latdir.yaml")
    _, latdir = _d.plant, _d.architecture
    bench("lctr_hover_latdir", latdir)
    plant = random_flexible_plant()
    assert plant.n_states == 100
    bench("random flexible, 100 states", random_design(plant))


if __name__ == "__main__":
    main()
