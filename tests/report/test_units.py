"""Units of the report's stick -> response figures: from the plant's units (``LinearModel.units``)
of each axis's response signal and stick input, angles in degrees, the axis-name rule for a plant
without units."""
from __future__ import annotations

import json
import math
import re
import shutil
from pathlib import Path

import numpy as np
import pytest

from workbench.lti.linear_model import LinearModel
from workbench.report.data import axis_rule_units, axis_units, collect, display_unit, signal_unit

HEAVE = Path(__file__).resolve().parents[2] / "designs" / "lctr_hover_heave.yaml"
DEG = 180.0 / math.pi


def _plant(units=None) -> LinearModel:
    """A one-state plant with outputs phi, r, vz and inputs dlat, dcol (units as given)."""
    return LinearModel([[-1.0]], [[1.0, 2.0]], [[1.0], [2.0], [3.0]], states=["x"], inputs=["dlat", "dcol"],
                       outputs=["phi", "r", "vz"], units=units)


def test_model_units_label_response_per_input():
    """A plant whose units say response m/s per input deg is labelled m/s/deg with scale 1:
    neither unit is an angle in rad, so both are shown as given. The axis is named heave on
    purpose: the axis-name rule would say ft/s/in, and the model's units must win over it."""
    plant = _plant({"vz": "m/s", "dcol": "deg"})
    u = axis_units("heave", plant.units, "vz", "dcol")
    assert (u.label, u.scale, u.source) == ("m/s/deg", 1.0, "model")


def test_radians_are_shown_in_degrees():
    """An attitude in rad is shown in deg and a rate in rad/s in deg/s, each with scale 180/pi
    (reports show degrees, the model stays in radians); a stick in rad is shown per deg, so
    its factor divides (rad/s per rad is deg/s per deg, scale 1)."""
    units = {"phi": "rad", "r": "rad/s", "dlat": "in", "dcol": "rad"}
    assert display_unit("rad") == (DEG, "deg")
    assert display_unit("rad/s^2") == (DEG, "deg/s^2")
    roll = axis_units("roll", units, "phi", "dlat")
    assert roll.label == "deg/in" and roll.scale == pytest.approx(DEG, rel=1e-15)
    yaw = axis_units("yaw", units, "r", "dlat")
    assert yaw.label == "deg/s/in" and yaw.scale == pytest.approx(DEG, rel=1e-15)
    per_rad = axis_units("yaw", units, "r", "dcol")
    assert per_rad.label == "deg/s/deg" and per_rad.scale == pytest.approx(1.0, rel=1e-15)


def test_unknown_units_are_shown_as_given():
    """A unit the report does not know is shown exactly as the model spells it, scale 1 (no
    guessing), and a stick unit with a slash is bracketed so the label reads one way."""
    u = axis_units("roll", {"vz": "furlong/fortnight", "dcol": "lbf/in"}, "vz", "dcol")
    assert (u.label, u.scale) == ("furlong/fortnight/(lbf/in)", 1.0)


def test_without_units_the_axis_rule_holds():
    """A plant without units is labelled by axis name exactly as before this change (deg/in,
    deg/s/in for yaw, ft/s/in for heave, scale 180/pi or 1); a plant giving only the response
    unit keeps the rule's inches of stick."""
    bare = _plant()
    for axis, label, scale in (("roll", "deg/in", DEG), ("yaw", "deg/s/in", DEG), ("heave", "ft/s/in", 1.0)):
        u = axis_units(axis, bare.units, "phi", "dlat")
        assert u == axis_rule_units(axis)
        assert (u.label, u.source, u.input) == (label, "axis rule", "in")
        assert u.scale == pytest.approx(scale, rel=1e-15)
    half = axis_units("heave", {"vz": "m/s"}, "vz", "dcol")
    assert (half.label, half.scale, half.source) == ("m/s/in", 1.0, "model")


