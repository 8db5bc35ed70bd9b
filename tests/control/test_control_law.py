"""The designed controller out: ``controller`` section of result.json, the exported control law
closed around the plant against the architecture's own closed loop, the Tustin laws at the notch
frequencies, the nacelle loops, and ``design export-controller``.

Independent sources: the closed loops are rebuilt with python-control's ``interconnect`` from the
exported files alone (not the architecture's LFT); the fits with ``fit_inverse_plant`` /
``crossfeed_gain`` on the plant; the notch parameters from the design YAML read with PyYAML.
"""
import json
import math
from dataclasses import replace
from pathlib import Path

import control
import numpy as np
import pytest
import yaml

from workbench.cli import main
from workbench.control import (Actuator, Architecture, ArchitectureDefinition, AxisDefinition,
                               FeedbackDefinition, InverseDefinition, NacelleController, NacelleDefinition,
                               SignalRef, first_order_command_model)
from workbench.control.blocks import Notch
from workbench.control.plant_fits import crossfeed_gain, fit_inverse_plant
from workbench.control.control_law import export_controller, tustin
from workbench.control.gains import GainDefinition, gain_table
from workbench.design import load_design
from workbench.errors import ConfigError
from workbench.lti import LinearModel, read_model
from workbench.optimize.run import evaluate_design

DESIGNS = Path(__file__).resolve().parents[2] / "designs"
LATDIR, HEAVE = DESIGNS / "lctr_hover_latdir.yaml", DESIGNS / "lctr_hover_heave.yaml"
W = np.logspace(-2, 2.5, 240)


@pytest.fixture(scope="module", params=[LATDIR, HEAVE], ids=["latdir", "heave"])
def exported(request, tmp_path_factory):
    """A committed design exported at gains off its initial ones (so the file's gains are used)."""
    design = load_design(request.param)
    free = design.initial_gains * 1.1
    out = tmp_path_factory.mktemp(design.name)
    paths = export_controller(design.architecture, free, out, sample_rate=100.0)
    return design, free, out, paths


def _closed_with_control(arch: Architecture, law: LinearModel, nacelles=()):
    """Law + actuators + plant with python-control, connected by signal names only."""
    rename_in = {u: u[2:] for u in law.inputs if u.startswith("y:")}
    rename_out = {f"{d.name}/ucmd": f"{d.name}/act/cmd" for d in arch.definition.axes}
    systems = [law.rename(inputs=rename_in, outputs=rename_out).to_control()]
    for d in arch.definition.axes:
        act = replace(d.actuator, name=f"{d.name}/act").model()
        systems.append(act.rename(outputs={f"{d.name}/act/pos": d.actuator_input}).to_control())
    plant = arch.bare_plant if nacelles else arch.plant
    systems.append(plant.to_control())
    for n in nacelles:
        systems.append(n.rename(inputs={u: u[2:] for u in n.inputs if u.startswith("y:")}).to_control())
    sticks = [u for u in law.inputs if u.endswith("/stick")]
    outputs = list(arch.plant.outputs) + list(rename_out.values())
    sys = control.interconnect(systems, inplist=sticks, outlist=outputs, check_unused=False)
    H = np.moveaxis(sys.frequency_response(W).frdata, -1, 0)
    return sticks, H


def _channel_error(H, ref):
    """Per channel: the largest |difference| over the grid relative to the channel's peak."""
    return np.max(np.abs(H - ref), axis=0) / np.maximum(np.max(np.abs(ref), axis=0), 1e-300)


# ---------------------------------------------------------------------------- the closed loop
def test_exported_law_closed_around_plant_reproduces_the_design_closed_loop(exported):
    design, free, out, paths = exported
    arch = design.architecture
    law = LinearModel.load(out / "control_law.npz")
    assert law.metadata["time_domain"] == "continuous"
    assert law.outputs == tuple(f"{a}/ucmd" for a in arch.axes())
    sticks, H = _closed_with_control(arch, law)
    ucmd = [f"{a}/ucmd" for a in arch.axes()]
    # "direct" (one LU per frequency): the factorised evaluation's own roundoff is ~1e-8 here
    ref = arch.closed_loop(free).freqresp(W, inputs=sticks, outputs=list(arch.plant.outputs) + ucmd,
                                          method="direct")
    assert _channel_error(H, ref).max() < 1e-9
    # every axis' command response (stick -> response), point by point against loop_model
    for axis in arch.axes():
        want = arch.loop_model("command", axis, free).freqresp(W, method="direct")[:, 0, 0]
        d = next(a for a in arch.definition.axes if a.name == axis)
        o = arch.plant.outputs.index(d.response.name)
        got = H[:, o, sticks.index(f"{axis}/stick")]
        assert np.max(np.abs(got - want) / np.abs(want)) < 1e-8, axis


