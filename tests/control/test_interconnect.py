"""The assembled heave closed loop against an independent python-control ``interconnect`` of the
same blocks (Fig. 6.1 wired by hand here, signal by signal)."""
import control as ct
import numpy as np
import pytest
from scipy.optimize import linear_sum_assignment


W = np.logspace(-2, 2, 400)


def _ss(model, inputs, outputs, name):
    """A block's LinearModel as a python-control system with this test's own signal names."""
    return ct.ss(model.A, model.B, model.C, model.D, inputs=inputs, outputs=outputs, name=name)


def _heave_interconnect(plant, arch, gains, broken=False):
    """Fig. 6.1 for the heave design, independently wired; returns a python-control system."""
    g = arch.gain_table.as_dict(gains)
    ax = arch.realised_axes["heave"]
    cm, inv, delay, act, ceti = ax.command_model, ax.inverse, ax.delay, ax.actuator, ax.turbulence
    (ffn,), = [ax.ff_notches]
    rigid, structural = ax.entries
    (fbn,) = rigid.notches
    ratio_i = 1.5 / 5.0                                   # crossover/5, Sec. 6.1.7.1
    pi_ratio, leak = 10.0, 0.1                            # Eqn 6.7 and the design's washout
    s = ct.tf("s")
    systems = [
        _ss(cm.model(), ["stick"], ["c0", "c1"], "cm"),
        _ss(delay.model(), ["stick"], ["stick_delayed"], "delay"),
        _ss(cm.model(), ["stick_delayed"], ["r0", "r1"], "ref"),
        _ss(inv.model(), ["c0", "c1"], ["ff_raw"], "inverse"),
        _ss(ffn.model(), ["ff_raw"], ["ff"], "ff_notch"),
        ct.summing_junction(["hdot", "d"], "hdot_m", name="dist"),
        _ss(fbn.model(), ["hdot_m"], ["hdot_n"], "fb_notch"),
        ct.summing_junction(["r0", "-hdot_n"], "e", name="err"),
        ct.ss(g["K_hdot"] * (s + ratio_i) / s, inputs="e", outputs="u_rigid", name="pi"),
        ct.summing_junction(["a_z_wingtip", "-w_dot"], "a_mode", name="isolate"),
        ct.ss(-g["K_str_heave"] * (s + leak + pi_ratio) / (s + leak), inputs="a_mode",
              outputs="u_str", name="str_pi"),
        ct.summing_junction(["ff", "u_rigid", "u_str"], "ucmd", name="sum"),
        ct.summing_junction(["inj"] if broken else ["ucmd", "inj"], "act_in", name="break"),
        _ss(act.model(), ["act_in"], ["pos", "rate"], "actuator"),
        _ss(ceti.model(), ["turb"], ["t_eq"], "ceti"),
        ct.summing_junction(["pos", "t_eq"], "dcol", name="plant_in"),
        plant.to_control(),
    ]
    return ct.interconnect(systems, inplist=["stick", "d", "turb", "inj"],
                           outlist=["hdot_m", "r0", "strain_root_beam", "pos", "ucmd"],
                           inputs=["stick", "d", "turb", "inj"],
                           outputs=["resp", "cm", "strain", "pos", "ucmd"], check_unused=False)


def _fresp(sys, o, i):
    return sys(1j * W, squeeze=False)[sys.output_labels.index(o), sys.input_labels.index(i)]


@pytest.mark.parametrize("gains", [None, [0.35, -0.004]])
def test_heave_closed_loop_equals_python_control(heave, gains):
    plant, arch = heave
    free = arch.initial_gains if gains is None else np.array(gains)
    ref = _heave_interconnect(plant, arch, free)
    an = arch.evaluate(free)
    for kind, (o, i) in {"command": ("resp", "stick"), "command_model": ("cm", "stick"),
                         "disturbance": ("resp", "d"), "actuator_command": ("pos", "stick"),
                         "turbulence_actuator": ("pos", "turb")}.items():
        got = an.response(kind, "heave", W).value
        want = _fresp(ref, o, i)
        assert np.max(np.abs(got - want) / np.abs(want)) < 1e-8, kind
    got = an.response("turbulence_strain", "strain_root_beam", W).value
    want = _fresp(ref, "strain", "turb")
    assert np.max(np.abs(got - want) / np.abs(want)) < 1e-8
    # the state-space closed loop too
    cl = arch.closed_loop(free)
    H = cl.freqresp(W)
    want = _fresp(ref, "resp", "stick")
    got = H[:, cl.outputs.index("heave/response"), cl.inputs.index("heave/stick")]
    assert np.max(np.abs(got - want) / np.abs(want)) < 1e-8
    # closed-loop eigenvalues, matched one to one
    lam = np.linalg.eigvals(arch.closed_loop_matrix(free)[0])
    mu = ref.poles()
    assert len(lam) == len(mu)
    cost = np.abs(lam[:, None] - mu[None, :])
    r, c = linear_sum_assignment(cost)
    assert np.max(cost[r, c] / np.maximum(np.abs(mu[c]), 1e-3)) < 1e-8


def test_heave_broken_loop_equals_python_control(heave):
    plant, arch = heave
    free = arch.initial_gains
    ref = _heave_interconnect(plant, arch, free, broken=True)
    want = -_fresp(ref, "ucmd", "inj")                    # L = -return/injection
    got = arch.evaluate(free).response("broken", "heave", W).value
    assert np.max(np.abs(got - want) / np.abs(want)) < 1e-8
    exported = arch.loop_model("broken", "heave", free)
    assert np.max(np.abs(exported.freqresp(W)[:, 0, 0] - want) / np.abs(want)) < 1e-8
    assert "1/(1+L)" in exported.metadata["convention"]
