"""Without saturation the simulation is the closed loop's linear response, to 1e-8.

Independent source: ``scipy.signal.lsim`` (its own matrix-exponential solution with the input
linear between samples) on the state-space models ``design loops`` writes
(``Architecture.loop_model("command", ...)`` and ``Architecture.closed_loop``), for a step and
for a random stick small enough that no actuator limit is reached (the test checks that too).
The sampled controller converges to the continuous one at first order in the sample time (the
zero-order hold's half-sample delay), and its plant side equals plant x actuator by frequency
response.
"""
import numpy as np
import pytest
import scipy.signal

from workbench.design import export_loops
from workbench.lti.linear_model import LinearModel
from workbench.simulation import ClosedLoopSimulation, StickTrace, step_input


def _lsim(model, u, t):
    return scipy.signal.lsim((model.A, model.B, model.C, model.D), u, t)[1].reshape(len(t), -1)


@pytest.mark.parametrize("name,axis", [("heave", "heave"), ("latdir", "roll"), ("latdir", "yaw")])
def test_step_equals_the_command_loop(request, name, axis):
    """A 0.5 in step: the response and the command model agree with lsim of the command loop
    to 1e-8 of their peak."""
    design = request.getfixturevalue(name)
    arch, g = design.architecture, design.initial_gains
    res = ClosedLoopSimulation(arch, g).run(step_input(axis, 0.5), duration=8.0, output_rate=100.0)
    assert all(v["rate_s"] == v["position_s"] == 0 for v in res.saturation.values())
    y = _lsim(arch.loop_model("command", axis, g), np.full(len(res.time), 0.5), res.time)
    for j, sig in enumerate((f"{axis}/response", f"{axis}/command_model")):
        peak = np.max(np.abs(y[:, j]))
        assert peak > 1e-3
        assert np.max(np.abs(res.signals[sig] - y[:, j])) <= 1e-8 * peak, sig


@pytest.mark.parametrize("name", ["heave", "latdir"])
def test_random_sticks_equal_the_closed_loop(request, tmp_path, name):
    """Random sticks on every axis at 50 Hz samples (linear between them): every output of the
    closed loop (actuators, strains, plant outputs) agrees with lsim of the ``closed_loop.npz``
    that ``design loops`` writes to 1e-8 of its peak, the internal step (1 ms) being finer than
    the input's samples."""
    design = request.getfixturevalue(name)
    arch, g = design.architecture, design.initial_gains
    export_loops(design.path, tmp_path, gains=g)
    cl = LinearModel.load(tmp_path / "closed_loop.npz")
    sim = ClosedLoopSimulation(arch, g)
    rng = np.random.default_rng(7)
    t_in = np.arange(0, 6.0 + 1e-9, 0.02)
    trace = StickTrace(t_in, {a: 0.05 * rng.standard_normal(t_in.size) for a in sim.stick_axes}, "random")
    res = sim.run(trace, duration=6.0, output_rate=50.0)
    assert all(v["rate_s"] == v["position_s"] == 0 for v in res.saturation.values())
    u = np.zeros((len(res.time), cl.n_inputs))
    for a in sim.stick_axes:
        u[:, cl.input_index(f"{a}/stick")[0]] = trace.values[a]
    y = _lsim(cl, u, res.time)
    for j, out in enumerate(cl.outputs):
        peak = np.max(np.abs(y[:, j]))
        assert np.max(np.abs(res.signals[out] - y[:, j])) <= 1e-8 * max(peak, 1e-300), out


def test_sampled_controller_converges_at_first_order(heave):
    """The Tustin law with a zero-order hold approaches the continuous loop at first order: the
    hold delays the law by h/2, so the step response's error is bounded by the closed form
    ``(h/2) max|dy/dt|`` of a pure delay and, being first order, stays above half of it
    (measured 0.72-0.73 of it at 100-400 Hz)."""
    arch, g = heave.architecture, heave.initial_gains
    ref = ClosedLoopSimulation(arch, g).run(step_input("heave", 0.5), duration=6.0, output_rate=100.0)
    err = []
    for rate in (100, 200, 400):
        res = ClosedLoopSimulation(arch, g, controller_rate=rate).run(step_input("heave", 0.5), duration=6.0,
                                                                      output_rate=100.0)
        err.append(np.max(np.abs(res.signals["heave/response"] - ref.signals["heave/response"])))
    err = np.array(err)
    slope = np.max(np.abs(np.gradient(ref.signals["heave/response"], ref.time)))
    delay_bound = np.array([0.5 / rate * slope for rate in (100, 200, 400)])
    assert np.all(err <= delay_bound) and np.all(err >= 0.5 * delay_bound), (err, delay_bound)