def test_combined_and_derived_response_signals():
    """A response given as a combination has the unit its terms share, and none (so the rule)
    when they differ, since the weights then carry units the report cannot see; a derived
    signal of ``signals:`` resolves through its definition (an Eqn 6.6 isolate: the
    accelerometers' unit, its cg term being an angular acceleration times an arm)."""
    units = {"a_l": "ft/s^2", "a_r": "ft/s^2", "p_dot": "rad/s^2", "w_dot": "ft/s^2"}
    signals = {"sym": {"combine": {"a_l": 1.0, "w_dot": -1.0}},
               "iso": {"isolate": {"left": "a_l", "right": "a_r", "cg": "p_dot", "arm": 38.7}}}
    assert signal_unit({"a_l": 1.0, "a_r": 1.0}, units) == "ft/s^2"
    assert signal_unit({"a_l": 1.0, "p_dot": 38.7}, units) is None
    assert signal_unit("sym", units, signals) == "ft/s^2"
    assert signal_unit("iso", units, signals) == "ft/s^2"
    assert signal_unit("nowhere", units, signals) is None


def _figure_text(report: Path, kind: str, axis: str) -> str:
    """All SVG text of one report figure (the report writes text as text, not paths)."""
    page = report.read_text(encoding="utf-8")
    m = re.search(rf'<figure class="plot" data-kind="{kind}" data-axis="{axis}"[^>]*>(.*?)</figure>', page, re.S)
    assert m, (kind, axis)
    return " ".join(re.findall(r"<text[^>]*>(.*?)</text>", m.group(1), re.S))


@pytest.mark.parametrize("which", ["latdir", "heave"])
def test_committed_designs_keep_their_labels(which, latdir_result, heave_result):
    """The two committed designs (published plants that carry units) are labelled as before:
    roll deg/in and yaw deg/s/in (scale 180/pi), heave ft/s/in (scale 1), now read from the
    plant's units (source "model"), and their report figures say so on the gain axis and the
    step response ("1-in step")."""
    result = latdir_result if which == "latdir" else heave_result
    expected = {"latdir": {"roll": "deg/in", "yaw": "deg/s/in"}, "heave": {"heave": "ft/s/in"}}[which]
    view = collect(result)
    assert {a: u.label for a, u in view.units.items()} == expected
    for axis, u in view.units.items():
        assert u.source == "model"
        assert u.scale == pytest.approx(axis_rule_units(axis).scale, rel=1e-15)
        assert f"Gain (dB re 1 {expected[axis]})" in _figure_text(result / "report.html", "command", axis)
        step = _figure_text(result / "report.html", "step", axis)
        assert f"Response to a 1-in step ({u.response})" in step and "1-in stick step" in step


def test_report_of_a_plant_in_other_units(heave_result, tmp_path):
    """The heave design on the same plant saved with units m/s (hdot) and deg (dcol) is
    labelled m/s/deg with scale 1 end to end (collect, the command figure, the step figure),
    and its command response is the one of the committed design unscaled: the labels follow
    the model, not the axis name."""
    from workbench.lti.published import load_model

    plant = load_model("heave_multibody")
    plant.replace(units={**plant.units, "hdot": "m/s", "dcol": "deg"}).save(tmp_path / "plant.npz")
    text = HEAVE.read_text(encoding="utf-8")
    assert "model: heave_multibody" in text and "set: specs/acah_hover.yaml" in text
    text = text.replace("model: heave_multibody", "model: plant.npz")
    text = text.replace("set: specs/acah_hover.yaml", f"set: {HEAVE.parents[1] / 'specs' / 'acah_hover.yaml'}")
    design = tmp_path / "heave_si.yaml"
    design.write_text(text, encoding="utf-8")
    d = tmp_path / "result"
    shutil.copytree(heave_result, d)
    (d / "report.html").unlink(missing_ok=True)
    data = json.loads((d / "result.json").read_text())
    data["design"]["file"] = str(design)
    (d / "result.json").write_text(json.dumps(data))

    view = collect(d)
    u = view.units["heave"]
    assert (u.label, u.scale, u.source) == ("m/s/deg", 1.0, "model")
    base = collect(heave_result)
    np.testing.assert_allclose(view.responses[("command", "heave")], base.responses[("command", "heave")],
                               rtol=1e-12)
    from workbench.report.html import write_report

    report = write_report([d])
    assert "Gain (dB re 1 m/s/deg)" in _figure_text(report, "command", "heave")
    step = _figure_text(report, "step", "heave")
    assert "Response to a 1-deg step (m/s)" in step and "1-deg stick step" in step