def test_per_axis_files_are_the_rows_of_the_full_law_with_their_crossfeed_inputs(exported):
    design, free, out, _ = exported
    arch = design.architecture
    law = LinearModel.load(out / "control_law.npz")
    elements = json.loads((out / "controller.json").read_text())
    for axis in arch.axes():
        part = LinearModel.load(out / f"control_law_{axis}.npz")
        assert part.outputs == (f"{axis}/ucmd",)
        full = law.freqresp(W, inputs=list(part.inputs), outputs=[f"{axis}/ucmd"])
        np.testing.assert_allclose(part.freqresp(W), full, rtol=1e-12, atol=1e-15)
        others = [u for u in law.inputs if u not in part.inputs]
        if others:   # what the per-axis file leaves out does not reach this axis' command
            assert np.max(np.abs(law.freqresp(W, inputs=others, outputs=[f"{axis}/ucmd"]))) == 0.0
        into = [cf["from"] for cf in part.metadata["crossfeeds_in"]]
        assert into == [cf["from"] for ax in elements["axes"].values() for cf in ax["crossfeeds"]
                        if cf["to"] == axis]
        assert all(f"{a}/stick" in part.inputs for a in into)
    # the law has no actuator, turbulence-filter or test-input states
    assert not [s for s in law.states if "/act/" in s or "/ceti/" in s]


def test_mat_files_hold_the_same_law(exported, tmp_path):
    design, free, out, _ = exported
    paths = export_controller(design.architecture, free, tmp_path, fmt="mat")
    assert sorted(p.name for p in paths) == sorted(["controller.json", "control_law.mat"]
                                                   + [f"control_law_{a}.mat" for a in design.axes()])
    for p in paths[1:]:
        got, want = read_model(p), LinearModel.load(out / p.with_suffix(".npz").name)
        for m in "ABCD":
            np.testing.assert_array_equal(getattr(got, m), getattr(want, m))
        assert got.inputs == want.inputs and got.states == want.states and got.units == want.units


# ---------------------------------------------------------------------------- discrete
def _discrete_response(model: LinearModel, w, dt):
    sysd = control.ss(model.A, model.B, model.C, model.D, dt)
    return np.moveaxis(sysd.frequency_response(w).frdata, -1, 0)


def test_discrete_law_matches_the_continuous_one_at_every_notch_frequency(exported):
    design, free, out, _ = exported
    law = LinearModel.load(out / "control_law.npz")
    lawd = LinearModel.load(out / "control_law_discrete.npz")
    dt = lawd.metadata["dt_s"]
    assert lawd.metadata["time_domain"] == "discrete" and dt == pytest.approx(0.01, rel=1e-15)
    assert lawd.states == law.states and lawd.inputs == law.inputs
    doc = yaml.safe_load(design.path.read_text())
    notches = [n["frequency"] for ax in doc["architecture"]["axes"].values()
               for e in ax.get("feedback", []) + ax.get("structural", []) for n in e.get("notches", [])]
    notches += [n["frequency"] for ax in doc["architecture"]["axes"].values()
                for group in (ax.get("notches") or {}).values() for n in group]
    assert notches
    for w0 in notches:
        # the integrators and command models are prewarped at the crossover, not here: agreement
        # to their Tustin warping ((w dt)^2/12 ~ 2e-3 of their share at 16.6 rad/s)
        hd = _discrete_response(lawd, [w0], dt)[0]
        hc = law.freqresp([w0])[0]
        assert np.max(np.abs(hd - hc)) < 1e-3 * np.max(np.abs(hc))
    # the notch itself: the measured signal's path through a notch lands its minimum at w0
    exact_paths = 0
    for e in design.architecture.controller_elements(free)["axes"].values():
        for entry in e["feedback"]:
            for n in entry["notches"]:
                w0 = n["frequency_rad_s"]
                sensor = f"y:{next(iter(entry['weights']))}"
                axis = entry["label"].split("/")[0]
                grid = w0 * np.linspace(0.98, 1.02, 4001)
                kw = dict(inputs=[sensor], outputs=[f"{axis}/ucmd"])
                md = np.abs(_discrete_response(lawd.select(**kw), grid, dt)[:, 0, 0])
                mc = np.abs(law.freqresp(grid, **kw)[:, 0, 0])
                assert abs(grid[np.argmin(md)] / grid[np.argmin(mc)] - 1) < 2e-5
                if not {"integral", "derivative"} & set(entry):   # P only: exact at w0
                    exact_paths += 1
                    a, b = _discrete_response(lawd.select(**kw), [w0], dt), law.freqresp([w0], **kw)
                    assert abs(a[0, 0, 0] / b[0, 0, 0] - 1) < 1e-9
    assert exact_paths == (1 if design.name == "lctr_hover_latdir" else 0)     # roll's p_meas entry