def test_plant_side_is_plant_times_actuator(heave):
    """The sampled case's plant side (the loop with the breaks open) from the injection to each
    plant output equals the plant's frequency response times the actuator's transfer."""
    arch = heave.architecture
    ps = ClosedLoopSimulation(arch, heave.initial_gains, controller_rate=100).plant_side
    w = np.geomspace(0.1, 100, 40)
    ax = arch.realised_axes["heave"]
    got = ps.freqresp(w, inputs=["heave/injection"], outputs=list(arch.plant.outputs))[:, :, 0]
    want = arch.plant.freqresp(w, inputs=[ax.actuator_input])[:, :, 0] * ax.actuator.transfer(w)[:, None]
    assert np.allclose(got, want, rtol=1e-9, atol=1e-12 * np.abs(want).max())


def test_sampled_controller_equals_the_discrete_loop(heave):
    """With the controller at 50 Hz the samples equal python-control's discrete loop: the plant
    side discretised with a zero-order hold (``control.c2d``), closed with the exported Tustin
    law through ``control.interconnect``, driven by the sampled stick (``forced_response``), to
    1e-8 of the peak (sensors read at each sample before the new command, the law's feedthrough
    acting within the sample, as a sampled-data loop does)."""
    import control

    arch, g = heave.architecture, heave.initial_gains
    sim = ClosedLoopSimulation(arch, g, controller_rate=50)
    res = sim.run(step_input("heave", 0.5), duration=5.0, output_rate=50.0)
    ps, law = sim.plant_side, sim.law
    sensors = [s.partition(":")[2] for s in law.inputs if s.startswith("y:")]
    assert "hdot" in sensors
    plant = control.c2d(control.ss(ps.A, ps.B[:, ps.input_index(["heave/injection"])], ps.C[ps.output_index(sensors)],
                                   0.0, inputs=["u"], outputs=sensors), 0.02, "zoh", name="plant")
    assert np.allclose(ps.D[ps.output_index(sensors), :], 0.0)
    law_sys = control.ss(law.A, law.B, law.C, law.D, dt=0.02, inputs=[s.replace(":", "_").replace("/", "_") for s in law.inputs],
                         outputs=["u"], name="law")
    loop = control.interconnect([plant, law_sys], connections=[["plant.u", "law.u"]] +
                                [[f"law.y_{s}", f"plant.{s}"] for s in sensors],
                                inplist=["law.heave_stick"], outlist=["plant.hdot"], dt=0.02)
    t = np.arange(251) * 0.02
    y = control.forced_response(loop, t, np.full(t.size, 0.5)).outputs
    peak = np.max(np.abs(y))
    assert peak > 0.1 and np.max(np.abs(res.signals["hdot"] - y)) <= 1e-8 * peak


@pytest.mark.slow
def test_full_order_design_equals_its_closed_loop():
    """The 63-state LCTR2 ACAH design (112 closed-loop states, plant from the cache or trimmed):
    0.2 in steps on every stick for 10 s, every output equal to lsim of its closed loop to 1e-8
    of its peak (no limit reached)."""
    from pathlib import Path

    from workbench.design import load_design

    design = load_design(Path(__file__).resolve().parents[2] / "designs" / "lctr_acah_full.yaml")
    arch, g = design.architecture, design.initial_gains
    sim = ClosedLoopSimulation(arch, g)
    trace = StickTrace(np.array([0.0, 1.0]), {a: np.full(2, 0.2) for a in sim.stick_axes}, "steps")
    res = sim.run(trace, duration=10.0, output_rate=100.0)
    assert all(v["rate_s"] == v["position_s"] == 0 for v in res.saturation.values())
    cl = sim.model
    u = np.zeros((len(res.time), cl.n_inputs))
    for a in sim.stick_axes:
        u[:, cl.input_index(f"{a}/stick")[0]] = 0.2
    y = _lsim(cl, u, res.time)
    for j, out in enumerate(cl.outputs):
        peak = np.max(np.abs(y[:, j]))
        assert np.max(np.abs(res.signals[out] - y[:, j])) <= 1e-8 * max(peak, 1e-300), out
