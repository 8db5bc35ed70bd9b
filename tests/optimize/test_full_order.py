"""The full-order LCTR2 design (designs/lctr_acah_full.yaml) on the plant trimmed and linearized
from models/lctr2.yaml, and the two plant/architecture helpers it needs.

Fast: ``drop_states`` and shared nacelle commands on small hand-made models against closed forms.
Slow (trim + linearization ~35 s, ``design run`` several minutes): the design evaluates on the
63-state plant; after ``design run`` the closed loop is stable, checked independently of the
architecture's own LFT (python-control ``feedback`` of every exported broken loop, numpy
eigenvalues of the exported closed loop), and the stage history obeys the optimiser's guarantees.
"""
import json
from pathlib import Path

import control as ct
import numpy as np
import pytest

from workbench.design import export_loops
from workbench.errors import ConfigError, WorkbenchError
from workbench.lti.linear_model import LinearModel

ROOT = Path(__file__).resolve().parents[2]
FULL = ROOT / "designs" / "lctr_acah_full.yaml"


# ----------------------------------------------------------------------------- fast
def _heading_model():
    """x = [v, r, psi]: psi integrates r and nothing reads psi (the hover heading)."""
    A = np.array([[-0.1, 0.5, 0.0], [0.2, -0.3, 0.0], [0.0, 1.0, 0.0]])
    B = np.array([[1.0], [0.5], [0.0]])
    C = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, 2.0, 0.0]])
    return LinearModel(A, B, C, np.zeros((3, 1)), states=["v", "r", "psi"], inputs=["dped"],
                       outputs=["v", "psi", "two_r"])


def test_dropping_the_heading_keeps_every_other_eigenvalue_and_transfer():
    model = _heading_model()
    reduced = model.drop_ignorable_states(["psi"])
    assert reduced.states == ("v", "r") and reduced.outputs == ("v", "two_r")
    full = np.sort_complex(np.linalg.eigvals(model.A))
    # the eigenvalues of the block triangular A are those of the [v, r] block plus A[psi, psi] = 0
    np.testing.assert_allclose(np.sort_complex(np.r_[np.linalg.eigvals(reduced.A), 0.0]), full,
                               atol=1e-14)
    w = np.array([0.1, 1.0, 10.0])
    np.testing.assert_allclose(reduced.freqresp(w, ["dped"], ["v", "two_r"]),
                               model.freqresp(w, ["dped"], ["v", "two_r"]), rtol=1e-12)
    assert reduced.metadata["dropped_states"] == ["psi"]


def test_a_state_others_depend_on_cannot_be_dropped():
    with pytest.raises(WorkbenchError, match="not ignorable"):
        _heading_model().drop_ignorable_states(["r"])
    with pytest.raises(WorkbenchError, match="no state"):
        _heading_model().drop_ignorable_states(["theta"])


def test_nacelles_sharing_one_command_move_together(tmp_path):
    """Two hinges J th'' = tau, each closed by tau = P (cmd - th) - D th': with one shared command
    the transfer from it to each angle is P / (J s^2 + D s + P) (closed form)."""
    from workbench.design import architecture_from_sections

    J, P, D = 2.0, 50.0, 12.0
    A = np.zeros((4, 4))
    A[0, 1] = A[2, 3] = 1.0
    B = np.zeros((4, 3))
    B[1, 1] = B[3, 2] = 1.0 / J
    B[1, 0] = B[3, 0] = 0.1                # a stick that also moves the hinges (so the axis is observable)
    C = np.eye(4)
    plant = LinearModel(A, B, C, np.zeros((4, 3)), states=["a_r", "ad_r", "a_l", "ad_l"],
                        inputs=["dlon", "tau_r", "tau_l"], outputs=["ang_r", "rate_r", "ang_l", "rate_l"])
    arch = {"actuators": {"natural_frequency_hz": 8.0, "damping": 0.7},
            "nacelles": [{"torque": "tau_r", "angle": "ang_r", "rate": "rate_r", "proportional": P,
                          "derivative": D, "command": "tilt"},
                         {"torque": "tau_l", "angle": "ang_l", "rate": "rate_l", "proportional": P,
                          "derivative": D, "command": "tilt"}],
            "axes": {"pitch": {"stick": "dlon", "actuator": "dlon", "response": "ang_r",
                               "feedback": [{"signal": "ang_r", "reference": "none", "proportional": "K"}]}}}
    architecture = architecture_from_sections(plant, arch, {"K": {"initial": 0.0, "bounds": [-1.0, 1.0]}})
    closed = architecture.plant
    assert "tilt" in closed.inputs and "tau_r/angle_cmd" not in closed.inputs
    w = np.array([0.5, 3.0, 20.0])
    expected = P / (J * (1j * w) ** 2 + D * 1j * w + P)
    H = closed.freqresp(w, ["tilt"], ["ang_r", "ang_l"])
    np.testing.assert_allclose(H[:, 0, 0], expected, rtol=1e-10)
    np.testing.assert_allclose(H[:, 1, 0], expected, rtol=1e-10)