def test_prewarp_is_what_puts_the_notch_depth_at_its_frequency():
    notch = Notch(16.6, 0.11, 0.6, name="n")
    dt, w0 = 0.01, 16.6
    exact = tustin(notch.model(), dt, w0)
    plain = tustin(notch.model(), dt, None)
    want = notch.transfer([w0])[0]
    assert abs(_discrete_response(exact, [w0], dt)[0, 0, 0] / want - 1) < 1e-12
    # plain Tustin maps w0 to (2/dt) atan(w0 dt/2), 0.23 % low: the depth is missed at w0
    assert abs(_discrete_response(plain, [w0], dt)[0, 0, 0] / want - 1) > 1e-2


def test_a_sample_rate_below_a_notch_is_one_located_error(exported, tmp_path):
    design, free, _, _ = exported
    with pytest.raises(ConfigError, match="too low") as info:
        export_controller(design.architecture, free, tmp_path / "law", sample_rate=2.0)   # Nyquist 6.3 rad/s
    assert "\n" not in str(info.value)
    assert not (tmp_path / "law").exists()          # every model is built before a file is written


# ---------------------------------------------------------------------------- elements
def test_result_controller_section_lists_every_realised_element_of_latdir(tmp_path):
    gains = {"K_phi": -11.0, "K_p": -7.5, "K_r": 70.0, "K_str_roll": 0.004, "K_str_yaw": -0.003}
    (tmp_path / "result.json").write_text(json.dumps({"gains": gains}))
    doc = json.loads(json.dumps(evaluate_design(LATDIR, gains_file=tmp_path / "result.json")))   # JSON-ready
    ctrl = doc["controller"]
    design = load_design(LATDIR)
    plant = design.architecture.plant
    roll, yaw = ctrl["axes"]["roll"], ctrl["axes"]["yaw"]
    for ax, inp, out, order in ((roll, "dlat", "p", 1), (yaw, "dped", "r", 0)):
        fit = fit_inverse_plant(plant, inp, out, order, (1.0, 10.0))
        assert ax["inverse"]["fitted"] and ax["inverse"]["fit_output"] == out
        assert ax["inverse"]["gain"] == fit.gain and ax["inverse"]["time_constant_s"] == fit.time_constant
        assert ax["inverse"]["fit_range_rad_s"] == [1.0, 10.0]
    for ax, (src, dst, out, inputs) in ((roll, ("roll", "yaw", "r", ("dlat", "dped"))),
                                        (yaw, ("yaw", "roll", "p", ("dped", "dlat")))):
        (cf,) = ax["crossfeeds"]
        assert (cf["from"], cf["to"], cf["source"], cf["fit_output"]) == (src, dst, "fit", out)
        assert cf["value"] == crossfeed_gain(plant, *inputs, out, (0.5, 5.0))
        assert cf["fit_range_rad_s"] == [0.5, 5.0] and f"{dst}/ucmd" in cf["acts_on"]
    # notches as written in the design file
    raw = yaml.safe_load(LATDIR.read_text())["architecture"]["axes"]
    for name, ax in (("roll", roll), ("yaw", yaw)):
        want = [n for e in raw[name]["feedback"] for n in e.get("notches", [])]
        got = [n for e in ax["feedback"] for n in e["notches"]]
        assert [(n["frequency_rad_s"], n["damping_num"], n["damping_den"]) for n in got] == \
            [(n["frequency"], n["damping_num"], n["damping_den"]) for n in want]
    # PI gains: the gain table's values and the file's ratios (crossover/5 = 0.4, pi_ratio 10)
    values = design.architecture.gain_table.as_dict(design.gains_from_file(tmp_path / "result.json"))
    phi, p, struct = roll["feedback"]
    assert phi["proportional"] == {**phi["proportional"], "gain": "K_phi", "value": values["K_phi"]}
    assert phi["ratio_rad_s"] == 0.4 and phi["integral"]["value"] == pytest.approx(0.4 * values["K_phi"], rel=1e-15)
    assert p["proportional"]["value"] == values["K_p"] and "integral" not in p and p["reference_derivative"] == 1
    assert struct["structural"] and struct["ratio_key"] == "pi_ratio" and struct["ratio_rad_s"] == 10.0
    assert struct["proportional"]["value"] == values["K_str_roll"]
    assert struct["integral"]["value"] == pytest.approx(10.0 * values["K_str_roll"], rel=1e-15)
    assert struct["integral"]["leak_rad_s"] == 0.1
    assert yaw["feedback"][0]["proportional"]["value"] == values["K_r"]
    # delay: the actuator's 2 zeta / wn, with the file's Pade order
    assert roll["delay"]["time_s"] == pytest.approx(2 * 0.7 / (2 * math.pi * 8.0), rel=1e-15)
    assert roll["delay"]["pade_order"] == 2
    assert roll["command_model"]["order"] == 2 and yaw["command_model"]["time_constant_s"] == 0.7
    assert ctrl["nacelles"] == [] and set(ctrl["law_outputs"]) == {"roll/ucmd", "yaw/ucmd"}