# ----------------------------------------------------------------------------- slow
@pytest.fixture(scope="module")
def full_design():
    from workbench.design import load_design
    return load_design(FULL)


@pytest.mark.slow
def test_design_evaluates_on_the_63_state_plant(full_design):
    from workbench.design.plant_source import plant_from_section

    bare = plant_from_section({"aircraft": "models/lctr2.yaml", "condition": {"speed_kt": 0}}, ROOT)
    assert bare.n_states == 63                                  # Sec. 4.3.1, with nacelles
    assert {"hdot", "angle_dot_nacelle_right", "angle_dot_nacelle_left"} <= set(bare.outputs)
    # the design's plant: the same model without the ignorable heading
    assert full_design.plant.n_states == 62 and "psi" not in full_design.plant.states
    evaluation = full_design.evaluate()
    assert len(evaluation.results) == len(full_design.spec_ids) > 60
    assert np.all(np.isfinite(evaluation.values))
    assert set(full_design.axes()) == {"roll", "pitch", "yaw", "heave", "longitudinal_trc"}


@pytest.fixture(scope="module")
def full_run(tmp_path_factory):
    from workbench.optimize.run import run_design
    out = tmp_path_factory.mktemp("full")
    # a short run (a few iterations per stage, ~5 min instead of ~15): the guarantees checked
    # below hold at every accepted iterate, so they do not need the full iteration budget
    return run_design(FULL, out_dir=out, quiet=True, max_iterations=3)


def _independent_closed_loop_poles(loop_dir: Path, axis: str) -> np.ndarray:
    """Poles of 1/(1+L) of one exported broken loop by python-control's feedback."""
    L = LinearModel.load(loop_dir / f"broken_{axis}.npz")
    sys = ct.ss(L.A, L.B, L.C, L.D)
    return ct.poles(ct.feedback(sys, 1, sign=-1))


@pytest.mark.slow
def test_design_run_ends_stable_checked_independently(full_run, tmp_path):
    out, doc = full_run
    gains = out / "result.json"
    files = export_loops(FULL, tmp_path / "loops", gains=gains)
    assert (tmp_path / "loops" / "closed_loop.npz") in files
    closed = LinearModel.load(tmp_path / "loops" / "closed_loop.npz")
    lam = np.linalg.eigvals(closed.A)
    assert lam.real.max() < 0.0
    eig = next(r for r in doc["specs"] if r["key"] == "EigLcG1.all")
    assert eig["level"] == 1 and eig["raw"] == pytest.approx(lam.real.max(), abs=1e-8)
    # the loop broken at each actuator and closed again by python-control has the same poles
    for axis in ("roll", "pitch", "yaw", "heave", "longitudinal_trc"):
        poles = _independent_closed_loop_poles(tmp_path / "loops", axis)
        assert poles.real.max() < 0.0, axis
        assert poles.real.max() == pytest.approx(lam.real.max(), abs=1e-6), axis


@pytest.mark.slow
def test_stage_history_is_consistent(full_run):
    out, doc = full_run
    data = json.loads((out / "result.json").read_text())
    stages = {s["stage"]: s for s in data["stages"]}
    assert stages["hard"]["reached_level1"]
    for s in data["stages"]:
        hist = np.array(s["worst_history"], dtype=float)
        assert len(hist) == s["iterations"] + 1, s["stage"]
        assert np.all(np.diff(hist) <= 1e-12), s["stage"]       # never worse between iterates
    for name in ("soft", "summed"):
        if name in stages:
            held = [c for c in stages[name]["constraint_history"] if c is not None]
            assert held and max(held) <= 0.0, name              # earlier stages stay Level 1
    hard = [r for r in data["specs"] if r["type"] == "hard"]
    assert all(r["level"] == 1 for r in hard)
    # the reported final values are those of a fresh evaluation at the final gains
    from workbench.design import load_design
    design = load_design(FULL)
    ev = design.evaluate(np.array([data["gains"][n] for n in design.gain_names]))
    np.testing.assert_allclose([r["normalized"] for r in data["specs"]], ev.values, rtol=1e-7, atol=1e-9)