# ---------------------------------------------------------------------------- nacelle loops
def test_nacelle_loops_exported_as_their_own_models_close_to_the_same_loop(tmp_path):
    # a nacelle J th'' + c th' = torque tilting a rotor whose thrust drives the speed u
    plant = LinearModel([[0, 1, 0], [0, -2.0, 0], [5.0, 0, -0.1]], [[0, 0], [0.5, 0], [0, 1.0]],
                        np.eye(3), states=["th", "th_dot", "u"], inputs=["tq", "dlon"],
                        outputs=["th", "th_dot", "u"], units={"u": "ft/s", "th": "rad", "tq": "ft lbf"})
    speed = AxisDefinition(name="speed", stick="stick", actuator_input="nac_cmd", response=SignalRef("u"),
                           actuator=Actuator(8.0, 0.7), command_model=first_order_command_model("trc"),
                           delay=0.02, inverse=InverseDefinition(order=0, gain=5.0, time_constant=2.0),
                           feedback=(FeedbackDefinition(SignalRef("u"), proportional="K_u", integral_ratio=0.3),))
    pitch = AxisDefinition(name="pitch", stick="lon", actuator_input="dlon", response=SignalRef("u"),
                           actuator=Actuator(8.0, 0.7),
                           feedback=(FeedbackDefinition(SignalRef("u"), proportional=0.05, reference=None),))
    nacelle = NacelleDefinition("tq", "th", "th_dot", NacelleController(128.0, 0.5, 30.0), command="nac_cmd")
    arch = Architecture(plant, ArchitectureDefinition(axes=(speed, pitch), nacelles=(nacelle,)),
                        gain_table([GainDefinition("K_u", "free", initial=0.2, bounds=(0.0, 1.0))]), name="tilt")
    paths = export_controller(arch, [0.25], tmp_path, sample_rate=50.0)
    assert {"nacelle0.npz", "nacelle0_discrete.npz"} <= {p.name for p in paths}
    nac = LinearModel.load(tmp_path / "nacelle0.npz")
    assert nac.inputs == ("nac_cmd", "y:th", "y:th_dot") and nac.outputs == ("tq",)
    law = LinearModel.load(tmp_path / "control_law.npz")
    assert law.inputs == ("speed/stick", "y:u")          # a regulator axis has no stick input
    sticks, H = _closed_with_control(arch, law, nacelles=[nac])
    ref = arch.closed_loop([0.25]).freqresp(W, inputs=sticks, outputs=list(plant.outputs)
                                            + ["speed/ucmd", "pitch/ucmd"], method="direct")
    assert _channel_error(H, ref).max() < 1e-9
    elements = json.loads((tmp_path / "controller.json").read_text())
    assert elements["nacelles"][0]["proportional"] == 128.0 and elements["nacelles"][0]["command"] == "nac_cmd"
    assert LinearModel.load(tmp_path / "nacelle0_discrete.npz").metadata["dt_s"] == 0.02


# ---------------------------------------------------------------------------- command line
def test_export_controller_command(tmp_path, capsys):
    (tmp_path / "result.json").write_text(json.dumps({"gains": {"K_hdot": 0.45}}))
    out = tmp_path / "law"
    code = main(["export-controller", str(HEAVE), "--gains", str(tmp_path / "result.json"), "--out", str(out),
                 "--sample-rate", "80", "--format", "mat"])
    assert code == 0
    printed = capsys.readouterr().out.splitlines()
    assert sorted(Path(p).name for p in printed) == sorted(
        ["controller.json", "control_law.mat", "control_law_heave.mat", "control_law_discrete.mat",
         "control_law_heave_discrete.mat"])
    assert all(Path(p).exists() for p in printed)
    assert read_model(out / "control_law_discrete.mat").metadata["sample_rate_hz"] == 80.0
    assert json.loads((out / "controller.json").read_text())["axes"]["heave"]["feedback"][0][
        "proportional"]["value"] == 0.45


@pytest.mark.parametrize("argv, needle", [(["--sample-rate", "0"], "--sample-rate"),
                                          (["--sample-rate", "2"], "too low"),
                                          (["--gains", "missing.json"], "cannot read gains file")])
def test_export_controller_user_errors_are_one_line_exit_2(tmp_path, capsys, argv, needle):
    out = tmp_path / "law"
    code = main(["export-controller", str(LATDIR), "--out", str(out), *argv])
    err = capsys.readouterr().err
    assert code == 2 and needle in err and len(err.strip().splitlines()) == 1
    assert not out.exists()
